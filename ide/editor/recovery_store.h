// Unsaved edits kept on disk while the IDE runs, so a crash loses at most a few seconds of
// typing. One small JSON file per modified editor, written atomically; a clean exit removes
// them, and the next start offers to reopen whatever a crash left behind.
#pragma once

#include <QList>
#include <QString>

namespace ofs::ide {

class RecoveryStore {
public:
    struct Entry {
        QString id;
        QString originalPath; // empty for an untitled buffer
        QString untitledName;
        QString text;
    };

    // `dir` empty: <AppDataLocation>/recovery.
    explicit RecoveryStore(QString dir = {});

    QString dir() const { return dir_; }
    bool save(const Entry& entry);
    void remove(const QString& id);
    QList<Entry> entries() const;
    void clear();

private:
    QString fileFor(const QString& id) const;
    QString dir_;
};

} // namespace ofs::ide
