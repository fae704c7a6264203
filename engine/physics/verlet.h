// SPDX-License-Identifier: GPL-3.0-or-later
// One tick of velocity Verlet through Bullet (docs/design.md, "Bullet integration"): Bullet
// integrates semi-implicit Euler, its velocity half a step behind its position, so each
// substep hands it v - (h/2)a and reads back v + (h/2)a with the gravity at the new position.
// Thrust and drag (`nonGravity`) hold over the tick; gravity is taken afresh at each substep.
// The one loop for every way a body is stepped: in free flight, turning, above the ground.
#pragma once

#include "engine/physics/physics_model.h"
#include "engine/physics/physics_world.h"
#include "engine/physics/units.h"

#include <cstdint>
#include <glm/vec3.hpp>

namespace ofs {

// `step(start, accel, substep_s, k)` moves the body through Bullet for substep `k` from
// `start` (its position and Bullet's half-step-behind velocity; the orientation is the step's
// to set) under the acceleration `accel`, and returns where Bullet left it. `tick` is the tick
// being flown; the body's position, velocity and the gravity there are updated.
template <typename Step>
void verletTick(const PhysicsModel& model, int substeps, std::uint64_t tick, glm::dvec3& position_m,
                glm::dvec3& velocity_mps, glm::dvec3& gravityHere, const glm::dvec3& nonGravity,
                Step&& step) {
    const double hs = kTickSeconds / substeps;
    for (int k = 0; k < substeps; ++k) {
        const glm::dvec3 accel = gravityHere + nonGravity;
        BodyState start;
        start.position_m = position_m;
        start.velocity_mps = velocity_mps - (0.5 * hs) * accel;
        const BodyState end = step(start, accel, hs, k);
        const double endTime =
            k + 1 == substeps ? ticksToSeconds(tick + 1) : ticksToSeconds(tick) + (k + 1) * hs;
        gravityHere = model.gravity(end.position_m, endTime);
        position_m = end.position_m;
        velocity_mps = end.velocity_mps + (0.5 * hs) * (gravityHere + nonGravity);
    }
}

} // namespace ofs
