#include "engine/io/progress.h"

#include "engine/io/mission_file.h"
#include "engine/io/resources.h"

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

namespace ofs {

using json = nlohmann::json;

std::filesystem::path progressFile() {
    const char* xdg = std::getenv("XDG_DATA_HOME");
    if (xdg && *xdg) return std::filesystem::path(xdg) / "ofs" / "progress.json";
    const char* home = std::getenv("HOME");
    return std::filesystem::path(home && *home ? home : ".") / ".local" / "share" / "ofs" /
           "progress.json";
}

std::map<std::string, MissionRecord> readProgress(const std::filesystem::path& file) {
    std::map<std::string, MissionRecord> out;
    try {
        const json doc = parseJsonText(readFileText(file, kMaxMissionBytes), 8);
        if (!doc.is_object() || !doc.contains("missions") || !doc["missions"].is_object())
            return out;
        for (const auto& [id, entry] : doc["missions"].items()) {
            if (!entry.is_object()) continue;
            MissionRecord record;
            record.passed = entry.value("passed", false);
            if (entry.contains("best") && entry["best"].is_object())
                for (const auto& [name, value] : entry["best"].items())
                    if (value.is_number()) record.best[name] = value.get<double>();
            out[id] = record;
        }
    } catch (const std::exception&) {
        // A missing or damaged file is no progress yet, not an error.
    }
    return out;
}

bool recordPass(const Mission& mission, const std::vector<std::optional<double>>& scores,
                const std::filesystem::path& file) {
    std::map<std::string, MissionRecord> all = readProgress(file);
    MissionRecord& record = all[mission.id];
    record.passed = true;
    for (std::size_t i = 0; i < mission.scores.size() && i < scores.size(); ++i) {
        if (!scores[i]) continue;
        const std::string name(scoreMeasureName(mission.scores[i].measure));
        const auto old = record.best.find(name);
        const bool better = old == record.best.end() ||
                            (mission.scores[i].higherIsBetter ? *scores[i] > old->second
                                                              : *scores[i] < old->second);
        if (better) record.best[name] = *scores[i];
    }
    json missions = json::object();
    for (const auto& [id, r] : all) {
        json best = json::object();
        for (const auto& [name, value] : r.best)
            best[name] = value;
        missions[id] = {{"passed", r.passed}, {"best", best}};
    }
    std::error_code error;
    std::filesystem::create_directories(file.parent_path(), error);
    const std::filesystem::path temporary = file.string() + ".tmp";
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << json{{"missions", missions}}.dump(1) << "\n";
        if (!out) return false;
    }
    std::filesystem::rename(temporary, file, error);
    return !error;
}

} // namespace ofs
