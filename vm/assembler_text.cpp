// SPDX-License-Identifier: GPL-3.0-or-later
#include "vm/assembler_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>
#include <vector>

namespace ofs::vm::text {

namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}
bool isLetter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}
bool isLabelChar(char c) {
    return isLetter(c) || isDigit(c) || c == '_' || c == '.';
}

int hexValue(char c) {
    if (isDigit(c)) return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string_view stripSign(std::string_view s, bool& negative) {
    negative = false;
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) {
        negative = s.front() == '-';
        s.remove_prefix(1);
    }
    return s;
}

bool isHexPrefix(std::string_view s) {
    return s.size() >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
}

// from_chars over the whole of `s`, or nothing; it must not see a second sign.
FloatResult parseUnsignedFloat(std::string_view s) {
    FloatResult result;
    if (s.empty() || s.front() == '+' || s.front() == '-') return result;
    const bool hex = isHexPrefix(s);
    if (hex) s.remove_prefix(2);
    if (s.empty()) return result;
    const auto format = hex ? std::chars_format::hex : std::chars_format::general;
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value, format);
    if (end != s.data() + s.size()) return result;
    if (ec == std::errc::result_out_of_range) {
        result.status = NumberStatus::OutOfRange;
        return result;
    }
    if (ec != std::errc()) return result;
    result.status = NumberStatus::Ok;
    result.value = value;
    return result;
}

} // namespace

bool isBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && isBlank(s.front()))
        s.remove_prefix(1);
    while (!s.empty() && isBlank(s.back()))
        s.remove_suffix(1);
    return s;
}

std::string toLower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool isLabelName(std::string_view s) {
    if (s.empty() || isDigit(s.front())) return false;
    return std::all_of(s.begin(), s.end(), isLabelChar);
}

std::optional<RegisterToken> parseRegister(std::string_view token) {
    if (token.size() < 2) return std::nullopt;
    const char kind = static_cast<char>(std::tolower(static_cast<unsigned char>(token.front())));
    if (kind != 'r' && kind != 'f') return std::nullopt;
    RegisterToken reg{kind, 0};
    for (char c : token.substr(1)) {
        if (!isDigit(c)) return std::nullopt;
        reg.number = std::min(1000, reg.number * 10 + (c - '0'));
    }
    return reg;
}

bool looksNumeric(std::string_view token) {
    if (token.empty()) return false;
    const char c = token.front();
    if (isDigit(c) || c == '+' || c == '-') return true;
    return c == '.' && token.size() > 1 && isDigit(token[1]);
}

bool looksFloat(std::string_view token) {
    if (looksNumeric(token)) return true;
    const std::string word = toLower(token);
    return word == "inf" || word == "infinity" || word == "nan";
}

IntegerResult parseInteger(std::string_view token) {
    IntegerResult result;
    bool negative = false;
    std::string_view digits = stripSign(token, negative);
    int base = 10;
    if (isHexPrefix(digits)) {
        base = 16;
        digits.remove_prefix(2);
    }
    if (digits.empty()) return result;
    constexpr auto kLimit = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    std::uint64_t magnitude = 0;
    bool overflow = false;
    for (char c : digits) {
        const int d = base == 16 ? hexValue(c) : (isDigit(c) ? c - '0' : -1);
        if (d < 0) return result;
        if (magnitude > (kLimit - static_cast<std::uint64_t>(d)) / static_cast<std::uint64_t>(base))
            overflow = true;
        else
            magnitude =
                magnitude * static_cast<std::uint64_t>(base) + static_cast<std::uint64_t>(d);
    }
    if (overflow) {
        result.status = NumberStatus::OutOfRange;
        return result;
    }
    result.status = NumberStatus::Ok;
    result.value =
        negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
    return result;
}

FloatResult parseFloat(std::string_view token) {
    bool negative = false;
    const std::string_view body = stripSign(token, negative);
    FloatResult result = parseUnsignedFloat(body);
    // C's suffixes: 1.5f, 2.0L. A hex literal without 'p' reads its 'f' as a digit first.
    if (result.status == NumberStatus::Bad && !body.empty() &&
        std::string_view("fFlL").find(body.back()) != std::string_view::npos)
        result = parseUnsignedFloat(body.substr(0, body.size() - 1));
    if (result.status == NumberStatus::Ok && negative) result.value = -result.value;
    return result;
}

std::string formatDouble(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string out(buffer, ec == std::errc() ? end : buffer);
    if (std::all_of(out.begin(), out.end(), [](char c) { return isDigit(c) || c == '-'; }))
        out += ".0";
    return out;
}

int editDistance(std::string_view a, std::string_view b) {
    std::vector<int> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        previous[j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

int commonPrefix(std::string_view a, std::string_view b) {
    std::size_t n = 0;
    while (n < a.size() && n < b.size() && a[n] == b[n])
        ++n;
    return static_cast<int>(n);
}

bool closeEnough(int distance, std::string_view word) {
    return distance <= 2 && distance <= std::max<int>(1, static_cast<int>(word.size()) / 2);
}

std::string escapeString(std::string_view bytes) {
    std::string out;
    out.reserve(bytes.size());
    for (char ch : bytes) {
        const auto c = static_cast<unsigned char>(ch);
        switch (c) {
        case '\n':
            out += "\\n";
            break;
        case '\t':
            out += "\\t";
            break;
        case '\r':
            out += "\\r";
            break;
        case '\\':
            out += "\\\\";
            break;
        case '"':
            out += "\\\"";
            break;
        case 0:
            out += "\\0";
            break;
        default:
            if (c >= 0x20 && c < 0x7F) {
                out += ch;
            } else {
                char hex[8];
                std::snprintf(hex, sizeof hex, "\\x%02X", c);
                out += hex;
            }
        }
    }
    return out;
}

} // namespace ofs::vm::text
