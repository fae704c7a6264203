// SPDX-License-Identifier: GPL-3.0-or-later
// The student's progress: which missions they have passed and their best scores, in their
// data folder ($XDG_DATA_HOME/ofs/progress.json), written by `ofs-cli run --mission` and the IDE.
//
// Nothing in it may be lost: every pass is a read-merge-write under a lock (flock on
// progress.json.lock, so that parallel runs each add theirs), written atomically (a unique
// temporary file, fsynced, renamed over the old one: a full disk leaves the old file as it
// was), and a file that cannot be understood is never overwritten: a damaged one is kept
// aside as progress.json.damaged-<time> (and said so), one that cannot be read at all (no
// permission, not a regular file) stops the write.
#pragma once

#include "engine/conditions/mission.h"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

// $XDG_DATA_HOME/ofs/progress.json, or ~/.local/share/ofs/progress.json.
std::filesystem::path progressFile();
// The largest progress file read (some 60 bytes a mission).
inline constexpr std::size_t kMaxProgressBytes = std::size_t{1} << 20;

struct MissionRecord {
    bool passed = false;
    std::map<std::string, double> best; // per score name, the best value so far
};

// What reading the progress file found.
struct ProgressRead {
    std::map<std::string, MissionRecord> missions; // every entry that could be read
    // Empty when the file is missing (no progress yet) or was read whole; else why not:
    // "cannot read …: Permission denied", "… is larger than 1 MiB", "…: invalid JSON: …",
    // "…: missions.lift-off.passed: expected true or false, got "yes"".
    std::string problem;
    // The file is there and readable but its content is wrong: it may be kept aside and
    // replaced. False for a file that cannot be read at all, which is never replaced.
    bool damaged = false;
};
ProgressRead loadProgress(const std::filesystem::path& file = progressFile());

// The missions loadProgress() could read (none when the file is missing or unreadable).
std::map<std::string, MissionRecord>
readProgress(const std::filesystem::path& file = progressFile());

// Writes `text` as the whole new content of `file`: empty when done, else why not.
using ProgressWriter =
    std::function<std::string(const std::filesystem::path& file, std::string_view text)>;
// The writer recordPass uses: a unique temporary file beside `file` (mkstemp: O_EXCL, so a
// planted symlink is never followed), every byte written and fsynced, the close checked, then
// renamed over `file`. On any failure the temporary file is removed and `file` is as it was.
std::string writeFileAtomically(const std::filesystem::path& file, std::string_view text);

// What recordPass did.
struct PassRecorded {
    std::string error;  // empty: the pass is kept
    std::string notice; // a damaged file kept aside: where, and why it was damaged
    [[nodiscard]] bool ok() const { return error.empty(); }
};

// Marks `mission` passed with these scores, keeping each score's best, merged into the file
// as it is now (under its lock). `write` is for the tests (a full disk).
PassRecorded recordPass(const Mission& mission, const std::vector<std::optional<double>>& scores,
                        const std::filesystem::path& file = progressFile(),
                        const ProgressWriter& write = writeFileAtomically);

} // namespace ofs
