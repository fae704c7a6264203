// SPDX-License-Identifier: GPL-3.0-or-later
// What a body of the sky is, as data (read from resources/sky/bodies.json by
// engine/io/bodies_file.h): its gravity, its size, its oblateness and how it turns. SI inside:
// the file's km and degrees are converted by the reader.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ofs::sky {

// The bodies' ids, fixed: what a program and a scenario name them by.
enum BodyId : int {
    kSun = 0,
    kMercury = 1,
    kVenus = 2,
    kEarth = 3,
    kMoon = 4,
    kMars = 5,
    kJupiter = 6,
    kSaturn = 7,
    kUranus = 8,
    kNeptune = 9,
    kPluto = 10,
};
inline constexpr int kSolarSystemBodies = 11;

// The second zonal harmonic of the gravity field, with the radius it is normalised to.
struct ZonalJ2 {
    double j2 = 0.0;
    double referenceRadius_m = 0.0;
};

// An angle of the periodic terms: θ = θ0 + θ̇·d (d days since J2000 TDB), in degrees.
struct PeriodicAngle {
    double atJ2000_deg = 0.0;
    double rate_degPerDay = 0.0;
};

// IAU WGCCRE rotation elements: the north pole's right ascension α and declination δ in the
// ICRF, and the prime meridian's angle W along the equator from the node of the equator on the
// ICRF equator, as
//   α = α0 + α̇·T + Σ αk sin θk,   δ = δ0 + δ̇·T + Σ δk cos θk,   W = W0 + Ẇ·d + Ẅ·d² + Σ Wk sin θk
// with T Julian centuries and d days since J2000 TDB. A term list is empty or as long as the
// angles.
struct RotationElements {
    double poleRa0_deg = 0.0;
    double poleRaRate_degPerCentury = 0.0;
    double poleDec0_deg = 90.0;
    double poleDecRate_degPerCentury = 0.0;
    double meridian0_deg = 0.0;
    double meridianRate_degPerDay = 0.0;
    double meridianAcceleration_degPerDay2 = 0.0;
    std::vector<PeriodicAngle> angles;
    std::vector<double> raSin_deg;
    std::vector<double> decCos_deg;
    std::vector<double> meridianSin_deg;
};

struct BodySpec {
    int id = 0;
    std::string name;
    double gm_m3ps2 = 0.0; // of the body with its moons, as the ephemeris's barycentre
    double meanRadius_m = 0.0;
    double equatorialRadius_m = 0.0;
    std::optional<ZonalJ2> j2;
    RotationElements rotation;
};

// The bodies' file: where its figures come from, and the bodies in id order.
struct BodyCatalogue {
    std::string source;
    std::vector<BodySpec> bodies;
    [[nodiscard]] const BodySpec* find(int id) const {
        for (const BodySpec& body : bodies)
            if (body.id == id) return &body;
        return nullptr;
    }
};

} // namespace ofs::sky
