// SPDX-License-Identifier: GPL-3.0-or-later
// A planet that turns ("rotation": true; docs/design.md, "The turning planet and J2"): about
// the +Y axis (the north pole) at its sidereal rate, eastward, its prime meridian at inertial
// longitude θ0 at t = 0. The flight stays in the inertial frame; these say where the turning
// ground is and how fast it moves, and turn inertial places into places on the surface.
// A planet that does not turn has θ = 0 and a ground at rest: every function is then the
// identity it was before, bit for bit.
#pragma once

#include "engine/physics/scenario.h"
#include "engine/physics/units.h"

#include <glm/vec3.hpp>

namespace ofs {

// The prime meridian's inertial longitude at `time_s`: θ0 + ω t (0 when the planet does not
// turn).
[[nodiscard]] double meridianAngle_rad(const PlanetSpec& planet, double time_s);
// `point` turned eastward about the pole by `angle_rad` (a right-handed turn about +Y).
[[nodiscard]] glm::dvec3 turnedAboutPole(const glm::dvec3& point, double angle_rad);
// The velocity of the ground (and of the air, which turns with it) at `position_m`: ω × r.
// Zero when the planet does not turn.
[[nodiscard]] glm::dvec3 groundVelocity(const PlanetSpec& planet, const glm::dvec3& position_m);
// The latitude and longitude on the turning surface below `position_m` at `time_s`: the
// inertial longitude less the meridian's, in -180..180. latLonOf itself when it does not turn.
[[nodiscard]] LatLon surfaceLatLon(const PlanetSpec& planet, const glm::dvec3& position_m,
                                   double time_s);
// The launch site's inertial point at `time_s` (surfacePoint when the planet does not turn).
[[nodiscard]] glm::dvec3 sitePoint(const PlanetSpec& planet, const LaunchSite& site, double time_s);

} // namespace ofs
