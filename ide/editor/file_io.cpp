// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/file_io.h"

#include <QFile>
#include <QFileInfo>
#include <QObject>
#include <QSaveFile>
#include <QStringDecoder>

#include <sys/stat.h>

namespace ofs::ide {

bool saveFileAtomically(const QString& path, const QByteArray& contents, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) *error = file.errorString();
        return false;
    }
    if (file.write(contents) != contents.size()) {
        if (error) *error = file.errorString();
        file.cancelWriting();
        return false;
    }
    if (!file.commit()) {
        if (error) *error = file.errorString();
        return false;
    }
    return true;
}

bool readTextFile(const QString& path, QString* text, QString* error) {
    const auto fail = [error](const QString& why) {
        if (error) *error = why;
        return false;
    };
    if (QFileInfo(path).isDir()) return fail(QObject::tr("it is a folder"));
    // A FIFO or a socket would block the window until someone writes to it: refused before it
    // is opened (a device is read up to the cap below, as ofs-cli does).
    struct stat st {};
    if (::stat(QFile::encodeName(path).constData(), &st) == 0 &&
        (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)))
        return fail(S_ISFIFO(st.st_mode)
                        ? QObject::tr("it is a FIFO (a named pipe), not a regular file")
                        : QObject::tr("it is a socket, not a regular file"));
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return fail(file.errorString());
    // Read one byte past the cap: an endless or huge file (a device, a disk image) is refused
    // instead of filling the memory.
    const QByteArray bytes = file.read(kMaxTextFileBytes + 1);
    if (bytes.size() > kMaxTextFileBytes)
        return fail(QObject::tr("it is larger than %1 MiB, too large for a program")
                        .arg(kMaxTextFileBytes / (1024 * 1024)));
    // An editor that silently dropped what it cannot show would save less than it read.
    if (const qsizetype nul = bytes.indexOf('\0'); nul >= 0)
        return fail(QObject::tr("this looks like a binary file (a zero byte at offset %1), "
                                "not a program")
                        .arg(nul));
    QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
    QString decoded = utf8.decode(bytes);
    if (utf8.hasError())
        return fail(QObject::tr("this is not UTF-8 text; save it as UTF-8 and open it again"));
    *text = std::move(decoded);
    return true;
}

} // namespace ofs::ide
