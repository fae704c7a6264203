// Where the shipped resources (scenario presets, …) are found, in this order:
// the environment variable OFS_RESOURCES_DIR, <executable's dir>/../share/ofs/resources (an
// installed build), then the source tree's resources/ (a build run from where it was built).
#pragma once

#include <filesystem>

namespace ofs {

std::filesystem::path resourcesDir();
std::filesystem::path scenariosDir(); // resourcesDir() / "scenarios"

} // namespace ofs
