// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary text as a scenario file: parseScenario either returns a scenario the engine can
// fly or throws ScenarioError naming the field. Any other exception, a crash, a hang or a leak
// is a finding. The shipped presets are reachable through "preset", as for a user's file.
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    ofs::Scenario scenario;
    try {
        scenario = ofs::parseScenario(text, "fuzz.json", OFS_FUZZ_PRESET_DIR);
    } catch (const ofs::ScenarioError& e) {
        // Every message names the file first.
        if (std::string_view(e.what()).substr(0, 9) != "fuzz.json") std::abort();
        return 0;
    }
    // What the engine relies on of an accepted scenario (engine/physics/scenario.h).
    if (scenario.clock_Hz < ofs::kMinClock_Hz || scenario.clock_Hz > ofs::kMaxClock_Hz)
        std::abort();
    if (!(scenario.planet.radius_m > 0.0) || !std::isfinite(scenario.planet.radius_m)) std::abort();
    if (!(scenario.tMax_s > 0.0) || !std::isfinite(scenario.tMax_s)) std::abort();
    if (scenario.rocket.stages.empty() || scenario.rocket.stages.size() > ofs::kMaxStages)
        std::abort();
    for (const ofs::StageSpec& stage : scenario.rocket.stages)
        if (!(stage.tankBottom_m < stage.tankTop()) || stage.tankTop() > stage.length_m ||
            !(stage.dryMass_kg > 0.0) || stage.ispSeaLevel_s > stage.ispVacuum_s)
            std::abort();
    if (scenario.rocket.staged)
        (void)scenario.rocket.stackCentreOfMass_m(0, scenario.rocket.stages[0].propellant_kg);
    (void)ofs::gravityModelName(scenario.planet.gravity);
    (void)ofs::atmosphereModelName(scenario.atmosphere);
    (void)ofs::engineModelName(scenario.rocket.stages.front().engine);
    (void)ofs::groundModelName(scenario.ground);
    if (scenario.initialState && scenario.airStart) std::abort(); // one start at most
    if (const auto start = ofs::startInAir(scenario);
        start && (!std::isfinite(start->position_m.x) || !std::isfinite(start->velocity_mps.x)))
        std::abort();
    (void)ofs::attitudeModelName(scenario.attitude);
    (void)ofs::surfacePoint(scenario.planet.radius_m, scenario.launchSite.latitude_deg,
                            scenario.launchSite.longitude_deg);
    return 0;
}
