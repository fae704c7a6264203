// SPDX-License-Identifier: GPL-3.0-or-later
// Where a line's indentation goes as it is typed, Qt Creator's way: a new line keeps the indent
// of the code above it; in Flight PL/0 a line ending in `begin`, `do`, `then` or `else` indents
// the next one level (kPl0Unit), the line after a lone statement under `do`/`then`/`else` goes
// back to the statement that owns it, and `end` (or `begin` under a `do`) typed at the start of
// a line moves to its block's level; in assembly the line after a label gets the instruction
// indent and a label typed on an indented line moves to column 0. Pure functions of the text.
#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace ofs::ide::indent {

constexpr int kPl0Unit = 2;              // the shipped programs/*.pl0 indent by two spaces
constexpr int kAsmInstructionIndent = 8; // and programs/*.asm's instructions by eight
constexpr int kTabWidth = 8;

// The columns of `line`'s leading spaces and tabs.
int indentOf(const QString& line);

// The indent of a new line made by Return at the end of above.last() (the lines before the new
// one, the file's first at the front).
int newLineIndent(const QStringList& above, bool pl0);

// Where the line being typed should move now that its text up to the cursor is `typed`
// (leading whitespace and a first word, or for assembly a label and its colon), given the
// lines above it; nullopt where it stays as it is.
std::optional<int> electricIndent(const QStringList& above, const QString& typed, bool pl0);

} // namespace ofs::ide::indent
