// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace ofs::vm {

// A file's text as lines: one string and where each line ends, so that a file of short lines costs
// a few bytes a line rather than a std::string each (32 bytes before its text). Lines are read as
// string_views into the one string; a line's '\r' before its '\n' is not kept.
class SourceLines {
public:
    SourceLines() = default;
    // Split at '\n'; a last '\n' ends the last line (it starts no empty one), so "" has no lines.
    static SourceLines split(std::string_view text);

    [[nodiscard]] std::size_t size() const { return ends_.size(); }
    [[nodiscard]] bool empty() const { return ends_.empty(); }
    [[nodiscard]] std::string_view operator[](std::size_t i) const {
        const std::size_t start = i == 0 ? 0 : ends_[i - 1];
        return std::string_view(text_.data() + start, ends_[i] - start);
    }
    [[nodiscard]] std::string_view back() const { return (*this)[size() - 1]; }
    void push_back(std::string_view line);
    // The lines joined again, each ended by '\n'.
    [[nodiscard]] std::string joined() const;
    bool operator==(const SourceLines& other) const = default;

    class const_iterator {
    public:
        using iterator_category = std::random_access_iterator_tag;
        using value_type = std::string_view;
        using difference_type = std::ptrdiff_t;
        using pointer = void;
        using reference = std::string_view;
        const_iterator() = default;
        const_iterator(const SourceLines* lines, std::size_t i) : lines_(lines), i_(i) {}
        std::string_view operator*() const { return (*lines_)[i_]; }
        const_iterator& operator++() { return ++i_, *this; }
        const_iterator operator++(int) { return {lines_, i_++}; }
        difference_type operator-(const const_iterator& o) const {
            return static_cast<difference_type>(i_) - static_cast<difference_type>(o.i_);
        }
        bool operator==(const const_iterator& o) const { return i_ == o.i_; }

    private:
        const SourceLines* lines_ = nullptr;
        std::size_t i_ = 0;
    };
    [[nodiscard]] const_iterator begin() const { return {this, 0}; }
    [[nodiscard]] const_iterator end() const { return {this, size()}; }

private:
    // The lines back to back, without their ends. A vector, not a string: the assembler's tokens
    // view into it while the program's list of included files grows, and a vector's elements stay
    // where they are when it is moved (a short string's would not).
    std::vector<char> text_;
    std::vector<std::uint32_t> ends_; // one past each line's last character in text_
};

} // namespace ofs::vm
