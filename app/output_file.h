// SPDX-License-Identifier: GPL-3.0-or-later
// Every file ofs-cli writes goes through here, so that an output never destroys the user's work:
//
// - Before a command starts working, OutputCheck looks at all its outputs at once: none may be
//   one of its inputs or another output (compared by device and inode, so a symlink or a hard
//   link is caught; outputs that do not exist yet by their absolute path), at most one may be
//   standard output, and each must be writable (not a directory, its folder there and writable).
// - OutputFile writes a unique temporary file beside the target, fsyncs it and renames it over
//   the target only when everything is written: a reader sees the old file or the new one, never
//   half of one, and two runs writing the same file cannot mix their bytes. A run ended by a
//   signal (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGUSR1, SIGXCPU, … every one whose
//   default action ends the process, but the faults and SIGKILL) removes its temporary files.
// - A symlink is written through: the temporary file goes beside the link's final target and
//   replaces that, so the link stays a link. Paths under /dev and /proc (/dev/null, /dev/stdout)
//   and targets that are no regular file (a FIFO) are written directly, never replaced.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::vm {
struct Program;
}

namespace ofs::cli {

class OutputCheck {
public:
    // A file the command reads. One that does not exist cannot be overwritten and is skipped.
    void input(std::string path);
    // Every file the program's includes read.
    void inputs(const vm::Program& program);
    // An output, named by its option ("-o", "--csv") for messages; "-" is standard output.
    void output(std::string option, std::string path);
    // 0 when every output may be written; otherwise, after saying why on stderr, kUsage (an
    // output is an input or another output) or kFileError (it cannot be written).
    [[nodiscard]] int check() const;

private:
    struct Output {
        std::string option;
        std::string path;
    };
    std::vector<std::string> inputs_;
    std::vector<Output> outputs_;
};

class OutputFile {
public:
    explicit OutputFile(std::string path); // "-" is standard output
    ~OutputFile();                         // removes the temporary file unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Creates the temporary file. False, after saying why, when it cannot be.
    bool open();
    // Buffered; an error is remembered and reported by commit().
    void write(std::string_view data);
    // Everything flushed and synced, then the temporary file renamed over the target. False,
    // after saying why, when any of it failed (the target is then left as it was).
    bool commit();

private:
    struct State;
    std::unique_ptr<State> state_;
};

// open(), write(data) and commit() in one.
bool writeOutput(const std::string& path, std::string_view data);

} // namespace ofs::cli
