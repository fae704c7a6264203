// SPDX-License-Identifier: GPL-3.0-or-later
// The accuracy targets of docs/design.md ("Accuracy"), on the numbers it gives, and the classic
// force laws of the ofs-classic scenario ("Scenarios and presets") through the whole simulation.
#include "engine/flight/simulation.h"
#include "engine/physics/orbit.h"
#include "engine_test_support.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

class TestAccuracy : public QObject {
    Q_OBJECT
private slots:
    void coastingTenOrbitsInLeo400StaysOnTheAnalyticOrbit() {
        // The analytic orbit has no air, so neither does this leo-400 (at 400 km drag alone
        // would take the orbit some metres off it in ten revolutions).
        Scenario s = preset("leo-400");
        s.atmosphere = AtmosphereModel::None;
        Simulation sim(s, test::haltProgram());
        const double mu = s.planet.mu_m3ps2;
        const StateVector start{s.initialState->position_m, s.initialState->velocity_mps};
        const OrbitalElements analytic =
            osculatingElements(start.position_m, start.velocity_mps, mu, s.planet.radius_m);
        const double energy0 = analytic.specificEnergy_Jpkg;

        double worstApsis = 0.0;
        double worstPosition = 0.0;
        double worstEnergy = 0.0;
        for (int orbit = 1; orbit <= 10; ++orbit) {
            const auto endTick =
                static_cast<std::uint64_t>(std::llround(orbit * analytic.period_s * 250.0));
            while (sim.tickCount() < endTick) {
                sim.run(std::min<std::uint64_t>(250, endTick - sim.tickCount()));
                const Readout r = sim.readout();
                worstApsis = std::max(
                    {worstApsis, std::abs(r.apoapsisAltitude_m - analytic.apoapsisAltitude_m),
                     std::abs(r.periapsisAltitude_m - analytic.periapsisAltitude_m)});
            }
            const RocketState& rocket = sim.rocket();
            const StateVector expected = propagateKepler(start, mu, sim.time_s());
            const double positionError = glm::length(rocket.position_m - expected.position_m);
            const double energy = 0.5 * glm::dot(rocket.velocity_mps, rocket.velocity_mps) -
                                  mu / glm::length(rocket.position_m);
            const double energyError = std::abs((energy - energy0) / energy0);
            worstPosition = std::max(worstPosition, positionError);
            worstEnergy = std::max(worstEnergy, energyError);
            QVERIFY2(positionError < 1.0,
                     qPrintable(QString("orbit %1: %2 m off").arg(orbit).arg(positionError)));
            QVERIFY2(energyError < 1e-8,
                     qPrintable(QString("orbit %1: |dE/E| = %2").arg(orbit).arg(energyError)));
        }
        QVERIFY2(worstApsis < 1.0, qPrintable(QString("apsis readout %1 m off").arg(worstApsis)));
        qInfo("10 orbits: position error %.3g m, |dE/E| %.3g, apsis readouts %.3g m", worstPosition,
              worstEnergy, worstApsis);
    }

    void aVacuumBurnWithoutGravityGivesTheRocketEquationsDeltaV() {
        Scenario s = preset("earth");
        s.planet.gravity = GravityModel::Constant;
        s.planet.surfaceGravity_mps2 = 0.0;
        s.atmosphere = AtmosphereModel::None;
        s.initialState = InitialState{{1e10, 0, 0}, {0, 0, 0}, glm::dvec3(1, 0, 0)};
        Simulation sim(s, assembleOrDie(R"(
            set r0, CMD_THRUST
            fset f0, 0.5
            cmd r0, f0
            halt
        )"));
        while (sim.rocket().propellant_kg > 0.0 || sim.tickCount() < 10)
            sim.tick();
        const StageSpec& rocket = s.rocket.stages[0];
        const double ve = rocket.ispVacuum_s * 9.80665;
        const double m0 = rocket.dryMass_kg + rocket.propellant_kg;
        const double expected = ve * std::log(m0 / rocket.dryMass_kg);
        const double dv = glm::length(sim.rocket().velocity_mps);
        const double error = std::abs(dv / expected - 1.0);
        QVERIFY2(
            error < 1e-6,
            qPrintable(
                QString("dv %1, expected %2, relative error %3").arg(dv).arg(expected).arg(error)));
        qInfo("vacuum burn: dv %.6f m/s, ve ln(m0/m1) %.6f m/s, relative error %.3g", dv, expected,
              error);
    }

    void theClassicEngineFlowsAConstant33kgPerSecond() {
        Scenario s = preset("ofs-classic");
        Simulation sim(s, assembleOrDie(R"(
            set r0, CMD_THRUST
            fset f0, 0.3
            cmd r0, f0
            halt
        )"));
        sim.run(10 * 250); // the command arrives in the first tick and burns from then
        QVERIFY(std::abs((7000.0 - sim.rocket().propellant_kg) - 333.0) < 0.01);
    }

    void theClassicEngineDoesNotFlowAtOrBelowTenKilonewtons() {
        Scenario s = preset("ofs-classic");
        s.initialState = InitialState{{0, 4000e3, 0}, {0, 0, 0}, glm::dvec3(0, 1, 0)};
        Simulation sim(s, assembleOrDie(R"(
            set r0, CMD_THRUST
            fset f0, 0.01
            cmd r0, f0
            halt
        )"));
        sim.run(250);
        QCOMPARE(sim.rocket().propellant_kg, 7000.0);
        QCOMPARE(sim.rocket().thrust_N, 0.01e6);
    }

    void theClassicEngineStopsAtThreeTonnes() {
        Scenario s = preset("ofs-classic");
        Simulation sim(s, assembleOrDie(R"(
            set r0, CMD_THRUST
            fset f0, 0.3
            cmd r0, f0
            halt
        )"));
        sim.run(250 * 250);
        QCOMPARE(sim.mass_kg(), 3000.0);
        QCOMPARE(sim.rocket().thrust_N, 0.0);
        // 7 t at 33.3 kg/s lasts 210.2 s.
        for (const Event& e : sim.history().events())
            if (e.kind == EventKind::PropellantExhausted)
                QVERIFY(std::abs(e.time_s - 7000.0 / 33.3) < 0.01);
    }

    void classicGravityIsAConstantPullTowardTheCentre() {
        Scenario s = preset("ofs-classic");
        s.atmosphere = AtmosphereModel::None;
        s.initialState = InitialState{{0, 10000e3, 0}, {0, 0, 0}, glm::dvec3(0, 1, 0)};
        Simulation sim(s, test::haltProgram());
        sim.run(10 * 250);
        // 10 s of free fall at 9.81 m/s².
        QVERIFY(std::abs(sim.rocket().velocity_mps.y + 98.1) < 1e-9);
        QVERIFY(std::abs(sim.rocket().position_m.y - (10000e3 - 0.5 * 9.81 * 100.0)) < 1e-6);
    }

    void classicDragDeceleratesAsThePapersLaw() {
        // Horizontal flight at 10 km, 1 km/s: F = 1.1·1/(1.2·10) MN on 10 t.
        Scenario s = preset("ofs-classic");
        s.planet.surfaceGravity_mps2 = 1e-9;
        const double r = s.planet.radius_m + 10e3;
        s.initialState = InitialState{{r, 0, 0}, {0, 0, -1000.0}, glm::dvec3(0, 1, 0)};
        Simulation sim(s, test::haltProgram());
        sim.tick();
        const double expected = 1.1 / (1.2 * 10.0) * 1e6 / 10000.0;
        QVERIFY(std::abs(sim.readout().nonGravitationalAccel_mps2 - expected) / expected < 1e-3);
        QVERIFY(std::abs((1000.0 - sim.readout().speed_mps) / 0.004 - expected) / expected < 1e-3);
    }
};

QTEST_GUILESS_MAIN(TestAccuracy)
#include "test_accuracy.moc"
