// SPDX-License-Identifier: GPL-3.0-or-later
// Manual flight: the keyboard flies the rocket instead of a program, as a later version of the
// original design allowed. The keys do not touch the rocket directly: each becomes a host
// command that the simulation queues on the same command bus as a program's `cmd`
// (Simulation::offerCommand), so it is delivered one per tick, logged in the Commands dock,
// and kept with its tick so that the flight stays a function of its inputs (docs/design.md,
// "Determinism").
#pragma once

#include <QString>
#include <Qt>

#include <cstdint>
#include <optional>

namespace ofs::ide {

struct ManualCommand {
    std::uint32_t code = 0;
    double value = 0.0;
};

inline constexpr double kThrottleStep_MN = 0.05;
inline constexpr double kRotationStep_deg = 2.0;

// Shift/Ctrl throttle up/down, Z full, X cut, W/S, A/D, Q/E rotate about X, Y, Z.
std::optional<ManualCommand> manualCommandForKey(int key, Qt::KeyboardModifiers modifiers,
                                                 double thrust_MN, double maxThrust_MN);
// The key map as shown on screen, and that `program` (the current tab's name; empty: none
// open) is not run while the keys fly, with the way back to running it.
QString manualKeyMapText(const QString& program = {});
// What the flight computer runs meanwhile: an idle loop, so that the VM neither drives the
// rocket nor stops (a halted VM would end a VM-only run).
const char* manualIdleSource();

} // namespace ofs::ide
