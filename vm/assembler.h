// SPDX-License-Identifier: GPL-3.0-or-later
// The two-pass assembler for the flight computer's language.
//
// It never stops at the first problem: every error and warning is collected with its line and
// column, and a hint where one helps. Besides the bytes it produces the source map and the
// symbol table that the debugger, the disassembler and the listing use.
#pragma once

#include "vm/program.h"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::vm {

// What an include lookup found for `include "NAME"`: the file, or why there is none.
struct IncludeLookup {
    bool found = false;
    std::string path;     // what messages show, and `from` for the file's own includes
    std::string identity; // the same file has the same identity (a canonical path); empty: path
    std::string text;
    std::string error; // when not found: "no such file (looked in ...)", "it is a directory"
};

// Finds the file that `include "name"` in the file `from` means (`from` is the program's
// fileName or a path an earlier lookup returned). The assembler itself never touches a disk:
// vm/include_files.h has the lookups on files and in memory.
using IncludeResolver = std::function<IncludeLookup(std::string_view name, std::string_view from)>;

struct AssembleOptions {
    std::string fileName;     // the program's path, where its includes are looked up from
    std::string fileIdentity; // as IncludeLookup::identity, for the program's own file
    IncludeResolver resolver; // none: an include is an error
    // The program's own file is a library (one of the library folders holds it): its labels
    // are routines for other programs to call, so an unused one is no warning there.
    bool library = false;
};

// Includes nest at most this deep (the program is level 1), and a program reads at most
// kMaxIncludedFiles files besides its own.
inline constexpr int kMaxIncludeDepth = 64;
inline constexpr int kMaxIncludedFiles = 1024;

Program assemble(std::string_view source);
Program assemble(std::string_view source, const AssembleOptions& options);

// The directive names (db, dw, dd, byte, equ, org, include), for highlighters and completion.
std::vector<std::string_view> directiveNames();

} // namespace ofs::vm
