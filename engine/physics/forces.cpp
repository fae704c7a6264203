// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/forces.h"

#include "engine/physics/atmosphere.h"
#include "engine/physics/units.h"

#include <array>
#include <cmath>
#include <glm/geometric.hpp>

namespace ofs {

glm::dvec3 inverseSquareGravity(const glm::dvec3& position_m, double mu_m3ps2) {
    const double r2 = glm::dot(position_m, position_m);
    const double r = std::sqrt(r2);
    return position_m * (-mu_m3ps2 / (r2 * r));
}

glm::dvec3 constantGravity(const glm::dvec3& position_m, double gravity_mps2) {
    const double r = glm::length(position_m);
    return position_m * (-gravity_mps2 / r);
}

glm::dvec3 j2Gravity(const glm::dvec3& p, double mu_m3ps2, double j2, double equatorialRadius_m) {
    const double r2 = glm::dot(p, p);
    const double r = std::sqrt(r2);
    const double polar2 = p.y * p.y / r2;
    const double k = -1.5 * j2 * mu_m3ps2 * equatorialRadius_m * equatorialRadius_m / (r2 * r2 * r);
    const double across = k * (1.0 - 5.0 * polar2);
    return {p.x * across, p.y * k * (3.0 - 5.0 * polar2), p.z * across};
}

double dragCoefficient(double mach) {
    struct Point {
        double mach;
        double cd;
    };
    static constexpr std::array<Point, 8> kTable{{
        {0.6, 0.28},
        {0.8, 0.35},
        {1.0, 0.64},
        {1.2, 0.69},
        {1.6, 0.62},
        {2.0, 0.55},
        {3.0, 0.42},
        {5.0, 0.33},
    }};
    if (!(mach > kTable.front().mach)) return kTable.front().cd; // also NaN
    if (mach >= kTable.back().mach) return kTable.back().cd;
    std::size_t i = 0;
    while (mach > kTable[i + 1].mach)
        ++i;
    const double u = (mach - kTable[i].mach) / (kTable[i + 1].mach - kTable[i].mach);
    return kTable[i].cd + u * (kTable[i + 1].cd - kTable[i].cd);
}

glm::dvec3 aerodynamicDrag(const glm::dvec3& velocity_mps, double density_kgpm3, double cd,
                           double area_m2) {
    const double speed = glm::length(velocity_mps);
    // -½ρCdA |v| v: the same as ½ρv²CdA against the unit velocity, without dividing by zero.
    return velocity_mps * (-0.5 * density_kgpm3 * cd * area_m2 * speed);
}

double classicDragMagnitude_MN(double speed_kmps, double altitude_km) {
    if (altitude_km > kClassicDragTop_km) return 0.0;
    const double h = std::max(altitude_km, kClassicDragMinAltitude_km);
    double force = 1.1 * speed_kmps / (1.2 * h);
    if (h > 20.0) force /= h;
    return force;
}

glm::dvec3 classicDrag(const glm::dvec3& velocity_mps, double altitude_m) {
    const double speed = glm::length(velocity_mps);
    if (speed == 0.0) return glm::dvec3(0.0);
    const double force_N =
        classicDragMagnitude_MN(speed / kMetresPerKm, altitude_m / kMetresPerKm) * kNewtonsPerMN;
    return velocity_mps * (-force_N / speed);
}

double dynamicPressure(double density_kgpm3, double speed_mps) {
    return 0.5 * density_kgpm3 * speed_mps * speed_mps;
}

glm::dvec3 thrustForce(const glm::dvec3& thrustAxis, double thrust_N) {
    return thrustAxis * thrust_N;
}

double specificImpulse(double ispVacuum_s, double ispSeaLevel_s, double pressure_Pa) {
    return ispVacuum_s + (ispSeaLevel_s - ispVacuum_s) * (pressure_Pa / kSeaLevelPressure_Pa);
}

double massFlowRate(double thrust_N, double isp_s) {
    return thrust_N / (isp_s * kStandardGravity);
}

} // namespace ofs
