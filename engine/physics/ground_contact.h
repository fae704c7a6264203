// SPDX-License-Identifier: GPL-3.0-or-later
// The ground as a surface to land on (a scenario's "ground": "contact"; docs/design.md, "The
// ground in contact mode"): when the rocket is near enough for the ground to matter, and what a
// touchdown was. The contact itself is Bullet's (PhysicsWorld::stepOnGround): a plane tangent
// to the planet below the rocket, made for each substep, and the rocket a cylinder standing on
// its base.
#pragma once

#include "engine/flight/flight_state.h"
#include "engine/physics/physics_model.h"
#include "engine/physics/physics_world.h"
#include "engine/physics/scenario.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace ofs {

// The ground is built below a rocket this far above it, or closer within one tick at its
// speed: the patch exists for any step in which the surface could be reached.
inline constexpr double kGroundNear_m = 30.0;
// Deeper than this under the surface without the ground having pushed (a stack of attached
// stages, which has no collision shape), the altitude test ends the flight in an impact.
inline constexpr double kGroundBackstop_m = 5.0;

[[nodiscard]] bool groundNear(double altitude_m, double verticalSpeed_mps);

// The rocket's motion in the substep in which the ground first pushed on it.
struct TouchdownMotion {
    double time_s = 0.0;
    glm::dvec3 position_m{0.0};
    // At the substep's start, before the ground acted; relative to the ground (the true
    // velocity on a planet that does not turn).
    glm::dvec3 velocity_mps{0.0};
    glm::dvec3 thrustAxis{0.0, 1.0, 0.0};
};

// The body a tick near the ground moves: integrate()'s arguments, with its shape.
struct GroundBody {
    glm::dvec3& position_m;
    glm::dvec3& velocity_mps;
    glm::dvec3& gravityHere;
    glm::dvec3 nonGravity{0.0}; // held over the tick
    double mass_kg = 1.0;
    glm::dvec3 inertia_kgm2{1.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    double radius_m = 0.5;
    double length_m = 1.0;
};

// One tick of `body` through Bullet near the ground, substep by substep as the simulation's
// integrate() does (velocity Verlet), with the tangent plane below the body made afresh at
// each substep. `tick` is the tick being flown. Returns the first touchdown, if the ground
// pushed on the body in this tick.
std::optional<TouchdownMotion> integrateNearGround(PhysicsWorld& physics, const PhysicsModel& model,
                                                   double planetRadius_m, int substeps,
                                                   std::uint64_t tick, GroundBody body);

enum class TouchdownVerdict {
    Landed,
    TooFastDown,   // vertical speed over the limit
    TooFastAcross, // horizontal speed over the limit
    TippedOver,    // the thrust axis too far from the local up
};

// The touchdown's speeds relative to the ground, its tilt and its place.
[[nodiscard]] Landing measureTouchdown(const TouchdownMotion& motion);
[[nodiscard]] TouchdownVerdict classifyTouchdown(const Landing& touchdown,
                                                 const TouchdownLimits& limits);
// The tilt at which a standing rocket topples: its centre of mass, `centreOfMass_m` above
// the base, passes over the edge of the base of radius `baseRadius_m`: atan(radius / height).
[[nodiscard]] double tipOverTilt_deg(double baseRadius_m, double centreOfMass_m);
// The scenario's limits, with the tilt no higher than the rocket's own tip-over angle: a
// booster that would topple never stands, whatever the scenario allows.
[[nodiscard]] TouchdownLimits standingLimits(const TouchdownLimits& limits, double tipOver_deg);
// "landed at 1.23 m/s down, 0.45 m/s across, tilt 0.3°, 30.000°N 30.000°E"
[[nodiscard]] std::string landedText(const Landing& landing);
// What a crash's impact event says before its speed and place: "impact (8.20 m/s down, over
// the 5.00 m/s limit) at ".
[[nodiscard]] std::string crashText(const Landing& touchdown, TouchdownVerdict verdict,
                                    const TouchdownLimits& limits);

} // namespace ofs
