// SPDX-License-Identifier: GPL-3.0-or-later
// The shipped missions in the ladder's order (resources/missions/), and the student's
// progress: engine/io/progress.h's file ($XDG_DATA_HOME/ofs/progress.json), the very file
// `ofs-cli missions` reads and `ofs-cli run --mission` writes, so that the IDE and the CLI
// show the same done marks and best scores.
#pragma once

#include "engine/conditions/mission.h"
#include "engine/io/mission_file.h"
#include "engine/io/progress.h"

#include <QList>
#include <QString>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ofs::ide {

struct MissionEntry {
    QString id;
    std::shared_ptr<const Mission> mission; // null when the file does not load
    QString error;                          // why it does not
};

class MissionCatalog {
public:
    explicit MissionCatalog(std::filesystem::path dir = missionsDir());

    [[nodiscard]] const QList<MissionEntry>& entries() const { return entries_; }
    [[nodiscard]] std::shared_ptr<const Mission> find(const QString& id) const;
    // The id after `id` in the ladder (empty at the end).
    [[nodiscard]] QString nextId(const QString& id) const;
    // The starter program's text (empty with `error` set when it cannot be read).
    [[nodiscard]] QString starterText(const Mission& mission, QString* error) const;

    [[nodiscard]] static QString progressFilePath();
    // Read afresh each time: ofs-cli may have written it meanwhile.
    [[nodiscard]] static std::map<std::string, MissionRecord> progress();
    // Keeps the pass with each score's best; false when the file cannot be written.
    static bool recordPass(const Mission& mission,
                           const std::vector<std::optional<double>>& scores);

private:
    std::filesystem::path dir_;
    QList<MissionEntry> entries_;
};

// A score for people: "1.234 t", "96 bytes", "1,024 instructions", "9.804 s".
QString scoreText(ScoreMeasure measure, double value);
QString scoreTitle(ScoreMeasure measure); // "Propellant left", …
// The score named as in the progress file ("propellant_t"), if it is one.
std::optional<ScoreMeasure> scoreMeasureFromName(const std::string& name);

} // namespace ofs::ide
