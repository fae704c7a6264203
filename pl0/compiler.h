// SPDX-License-Identifier: GPL-3.0-or-later
// Flight PL/0 → assembly → byte-code. The one entry point for the tools: the CLI, the IDE and
// the tests compile through here, and keep the map from each address back to its PL/0 line.
#pragma once

#include "pl0/debug_info.h"
#include "pl0/diagnostics.h"
#include "vm/assembler.h"

#include <string>
#include <string_view>
#include <vector>

namespace ofs::pl0 {

struct Compiled {
    std::vector<Diagnostic> diagnostics;  // the compiler's, all at once
    std::string assembly;                 // empty when there are errors
    std::vector<int> sourceLineOfAsmLine; // [assembly line - 1] -> PL/0 line, 0 for none
    DebugInfo debug;                      // located by build()
    [[nodiscard]] bool ok() const;
};

// How the compiler writes what has more than one translation.
struct CompileOptions {
    // `wait until time >= E` (or `>`, E of numbers and the program's variables) sleeps until
    // E is near rather than checking every tick: the same first true check, but the program
    // sleeps, so a coast can fly on rails. Off: the polling loop of the builds before sleep
    // (a recording they made replays with it, engine/io/recording.h).
    bool waitSleeps = true;
};

Compiled compile(std::string_view source, const CompileOptions& compileOptions = {});

// A compiled and assembled program. `program`'s source map, symbols and lines are the PL/0
// file's (the generated assembly is in compiled.assembly).
struct Pl0Program {
    vm::Program program;
    Compiled compiled;
    vm::SourceLines sourceLines;
    std::vector<vm::SourceSpan> assemblySpans; // the source map by generated assembly line
    [[nodiscard]] bool ok() const { return compiled.ok() && program.ok(); }
    [[nodiscard]] int sourceLineAt(std::uint32_t address) const;
    // The first address of PL/0 line `line`'s code, if it has any.
    [[nodiscard]] std::optional<std::uint32_t> addressOfSourceLine(int line) const;
};

// Compiles and assembles; the assembly's `include "math.asm"` is looked up with `options`'
// resolver from `options.fileName`, like an include in a hand-written program.
Pl0Program build(std::string_view source, const vm::AssembleOptions& options,
                 const CompileOptions& compileOptions = {});

// True for a file the tools should compile as Flight PL/0 (its name ends in .pl0).
bool isPl0File(std::string_view path);

// The generated assembly with each instruction's address and bytes: the PL/0 lines are its
// comments, so a reader sees each line, the instructions it became and their bytes.
std::string listing(const Pl0Program& program);

// What every tool calls on a program's text: Flight PL/0 when options.fileName ends in .pl0
// (compiled, then assembled), assembly otherwise.
vm::Program assembleProgram(std::string_view source, const vm::AssembleOptions& options,
                            const CompileOptions& compileOptions = {});

} // namespace ofs::pl0
