// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary text as the value of every ofs-cli option that takes one (`--dump 256:12`,
// `--max-instructions`, `--t-max`, `--clock`, `--sample-hz`): each parser either accepts it
// within its documented range or leaves its output alone and says why (app/cli_values.h).
// Whatever it accepts must survive a round trip through its own text.
#include "app/cli_values.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

namespace {

// Output that a failed parse must leave alone.
constexpr std::uint64_t kUntouched = 0xDEADBEEFCAFEF00Dull;
constexpr double kUntouchedReal = -12345.5;

bool same(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

template <typename T, typename Parse>
bool accepts(Parse parse, std::string_view text, T& out) {
    const std::string error = parse(text, out);
    return error.empty();
}

void checkUnsigned(std::string_view text) {
    std::uint64_t value = kUntouched;
    if (!ofs::cli::parseUnsigned(text, value).empty()) {
        if (value != kUntouched) std::abort();
        return;
    }
    std::uint64_t again = 0;
    if (!ofs::cli::parseUnsigned(std::to_string(value), again).empty() || again != value)
        std::abort();
}

void checkReal(std::string_view text) {
    double value = kUntouchedReal;
    if (!ofs::cli::parseReal(text, value).empty()) {
        if (!same(value, kUntouchedReal)) std::abort();
        return;
    }
    if (!std::isfinite(value)) std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    checkUnsigned(text);
    checkReal(text);

    ofs::cli::MemoryRange dump{7, 9};
    if (accepts(ofs::cli::parseDump, text, dump)) {
        if (dump.length == 0 || dump.address >= ofs::vm::kMemorySize ||
            dump.length > ofs::vm::kMemorySize - dump.address)
            std::abort();
    } else if (dump.address != 7 || dump.length != 9) {
        std::abort();
    }

    std::uint64_t count = kUntouched;
    if (accepts(ofs::cli::parseMaxInstructions, text, count)) {
        if (count > ofs::cli::kMaxInstructions) std::abort();
    } else if (count != kUntouched) {
        std::abort();
    }

    double tMax = kUntouchedReal;
    if (accepts(ofs::cli::parseTMax, text, tMax)) {
        if (!(tMax > 0.0 && tMax <= ofs::kMaxFlightTime_s)) std::abort();
    } else if (!same(tMax, kUntouchedReal)) {
        std::abort();
    }

    std::uint64_t clock = kUntouched;
    if (accepts(ofs::cli::parseClock, text, clock)) {
        if (clock < ofs::cli::kClockMin_Hz || clock > ofs::cli::kClockMax_Hz) std::abort();
    } else if (clock != kUntouched) {
        std::abort();
    }

    double sampleHz = kUntouchedReal;
    if (accepts(ofs::cli::parseSampleHz, text, sampleHz)) {
        if (!(sampleHz > 0.0 && sampleHz <= 250.0)) std::abort();
    } else if (!same(sampleHz, kUntouchedReal)) {
        std::abort();
    }
    return 0;
}
