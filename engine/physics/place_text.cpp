// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/place_text.h"

#include <cmath>
#include <cstdio>

namespace ofs {

std::string formatLatLon(double latitude_deg, double longitude_deg, int decimals) {
    char text[80];
    std::snprintf(text, sizeof text, "%.*f°%c %.*f°%c", decimals, std::abs(latitude_deg),
                  latitude_deg < 0 ? 'S' : 'N', decimals, std::abs(longitude_deg),
                  longitude_deg < 0 ? 'W' : 'E');
    return text;
}

std::string formatFigures(const char* pattern, double a, double b, double c) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, a, b, c);
    return text;
}

} // namespace ofs
