#include "ide/editor/recovery_store.h"

#include "ide/editor/file_io.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>

namespace ofs::ide {

RecoveryStore::RecoveryStore(QString dir) : dir_(std::move(dir)) {
    if (dir_.isEmpty())
        dir_ = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
               QStringLiteral("/recovery");
}

QString RecoveryStore::fileFor(const QString& id) const {
    return dir_ + QLatin1Char('/') + id + QStringLiteral(".json");
}

bool RecoveryStore::save(const Entry& entry) {
    if (!QDir().mkpath(dir_)) return false;
    const QJsonObject o{{QStringLiteral("path"), entry.originalPath},
                        {QStringLiteral("name"), entry.untitledName},
                        {QStringLiteral("text"), entry.text}};
    return saveFileAtomically(fileFor(entry.id), QJsonDocument(o).toJson(QJsonDocument::Compact));
}

void RecoveryStore::remove(const QString& id) {
    QFile::remove(fileFor(id));
}

QList<RecoveryStore::Entry> RecoveryStore::entries() const {
    QList<Entry> result;
    const QDir dir(dir_);
    for (const QFileInfo& f :
         dir.entryInfoList({QStringLiteral("*.json")}, QDir::Files, QDir::Time)) {
        QFile file(f.absoluteFilePath());
        if (!file.open(QIODevice::ReadOnly)) continue;
        const QJsonObject o = QJsonDocument::fromJson(file.readAll()).object();
        if (!o.contains(QStringLiteral("text"))) continue; // not ours, or torn
        result.append({f.completeBaseName(), o.value(QStringLiteral("path")).toString(),
                       o.value(QStringLiteral("name")).toString(),
                       o.value(QStringLiteral("text")).toString()});
    }
    return result;
}

void RecoveryStore::clear() {
    for (const Entry& e : entries())
        remove(e.id);
}

} // namespace ofs::ide
