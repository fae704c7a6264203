#include "engine/resources.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ofs {

namespace {

bool hasScenarios(const std::filesystem::path& dir) {
    std::error_code error;
    return !dir.empty() && std::filesystem::is_directory(dir / "scenarios", error);
}

} // namespace

std::filesystem::path resourcesDir() {
    if (const char* env = std::getenv("OFS_RESOURCES_DIR"); env && *env) return env;
    std::error_code error;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        const std::filesystem::path installed =
            exe.parent_path() / ".." / "share" / "ofs" / "resources";
        if (hasScenarios(installed)) return installed.lexically_normal();
    }
    return std::filesystem::path(OFS_SOURCE_DIR) / "resources";
}

std::filesystem::path scenariosDir() {
    return resourcesDir() / "scenarios";
}

std::optional<std::string> readFileText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    if (!in || !(text << in.rdbuf())) return std::nullopt;
    return text.str();
}

} // namespace ofs
