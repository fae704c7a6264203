// SPDX-License-Identifier: GPL-3.0-or-later
// The ground as a surface to land on ("ground": "contact"): Bullet stops the rocket on a patch
// of ground below it, a touchdown under the limits lands (the ground then holds the rocket as
// the pad does), faster or tilted it crashes; the default altitude test stays as it was.
#include "engine/conditions/mission.h"
#include "engine/flight/headless_flight.h"
#include "engine/flight/simulation.h"
#include "engine/io/grading.h"
#include "engine/io/headless_report.h"
#include "engine/io/mission_file.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/ground_contact.h"
#include "engine/physics/mass_properties.h"
#include "engine_test_support.h"
#include "vm/memory_map.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

namespace {

// The booster-landing preset started `altitude_m` up at `vertical_mps` (negative: falling),
// drifting east at `east_mps`; `more` adds fields to the scenario.
Scenario boosterFrom(double altitude_m, double vertical_mps, double east_mps = 0.0,
                     const std::string& more = "") {
    return parseScenario(R"({"preset": "booster-landing", "air_start": {"altitude_m": )" +
                             std::to_string(altitude_m) + R"(, "vertical_speed_mps": )" +
                             std::to_string(vertical_mps) + R"(, "east_speed_mps": )" +
                             std::to_string(east_mps) + "}" + more + "}",
                         "test.json", test::presetDir());
}

// programs/ballistic.asm on the earth preset: its impact time before contact mode existed.
constexpr double kBallisticImpact_s = 822.3913943509228;

const Event* findEvent(const Simulation& sim, EventKind kind) {
    for (const Event& e : sim.history().events())
        if (e.kind == kind) return &e;
    return nullptr;
}

std::size_t countEvents(const Simulation& sim, EventKind kind) {
    std::size_t n = 0;
    for (const Event& e : sim.history().events())
        n += e.kind == kind ? 1 : 0;
    return n;
}

// The angle between the thrust axis and the local up, degrees.
double tiltOf(const Simulation& sim) {
    const glm::dvec3 up = glm::normalize(sim.rocket().position_m);
    return glm::degrees(std::acos(glm::dot(sim.rocket().thrustAxis(), up)));
}

// Runs until `kind` happens or the flight ends, at most `seconds`.
void runUntil(Simulation& sim, EventKind kind, double seconds) {
    while (!sim.finished() && !findEvent(sim, kind) && sim.time_s() < seconds)
        sim.tick();
}

// Waits for the landing (the speed reads exactly 0 on the ground), then THRUST MN: a lift-off
// when it is more than the weight.
std::string liftOffAfterLanding(const char* thrust) {
    return std::string(R"(
        set r0, TM_SPEED
        fset f1, 0.0
wait:   fld f0, r0
        fcmp f0, f1
        jnz wait
        set r1, CMD_THRUST
        fset f2, )") +
           thrust + R"(
        cmd r1, f2
        halt
)";
}

// A controlled descent on the booster's engine, straight down: the vertical speed follows
// -(1 + 0.5 h) m/s, then the engine is cut on the ground.
constexpr const char* kGentleDescent = R"(
loop:   set r0, TM_ALTITUDE
        fld f0, r0
        fset f1, 500.0          ; km -> m, times 0.5 /s
        fmul f0, f1
        fset f1, 1.0
        fadd f0, f1
        fset f1, 0.0
        fsub f1, f0             ; f1 = target vertical speed, m/s
        set r0, TM_VSPEED
        fld f2, r0
        fset f3, 1000.0
        fmul f2, f3             ; m/s
        fset f4, 0.0
        fcmp f2, f4
        jz ground               ; exactly 0: held by the ground
        fsub f1, f2
        fset f3, 3.0
        fmul f1, f3
        fset f3, 9.81
        fadd f1, f3             ; m/s² wanted
        set r0, TM_MASS
        fld f3, r0
        fmul f1, f3
        fset f3, 0.001
        fmul f1, f3             ; MN
        set r1, CMD_THRUST
        cmd r1, f1
        jmp loop
ground: set r1, CMD_THRUST
        fset f1, 0.0
        cmd r1, f1
        halt
)";

} // namespace

class TestGroundContact : public QObject {
    Q_OBJECT
private slots:
    void theScenarioFieldsHaveRangesAndNames() {
        const Scenario booster = preset("booster-landing");
        QCOMPARE(booster.ground, GroundModel::Contact);
        QVERIFY(booster.airStart.has_value());
        QCOMPARE(booster.airStart->altitude_m, 3000.0);
        QCOMPARE(booster.touchdown.maxVerticalSpeed_mps, 5.0);
        QCOMPARE(preset("earth").ground, GroundModel::Altitude);
        const auto error = [](const char* text) {
            try {
                (void)parseScenario(text, "s.json", test::presetDir());
            } catch (const ScenarioError& e) {
                return std::string(e.what());
            }
            return std::string();
        };
        QCOMPARE(
            error(R"({"ground": "soft"})"),
            std::string(R"(s.json: ground: expected one of "altitude" "contact", got "soft")"));
        QVERIFY(error(R"({"touchdown": {"max_tilt_deg": 95}})")
                    .starts_with("s.json: touchdown.max_tilt_deg: expected a number from 0 to 90"));
        QVERIFY(error(R"({"touchdown": {"max_vertical_speed_mps": -1}})")
                    .starts_with("s.json: touchdown.max_vertical_speed_mps: expected"));
        QVERIFY(error(R"({"air_start": {"altitude_m": -3}})")
                    .starts_with("s.json: air_start.altitude_m: expected a number from 0"));
        QVERIFY(error(R"({"air_start": {"speed": 3}})")
                    .starts_with("s.json: air_start.speed: unknown field"));
        QVERIFY(error(R"({"air_start": {}, "initial_state": {"position_km": [7000, 0, 0],
                          "velocity_kmps": [0, 0, 7]}})")
                    .starts_with("s.json: air_start: not with initial_state"));
        // The air start is above the launch site, the thrust axis up.
        const std::optional<InitialState> start = startInAir(booster);
        QVERIFY(start.has_value());
        const glm::dvec3 up = glm::normalize(start->position_m);
        QVERIFY(std::abs(glm::length(start->position_m) - (6371.0e3 + 3000.0)) < 1e-6);
        QVERIFY(std::abs(glm::dot(start->velocity_mps, up) + 150.0) < 1e-9);
        QVERIFY(std::abs(glm::length(start->velocity_mps - glm::dot(start->velocity_mps, up) * up) -
                         3.0) < 1e-9);
        QVERIFY(glm::length(*start->thrustAxis - up) < 1e-12);
    }

    void aSlowTouchdownLandsAndTheRocketRestsThere() {
        // 3 m/s down from 2 m, the engine off: about 6.9 m/s at the ground is too fast, so
        // from 0.3 m: sqrt(9 + 2 g 0.3) = 3.8 m/s.
        Simulation sim(boosterFrom(0.3, -3), test::haltProgram());
        runUntil(sim, EventKind::Landed, 10.0);
        const Event* landed = findEvent(sim, EventKind::Landed);
        QVERIFY(landed);
        QVERIFY(!sim.finished());
        QVERIFY(sim.ground() && sim.ground()->resting);
        const Landing& l = *sim.ground()->lastLanding;
        QVERIFY2(std::abs(l.verticalSpeed_mps - 3.79) < 0.05,
                 qPrintable(QString::number(l.verticalSpeed_mps)));
        QVERIFY(l.horizontalSpeed_mps < 1e-9);
        QVERIFY(l.tilt_deg < 1e-6);
        QVERIFY2(QString::fromStdString(landed->text).startsWith("landed at 3.8"),
                 landed->text.c_str());
        QVERIFY(QString::fromStdString(landed->text).endsWith("30.000°N 30.000°E"));
        // At rest for 10 s: the same place, within centimetres of the surface, speed 0.
        const glm::dvec3 at = sim.rocket().position_m;
        const double altitude = sim.readout().altitude_m;
        QVERIFY2(std::abs(altitude) < 0.03, qPrintable(QString::number(altitude)));
        sim.run(2500);
        QVERIFY(!sim.finished());
        QCOMPARE(sim.rocket().position_m, at);
        QCOMPARE(sim.readout().speed_mps, 0.0);
        QCOMPARE(sim.readout().altitude_m, altitude);
        QCOMPARE(countEvents(sim, EventKind::Landed), std::size_t{1});
        QVERIFY(!findEvent(sim, EventKind::Impact));
    }

    void tooFastDownIsAnImpactWithItsSpeed() {
        Simulation sim(boosterFrom(1, -8), test::haltProgram());
        runUntil(sim, EventKind::Impact, 10.0);
        QVERIFY(sim.finished());
        QVERIFY(sim.impact().has_value());
        QVERIFY(!findEvent(sim, EventKind::Landed));
        const Event* impact = findEvent(sim, EventKind::Impact);
        QVERIFY(impact);
        // sqrt(64 + 2 g) = 9.15 m/s
        QVERIFY2(QString::fromStdString(impact->text).startsWith("impact (9.1"),
                 impact->text.c_str());
        QVERIFY2(QString::fromStdString(impact->text)
                     .contains("m/s down, over the 5.00 m/s limit) at 0.009 km/s"),
                 impact->text.c_str());
        QVERIFY(std::abs(sim.impact()->speed_mps - 9.15) < 0.05);
    }

    void tooFastAcrossIsAnImpact() {
        Simulation sim(boosterFrom(0.2, -1, 3), test::haltProgram());
        runUntil(sim, EventKind::Impact, 10.0);
        QVERIFY(sim.impact().has_value());
        const Event* impact = findEvent(sim, EventKind::Impact);
        QVERIFY2(QString::fromStdString(impact->text)
                     .startsWith("impact (3.00 m/s across, over the 2.00 m/s limit)"),
                 impact->text.c_str());
        // Under the limit, the same drift lands.
        Simulation slow(boosterFrom(0.2, -1, 1.5), test::haltProgram());
        runUntil(slow, EventKind::Landed, 10.0);
        QVERIFY(findEvent(slow, EventKind::Landed));
        const double across = slow.ground()->lastLanding->horizontalSpeed_mps;
        QVERIFY2(std::abs(across - 1.5) < 1e-3, qPrintable(QString::number(across)));
    }

    void tiltedItTipsOver() {
        // Turned 25° about X by the first tick's command, 16.5° from the local up here: the
        // rim meets the ground first, and it tips over.
        Simulation sim(boosterFrom(0.3, -1),
                       assembleOrDie("set r1, CMD_ROT_X\nfset f1, 25.0\ncmd r1, f1\nhalt\n"));
        runUntil(sim, EventKind::Impact, 10.0);
        const Event* impact = findEvent(sim, EventKind::Impact);
        QVERIFY(impact);
        QVERIFY(!findEvent(sim, EventKind::Landed));
        const double tilt = tiltOf(sim);
        QVERIFY2(std::abs(tilt - 16.5) < 0.1, qPrintable(QString::number(tilt)));
        QVERIFY2(QString::fromStdString(impact->text)
                     .startsWith(QString("impact (tipped over: tilt %1°, the limit is under 6.8°)")
                                     .arg(tilt, 0, 'f', 1)),
                 impact->text.c_str());
        // 12° about X, 7.9° from the up: within the scenario's 10°, but past the booster's own
        // tip-over angle (6.8° full: its centre of mass 7.5 m over a 0.9 m radius). It topples.
        Simulation toppling(boosterFrom(0.3, -1),
                            assembleOrDie("set r1, CMD_ROT_X\nfset f1, 12.0\ncmd r1, f1\nhalt\n"));
        runUntil(toppling, EventKind::Impact, 10.0);
        QVERIFY(!findEvent(toppling, EventKind::Landed));
        QVERIFY(std::abs(tiltOf(toppling) - 7.9) < 0.1);
        QVERIFY2(QString::fromStdString(findEvent(toppling, EventKind::Impact)->text)
                     .contains("tipped over: tilt 7.9°, the limit is under 6.8°"),
                 findEvent(toppling, EventKind::Impact)->text.c_str());
        // 9° about X, under 6.8° from the up: it stands.
        Simulation upright(boosterFrom(0.3, -1),
                           assembleOrDie("set r1, CMD_ROT_X\nfset f1, 9.0\ncmd r1, f1\nhalt\n"));
        runUntil(upright, EventKind::Landed, 10.0);
        QVERIFY(findEvent(upright, EventKind::Landed));
        QVERIFY(std::abs(upright.ground()->lastLanding->tilt_deg - tiltOf(upright)) < 1e-6);
        QVERIFY2(tiltOf(upright) > 5.0 && tiltOf(upright) < 6.8,
                 qPrintable(QString::number(tiltOf(upright))));
    }

    // The tip-over angle: the centre of mass over the edge of the base.
    void theTiltLimitIsTheRocketsOwnTipOverAngle() {
        const Scenario booster = test::preset("booster-landing");
        const std::vector<StageSpec>& stages = booster.rocket.stages;
        const double radius = 0.5 * stages[0].diameter_m;
        const double full = tipOverTilt_deg(
            radius, massProperties(stages, 0, stages[0].propellant_kg).centreOfMass_m);
        QVERIFY2(std::abs(full - 6.84) < 0.01, qPrintable(QString::number(full)));
        const double nearlyDry =
            tipOverTilt_deg(radius, massProperties(stages, 0, 500.0).centreOfMass_m);
        QVERIFY2(std::abs(nearlyDry - 7.88) < 0.01, qPrintable(QString::number(nearlyDry)));
        QCOMPARE(standingLimits(booster.touchdown, full).maxTilt_deg, full);
        // A squat rocket tips later than the scenario's limit: the scenario's stands.
        QCOMPARE(standingLimits(booster.touchdown, tipOverTilt_deg(5.0, 2.0)).maxTilt_deg, 10.0);
        Landing tilted;
        tilted.tilt_deg = 7.0;
        QVERIFY(classifyTouchdown(tilted, booster.touchdown) == TouchdownVerdict::Landed);
        QVERIFY(classifyTouchdown(tilted, standingLimits(booster.touchdown, full)) ==
                TouchdownVerdict::TippedOver);
    }

    // Attitude that obeys torques in contact mode: near the ground the contact moves the rocket
    // and the torques still turn it. A rocket falling upright lands and then stands still; the
    // reaction control, twisting it all the way down, tips it past 10° and it crashes.
    void aDynamicRocketLandsAndTurnsNearTheGround() {
        const std::string dynamic = R"(, "attitude": "dynamic")";
        Simulation sim(boosterFrom(0.3, -3, 0.0, dynamic), test::haltProgram());
        runUntil(sim, EventKind::Landed, 10.0);
        QVERIFY(findEvent(sim, EventKind::Landed));
        QVERIFY(sim.rocket().onPad);
        QVERIFY(sim.ground()->lastLanding->tilt_deg < 1e-6);
        sim.run(250);
        QCOMPARE(sim.readout().speed_mps, 0.0);

        // 1 MN·m about body X from half a metre up (the contact step's domain), falling at
        // 1 m/s: some 15°/s² on the booster, 17° by the touchdown.
        Simulation twisted(
            boosterFrom(0.5, -1, 0.0,
                        R"(, "attitude": "dynamic", "rocket": {"rcs_torque_nm": 1.0e6})"),
            assembleOrDie("set r1, CMD_GYRO_X\nfset f1, 1.0e6\ncmd r1, f1\nhalt\n"));
        twisted.run(25);
        const double early = tiltOf(twisted);
        QVERIFY2(early > 1.0, qPrintable(QString::number(early)));
        runUntil(twisted, EventKind::Impact, 20.0);
        const Event* impact = findEvent(twisted, EventKind::Impact);
        QVERIFY(impact);
        QVERIFY(!findEvent(twisted, EventKind::Landed));
        QVERIFY2(QString::fromStdString(impact->text).contains("tipped over"),
                 impact->text.c_str());
    }

    void theLimitsAreTheScenarios() {
        // A 3.8 m/s touchdown crashes under a 3 m/s limit.
        Simulation sim(boosterFrom(0.3, -3, 0.0, R"(, "touchdown": {"max_vertical_speed_mps": 3})"),
                       test::haltProgram());
        runUntil(sim, EventKind::Impact, 10.0);
        QVERIFY(sim.impact().has_value());
        QVERIFY(QString::fromStdString(findEvent(sim, EventKind::Impact)->text)
                    .contains("over the 3.00 m/s limit"));
    }

    void anAttachedStackMeetsTheBackstop() {
        // Two stages attached have no collision shape: the altitude test ends the flight, 5 m
        // under the surface in contact mode, the impact placed inside the step as usual.
        Simulation sim(parseScenario(R"({"preset": "earth-2stage", "ground": "contact",
                                         "air_start": {"altitude_m": 100,
                                                       "vertical_speed_mps": -50}})",
                                     "t.json", test::presetDir()),
                       test::haltProgram());
        runUntil(sim, EventKind::Impact, 10.0);
        QVERIFY(sim.impact().has_value());
        QVERIFY(!findEvent(sim, EventKind::Landed));
        const double depth = sim.model().altitude(sim.rocket().position_m);
        QVERIFY2(depth <= -kGroundBackstop_m && depth > -kGroundBackstop_m - 0.3,
                 qPrintable(QString::number(depth)));
        QVERIFY(QString::fromStdString(findEvent(sim, EventKind::Impact)->text)
                    .startsWith("impact at 0.06"));
        // 105 m from 50 m/s down: t = (-50 + sqrt(2500 + 2 g 105)) / g, about 1.71 s.
        const double g = 9.80;
        const double expected = (-50.0 + std::sqrt(2500.0 + 2.0 * g * 105.0)) / g;
        QVERIFY2(std::abs(sim.impact()->time_s - expected) < 0.01,
                 qPrintable(QString::number(sim.impact()->time_s)));
    }

    void itLiftsOffAgainAfterLanding() {
        // 0.1 MN against a weight of 3.5 t × 9.8 m/s² = 0.034 MN.
        Simulation sim(boosterFrom(0.3, -3), assembleOrDie(liftOffAfterLanding("0.1")));
        runUntil(sim, EventKind::LiftOff, 10.0);
        QVERIFY(findEvent(sim, EventKind::Landed));
        const Event* liftOff = findEvent(sim, EventKind::LiftOff);
        QVERIFY(liftOff);
        QVERIFY(liftOff->time_s > findEvent(sim, EventKind::Landed)->time_s);
        QVERIFY(!sim.ground()->resting);
        sim.run(500);
        QVERIFY(!sim.finished());
        QVERIFY(sim.readout().altitude_m > 10.0);
        QVERIFY(sim.readout().verticalSpeed_mps > 0.0);
        // A thrust under the weight leaves it where it is.
        Simulation held(boosterFrom(0.3, -3), assembleOrDie(liftOffAfterLanding("0.03")));
        runUntil(held, EventKind::Landed, 10.0);
        held.run(500);
        QVERIFY(!findEvent(held, EventKind::LiftOff));
        QVERIFY(held.ground()->resting);
        QCOMPARE(held.readout().speed_mps, 0.0);
    }

    void onThePadItStandsOnTheGroundAndLiftsOff() {
        const Scenario pad = parseScenario(R"({"preset": "booster-landing", "air_start": null})",
                                           "test.json", test::presetDir());
        Simulation sim(pad, assembleOrDie("set r1, CMD_THRUST\nfset f1, 0.1\ncmd r1, f1\nhalt\n"));
        sim.run(250);
        QVERIFY(findEvent(sim, EventKind::LiftOff));
        QVERIFY(!findEvent(sim, EventKind::Landed));
        QVERIFY(!sim.finished());
        QVERIFY(sim.readout().altitude_m > 1.0);
        QVERIFY(!sim.ground()->resting);
    }

    void itIsTheSameFlightInChunksAndAcrossForkAndRestore() {
        const Scenario scenario = boosterFrom(40, -20);
        const auto program = assembleOrDie(kGentleDescent);
        Simulation whole(scenario, program);
        whole.run(5000);
        QVERIFY(findEvent(whole, EventKind::Landed));
        const double landedAt = findEvent(whole, EventKind::Landed)->time_s;
        const auto landingTick = static_cast<std::uint64_t>(landedAt / kTickSeconds);
        Simulation chunks(scenario, program);
        for (std::uint64_t done = 0; done < 5000;)
            done += chunks.run(std::min<std::uint64_t>(37, 5000 - done));
        QCOMPARE(chunks.digest(), whole.digest());
        // A fork a little before the touchdown (a fresh Bullet world: nothing of the old one
        // carries over) flies on to the same landing; its history starts empty, so its state
        // is compared rather than the digest, which counts the history.
        Simulation early(scenario, program);
        early.run(landingTick - 20);
        const FlightState before = early.state();
        Simulation fork = early.fork();
        fork.run(5000 - (landingTick - 20));
        QCOMPARE(fork.rocket().position_m, whole.rocket().position_m);
        QCOMPARE(fork.rocket().velocity_mps, whole.rocket().velocity_mps);
        QCOMPARE(fork.ground()->lastLanding->time_s, whole.ground()->lastLanding->time_s);
        QCOMPARE(fork.ground()->landings, whole.ground()->landings);
        QCOMPARE(fork.ground()->lastLanding->verticalSpeed_mps,
                 whole.ground()->lastLanding->verticalSpeed_mps);
        QCOMPARE(fork.state().loop.rocket.propellant_kg, whole.state().loop.rocket.propellant_kg);
        // And a state restored into a fresh flight too.
        Simulation restored(scenario, program);
        restored.restore(before, &early);
        restored.run(5000 - (landingTick - 20));
        QCOMPARE(restored.digest(), whole.digest());
        QCOMPARE(restored.ground()->lastLanding->time_s, whole.ground()->lastLanding->time_s);
    }

    void theDefaultModeIsUnchanged() {
        // "ground": "altitude" is the default: the same flight, bit for bit.
        const auto program = test::assembleProgramFile("programs/ballistic.asm");
        Simulation plain(preset("earth"), program);
        Simulation named(parseScenario(R"({"ground": "altitude"})", "t.json", test::presetDir()),
                         program);
        FlightOptions options;
        options.tMax_s = 1000.0;
        fly(plain, options);
        fly(named, options);
        QVERIFY(plain.impact().has_value());
        QCOMPARE(named.digest(), plain.digest());
        QVERIFY(!plain.ground());
        // The impact time as it was before contact mode existed (ofs-cli run
        // programs/ballistic.asm --json on the build before it).
        QCOMPARE(plain.impact()->time_s, kBallisticImpact_s);
        QVERIFY(!summaryJson(plain, FlightReport{}).contains("landing"));
    }

    void theSummaryShowsTheLanding() {
        Simulation sim(boosterFrom(0.3, -3), test::haltProgram());
        sim.run(500);
        FlightReport report;
        report.outcome = Outcome::TMax;
        const std::string text = summaryText(sim, report);
        QVERIFY2(text.find("landed, on the ground at the time limit") != std::string::npos,
                 text.c_str());
        QVERIFY2(text.find("  Landed        at ") != std::string::npos, text.c_str());
        QVERIFY(text.find("m/s down, 0.00 m/s across, tilt 0.0°, 30.00°N 30.00°E, on the ground") !=
                std::string::npos);
        const auto json = summaryJson(sim, report);
        QCOMPARE(json["landing"]["landings"].get<int>(), 1);
        QCOMPARE(json["landing"]["resting"].get<bool>(), true);
        QVERIFY(std::abs(json["landing"]["last"]["vertical_mps"].get<double>() - 3.79) < 0.05);
    }

    void theReferenceSolutionPassesTheMission() {
        const auto mission = std::make_shared<const Mission>(
            loadMission("booster-landing", test::presetDir(),
                        std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "missions"));
        const GradeRow passed =
            gradeFile(mission, std::string(OFS_SOURCE_DIR) + "/programs/booster_landing.asm",
                      test::presetDir());
        QVERIFY2(passed.status == "passed", passed.reason.c_str());
        const GradeRow starter = gradeFile(
            mission, std::string(OFS_SOURCE_DIR) + "/resources/missions/booster-landing.asm",
            test::presetDir());
        QCOMPARE(starter.status, std::string("failed"));
    }

    void landedIsAMissionCondition() {
        ConditionError error;
        QVERIFY(Condition::compile("landed && propellant > 0.5", &error, nullptr,
                                   ConditionNames::Mission));
        QVERIFY(!Condition::compile("landed", &error, nullptr, ConditionNames::Debugger));
    }
};

QTEST_GUILESS_MAIN(TestGroundContact)
#include "test_ground_contact.moc"
