// SPDX-License-Identifier: GPL-3.0-or-later
// Unsaved edits kept on disk while the IDE runs, so a crash loses at most a few seconds of
// typing. Each running IDE keeps its own session folder (<dir>/session-<id>/) holding one small
// JSON file per modified editor, written atomically, and a lock file with its process id
// (QLockFile). A clean exit removes the folder. A folder whose lock is stale (its process died)
// is what a crash left behind: the next IDE to start claims it (takes its lock) and offers it
// back; folders of IDEs still running are never offered nor removed.
#pragma once

#include <QList>
#include <QLockFile>
#include <QString>

#include <memory>
#include <vector>

namespace ofs::ide {

class RecoveryStore {
public:
    struct Entry {
        QString id;
        QString originalPath; // empty for an untitled buffer
        QString untitledName;
        QString text;
        bool pl0 = false; // the tab's language (an untitled buffer's name does not say it)
    };

    // `dir` empty: <AppDataLocation>/recovery. Takes this session's lock at once.
    explicit RecoveryStore(QString dir = {});
    ~RecoveryStore();
    RecoveryStore(const RecoveryStore&) = delete;
    RecoveryStore& operator=(const RecoveryStore&) = delete;

    QString dir() const { return dir_; }
    QString sessionDir() const { return sessionDir_; }

    // This session's edits.
    bool save(const Entry& entry);
    void remove(const QString& id);
    [[nodiscard]] QList<Entry> entries() const;
    // A clean exit: this session's folder goes.
    void clear();

    // What crashed sessions left behind: the entries of every session folder whose lock was
    // stale, claimed by this store until discardStranded() (so that two IDEs starting together
    // cannot both offer them). Files of the old single-folder layout count as stranded too.
    [[nodiscard]] QList<Entry> claimStranded();
    // Removes the claimed folders once their entries were recovered or declined.
    void discardStranded();

private:
    QString fileFor(const QString& id) const;
    static QList<Entry> readEntries(const QString& folder);

    QString dir_;
    QString sessionDir_;
    std::unique_ptr<QLockFile> lock_;
    std::vector<std::unique_ptr<QLockFile>> claimedLocks_;
    QStringList claimedFolders_;
    QStringList claimedLegacyFiles_;
};

} // namespace ofs::ide
