// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/editor/recovery_store.h"

#include "ide/editor/file_io.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QUuid>

namespace ofs::ide {

namespace {

const QString kSessionPrefix = QStringLiteral("session-");
const QString kLockName = QStringLiteral("lock");

std::unique_ptr<QLockFile> makeLock(const QString& folder) {
    auto lock = std::make_unique<QLockFile>(folder + QLatin1Char('/') + kLockName);
    // Stale only when its process is gone, never by age: an IDE may run for days.
    lock->setStaleLockTime(0);
    return lock;
}

} // namespace

RecoveryStore::RecoveryStore(QString dir) : dir_(std::move(dir)) {
    if (dir_.isEmpty())
        dir_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
               QStringLiteral("/recovery");
    sessionDir_ = dir_ + QLatin1Char('/') + kSessionPrefix +
                  QUuid::createUuid().toString(QUuid::WithoutBraces);
    if (QDir().mkpath(sessionDir_)) {
        lock_ = makeLock(sessionDir_);
        lock_->tryLock(0);
    }
}

RecoveryStore::~RecoveryStore() {
    // Edits left here (the IDE went away without a clean exit) stay for the next start; an
    // empty folder goes with its lock.
    lock_.reset();
    QDir().rmdir(sessionDir_);
}

QString RecoveryStore::fileFor(const QString& id) const {
    return sessionDir_ + QLatin1Char('/') + id + QStringLiteral(".json");
}

bool RecoveryStore::save(const Entry& entry) {
    if (!QDir().mkpath(sessionDir_)) return false;
    const QJsonObject o{{QStringLiteral("path"), entry.originalPath},
                        {QStringLiteral("name"), entry.untitledName},
                        {QStringLiteral("text"), entry.text},
                        {QStringLiteral("pl0"), entry.pl0}};
    return saveFileAtomically(fileFor(entry.id), QJsonDocument(o).toJson(QJsonDocument::Compact));
}

void RecoveryStore::remove(const QString& id) {
    QFile::remove(fileFor(id));
}

QList<RecoveryStore::Entry> RecoveryStore::readEntries(const QString& folder) {
    QList<Entry> result;
    const QDir dir(folder);
    for (const QFileInfo& f :
         dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Time)) {
        QFile file(f.absoluteFilePath());
        if (!file.open(QIODevice::ReadOnly)) continue;
        const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
        if (!o.contains(QStringLiteral("text"))) continue; // not ours, or torn
        result.append({f.completeBaseName(), o.value(QStringLiteral("path")).toString(),
                       o.value(QStringLiteral("name")).toString(),
                       o.value(QStringLiteral("text")).toString(),
                       o.value(QStringLiteral("pl0")).toBool()});
    }
    return result;
}

QList<RecoveryStore::Entry> RecoveryStore::entries() const {
    return readEntries(sessionDir_);
}

void RecoveryStore::clear() {
    for (const Entry& e : entries())
        remove(e.id);
}

QList<RecoveryStore::Entry> RecoveryStore::claimStranded() {
    QList<Entry> result;
    const QDir dir(dir_);
    for (const QFileInfo& f : dir.entryInfoList({kSessionPrefix + QLatin1Char('*')},
                                                QDir::Dirs | QDir::NoDotAndDotDot, QDir::Time)) {
        const QString folder = f.absoluteFilePath();
        if (folder == QFileInfo(sessionDir_).absoluteFilePath()) continue;
        auto lock = makeLock(folder);
        // A live IDE holds its lock: its folder is not ours to offer or remove.
        if (!lock->tryLock(0)) continue;
        result.append(readEntries(folder));
        claimedFolders_.append(folder);
        claimedLocks_.push_back(std::move(lock));
    }
    // The layout before session folders: files straight in the recovery folder.
    for (const Entry& e : readEntries(dir_)) {
        result.append(e);
        claimedLegacyFiles_.append(dir_ + QLatin1Char('/') + e.id + QStringLiteral(".json"));
    }
    return result;
}

void RecoveryStore::discardStranded() {
    claimedLocks_.clear(); // unlocks (removes) each claimed lock file
    for (const QString& folder : std::exchange(claimedFolders_, {}))
        QDir(folder).removeRecursively();
    for (const QString& file : std::exchange(claimedLegacyFiles_, {}))
        QFile::remove(file);
}

} // namespace ofs::ide
