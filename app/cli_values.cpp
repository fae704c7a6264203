// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/cli_values.h"

#include <charconv>
#include <cmath>
#include <system_error>

namespace ofs::cli {

namespace {

std::string quoted(std::string_view text) {
    return "'" + std::string(text) + "'";
}

std::string formatLimit(double value) {
    char buf[32];
    const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed);
    return ec == std::errc() ? std::string(buf, end) : std::string("?");
}

} // namespace

std::string parseUnsigned(std::string_view text, std::uint64_t& out) {
    int base = 10;
    std::string_view digits = text;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
        digits.remove_prefix(2);
        base = 16;
    }
    // from_chars alone would accept a '-' for signed types only, but says nothing of '+'.
    if (digits.empty() || digits[0] == '+' || digits[0] == '-')
        return "expected a whole number (decimal or 0x hex), got " + quoted(text);
    std::uint64_t value = 0;
    const auto [ptr, ec] =
        std::from_chars(digits.data(), digits.data() + digits.size(), value, base);
    if (ec == std::errc::result_out_of_range) return quoted(text) + " is too large";
    if (ec != std::errc() || ptr != digits.data() + digits.size())
        return "expected a whole number (decimal or 0x hex), got " + quoted(text);
    out = value;
    return {};
}

std::string parseReal(std::string_view text, double& out) {
    std::string_view number = text;
    if (!number.empty() && number[0] == '+') number.remove_prefix(1);
    // A second sign ("+-1") is no number; from_chars would take the '-'.
    if (number.empty() || number[0] == '+' || (text[0] == '+' && number[0] == '-'))
        return "expected a number, got " + quoted(text);
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    if (ec == std::errc::result_out_of_range) return quoted(text) + " is out of range";
    if (ec != std::errc() || ptr != number.data() + number.size() || !std::isfinite(value))
        return "expected a number, got " + quoted(text);
    out = value;
    return {};
}

std::string parseDump(std::string_view text, MemoryRange& out) {
    const auto colon = text.find(':');
    if (colon == std::string_view::npos) return "expected ADDR:LEN, e.g. 256:12";
    std::uint64_t address = 0;
    std::uint64_t length = 0;
    if (std::string error = parseUnsigned(text.substr(0, colon), address); !error.empty())
        return "ADDR: " + error;
    if (std::string error = parseUnsigned(text.substr(colon + 1), length); !error.empty())
        return "LEN: " + error;
    if (address >= vm::kMemorySize)
        return "ADDR " + std::to_string(address) + " is outside memory (0 to 65535)";
    if (length == 0) return "LEN must be at least 1";
    // Subtracting, not adding: ADDR + LEN could wrap around.
    if (length > vm::kMemorySize - address)
        return std::to_string(length) + " bytes from " + std::to_string(address) +
               " run past the end of memory (ADDR + LEN at most 65536)";
    out = {static_cast<std::uint32_t>(address), static_cast<std::uint32_t>(length)};
    return {};
}

std::string parseMaxInstructions(std::string_view text, std::uint64_t& out) {
    std::uint64_t value = 0;
    if (std::string error = parseUnsigned(text, value); !error.empty()) return error;
    if (value > kMaxInstructions)
        return quoted(text) + " is more than the flight computer can count (at most " +
               std::to_string(kMaxInstructions) + ")";
    out = value;
    return {};
}

std::string parseTMax(std::string_view text, double& out) {
    double value = 0.0;
    if (!parseReal(text, value).empty() || value <= 0.0 || value > kMaxFlightTime_s)
        return "expected seconds above 0 and at most " + formatLimit(kMaxFlightTime_s) +
               " (31 years), got " + quoted(text);
    out = value;
    return {};
}

std::string parseClock(std::string_view text, std::uint64_t& out) {
    std::uint64_t value = 0;
    if (!parseUnsigned(text, value).empty() || value < kClockMin_Hz || value > kClockMax_Hz)
        return "expected a whole number of instructions a second from " +
               std::to_string(kClockMin_Hz) + " to " + std::to_string(kClockMax_Hz) + ", got " +
               quoted(text);
    out = value;
    return {};
}

std::string parseSampleHz(std::string_view text, double& out) {
    double value = 0.0;
    // At most one sample a tick.
    const double most = static_cast<double>(kTicksPerSecond);
    if (!parseReal(text, value).empty() || value <= 0.0 || value > most)
        return "expected samples a second above 0 and at most " + formatLimit(most) + ", got " +
               quoted(text);
    out = value;
    return {};
}

} // namespace ofs::cli
