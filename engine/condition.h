// The debugger's expression language: conditions over the flight computer's registers, its
// memory and the telemetry block, such as `altitude > 100 && f3 == 0` or `TM_VSPEED < 0`.
// Conditional breakpoints, flight watchpoints and the CLI share it.
//
// Grammar (C precedence, lowest first):
//   or       := and { "||" and }
//   and      := compare { "&&" compare }
//   compare  := sum [ ("<" | "<=" | ">" | ">=" | "==" | "=" | "!=") sum ]   (no chains)
//   sum      := product { ("+" | "-") product }
//   product  := unary { ("*" | "/") unary }
//   unary    := ("!" | "-" | "+") unary | primary
//   primary  := NUMBER | NAME | "(" or ")" | [ "byte" | "word" | "double" ] "[" or "]"
// Numbers: 42, 0x2A, 2.5, .5, 1e3. Names (case-insensitive): r0-r15 (signed 32-bit, as `cmp`
// reads them), f0-f15, pc, zf, cf, every TM_* telemetry name and its short form (`altitude`
// for TM_ALTITUDE) in the telemetry's units, `time` (TM_TIMESTAMP in seconds), and the CMD_*
// command codes; with a program, its labels and equ constants too (`[counter] == 10`,
// `byte[message]`), case-sensitive as in the assembler. `[a]` and `word[a]` read a signed 32-bit
// word, `byte[a]` an unsigned byte, `double[a]` a double; an address outside memory reads NaN,
// which makes comparisons false. Arithmetic is in doubles; a comparison gives 1 or 0; true is
// nonzero and not NaN.
#pragma once

#include "vm/assembler.h"
#include "vm/machine.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

struct ConditionError {
    int column = 1;      // 1-based, into the condition's text
    std::string message; // "unknown name 'altitud'"
    std::string hint;    // "did you mean 'altitude'?", or empty
    // "column 1: unknown name 'altitud'; did you mean 'altitude'?"
    [[nodiscard]] std::string text() const;
};

class Condition {
public:
    Condition() = default; // empty: always holds (an unconditional breakpoint)
    // Compiles `text` once into stack code; nullopt (and `error`, when given) if it is no
    // condition. `program` gives the names of its labels and constants (their values now).
    static std::optional<Condition> compile(std::string_view text, ConditionError* error = nullptr,
                                            const vm::Program* program = nullptr);

    [[nodiscard]] double evaluate(const vm::Machine& machine) const;
    [[nodiscard]] bool holds(const vm::Machine& machine) const;
    [[nodiscard]] const std::string& text() const { return text_; }

    enum class Op : std::uint8_t {
        Constant, // value
        IntReg,   // r[index], signed
        FloatReg, // f[index]
        Pc,
        Sp,
        Zf,
        Cf,
        Telemetry, // the double at address, times value (`time` reads ms as s)
        ReadByte,  // pops an address
        ReadWord,
        ReadDouble,
        Negate,
        Not,
        Add,
        Subtract,
        Multiply,
        Divide,
        Less,
        LessEqual,
        Greater,
        GreaterEqual,
        Equal,
        NotEqual,
        And,
        Or,
    };
    struct Instruction {
        Op op = Op::Constant;
        std::uint32_t index = 0; // register number or telemetry address
        double value = 0.0;
    };
    static constexpr int kMaxStack = 32;

    [[nodiscard]] const std::vector<Instruction>& code() const { return code_; }

private:
    std::string text_;
    std::vector<Instruction> code_;
};

// The nearest name the language knows, for "did you mean" hints; empty when none is close.
std::string nearestConditionName(std::string_view word, const vm::Program* program = nullptr);

} // namespace ofs
