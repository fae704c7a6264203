// SPDX-License-Identifier: GPL-3.0-or-later
// How the bodies turn (engine/sky/rotation.h) with the elements of resources/sky/bodies.json,
// against figures worked by hand from the IAU WGCCRE 2015 formulas.
#include "engine/io/bodies_file.h"
#include "engine/sky/rotation.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;
using namespace ofs::sky;

namespace {

BodyCatalogue catalogue() {
    return loadBodies(std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "sky" / "bodies.json");
}

} // namespace

class TestRotation : public QObject {
    Q_OBJECT
private slots:
    void theEarthTurnsFrom190_147DegreesAtJ2000() {
        const BodyCatalogue bodies = catalogue();
        const RotationElements& earth = bodies.find(kEarth)->rotation;
        const Orientation o = orientationAt(earth, Tdb{0.0});
        QCOMPARE(o.meridian_deg, 190.147);
        QCOMPARE(o.poleDec_deg, 90.0);
        // A day later: 360.9856235° on.
        const Orientation later = orientationAt(earth, Tdb{86400.0});
        QVERIFY(std::abs(later.meridian_deg - (190.147 + 360.9856235)) < 1e-9);
        // A sidereal day: 86164.09 s.
        QVERIFY(std::abs(2.0 * 3.14159265358979 / spinRate_radps(earth) - 86164.0989) < 0.01);
    }

    void theMoonsPoleAtJ2000IsTheSeriesSum() {
        // α0 = 269.9949 + Σ αk sin Ek(0), worked out from the thirteen angles at J2000.
        const BodyCatalogue bodies = catalogue();
        const RotationElements& moon = bodies.find(kMoon)->rotation;
        const Orientation o = orientationAt(moon, Tdb{0.0});
        double ra = 269.9949;
        double dec = 66.5392;
        for (std::size_t k = 0; k < moon.angles.size(); ++k) {
            const double e = moon.angles[k].atJ2000_deg * 3.14159265358979323846 / 180.0;
            ra += moon.raSin_deg[k] * std::sin(e);
            dec += moon.decCos_deg[k] * std::cos(e);
        }
        QVERIFY(std::abs(o.poleRa_deg - ra) < 1e-12);
        QVERIFY(std::abs(o.poleDec_deg - dec) < 1e-12);
        // E1 = 125.045°: the biggest term moves the pole −3.8787 sin 125.045° = −3.176° in α.
        QVERIFY(std::abs(o.poleRa_deg - 266.86) < 0.05);
        QVERIFY(std::abs(o.poleDec_deg - 65.64) < 0.05);
    }

    void theBodyAxesAreARotationWithZOnThePole() {
        const BodyCatalogue bodies = catalogue();
        for (const BodySpec& body : bodies.bodies) {
            const Orientation o = orientationAt(body.rotation, Tdb{1.0e8});
            const glm::dmat3 m = bodyToIcrf(o);
            const glm::dmat3 identity = glm::transpose(m) * m;
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    QVERIFY(std::abs(identity[c][r] - (c == r ? 1.0 : 0.0)) < 1e-14);
            QVERIFY(glm::length(m[2] - poleIcrf(o)) < 1e-14);
            QVERIFY(glm::determinant(m) > 0.0);
        }
    }

    void theEarthsPrimeMeridianAtJ2000PointsToItsAngleFromTheEquinox() {
        // With the pole on the ICRF's z, the body x axis lies W from the node (α + 90° = 90°):
        // at 190.147° + 90° = 280.147° from the ICRF x axis.
        const BodyCatalogue bodies = catalogue();
        const Orientation o = orientationAt(bodies.find(kEarth)->rotation, Tdb{0.0});
        const glm::dvec3 x = bodyToIcrf(o)[0];
        const double angle = std::atan2(x.y, x.x) * 180.0 / 3.14159265358979323846;
        QVERIFY(std::abs(angle - (280.147 - 360.0)) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestRotation)
#include "test_rotation.moc"
