// SPDX-License-Identifier: GPL-3.0-or-later
// The Moon (engine/physics/moon.h): its orbit, its pull, and flights in a scenario with it:
// perilune, impact on the Moon, an orbit about the Moon against the two-body reference, and a lunar
// flyby's dependence on the step.
#include "engine/flight/prediction.h"
#include "engine/flight/simulation.h"
#include "engine/physics/moon.h"
#include "engine/physics/orbit.h"
#include "engine_test_support.h"
#include "vm/memory_map.h"

#include <QTest>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/geometric.hpp>

using namespace ofs;
using test::preset;

namespace {

// The Moon of the earth-moon preset, and a rocket `height_m` above its surface on a circular
// orbit about it at t = 0, in the planet-centred frame.
Scenario aroundTheMoon(double height_m) {
    Scenario s = preset("earth-moon");
    const MoonSpec& moon = *s.moon;
    const glm::dvec3 m = moonPosition(moon, 0.0);
    const double r = moon.radius_m + height_m;
    // Above the pole of the Moon's orbit, moving along the Moon's velocity: a polar orbit
    // about the Moon, starting level (its position and velocity about the Moon at right angles).
    const glm::dvec3 along = glm::normalize(moonVelocity(moon, 0.0));
    const glm::dvec3 up = glm::normalize(glm::cross(m, along));
    InitialState start;
    start.position_m = m + r * up;
    start.velocity_mps = moonVelocity(moon, 0.0) + std::sqrt(moon.mu_m3ps2 / r) * along;
    s.initialState = start;
    s.atmosphere = AtmosphereModel::None;
    s.tMax_s = 1.0e6;
    return s;
}

double telemetry(const Simulation& sim, vm::TelemetryAddress address) {
    double value = 0.0;
    std::memcpy(&value, sim.machine().memory().data() + static_cast<std::size_t>(address),
                sizeof value);
    return value;
}

bool hasEvent(const Simulation& sim, EventKind kind) {
    for (const Event& e : sim.history().events())
        if (e.kind == kind) return true;
    return false;
}

} // namespace

class TestMoon : public QObject {
    Q_OBJECT
private slots:
    void theMoonGoesRoundOnItsTiltedOrbit() {
        const MoonSpec moon;
        const glm::dvec3 start = moonPosition(moon, 0.0);
        QCOMPARE(glm::length(start), moon.orbitRadius_m);
        // Back where it started after a sidereal month, half-way round after half of one.
        QVERIFY(glm::length(moonPosition(moon, moon.period_s) - start) < 1.0);
        QVERIFY(glm::length(moonPosition(moon, 0.5 * moon.period_s) + start) < 1.0);
        // The orbit's normal is tilted 23.44° from the pole, and it turns prograde (about +Y).
        const glm::dvec3 normal = glm::normalize(glm::cross(start, moonVelocity(moon, 0.0)));
        QVERIFY(std::abs(std::acos(normal.y) * 180.0 / kPi - 23.44) < 1e-9);
        // The velocity is the position's rate of change.
        const double dt = 1.0;
        const glm::dvec3 rate = (moonPosition(moon, dt) - moonPosition(moon, -dt)) / (2.0 * dt);
        QVERIFY(glm::length(rate - moonVelocity(moon, 0.0)) < 1e-6);
        QVERIFY(std::abs(glm::length(rate) - 1022.9) < 1.0); // m/s
    }

    void itsPullIsNewtonsLessThePlanetsFall() {
        const MoonSpec moon;
        const glm::dvec3 m = moonPosition(moon, 0.0);
        // At the planet's centre the frame falls with the planet: nothing is left.
        QVERIFY(glm::length(moonGravity(glm::dvec3(0.0), m, moon.mu_m3ps2)) < 1e-18);
        // 2000 km from the Moon's centre, on the line to the planet: mu/d² towards the Moon,
        // less the planet's fall, mu/R², which points the same way.
        const glm::dvec3 toPlanet = -glm::normalize(m);
        const double d = 2000e3;
        const glm::dvec3 g = moonGravity(m + d * toPlanet, m, moon.mu_m3ps2);
        const double expected =
            moon.mu_m3ps2 / (d * d) - moon.mu_m3ps2 / (moon.orbitRadius_m * moon.orbitRadius_m);
        QVERIFY(std::abs(glm::dot(g, -toPlanet) - expected) < 1e-12);
        QVERIFY(glm::length(glm::cross(g, toPlanet)) < 1e-9);
    }

    void withoutAMoonTheTelemetryWordStaysZero() {
        Simulation sim(preset("earth"), test::haltProgram());
        sim.run(250);
        QCOMPARE(telemetry(sim, vm::TelemetryAddress::TM_MOON_DIST), 0.0);
        QVERIFY(!preset("earth").moon);
    }

    void anOrbitAboutTheMoonFollowsTheTwoBodyReference() {
        // 100 km above the Moon: one lap, against Kepler about the Moon alone. What is left is
        // the planet's tide on the orbit (some hundreds of metres in a lap) and the step's error.
        const Scenario s = aroundTheMoon(100e3);
        const MoonSpec& moon = *s.moon;
        Simulation sim(s, test::haltProgram());
        const StateVector start{s.initialState->position_m - moonPosition(moon, 0.0),
                                s.initialState->velocity_mps - moonVelocity(moon, 0.0)};
        const OrbitalElements lunar =
            osculatingElements(start.position_m, start.velocity_mps, moon.mu_m3ps2, moon.radius_m);
        const auto lap = static_cast<std::uint64_t>(std::llround(lunar.period_s * 250.0));
        double worst = 0.0;
        for (int quarter = 1; quarter <= 4; ++quarter) {
            sim.run(lap / 4 * quarter + (quarter == 4 ? lap % 4 : 0) - sim.tickCount());
            const double t = sim.time_s();
            const StateVector expected = propagateKepler(start, moon.mu_m3ps2, t);
            const glm::dvec3 flown = sim.rocket().position_m - moonPosition(moon, t);
            worst = std::max(worst, glm::length(flown - expected.position_m));
            const double distance = telemetry(sim, vm::TelemetryAddress::TM_MOON_DIST);
            QVERIFY(std::abs(distance - glm::length(flown) / 1000.0) < 0.02); // a tick's motion
        }
        qInfo("a %.0f s lap 100 km above the Moon: at most %.1f m from the two-body orbit",
              lunar.period_s, worst);
        QVERIFY2(worst < 2000.0, qPrintable(QString("%1 m off").arg(worst)));
        QVERIFY(!sim.finished());
    }

    void aRocketFallingOntoTheMoonHitsItAndTheFlightEnds() {
        Scenario s = aroundTheMoon(100e3);
        // No sideways speed about the Moon: it falls straight down.
        s.initialState->velocity_mps = moonVelocity(*s.moon, 0.0);
        Simulation sim(s, test::haltProgram());
        sim.run(3600 * 250);
        QVERIFY(sim.finished());
        QVERIFY(sim.impact().has_value());
        QVERIFY(hasEvent(sim, EventKind::Impact));
        const Event& last = sim.history().events().back();
        QVERIFY2(QString::fromStdString(last.text).startsWith("impact on the Moon at 0.5"),
                 last.text.c_str()); // sqrt(2 mu (1/R - 1/(R + 100 km))) = 0.55 km/s
        // Below the pole of the Moon's orbit, which is tilted 23.44° from the planet's axes.
        QVERIFY(std::abs(sim.impact()->latitude_deg - (90.0 - 23.44)) < 0.5);
    }

    void aPassByTheMoonIsAPerilune() {
        // Half a lap of an orbit about the Moon from its apoapsis: periapsis on the far side.
        Scenario s = aroundTheMoon(2000e3);
        s.initialState->velocity_mps =
            moonVelocity(*s.moon, 0.0) +
            0.9 * (s.initialState->velocity_mps - moonVelocity(*s.moon, 0.0));
        Simulation sim(s, test::haltProgram());
        sim.run(6 * 3600 * 250);
        QVERIFY(!sim.finished());
        // The ellipse's periapsis: r (0.9²) / (2 - 0.9²) from the Moon's centre, some 800 km up.
        const double r = s.moon->radius_m + 2000e3;
        const double periapsis_km = (r * 0.81 / (2.0 - 0.81) - s.moon->radius_m) / 1000.0;
        int perilunes = 0;
        for (const Event& e : sim.history().events()) {
            if (e.kind != EventKind::Perilune) continue;
            ++perilunes;
            double height = 0.0;
            QVERIFY(std::sscanf(e.text.c_str(), "perilune at %lf km above the Moon", &height) == 1);
            QVERIFY2(std::abs(height - periapsis_km) < 20.0, e.text.c_str());
        }
        QVERIFY(perilunes >= 1);
    }

    // The run-out (what the 3D view draws of a flight to the Moon) bends round the Moon as the
    // flight does: from moon.asm's coast 12 h out, its closest point is the flight's perilune
    // (1,368.8 km up) to within 2 km, and a coast of 20 days takes a few thousand steps.
    void theRunOutPassesTheMoonWhereTheFlightDoes() {
        Scenario s = preset("moon-flyby");
        s.moon->phase_deg += 360.0 * (355000.0 / s.moon->period_s);
        const StateVector start{
            glm::dvec3(-372116.00851175742, 5539.2995670690598, -12776.087375037148) * 1000.0,
            glm::dvec3(-0.1849749421852934, -0.036316303839739002, 0.083761541576957449) * 1000.0};
        const PhysicsModel model(s);
        const RunOut pass = predictRunOut(model, start, 1000.0, 0.0, 86400.0, 1.0);
        QVERIFY(!pass.impact && !pass.endsOnMoon);
        double closest = 1e30;
        for (const PathPoint& p : pass.path)
            closest =
                std::min(closest, glm::length(p.position_m - moonPosition(*s.moon, p.time_s)));
        const double height_km = (closest - s.moon->radius_m) / 1000.0;
        qInfo("run-out: closest %.3f km above the Moon, %zu points", height_km, pass.path.size());
        QVERIFY2(std::abs(height_km - 1368.8) < 2.0, qPrintable(QString::number(height_km)));

        const RunOut long_ = predictRunOut(model, start, 1000.0, 0.0, 20.0 * 86400.0, 1.0);
        qInfo("20 days: %zu points", long_.path.size());
        QVERIFY(long_.path.size() < 20000);
        // Without a Moon the same coast keeps its fixed 2 s steps: nothing else changed.
        Scenario plain = s;
        plain.moon.reset();
        const RunOut noMoon = predictRunOut(PhysicsModel(plain), start, 1000.0, 0.0, 600.0, 1.0);
        QCOMPARE(noMoon.path.size(), std::size_t{301}); // 300 steps and the end
    }

    void aRunOutIntoTheMoonEndsOnIt() {
        Scenario s = aroundTheMoon(100e3);
        s.initialState->velocity_mps = moonVelocity(*s.moon, 0.0); // at rest by the Moon: falls
        const RunOut fall = predictRunOut(
            PhysicsModel(s), {s.initialState->position_m, s.initialState->velocity_mps}, 1000.0,
            0.0, 86400.0, 10.0);
        QVERIFY(fall.endsOnMoon && !fall.impact);
        const double distance =
            glm::length(fall.final.position_m - moonPosition(*s.moon, fall.path.back().time_s));
        QVERIFY(distance <= s.moon->radius_m && distance > s.moon->radius_m - 5000.0);
    }

    void theFlybyOfMoonAsmAgreesAtFourAndTwoMillisecondSteps() {
        // moon.asm's coast in the moon-flyby scenario, 12 h before its perilune: the state its
        // flight had at t = 355,000 s (ofs-cli run programs/moon.asm --scenario moon-flyby
        // --csv - --sample-hz 0.01).
        checkStepIndependence(
            "moon-flyby", 355000.0,
            {glm::dvec3(-372116.00851175742, 5539.2995670690598, -12776.087375037148) * 1000.0,
             glm::dvec3(-0.1849749421852934, -0.036316303839739002, 0.083761541576957449) *
                 1000.0});
    }

    void theFreeReturnAgreesAtFourAndTwoMillisecondSteps() {
        // free_return.asm's coast in moon-free-return, 12 h before its perilune: its state at
        // t = 329,000 s (ofs-cli run programs/free_return.asm --scenario moon-free-return
        // --csv - --sample-hz 0.01).
        checkStepIndependence(
            "moon-free-return", 329000.0,
            {glm::dvec3(-390025.01462661882, 11147.97872780845, -25712.194936730768) * 1000.0,
             glm::dvec3(-0.36749635429101007, -0.02533617425094788, 0.05843648137443349) * 1000.0});
    }

    // Round the Moon and back: the run-out from the same state comes down in the Earth's air
    // where the flight does (its impact at 747,434.3 s, ofs-cli run as above), with no burn.
    void theFreeReturnComesBackToTheEarth() {
        Scenario s = preset("moon-free-return");
        s.moon->phase_deg += 360.0 * (329000.0 / s.moon->period_s);
        const StateVector start{
            glm::dvec3(-390025.01462661882, 11147.97872780845, -25712.194936730768) * 1000.0,
            glm::dvec3(-0.36749635429101007, -0.02533617425094788, 0.05843648137443349) * 1000.0};
        const RunOut back = predictRunOut(PhysicsModel(s), start, 4906.4, 0.0, 6.0 * 86400.0, 60.0);
        QVERIFY(back.impact);
        qInfo("run-out: impact at %.1f s", 329000.0 + back.impact->time_s);
        QVERIFY(std::abs(329000.0 + back.impact->time_s - 747434.3) < 60.0);
    }

private:
    // Flies the coast from `start` (the flight's state at `t0_s`, the Moon moved on to where it
    // was then) to its perilune with 4 ms and with 2 ms steps: the two perilunes come within
    // the same second, and the positions a second after them within 1 km.
    static void checkStepIndependence(const char* presetName, double t0_s,
                                      const StateVector& start) {
        Scenario s = preset(presetName);
        s.moon->phase_deg += 360.0 * (t0_s / s.moon->period_s);
        InitialState initial;
        initial.position_m = start.position_m;
        initial.velocity_mps = start.velocity_mps;
        s.initialState = initial;
        struct Pass {
            double time_s = 0.0;
            glm::dvec3 fromMoon{0.0};
            std::string text;
        };
        const auto fly = [&](int substeps) {
            Scenario flown = s;
            flown.substepsPerTick = substeps;
            Simulation sim(flown, test::haltProgram());
            Pass pass;
            while (pass.text.empty() && sim.time_s() < 86400.0 && !sim.finished()) {
                const std::size_t seen = sim.history().events().size();
                sim.run(250);
                for (std::size_t k = seen; k < sim.history().events().size(); ++k) {
                    const Event& e = sim.history().events()[k];
                    if (e.kind != EventKind::Perilune) continue;
                    pass.time_s = e.time_s;
                    pass.text = e.text;
                }
            }
            pass.fromMoon = sim.rocket().position_m - moonPosition(*flown.moon, sim.time_s());
            return pass;
        };
        const Pass four = fly(1);
        const Pass two = fly(2);
        QVERIFY(!four.text.empty() && !two.text.empty());
        // Where each flight stood a second after its perilune, against the other.
        const double apart = glm::length(four.fromMoon - two.fromMoon);
        qInfo("%s: 4 ms: %s at %.3f s; 2 ms: %s at %.3f s; %.4f m apart", presetName,
              four.text.c_str(), t0_s + four.time_s, two.text.c_str(), t0_s + two.time_s, apart);
        QVERIFY2(apart < 1000.0, qPrintable(QString("%1 m apart").arg(apart)));
        QVERIFY(apart > 0.0); // the substeps did change the integration
        QVERIFY(std::abs(four.time_s - two.time_s) < 1.0);
    }
};

QTEST_GUILESS_MAIN(TestMoon)
#include "test_moon.moc"
