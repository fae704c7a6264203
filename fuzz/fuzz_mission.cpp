// SPDX-License-Identifier: GPL-3.0-or-later
// Arbitrary text as a mission file: parseMission either returns a mission the engine can
// evaluate or throws MissionError naming the file and the field. Any other exception, a crash,
// a hang or a leak is a finding. An accepted mission is evaluated over a short flight of a
// program that does nothing, its reason and scores read out.
#include "engine/conditions/mission.h"
#include "engine/flight/simulation.h"
#include "engine/io/mission_file.h"
#include "vm/assembler.h"

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::shared_ptr<const ofs::Mission> mission;
    try {
        mission = std::make_shared<const ofs::Mission>(
            ofs::parseMission(text, "fuzz.json", OFS_FUZZ_PRESET_DIR));
    } catch (const ofs::MissionError& e) {
        if (std::string_view(e.what()).substr(0, 9) != "fuzz.json") std::abort();
        return 0;
    }
    if (mission->objectives.empty() || mission->objectives.size() > ofs::kMaxMissionObjectives ||
        mission->failures.size() > ofs::kMaxMissionFailures)
        std::abort();
    static const auto program =
        std::make_shared<const ofs::vm::Program>(ofs::vm::assemble("halt\n"));
    ofs::Simulation sim(mission->scenario, program);
    sim.setMission(mission);
    sim.run(50);
    (void)ofs::missionReason(*mission, sim.missionProgress());
    for (const ofs::MissionScore& score : mission->scores)
        (void)ofs::scoreValue(score, sim.missionProgress(), program->image.size());
    return 0;
}
