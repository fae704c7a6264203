// SPDX-License-Identifier: GPL-3.0-or-later
// Constants and unit conversions. The engine works in SI (metres, seconds, kilograms, newtons);
// the telemetry's units (km, km/s, t, MN, ms) appear only at the telemetry boundary and in scenario
// files, and every name that holds a non-SI value says so (altitude_km, thrust_MN).
#pragma once

#include <cstdint>

namespace ofs {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegreesPerRadian = 180.0 / kPi;

// One tick of the simulation loop: the bus, the VM slice and one Bullet substep.
inline constexpr double kTickSeconds = 0.004;
inline constexpr std::uint64_t kTicksPerSecond = 250;
inline constexpr double kMillisecondsPerTick = 4.0;

// The longest flight a scenario, a recording or the command line may ask for.
inline constexpr double kMaxFlightTime_s = 1.0e9; // about 31 years: ticks stay far inside 64 bits

// Standard gravity: the g0 of the rocket equation (Isp in seconds), not the planet's gravity.
inline constexpr double kStandardGravity = 9.80665;

inline constexpr double kMetresPerKm = 1000.0;
inline constexpr double kKgPerTonne = 1000.0;
inline constexpr double kNewtonsPerMN = 1.0e6;
inline constexpr double kPascalsPerKPa = 1000.0;
inline constexpr double kSecondsPerDay = 86400.0;

// The Earth's prime meridian in the IAU WGCCRE elements (resources/sky/bodies.json): W at
// J2000.0 and its rate Ẇ, the sidereal day. The pole's slow drift (α̇, δ̇) is not flown: the
// engine's pole stays +Y.
inline constexpr double kEarthMeridianAtJ2000_deg = 190.147;
inline constexpr double kEarthMeridianRate_degPerDay = 360.9856235;
inline constexpr double kEarthPoleRaRate_degPerCentury = -0.641;
inline constexpr double kEarthPoleDecRate_degPerCentury = -0.557;
// 7.2921154e-5 rad/s (IERS: 7.292115e-5 nominal; 7.2921158553e-5 against the precessing
// equinox, which counts the precession too).
inline constexpr double kEarthSiderealRate_radps =
    kEarthMeridianRate_degPerDay / kDegreesPerRadian / kSecondsPerDay;

// Apoapsis readout of an unbound orbit, in km (TM_APOGEE).
inline constexpr double kUnboundApoapsis_km = 1.0e9;

inline constexpr double toRadians(double degrees) {
    return degrees / kDegreesPerRadian;
}
inline constexpr double toDegrees(double radians) {
    return radians * kDegreesPerRadian;
}

// Simulated time of a tick count, exact: time is never accumulated by repeated addition.
inline constexpr double ticksToSeconds(std::uint64_t ticks) {
    return static_cast<double>(ticks) / static_cast<double>(kTicksPerSecond);
}

} // namespace ofs
