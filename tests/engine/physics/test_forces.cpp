// SPDX-License-Identifier: GPL-3.0-or-later
// The force laws as pure functions (docs/design.md, "The physics model"), each term on its own.
#include "engine/physics/forces.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;

namespace {
bool near(double a, double b, double relative = 1e-12) {
    return std::abs(a - b) <= relative * std::abs(b);
}
bool nearVec(const glm::dvec3& a, const glm::dvec3& b, double tolerance) {
    return glm::length(a - b) <= tolerance;
}
} // namespace

class TestForces : public QObject {
    Q_OBJECT
private slots:
    void inverseSquareGravityPullsTowardTheCentre() {
        const glm::dvec3 g = inverseSquareGravity({6371e3, 0, 0}, 3.986004418e14);
        QVERIFY(near(g.x, -3.986004418e14 / (6371e3 * 6371e3)));
        QCOMPARE(g.y, 0.0);
        QCOMPARE(g.z, 0.0);
    }

    void inverseSquareGravityFallsWithTheSquareOfTheDistance() {
        const glm::dvec3 p{3e6, -4e6, 1e6};
        QVERIFY(near(glm::length(inverseSquareGravity(2.0 * p, 1e14)) * 4.0,
                     glm::length(inverseSquareGravity(p, 1e14))));
    }

    void constantGravityIsTheSameAtEveryDistance() {
        QVERIFY(nearVec(constantGravity({3185e3, 0, 0}, 9.81), {-9.81, 0, 0}, 1e-12));
        QVERIFY(nearVec(constantGravity({0, 0, 9e7}, 9.81), {0, 0, -9.81}, 1e-12));
    }

    void dragCoefficientTablePoints_data() {
        QTest::addColumn<double>("mach");
        QTest::addColumn<double>("cd");
        QTest::newRow("0") << 0.0 << 0.28;
        QTest::newRow("0.6") << 0.6 << 0.28;
        QTest::newRow("0.8") << 0.8 << 0.35;
        QTest::newRow("1.0") << 1.0 << 0.64;
        QTest::newRow("1.2") << 1.2 << 0.69;
        QTest::newRow("1.6") << 1.6 << 0.62;
        QTest::newRow("2") << 2.0 << 0.55;
        QTest::newRow("3") << 3.0 << 0.42;
        QTest::newRow("5") << 5.0 << 0.33;
        QTest::newRow("25") << 25.0 << 0.33;
    }
    void dragCoefficientTablePoints() {
        QFETCH(double, mach);
        QFETCH(double, cd);
        QVERIFY(near(dragCoefficient(mach), cd));
    }

    void dragCoefficientIsLinearBetweenPoints() {
        QVERIFY(near(dragCoefficient(0.9), 0.495));
        QVERIFY(near(dragCoefficient(4.0), 0.375));
    }

    void aerodynamicDragIsHalfRhoVSquaredCdAAgainstTheVelocity() {
        const glm::dvec3 v{0, 300, -400}; // 500 m/s
        const glm::dvec3 d = aerodynamicDrag(v, 1.2, 0.5, 2.0);
        const double magnitude = 0.5 * 1.2 * 500.0 * 500.0 * 0.5 * 2.0;
        QVERIFY(nearVec(d, -magnitude * v / 500.0, 1e-9 * magnitude));
    }

    void aerodynamicDragIsZeroAtRest() {
        QCOMPARE(glm::length(aerodynamicDrag({0, 0, 0}, 1.2, 0.5, 2.0)), 0.0);
    }

    void classicDragBelowTwentyKilometres() {
        // F = 1.1 |v| / (1.2 h) MN, v in km/s, h in km.
        QVERIFY(near(classicDragMagnitude_MN(1.0, 10.0), 1.1 * 1.0 / (1.2 * 10.0)));
        QVERIFY(near(classicDragMagnitude_MN(0.3, 20.0), 1.1 * 0.3 / (1.2 * 20.0)));
    }

    void classicDragAboveTwentyKilometresHasAFurtherOneOverH() {
        QVERIFY(near(classicDragMagnitude_MN(2.0, 50.0), 1.1 * 2.0 / (1.2 * 50.0) / 50.0));
        QVERIFY(near(classicDragMagnitude_MN(2.0, 98.0), 1.1 * 2.0 / (1.2 * 98.0) / 98.0));
    }

    void classicDragVanishesAboveNinetyEightKilometres() {
        QCOMPARE(classicDragMagnitude_MN(2.0, 98.001), 0.0);
        QCOMPARE(classicDragMagnitude_MN(7.0, 500.0), 0.0);
    }

    void classicDragTakesTheAltitudeAsAtLeastOneKilometre() {
        // The paper's law is singular at the ground.
        QVERIFY(near(classicDragMagnitude_MN(0.1, 0.0), 1.1 * 0.1 / 1.2));
        QVERIFY(near(classicDragMagnitude_MN(0.1, 0.5), 1.1 * 0.1 / 1.2));
    }

    void classicDragIsInNewtonsAgainstTheVelocity() {
        const glm::dvec3 v{600.0, 0.0, -800.0}; // 1 km/s
        const glm::dvec3 d = classicDrag(v, 10e3);
        const double expected_N = 1.1 * 1.0 / (1.2 * 10.0) * 1e6;
        QVERIFY(nearVec(d, -expected_N * v / 1000.0, 1e-6));
        QCOMPARE(glm::length(classicDrag({0, 0, 0}, 10e3)), 0.0);
    }

    void dynamicPressureIsHalfRhoVSquared() { QVERIFY(near(dynamicPressure(0.5, 100.0), 2500.0)); }

    void thrustActsAlongTheAxis() {
        QVERIFY(nearVec(thrustForce({0, 1, 0}, 5e5), {0, 5e5, 0}, 0.0));
    }

    void specificImpulseIsLinearInAmbientPressure() {
        QCOMPARE(specificImpulse(450.0, 380.0, 0.0), 450.0);
        QCOMPARE(specificImpulse(450.0, 380.0, 101325.0), 380.0);
        QVERIFY(near(specificImpulse(450.0, 380.0, 101325.0 / 2.0), 415.0));
    }

    void massFlowIsThrustOverIspTimesG0() {
        QVERIFY(near(massFlowRate(0.5e6, 450.0), 0.5e6 / (450.0 * 9.80665)));
    }
};

QTEST_GUILESS_MAIN(TestForces)
#include "test_forces.moc"
