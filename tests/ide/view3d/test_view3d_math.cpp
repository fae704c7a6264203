// SPDX-License-Identifier: GPL-3.0-or-later
// The 3D view's math and data, without a GPU: the cameras, camera-relative precision, the
// logarithmic depth, the star catalogue, the models, the smoke and the predictions it draws.
#include "ide/view3d/camera.h"
#include "ide/view3d/mesh_data.h"
#include "ide/view3d/resource_init.h"
#include "ide/view3d/sky.h"
#include "ide/view3d/smoke.h"
#include "ide/view3d/star_catalog.h"

#include "engine/flight/simulation.h"
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"
#include "ide/view3d/view_feed.h"
#include "vm/assembler.h"

#include "ide/view3d/label_layout.h"
#include <QElapsedTimer>
#include <QFile>

#include <QtTest>

#include <glm/geometric.hpp>

using namespace ofs::ide::view3d;

namespace {

constexpr double kR = 6371.0e3;

CameraScene padScene() {
    CameraScene s;
    s.rocket_m = surfacePoint(kR, 30, 30);
    s.rocketAxis = glm::normalize(s.rocket_m);
    s.planetRadius_m = kR;
    return s;
}

CameraScene orbitScene() {
    CameraScene s;
    s.rocket_m = {6771.0e3, 0, 0};
    s.rocketAxis = {0, 0, -1};
    s.planetRadius_m = kR;
    s.orbitNormal = {0, 1, 0};
    s.pathExtent_m = 6771.0e3;
    return s;
}

double altitude(const glm::dvec3& p) {
    return glm::length(p) - kR;
}

} // namespace

class TestView3dMath : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { registerResources(); }

    void chaseCameraLooksAtTheRocketFromItsDistance() {
        CameraRig rig;
        rig.setAutoOrbit(false);
        const CameraScene s = padScene();
        const CameraPose p = rig.update(0.0, s);
        const glm::dvec3 centre = s.rocket_m + s.rocketAxis * 6.0;
        QVERIFY(glm::dot(p.forward(), glm::normalize(centre - p.eye)) > 0.999999);
        QVERIFY(std::abs(glm::length(centre - p.eye) - CameraRig::kChaseDistance_m) < 1e-6);
        QVERIFY(glm::dot(p.up(), glm::normalize(s.rocket_m)) > 0.9); // the horizon is level
    }

    void chaseCameraStandsBackFromALongerStack() {
        CameraRig rig;
        rig.setAutoOrbit(false);
        CameraScene s = padScene();
        s.rocketLength_m = 26.0; // ofs-2 on the pad
        const CameraPose p = rig.update(0.0, s);
        const glm::dvec3 centre = s.rocket_m + s.rocketAxis * 13.0;
        QVERIFY(glm::dot(p.forward(), glm::normalize(centre - p.eye)) > 0.999999);
        QVERIFY(std::abs(glm::length(centre - p.eye) - CameraRig::kChaseDistance_m * 26.0 / 12.0) <
                1e-6);
    }

    void chaseCameraNeverGoesUnderground() {
        CameraRig rig;
        rig.setAutoOrbit(false);
        rig.drag(0, -10000); // pitch as far down as it goes
        rig.setChaseDistance(5000);
        const CameraPose p = rig.update(0.0, padScene());
        QVERIFY2(altitude(p.eye) >= CameraRig::kMinAltitude_m - 1e-6,
                 qPrintable(QString::number(altitude(p.eye))));
    }

    void chaseCameraOrbitsSlowlyWhenLeftAlone() {
        CameraRig rig;
        const CameraScene s = padScene();
        const glm::dvec3 before = rig.update(0.0, s).eye;
        const glm::dvec3 after = rig.update(10.0, s).eye; // after the idle time, it turns
        QVERIFY(glm::length(after - before) > 1.0);
        rig.setAutoOrbit(false);
        QCOMPARE(rig.update(10.0, s).eye, rig.update(10.0, s).eye);
    }

    // pad.obj's tower: a 1.8 m square column 5 m east of the rocket, 16 m tall above the pad's
    // top (1.2 m). For every yaw the chase camera can take, by dragging or its own orbit, the
    // lines of sight to the rocket's base, middle and top pass clear of it.
    void theTowerNeverStandsBetweenTheChaseCameraAndTheRocketOnThePad() {
        CameraScene s = padScene();
        s.launchSite_m = s.rocket_m;
        const LocalFrame f = localFrame(s.rocket_m);
        const glm::dvec3 tower = s.rocket_m + f.east * 5.0;
        const auto blocked = [&](const glm::dvec3& eye) {
            for (double along : {1.0, 6.0, 11.5}) {
                const glm::dvec3 target = s.rocket_m + f.up * along;
                for (int i = 0; i <= 200; ++i) {
                    const glm::dvec3 p = eye + (target - eye) * (i / 200.0);
                    const glm::dvec3 d = p - tower;
                    const double up = glm::dot(d, f.up);
                    if (up < 0.0 || up > 17.5) continue;
                    if (std::abs(glm::dot(d, f.east)) < 1.0 && std::abs(glm::dot(d, f.north)) < 1.0)
                        return true;
                }
            }
            return false;
        };
        CameraRig rig;
        QVERIFY(!blocked(rig.chasePose(s).eye)); // the first view
        for (int deg = 0; deg < 360; deg += 2) {
            rig.setChaseAngles(deg * M_PI / 180.0, 8.0 * M_PI / 180.0);
            QVERIFY2(!blocked(rig.chasePose(s).eye), qPrintable(QString::number(deg)));
        }
        // Left alone, it orbits for minutes and never sweeps behind the tower.
        CameraRig alone;
        for (int step = 0; step < 3000; ++step)
            QVERIFY2(!blocked(alone.update(0.1, s).eye), qPrintable(QString::number(step)));
        // Once the rocket has climbed away from the pad, the camera goes anywhere again.
        CameraScene up = s;
        up.rocket_m = s.rocket_m + f.up * 500.0;
        rig.setChaseAngles(0.0, 8.0 * M_PI / 180.0);
        const glm::dvec3 fromEast = rig.chasePose(up).eye - (up.rocket_m + f.up * 6.0);
        QVERIFY(glm::dot(glm::normalize(fromEast), f.east) > 0.95);
    }

    // The map's labels: the rocket, Pe and "orbit insertion" at nearly one point, the Earth,
    // the Moon and the rocket in a row far away. None covers another, and all stay in view.
    void labelsBesideNearbyPointsDoNotOverlap() {
        const QRectF view(0, 0, 400, 300);
        std::vector<LabelRequest> labels = {
            {QPointF(200, 150), QSizeF(60, 16)},  // rocket
            {QPointF(202, 152), QSizeF(90, 16)},  // Pe 220 km
            {QPointF(199, 149), QSizeF(150, 16)}, // orbit insertion T+1259.2 s
            {QPointF(390, 10), QSizeF(50, 16)},   // the Moon, at the corner
            {QPointF(385, 12), QSizeF(60, 16)},   // a rocket beside it
        };
        const std::vector<QRectF> boxes = layoutLabels(labels, view);
        QCOMPARE(boxes.size(), labels.size());
        for (std::size_t i = 0; i < boxes.size(); ++i) {
            QVERIFY2(view.contains(boxes[i]), qPrintable(QString::number(i)));
            for (std::size_t j = 0; j < i; ++j)
                QVERIFY2(!boxes[i].intersects(boxes[j]),
                         qPrintable(QStringLiteral("%1 %2").arg(i).arg(j)));
            // Each stays beside its own point.
            const QPointF c = boxes[i].center();
            QVERIFY(std::hypot(c.x() - labels[i].anchor.x(), c.y() - labels[i].anchor.y()) <
                    labels[i].size.width() + 30);
        }
        // A fixed box (the legend) is kept clear too.
        const QRectF legend(0, 250, 120, 50);
        const std::vector<QRectF> clear =
            layoutLabels({{QPointF(60, 245), QSizeF(80, 16)}}, view, {legend});
        QVERIFY(!clear.front().intersects(legend));
        QVERIFY(clear.front().bottom() < 245); // moved up, off the legend
        // Alone, a label sits to the right of its point, as before.
        const std::vector<QRectF> one =
            layoutLabels({{QPointF(100, 100), QSizeF(40, 10), 9}}, view);
        QCOMPARE(one.front(), QRectF(109, 95, 40, 10));
    }

    void wheelZoomsTheChaseCamera() {
        CameraRig rig;
        const double d = rig.chaseDistance();
        rig.zoom(2);
        QVERIFY(rig.chaseDistance() < d);
        rig.zoom(-100);
        QVERIFY(rig.chaseDistance() <= 5.0e7);
    }

    void freeCameraFliesWhereItLooks() {
        CameraRig rig;
        rig.setAutoOrbit(false);
        const CameraScene s = padScene();
        rig.update(0.0, s);
        rig.setMode(CameraMode::Free);
        rig.update(CameraRig::kTransition_s, s);
        const CameraPose start = rig.pose();
        rig.setFreeMotion({0, 0, 1});
        const CameraPose moved = rig.update(0.5, s);
        const glm::dvec3 step = moved.eye - start.eye;
        QVERIFY(glm::length(step) > 1.0);
        QVERIFY(glm::dot(glm::normalize(step), start.forward()) > 0.99);
        // Flying down into the ground stops at the surface.
        rig.setFreeMotion({0, -1, 0});
        for (int i = 0; i < 50; ++i)
            rig.update(1.0, s);
        QVERIFY(altitude(rig.pose().eye) >= CameraRig::kMinAltitude_m - 1e-6);
    }

    void mapCameraShowsTheWholeOrbit() {
        CameraRig rig;
        CameraScene s = orbitScene();
        rig.setMode(CameraMode::Map);
        const CameraPose p = rig.update(CameraRig::kTransition_s, s);
        for (int k = 0; k < 36; ++k) {
            const double a = k * M_PI / 18;
            const glm::dvec3 point = 6771.0e3 * glm::dvec3(std::cos(a), 0, -std::sin(a));
            glm::dvec2 px;
            QVERIFY(projectToScreen(p, point, 1280, 720, px));
            QVERIFY2(px.x > 0 && px.x < 1280 && px.y > 0 && px.y < 720,
                     qPrintable(QStringLiteral("%1 %2").arg(px.x).arg(px.y)));
        }
    }

    // A trip to the Moon: the path runs 400,000 km one way from the planet. The map frames the
    // middle of the trip, so both ends are in the picture and they fill most of its height.
    void mapCameraFramesATripToTheMoonFromEndToEnd() {
        CameraRig rig;
        CameraScene s = orbitScene();
        const glm::dvec3 moon(400.0e6, 0.0, -30.0e6);
        s.rocket_m = 0.9 * moon;
        s.pathExtent_m = glm::length(moon);
        s.pathLow_m = glm::dvec3(-kR, 0.0, -30.0e6);
        s.pathHigh_m = glm::dvec3(400.0e6, 0.0, 10.0e6);
        rig.setMode(CameraMode::Map);
        const CameraPose p = rig.update(CameraRig::kTransition_s, s);
        glm::dvec2 earth, far;
        QVERIFY(projectToScreen(p, glm::dvec3(0.0), 1280, 720, earth));
        QVERIFY(projectToScreen(p, moon, 1280, 720, far));
        for (const glm::dvec2& px : {earth, far})
            QVERIFY2(px.x > 0 && px.x < 1280 && px.y > 0 && px.y < 720,
                     qPrintable(QStringLiteral("%1 %2").arg(px.x).arg(px.y)));
        // Centred on the planet, the Moon's end would be at the edge and the planet in the
        // middle: now they are both well inside, far apart.
        QVERIFY2(glm::length(far - earth) > 0.6 * 720,
                 qPrintable(QString::number(glm::length(far - earth))));
    }

    void switchingModesIsSmoothAndEndsInTheNewMode() {
        CameraRig rig;
        rig.setAutoOrbit(false);
        const CameraScene s = orbitScene();
        const CameraPose chase = rig.update(0.0, s);
        rig.setMode(CameraMode::Map);
        QVERIFY(rig.transitioning());
        double lastRadius = glm::length(chase.eye);
        const int steps = 60;
        for (int i = 0; i < steps; ++i) {
            const CameraPose p = rig.update(CameraRig::kTransition_s / steps, s);
            const double r = glm::length(p.eye);
            QVERIFY(r >= lastRadius * 0.999);    // out, never back and forth
            QVERIFY(r <= lastRadius * 1.25 + 1); // no jump
            lastRadius = r;
        }
        QVERIFY(!rig.transitioning());
        const CameraPose map = rig.mapPose(s);
        QVERIFY(glm::length(rig.pose().eye - map.eye) < 1e-3);
    }

    void moonDemoEndsWithTheEarthOverTheMoonsLimb() {
        CameraRig rig;
        const CameraScene s = padScene();
        rig.setMode(CameraMode::Moon);
        rig.update(CameraRig::kTransition_s, s);
        QVERIFY(rig.moonProgress() < 0.01);
        for (int i = 0; i < 40; ++i)
            rig.update(1.0, s); // runs by itself, 30 s
        QCOMPARE(rig.moonProgress(), 1.0);
        const CameraPose p = rig.pose();
        QVERIFY(glm::length(p.eye - moonPosition()) < 5 * kMoonRadius_m);
        QVERIFY(glm::dot(p.forward(), glm::normalize(-p.eye)) > 0.999); // at the Earth
        glm::dvec2 px;
        QVERIFY(projectToScreen(p, glm::dvec3(0.0), 1280, 720, px));
        QVERIFY(std::abs(px.x - 640) < 2 && std::abs(px.y - 360) < 2);
    }

    void matricesRelativeToTheEyeKeepMillimetresInOrbit() {
        // 20 m from a rocket 6,771 km from the centre: computed relative to the eye in double,
        // then cast, the rocket's offset is exact to a micrometre; in float world coordinates
        // it would be off by decimetres and jump from frame to frame.
        CameraPose pose;
        pose.eye = glm::dvec3(6771.0e3 + 0.123456, 20.0, 3.0);
        const glm::dvec3 rocket(6771.0e3, 0.0, 0.0);
        const glm::dvec3 relative = toCamera(pose, rocket);
        const glm::vec3 asFloat(relative);
        QVERIFY(glm::length(glm::dvec3(asFloat) - relative) < 1e-5);
        const glm::vec3 naive = glm::vec3(rocket) - glm::vec3(pose.eye);
        QVERIFY(glm::length(glm::dvec3(naive) - (rocket - pose.eye)) > 0.05);
    }

    void logarithmicDepthCoversOneMetreToTheSun() {
        const double far = kFarDepth_m;
        QVERIFY(logDepth(kNearDepth_m, far) > 0.0);
        QVERIFY(logDepth(kSunDistance_m, far) <= 1.0);
        double last = 0.0;
        for (double d = 1.0; d < far; d *= 1.7) {
            QVERIFY(logDepth(d, far) > last);
            last = logDepth(d, far);
        }
        // A 24-bit buffer tells apart 1 mm at 20 m (the pad's top is 0.6 m above the ground).
        const double steps = (logDepth(20.001, far) - logDepth(20.0, far)) * (1 << 24);
        QVERIFY2(steps >= 1.0, qPrintable(QString::number(steps)));
    }

    void sunAndMoonStandWhereTheReadmeSays() {
        QCOMPARE(glm::length(sunPosition()), kSunDistance_m);
        QCOMPARE(glm::length(moonPosition()), kMoonDistance_m);
        const glm::dvec3 site = glm::normalize(surfacePoint(kR, 30, 30));
        const double sunElevation = std::asin(glm::dot(site, sunDirection())) * 180 / M_PI;
        QVERIFY(sunElevation > 20 && sunElevation < 30); // a morning launch
        QVERIFY(std::abs(glm::dot(sunDirection(), glm::normalize(moonPosition()))) < 1e-9);
    }

    void starCatalogReadsXplanetsFormat() {
        const char* text = "# comment\n"
                           "\n"
                           "-16.7161  6.7525 -1.46 \"  9Alp CMa\" 2491  48915 151881\n"
                           " 89.2642  2.5303  2.02 \"  1Alp UMi\"  424   8890    308\n";
        const StarCatalog c = parseStarCatalog(text);
        QCOMPARE(c.stars.size(), std::size_t(2));
        QVERIFY(c.errors.empty());
        const Star& sirius = c.stars[0];
        QCOMPARE(sirius.hr, 2491);
        QCOMPARE(sirius.magnitude, -1.46);
        QVERIFY(std::abs(glm::length(sirius.direction) - 1.0) < 1e-12);
        QVERIFY(sirius.direction.y < 0);         // south of the celestial equator
        QVERIFY(c.stars[1].direction.y > 0.999); // Polaris, at the pole
        QCOMPARE(tabulatedBv(2491), 0.00);
        QVERIFY(std::isnan(tabulatedBv(1)));
    }

    void starColoursRunFromBlueToRed() {
        const glm::vec3 rigel = colourForBv(-0.03), betelgeuse = colourForBv(1.85);
        QVERIFY(rigel.b > rigel.r);
        QVERIFY(betelgeuse.r > betelgeuse.b);
        QCOMPARE(colourForBv(std::nan("")), glm::vec3(1.0f));
    }

    void starCatalogSkipsBadLinesAndSaysWhich() {
        const StarCatalog c = parseStarCatalog("abc def\n10 25 1.0\n 1.0 2.0 3.0\n");
        QCOMPARE(c.stars.size(), std::size_t(1));
        QCOMPARE(c.errors.size(), std::size_t(2));
        QVERIFY(QString::fromStdString(c.errors[0]).startsWith("line 1:"));
        QVERIFY(QString::fromStdString(c.errors[1]).startsWith("line 2:")); // RA 25 h
    }

    void shippedCatalogHasTheWholeBrightStarCatalogue() {
        QFile f(QStringLiteral(":/ofs/stars/BSC"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray text = f.readAll();
        const StarCatalog c = parseStarCatalog(std::string_view(text.constData(), text.size()));
        QVERIFY2(c.stars.size() > 9000, qPrintable(QString::number(c.stars.size())));
        QVERIFY(c.errors.empty());
    }

    void rocketModelIsTwelveMetresLongAlongY() {
        QString error;
        const MeshData m = loadObjFile(QStringLiteral(":/ofs/models/rocket.obj"), &error);
        QVERIFY2(!m.indices.empty(), qPrintable(error));
        float lo[3], hi[3];
        m.bounds(lo, hi);
        QVERIFY(std::abs(lo[1]) < 1e-3 && std::abs(hi[1] - 12.0f) < 1e-3);
        QVERIFY(hi[0] < 1.6f && lo[0] > -1.6f); // the body 1.2 m across, fins to 1.55 m
        // Vertex colours came through assimp: the nose is red, the body not all one colour.
        bool red = false;
        for (std::size_t i = 0; i < m.vertices.size(); i += MeshData::kFloatsPerVertex)
            red |= m.vertices[i + 6] > 0.7f && m.vertices[i + 7] < 0.2f;
        QVERIFY(red);
    }

    void padModelHasItsTowerAndStandsOnTheGround() {
        const MeshData m = loadObjFile(QStringLiteral(":/ofs/models/pad.obj"));
        QVERIFY(!m.indices.empty());
        float lo[3], hi[3];
        m.bounds(lo, hi);
        QVERIFY(hi[1] > 16.0f); // the tower
        QVERIFY(lo[1] < 0.0f);  // the slab sits in the ground, its top above it
    }

    void badModelTextSaysWhy() {
        QString error;
        const MeshData m = loadObj("this is not a model", &error);
        QVERIFY(m.indices.empty());
        QVERIFY(!error.isEmpty());
        QVERIFY(loadObjFile(QStringLiteral("/nonexistent.obj"), &error).indices.empty());
        QVERIFY(error.contains("nonexistent"));
    }

    void smokeTrailsABurningRocketInTheAirOnly() {
        Smoke smoke;
        SmokeSource air;
        air.nozzle = surfacePoint(kR, 30, 30) + glm::normalize(surfacePoint(kR, 30, 30)) * 500.0;
        air.axis = glm::normalize(air.nozzle);
        air.thrustFraction = 0.8;
        air.altitude_m = 500;
        for (int i = 0; i < 10; ++i) {
            air.nozzle += air.axis * 20.0;
            smoke.update(0.1, air);
        }
        QVERIFY(smoke.puffs().size() >= 25);
        for (const SmokePuff& p : smoke.puffs())
            QVERIFY(glm::dot(p.position - air.nozzle, air.axis) <= 1.0); // behind the nozzle
        SmokeSource space = air;
        space.altitude_m = 200e3;
        Smoke none;
        none.update(1.0, space);
        QVERIFY(none.puffs().empty());
        air.thrustFraction = 0.0;
        smoke.update(20.0, air); // the engine off: the smoke fades away
        QVERIFY(smoke.puffs().empty());
    }

    void predictionOfACircularOrbitIsAClosedConicWithItsApsides() {
        const ofs::Scenario scenario = ofs::loadScenario("leo-400", ofs::scenariosDir());
        auto program = std::make_shared<const ofs::vm::Program>(ofs::vm::assemble("halt\n"));
        const ofs::Simulation sim(scenario, program);
        const auto p = ofs::ide::ViewFeed::predict(sim);
        QVERIFY(p->closed);
        QVERIFY(!p->impacts);
        QVERIFY(p->points_m.size() >= 100);
        QVERIFY(p->apoapsis.valid && p->periapsis.valid);
        QVERIFY(std::abs(p->apoapsis.altitude_m - 400e3) < 2e3);
        QVERIFY(std::abs(p->periapsis.altitude_m - 400e3) < 2e3);
        QVERIFY(std::abs(glm::length(p->apoapsis.position_m) - 6771e3) < 2e3);
    }

    void predictionOfABallisticHopRunsOutToTheGround() {
        ofs::Scenario scenario = ofs::loadScenario("earth", ofs::scenariosDir());
        ofs::InitialState start;
        start.position_m = {6371e3 + 50e3, 0, 0};
        start.velocity_mps = {500, 0, -1000};
        scenario.initialState = start;
        auto program = std::make_shared<const ofs::vm::Program>(ofs::vm::assemble("halt\n"));
        const ofs::Simulation sim(scenario, program);
        const auto p = ofs::ide::ViewFeed::predict(sim);
        QVERIFY(p->impacts);
        QVERIFY(!p->closed);
        QVERIFY(std::abs(glm::length(p->points_m.back()) - 6371e3) < 10.0); // on the ground
        QVERIFY(p->apoapsis.valid && p->apoapsis.altitude_m > 50e3);
        QVERIFY(!p->periapsis.valid); // under the ground: not marked
    }

    void theViewDrawsTheMoonWhereThePhysicsHasIt() {
        auto program = std::make_shared<const ofs::vm::Program>(ofs::vm::assemble("halt\n"));
        ofs::Simulation sim(ofs::loadScenario("earth-moon", ofs::scenariosDir()), program);
        sim.run(3600 * 250);
        ofs::ide::ViewFeed feed;
        ofs::ide::FlightViewState view;
        feed.fill(sim, view, false);
        const glm::dvec3 expected = ofs::moonPosition(*sim.scenario().moon, 3600.0);
        QVERIFY(glm::length(view.moon_m - expected) < 1e-6);
        QVERIFY(glm::length(view.moon_m - ofs::ide::view3d::moonPosition()) > 1e6);
        // Without a Moon in the scenario, the sky's fixed place.
        ofs::Simulation plain(ofs::loadScenario("earth", ofs::scenariosDir()), program);
        feed.reset();
        feed.fill(plain, view, false);
        QCOMPARE(view.moon_m, ofs::ide::view3d::moonPosition());
    }

    // earth-2stage: full thrust, CMD_STAGE at 20 s. After it the view draws the upper stage's
    // size and engine, and the released stage where the physics has it, tail first.
    void theViewDrawsTheReleasedStageAndTheUpperStack() {
        auto program = std::make_shared<const ofs::vm::Program>(ofs::vm::assemble(R"(
        set r1, CMD_THRUST
        fset f1, 1000.0
        cmd r1, f1
        set r0, TM_TIMESTAMP
        fset f2, 20000.0
wait:   fld f0, r0
        fcmp f0, f2
        jc wait
        set r1, CMD_STAGE
        cmd r1, f1
spin:   jmp spin
)"));
        ofs::Simulation sim(ofs::loadScenario("earth-2stage", ofs::scenariosDir()), program);
        ofs::ide::ViewFeed feed;
        ofs::ide::FlightViewState view;
        feed.fill(sim, view, false);
        QCOMPARE(view.rocketLength_m, 26.0); // both stages: 18 m + 8 m
        QCOMPARE(view.maxThrust_N, 1.5e6);
        QVERIFY(view.spentStages.empty());
        sim.run(25 * 250);
        QVERIFY(sim.stack() && sim.stack()->spent.size() == 1);
        feed.fill(sim, view, false);
        QCOMPARE(view.rocketLength_m, 8.0);
        QCOMPARE(view.rocketDiameter_m, 1.8);
        QCOMPARE(view.maxThrust_N, 0.35e6);
        QCOMPARE(view.spentStages.size(), std::size_t{1});
        const ofs::ide::StageBody& stage = view.spentStages.front();
        QCOMPARE(stage.length_m, 18.0);
        QCOMPARE(stage.diameter_m, 2.4);
        const ofs::SpentStage& spent = sim.stack()->spent.front();
        QVERIFY(glm::length(stage.position_m - spent.position_m) < 1e-9);
        const glm::dvec3 nose = stage.orientation * glm::dvec3(0, 1, 0);
        QVERIFY(glm::dot(nose, glm::normalize(spent.velocity_mps)) < -0.999);
    }

    void aShortGhostRunLandsInTheView() {
        ofs::Simulation sim = orbitingSimulation();
        ofs::ide::ViewFeed feed;
        feed.setGhostSpan(2.0);
        ofs::ide::FlightViewState view;
        feed.fill(sim, view, true);
        for (int i = 0; i < 3000 && feed.pending(); ++i) {
            QTest::qSleep(10);
            feed.fill(sim, view, true);
        }
        QVERIFY(!feed.pending());
        QVERIFY(view.ghost);
        QCOMPARE(view.ghost->span_s, 2.0);
        QVERIFY(!view.ghost->samples.empty());
    }

    // In orbit, with nothing to end it, a ghost of kLongGhost_s takes minutes to fly: only a run
    // that is cancelled lets these return in a couple of seconds.
    void aResetCancelsTheGhostRunUnderWay() {
        ofs::Simulation sim = orbitingSimulation();
        ofs::ide::ViewFeed feed;
        feed.setGhostSpan(kLongGhost_s);
        ofs::ide::FlightViewState view;
        feed.fill(sim, view, true);
        QVERIFY(feed.pending());
        QElapsedTimer clock;
        clock.start();
        feed.reset();
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
    }

    void aGhostForANewerMomentCancelsTheOldOne() {
        ofs::Simulation sim = orbitingSimulation();
        ofs::ide::ViewFeed feed;
        feed.setGhostSpan(kLongGhost_s);
        ofs::ide::FlightViewState view;
        feed.fill(sim, view, true);
        sim.tick();
        QElapsedTimer clock;
        clock.start();
        feed.fill(sim, view, true); // paused one tick on: that moment's ghost replaces the old
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
        QVERIFY(feed.pending());
        feed.setGhostSpan(0.0); // off: the run under way is cancelled too
        clock.start();
        feed.fill(sim, view, true);
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
        QVERIFY(!feed.pending());
    }

    void destroyingTheFeedCancelsTheGhostRun() {
        ofs::Simulation sim = orbitingSimulation();
        QElapsedTimer clock;
        {
            ofs::ide::ViewFeed feed;
            feed.setGhostSpan(kLongGhost_s);
            ofs::ide::FlightViewState view;
            feed.fill(sim, view, true);
            QVERIFY(feed.pending());
            clock.start();
        }
        QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
    }

private:
    static constexpr double kLongGhost_s = 1.0e5;

    static ofs::Simulation orbitingSimulation() {
        const ofs::Scenario scenario = ofs::loadScenario("leo-400", ofs::scenariosDir());
        auto program = std::make_shared<const ofs::vm::Program>(ofs::vm::assemble("halt\n"));
        return ofs::Simulation(scenario, program);
    }
};

QTEST_GUILESS_MAIN(TestView3dMath)
#include "test_view3d_math.moc"
