// SPDX-License-Identifier: GPL-3.0-or-later
// The force laws, each a small pure function of the state (SI units), so each is unit-tested
// on its own. PhysicsModel (physics_model.h) picks the laws a scenario names and sums them; the
// physics world's pre-tick callback applies the sum.
#pragma once

#include <glm/vec3.hpp>

namespace ofs {

// --- gravity: accelerations (m/s²), pointing at the planet's centre ---

// Newton: -mu r / |r|³.
glm::dvec3 inverseSquareGravity(const glm::dvec3& position_m, double mu_m3ps2);
// ofs-classic's: a constant magnitude toward the centre, whatever the distance.
glm::dvec3 constantGravity(const glm::dvec3& position_m, double gravity_mps2);
// The oblateness's part of the pull (the second zonal harmonic), the pole along +Y:
// -(3/2) J2 mu R² / r⁵ · (x (1 - 5 y²/r²), y (3 - 5 y²/r²), z (1 - 5 y²/r²)), R the equatorial
// radius J2 is normalised to. Added to inverseSquareGravity.
glm::dvec3 j2Gravity(const glm::dvec3& position_m, double mu_m3ps2, double j2,
                     double equatorialRadius_m);

// --- aerodynamics: forces (N), against the velocity through the air ---

// Cd(Mach) of a slender rocket, linear between the table's points.
double dragCoefficient(double mach);
// D = ½ ρ v² Cd A, opposite to the velocity.
glm::dvec3 aerodynamicDrag(const glm::dvec3& velocity_mps, double density_kgpm3, double cd,
                           double area_m2);
// ofs-classic's drag law (docs/design.md, "Scenarios and presets"), in its units:
// F = 1.1 |v| / (1.2 h) MN (v km/s, h km), a further 1/h above 20 km, nothing above 98 km. The
// law is singular at the ground, where the rocket it was written for never was with speed; h is
// taken as at least kClassicDragMinAltitude_km.
inline constexpr double kClassicDragMinAltitude_km = 1.0;
double classicDragMagnitude_MN(double speed_kmps, double altitude_km);
// Above this altitude the classic drag law gives no drag.
inline constexpr double kClassicDragTop_km = 98.0;
glm::dvec3 classicDrag(const glm::dvec3& velocity_mps, double altitude_m);

// Dynamic pressure q = ½ ρ v².
double dynamicPressure(double density_kgpm3, double speed_mps);

// --- propulsion ---

// Thrust along the rocket's axis (a unit vector).
glm::dvec3 thrustForce(const glm::dvec3& thrustAxis, double thrust_N);
// Isp linear in ambient pressure between vacuum (p = 0) and sea level (p = 101,325 Pa).
double specificImpulse(double ispVacuum_s, double ispSeaLevel_s, double pressure_Pa);
// ṁ = F / (Isp g0).
double massFlowRate(double thrust_N, double isp_s);

} // namespace ofs
