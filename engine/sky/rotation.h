// SPDX-License-Identifier: GPL-3.0-or-later
// How a body is turned at a moment (IAU WGCCRE rotation elements, engine/sky/body.h): its pole,
// its prime meridian, and the rotation from its body-fixed axes to the ICRF.
#pragma once

#include "engine/sky/body.h"
#include "engine/sky/time_scale.h"

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace ofs::sky {

struct Orientation {
    double poleRa_deg = 0.0;
    double poleDec_deg = 90.0;
    double meridian_deg = 0.0; // W, not reduced to [0, 360)
};

Orientation orientationAt(const RotationElements& rotation, Tdb t);

// Columns: the body-fixed x (the prime meridian on the equator), y (90° east) and z (the north
// pole), in ICRF coordinates. R = Rz(α + 90°) · Rx(90° − δ) · Rz(W).
glm::dmat3 bodyToIcrf(const Orientation& orientation);

// The pole as an ICRF unit vector.
glm::dvec3 poleIcrf(const Orientation& orientation);

// The body's spin rate about its pole, rad/s (Ẇ only: the periodic terms are librations).
double spinRate_radps(const RotationElements& rotation);

} // namespace ofs::sky
