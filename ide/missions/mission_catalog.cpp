// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/missions/mission_catalog.h"

#include "engine/io/mission_file.h"
#include "engine/io/resources.h"

#include <QCoreApplication>
#include <QFile>

#include <utility>

namespace ofs::ide {

MissionCatalog::MissionCatalog(std::filesystem::path dir) : dir_(std::move(dir)) {
    std::vector<std::string> ids;
    try {
        ids = missionLadder(dir_);
    } catch (const MissionError& e) {
        entries_.append({QString(), nullptr, QString::fromStdString(e.what())});
        return;
    }
    for (const std::string& id : ids) {
        MissionEntry entry{QString::fromStdString(id), nullptr, QString()};
        try {
            entry.mission = std::make_shared<const Mission>(loadMission(id, scenariosDir(), dir_));
        } catch (const MissionError& e) {
            entry.error = QString::fromStdString(e.what());
        }
        entries_.append(entry);
    }
}

std::shared_ptr<const Mission> MissionCatalog::find(const QString& id) const {
    for (const MissionEntry& e : entries_)
        if (e.id == id) return e.mission;
    return nullptr;
}

QString MissionCatalog::nextId(const QString& id) const {
    for (qsizetype i = 0; i + 1 < entries_.size(); ++i)
        if (entries_[i].id == id) return entries_[i + 1].id;
    return {};
}

QString MissionCatalog::starterText(const Mission& mission, QString* error) const {
    if (mission.starter.empty())
        return QStringLiteral("; %1\n        halt\n").arg(QString::fromStdString(mission.title));
    QFile file(QString::fromStdString((dir_ / mission.starter).string()));
    if (!file.open(QIODevice::ReadOnly)) {
        *error = QCoreApplication::translate("MissionCatalog", "cannot read %1: %2")
                     .arg(file.fileName(), file.errorString());
        return {};
    }
    return QString::fromUtf8(file.readAll());
}

QString MissionCatalog::progressFilePath() {
    return QString::fromStdString(progressFile().string());
}

std::map<std::string, MissionRecord> MissionCatalog::progress() {
    return readProgress();
}

bool MissionCatalog::recordPass(const Mission& mission,
                                const std::vector<std::optional<double>>& scores) {
    return ofs::recordPass(mission, scores).ok();
}

QString scoreText(ScoreMeasure measure, double value) {
    switch (measure) {
    case ScoreMeasure::PropellantLeft:
        return QStringLiteral("%1 t").arg(value, 0, 'f', 3);
    case ScoreMeasure::ProgramBytes:
        return QCoreApplication::translate("MissionCatalog", "%L1 bytes")
            .arg(static_cast<qlonglong>(value));
    case ScoreMeasure::Instructions:
        return QCoreApplication::translate("MissionCatalog", "%L1 instructions")
            .arg(static_cast<qlonglong>(value));
    case ScoreMeasure::TimeToComplete:
        return QStringLiteral("%1 s").arg(value, 0, 'f', 3);
    }
    return QString::number(value);
}

QString scoreTitle(ScoreMeasure measure) {
    switch (measure) {
    case ScoreMeasure::PropellantLeft:
        return QCoreApplication::translate("MissionCatalog", "Propellant left");
    case ScoreMeasure::ProgramBytes:
        return QCoreApplication::translate("MissionCatalog", "Program size");
    case ScoreMeasure::Instructions:
        return QCoreApplication::translate("MissionCatalog", "Instructions executed");
    case ScoreMeasure::TimeToComplete:
        return QCoreApplication::translate("MissionCatalog", "Time to complete");
    }
    return {};
}

std::optional<ScoreMeasure> scoreMeasureFromName(const std::string& name) {
    for (const ScoreMeasure m : {ScoreMeasure::PropellantLeft, ScoreMeasure::ProgramBytes,
                                 ScoreMeasure::Instructions, ScoreMeasure::TimeToComplete})
        if (scoreMeasureName(m) == name) return m;
    return std::nullopt;
}

} // namespace ofs::ide
