// SPDX-License-Identifier: GPL-3.0-or-later
// Time on rails: one long, error-controlled step of a coasting body under gravity alone
// (docs/design.md, "Time on rails"). Dormand-Prince 5(4): seven evaluations of the gravity, the
// fifth-order solution kept and the embedded fourth-order one giving the error estimate. Pure:
// the step is a function of its arguments, so a flight that takes it is the same however it is
// driven.
#pragma once

#include <functional>
#include <glm/vec3.hpp>

namespace ofs {

struct RailBody {
    glm::dvec3 position_m{0.0};
    glm::dvec3 velocity_mps{0.0};
};

struct RailStepResult {
    RailBody end;
    glm::dvec3 gravityEnd{0.0}; // the gravity at the end position and time
    double error_m = 0.0;       // estimated local error: position, plus velocity times the step
    bool clear = true;          // every point the step evaluated satisfied `clear`
};

// The gravity at a position and time, and whether a point the step passes is allowed (outside
// the atmosphere and every body).
using RailGravity = std::function<glm::dvec3(const glm::dvec3& position_m, double time_s)>;
using RailClear = std::function<bool(const glm::dvec3& position_m, double time_s)>;

// One step of `h_s` seconds from `start` at `t0_s`; `gravityStart` is the gravity there.
RailStepResult railStep(const RailGravity& gravity, const RailClear& clear, const RailBody& start,
                        const glm::dvec3& gravityStart, double t0_s, double h_s);

// The error a step may make: 1 micrometre, plus 1e-13 of the distance from the centre (above
// what doubles can resolve far out).
double railTolerance_m(const glm::dvec3& position_m);

} // namespace ofs
