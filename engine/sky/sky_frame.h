// SPDX-License-Identifier: GPL-3.0-or-later
// The engine's axes on the sky: engine (X, Y, Z) = ICRF (x, z, −y), so +Y is the celestial north
// pole and +X the equinox, as the planet-centred frame has +Y through the north pole. A rotation
// (a swap and a sign), so the conversion is exact both ways.
#pragma once

#include <glm/vec3.hpp>

namespace ofs::sky {

inline glm::dvec3 engineFromIcrf(const glm::dvec3& icrf) {
    return {icrf.x, icrf.z, -icrf.y};
}

inline glm::dvec3 icrfFromEngine(const glm::dvec3& engine) {
    return {engine.x, -engine.z, engine.y};
}

} // namespace ofs::sky
