// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's stars from the Yale Bright Star Catalogue as xplanet ships it (resources/stars/BSC:
// declination in degrees, right ascension in hours, visual magnitude, a quoted name, the
// catalogue's HR number, HD and SAO). The equatorial frame is the engine's (+Y the celestial
// north pole, RA 0 on +X, increasing toward -Z like longitude). Colours: the BSC's B-V index
// for the brightest stars, from a small table keyed by HR number (star_catalog.cpp); every
// other star is tinted by nothing but its magnitude.
#pragma once

#include <glm/vec3.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace ofs::ide::view3d {

struct Star {
    glm::dvec3 direction{0.0}; // unit vector
    double magnitude = 0.0;
    int hr = 0;             // BSC number, 0 when the line has none
    glm::vec3 colour{1.0f}; // linear RGB, brightest component 1
};

struct StarCatalog {
    std::vector<Star> stars;
    std::vector<std::string> errors; // "line N: why", for lines that were skipped
};

// Parses the catalogue's text; comment lines (#) and blank lines are skipped, a malformed line
// is reported and skipped, never fatal.
StarCatalog parseStarCatalog(std::string_view text);

// B-V colour index to an RGB tint (a blackbody-like ramp from blue-white to orange-red).
glm::vec3 colourForBv(double bv);
// The table's B-V for a star, or NaN when it has none.
double tabulatedBv(int hr);

} // namespace ofs::ide::view3d
