// SPDX-License-Identifier: GPL-3.0-or-later
// Mission files (docs/missions.md): resources/missions/ID.json read and checked, every error
// naming the field; the shipped ladder. What a mission is and how it is judged is
// engine/conditions/mission.h.
#pragma once

#include "engine/conditions/mission.h"

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

class MissionError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
// The mission file itself could not be read (missing, a directory, too large, empty).
class MissionFileError : public MissionError {
public:
    using MissionError::MissionError;
};

inline constexpr std::size_t kMaxMissionBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxMissionDepth = 32; // the inline scenario nests deepest
inline constexpr std::size_t kMaxMissionHints = 8;
inline constexpr std::size_t kMaxMissionScores = 4;
inline constexpr std::size_t kMaxMissionText = 64 * 1024; // the briefing, a text or a hint

// Throws MissionError naming `sourceName` and the field ("lift-off.json: objectives[0].when:
// column 3: unknown name 'altitud'; did you mean 'altitude'?"), and nothing else whatever the
// text. Presets named by "scenario" come from `presetDir`.
Mission parseMission(std::string_view jsonText, std::string_view sourceName,
                     const std::filesystem::path& presetDir);
Mission loadMissionFile(const std::filesystem::path& file, const std::filesystem::path& presetDir);

std::filesystem::path missionsDir(); // resourcesDir() / "missions"
// The shipped ladder's ids in order (missions/ladder.json).
std::vector<std::string> missionLadder(const std::filesystem::path& dir = missionsDir());
// A mission id is letters, digits, '-' and '_'; a value ending in .json or holding a '/' is a
// file.
Mission loadMission(std::string_view idOrFile, const std::filesystem::path& presetDir,
                    const std::filesystem::path& dir = missionsDir());
// The file loadMission reads for `idOrFile` (an input no output may overwrite).
std::filesystem::path missionFilePath(std::string_view idOrFile,
                                      const std::filesystem::path& dir = missionsDir());

} // namespace ofs
