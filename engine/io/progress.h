// The student's progress: which missions they have passed and their best scores, in their
// data folder ($XDG_DATA_HOME/ofs/progress.json), written by `ofs-cli run --mission` and the IDE.
#pragma once

#include "engine/conditions/mission.h"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ofs {

// $XDG_DATA_HOME/ofs/progress.json, or ~/.local/share/ofs/progress.json.
std::filesystem::path progressFile();
struct MissionRecord {
    bool passed = false;
    std::map<std::string, double> best; // per score name, the best value so far
};
// The progress file's missions (none when it is missing or unreadable).
std::map<std::string, MissionRecord>
readProgress(const std::filesystem::path& file = progressFile());
// Marks `mission` passed with these scores, keeping each score's best. False when the file
// cannot be written.
bool recordPass(const Mission& mission, const std::vector<std::optional<double>>& scores,
                const std::filesystem::path& file = progressFile());

} // namespace ofs
