// SPDX-License-Identifier: GPL-3.0-or-later
// The texts the events and the flight's summary share: a place on the planet
// ("30.000°N 30.000°E"), and figures put into a printf pattern.
#pragma once

#include <string>

namespace ofs {

// Hemispheres as letters, the degrees unsigned, `decimals` digits after the point.
std::string formatLatLon(double latitude_deg, double longitude_deg, int decimals = 3);

// `pattern` (printf's, up to three doubles) filled in; at most 159 characters.
std::string formatFigures(const char* pattern, double a, double b = 0.0, double c = 0.0);

} // namespace ofs
