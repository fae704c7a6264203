// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's clock: a UTC date as ISO-8601 text turned into Barycentric Dynamical Time (TDB), the
// time argument of the JPL ephemerides and of the engine's sky (docs/design.md, "The real sky").
//
//   TAI = UTC + (TAI − UTC)          the IERS leap-second table, 10 s in 1972 to 37 s since 2017
//   TT  = TAI + 32.184 s             by definition
//   TDB = TT + (TDB − TT)            a periodic term under 1.7 ms (Fairhead & Bretagnon 1990, as
//                                    abridged in USNO Circular 179, Kaplan 2005, eq. 2.6)
//
// Dates from 1972-01-01 (before it UTC had no whole-second steps) to 2399-12-31 (the end of the
// Swiss Ephemeris' basic data). No leap second has been announced after 2017-01-01: a later date
// is taken at TAI − UTC = 37 s.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace ofs::sky {

inline constexpr double kJ2000JulianDate = 2451545.0; // 2000-01-01 12:00:00 TDB (and TT)
inline constexpr double kTtMinusTai_s = 32.184;
inline constexpr double kSecondsPerJulianCentury = 36525.0 * 86400.0;

// A moment in TDB: seconds since J2000.0 (2000-01-01T12:00:00 TDB). A double keeps 0.1 µs over
// the four centuries the sky covers.
struct Tdb {
    double sinceJ2000_s = 0.0;
    [[nodiscard]] double julianDate() const { return kJ2000JulianDate + sinceJ2000_s / 86400.0; }
    [[nodiscard]] double daysSinceJ2000() const { return sinceJ2000_s / 86400.0; }
    [[nodiscard]] double centuriesSinceJ2000() const {
        return sinceJ2000_s / kSecondsPerJulianCentury;
    }
    friend bool operator==(const Tdb&, const Tdb&) = default;
};

// A calendar date and time of day in UTC. `second` may reach 60 only in a leap second.
struct UtcTime {
    int year = 2000;
    int month = 1;
    int day = 1;
    int hour = 0;
    int minute = 0;
    double second = 0.0;
};

inline constexpr int kFirstYear = 1972;
inline constexpr int kLastYear = 2399;

// "2027-01-01T00:00:00Z", "2027-01-01T00:00:00.25Z" or "2027-01-01" (midnight). The zone is Z
// (or +00:00). nullopt, with `error` saying what is wrong, for anything else (also a date out of
// the range, a day the month lacks, a second 60 that is no leap second).
std::optional<UtcTime> parseUtc(std::string_view text, std::string* error = nullptr);

// TAI − UTC in seconds at that moment (a leap second counts with the day it ends).
int taiMinusUtc_s(const UtcTime& utc);

// TDB − TT in seconds at a moment given in TT (or TDB: the difference between them changes it by
// less than 1e-13 s).
double tdbMinusTt_s(double ttSinceJ2000_s);

// TT seconds since J2000.0 (2000-01-01T12:00:00 TT) of a UTC moment.
double ttSinceJ2000_s(const UtcTime& utc);
Tdb tdbFromUtc(const UtcTime& utc);

// parseUtc, then tdbFromUtc.
std::optional<Tdb> tdbFromIso(std::string_view text, std::string* error = nullptr);

// The UTC moment as "YYYY-MM-DDTHH:MM:SS.sssZ" (milliseconds), for outputs.
std::string isoText(const UtcTime& utc);

} // namespace ofs::sky
