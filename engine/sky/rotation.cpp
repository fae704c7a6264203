// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/rotation.h"

#include <cmath>

namespace ofs::sky {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double radians(double degrees) {
    return degrees * (kPi / 180.0);
}

} // namespace

Orientation orientationAt(const RotationElements& r, Tdb t) {
    const double d = t.daysSinceJ2000();
    const double T = t.centuriesSinceJ2000();
    Orientation o;
    o.poleRa_deg = r.poleRa0_deg + r.poleRaRate_degPerCentury * T;
    o.poleDec_deg = r.poleDec0_deg + r.poleDecRate_degPerCentury * T;
    o.meridian_deg =
        r.meridian0_deg + r.meridianRate_degPerDay * d + r.meridianAcceleration_degPerDay2 * d * d;
    for (std::size_t k = 0; k < r.angles.size(); ++k) {
        const double theta = radians(r.angles[k].atJ2000_deg + r.angles[k].rate_degPerDay * d);
        if (k < r.raSin_deg.size()) o.poleRa_deg += r.raSin_deg[k] * std::sin(theta);
        if (k < r.decCos_deg.size()) o.poleDec_deg += r.decCos_deg[k] * std::cos(theta);
        if (k < r.meridianSin_deg.size()) o.meridian_deg += r.meridianSin_deg[k] * std::sin(theta);
    }
    return o;
}

glm::dmat3 bodyToIcrf(const Orientation& o) {
    const double a = radians(o.poleRa_deg + 90.0);
    const double b = radians(90.0 - o.poleDec_deg);
    const double w = radians(std::fmod(o.meridian_deg, 360.0));
    // glm is column-major: m[c][r].
    const glm::dmat3 rz1(std::cos(a), std::sin(a), 0.0, -std::sin(a), std::cos(a), 0.0, 0.0, 0.0,
                         1.0);
    const glm::dmat3 rx(1.0, 0.0, 0.0, 0.0, std::cos(b), std::sin(b), 0.0, -std::sin(b),
                        std::cos(b));
    const glm::dmat3 rz2(std::cos(w), std::sin(w), 0.0, -std::sin(w), std::cos(w), 0.0, 0.0, 0.0,
                         1.0);
    return rz1 * rx * rz2;
}

glm::dvec3 poleIcrf(const Orientation& o) {
    const double ra = radians(o.poleRa_deg);
    const double dec = radians(o.poleDec_deg);
    return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

double spinRate_radps(const RotationElements& rotation) {
    return radians(rotation.meridianRate_degPerDay) / 86400.0;
}

} // namespace ofs::sky
