// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/events.h"

namespace ofs {

std::string_view eventKindName(EventKind kind) {
    switch (kind) {
    case EventKind::Ignition:
        return "ignition";
    case EventKind::LiftOff:
        return "lift-off";
    case EventKind::EngineCutOff:
        return "engine-cut-off";
    case EventKind::PropellantExhausted:
        return "propellant-exhausted";
    case EventKind::Apogee:
        return "apogee";
    case EventKind::Perigee:
        return "perigee";
    case EventKind::Perilune:
        return "perilune";
    case EventKind::Impact:
        return "impact";
    case EventKind::VmHalt:
        return "vm-halt";
    case EventKind::VmFault:
        return "vm-fault";
    case EventKind::StateInvalid:
        return "state-invalid";
    case EventKind::StageSeparation:
        return "stage-separation";
    case EventKind::StageImpact:
        return "stage-impact";
    case EventKind::Landed:
        return "landed";
    case EventKind::SphereOfInfluence:
        return "sphere-of-influence";
    }
    return "unknown";
}

} // namespace ofs
