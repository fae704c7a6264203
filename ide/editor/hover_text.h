// SPDX-License-Identifier: GPL-3.0-or-later
// What a hover over the editor shows, as rich text, from the assembled program and the line's
// text alone (no widget): the assembler's problems under the pointer first; then, in assembly,
// the word there: an instruction's operands and its table description and example, a TM_
// name's address and unit, a CMD_ name's code, a register's kind, a label's address or a
// constant's value. Empty when there is nothing to say.
#pragma once

#include "vm/assembler.h"
#include "vm/isa.h"

#include <QByteArray>
#include <QString>

namespace ofs::ide {

// `lineText` is line `line` (1-based) of the source, `column` the 1-based byte column under
// the pointer; `pl0`: a Flight PL/0 source, whose hover shows its problems only.
QString hoverText(const vm::Program& program, const QByteArray& lineText, int line, int column,
                  bool pl0 = false);

// An instruction's operands named with the role letters its description uses ("fD, rA" for
// "fD = double at address rA"), so the signature and the description read alike.
QString operandSignature(const vm::InstructionInfo& info);

} // namespace ofs::ide
