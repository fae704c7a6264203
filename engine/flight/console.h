// SPDX-License-Identifier: GPL-3.0-or-later
// The flight's console: the lines the flight computer prints (out, outi, outf), each stamped with
// the simulated time of the tick that finished it (docs/design.md, "The console").
//
// What the next tick depends on, the line being printed and how many lines were finished, is
// flight state (`ConsoleState`, in LoopState: absent until the program first prints, so a flight
// that prints nothing keeps the digest it had before the console existed). The finished lines
// themselves are history, like the command log: the first kMaxKeptLines are kept, the rest only
// counted, and time travel cuts or extends them to the count a state holds.
#pragma once

#include "vm/console.h"
#include "vm/machine.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

struct ConsoleLine {
    double time_s = 0.0;
    std::string text; // the bytes printed, without the newline that ended them
};

struct ConsoleState {
    std::string pending;     // printed since the last line ended (at most vm::kMaxConsoleLineBytes)
    std::uint64_t lines = 0; // lines finished so far, kept or not
};

class ConsoleLog {
public:
    static constexpr std::size_t kMaxKeptLines = vm::kMaxKeptConsoleLines;

    // The line numbered `index` (from 0): kept while the log holds every line before it and has
    // room. A log that forgot its history (a scratch flight of time travel) keeps nothing.
    void append(std::uint64_t index, ConsoleLine line);
    // Cut to the first `lines`, or extended to them from `source`, the same flight's log
    // recorded at least that far (nullptr: only cut).
    void restorePrefix(const ConsoleLog* source, std::uint64_t lines);
    void clear() { lines_.clear(); }
    [[nodiscard]] const std::vector<ConsoleLine>& lines() const { return lines_; }

private:
    std::vector<ConsoleLine> lines_;
};

// The console of one run of the machine inside a tick: pieces of text go into `state` (created
// at the first print), lines it finishes into `log`, stamped `time_s`.
class ConsoleWriter final : public vm::ConsoleSink {
public:
    ConsoleWriter(std::optional<ConsoleState>& state, ConsoleLog& log, double time_s)
        : state_(state), log_(log), time_s_(time_s) {}
    void print(std::string_view text) override;

private:
    std::optional<ConsoleState>& state_;
    ConsoleLog& log_;
    double time_s_;
};

} // namespace ofs
