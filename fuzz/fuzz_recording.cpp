// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary text as a `.ofsflight` recording: parseRecording, then the scenario and programs it
// embeds, must each either succeed or throw their documented error (RecordingError,
// ScenarioError). What parses must write back to JSON that parses to the same recording, and
// the start of its flight (a few hundred ticks, inputs and re-flies at their ticks) must run
// without harm; the whole flight is not flown, since a recording may be hours long.
#include "engine/io/recording.h"
#include "engine/io/scenario_file.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

namespace {

constexpr std::uint64_t kMaxTicks = 200;
constexpr std::uint64_t kMaxClock_Hz = 1'000'000; // a slow input is no finding of the parser

bool sameRecording(const ofs::Recording& a, const ofs::Recording& b) {
    const auto sameInputs = [&] {
        return std::equal(a.inputs.begin(), a.inputs.end(), b.inputs.begin(), b.inputs.end(),
                          [](const ofs::HostInput& x, const ofs::HostInput& y) {
                              return x.tick == y.tick && x.code == y.code &&
                                     std::memcmp(&x.value, &y.value, sizeof x.value) == 0;
                          });
    };
    const auto samePrograms = [&] {
        return std::equal(
            a.programs.begin(), a.programs.end(), b.programs.begin(), b.programs.end(),
            [](const ofs::RecordedProgram& x, const ofs::RecordedProgram& y) {
                return x.fromTick == y.fromTick && x.file == y.file && x.text == y.text;
            });
    };
    return a.build == b.build && a.scenario.source == b.scenario.source &&
           a.scenario.fileText == b.scenario.fileText &&
           a.scenario.clock_Hz == b.scenario.clock_Hz &&
           std::memcmp(&a.scenario.tMax_s, &b.scenario.tMax_s, sizeof(double)) == 0 &&
           a.until == b.until && samePrograms() && sameInputs() &&
           a.checkpointTicks == b.checkpointTicks && a.checkpoints == b.checkpoints &&
           a.endTick == b.endTick && a.endDigest == b.endDigest;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ofs::Recording recording;
    try {
        recording = ofs::parseRecording(text, "fuzz.ofsflight");
    } catch (const ofs::RecordingError&) {
        return 0;
    }
    try {
        if (!sameRecording(ofs::parseRecording(ofs::toJson(recording), "again.ofsflight"),
                           recording))
            std::abort();
    } catch (const ofs::RecordingError&) {
        std::abort(); // what toJson writes must read back
    }
    (void)ofs::recordedOptions(recording);

    ofs::Scenario scenario;
    std::vector<std::shared_ptr<const ofs::vm::Program>> programs;
    try {
        scenario = ofs::recordedScenario(recording.scenario, OFS_FUZZ_PRESET_DIR);
        programs = ofs::assemblePrograms(recording);
    } catch (const ofs::ScenarioError&) {
        return 0;
    } catch (const ofs::RecordingError&) {
        return 0;
    }
    if (programs.size() != recording.programs.size()) std::abort();

    scenario.clock_Hz = std::min(scenario.clock_Hz, kMaxClock_Hz);
    ofs::Simulation simulation(scenario, programs.front(), ofs::recordedTelemetryBase(recording));
    ofs::ReplayObserver replay(recording, programs, nullptr);
    const std::uint64_t ticks = std::min(kMaxTicks, recording.endTick);
    while (simulation.tickCount() < ticks && !simulation.finished()) {
        replay.beforeTick(simulation);
        simulation.run(1);
    }
    (void)replay.finish(simulation);
    return 0;
}
