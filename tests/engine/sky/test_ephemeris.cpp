// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's ephemeris (engine/sky/ephemeris.h) against the DE431 states of the Swiss Ephemeris
// (engine/sky/swiss_ephemeris.h) it started from: every body at the epoch and between the first
// steps, every planet after 365 days, the Moon after 30 days, the energy over 100 years; the
// interpolation, the queries' limits, the bits on every run, and a missing data file.
#include "engine/io/bodies_file.h"
#include "engine/sky/ephemeris.h"
#include "engine/sky/n_body.h"
#include "engine/sky/solar_system.h"
#include "engine/sky/swiss_ephemeris.h"

#include <QTest>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/geometric.hpp>

using namespace ofs;
using namespace ofs::sky;

namespace {

constexpr double kDay_s = 86400.0;

BodyCatalogue catalogue() {
    return loadBodies(std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "sky" / "bodies.json");
}

Tdb epoch() {
    return *tdbFromIso("2027-01-01T00:00:00Z");
}

// Each body's distance from the Swiss Ephemeris at t_s after the epoch, metres.
std::vector<double> errorsAt(const Ephemeris& e, double t_s) {
    std::vector<int> ids;
    for (const BodySpec& b : e.setup().bodies)
        ids.push_back(b.id);
    const std::vector<BodyState> reference = swissEphemerisStates(ids, e.at(t_s));
    std::vector<double> errors;
    for (std::size_t i = 0; i < ids.size(); ++i)
        errors.push_back(glm::length(e.state(i, t_s).position_m - reference[i].position_m));
    return errors;
}

void print(const Ephemeris& e, const char* what, const std::vector<double>& errors) {
    std::printf("  %s:", what);
    for (std::size_t i = 0; i < errors.size(); ++i)
        std::printf(" %s %.3f", e.setup().bodies[i].name.c_str(), errors[i] / 1000.0);
    std::printf(" (km)\n");
}

} // namespace

class TestEphemeris : public QObject {
    Q_OBJECT
private slots:
    void atTheEpochEveryBodyIsTheSwissEphemerisAndWithin10KmBetweenSteps() {
        Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        e.integrateTo(kDay_s);
        for (double error : errorsAt(e, 0.0))
            QCOMPARE(error, 0.0);
        // Half a step and a day on, interpolated: still the DE to well within 10 km.
        for (double t : {0.5 * kDefaultSkyStep_s, kDay_s}) {
            const std::vector<double> errors = errorsAt(e, t);
            print(e, t < kDay_s ? "half a step on" : "a day on", errors);
            for (double error : errors)
                QVERIFY(error < 10.0e3);
        }
    }

    void after365DaysEveryPlanetIsWithin1000KmOfTheDe() {
        Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        e.integrateTo(365.0 * kDay_s);
        const std::vector<double> errors = errorsAt(e, 365.0 * kDay_s);
        print(e, "365 days", errors);
        for (std::size_t i = 0; i < errors.size(); ++i)
            QVERIFY2(errors[i] < 1000.0e3, e.setup().bodies[i].name.c_str());
    }

    void after30DaysTheMoonIsWithin50KmOfTheDe() {
        Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        e.integrateTo(30.0 * kDay_s);
        const std::vector<double> errors = errorsAt(e, 30.0 * kDay_s);
        print(e, "30 days", errors);
        QVERIFY(errors[kMoon] < 50.0e3);
        // The Moon about the Earth, the quantity a lunar mission feels.
        const std::vector<int> pair{kEarth, kMoon};
        const auto reference = swissEphemerisStates(pair, e.at(30.0 * kDay_s));
        const glm::dvec3 ours =
            e.state(kMoon, 30.0 * kDay_s).position_m - e.state(kEarth, 30.0 * kDay_s).position_m;
        const double geocentric =
            glm::length(ours - (reference[1].position_m - reference[0].position_m));
        std::printf("  30 days: the Moon about the Earth %.3f km off\n", geocentric / 1000.0);
        QVERIFY(geocentric < 50.0e3);
    }

    void theEnergyIsConservedTo1e12Over100Years() {
        // The ephemeris' own field (the Earth's J2 on the Moon included), stepped without
        // keeping 100 years of states.
        const Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        QCOMPARE(e.setup().j2.size(), std::size_t(1));
        const AccelerationField field = e.field();
        const std::span<const double> gm = e.gm_m3ps2();
        SrknState s = e.integratorState();
        const auto energy = [&] {
            return pointMassEnergyTimesG(gm, s.q, s.v) + zonalEnergyTimesG(gm, e.setup().j2, s.q);
        };
        const double e0 = energy();
        QCOMPARE(e0, e.energyTimesG());
        const auto start = std::chrono::steady_clock::now();
        const long steps = std::lround(100.0 * 365.25 * kDay_s / e.step_s());
        double worst = 0.0;
        for (long k = 1; k <= steps; ++k) {
            srknStep(*e.setup().method, field, e.step_s(), s);
            if (k % 240 == 0) worst = std::max(worst, std::abs(energy() / e0 - 1.0));
        }
        const double last = std::abs(energy() / e0 - 1.0);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("  100 years, %ld steps: |ΔE/E| worst %.2e (every 10 days), at the end %.2e; "
                    "%.2f s\n",
                    steps, worst, last, wall);
        QVERIFY(worst < 1.0e-12);
    }

    void theEarthsJ2PullsTheMoonAndTheEarthBack() {
        const Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        const ZonalCoupling& c = e.setup().j2.front();
        QCOMPARE(c.body, std::size_t(kEarth));
        QCOMPARE(c.on, std::size_t(kMoon));
        QCOMPARE(c.j2, 1.08262668e-3);
        QCOMPARE(c.radius_m, 6378137.0);
        QVERIFY(std::abs(c.pole.z - 1.0) < 1e-4); // the Earth's pole, near the ICRF's
        // On the equator the pull is outward-less: (3/2) J2 (R/r)² of the point-mass pull, inward.
        const std::vector<double> gm{3.986004418e14, 4.9e12};
        const ZonalCoupling one{0, 1, 1.0e-3, 6.4e6, glm::dvec3(0, 0, 1)};
        const std::vector<glm::dvec3> q{glm::dvec3(0.0), glm::dvec3(3.8e8, 0.0, 0.0)};
        std::vector<glm::dvec3> a(2, glm::dvec3(0.0));
        addZonalAccelerations(gm, std::span(&one, 1), q, a);
        const double expected = 1.5e-3 * gm[0] * 6.4e6 * 6.4e6 / std::pow(3.8e8, 4);
        QVERIFY(std::abs(a[1].x + expected) < 1e-12 * expected);
        QVERIFY(glm::length(gm[0] * a[0] + gm[1] * a[1]) < 1e-12 * gm[1] * expected);
    }

    void aStateBetweenStepsIsTheInterpolantOfItsEnds() {
        Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        e.integrateTo(10.0 * kDay_s);
        QCOMPARE(e.end_s(), 240.0 * kDefaultSkyStep_s);
        // The velocity is the position's rate.
        const double t = 17.0 * kDefaultSkyStep_s;
        const double dt = 1.0;
        const glm::dvec3 rate = (e.state(kMoon, t + 1000.0 + dt).position_m -
                                 e.state(kMoon, t + 1000.0 - dt).position_m) /
                                (2.0 * dt);
        QVERIFY(glm::length(rate - e.state(kMoon, t + 1000.0).velocity_mps) < 1.0e-4);
        // positions() and gravityAt() read the same interpolant.
        std::vector<glm::dvec3> all(e.bodyCount());
        e.positions(t + 1234.5, all);
        for (std::size_t i = 0; i < e.bodyCount(); ++i)
            QCOMPARE(all[i], e.state(i, t + 1234.5).position_m);
        const glm::dvec3 nearEarth = all[kEarth] + glm::dvec3(7.0e6, 0.0, 0.0);
        const glm::dvec3 pull = e.gravityAt(nearEarth, t + 1234.5);
        QVERIFY(std::abs(glm::length(pull) - 3.986004418e14 / 49.0e12) < 0.01 * glm::length(pull));
    }

    void aMomentOutsideTheIntegratedSpanIsRefused() {
        Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        e.integrateTo(kDay_s);
        QVERIFY_THROWS_EXCEPTION(EphemerisError, (void)e.state(0, -1.0));
        QVERIFY_THROWS_EXCEPTION(EphemerisError, (void)e.state(0, 2.0 * kDay_s));
        QVERIFY_THROWS_EXCEPTION(EphemerisError, e.integrateTo(-5.0));
        QVERIFY_THROWS_EXCEPTION(EphemerisError, e.integrateTo(std::nan("")));
        EphemerisSetup bad;
        QVERIFY_THROWS_EXCEPTION(EphemerisError, Ephemeris{bad});
    }

    void twoEphemeridesOfOneSetupAgreeBitForBit() {
        const EphemerisSetup setup = solarSystemSetup(catalogue(), epoch(), solarSystemIds());
        Ephemeris a(setup);
        Ephemeris b(setup);
        a.integrateTo(20.0 * kDay_s);
        b.integrateTo(5.0 * kDay_s); // in two goes: the same steps
        b.integrateTo(20.0 * kDay_s);
        for (std::size_t i = 0; i < a.bodyCount(); ++i) {
            const BodyState x = a.state(i, 19.3 * kDay_s);
            const BodyState y = b.state(i, 19.3 * kDay_s);
            QCOMPARE(std::memcmp(&x, &y, sizeof x), 0);
        }
    }

    void theSunMovesAboutTheBarycentreWhichMovesUniformly() {
        Ephemeris e(solarSystemSetup(catalogue(), epoch(), solarSystemIds()));
        const double year = 365.0 * kDay_s;
        e.integrateTo(year);
        const double moved =
            glm::length(e.state(kSun, year).position_m - e.state(kSun, 0.0).position_m);
        QVERIFY(moved > 1.0e8); // Jupiter swings it by some 10⁵ km a year
        // The eleven bodies' barycentre drifts at the DE's asteroids' reflex (some 3 mm/s from
        // the DE's barycentre, which holds them too), in a straight line: momentum conserved.
        std::vector<glm::dvec3> q0(e.bodyCount());
        std::vector<glm::dvec3> q1(e.bodyCount());
        std::vector<glm::dvec3> v0(e.bodyCount());
        e.positions(0.0, q0);
        e.positions(year, q1);
        for (std::size_t i = 0; i < e.bodyCount(); ++i)
            v0[i] = e.state(i, 0.0).velocity_mps;
        double total = 0.0;
        for (double gm : e.gm_m3ps2())
            total += gm;
        const glm::dvec3 drift = momentumTimesG(e.gm_m3ps2(), v0) / total;
        std::printf("  the bodies' barycentre moves %.3f mm/s from the DE's\n",
                    glm::length(drift) * 1000.0);
        QVERIFY(glm::length(drift) < 1.0e-2);
        const glm::dvec3 expected = barycentre(e.gm_m3ps2(), q0) + drift * year;
        QVERIFY(glm::length(barycentre(e.gm_m3ps2(), q1) - expected) < 1.0);
    }

    void aMissingDataFileIsAClearErrorNotACrash() {
        const std::vector<int> ids{kEarth};
        try {
            (void)swissEphemerisStates(ids, epoch(), "/nonexistent/ephe");
            QFAIL("no error");
        } catch (const EphemerisDataError& e) {
            const std::string message = e.what();
            QVERIFY(message.find("/nonexistent/ephe/sepl_18.se1") != std::string::npos);
            QVERIFY(message.find("swe-basic-data") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(EphemerisDataError, (void)swissEphemerisStates(ids, Tdb{-1.0e11}));
    }
};

QTEST_GUILESS_MAIN(TestEphemeris)
#include "test_ephemeris.moc"
