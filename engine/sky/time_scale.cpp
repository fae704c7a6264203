// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/time_scale.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace ofs::sky {

namespace {

struct LeapStep {
    int year;
    int month; // the step takes effect at 00:00:00 UTC on the first of this month
    int taiMinusUtc_s;
};

// IERS Bulletin C: every step of TAI − UTC since 1972 (the last, 2017-01-01, is still in force).
constexpr std::array<LeapStep, 28> kLeapSteps{{
    {1972, 1, 10}, {1972, 7, 11}, {1973, 1, 12}, {1974, 1, 13}, {1975, 1, 14}, {1976, 1, 15},
    {1977, 1, 16}, {1978, 1, 17}, {1979, 1, 18}, {1980, 1, 19}, {1981, 7, 20}, {1982, 7, 21},
    {1983, 7, 22}, {1985, 7, 23}, {1988, 1, 24}, {1990, 1, 25}, {1991, 1, 26}, {1992, 7, 27},
    {1993, 7, 28}, {1994, 7, 29}, {1996, 1, 30}, {1997, 7, 31}, {1999, 1, 32}, {2006, 1, 33},
    {2009, 1, 34}, {2012, 7, 35}, {2015, 7, 36}, {2017, 1, 37},
}};

// Days from 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long daysFromCivil(int y, int m, int d) {
    y -= m <= 2 ? 1 : 0;
    const long era = (y >= 0 ? y : y - 399) / 400;
    const long yoe = y - era * 400;
    const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

bool isLeapYear(int y) {
    return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}

int daysInMonth(int y, int m) {
    static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    return m == 2 && isLeapYear(y) ? 29 : kDays[m - 1];
}

// Whether a leap second ends this day (the next day starts a step of the table).
bool endsWithLeapSecond(int y, int m, int d) {
    if (d != daysInMonth(y, m)) return false;
    const int nextYear = m == 12 ? y + 1 : y;
    const int nextMonth = m == 12 ? 1 : m + 1;
    for (std::size_t i = 1; i < kLeapSteps.size(); ++i)
        if (kLeapSteps[i].year == nextYear && kLeapSteps[i].month == nextMonth) return true;
    return false;
}

bool digits(std::string_view text, std::size_t at, std::size_t count, int& out) {
    if (at + count > text.size()) return false;
    out = 0;
    for (std::size_t i = at; i < at + count; ++i) {
        if (text[i] < '0' || text[i] > '9') return false;
        out = out * 10 + (text[i] - '0');
    }
    return true;
}

std::optional<UtcTime> failure(std::string* error, const std::string& message) {
    if (error) *error = message;
    return std::nullopt;
}

constexpr const char* kForm = "expected a UTC time as YYYY-MM-DDTHH:MM:SS[.fff]Z (or YYYY-MM-DD)";

} // namespace

std::optional<UtcTime> parseUtc(std::string_view text, std::string* error) {
    UtcTime t;
    if (text.size() > 40 || !digits(text, 0, 4, t.year) || text.size() < 10 || text[4] != '-' ||
        !digits(text, 5, 2, t.month) || text[7] != '-' || !digits(text, 8, 2, t.day))
        return failure(error, kForm);
    if (text.size() > 10) {
        std::string_view rest = text.substr(10);
        if (rest.size() < 10 || (rest[0] != 'T' && rest[0] != ' ') || !digits(rest, 1, 2, t.hour) ||
            rest[3] != ':' || !digits(rest, 4, 2, t.minute) || rest[6] != ':')
            return failure(error, kForm);
        rest = rest.substr(7);
        std::size_t zone = rest.find_first_of("Z+");
        if (zone == std::string_view::npos ||
            (rest.substr(zone) != "Z" && rest.substr(zone) != "+00:00"))
            return failure(error, std::string(kForm) + " (the zone must be Z)");
        const std::string_view secondText = rest.substr(0, zone);
        if (secondText.size() < 2 || secondText[0] < '0' || secondText[0] > '9' ||
            secondText[1] < '0' || secondText[1] > '9' ||
            (secondText.size() > 2 && (secondText[2] != '.' || secondText.size() == 3)))
            return failure(error, kForm);
        for (std::size_t i = 3; i < secondText.size(); ++i)
            if (secondText[i] < '0' || secondText[i] > '9') return failure(error, kForm);
        const auto [end, ec] =
            std::from_chars(secondText.data(), secondText.data() + secondText.size(), t.second);
        if (ec != std::errc{} || end != secondText.data() + secondText.size())
            return failure(error, kForm);
    }
    if (t.year < kFirstYear || t.year > kLastYear)
        return failure(error, "the year must be from " + std::to_string(kFirstYear) + " to " +
                                  std::to_string(kLastYear) + ", got " + std::to_string(t.year));
    if (t.month < 1 || t.month > 12) return failure(error, "no month " + std::to_string(t.month));
    if (t.day < 1 || t.day > daysInMonth(t.year, t.month))
        return failure(error, "no day " + std::to_string(t.day) + " in that month");
    if (t.hour > 23 || t.minute > 59) return failure(error, "the time of day is out of range");
    const bool leap = t.hour == 23 && t.minute == 59 && endsWithLeapSecond(t.year, t.month, t.day);
    if (t.second >= (leap ? 61.0 : 60.0))
        return failure(error, leap ? "the second must be under 61"
                                   : "the second must be under 60 (60 only in a leap second)");
    return t;
}

int taiMinusUtc_s(const UtcTime& utc) {
    int offset = kLeapSteps.front().taiMinusUtc_s;
    for (const LeapStep& step : kLeapSteps)
        if (utc.year > step.year || (utc.year == step.year && utc.month >= step.month))
            offset = step.taiMinusUtc_s;
    return offset;
}

double tdbMinusTt_s(double ttSinceJ2000_s) {
    const double t = ttSinceJ2000_s / kSecondsPerJulianCentury;
    // Kaplan (2005), USNO Circular 179, eq. 2.6: the terms of Fairhead & Bretagnon (1990) above
    // 2 µs; within 10 µs of the whole series from 1600 to 2200. Summed in this order.
    double sum = 0.001657 * std::sin(628.3076 * t + 6.2401);
    sum += 0.000022 * std::sin(575.3385 * t + 4.2970);
    sum += 0.000014 * std::sin(1256.6152 * t + 6.1969);
    sum += 0.000005 * std::sin(606.9777 * t + 4.0212);
    sum += 0.000005 * std::sin(52.9691 * t + 0.4444);
    sum += 0.000002 * std::sin(21.3299 * t + 5.5431);
    sum += 0.000010 * t * std::sin(628.3076 * t + 4.2490);
    return sum;
}

double ttSinceJ2000_s(const UtcTime& utc) {
    const long days = daysFromCivil(utc.year, utc.month, utc.day) - daysFromCivil(2000, 1, 1);
    // Whole seconds first, exactly, then the fraction: no rounding until the last additions.
    const long whole =
        days * 86400L + utc.hour * 3600L + utc.minute * 60L - 43200L + taiMinusUtc_s(utc);
    return static_cast<double>(whole) + (utc.second + kTtMinusTai_s);
}

Tdb tdbFromUtc(const UtcTime& utc) {
    const double tt = ttSinceJ2000_s(utc);
    return Tdb{tt + tdbMinusTt_s(tt)};
}

std::optional<Tdb> tdbFromIso(std::string_view text, std::string* error) {
    const std::optional<UtcTime> utc = parseUtc(text, error);
    if (!utc) return std::nullopt;
    return tdbFromUtc(*utc);
}

std::string isoText(const UtcTime& utc) {
    char text[48];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%06.3fZ", utc.year, utc.month,
                  utc.day, utc.hour, utc.minute, utc.second);
    return text;
}

} // namespace ofs::sky
