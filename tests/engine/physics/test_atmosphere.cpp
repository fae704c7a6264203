// SPDX-License-Identifier: GPL-3.0-or-later
// US Standard Atmosphere 1976: layer formulas to 86 km, the standard's table above.
#include "engine/physics/atmosphere.h"

#include <QTest>

#include <cmath>

using namespace ofs;

class TestAtmosphere : public QObject {
    Q_OBJECT
private slots:
    void densityMatchesTheStandardWithinOnePercent_data() {
        QTest::addColumn<double>("altitude_km");
        QTest::addColumn<double>("density");
        QTest::newRow("0 km") << 0.0 << 1.225;
        QTest::newRow("11 km") << 11.0 << 0.3648;
        QTest::newRow("20 km") << 20.0 << 0.08891;
        QTest::newRow("50 km") << 50.0 << 1.027e-3;
        QTest::newRow("86 km") << 86.0 << 6.958e-6;
        QTest::newRow("100 km") << 100.0 << 5.604e-7;
        QTest::newRow("200 km") << 200.0 << 2.541e-10;
        QTest::newRow("400 km") << 400.0 << 2.803e-12;
    }
    void densityMatchesTheStandardWithinOnePercent() {
        QFETCH(double, altitude_km);
        QFETCH(double, density);
        const double rho = ussa76(altitude_km * 1000.0).density_kgpm3;
        QVERIFY2(
            std::abs(rho / density - 1.0) < 0.01,
            qPrintable(
                QString("%1 km: %2 kg/m³, standard %3").arg(altitude_km).arg(rho).arg(density)));
    }

    void seaLevelIsTheStandardDay() {
        const AtmosphereSample air = ussa76(0.0);
        QCOMPARE(air.temperature_K, 288.15);
        QCOMPARE(air.pressure_Pa, 101325.0);
        QVERIFY(std::abs(air.speedOfSound_mps - 340.294) < 0.01);
    }

    void theLowerStratosphereIsIsothermal() {
        QVERIFY(std::abs(ussa76(12000.0).temperature_K - 216.65) < 1e-9);
        QVERIFY(std::abs(ussa76(19000.0).temperature_K - 216.65) < 1e-9);
    }

    void densityIsContinuousWhereTheTableTakesOver() {
        const double below = ussa76(85999.999).density_kgpm3;
        const double above = ussa76(86000.0).density_kgpm3;
        QVERIFY(std::abs(above / below - 1.0) < 0.01);
    }

    void densityFallsWithAltitudeAllTheWayUp() {
        double previous = ussa76(0.0).density_kgpm3;
        for (double h = 500.0; h <= 1.0e6; h += 500.0) {
            const double rho = ussa76(h).density_kgpm3;
            QVERIFY2(rho < previous, qPrintable(QString("at %1 m").arg(h)));
            previous = rho;
        }
    }

    void theTableIsLogInterpolated() {
        // Half way between 300 and 350 km: the geometric mean of the two rows.
        const double rho = ussa76(325e3).density_kgpm3;
        QVERIFY(std::abs(rho / std::sqrt(1.916e-11 * 7.014e-12) - 1.0) < 1e-12);
    }

    void vacuumAboveOneThousandKilometres() {
        QCOMPARE(ussa76(1000.001e3).density_kgpm3, 0.0);
        QCOMPARE(ussa76(5.0e6).pressure_Pa, 0.0);
    }

    void belowTheSurfaceReadsAsSeaLevel() {
        QCOMPARE(ussa76(-50.0).density_kgpm3, ussa76(0.0).density_kgpm3);
    }
};

QTEST_GUILESS_MAIN(TestAtmosphere)
#include "test_atmosphere.moc"
