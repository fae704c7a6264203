// SPDX-License-Identifier: GPL-3.0-or-later
// Runs the real ofs-cli binary the way a user would, for the CLI suites.
#pragma once

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

struct CliResult {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

// Runs `ofs-cli ARGS` in the source tree (so programs/ and tests/data/ resolve).
inline CliResult cli(const QStringList& args) {
    QProcess p;
    p.setWorkingDirectory(OFS_SOURCE_DIR);
    p.start(OFS_CLI_PATH, args);
    if (!p.waitForFinished(120'000)) qFatal("ofs-cli did not finish");
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

// Like cli(), for a run that might never end: killed after `timeoutMs`, with exitCode -1.
inline CliResult cliWithin(const QStringList& args, int timeoutMs) {
    QProcess p;
    p.setWorkingDirectory(OFS_SOURCE_DIR);
    p.start(OFS_CLI_PATH, args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, p.readAllStandardError()};
    }
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

// Starts `ofs-cli ARGS` without waiting for it.
inline void startCli(QProcess& p, const QStringList& args) {
    p.setWorkingDirectory(OFS_SOURCE_DIR);
    p.start(OFS_CLI_PATH, args);
    if (!p.waitForStarted()) qFatal("ofs-cli did not start");
}

inline QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline QString writeTemp(QTemporaryDir& dir, const QString& name, const QByteArray& text) {
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write temp file");
    f.write(text);
    return path;
}

inline QJsonObject parseJson(const QByteArray& text) {
    QJsonParseError error;
    const auto doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError) qWarning("bad JSON: %s", text.constData());
    return doc.object();
}
