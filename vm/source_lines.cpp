// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/source_lines.h"

#include <algorithm>

namespace ofs::vm {

SourceLines SourceLines::split(std::string_view text) {
    SourceLines lines;
    // Exactly: growing by doubling would hold up to three times the table while it moves.
    lines.ends_.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
    lines.text_.reserve(text.size());
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        std::string_view line = text.substr(start, end - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        start = end + 1;
    }
    return lines;
}

void SourceLines::push_back(std::string_view line) {
    text_.insert(text_.end(), line.begin(), line.end());
    ends_.push_back(static_cast<std::uint32_t>(text_.size()));
}

std::string SourceLines::joined() const {
    std::string out;
    out.reserve(text_.size() + ends_.size());
    for (std::string_view line : *this)
        out.append(line).push_back('\n');
    return out;
}

} // namespace ofs::vm
