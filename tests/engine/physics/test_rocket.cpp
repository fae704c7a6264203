// SPDX-License-Identifier: GPL-3.0-or-later
// The rocket's figures and attitude: a uniform cylinder whose thrust axis
// turns about the inertial axes.
#include "engine/physics/rocket.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;

namespace {
bool nearVec(const glm::dvec3& a, const glm::dvec3& b, double tolerance = 1e-12) {
    return glm::length(a - b) <= tolerance;
}
} // namespace

class TestRocket : public QObject {
    Q_OBJECT
private slots:
    void defaultsAreTheOfs1() {
        const StageSpec spec = RocketSpec{}.stages[0];
        QCOMPARE(spec.dryMass_kg, 1000.0);
        QCOMPARE(spec.propellant_kg, 9000.0);
        QCOMPARE(spec.maxThrust_N, 0.5e6);
        QCOMPARE(spec.ispVacuum_s, 450.0);
        QCOMPARE(spec.ispSeaLevel_s, 380.0);
    }

    void fullTankVacuumDeltaVIsAboutTenKilometresASecond() {
        const StageSpec spec = RocketSpec{}.stages[0];
        const double dv = spec.ispVacuum_s * 9.80665 *
                          std::log((spec.dryMass_kg + spec.propellant_kg) / spec.dryMass_kg);
        QVERIFY(std::abs(dv - 10161.0) < 5.0);
    }

    void inertiaIsThatOfAUniformCylinder() {
        const StageSpec spec = RocketSpec{}.stages[0]; // r = 0.6 m, L = 12 m
        const glm::dvec3 i = spec.inertia(10000.0);
        QVERIFY(std::abs(i.y - 0.5 * 10000.0 * 0.36) < 1e-9);
        QVERIFY(std::abs(i.x - 10000.0 * (3.0 * 0.36 + 144.0) / 12.0) < 1e-9);
        QCOMPARE(i.z, i.x);
    }

    void referenceAreaIsTheCrossSection() {
        QVERIFY(std::abs(RocketSpec{}.stages[0].referenceArea_m2() - 3.14159265358979 * 0.36) <
                1e-9);
    }

    void theThrustAxisIsTheBodyYAxis() {
        const RocketState state;
        QVERIFY(nearVec(state.thrustAxis(), {0, 1, 0}));
    }

    void orientationPointingPointsTheThrustAxis_data() {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        QTest::newRow("up") << 0.0 << 1.0 << 0.0;
        QTest::newRow("down") << 0.0 << -1.0 << 0.0;
        QTest::newRow("launch site") << 0.75 << 0.5 << -0.4330127018922193;
        QTest::newRow("-z") << 0.0 << 0.0 << -1.0;
    }
    void orientationPointingPointsTheThrustAxis() {
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        RocketState state;
        state.orientation = orientationPointing({x, y, z});
        QVERIFY(nearVec(state.thrustAxis(), glm::normalize(glm::dvec3(x, y, z)), 1e-12));
    }

    void aRotationCommandTurnsTheAxisAboutTheInertialAxis() {
        RocketState state; // axis +Y
        rotateAboutInertialAxis(state, {1, 0, 0}, 90.0);
        QVERIFY(nearVec(state.thrustAxis(), {0, 0, 1}));
        rotateAboutInertialAxis(state, {0, 1, 0}, 90.0);
        QVERIFY(nearVec(state.thrustAxis(), {1, 0, 0}));
    }

    void rotationsAreAboutInertialNotBodyAxes() {
        // Body axes would give a different result: the second turn is about inertial Z even
        // though the body's own Z has moved.
        RocketState state;
        rotateAboutInertialAxis(state, {1, 0, 0}, 90.0); // axis -> +Z
        rotateAboutInertialAxis(state, {0, 0, 1}, 90.0); // about Z: +Z stays
        QVERIFY(nearVec(state.thrustAxis(), {0, 0, 1}));
    }

    void aFullTurnComesBack() {
        RocketState state;
        state.orientation = orientationPointing({0.75, 0.5, -0.4330127018922193});
        const glm::dvec3 before = state.thrustAxis();
        for (int i = 0; i < 36; ++i)
            rotateAboutInertialAxis(state, {0, 0, 1}, 10.0);
        QVERIFY(nearVec(state.thrustAxis(), before, 1e-12));
    }
};

QTEST_GUILESS_MAIN(TestRocket)
#include "test_rocket.moc"
