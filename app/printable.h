// SPDX-License-Identifier: GPL-3.0-or-later
// Text from files (labels, source lines, JSON keys, file names) is echoed into ofs-cli's
// messages; a raw control character in it would be obeyed by the terminal (an ESC sequence
// can recolour, move the cursor, retitle the window). Everything ofs-cli prints as text goes
// through these first. The JSON output needs neither: nlohmann escapes it already.
#pragma once

#include <string>
#include <string_view>

namespace ofs::cli {

// Every control character but the tab written as \xHH: bytes below 0x20, 0x7F, and the C1
// controls U+0080 to U+009F as UTF-8 encodes them (C2 80 to C2 9F). Other bytes stay as they are.
std::string printable(std::string_view text);
// The same, keeping the line breaks of a multi-line text (a listing, a summary).
std::string printableLines(std::string_view text);
// A line the flight computer printed, as ofs-cli shows it: "[T+12.345] text" and a newline,
// the text made printable (it is the program's, any bytes at all).
std::string consoleLine(double t_s, std::string_view text);

} // namespace ofs::cli
