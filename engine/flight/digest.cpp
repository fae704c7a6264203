// Simulation::digest: what of the flight's state the digest reads, and in which order.
#include "engine/flight/digest.h"
#include "engine/flight/simulation.h"

#include <algorithm>
#include <cstddef>
#include <vector>

namespace ofs {

std::uint64_t Simulation::digest(DigestForm form, bool withMission) const {
    Digest d;
    const vm::Registers& regs = machine_.registers();
    if (form == DigestForm::Current) {
        d.add(regs);
    } else {
        visitFields(regs, [&](const auto& field) {
            if (static_cast<const void*>(&field) != &regs.sp) d.add(field);
        });
    }
    d.add(machine_.state());
    d.add(machine_.fault());
    d.add(machine_.instructionCount());
    if (form == DigestForm::Current) {
        d.words(machine_.memory());
    } else {
        // Those builds also had no latitude, longitude or downrange: their telemetry started
        // at TM_ACCEL and the words below it read zero, as they are hashed here.
        std::vector<std::uint8_t> memory(machine_.memory().begin(), machine_.memory().end());
        const auto from = static_cast<std::size_t>(vm::TelemetryAddress::TM_DOWNRANGE);
        const auto to = static_cast<std::size_t>(vm::TelemetryAddress::TM_ACCEL);
        std::fill(memory.begin() + static_cast<std::ptrdiff_t>(from),
                  memory.begin() + static_cast<std::ptrdiff_t>(to), std::uint8_t{0});
        d.words(memory);
    }
    for (const Command& c : bus_.queuedCommands())
        d.add(c);
    d.add(bus_.queued());
    d.add(loop_);
    d.add(historyMark());
    if (mission_ && withMission) d.add(missionProgress_);
    return d.value();
}

} // namespace ofs
