// SPDX-License-Identifier: GPL-3.0-or-later
// What a debugger needs to show a Flight PL/0 program in its own words: where each variable
// lives (a global's address, a local's or parameter's offset from the frame pointer), its type,
// and each procedure's and function's code. It is read from the checked tree (names, types,
// offsets, labels: the code generator's frame, see pl0/codegen.h) and located in the assembled
// program (the labels' addresses), so the code generator only marks where a body starts.
//
// A frame: r14 is the frame pointer; [fp] the caller's fp, [fp+4] the return address, [fp+8]
// the static link, the arguments above, the locals below. A routine's code is its prologue
// (push r14; getsp r14; the locals made and zeroed), its body from `<label>.body`, and its
// epilogue from `<label>.exit` (setsp r14; pop r14; ret).
#pragma once

#include "pl0/ast.h"
#include "vm/machine.h"
#include "vm/program.h"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ofs::pl0 {

struct VariableInfo {
    enum class Kind { Global, Local, Parameter };
    Kind kind = Kind::Global;
    std::string name;
    Type type = Type::Integer; // Integer or Real
    int line = 0;              // where it is declared
    std::string label;         // a global's assembly label
    std::uint32_t address = 0; // a global's address, once located
    int offset = 0;            // a local's or parameter's: bytes from the frame pointer
};

struct RoutineInfo {
    std::string name;
    bool function = false;
    Type result = Type::None; // a function's
    int line = 0;             // its declaration's
    std::string label;
    std::string signature;                // "square(x: real): real"
    std::vector<VariableInfo> parameters; // as declared
    std::vector<VariableInfo> locals;
    // Once located: [entry, end) is its code.
    std::uint32_t entry = 0;      // push r14
    std::uint32_t frameReady = 0; // the first instruction with r14 this routine's frame
    std::uint32_t body = 0;       // its first statement's code
    std::uint32_t exit = 0;       // setsp r14
    std::uint32_t ret = 0;        // ret: r14 is the caller's fp again
    std::uint32_t end = 0;
    [[nodiscard]] bool contains(std::uint32_t pc) const { return pc >= entry && pc < end; }
};

struct DebugInfo {
    std::vector<VariableInfo> globals;
    std::vector<RoutineInfo> routines; // in the order of their code
    std::vector<std::string> names;    // every name the program declares, as written
    bool located = false;              // the addresses are filled in
    // The routine whose code holds `pc`, or nullptr (the main program, the library).
    [[nodiscard]] const RoutineInfo* routineAt(std::uint32_t pc) const;
};

// Names, types, offsets and labels from a checked program; the names spelt as in `sourceLines`
// (the tree keeps them in lower case).
DebugInfo collectDebugInfo(const Program& program, const vm::SourceLines& sourceLines);
// Fills in the addresses from the assembled `program` (its symbols and source map, before
// they are rewritten to PL/0 lines). Leaves `info.located` false when a label is missing.
void locate(DebugInfo& info, const vm::Program& program);

// One frame of a stopped program, innermost first; the last is the main program's.
struct FrameInfo {
    const RoutineInfo* routine = nullptr; // nullptr: the main program
    std::uint32_t pc = 0;                 // where it is, or where the call returns to
    std::uint32_t fp = 0;                 // what its variables are read from
    bool hasFrame = false;                // fp is valid (a routine's frame)
};

// The frames of the machine state (`memory` all kMemorySize bytes). Inside the library (a
// math function), the innermost is where the PL/0 code called it. Empty when the state is not
// in the program's code or the stack does not read as frames.
std::vector<FrameInfo> frames(const DebugInfo& info, const vm::Program& program,
                              std::span<const std::uint8_t> memory, const vm::Registers& regs);

// Where the variable lies for `frame` (a global ignores it); nullopt when it is off memory.
std::optional<std::uint32_t> addressOf(const VariableInfo& v, const FrameInfo& frame);
// Its value as text ("42", "3.25") in `memory`.
std::string formatValue(const VariableInfo& v, const FrameInfo& frame,
                        std::span<const std::uint8_t> memory);

} // namespace ofs::pl0
