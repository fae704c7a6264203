// SPDX-License-Identifier: GPL-3.0-or-later
// The semantic checks: every name resolved (with the nearest declared one as a hint when it is
// not), every expression typed with integer→real widening, frames laid out, labels chosen.
#pragma once

#include "pl0/ast.h"
#include "pl0/diagnostics.h"

namespace ofs::pl0 {

void check(Program& program, Diagnostics& diagnostics);

} // namespace ofs::pl0
