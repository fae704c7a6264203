// Where the shipped resources (scenario presets, …) are found, in this order:
// the environment variable OFS_RESOURCES_DIR, <executable's dir>/../share/ofs/resources (an
// installed build), then the source tree's resources/ (a build run from where it was built).
// Also the one reader of whole files (scenarios, recordings) for the engine.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ofs {

std::filesystem::path resourcesDir();
std::filesystem::path scenariosDir(); // resourcesDir() / "scenarios"

// The whole file, bytes as they are; nullopt when it cannot be read.
std::optional<std::string> readFileText(const std::filesystem::path& file);

} // namespace ofs
