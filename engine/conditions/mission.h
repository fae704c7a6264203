// SPDX-License-Identifier: GPL-3.0-or-later
// Missions (docs/missions.md): a goal to fly, a briefing and a scoring rule, read from
// resources/missions/ID.json. Objectives and failures are conditions in the debugger's
// language (engine/conditions/condition.h); the simulation evaluates them after every tick, in
// lockstep with the flight, into a MissionProgress that is part of the flight's state
// (engine/conditions/mission_state.h).
//
// Evaluation, when the mission is set (tick 0) and after every tick N (the state at N × 4 ms),
// while the mission is undecided:
//   1. a program fault fails it; so does any failure whose condition holds;
//   2. each objective not yet met is met when its condition holds, with a hold_s when it has
//      held at every tick from tick K to tick N and (N − K) × 4 ms ≥ hold_s; a false tick
//      breaks the run. An objective with by_s still unmet after the tick at by_s fails it;
//   3. every objective met: passed at N. Otherwise an impact, the end of the flight or
//      t_max_s fails it.
// Once passed or failed, nothing changes any more.
#pragma once

#include "engine/conditions/condition.h"
#include "engine/conditions/mission_state.h"
#include "engine/physics/scenario.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

struct MissionObjective {
    std::string id;
    std::string text;
    Condition when;
    double hold_s = 0.0;                 // 0: met at the first tick it holds
    std::uint64_t holdTicks = 0;         // hold_s in ticks, rounded up
    std::optional<double> by_s;          // a deadline
    std::optional<std::uint64_t> byTick; // the last tick at which it may be met
};

struct MissionFailure {
    std::string id;
    std::string text;
    Condition when;
};

enum class ScoreMeasure { PropellantLeft, ProgramBytes, Instructions, TimeToComplete };

struct MissionScore {
    ScoreMeasure measure = ScoreMeasure::PropellantLeft;
    bool higherIsBetter = true;
};

// "propellant_t", "program_bytes", "instructions", "time_s": the score's name in files and
// in the grade's columns.
std::string_view scoreMeasureName(ScoreMeasure measure);

struct Mission {
    std::string id;
    std::string title;
    std::string briefing;                 // Markdown
    std::string scenarioSource = "earth"; // the preset's name, or "inline"
    std::string scenarioText;             // "inline": the scenario object's JSON
    Scenario scenario;                    // its tMax_s is t_max_s
    std::string starter;                  // a program file beside the mission file
    double tMax_s = 600.0;
    std::vector<MissionObjective> objectives;
    std::vector<MissionFailure> failures;
    std::vector<MissionScore> scores;
    std::vector<std::string> hints;
    bool needsTelemetry = false; // some condition reads a telemetry name
    // The mission file's text as read (empty for a mission built in code): a recording keeps
    // it, so that it replays with the very mission it was flown against.
    std::string sourceText;

    [[nodiscard]] std::uint64_t endTick() const; // t_max_s's tick
};

// What one tick left for the mission to judge.
struct MissionTick {
    std::uint64_t tick = 0; // ticks completed
    const vm::Machine* machine = nullptr;
    ConditionContext context;
    bool finished = false; // the flight is over (impact, a stopped computer-only program, …)
    double propellant_kg = 0.0;
};

// One evaluation step, as the header describes. `progress` must be Flying or is left alone.
void advanceMission(const Mission& mission, MissionProgress& progress, const MissionTick& now);

// The result for people: the reason when it failed, one line ("impact at 123.456 s before
// 'Reach 100 km' was met"); `faultMessage` names a fault.
std::string missionReason(const Mission& mission, const MissionProgress& progress,
                          std::string_view faultMessage = {});
std::string_view missionStatusName(MissionStatus status); // "flying", "passed", "failed"

// A score's value when the mission passed (nullopt otherwise).
std::optional<double> scoreValue(const MissionScore& score, const MissionProgress& progress,
                                 std::size_t programBytes);

} // namespace ofs
