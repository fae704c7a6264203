// SPDX-License-Identifier: GPL-3.0-or-later
// What the editor's completion offers, from the program and the text alone (no widget): the
// names of the language (assembly: mnemonics, directives, registers, the predefined TM_ and
// CMD_ names and the program's own symbols; Flight PL/0: its words and the names the text
// declares), the list for a prefix, and the prefix itself, read from the line before the cursor.
#pragma once

#include "vm/assembler.h"

#include <QByteArray>
#include <QStringList>

#include <string>

namespace ofs::ide {

// Every name an assembly source may use: mnemonics, directives, r0–r15, f0–f15, the
// predefined names and `program`'s symbols.
QStringList assemblyNames(const vm::Program& program);
// A Flight PL/0 source's: the language's words and what `source` declares.
QStringList pl0Names(const std::string& source);
// The names a Flight PL/0 text declares (constants, variables, parameters, procedures and
// functions), read from its tokens so that a program with errors, as one being typed has,
// still offers them.
QStringList declaredPl0Names(const std::string& source);

// The `names` that start with `prefix` (case-insensitive) and are longer, sorted
// case-insensitively, each once.
QStringList completions(const QStringList& names, const QString& prefix);
// `word` is one of `names` (any case): completion never replaces it.
bool isCompleteWord(const QStringList& names, const QString& word);
// The word being typed at the end of `lineBefore` (the line up to the cursor); empty in a
// comment (after an assembly `;`, a PL/0 `//` or inside a PL/0 `{ … }`). A PL/0 name has no
// dots (`end.` ends the program); an assembly one may.
QString completionPrefix(const QByteArray& lineBefore, bool pl0);

} // namespace ofs::ide
