// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/printable.h"

#include <cstdio>

namespace ofs::cli {

namespace {

void appendEscaped(std::string& out, unsigned char byte) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 0x0F];
}

std::string escape(std::string_view text, bool keepNewlines) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        const bool keep = byte == '\t' || (keepNewlines && byte == '\n');
        if ((byte < 0x20 && !keep) || byte == 0x7F) {
            appendEscaped(out, byte);
        } else if (byte == 0xC2 && i + 1 < text.size() &&
                   static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                   static_cast<unsigned char>(text[i + 1]) <= 0x9F) {
            appendEscaped(out, byte);
            appendEscaped(out, static_cast<unsigned char>(text[++i]));
        } else {
            out += static_cast<char>(byte);
        }
    }
    return out;
}

} // namespace

std::string printable(std::string_view text) {
    return escape(text, false);
}

std::string printableLines(std::string_view text) {
    return escape(text, true);
}

std::string consoleLine(double t_s, std::string_view text) {
    char stamp[48];
    std::snprintf(stamp, sizeof stamp, "[T+%.3f] ", t_s);
    return stamp + printable(text) + "\n";
}

} // namespace ofs::cli
