// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/include_files.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#ifndef OFS_SOURCE_DIR
#define OFS_SOURCE_DIR "."
#endif

namespace ofs::vm {

namespace fs = std::filesystem;

const std::string_view kOutsideFolders =
    "it is outside the program's folder and the library, where a graded program's includes "
    "must be";

namespace {

// The folders an include is looked for in, in order: the including file's, then the library's.
template <typename Dir>
std::vector<fs::path> candidates(std::string_view name, std::string_view from,
                                 const std::vector<Dir>& libraryDirs) {
    const fs::path wanted{std::string(name)};
    if (wanted.is_absolute()) return {wanted.lexically_normal()};
    std::vector<fs::path> out;
    out.push_back((fs::path(std::string(from)).parent_path() / wanted).lexically_normal());
    for (const Dir& dir : libraryDirs)
        out.push_back((fs::path(dir) / wanted).lexically_normal());
    return out;
}

template <typename Dir>
std::string notFound(std::string_view from, const std::vector<Dir>& libraryDirs) {
    std::string where = fs::path(std::string(from)).parent_path().string();
    std::string out = "no such file (looked in " + (where.empty() ? std::string(".") : where);
    for (const Dir& dir : libraryDirs)
        out += ", " + fs::path(dir).string();
    return out + ")";
}

IncludeLookup failed(std::string error) {
    IncludeLookup lookup;
    lookup.error = std::move(error);
    return lookup;
}

// Reads a regular file whole, at most kMaxIncludeBytes. O_NONBLOCK and the fstat() before
// reading: what the path names may have changed since it was looked at (a FIFO would block the
// open, /proc/kmsg the read).
IncludeLookup readFile(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
    if (fd < 0) return failed("cannot read " + path.string() + ": " + std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat status {};
    if (::fstat(fd, &status) != 0 || !S_ISREG(status.st_mode))
        return failed(path.string() + " is not a regular file");
    IncludeLookup lookup;
    std::string& text = lookup.text;
    char chunk[65536];
    for (;;) {
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
            return failed("cannot read " + path.string() + ": it has nothing to read yet");
        if (n < 0) return failed("cannot read " + path.string() + ": " + std::strerror(errno));
        if (n == 0) break;
        text.append(chunk, static_cast<std::size_t>(n));
        if (text.size() > kMaxIncludeBytes)
            return failed(path.string() + " is larger than " +
                          std::to_string(kMaxIncludeBytes >> 20) + " MiB");
    }
    lookup.found = true;
    lookup.path = path.string();
    std::error_code error;
    const fs::path canonical = fs::weakly_canonical(path, error);
    lookup.identity = error ? lookup.path : canonical.string();
    return lookup;
}

IncludeLookup lookOnDisk(std::string_view name, std::string_view from,
                         const std::vector<fs::path>& libraryDirs) {
    std::string problem;
    for (const fs::path& path : candidates(name, from, libraryDirs)) {
        std::error_code error;
        const fs::file_status status = fs::status(path, error);
        if (error == std::errc::too_many_symbolic_link_levels) {
            if (problem.empty())
                problem = path.string() + " is a loop of symbolic links (too many levels of links)";
            continue;
        }
        if (error || !fs::exists(status)) continue;
        if (fs::is_regular_file(status)) return readFile(path);
        if (problem.empty())
            problem = path.string() +
                      (fs::is_directory(status) ? " is a directory" : " is not a regular file");
    }
    return failed(problem.empty() ? notFound(from, libraryDirs) : problem);
}

IncludeLookup lookInMemory(std::string_view name, std::string_view from,
                           const std::map<std::string, std::string>& files,
                           const std::vector<std::string>& libraryDirs) {
    std::string problem;
    for (const fs::path& path : candidates(name, from, libraryDirs)) {
        const std::string key = path.generic_string();
        if (const auto it = files.find(key); it != files.end()) {
            IncludeLookup lookup;
            lookup.found = true;
            lookup.path = key;
            lookup.text = it->second;
            return lookup;
        }
        const auto below = files.lower_bound(key + "/");
        if (problem.empty() && below != files.end() && below->first.starts_with(key + "/"))
            problem = key + " is a directory";
    }
    return failed(problem.empty() ? notFound(from, libraryDirs) : problem);
}

// True when `path` is `root` or inside it (both canonical).
bool within(const fs::path& path, const fs::path& root) {
    const fs::path relative = path.lexically_relative(root);
    return !relative.empty() && *relative.begin() != "..";
}

fs::path canonicalOr(const fs::path& path) {
    std::error_code error;
    fs::path canonical = fs::weakly_canonical(fs::absolute(path, error), error);
    return error ? fs::absolute(path, error).lexically_normal() : canonical;
}

IncludeLookup lookConfined(std::string_view name, std::string_view from,
                           const std::vector<fs::path>& roots,
                           const std::vector<fs::path>& libraryDirs) {
    const fs::path wanted{std::string(name)};
    const auto outside = [&] { return failed(std::string(kOutsideFolders)); };
    if (wanted.is_absolute()) return outside();
    for (const fs::path& part : wanted)
        if (part == "..") return outside();
    std::string problem;
    for (const fs::path& path : candidates(name, from, libraryDirs)) {
        std::error_code error;
        const fs::file_status status = fs::status(path, error);
        if (error || !fs::exists(status)) continue;
        const fs::path real = canonicalOr(path);
        bool inside = false;
        for (const fs::path& root : roots)
            inside = inside || within(real, root);
        if (!inside) return outside(); // a symlink out of the folder
        if (fs::is_regular_file(status)) return readFile(path);
        if (problem.empty())
            problem = path.string() +
                      (fs::is_directory(status) ? " is a directory" : " is not a regular file");
    }
    return failed(problem.empty() ? notFound(from, libraryDirs) : problem);
}

} // namespace

IncludeResolver confinedDiskIncludes(const fs::path& folder, std::vector<fs::path> libraryDirs) {
    std::vector<fs::path> roots{canonicalOr(folder.empty() ? fs::path(".") : folder)};
    for (const fs::path& dir : libraryDirs)
        roots.push_back(canonicalOr(dir));
    return [roots = std::move(roots), dirs = std::move(libraryDirs)](std::string_view name,
                                                                     std::string_view from) {
        return lookConfined(name, from, roots, dirs);
    };
}

AssembleOptions confinedFileOptions(const fs::path& path, std::vector<fs::path> libraryDirs) {
    AssembleOptions options = fileOptions(path, {});
    options.library = inLibraryDir(path, libraryDirs);
    options.resolver = confinedDiskIncludes(path.parent_path(), std::move(libraryDirs));
    return options;
}

IncludeResolver diskIncludes(std::vector<fs::path> libraryDirs) {
    return [dirs = std::move(libraryDirs)](std::string_view name, std::string_view from) {
        return lookOnDisk(name, from, dirs);
    };
}

IncludeResolver memoryIncludes(std::map<std::string, std::string> files,
                               std::vector<std::string> libraryDirs) {
    return [files = std::move(files), dirs = std::move(libraryDirs)](std::string_view name,
                                                                     std::string_view from) {
        return lookInMemory(name, from, files, dirs);
    };
}

fs::path shippedLibraryDir() {
    if (const char* env = std::getenv("OFS_PROGRAMS_DIR"); env && *env)
        return fs::path(env) / "lib";
    std::error_code error;
    const fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        const fs::path installed = exe.parent_path() / ".." / "share" / "ofs" / "programs" / "lib";
        if (fs::is_directory(installed, error)) return installed.lexically_normal();
    }
    return fs::path(OFS_SOURCE_DIR) / "programs" / "lib";
}

bool inLibraryDir(const fs::path& path, const std::vector<fs::path>& libraryDirs) {
    const fs::path folder =
        canonicalOr(path.parent_path().empty() ? fs::path(".") : path.parent_path());
    return std::any_of(libraryDirs.begin(), libraryDirs.end(),
                       [&](const fs::path& dir) { return canonicalOr(dir) == folder; });
}

AssembleOptions fileOptions(const fs::path& path, std::vector<fs::path> libraryDirs) {
    AssembleOptions options;
    options.library = inLibraryDir(path, libraryDirs);
    options.fileName = path.string();
    std::error_code error;
    const fs::path canonical = fs::weakly_canonical(path, error);
    options.fileIdentity = error ? options.fileName : canonical.string();
    options.resolver = diskIncludes(std::move(libraryDirs));
    return options;
}

} // namespace ofs::vm
