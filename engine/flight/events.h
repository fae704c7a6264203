// SPDX-License-Identifier: GPL-3.0-or-later
// What happens during a flight, in the order it happens (step 5 of the tick: docs/design.md,
// "The tick loop").
#pragma once

#include <string>
#include <string_view>

namespace ofs {

enum class EventKind {
    Ignition,            // the engine lights (thrust from 0 to more than 0)
    LiftOff,             // thrust exceeded weight; the pad lets go
    EngineCutOff,        // the program commanded the thrust to 0
    PropellantExhausted, // the tank ran dry; the engine stops
    Apogee,              // the radial speed turned from climbing to falling
    Perigee,             // … and from falling to climbing
    Perilune,            // closest to the Moon: its distance turned from falling to growing
    Impact,              // altitude reached 0 after lift-off: the flight ends
    VmHalt,              // the program executed halt; the rocket flies on
    VmFault,             // the program faulted; the rocket flies on without it
    StateInvalid,        // the rocket's position, velocity or mass is no longer finite: the end
    StageSeparation,     // CMD_STAGE released the lowest stage; the stack flies on
    StageImpact,         // a released stage reached the ground (the flight goes on)
    Landed,              // contact mode: a touchdown under the limits; the ground holds it
    SphereOfInfluence,   // among the sky's bodies: the rocket entered or left a body's sphere
                         // of influence, and the reference body changed
};

// Stable identifiers for JSON and CSV: "ignition", "lift-off", "engine-cut-off", …
std::string_view eventKindName(EventKind kind);

struct Event {
    double time_s = 0.0;
    EventKind kind = EventKind::Ignition;
    std::string text; // for people: "apogee at 1234.567 km"
};

} // namespace ofs
