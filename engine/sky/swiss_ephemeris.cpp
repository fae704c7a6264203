// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/swiss_ephemeris.h"

#include "engine/sky/body.h"

#include <swephexp.h>

#include <array>
#include <cstdlib>
#include <mutex>
#include <string>

namespace ofs::sky {

namespace {

// The library's planet numbers for our ids.
constexpr std::array<int, kSolarSystemBodies> kSweBody{
    SE_SUN,     SE_MERCURY, SE_VENUS,  SE_EARTH,   SE_MOON,  SE_MARS,
    SE_JUPITER, SE_SATURN,  SE_URANUS, SE_NEPTUNE, SE_PLUTO,
};

// Geometric barycentric ICRF positions and velocities, from the compressed DE files only (no
// Moshier fallback: the flag that comes back says which was used).
constexpr int kFlags = SEFLG_SWIEPH | SEFLG_BARYCTR | SEFLG_J2000 | SEFLG_ICRS | SEFLG_EQUATORIAL |
                       SEFLG_XYZ | SEFLG_SPEED | SEFLG_TRUEPOS | SEFLG_NONUT | SEFLG_NOABERR |
                       SEFLG_NOGDEFL;

// The files swe-basic-data holds: planets, the Moon, for 1800–2399.
constexpr const char* kPlanetFile = "sepl_18.se1";
constexpr const char* kMoonFile = "semo_18.se1";

std::mutex& libraryLock() {
    static std::mutex lock;
    return lock;
}

std::string missingData(const std::filesystem::path& dir, const char* file) {
    return "the Swiss Ephemeris data file " + (dir / file).string() +
           " is missing (install Debian's swe-basic-data, or set SE_EPHE_PATH to the folder "
           "that holds " +
           file + ")";
}

} // namespace

std::filesystem::path swissEphemerisDir() {
    if (const char* path = std::getenv("SE_EPHE_PATH"); path && *path) return path;
    return OFS_SWE_EPHE_DIR;
}

std::vector<BodyState> swissEphemerisStates(std::span<const int> ids, Tdb t,
                                            const std::filesystem::path& dataDir) {
    std::error_code error;
    for (const char* file : {kPlanetFile, kMoonFile})
        if (!std::filesystem::is_regular_file(dataDir / file, error))
            throw EphemerisDataError(missingData(dataDir, file));
    const double jd = t.julianDate();
    // The basic files' span, inside which the library reads them (2378496.5 is 1800-01-01).
    if (!(jd >= 2378496.5 && jd < 2597641.5))
        throw EphemerisDataError("the Swiss Ephemeris' basic data covers 1800 to 2399, not JD " +
                                 std::to_string(jd));
    const double auPerDay = kAstronomicalUnit_m / 86400.0;
    std::vector<BodyState> states;
    const std::lock_guard<std::mutex> hold(libraryLock());
    std::string dir = dataDir.string();
    swe_set_ephe_path(dir.data());
    for (const int id : ids) {
        if (id < 0 || id >= kSolarSystemBodies)
            throw EphemerisDataError("no body with id " + std::to_string(id) +
                                     " in the Swiss Ephemeris");
        std::array<double, 6> x{};
        char message[AS_MAXCH] = "";
        // The library's time argument is the DE's, TDB.
        const int used = swe_calc(jd, kSweBody[id], kFlags, x.data(), message);
        if (used < 0) {
            swe_close();
            throw EphemerisDataError(std::string("the Swiss Ephemeris failed: ") + message);
        }
        if ((used & SEFLG_SWIEPH) == 0) {
            swe_close();
            throw EphemerisDataError(missingData(dataDir, id == kMoon ? kMoonFile : kPlanetFile) +
                                     ": " + message);
        }
        states.push_back({glm::dvec3(x[0], x[1], x[2]) * kAstronomicalUnit_m,
                          glm::dvec3(x[3], x[4], x[5]) * auPerDay});
    }
    swe_close();
    return states;
}

} // namespace ofs::sky
