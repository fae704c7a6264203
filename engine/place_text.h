// A place on the planet as text ("30.000°N 30.000°E"): the impact event and the flight's
// summary write it alike.
#pragma once

#include <string>

namespace ofs {

// Hemispheres as letters, the degrees unsigned, `decimals` digits after the point.
std::string formatLatLon(double latitude_deg, double longitude_deg, int decimals = 3);

} // namespace ofs
