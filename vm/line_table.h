// SPDX-License-Identifier: GPL-3.0-or-later
// Where a line of the assembled text comes from. Inside the assembler a line is numbered across
// all files in the order they are read (so that sorting diagnostics sorts them as the program
// reads); finish() turns every number back into a file and its own line. One entry a stretch of
// a file read without an include between, so that a line costs no memory of its own.
#pragma once

#include <algorithm>
#include <vector>

namespace ofs::vm {

struct LineRef {
    int file = 0;
    int line = 0;
};

class LineTable {
public:
    // Numbers the next line read, line `local` of `file`; `newRun` at a file's first line and
    // after an include, where the stretch of the file breaks.
    int add(int file, int local, bool newRun) {
        const int line = ++count_;
        if (newRun) runs_.push_back(Run{line, file, local});
        return line;
    }
    // The file and line of line `line` (numbered across all files).
    [[nodiscard]] LineRef refOf(int line) const {
        const auto run = std::upper_bound(runs_.begin(), runs_.end(), line,
                                          [](int l, const Run& r) { return l < r.first; });
        if (run == runs_.begin()) return {};
        const Run& r = *(run - 1);
        return LineRef{r.file, r.firstLocal + (line - r.first)};
    }

private:
    struct Run {
        int first = 0; // the first line of the run, numbered from 1 across all files
        int file = 0;
        int firstLocal = 0; // its number in its file
    };
    std::vector<Run> runs_; // sorted by first
    int count_ = 0;
};

} // namespace ofs::vm
