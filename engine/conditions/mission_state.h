// SPDX-License-Identifier: GPL-3.0-or-later
// How far a flight has come with its mission (engine/conditions/mission.h): part of the flight's
// state, so that time travel rewinds it, a keyframe holds it and the digest covers it. Plain values
// only (engine/flight/flight_state.h walks them).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace ofs {

inline constexpr std::size_t kMaxMissionObjectives = 16;
inline constexpr std::size_t kMaxMissionFailures = 16;

struct ObjectiveProgress {
    bool met = false;
    std::uint64_t metTick = 0;   // the tick after which it was met
    bool holding = false;        // its condition has held since holdSince (a hold_s objective)
    std::uint64_t holdSince = 0; // the first tick of the current unbroken run
};

enum class MissionStatus : std::uint8_t { Flying, Passed, Failed };

enum class MissionFailureKind : std::uint8_t {
    None,
    Condition, // one of the mission's failures held (failureIndex)
    Impact,    // the rocket hit the ground before every objective was met
    Fault,     // the program faulted
    Deadline,  // an objective's by_s passed unmet (failureIndex: the objective)
    TimeUp,    // t_max_s came with objectives unmet
    Stopped,   // the flight ended otherwise: a computer-only program stopped, a state not finite
};

struct MissionProgress {
    MissionStatus status = MissionStatus::Flying;
    MissionFailureKind failure = MissionFailureKind::None;
    std::uint32_t failureIndex = 0;
    std::uint64_t decidedTick = 0; // when it passed or failed
    std::array<ObjectiveProgress, kMaxMissionObjectives> objectives{};
    // What the scores measure, taken when the mission passed.
    double propellantLeft_kg = 0.0;
    std::uint64_t instructions = 0;
};

} // namespace ofs
