// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/readout_meaning.h"

#include "engine/physics/atmosphere.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace ofs {

bool hasAir(double altitude_m, AtmosphereModel atmosphere) {
    // ussa76() gives a positive density up to the top inclusive, none above it (or for NaN).
    return atmosphere != AtmosphereModel::None && altitude_m <= kAtmosphereTop_m;
}

bool hasOrbitPlane(const glm::dvec3& position, const glm::dvec3& velocity) {
    const double h = glm::length(glm::cross(position, velocity));
    const double scale = glm::length(position) * glm::length(velocity);
    // At rest (scale 0) there is no plane either; NaN compares false: no plane.
    return scale > 0.0 && h > kOrbitPlaneMinSine * scale;
}

ReadoutMeaning readoutMeaning(const Readout& readout, AtmosphereModel atmosphere) {
    return {hasAir(readout.altitude_m, atmosphere),
            hasOrbitPlane(readout.position_m, readout.velocity_mps)};
}

} // namespace ofs
