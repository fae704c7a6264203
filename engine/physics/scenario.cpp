#include "engine/physics/scenario.h"

#include "engine/physics/units.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace ofs {

double PlanetSpec::orbitMu() const {
    if (gravity == GravityModel::Constant) return surfaceGravity_mps2 * radius_m * radius_m;
    return mu_m3ps2;
}

Scenario computerOnlyScenario(std::uint64_t clock_Hz) {
    Scenario scenario;
    scenario.name = "vm-only";
    scenario.description = "the flight computer alone, without a rocket";
    scenario.clock_Hz = clock_Hz;
    scenario.computerOnly = true;
    return scenario;
}

glm::dvec3 surfacePoint(double radius_m, double latitude_deg, double longitude_deg) {
    const double lat = toRadians(latitude_deg);
    const double lon = toRadians(longitude_deg);
    return radius_m *
           glm::dvec3(std::cos(lat) * std::cos(lon), std::sin(lat), -std::cos(lat) * std::sin(lon));
}

LatLon latLonOf(const glm::dvec3& p) {
    const double r = glm::length(p);
    return {toDegrees(std::asin(std::clamp(p.y / r, -1.0, 1.0))), toDegrees(std::atan2(-p.z, p.x))};
}

std::string_view gravityModelName(GravityModel model) {
    return model == GravityModel::Constant ? "constant" : "inverse-square";
}

std::string_view atmosphereModelName(AtmosphereModel model) {
    switch (model) {
    case AtmosphereModel::Ussa76:
        return "ussa76";
    case AtmosphereModel::Classic:
        return "classic";
    case AtmosphereModel::None:
        return "none";
    }
    return "?";
}

std::string_view attitudeModelName(AttitudeModel model) {
    return model == AttitudeModel::Dynamic ? "dynamic" : "commanded";
}

std::string_view engineModelName(EngineModel model) {
    return model == EngineModel::ConstantFlow ? "constant-flow" : "isp";
}

std::string_view groundModelName(GroundModel model) {
    return model == GroundModel::Contact ? "contact" : "altitude";
}

std::optional<InitialState> startInAir(const Scenario& scenario) {
    if (scenario.initialState) return scenario.initialState;
    if (!scenario.airStart) return std::nullopt;
    const AirStart& air = *scenario.airStart;
    const LaunchSite& site = scenario.launchSite;
    const glm::dvec3 up = glm::normalize(
        surfacePoint(scenario.planet.radius_m, site.latitude_deg, site.longitude_deg));
    // East is a prograde turn about the pole (+Y); at a pole, longitude 0's east (-Z).
    glm::dvec3 east = glm::cross(glm::dvec3(0.0, 1.0, 0.0), up);
    east = glm::length(east) > 1e-12 ? glm::normalize(east) : glm::dvec3(0.0, 0.0, -1.0);
    const glm::dvec3 north = glm::cross(up, east);
    InitialState state;
    state.position_m = (scenario.planet.radius_m + air.altitude_m) * up;
    state.velocity_mps =
        air.verticalSpeed_mps * up + air.eastSpeed_mps * east + air.northSpeed_mps * north;
    state.thrustAxis = up;
    return state;
}

} // namespace ofs
