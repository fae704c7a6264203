// SPDX-License-Identifier: GPL-3.0-or-later
// Osculating orbital elements and the two-body conic: what the rocket would do from
// here with the engine off and no air. Planet-centred inertial frame, +Y the north pole, SI.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

namespace ofs {

struct OrbitalElements {
    double semiMajorAxis_m = 0.0; // negative when hyperbolic, infinite when parabolic
    double eccentricity = 0.0;
    glm::dvec3 eccentricityVector{0.0}; // toward the periapsis, its length the eccentricity
    double inclination_rad = 0.0;       // against the equator (the XZ plane)
    double periapsisRadius_m = 0.0;
    double apoapsisRadius_m = 0.0; // infinite when unbound
    double periapsisAltitude_m = 0.0;
    double apoapsisAltitude_m = 0.0; // infinite when unbound
    double period_s = 0.0;           // 0 when unbound
    double trueAnomaly_rad = 0.0;    // 0 at periapsis, in [0, 2π)
    double timeToPeriapsis_s = 0.0;  // next passage; for an unbound orbit after it, infinite
    double timeToApoapsis_s = 0.0;   // infinite when unbound
    double specificEnergy_Jpkg = 0.0;
    bool bound = false;
};

// The readouts the bus shows every tick (TM_APOGEE … TM_PERIOD): cheaper than the full set,
// no anomalies and no times.
OrbitalElements shapeElements(const glm::dvec3& r, const glm::dvec3& v, double mu,
                              double planetRadius_m);
// Everything, including the true anomaly and the times to the apsides.
OrbitalElements osculatingElements(const glm::dvec3& r, const glm::dvec3& v, double mu,
                                   double planetRadius_m);

struct StateVector {
    glm::dvec3 position_m{0.0};
    glm::dvec3 velocity_mps{0.0};
};

// The exact two-body state `dt_s` later (universal variables, any conic).
StateVector propagateKepler(const StateVector& state, double mu, double dt_s);

// `count` points of the conic through the state, for drawing: a whole ellipse, or the part of a
// hyperbola or parabola within `maxRadius_m` of the centre.
std::vector<glm::dvec3> conicPoints(const StateVector& state, double mu, int count,
                                    double maxRadius_m);

} // namespace ofs
