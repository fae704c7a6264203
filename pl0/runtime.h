// SPDX-License-Identifier: GPL-3.0-or-later
// The run-time routines the generated code may call, as assembly text: the code generator
// appends those a program uses after its own code.
#pragma once

#include <span>

namespace ofs::pl0 {

// pl0.trunc: r15 = trunc(f15) toward zero (NaN: 0; beyond 32 bits the nearest end). Integer
// work on the double's bits through the words pl0.cvt and pl0.cvt_hi; clobbers r13 and keeps
// r10-r12. One assembly line an element.
std::span<const char* const> truncRoutine();

} // namespace ofs::pl0
