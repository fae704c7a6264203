// SPDX-License-Identifier: GPL-3.0-or-later
// Where the shipped resources (scenario presets, …) are found, in this order:
// the environment variable OFS_RESOURCES_DIR, <executable's dir>/../share/ofs/resources (an
// installed build), then the source tree's resources/ (a build run from where it was built).
// Also the one reader of whole files (scenarios, recordings, programs) and of JSON documents
// for the engine, both bounded: a file stops at a size cap, a document at a nesting depth, so
// that no input (an endless stream, a hostile file) can exhaust the memory or the stack.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ofs {

std::filesystem::path resourcesDir();
std::filesystem::path scenariosDir(); // resourcesDir() / "scenarios"

// The largest files read whole. A scenario is a page of JSON; a recording holds some 20 bytes
// a simulated second plus its programs; a program is source text.
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{4} << 20;
inline constexpr std::size_t kMaxRecordingBytes = std::size_t{256} << 20;
inline constexpr std::size_t kMaxProgramBytes = std::size_t{16} << 20;

// A whole file that could not be read; the message names it and why: "cannot read x.json: No
// such file or directory", "cannot read dir: it is a directory", "big.json is larger than
// 4 MiB".
class FileReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The whole file, bytes as they are (possibly none), read in chunks up to `maxBytes`. Only a
// regular file: a directory, a FIFO, a socket or a device (/dev/zero) is refused without
// waiting on it (it is opened with O_NONBLOCK and checked before a byte is read), and so is a
// file that has nothing to read yet (/proc/kmsg). Throws FileReadError.
std::string readFileText(const std::filesystem::path& file, std::size_t maxBytes);

// Why a file of this type (st_mode) is not read: "it is a FIFO (a named pipe), not a regular
// file", "it is a directory", …
std::string specialFileKind(unsigned mode);

// "4 MiB", "512 KiB", "100 bytes": a size as the messages say it.
std::string byteSizeText(std::size_t bytes);

// A JSON document that could not be read: where, and what. The message is ready to follow a
// file name: "parse error at line 1, column 5: syntax error …", "number out of range at line
// 1, column 31 (planet.radius_km): 1e400 does not fit a double", "nesting too deep at line 1,
// column 33: more than 32 levels of arrays and objects".
class JsonTextError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One JSON document, its arrays and objects nested at most `maxDepth` levels (the top level
// is the first). Never echoes more than a short piece of the text. Throws JsonTextError.
nlohmann::json parseJsonText(std::string_view text, std::size_t maxDepth);

// `text` cut to at most `maxBytes` bytes (on a UTF-8 character's boundary) with "…" when it
// was longer: what a message may echo of a value.
std::string clipText(std::string_view text, std::size_t maxBytes = 80);
// A JSON value as a message echoes it: its compact form, clipped.
std::string jsonPreview(const nlohmann::json& value);

} // namespace ofs
