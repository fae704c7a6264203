// SPDX-License-Identifier: GPL-3.0-or-later
// Osculating elements, Kepler propagation and the conic.
#include "engine/physics/orbit.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;

namespace {
constexpr double mu = 3.986004418e14;
constexpr double R = 6371e3;
constexpr double pi = 3.14159265358979323846;
double circularSpeed(double r) {
    return std::sqrt(mu / r);
}
} // namespace

class TestOrbit : public QObject {
    Q_OBJECT
private slots:
    void aCircularOrbitAt400km() {
        const double r = 6771e3;
        const OrbitalElements e = osculatingElements({r, 0, 0}, {0, 0, -circularSpeed(r)}, mu, R);
        QVERIFY(e.bound);
        QVERIFY(e.eccentricity < 1e-14);
        QVERIFY(std::abs(e.semiMajorAxis_m - r) < 1e-6);
        QVERIFY(std::abs(e.apoapsisAltitude_m - 400e3) < 1e-6);
        QVERIFY(std::abs(e.periapsisAltitude_m - 400e3) < 1e-6);
        QVERIFY(std::abs(e.period_s - 5544.855) < 0.01); // docs/design.md, "Accuracy": 5,544.9 s
        QVERIFY(std::abs(circularSpeed(r) - 7672.6) < 0.05);
    }

    void eastwardAtTheEquatorIsInclinationZero() {
        const OrbitalElements e = shapeElements({6771e3, 0, 0}, {0, 0, -7672.6}, mu, R);
        QVERIFY(std::abs(e.inclination_rad) < 1e-12);
    }

    void westwardIsRetrograde() {
        const OrbitalElements e = shapeElements({6771e3, 0, 0}, {0, 0, 7672.6}, mu, R);
        QVERIFY(std::abs(e.inclination_rad - pi) < 1e-12);
    }

    void overThePolesIsNinetyDegrees() {
        const OrbitalElements e = shapeElements({6771e3, 0, 0}, {0, 7672.6, 0}, mu, R);
        QVERIFY(std::abs(e.inclination_rad - pi / 2) < 1e-12);
    }

    void anEllipseFromItsPeriapsis() {
        const double rp = 6571e3, ra = 8371e3, a = 0.5 * (rp + ra);
        const double vp = std::sqrt(mu * (2.0 / rp - 1.0 / a));
        const OrbitalElements e = osculatingElements({0, 0, rp}, {vp, 0, 0}, mu, R);
        QVERIFY(std::abs(e.periapsisRadius_m - rp) < 1e-6);
        QVERIFY(std::abs(e.apoapsisRadius_m - ra) < 1e-5);
        QVERIFY(std::abs(e.eccentricity - (ra - rp) / (ra + rp)) < 1e-12);
        QVERIFY(e.trueAnomaly_rad < 1e-9 || e.trueAnomaly_rad > 2 * pi - 1e-9);
        QVERIFY(std::abs(e.timeToApoapsis_s - e.period_s / 2) < 1e-6);
    }

    void timesToTheApsidesCountDown() {
        const double rp = 6571e3, ra = 8371e3, a = 0.5 * (rp + ra);
        const StateVector peri{{0, 0, rp}, {std::sqrt(mu * (2.0 / rp - 1.0 / a)), 0, 0}};
        const StateVector later = propagateKepler(peri, mu, 1000.0);
        const OrbitalElements e0 = osculatingElements(peri.position_m, peri.velocity_mps, mu, R);
        const OrbitalElements e1 = osculatingElements(later.position_m, later.velocity_mps, mu, R);
        QVERIFY(std::abs(e1.timeToApoapsis_s - (e0.period_s / 2 - 1000.0)) < 1e-5);
        QVERIFY(std::abs(e1.timeToPeriapsis_s - (e0.period_s - 1000.0)) < 1e-5);
        QVERIFY(e1.trueAnomaly_rad > 0.0 && e1.trueAnomaly_rad < pi);
    }

    void aHyperbolaIsUnbound() {
        const double r = 6771e3;
        const OrbitalElements e =
            osculatingElements({r, 0, 0}, {0, 0, -1.5 * circularSpeed(r) * std::sqrt(2.0)}, mu, R);
        QVERIFY(!e.bound);
        QVERIFY(e.eccentricity > 1.0);
        QVERIFY(e.semiMajorAxis_m < 0.0);
        QVERIFY(std::isinf(e.apoapsisAltitude_m));
        QCOMPARE(e.period_s, 0.0);
        QVERIFY(std::abs(e.periapsisRadius_m - r) < 1e-3);
    }

    void keplerPropagationReturnsAfterOnePeriod() {
        const double rp = 6571e3, ra = 9371e3, a = 0.5 * (rp + ra);
        const StateVector s{{rp, 0, 0}, {0, 1000.0, -std::sqrt(mu * (2.0 / rp - 1.0 / a) - 1e6)}};
        const OrbitalElements e = osculatingElements(s.position_m, s.velocity_mps, mu, R);
        const StateVector back = propagateKepler(s, mu, e.period_s);
        QVERIFY(glm::length(back.position_m - s.position_m) < 1e-3);
        QVERIFY(glm::length(back.velocity_mps - s.velocity_mps) < 1e-6);
    }

    void keplerPropagationKeepsEnergyOnAHyperbola() {
        const StateVector s{{6771e3, 0, 0}, {0, 3000.0, -11000.0}};
        const StateVector t = propagateKepler(s, mu, 20000.0);
        const double e0 =
            0.5 * glm::dot(s.velocity_mps, s.velocity_mps) - mu / glm::length(s.position_m);
        const double e1 =
            0.5 * glm::dot(t.velocity_mps, t.velocity_mps) - mu / glm::length(t.position_m);
        QVERIFY(std::abs(e1 / e0 - 1.0) < 1e-9);
    }

    void conicPointsLieOnTheOrbit() {
        const double rp = 6571e3, ra = 8371e3, a = 0.5 * (rp + ra);
        const StateVector s{{rp, 0, 0}, {0, 0, -std::sqrt(mu * (2.0 / rp - 1.0 / a))}};
        const std::vector<glm::dvec3> points = conicPoints(s, mu, 360, 1e9);
        QCOMPARE(points.size(), std::size_t{360});
        for (const glm::dvec3& p : points) {
            QVERIFY(std::abs(p.y) < 1e-6); // in the equatorial plane
            const double r = glm::length(p);
            QVERIFY(r > rp - 1e-3 && r < ra + 1e-3);
        }
    }

    void aHyperbolicConicStopsAtTheGivenRadius() {
        const std::vector<glm::dvec3> points =
            conicPoints({{6771e3, 0, 0}, {0, 0, -12000.0}}, mu, 100, 5e7);
        for (const glm::dvec3& p : points)
            QVERIFY(glm::length(p) <= 5e7 * (1 + 1e-9));
    }
};

QTEST_GUILESS_MAIN(TestOrbit)
#include "test_orbit.moc"
