// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/turning_planet.h"

#include <cmath>

namespace ofs {

double meridianAngle_rad(const PlanetSpec& planet, double time_s) {
    if (!planet.rotates) return 0.0;
    return planet.meridianAtStart_rad + planet.rotationRate_radps * time_s;
}

glm::dvec3 turnedAboutPole(const glm::dvec3& p, double angle_rad) {
    const double c = std::cos(angle_rad);
    const double s = std::sin(angle_rad);
    return {p.x * c + p.z * s, p.y, p.z * c - p.x * s};
}

glm::dvec3 groundVelocity(const PlanetSpec& planet, const glm::dvec3& p) {
    if (!planet.rotates) return glm::dvec3(0.0);
    // ω ŷ × r
    const double w = planet.rotationRate_radps;
    return {w * p.z, 0.0, -w * p.x};
}

LatLon surfaceLatLon(const PlanetSpec& planet, const glm::dvec3& position_m, double time_s) {
    LatLon place = latLonOf(position_m);
    if (!planet.rotates) return place;
    double lon =
        std::remainder(place.longitude_deg - toDegrees(meridianAngle_rad(planet, time_s)), 360.0);
    if (lon == -180.0) lon = 180.0;
    place.longitude_deg = lon;
    return place;
}

glm::dvec3 sitePoint(const PlanetSpec& planet, const LaunchSite& site, double time_s) {
    const glm::dvec3 fixed = surfacePoint(planet.radius_m, site.latitude_deg, site.longitude_deg);
    if (!planet.rotates) return fixed;
    return turnedAboutPole(fixed, meridianAngle_rad(planet, time_s));
}

} // namespace ofs
