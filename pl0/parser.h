// SPDX-License-Identifier: GPL-3.0-or-later
// Recursive descent, as Wirth wrote it: one function per rule of the grammar (docs/pl0.md).
// It reports every syntax error it can (resynchronising at `;`, `end` and `.`) and builds the
// untyped tree; names and types are the checker's job.
#pragma once

#include "pl0/ast.h"
#include "pl0/lexer.h"

namespace ofs::pl0 {

// Blocks, statements and expressions nest at most this deep.
inline constexpr int kMaxNesting = 200;
// An expression's tree is at most this many levels high: `1+1+…+1` with this many terms. Every
// pass over the tree (the checker, the code generator, the debug information) recurses once a
// level, so this bounds their stack (also under a sanitizer's larger frames).
inline constexpr int kMaxExpressionHeight = 500;

Program parse(const std::vector<Token>& tokens, Diagnostics& diagnostics);

} // namespace ofs::pl0
