// Reading and writing source files. Saves are atomic (QSaveFile writes a temporary file and
// renames it over the old one), so a crash or a full disk never leaves half a program behind.
#pragma once

#include <QByteArray>
#include <QString>

namespace ofs::ide {

bool saveFileAtomically(const QString& path, const QByteArray& contents, QString* error = nullptr);
bool readTextFile(const QString& path, QString* text, QString* error = nullptr);

} // namespace ofs::ide
