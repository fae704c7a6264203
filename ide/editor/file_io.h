// SPDX-License-Identifier: GPL-3.0-or-later
// Reading and writing source files. Saves are atomic (QSaveFile writes a temporary file and
// renames it over the old one), so a crash or a full disk never leaves half a program behind.
#pragma once

#include <QByteArray>
#include <QString>

namespace ofs::ide {

bool saveFileAtomically(const QString& path, const QByteArray& contents, QString* error = nullptr);
// A program's text, or false with `error` saying why: a folder, a file larger than
// kMaxTextFileBytes, a binary file (a zero byte) or text that is not UTF-8 are refused whole,
// never opened cut short (saving such a buffer would lose the rest of the file).
inline constexpr qsizetype kMaxTextFileBytes = 16 * 1024 * 1024;
bool readTextFile(const QString& path, QString* text, QString* error = nullptr);

} // namespace ofs::ide
