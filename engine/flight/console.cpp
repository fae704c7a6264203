// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/console.h"

#include "vm/console.h"

#include <algorithm>

namespace ofs {

void ConsoleLog::append(std::uint64_t index, ConsoleLine line) {
    if (index == lines_.size() && lines_.size() < kMaxKeptLines) lines_.push_back(std::move(line));
}

void ConsoleLog::restorePrefix(const ConsoleLog* source, std::uint64_t lines) {
    const std::size_t kept =
        static_cast<std::size_t>(std::min<std::uint64_t>(lines, kMaxKeptLines));
    if (lines_.size() > kept) lines_.resize(kept);
    if (source != nullptr && source != this) {
        const std::size_t end = std::min(kept, source->lines_.size());
        for (std::size_t i = lines_.size(); i < end; ++i)
            lines_.push_back(source->lines_[i]);
    }
}

void ConsoleWriter::print(std::string_view text) {
    if (text.empty()) return;
    if (!state_) state_.emplace();
    ConsoleState& state = *state_;
    vm::splitConsoleText(state.pending, text, [&](std::string line) {
        log_.append(state.lines, ConsoleLine{time_s_, std::move(line)});
        ++state.lines;
    });
}

} // namespace ofs
