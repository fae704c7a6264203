// SPDX-License-Identifier: GPL-3.0-or-later
// The Moon as a second gravitating body (a scenario's "moon"). It moves on a circular orbit
// about the planet's centre, fixed in advance (an ephemeris, not integrated): the rocket is
// light, so it cannot move the Moon. The frame stays centred on the planet, which itself
// falls towards the Moon; a body in that frame feels the Moon's pull less the planet's fall
// (the "indirect" term), so far from the Moon the two cancel and only the tide is left.
#pragma once

#include <glm/vec3.hpp>

namespace ofs {

struct MoonSpec {
    double mu_m3ps2 = 4.9048695e12;    // the Moon's GM
    double radius_m = 1737.4e3;        // mean radius
    double orbitRadius_m = 384400.0e3; // mean distance, centre to centre
    double period_s = 2360591.5;       // the sidereal month, 27.321661 days
    // The orbit's tilt to the planet's equator, about the line of nodes. The Moon's orbit is
    // tilted 5.1° to the ecliptic, which is tilted 23.4° to the equator; as the nodes turn
    // (18.6 years) the tilt to the equator swings between 18.3° and 28.6°. 23.44° is its mean.
    double inclination_deg = 23.44;
    // Where the ascending node lies, measured in the equatorial plane from +X towards -Z
    // (the way a prograde orbit turns), and how far along the orbit from that node the Moon is
    // at t = 0.
    double node_deg = 0.0;
    double phase_deg = 0.0;
};

// The Moon's centre and velocity at `t_s`, planet-centred inertial frame (m, m/s).
glm::dvec3 moonPosition(const MoonSpec& moon, double t_s);
glm::dvec3 moonVelocity(const MoonSpec& moon, double t_s);

// The Moon's pull on a body at `position_m` when the Moon is at `moon_m`, as felt in the
// planet-centred frame: -mu (r - m)/|r - m|³ - mu m/|m|³.
glm::dvec3 moonGravity(const glm::dvec3& position_m, const glm::dvec3& moon_m, double mu_m3ps2);

} // namespace ofs
