// SPDX-License-Identifier: GPL-3.0-or-later
// UTC text to TDB (engine/sky/time_scale.h). The references: the J2000 epoch by definition
// (2000-01-01T11:58:55.816 UTC is 12:00:00 TT); TT from libswe's swe_utc_to_jd (Swiss
// Ephemeris 2.10.03) and ERFA's utctai/taitt (2.0.0), which agree with each other; TDB − TT from
// ERFA's dtdb at the geocentre (the whole Fairhead & Bretagnon series).
#include "engine/sky/time_scale.h"

#include <QTest>

#include <cmath>
#include <string>

using namespace ofs::sky;

namespace {

double ttOf(const char* iso) {
    std::string error;
    const auto utc = parseUtc(iso, &error);
    if (!utc) qFatal("%s: %s", iso, error.c_str());
    return ttSinceJ2000_s(*utc);
}

bool refused(const char* iso, const char* part) {
    std::string error;
    return !parseUtc(iso, &error) && error.find(part) != std::string::npos;
}

} // namespace

class TestTimeScale : public QObject {
    Q_OBJECT
private slots:
    void theJ2000EpochInUtcIsNoonTt() {
        QCOMPARE(ttOf("2000-01-01T11:58:55.816Z"), 0.0);
        const auto tdb = tdbFromIso("2000-01-01T11:58:55.816Z");
        QVERIFY(tdb);
        // TDB − TT at J2000 (ERFA dtdb: −99.307 µs).
        QVERIFY(std::abs(tdb->sinceJ2000_s - (-9.930719894379447e-05)) < 1.0e-5);
        QVERIFY(std::abs(tdb->julianDate() - kJ2000JulianDate) < 1.0e-9);
    }

    void ttAgreesWithTheSwissEphemerisAndErfa() {
        // swe_utc_to_jd's TT Julian dates, as seconds from J2000 (ERFA gives the same to 1 µs).
        QVERIFY(std::abs(ttOf("2027-01-01T00:00:00Z") - 852033669.184) < 1.0e-5);
        QVERIFY(std::abs(ttOf("2017-01-01T00:00:00Z") - 536500869.184) < 1.0e-5);
        QVERIFY(std::abs(ttOf("1972-01-01T00:00:00Z") - -883655957.816) < 1.0e-5);
        QVERIFY(std::abs(ttOf("1999-12-31T23:59:59Z") - -43136.816) < 1.0e-5);
        QVERIFY(std::abs(ttOf("1985-06-30T12:00:00Z") - -457747145.816) < 1.0e-5);
    }

    void aLeapSecondIsASecondOfItsOwn() {
        QCOMPARE(ttOf("2016-12-31T23:59:60Z"), 536500868.184);
        QCOMPARE(ttOf("2016-12-31T23:59:60.5Z"), 536500868.684); // ERFA: 536500868.684
        QCOMPARE(ttOf("2017-01-01T00:00:00Z") - ttOf("2016-12-31T23:59:59Z"), 2.0);
        QCOMPARE(ttOf("2012-06-30T23:59:60Z"), 394372866.184);
        QVERIFY(refused("2016-12-30T23:59:60Z", "60 only in a leap second"));
        QVERIFY(refused("2016-12-31T23:59:61Z", "under 61"));
    }

    void taiMinusUtcFollowsTheTable() {
        QCOMPARE(taiMinusUtc_s(*parseUtc("1972-01-01")), 10);
        QCOMPARE(taiMinusUtc_s(*parseUtc("1972-06-30T23:59:59Z")), 10);
        QCOMPARE(taiMinusUtc_s(*parseUtc("1972-07-01")), 11);
        QCOMPARE(taiMinusUtc_s(*parseUtc("2016-12-31T23:59:60Z")), 36);
        QCOMPARE(taiMinusUtc_s(*parseUtc("2017-01-01")), 37);
        QCOMPARE(taiMinusUtc_s(*parseUtc("2399-12-31")), 37); // none announced since
    }

    void tdbMinusTtIsWithinTenMicrosecondsOfTheFullSeries() {
        // (TT seconds from J2000, ERFA dtdb at the geocentre)
        const double cases[][2] = {{852033669.184, -8.262437492441018e-05},
                                   {536500869.184, -4.9496634765671864e-05},
                                   {-883655957.816, -8.231447909672778e-05},
                                   {-457747145.816, 0.00012283585356363534},
                                   {(2488069.5 - 2451545.0) * 86400.0, -8.994766298524835e-05}};
        for (const auto& c : cases)
            QVERIFY2(std::abs(tdbMinusTt_s(c[0]) - c[1]) < 1.0e-5,
                     qPrintable(QString::number(c[0])));
        // Its size: the 1.657 ms annual term dominates.
        double most = 0.0;
        for (int day = 0; day < 366; ++day)
            most = std::max(most, std::abs(tdbMinusTt_s(day * 86400.0)));
        QVERIFY(most > 1.6e-3 && most < 1.7e-3);
    }

    void theDefaultEpochIsTdbJd2461406_5008() {
        const auto tdb = tdbFromIso("2027-01-01T00:00:00Z");
        QVERIFY(tdb);
        QVERIFY(std::abs(tdb->julianDate() - (2461406.5008007409 - 8.262e-05 / 86400.0)) < 2e-10);
    }

    void formsOtherThanIsoUtcAreRefusedWithTheFormExpected() {
        QVERIFY(refused("2027-01-01T00:00:00", "YYYY-MM-DDTHH:MM:SS"));
        QVERIFY(refused("2027-01-01T00:00:00+01:00", "zone must be Z"));
        QVERIFY(refused("27-01-01", "YYYY-MM-DD"));
        QVERIFY(refused("2027-02-29", "no day 29"));
        QVERIFY(refused("2027-13-01", "no month 13"));
        QVERIFY(refused("1969-07-20T20:17:40Z", "from 1972 to 2399"));
        QVERIFY(refused("2400-01-01", "from 1972 to 2399"));
        QVERIFY(refused("2027-01-01T24:00:00Z", "time of day"));
        QVERIFY(refused("2027-01-01T00:00:0Z", "YYYY"));
        QVERIFY(refused("2027-01-01T00:00:00.Z", "YYYY"));
        QVERIFY(refused("2027-01-01T00:00:00.5e3Z", "YYYY"));
        QVERIFY(refused("", "YYYY"));
        QVERIFY(parseUtc("2028-02-29T12:30:15.25Z"));
        QVERIFY(parseUtc("2027-01-01 00:00:00Z"));
        QCOMPARE(ttOf("2027-01-01"), ttOf("2027-01-01T00:00:00Z"));
    }
};

QTEST_GUILESS_MAIN(TestTimeScale)
#include "test_time_scale.moc"
