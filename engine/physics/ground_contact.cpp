// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/ground_contact.h"

#include "engine/physics/place_text.h"
#include "engine/physics/units.h"
#include "engine/physics/verlet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace ofs {

bool groundNear(double altitude_m, double verticalSpeed_mps) {
    return altitude_m < kGroundNear_m + std::max(0.0, -verticalSpeed_mps) * kTickSeconds;
}

std::optional<TouchdownMotion> integrateNearGround(PhysicsWorld& physics, const PhysicsModel& model,
                                                   double planetRadius_m, int substeps,
                                                   std::uint64_t tick, GroundBody body) {
    std::optional<TouchdownMotion> touchdown;
    verletTick(
        model, substeps, tick, body.position_m, body.velocity_mps, body.gravityHere,
        body.nonGravity, [&](BodyState start, const glm::dvec3& accel, double hs, int k) {
            // The patch: the plane tangent to the sphere right below the body, for this
            // substep.
            GroundPlane ground;
            ground.normal = glm::normalize(body.position_m);
            ground.point = planetRadius_m * ground.normal;
            start.orientation = body.orientation;
            // A turning planet's ground moves: the substep is flown in the frame that moves
            // with the ground below at the substep's start (a steady drift, so the same laws),
            // where the plane stands still.
            const bool turning = model.planet().rotates;
            const glm::dvec3 drift = model.groundVelocity(body.position_m);
            if (turning) start.velocity_mps -= drift;
            GroundStep step =
                physics.stepOnGround(start, accel * body.mass_kg, body.mass_kg, body.inertia_kgm2,
                                     hs, ground, body.radius_m, body.length_m);
            if (turning) {
                step.end.position_m += drift * hs;
                step.end.velocity_mps += drift;
            }
            // A touchdown is the ground stopping a body that comes down or slides; a
            // tilted body lifting off, its rim under the plane, is only pushed clear.
            // (body's position and velocity are still the substep's start.) Its velocity
            // relative to the ground.
            const glm::dvec3 relative = turning ? body.velocity_mps - drift : body.velocity_mps;
            if (step.pushed && !touchdown && glm::dot(relative, ground.normal) <= 0.0)
                touchdown = TouchdownMotion{ticksToSeconds(tick) + k * hs, body.position_m,
                                            relative, body.orientation * glm::dvec3(0, 1, 0)};
            return step.end;
        });
    return touchdown;
}

Landing measureTouchdown(const TouchdownMotion& motion) {
    const glm::dvec3 up = glm::normalize(motion.position_m);
    const double upward = glm::dot(motion.velocity_mps, up);
    Landing touchdown;
    touchdown.time_s = motion.time_s;
    touchdown.verticalSpeed_mps = std::max(0.0, -upward);
    touchdown.horizontalSpeed_mps = glm::length(motion.velocity_mps - upward * up);
    const double cosine = std::clamp(glm::dot(glm::normalize(motion.thrustAxis), up), -1.0, 1.0);
    touchdown.tilt_deg = toDegrees(std::acos(cosine));
    const LatLon place = latLonOf(motion.position_m);
    touchdown.latitude_deg = place.latitude_deg;
    touchdown.longitude_deg = place.longitude_deg;
    return touchdown;
}

double tipOverTilt_deg(double baseRadius_m, double centreOfMass_m) {
    if (!(centreOfMass_m > 0.0)) return 90.0; // at or below the base: it cannot topple
    return toDegrees(std::atan(baseRadius_m / centreOfMass_m));
}

TouchdownLimits standingLimits(const TouchdownLimits& limits, double tipOver_deg) {
    TouchdownLimits out = limits;
    out.maxTilt_deg = std::min(limits.maxTilt_deg, tipOver_deg);
    return out;
}

TouchdownVerdict classifyTouchdown(const Landing& touchdown, const TouchdownLimits& limits) {
    if (touchdown.verticalSpeed_mps > limits.maxVerticalSpeed_mps)
        return TouchdownVerdict::TooFastDown;
    if (touchdown.horizontalSpeed_mps > limits.maxHorizontalSpeed_mps)
        return TouchdownVerdict::TooFastAcross;
    if (touchdown.tilt_deg >= limits.maxTilt_deg) return TouchdownVerdict::TippedOver;
    return TouchdownVerdict::Landed;
}

std::string landedText(const Landing& landing) {
    return formatFigures("landed at %.2f m/s down, %.2f m/s across, ", landing.verticalSpeed_mps,
                         landing.horizontalSpeed_mps) +
           formatFigures("tilt %.1f°, ", landing.tilt_deg) +
           formatLatLon(landing.latitude_deg, landing.longitude_deg);
}

std::string crashText(const Landing& touchdown, TouchdownVerdict verdict,
                      const TouchdownLimits& limits) {
    switch (verdict) {
    case TouchdownVerdict::TooFastDown:
        return formatFigures("impact (%.2f m/s down, over the %.2f m/s limit) at ",
                             touchdown.verticalSpeed_mps, limits.maxVerticalSpeed_mps);
    case TouchdownVerdict::TooFastAcross:
        return formatFigures("impact (%.2f m/s across, over the %.2f m/s limit) at ",
                             touchdown.horizontalSpeed_mps, limits.maxHorizontalSpeed_mps);
    case TouchdownVerdict::TippedOver:
        return formatFigures("impact (tipped over: tilt %.1f°, the limit is under %.1f°) at ",
                             touchdown.tilt_deg, limits.maxTilt_deg);
    case TouchdownVerdict::Landed:
        break;
    }
    return "impact at ";
}

} // namespace ofs
