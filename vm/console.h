// SPDX-License-Identifier: GPL-3.0-or-later
// The console's rules shared by every host of the machine: how much text one `out` prints, and
// how printed text becomes lines (the engine's flight and `ofs-cli exec` both split it here, so
// their lines cannot disagree).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace ofs::vm {

// `out` prints at most this many bytes of its text; a text without a NUL in them is cut there.
inline constexpr std::uint32_t kMaxOutBytes = 256;
// A line that grows this long without a newline is ended there, and the rest starts the next
// one: a program printing numbers in a loop with no newline cannot grow one line without bound.
inline constexpr std::size_t kMaxConsoleLineBytes = 512;

// A host keeps the first this many lines of a run and counts the rest (about 27 MB at the
// longest lines; a program printing every 4 ms tick fills it in 200 s).
inline constexpr std::size_t kMaxKeptConsoleLines = 50000;

// Appends `text` to the line being printed, `pending`. Each line it completes (at a newline
// byte, which is not part of the line, or at kMaxConsoleLineBytes) is handed to `complete` as a
// std::string, in order; what follows the last newline stays in `pending`.
template <typename Complete>
void splitConsoleText(std::string& pending, std::string_view text, Complete&& complete) {
    while (!text.empty()) {
        const std::size_t room = kMaxConsoleLineBytes - pending.size();
        const std::size_t newline = text.substr(0, room + 1).find('\n');
        if (newline != std::string_view::npos) {
            pending.append(text.substr(0, newline));
            text.remove_prefix(newline + 1);
        } else if (text.size() >= room) {
            pending.append(text.substr(0, room));
            text.remove_prefix(room);
        } else {
            pending.append(text);
            return;
        }
        std::string line;
        line.swap(pending);
        complete(std::move(line));
    }
}

} // namespace ofs::vm
