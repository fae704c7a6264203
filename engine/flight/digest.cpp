// SPDX-License-Identifier: GPL-3.0-or-later
// Simulation::digest: what of the flight's state the digest reads, and in which order.
#include "engine/flight/digest.h"
#include "engine/flight/simulation.h"
#include "vm/telemetry_table.h"

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <vector>

namespace ofs {

namespace {

// Each telemetry word's address and the recording version that introduced it
// (vm/telemetry_table.h).
struct TableWord {
    std::uint32_t address;
    int version;
};

constexpr TableWord kTableWords[] = {
#define OFS_TM_VERSION(name, address, unit, desc, readout, conversion, condition, dock, version)   \
    {address, version},
    OFS_TELEMETRY_TABLE(OFS_TM_VERSION)
#undef OFS_TM_VERSION
};

} // namespace

std::uint64_t Simulation::digest(DigestForm form, bool withMission) const {
    Digest d;
    const vm::Registers& regs = machine_.registers();
    if (form.version > DigestForm::BeforeStack.version) {
        d.add(regs);
    } else {
        visitFields(regs, [&](const auto& field) {
            if (static_cast<const void*>(&field) != &regs.sp) d.add(field);
        });
    }
    d.add(machine_.state());
    d.add(machine_.fault());
    d.add(machine_.instructionCount());
    // Only while the program sleeps: a flight that never slept keeps the digest it had before
    // sleep existed.
    if (machine_.sleeping()) {
        d.add(true);
        d.add(machine_.sleep().wake_ms);
    }
    // The telemetry words the form's builds did not have read as zero, as they did there; only
    // those in this machine's block (below a legacy block the memory is the program's).
    const auto newer = [&](const TableWord& w) {
        return w.version > form.version && w.address >= machine_.telemetryBase();
    };
    if (std::none_of(std::begin(kTableWords), std::end(kTableWords), newer)) {
        d.words(machine_.memory());
    } else {
        std::vector<std::uint8_t> memory(machine_.memory().begin(), machine_.memory().end());
        for (const TableWord& w : kTableWords)
            if (newer(w))
                std::fill_n(memory.begin() + static_cast<std::ptrdiff_t>(w.address), 8,
                            std::uint8_t{0});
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
