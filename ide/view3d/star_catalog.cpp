// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/view3d/star_catalog.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace ofs::ide::view3d {

namespace {

// B-V of the brightest stars, HR number first, as listed in the BSC 5th revised edition
// (rounded to 0.01). Anything not here is drawn white.
struct BvEntry {
    int hr;
    double bv;
};
constexpr BvEntry kBvTable[] = {
    {2491, 0.00},  // Sirius
    {2326, 0.15},  // Canopus
    {5340, 1.23},  // Arcturus
    {5459, 0.71},  // Alpha Centauri A
    {7001, 0.00},  // Vega
    {1708, 0.80},  // Capella
    {1713, -0.03}, // Rigel
    {2943, 0.42},  // Procyon
    {472, -0.16},  // Achernar
    {2061, 1.85},  // Betelgeuse
    {5267, -0.23}, // Hadar
    {7557, 0.22},  // Altair
    {1457, 1.54},  // Aldebaran
    {6134, 1.83},  // Antares
    {5056, -0.23}, // Spica
    {2990, 1.00},  // Pollux
    {8728, 0.09},  // Fomalhaut
    {7924, 0.09},  // Deneb
    {4853, -0.23}, // Mimosa
    {4730, -0.24}, // Acrux
    {3982, -0.11}, // Regulus
    {2618, -0.21}, // Adhara
    {6527, -0.22}, // Shaula
    {1790, -0.22}, // Bellatrix
    {1791, -0.13}, // Elnath
    {1903, -0.19}, // Alnilam
    {1948, -0.21}, // Alnitak
    {4905, -0.02}, // Alioth
    {4301, 1.07},  // Dubhe
    {1017, 0.48},  // Mirfak
    {424, 0.60},   // Polaris
    {3748, 1.44},  // Alphard
    {617, 1.15},   // Hamal
    {168, 1.17},   // Schedar
    {5563, 1.47},  // Kochab
    {337, 1.58},   // Mirach
    {4763, 1.60},  // Gacrux
    {8308, 1.52},  // Enif
    {6556, 0.15},  // Rasalhague
};

bool parseDouble(std::string_view field, double& out) {
    const char* begin = field.data();
    const char* end = begin + field.size();
    while (begin < end && *begin == ' ')
        ++begin;
    if (begin < end && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, out);
    return ec == std::errc() && ptr == end;
}

// Splits the line into its whitespace-separated fields, keeping a quoted name as one field.
std::vector<std::string_view> fields(std::string_view line) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
            ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        if (line[i] == '"') {
            j = line.find('"', i + 1);
            j = j == std::string_view::npos ? line.size() : j + 1;
        } else {
            while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r')
                ++j;
        }
        out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

} // namespace

double tabulatedBv(int hr) {
    for (const BvEntry& e : kBvTable)
        if (e.hr == hr) return e.bv;
    return std::nan("");
}

glm::vec3 colourForBv(double bv) {
    // A piecewise ramp through the colours of O/B (blue-white), A (white), G (yellow-white),
    // K (orange) and M (orange-red) stars; close enough for points a few pixels wide.
    struct Knot {
        double bv;
        glm::vec3 rgb;
    };
    static constexpr Knot kRamp[] = {{-0.4, {0.61f, 0.70f, 1.00f}}, {0.0, {0.85f, 0.89f, 1.00f}},
                                     {0.4, {1.00f, 0.98f, 0.95f}},  {0.8, {1.00f, 0.91f, 0.76f}},
                                     {1.2, {1.00f, 0.80f, 0.56f}},  {2.0, {1.00f, 0.64f, 0.38f}}};
    if (std::isnan(bv)) return {1.0f, 1.0f, 1.0f};
    if (bv <= kRamp[0].bv) return kRamp[0].rgb;
    for (std::size_t i = 1; i < std::size(kRamp); ++i) {
        if (bv <= kRamp[i].bv) {
            const float t =
                static_cast<float>((bv - kRamp[i - 1].bv) / (kRamp[i].bv - kRamp[i - 1].bv));
            return kRamp[i - 1].rgb + (kRamp[i].rgb - kRamp[i - 1].rgb) * t;
        }
    }
    return kRamp[std::size(kRamp) - 1].rgb;
}

StarCatalog parseStarCatalog(std::string_view text) {
    StarCatalog catalog;
    std::size_t start = 0;
    int lineNumber = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        ++lineNumber;
        const std::vector<std::string_view> f = fields(line);
        if (f.empty() || f[0].front() == '#') continue;
        double dec = 0, ra = 0, mag = 0;
        if (f.size() < 3 || !parseDouble(f[0], dec) || !parseDouble(f[1], ra) ||
            !parseDouble(f[2], mag) || std::abs(dec) > 90.0 || ra < 0.0 || ra >= 24.0) {
            catalog.errors.push_back("line " + std::to_string(lineNumber) +
                                     ": expected declination (deg), right ascension (h), "
                                     "magnitude");
            continue;
        }
        Star s;
        const double d = dec * M_PI / 180.0, a = ra * M_PI / 12.0;
        s.direction = {std::cos(d) * std::cos(a), std::sin(d), -std::cos(d) * std::sin(a)};
        s.magnitude = mag;
        if (f.size() >= 5) {
            double hr = 0;
            if (parseDouble(f[4], hr)) s.hr = static_cast<int>(hr);
        }
        s.colour = colourForBv(tabulatedBv(s.hr));
        catalog.stars.push_back(s);
    }
    return catalog;
}

} // namespace ofs::ide::view3d
