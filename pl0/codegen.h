// SPDX-License-Identifier: GPL-3.0-or-later
// Code generation: the checked tree to readable assembly for the flight computer, each
// statement introduced by its PL/0 line as a comment.
//
// Registers: r0-r12 and f0-f14 hold expression temporaries (spilled to the stack, oldest
// first, when they run out); r13 and r15, f15 are scratch; r14 is the frame pointer.
// A frame: [fp] the caller's fp, [fp+4] the return address, [fp+8] the static link (the frame
// of the routine's enclosing block), then the arguments; locals below fp.
#pragma once

#include "pl0/ast.h"
#include "vm/source_lines.h"

#include <string>
#include <string_view>
#include <vector>

namespace ofs::pl0 {

struct Generated {
    std::string assembly;
    std::vector<int> sourceLineOfAsmLine; // [asm line - 1] -> PL/0 line, 0 for none
};

// The label the generated code ends with: its address is the program's size in bytes.
inline constexpr std::string_view kEndLabel = "pl0.end";

// `waitSleeps`: a `wait until time >= E` (or `>`) sleeps until E is near instead of polling
// every tick (CompileOptions, pl0/compiler.h).
Generated generate(const Program& program, const vm::SourceLines& sourceLines,
                   bool waitSleeps = true);

} // namespace ofs::pl0
