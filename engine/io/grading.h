// SPDX-License-Identifier: GPL-3.0-or-later
// Grading a class (`ofs-cli grade`, docs/missions.md): each file, a program or a recording,
// flown against one mission into one row, in parallel on every core given, each row the same
// whatever the number of cores (every flight is its own deterministic Simulation).
// The student's progress (which missions they have passed) is engine/io/progress.h.
#pragma once

#include "engine/conditions/mission.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ofs {

struct GradeRow {
    std::string file;
    // "passed", "failed", "assembly-error", "fault", "replay-diverged", "wrong-conditions"
    // (a recording flown in another scenario or at another clock), "file-error"
    std::string status;
    std::string reason;                                  // one line; empty when passed
    std::vector<std::optional<double>> objectiveTimes_s; // per objective, when met
    std::vector<std::optional<double>> scores;           // per score, when passed
    std::vector<std::string> inputs{}; // the files it read besides `file` (its includes)
};

// One file: a recording when its name ends in .ofsflight (replayed and checked, its digests
// with or without the mission's part as it was recorded), else a program's source.
GradeRow gradeFile(const std::shared_ptr<const Mission>& mission, const std::string& file,
                   const std::filesystem::path& presetDir);
// A program's source, as if read from `file` (its includes beside it), flown against the
// mission: `ofs-cli missions --check` flies a do-nothing program with it.
GradeRow gradeSource(const std::shared_ptr<const Mission>& mission, const std::string& file,
                     const std::string& source);
// Every file, on up to `threads` threads; rows in the order of `files`.
std::vector<GradeRow> gradeFiles(const std::shared_ptr<const Mission>& mission,
                                 const std::vector<std::string>& files,
                                 const std::filesystem::path& presetDir, unsigned threads);

} // namespace ofs
