// SPDX-License-Identifier: GPL-3.0-or-later
// Where `include "NAME"` finds its file (the assembler only asks, through an IncludeResolver):
// on disk, relative to the including file and then in the library folders; or in memory, for
// tests, the fuzzer and a recording's own copies of the files.
#pragma once

#include "vm/assembler.h"

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ofs::vm {

// The largest file an include reads (a program's source is a few pages).
inline constexpr std::size_t kMaxIncludeBytes = std::size_t{16} << 20;

// Looks NAME up relative to the including file's folder, then in each of `libraryDirs` in
// turn. A directory, a device or a file too large is an error naming it; a missing file names
// the folders it was looked for in.
IncludeResolver diskIncludes(std::vector<std::filesystem::path> libraryDirs);

// The same lookup over `files` (path -> text; paths as the lookup forms them, '/'-separated
// and lexically normal): a path that is a prefix of a file's folder counts as a directory.
IncludeResolver memoryIncludes(std::map<std::string, std::string> files,
                               std::vector<std::string> libraryDirs = {"lib"});

// The shipped library folder: $OFS_PROGRAMS_DIR/lib, <executable's dir>/../share/ofs/programs/lib
// (an installed build), then the source tree's programs/lib.
std::filesystem::path shippedLibraryDir();

// The lookup of a program being graded: only files inside `folder` (the submission's) and the
// library folders, after following symlinks. A name that is absolute or has a ".." part, or
// that leads out of them, is an error naming the include, and the file is never read: a grade
// must not show the first line of /etc/passwd as an "unknown instruction".
// Its error then is exactly kOutsideFolders.
extern const std::string_view kOutsideFolders;
IncludeResolver confinedDiskIncludes(const std::filesystem::path& folder,
                                     std::vector<std::filesystem::path> libraryDirs);

// Whether the file at `path` lies directly in one of `libraryDirs` (after following symlinks).
bool inLibraryDir(const std::filesystem::path& path,
                  const std::vector<std::filesystem::path>& libraryDirs);

// Options for the program file at `path`: its name, its identity on disk, the disk lookup, and
// whether it is a library file (inLibraryDir).
AssembleOptions fileOptions(const std::filesystem::path& path,
                            std::vector<std::filesystem::path> libraryDirs = {shippedLibraryDir()});
// The same with the confined lookup (confinedDiskIncludes, the folder the file is in).
AssembleOptions confinedFileOptions(const std::filesystem::path& path,
                                    std::vector<std::filesystem::path> libraryDirs = {
                                        shippedLibraryDir()});

} // namespace ofs::vm
