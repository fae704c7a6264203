// SPDX-License-Identifier: GPL-3.0-or-later
// Which quantities mean something (engine/flight/readout_meaning.h): the air's above its top
// or without air, the orbit's plane on a vertical path. The words keep their values.
#include "engine/flight/readout_meaning.h"
#include "engine/flight/simulation.h"
#include "engine/physics/atmosphere.h"
#include "engine_test_support.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

class TestReadoutMeaning : public QObject {
    Q_OBJECT
private slots:
    void theAirHasMeaningUpToTheAtmospheresTop() {
        QVERIFY(hasAir(0.0, AtmosphereModel::Ussa76));
        QVERIFY(hasAir(kAtmosphereTop_m, AtmosphereModel::Ussa76));
        QVERIFY(hasAir(500e3, AtmosphereModel::Classic));
        QVERIFY(!hasAir(kAtmosphereTop_m + 1.0, AtmosphereModel::Ussa76));
        QVERIFY(!hasAir(50985e3, AtmosphereModel::Ussa76));
        QVERIFY(!hasAir(std::nan(""), AtmosphereModel::Ussa76));
    }

    void aScenarioWithoutAirHasNoMachAnywhere() {
        QVERIFY(!hasAir(0.0, AtmosphereModel::None));
        QVERIFY(!hasAir(10e3, AtmosphereModel::None));
    }

    void theAtmospheresTopIsWhereItsDensityEnds() {
        QVERIFY(ussa76(kAtmosphereTop_m).density_kgpm3 > 0.0);
        QCOMPARE(ussa76(kAtmosphereTop_m + 1.0).density_kgpm3, 0.0);
    }

    void aVerticalPathHasNoOrbitPlane() {
        const glm::dvec3 r{0.0, 6371e3, 0.0};
        QVERIFY(!hasOrbitPlane(r, glm::dvec3(0.0, 1500.0, 0.0)));
        QVERIFY(!hasOrbitPlane(r, glm::dvec3(1e-4, -300.0, 1e-4))); // falling, rounding's lean
        QVERIFY(!hasOrbitPlane(r, glm::dvec3(0.0)));                // at rest
        const double nan = std::numeric_limits<double>::quiet_NaN();
        QVERIFY(!hasOrbitPlane(r, glm::dvec3(nan, 1.0, 0.0)));
    }

    void aPathLeaningOffTheVerticalHasOne() {
        const glm::dvec3 r{0.0, 6371e3, 0.0};
        QVERIFY(hasOrbitPlane(r, glm::dvec3(7800.0, 0.0, 0.0)));
        // 0.01° off the vertical: a plane (the sine, 1.7e-4, is well above the threshold).
        const double lean = 0.01 * M_PI / 180.0;
        QVERIFY(hasOrbitPlane(r, 1000.0 * glm::dvec3(std::sin(lean), std::cos(lean), 0.0)));
        // Units do not matter: km and km/s read the same as m and m/s.
        QCOMPARE(hasOrbitPlane(r / 1000.0, glm::dvec3(7.8, 0.0, 0.0)), true);
    }

    void aVerticalClimbHasNoInclinationButKeepsItsWord() {
        // Straight up on full thrust (the rocket starts upright): the plane is never defined;
        // the readout's inclination is still whatever the formula gives, as the program reads it.
        Simulation sim(preset("earth"),
                       assembleOrDie("set r0, CMD_THRUST\nfset f0, 1000.0\ncmd r0, f0\n"
                                     "loop: jmp loop\n"));
        for (int i = 0; i < 5000; ++i) {
            sim.tick();
            const Readout r = sim.readout();
            if (r.speed_mps > 0.0)
                QVERIFY2(!readoutMeaning(r, AtmosphereModel::Ussa76).orbitPlane,
                         qPrintable(QString::number(r.time_s)));
        }
        QVERIFY(sim.readout().altitude_m > 1000.0);
    }
};

QTEST_GUILESS_MAIN(TestReadoutMeaning)
#include "test_readout_meaning.moc"
