// SPDX-License-Identifier: GPL-3.0-or-later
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
//             | "text" "(" or ")" ("==" | "=" | "!=") STRING
// Numbers: 42, 0x2A, 2.5, .5, 1e3. Names (case-insensitive): r0-r15 (signed 32-bit, as `cmp` reads
// them), f0-f15, pc, sp (the stack pointer), zf, cf, every TM_* telemetry name and its short form
// (`altitude` for TM_ALTITUDE) in the telemetry's units, `time` (TM_TIMESTAMP in seconds), and the
// CMD_* command codes; with a program, its labels and equ constants too (`[counter] == 10`,
// `byte[message]`), case-sensitive as in the assembler. `[a]` and `word[a]` read a signed 32-bit
// word, `byte[a]` an unsigned byte, `double[a]` a double; an address outside memory reads NaN,
// which makes comparisons false. Arithmetic is in doubles; a comparison gives 1 or 0; true is
// nonzero and not NaN. `text(a) == "Hello world"` (or `!=`) compares the zero-terminated text at
// address a with a string in double quotes.
//
// Mission conditions (engine/conditions/mission.h) also know `impacted` (1 once the rocket has
// hit the ground), `halted` (1 once the program has halted) and `landed` (1 while the rocket
// rests on the ground after a landing, in a scenario with "ground": "contact"), and read the
// telemetry names from the block the bus computed, never from memory the program could
// overwrite.
#pragma once

#include "engine/flight/bus.h"
#include "vm/machine.h"
#include "vm/program.h"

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

// What a mission condition reads besides the machine.
struct ConditionContext {
    const TelemetryBlock* telemetry = nullptr; // the telemetry names read here when given
    bool impacted = false;
    bool halted = false;
    bool landed = false; // contact mode: at rest on the ground after a landing
};

enum class ConditionNames {
    Debugger, // breakpoints, watchpoints, --stop-when
    Mission,  // also `impacted`, `halted` and `landed`
};

class Condition {
public:
    Condition() = default; // empty: always holds (an unconditional breakpoint)
    // Compiles `text` once into stack code; nullopt (and `error`, when given) if it is no
    // condition. `program` gives the names of its labels and constants (their values now).
    static std::optional<Condition> compile(std::string_view text, ConditionError* error = nullptr,
                                            const vm::Program* program = nullptr,
                                            ConditionNames names = ConditionNames::Debugger);

    [[nodiscard]] double evaluate(const vm::Machine& machine,
                                  const ConditionContext* context = nullptr) const;
    [[nodiscard]] bool holds(const vm::Machine& machine,
                             const ConditionContext* context = nullptr) const;
    // Whether it reads a telemetry name (a mission then needs the block computed).
    [[nodiscard]] bool readsTelemetry() const;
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
        TextEquals, // pops an address; 1 when the text there is strings()[index]
        Impacted,
        Halted,
        Landed,
    };
    struct Instruction {
        Op op = Op::Constant;
        std::uint32_t index = 0; // register number or telemetry address
        double value = 0.0;
    };
    static constexpr int kMaxStack = 32;

    [[nodiscard]] const std::vector<Instruction>& code() const { return code_; }
    [[nodiscard]] const std::vector<std::string>& strings() const { return strings_; }

private:
    std::string text_;
    std::vector<Instruction> code_;
    std::vector<std::string> strings_;
};

// The nearest name the language knows, for "did you mean" hints; empty when none is close.
std::string nearestConditionName(std::string_view word, const vm::Program* program = nullptr);

} // namespace ofs
