// SPDX-License-Identifier: GPL-3.0-or-later
// The parsers of ofs-cli's option values (`--dump 256:12`, `--t-max 600`, …). Each is a pure
// function: it either stores the value in `out` and returns an empty string, or leaves `out`
// alone and returns what is wrong with the text, for the user. No I/O, no exceptions, no
// allocation beyond the message; they need only the standard library and two header-only
// constant tables, so a fuzzer can link this file alone.
#pragma once

#include "engine/physics/units.h"
#include "vm/memory_map.h"

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

namespace ofs::cli {

// The engine's kMinClock_Hz and kMaxClock_Hz (engine/physics/scenario.h, which needs GLM and is not
// built for the VM-only CLI); cli_run.cpp checks that they agree.
inline constexpr std::uint64_t kClockMin_Hz = 1000;
inline constexpr std::uint64_t kClockMax_Hz = 100'000'000;
// The VM counts its budget down in a signed 64-bit register.
inline constexpr std::uint64_t kMaxInstructions = std::numeric_limits<std::int64_t>::max();
inline constexpr std::uint64_t kDefaultMaxInstructions = 100'000'000;

// A whole number, decimal or 0x hex, without sign or spaces.
std::string parseUnsigned(std::string_view text, std::uint64_t& out);
// A finite decimal number ("30", "10.05", "1e3"; a leading '+' is allowed).
std::string parseReal(std::string_view text, double& out);

// `exec --dump ADDR:LEN`: LEN >= 1 bytes from ADDR, all inside the 65,536 bytes of memory.
struct MemoryRange {
    std::uint32_t address = 0;
    std::uint32_t length = 0;
};
std::string parseDump(std::string_view text, MemoryRange& out);

// `exec --max-instructions N`: 0 to kMaxInstructions.
std::string parseMaxInstructions(std::string_view text, std::uint64_t& out);
// `run --t-max SECONDS`: above 0, at most kMaxFlightTime_s.
std::string parseTMax(std::string_view text, double& out);
// `run --clock HZ`: a whole number from kClockMin_Hz to kClockMax_Hz.
std::string parseClock(std::string_view text, std::uint64_t& out);
// `run --sample-hz N`: above 0, at most one sample a tick (250).
std::string parseSampleHz(std::string_view text, double& out);

} // namespace ofs::cli
