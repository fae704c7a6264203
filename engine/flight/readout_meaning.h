// SPDX-License-Identifier: GPL-3.0-or-later
// Which of the instruments' quantities mean something at a moment. The telemetry words keep
// their values whatever this says (the program reads them, recordings replay bit for bit):
// this is how they are shown. What has no meaning reads "—" in the IDE's Telemetry dock and
// is an empty cell in the CSV (docs/design.md, "Quantities without meaning").
#pragma once

#include "engine/flight/readout.h"
#include "engine/physics/scenario.h"

#include <glm/vec3.hpp>

namespace ofs {

// The orbit's plane needs an angular momentum: |r × v| above this share of |r| |v|, the sine
// of the angle between the path and the vertical (1e-6: 0.2 arc seconds).
inline constexpr double kOrbitPlaneMinSine = 1e-6;

// Mach and dynamic pressure are the air's: none in a scenario without air, nor above the
// atmosphere's top (where the air's density is zero).
[[nodiscard]] bool hasAir(double altitude_m, AtmosphereModel atmosphere);
// The inclination (the orbit's plane) has none when r and v are (nearly) parallel: a vertical
// climb or fall, or at rest. Any units, as long as both vectors use the same length unit.
// Eccentricity, the apsides and the period keep theirs: a radial path is a degenerate conic.
[[nodiscard]] bool hasOrbitPlane(const glm::dvec3& position, const glm::dvec3& velocity);

struct ReadoutMeaning {
    bool air = true;        // Mach, dynamic pressure
    bool orbitPlane = true; // inclination
};
[[nodiscard]] ReadoutMeaning readoutMeaning(const Readout& readout, AtmosphereModel atmosphere);

} // namespace ofs
