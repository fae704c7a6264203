// SPDX-License-Identifier: GPL-3.0-or-later
// Everything the rocket's instruments show at one instant, in SI. The bus turns it into the
// telemetry block (telemetry units), the history keeps it at 10 Hz, the CSV prints it.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace ofs {

struct Readout {
    double time_s = 0.0;
    glm::dvec3 position_m{0.0};
    glm::dvec3 velocity_mps{0.0};
    glm::dvec3 thrustAxis{0.0, 1.0, 0.0};
    glm::dvec3 commandedRotation_deg{0.0};
    double altitude_m = 0.0;
    double speed_mps = 0.0;
    double verticalSpeed_mps = 0.0; // radial, positive = climbing
    double mass_kg = 0.0;
    double propellant_kg = 0.0;
    double thrust_N = 0.0;
    double apoapsisAltitude_m = 0.0; // infinite when unbound
    double periapsisAltitude_m = 0.0;
    double eccentricity = 0.0;
    double inclination_rad = 0.0;
    double semiMajorAxis_m = 0.0;
    double period_s = 0.0;
    double dynamicPressure_Pa = 0.0;
    double mach = 0.0;
    double nonGravitationalAccel_mps2 =
        0.0;                    // thrust and drag over mass: what an accelerometer reads
    double latitude_deg = 0.0;  // of the point below the rocket, on the turning surface
    double longitude_deg = 0.0; // east positive, -180..180
    double downrange_m = 0.0;   // along the surface from the launch site (the start's ground point,
                                // turning with the planet)
    double moonDistance_m = 0.0; // from the Moon's centre; 0 without a Moon
    // The active (lowest) stage, 1 = bottom; 0: a one-stage rocket. A whole 8-byte word: tests
    // and the ghost run compare readouts byte for byte, and an int would leave padding.
    std::int64_t stage = 0;
    // Attitude that obeys torques: the angular velocity about the body axes; 0 when commanded.
    glm::dvec3 bodyRates_degps{0.0};
    // The real sky (docs/design.md, "The real sky"): the reference body's id (positions and
    // velocities are relative to it; 3, the Earth, in a scenario without the sky's bodies), the
    // target's id (-1: none) and where it is relative to the rocket; the speed over the turning
    // surface (its air; the speed itself on a planet that does not turn); the unit vector to the
    // Sun (0 without the sky) and whether the rocket is in sunlight (1) or in the reference body's
    // shadow (0; 0 without the sky); the Julian date (TDB) now, 0 in a scenario without an epoch.
    std::int64_t body = 3;
    std::int64_t target = -1;
    double targetDistance_m = 0.0;
    glm::dvec3 targetPosition_m{0.0};
    glm::dvec3 targetVelocity_mps{0.0};
    double surfaceSpeed_mps = 0.0;
    glm::dvec3 sunDirection{0.0};
    std::int64_t sunlit = 0;
    double epochJd = 0.0;
};

} // namespace ofs
