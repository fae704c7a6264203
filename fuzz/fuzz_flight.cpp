// SPDX-License-Identifier: GPL-3.0-or-later
// A whole short flight from fuzzed parts: a scenario and a program image. Whatever the program
// does to the rocket (any thrust, any attitude, in any scenario the parser accepts) the flight
// must run without crashing or undefined behaviour, and stay deterministic: a copy flies on bit
// for bit as the original, and a fork made on the way, flown in other slices of the same ticks,
// reaches the same state as the flight it was forked from.
//
// Input: LENGTH (2 bytes, little-endian; its top bit also checks a full copy) SCENARIO (LENGTH
// bytes of JSON) IMAGE (the rest). A scenario that does not parse is replaced by the default
// one, so a program alone still flies. An image of odd length flies with the legacy memory map
// (vm::kLegacyTelemetryBase, the recordings made before the telemetry block grew), so that its
// copies and forks are checked to keep it.
#include "engine/flight/simulation.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string_view>

namespace {

// Short flights at a modest clock keep each input to milliseconds: ~4000 instructions a tick.
constexpr std::uint64_t kMaxClock_Hz = 1'000'000;
constexpr std::uint64_t kTicks = 300;
constexpr double kMaxTime_s = 2.0;

bool sameVector(const glm::dvec3& a, const glm::dvec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameFlight(const ofs::Simulation& a, const ofs::Simulation& b) {
    return a.tickCount() == b.tickCount() && a.finished() == b.finished() &&
           a.telemetryBase() == b.telemetryBase() &&
           a.machine().registers() == b.machine().registers() &&
           a.machine().state() == b.machine().state() &&
           a.machine().instructionCount() == b.machine().instructionCount() &&
           std::ranges::equal(a.machine().memory(), b.machine().memory()) &&
           sameVector(a.rocket().position_m, b.rocket().position_m) &&
           sameVector(a.rocket().velocity_mps, b.rocket().velocity_mps) &&
           a.bus().log().size() == b.bus().log().size();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 2) return 0;
    // Every Simulation builds a Bullet world, which costs more than the flight itself: the
    // full copy, a third one, is checked only when the length's top bit asks for it.
    const bool checkCopy = data[1] & 0x80;
    const std::size_t scenarioSize =
        std::min<std::size_t>(data[0] | (data[1] & 0x7F) << 8, size - 2);
    const std::string_view json(reinterpret_cast<const char*>(data + 2), scenarioSize);
    const std::span<const std::uint8_t> image(data + 2 + scenarioSize, size - 2 - scenarioSize);

    ofs::Scenario scenario;
    if (!json.empty()) {
        try {
            scenario = ofs::parseScenario(json, "fuzz.json", OFS_FUZZ_PRESET_DIR);
        } catch (const ofs::ScenarioError&) {
            scenario = ofs::Scenario{};
        }
    }
    scenario.clock_Hz = std::clamp(scenario.clock_Hz, ofs::kMinClock_Hz, kMaxClock_Hz);
    scenario.tMax_s = std::min(scenario.tMax_s, kMaxTime_s);

    ofs::Simulation simulation(scenario, image,
                               image.size() % 2 ? ofs::vm::kLegacyTelemetryBase
                                                : ofs::vm::kTelemetryBase);
    const std::uint64_t half = kTicks / 2;
    if (checkCopy) {
        ofs::Simulation copy = simulation;
        simulation.run(half);
        copy.run(half);
        // A copy is the same flight, history included, so the digests agree too.
        if (simulation.digest() != copy.digest() || !sameFlight(simulation, copy)) std::abort();
    } else {
        simulation.run(half);
    }

    // The fork flies the rest in uneven slices, the original in one go.
    ofs::Simulation fork = simulation.fork();
    simulation.run(kTicks - half);
    for (std::uint64_t done = 0, step = 1; done < kTicks - half; done += step, step = step * 2 + 1)
        fork.run(std::min(step, kTicks - half - done));
    if (!sameFlight(simulation, fork)) std::abort();
    (void)simulation.readout();
    (void)simulation.elements();
    (void)simulation.mass_kg();
    return 0;
}
