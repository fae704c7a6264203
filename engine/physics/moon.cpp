// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/moon.h"

#include "engine/physics/units.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace ofs {

namespace {

// The orbit's plane: `node` towards the ascending node, `ahead` 90° further along the orbit.
struct OrbitPlane {
    glm::dvec3 node;
    glm::dvec3 ahead;
};

OrbitPlane planeOf(const MoonSpec& moon) {
    const double o = toRadians(moon.node_deg);
    const double i = toRadians(moon.inclination_deg);
    // In the equator, prograde turns +X towards -Z (north is +Y).
    const glm::dvec3 node{std::cos(o), 0.0, -std::sin(o)};
    const glm::dvec3 equatorAhead{-std::sin(o), 0.0, -std::cos(o)};
    const glm::dvec3 north{0.0, 1.0, 0.0};
    return {node, std::cos(i) * equatorAhead + std::sin(i) * north};
}

double angleAt(const MoonSpec& moon, double t_s) {
    const double turns = std::fmod(t_s / moon.period_s, 1.0); // keeps the angle small
    return toRadians(moon.phase_deg) + 2.0 * kPi * turns;
}

} // namespace

glm::dvec3 moonPosition(const MoonSpec& moon, double t_s) {
    const OrbitPlane p = planeOf(moon);
    const double u = angleAt(moon, t_s);
    return moon.orbitRadius_m * (std::cos(u) * p.node + std::sin(u) * p.ahead);
}

glm::dvec3 moonVelocity(const MoonSpec& moon, double t_s) {
    const OrbitPlane p = planeOf(moon);
    const double u = angleAt(moon, t_s);
    const double speed = 2.0 * kPi * moon.orbitRadius_m / moon.period_s;
    return speed * (-std::sin(u) * p.node + std::cos(u) * p.ahead);
}

glm::dvec3 moonGravity(const glm::dvec3& position_m, const glm::dvec3& moon_m, double mu_m3ps2) {
    const glm::dvec3 fromMoon = position_m - moon_m;
    const double d = glm::length(fromMoon);
    const double m = glm::length(moon_m);
    return -mu_m3ps2 * (fromMoon / (d * d * d) + moon_m / (m * m * m));
}

} // namespace ofs
