// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/orbit.h"

#include "engine/physics/units.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace ofs {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr glm::dvec3 kNorth{0.0, 1.0, 0.0};

// Stumpff functions C(z) and S(z) of the universal-variable formulation.
double stumpffC(double z) {
    if (z > 1e-6) return (1.0 - std::cos(std::sqrt(z))) / z;
    if (z < -1e-6) return (std::cosh(std::sqrt(-z)) - 1.0) / (-z);
    return 0.5 - z / 24.0 + z * z / 720.0;
}
double stumpffS(double z) {
    if (z > 1e-6) {
        const double s = std::sqrt(z);
        return (s - std::sin(s)) / (s * s * s);
    }
    if (z < -1e-6) {
        const double s = std::sqrt(-z);
        return (std::sinh(s) - s) / (s * s * s);
    }
    return 1.0 / 6.0 - z / 120.0 + z * z / 5040.0;
}

} // namespace

OrbitalElements shapeElements(const glm::dvec3& r, const glm::dvec3& v, double mu,
                              double planetRadius_m) {
    OrbitalElements e;
    const double rn = glm::length(r);
    const glm::dvec3 h = glm::cross(r, v);
    const double hn = glm::length(h);
    e.specificEnergy_Jpkg = 0.5 * glm::dot(v, v) - mu / rn;
    e.eccentricityVector = glm::cross(v, h) / mu - r / rn;
    e.eccentricity = glm::length(e.eccentricityVector);
    e.inclination_rad = hn > 0.0 ? std::acos(std::clamp(glm::dot(h, kNorth) / hn, -1.0, 1.0)) : 0.0;
    // The semi-latus rectum gives the periapsis for every conic without cancellation.
    const double p = hn * hn / mu;
    e.periapsisRadius_m = p / (1.0 + e.eccentricity);
    e.bound = e.specificEnergy_Jpkg < 0.0;
    e.semiMajorAxis_m =
        e.specificEnergy_Jpkg != 0.0 ? -mu / (2.0 * e.specificEnergy_Jpkg) : kInfinity;
    if (e.bound) {
        // Not p/(1-e): that is 0/0 for a rocket at rest or flying straight up, whose apoapsis
        // is still well defined (the top of its climb).
        e.apoapsisRadius_m = 2.0 * e.semiMajorAxis_m - e.periapsisRadius_m;
        e.period_s =
            2.0 * kPi * std::sqrt(e.semiMajorAxis_m * e.semiMajorAxis_m * e.semiMajorAxis_m / mu);
    } else {
        e.apoapsisRadius_m = kInfinity;
        e.period_s = 0.0;
    }
    e.periapsisAltitude_m = e.periapsisRadius_m - planetRadius_m;
    e.apoapsisAltitude_m = e.apoapsisRadius_m - planetRadius_m;
    return e;
}

OrbitalElements osculatingElements(const glm::dvec3& r, const glm::dvec3& v, double mu,
                                   double planetRadius_m) {
    OrbitalElements e = shapeElements(r, v, mu, planetRadius_m);
    const double rn = glm::length(r);
    const double radialSpeed = glm::dot(r, v) / rn;
    const glm::dvec3& eVector = e.eccentricityVector;
    // A circular orbit has no periapsis; measure from the current point so the numbers stay
    // defined (the times to the apsides then read 0 and half a period).
    if (e.eccentricity > 1e-11) {
        const double c = std::clamp(glm::dot(eVector, r) / (e.eccentricity * rn), -1.0, 1.0);
        e.trueAnomaly_rad = std::acos(c);
        if (radialSpeed < 0.0) e.trueAnomaly_rad = 2.0 * kPi - e.trueAnomaly_rad;
    }
    const double nu = e.trueAnomaly_rad;
    const double ecc = e.eccentricity;
    if (e.bound) {
        const double n = 2.0 * kPi / e.period_s;
        const double E = 2.0 * std::atan2(std::sqrt(std::max(0.0, 1.0 - ecc)) * std::sin(0.5 * nu),
                                          std::sqrt(1.0 + ecc) * std::cos(0.5 * nu));
        double M = E - ecc * std::sin(E);
        if (M < 0.0) M += 2.0 * kPi;
        e.timeToPeriapsis_s = (2.0 * kPi - M) / n;
        if (e.timeToPeriapsis_s >= e.period_s) e.timeToPeriapsis_s -= e.period_s;
        double toApo = (kPi - M) / n;
        if (toApo < 0.0) toApo += e.period_s;
        e.timeToApoapsis_s = toApo;
    } else {
        e.timeToApoapsis_s = kInfinity;
        e.timeToPeriapsis_s = kInfinity;
        if (radialSpeed < 0.0 && ecc > 1.0) {
            // Still falling toward the periapsis of a hyperbola.
            const double a = -e.semiMajorAxis_m;
            const double F =
                2.0 * std::atanh(std::sqrt((ecc - 1.0) / (ecc + 1.0)) * std::tan(0.5 * nu));
            const double M = ecc * std::sinh(F) - F;
            e.timeToPeriapsis_s = -M / std::sqrt(mu / (a * a * a));
        }
    }
    return e;
}

StateVector propagateKepler(const StateVector& state, double mu, double dt_s) {
    const glm::dvec3& r0 = state.position_m;
    const glm::dvec3& v0 = state.velocity_mps;
    const double r0n = glm::length(r0);
    const double vr0 = glm::dot(r0, v0) / r0n;
    const double alpha = 2.0 / r0n - glm::dot(v0, v0) / mu; // 1/a
    const double sqrtMu = std::sqrt(mu);

    // Newton on the universal Kepler equation for χ.
    double chi = sqrtMu * std::abs(alpha) * dt_s;
    if (alpha <= 1e-15) chi = sqrtMu * dt_s / r0n;
    for (int i = 0; i < 100; ++i) {
        const double z = alpha * chi * chi;
        const double C = stumpffC(z);
        const double S = stumpffS(z);
        const double f = r0n * vr0 / sqrtMu * chi * chi * C +
                         (1.0 - alpha * r0n) * chi * chi * chi * S + r0n * chi - sqrtMu * dt_s;
        const double df =
            r0n * vr0 / sqrtMu * chi * (1.0 - z * S) + (1.0 - alpha * r0n) * chi * chi * C + r0n;
        const double step = f / df;
        chi -= step;
        if (std::abs(step) <= 1e-15 * std::max(1.0, std::abs(chi))) break;
    }
    const double z = alpha * chi * chi;
    const double C = stumpffC(z);
    const double S = stumpffS(z);
    const double f = 1.0 - chi * chi / r0n * C;
    const double g = dt_s - chi * chi * chi / sqrtMu * S;
    StateVector out;
    out.position_m = f * r0 + g * v0;
    const double rn = glm::length(out.position_m);
    const double fdot = sqrtMu / (rn * r0n) * (alpha * chi * chi * chi * S - chi);
    const double gdot = 1.0 - chi * chi / rn * C;
    out.velocity_mps = fdot * r0 + gdot * v0;
    return out;
}

std::vector<glm::dvec3> conicPoints(const StateVector& state, double mu, int count,
                                    double maxRadius_m) {
    std::vector<glm::dvec3> points;
    if (count < 2) return points;
    const glm::dvec3& r = state.position_m;
    const glm::dvec3& v = state.velocity_mps;
    const glm::dvec3 h = glm::cross(r, v);
    const double hn = glm::length(h);
    if (hn == 0.0) return points; // radial fall: the conic is a line
    const double rn = glm::length(r);
    const glm::dvec3 eVector = glm::cross(v, h) / mu - r / rn;
    const double ecc = glm::length(eVector);
    // Perifocal frame: P toward periapsis (the current point for a circle), Q 90° ahead.
    const glm::dvec3 P = ecc > 1e-11 ? eVector / ecc : r / rn;
    const glm::dvec3 Q = glm::cross(h / hn, P);
    const double p = hn * hn / mu;
    double nuMax = kPi;
    if (ecc >= 1.0) {
        // Up to maxRadius, and short of the asymptote.
        const double cosLimit = std::clamp((p / maxRadius_m - 1.0) / ecc, -1.0, 1.0);
        nuMax = std::min(std::acos(cosLimit), std::acos(-1.0 / ecc) - 1e-6);
    }
    points.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        const double nu = -nuMax + 2.0 * nuMax * i / (ecc < 1.0 ? count : count - 1);
        const double radius = p / (1.0 + ecc * std::cos(nu));
        points.push_back(radius * (std::cos(nu) * P + std::sin(nu) * Q));
    }
    return points;
}

} // namespace ofs
