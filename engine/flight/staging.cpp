// SPDX-License-Identifier: GPL-3.0-or-later
// Stages: the attached stack and its model, CMD_STAGE's separation, and the released stages
// flying on under gravity and drag (their impacts are events: flight_events.cpp).
#include "engine/flight/simulation.h"

#include <glm/geometric.hpp>
#include <string>

namespace ofs {

namespace {

// CMD_STAGE's springs: the speed at which the released stage and the stack part.
constexpr double kSeparationSpeed_mps = 1.0;

} // namespace

void Simulation::adoptStack() {
    // A state restored from elsewhere may name stages this scenario lacks: the scenario's own
    // rocket then, never an index out of range.
    if (!loop_.stack || loop_.stack->active >= scenario_.rocket.stages.size()) {
        stack_ = scenario_.rocket.stackFrom(0);
        model_ = PhysicsModel(scenario_);
        adoptSky();
        return;
    }
    stack_ = scenario_.rocket.stackFrom(loop_.stack->active);
    model_ = PhysicsModel(scenario_, stack_);
    adoptSky();
}

bool Simulation::stagesJoined() const {
    return loop_.stack && loop_.stack->active + 1 < scenario_.rocket.stages.size();
}

void Simulation::separateStage(const Command& command) {
    std::string text = "stage separation";
    if (!stagesJoined()) {
        bus_.logCarriedOut(command, time_s(),
                           text + (loop_.stack ? " (rejected: the top stage is the last)"
                                               : " (rejected: a rocket of one stage)"));
        return;
    }
    if (loop_.rocket.onPad) {
        bus_.logCarriedOut(command, time_s(), text + " (rejected: on the pad)");
        return;
    }
    StackState& stack = *loop_.stack;
    const StageSpec& released = scenario_.rocket.stages[stack.active];
    const double spentMass = released.dryMass_kg + loop_.rocket.propellant_kg;
    const double upperMass = mass_kg() - spentMass;
    // The springs push the two apart at kSeparationSpeed_mps along the axis; the momentum
    // stays what it was.
    const glm::dvec3 push = loop_.rocket.thrustAxis() * kSeparationSpeed_mps;
    SpentStage spent;
    spent.number = stack.active + 1;
    spent.position_m = loop_.rocket.position_m;
    spent.velocity_mps = loop_.rocket.velocity_mps - push * (upperMass / (spentMass + upperMass));
    spent.gravityHere = loop_.gravityHere;
    spent.mass_kg = spentMass;
    spent.lastAltitude_m = model_.altitude(spent.position_m);
    loop_.rocket.velocity_mps += push * (spentMass / (spentMass + upperMass));
    stack.spent.push_back(spent);
    ++stack.active;
    adoptStack();
    // The next stage's engine starts off: the program lights it with CMD_THRUST.
    loop_.rocket.propellant_kg = stack_.propellant_kg;
    loop_.rocket.thrust_N = 0.0;
    notes_.separated = spent.number;
    bus_.logCarriedOut(command, time_s(),
                       text + ": stage " + std::to_string(spent.number) + " released, stage " +
                           std::to_string(spent.number + 1) + " active");
}

void Simulation::advanceSpentStages() {
    if (!loop_.stack) return;
    for (SpentStage& spent : loop_.stack->spent) {
        if (spent.impact || spent.number == 0 || spent.number > scenario_.rocket.stages.size() ||
            !(spent.mass_kg > 0.0))
            continue;
        const StageSpec& shape = scenario_.rocket.stages[spent.number - 1];
        const Surroundings air =
            model_.surroundings(spent.position_m, spent.velocity_mps, shape.referenceArea_m2());
        integrate(spent.position_m, spent.velocity_mps, spent.gravityHere,
                  air.drag_N / spent.mass_kg, spent.mass_kg, shape.inertia(spent.mass_kg),
                  glm::dquat(1.0, 0.0, 0.0, 0.0));
    }
}

} // namespace ofs
