// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/conditions/mission.h"

#include "engine/flight/headless_flight.h"
#include "engine/physics/units.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ofs {

namespace {

std::string seconds(double s) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3f s", s);
    return text;
}

void decide(MissionProgress& p, std::uint64_t tick, MissionStatus status,
            MissionFailureKind failure = MissionFailureKind::None, std::uint32_t index = 0) {
    p.status = status;
    p.failure = failure;
    p.failureIndex = index;
    p.decidedTick = tick;
}

// The first objective not met, for reasons.
const MissionObjective* firstUnmet(const Mission& mission, const MissionProgress& progress) {
    for (std::size_t i = 0; i < mission.objectives.size(); ++i)
        if (!progress.objectives[i].met) return &mission.objectives[i];
    return nullptr;
}

} // namespace

std::string_view scoreMeasureName(ScoreMeasure measure) {
    switch (measure) {
    case ScoreMeasure::PropellantLeft:
        return "propellant_t";
    case ScoreMeasure::ProgramBytes:
        return "program_bytes";
    case ScoreMeasure::Instructions:
        return "instructions";
    case ScoreMeasure::TimeToComplete:
        return "time_s";
    }
    return "?";
}

std::uint64_t Mission::endTick() const {
    return endTickOf(tMax_s);
}

void advanceMission(const Mission& mission, MissionProgress& progress, const MissionTick& now) {
    if (progress.status != MissionStatus::Flying) return;
    const vm::Machine& machine = *now.machine;
    if (machine.state() == vm::MachineState::Faulted)
        return decide(progress, now.tick, MissionStatus::Failed, MissionFailureKind::Fault);
    for (std::size_t i = 0; i < mission.failures.size(); ++i)
        if (mission.failures[i].when.holds(machine, &now.context))
            return decide(progress, now.tick, MissionStatus::Failed, MissionFailureKind::Condition,
                          static_cast<std::uint32_t>(i));
    bool all = true;
    for (std::size_t i = 0; i < mission.objectives.size(); ++i) {
        const MissionObjective& objective = mission.objectives[i];
        ObjectiveProgress& o = progress.objectives[i];
        if (o.met) continue;
        if (objective.when.holds(machine, &now.context)) {
            if (!o.holding) {
                o.holding = true;
                o.holdSince = now.tick;
            }
            if (now.tick - o.holdSince >= objective.holdTicks) {
                o.met = true;
                o.metTick = now.tick;
                continue;
            }
        } else {
            o.holding = false;
        }
        all = false;
        if (objective.byTick && now.tick >= *objective.byTick)
            return decide(progress, now.tick, MissionStatus::Failed, MissionFailureKind::Deadline,
                          static_cast<std::uint32_t>(i));
    }
    if (all) {
        decide(progress, now.tick, MissionStatus::Passed);
        progress.propellantLeft_kg = now.propellant_kg;
        progress.instructions = machine.instructionCount();
        return;
    }
    if (now.context.impacted)
        return decide(progress, now.tick, MissionStatus::Failed, MissionFailureKind::Impact);
    if (now.finished)
        return decide(progress, now.tick, MissionStatus::Failed, MissionFailureKind::Stopped);
    if (now.tick >= mission.endTick())
        return decide(progress, now.tick, MissionStatus::Failed, MissionFailureKind::TimeUp);
}

std::string_view missionStatusName(MissionStatus status) {
    switch (status) {
    case MissionStatus::Flying:
        return "flying";
    case MissionStatus::Passed:
        return "passed";
    case MissionStatus::Failed:
        return "failed";
    }
    return "?";
}

std::string missionReason(const Mission& mission, const MissionProgress& progress,
                          std::string_view faultMessage) {
    if (progress.status != MissionStatus::Failed) return {};
    const std::string at = seconds(ticksToSeconds(progress.decidedTick));
    const MissionObjective* unmet = firstUnmet(mission, progress);
    const std::string before = unmet ? " before '" + unmet->text + "' was met" : std::string();
    switch (progress.failure) {
    case MissionFailureKind::Condition:
        return mission.failures[progress.failureIndex].text + " (" +
               mission.failures[progress.failureIndex].when.text() + ") at " + at;
    case MissionFailureKind::Impact:
        return "impact at " + at + before;
    case MissionFailureKind::Fault:
        return "program fault at " + at +
               (faultMessage.empty() ? std::string() : ": " + std::string(faultMessage));
    case MissionFailureKind::Deadline: {
        const MissionObjective& o = mission.objectives[progress.failureIndex];
        return "'" + o.text + "' was not met by " + seconds(o.by_s.value_or(0.0));
    }
    case MissionFailureKind::TimeUp:
        return "time ran out at " + at + before;
    case MissionFailureKind::Stopped:
        return "the flight ended at " + at + before;
    case MissionFailureKind::None:
        break;
    }
    return "failed at " + at;
}

std::optional<double> scoreValue(const MissionScore& score, const MissionProgress& progress,
                                 std::size_t programBytes) {
    if (progress.status != MissionStatus::Passed) return std::nullopt;
    switch (score.measure) {
    case ScoreMeasure::PropellantLeft:
        return progress.propellantLeft_kg / kKgPerTonne;
    case ScoreMeasure::ProgramBytes:
        return static_cast<double>(programBytes);
    case ScoreMeasure::Instructions:
        return static_cast<double>(progress.instructions);
    case ScoreMeasure::TimeToComplete:
        return ticksToSeconds(progress.decidedTick);
    }
    return std::nullopt;
}

} // namespace ofs
