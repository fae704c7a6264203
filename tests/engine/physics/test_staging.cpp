// SPDX-License-Identifier: GPL-3.0-or-later
// Staged rockets: CMD_STAGE releases the lowest stage, which flies on as a body of its own
// (gravity and drag) until it lands; the stack flies on with the next stage's engine.
#include "engine/flight/simulation.h"
#include "engine/io/headless_report.h"
#include "engine/io/recording.h"
#include "engine/io/scenario_file.h"
#include "engine_test_support.h"
#include "vm/memory_map.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

namespace {

// Two small stages on the earth preset: 3 t + 20 t under 2 t + 5 t.
Scenario twoStages() {
    return parseScenario(R"({"rocket": {"name": "test-2", "stages": [
        {"dry_mass_t": 3, "propellant_t": 20, "max_thrust_mn": 0.6, "isp_vacuum_s": 300,
         "isp_sea_level_s": 270, "length_m": 15, "diameter_m": 2},
        {"dry_mass_t": 2, "propellant_t": 5, "max_thrust_mn": 0.1, "isp_vacuum_s": 440,
         "length_m": 6, "diameter_m": 1.5}]}})",
                         "test.json", test::presetDir());
}

// Full thrust at once, CMD_STAGE at 20 s, then the next engine at 0.05 MN; loops for ever.
constexpr const char* kStageAt20s = R"(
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
        set r1, CMD_THRUST
        fset f1, 0.05
        cmd r1, f1
spin:   jmp spin
)";

const Event* findEvent(const Simulation& sim, EventKind kind) {
    for (const Event& e : sim.history().events())
        if (e.kind == kind) return &e;
    return nullptr;
}

double telemetry(const Simulation& sim, vm::TelemetryAddress address) {
    return sim.machine().readDouble(static_cast<std::uint32_t>(address));
}

} // namespace

class TestStaging : public QObject {
    Q_OBJECT
private slots:
    void theStackFliesOnTheLowestStagesEngine() {
        Simulation sim(twoStages(), assembleOrDie(kStageAt20s));
        QVERIFY(sim.stack() != nullptr);
        QCOMPARE(sim.stack()->active, 0u);
        QCOMPARE(sim.mass_kg(), 30000.0);
        QCOMPARE(sim.activeRocket().maxThrust_N, 0.6e6);
        QCOMPARE(telemetry(sim, vm::TelemetryAddress::TM_STAGE), 1.0);
        QCOMPARE(sim.readout().stage, std::int64_t{1});
    }

    void theJoinedStagesFlyAsTheOneBodyTheyMake() {
        // Before the separation the stages are Bullet bodies held by fixed joints; they must
        // fly as the same stack flown as one body would.
        Scenario single = twoStages();
        single.rocket = single.rocket.asOneStage(); // the stack's own fields: one body
        Simulation joined(twoStages(), assembleOrDie(kStageAt20s));
        Simulation one(single, assembleOrDie(kStageAt20s));
        joined.run(19 * kTicksPerSecond);
        one.run(19 * kTicksPerSecond);
        QVERIFY(joined.readout().altitude_m > 1000.0);
        const double apart = glm::length(joined.rocket().position_m - one.rocket().position_m);
        const double faster = glm::length(joined.rocket().velocity_mps - one.rocket().velocity_mps);
        qInfo("after 19 s: %.3g m and %.3g m/s from the one-body flight", apart, faster);
        QVERIFY2(apart < 1e-3, std::to_string(apart).c_str());
        QVERIFY2(faster < 1e-6, std::to_string(faster).c_str());
        QCOMPARE(joined.rocket().propellant_kg, one.rocket().propellant_kg);
    }

    void cmdStageReleasesTheLowestStage() {
        Simulation sim(twoStages(), assembleOrDie(kStageAt20s));
        sim.run(20 * kTicksPerSecond + 10);
        QVERIFY(!sim.finished());
        QCOMPARE(sim.stack()->active, 1u);
        QCOMPARE(sim.stack()->spent.size(), std::size_t{1});
        const SpentStage& spent = sim.stack()->spent[0];
        QCOMPARE(spent.number, 1u);
        QVERIFY(spent.mass_kg > 3000.0 && spent.mass_kg < 23000.0); // dry and what was left
        // The stack is stage 2 alone, full, on its own engine (lit by the program's command).
        QCOMPARE(sim.activeRocket().maxThrust_N, 0.1e6);
        QCOMPARE(sim.activeRocket().ispVacuum_s, 440.0);
        QVERIFY(sim.rocket().propellant_kg < 5000.0 && sim.rocket().propellant_kg > 4900.0);
        QVERIFY(std::abs(sim.mass_kg() - (2000.0 + sim.rocket().propellant_kg)) < 1e-9);
        QCOMPARE(sim.rocket().thrust_N, 0.05e6);
        QCOMPARE(telemetry(sim, vm::TelemetryAddress::TM_STAGE), 2.0);
        const Event* separation = findEvent(sim, EventKind::StageSeparation);
        QVERIFY(separation != nullptr);
        QVERIFY2(QString::fromStdString(separation->text).startsWith("stage 1 separation at "),
                 separation->text.c_str());
        QVERIFY(std::abs(separation->time_s - 20.0) < 0.1);
        bool logged = false;
        for (const CommandLogEntry& entry : sim.bus().log())
            logged |= entry.text.find("stage separation: stage 1 released, stage 2 active") !=
                      std::string::npos;
        QVERIFY(logged);
    }

    void theSpentStageFallsOnItsOwnAndLands() {
        Simulation sim(twoStages(), assembleOrDie(kStageAt20s));
        while (!sim.finished() && !findEvent(sim, EventKind::StageImpact) && sim.time_s() < 1000.0)
            sim.run(kTicksPerSecond);
        const Event* impact = findEvent(sim, EventKind::StageImpact);
        QVERIFY(impact != nullptr);
        QVERIFY2(QString::fromStdString(impact->text).startsWith("stage 1 impact at "),
                 impact->text.c_str());
        const SpentStage& spent = sim.stack()->spent[0];
        QVERIFY(spent.impact.has_value());
        QCOMPARE(spent.impact->time_s, impact->time_s);
        QVERIFY(spent.impact->time_s > 20.0);
        // The stack, pushed on by its own engine, is still up there.
        QVERIFY(!sim.finished());
        QVERIFY(sim.readout().altitude_m > 1000.0);
        // Once landed it stays where it fell.
        const glm::dvec3 landed = spent.position_m;
        sim.run(kTicksPerSecond);
        QVERIFY(sim.stack()->spent[0].position_m == landed);
    }

    void theStagesPartAtTheSpringsSpeed() {
        Simulation sim(twoStages(), assembleOrDie(kStageAt20s));
        while (sim.stack()->spent.empty())
            sim.tick();
        // In the separation's tick both coast (the next engine is lit a tick later): they part
        // at 1 m/s along the axis, less what their different drag did in 4 ms.
        const SpentStage& spent = sim.stack()->spent[0];
        const double apart =
            glm::dot(sim.rocket().velocity_mps - spent.velocity_mps, sim.rocket().thrustAxis());
        QVERIFY2(std::abs(apart - 1.0) < 0.05, std::to_string(apart).c_str());
        // Heavier part, smaller share: the momentum of the two is the stack's.
        const double stackMass = sim.mass_kg();
        QVERIFY(spent.mass_kg > stackMass);
    }

    void aOneStageRocketRefusesCmdStage() {
        Simulation sim(preset("earth"), assembleOrDie(kStageAt20s));
        QVERIFY(sim.stack() == nullptr);
        sim.run(20 * kTicksPerSecond + 10);
        QCOMPARE(telemetry(sim, vm::TelemetryAddress::TM_STAGE), 0.0);
        QVERIFY(findEvent(sim, EventKind::StageSeparation) == nullptr);
        bool refused = false;
        for (const CommandLogEntry& entry : sim.bus().log())
            refused |= entry.text.find("stage separation (rejected: a rocket of one stage)") !=
                       std::string::npos;
        QVERIFY(refused);
        // The thrust command after it still lands.
        QCOMPARE(sim.rocket().thrust_N, 0.05e6);
    }

    void theTopStageCannotBeReleased() {
        Scenario s = twoStages();
        Simulation sim(s, assembleOrDie(R"(
        set r1, CMD_THRUST
        fset f1, 1000.0
        cmd r1, f1
        set r1, CMD_STAGE
        cmd r1, f1
        cmd r1, f1
        cmd r1, f1
spin:   jmp spin
)"));
        sim.run(10);
        // The first came on the pad (refused), the second released stage 1, the third found
        // only the top stage.
        QCOMPARE(sim.stack()->spent.size(), std::size_t{1});
        std::string log;
        for (const CommandLogEntry& entry : sim.bus().log())
            log += entry.text + "\n";
        QVERIFY2(log.find("stage separation (rejected: on the pad)") != std::string::npos ||
                     log.find("stage 1 released") != std::string::npos,
                 log.c_str());
        QVERIFY2(log.find("(rejected: the top stage is the last)") != std::string::npos,
                 log.c_str());
    }

    void theSummaryListsEveryStagesFate() {
        Simulation sim(twoStages(), assembleOrDie(kStageAt20s));
        while (!findEvent(sim, EventKind::StageImpact) && sim.time_s() < 1000.0)
            sim.run(kTicksPerSecond);
        const FlightReport report{"stage.asm", "test", Outcome::TMax};
        const nlohmann::json s = summaryJson(sim, report);
        QCOMPARE(s["stages"].size(), std::size_t{2});
        QCOMPARE(s["stages"][0]["stage"].get<int>(), 1);
        QCOMPARE(QString::fromStdString(s["stages"][0]["fate"].get<std::string>()),
                 QString("impact"));
        QCOMPARE(s["stages"][0]["impact"]["t_s"].get<double>(),
                 sim.stack()->spent[0].impact->time_s);
        QCOMPARE(QString::fromStdString(s["stages"][1]["fate"].get<std::string>()),
                 QString("active"));
        const QString text = QString::fromStdString(summaryText(sim, report));
        QVERIFY2(text.contains("  Stage 1       impact at "), qPrintable(text));
        QVERIFY2(text.contains("  Stack         stage 2 of 2 active"), qPrintable(text));
        QVERIFY(text.contains("stage-impact"));
        // A one-stage flight's JSON has no "stages" (it stays as it was).
        Simulation single(preset("earth"), assembleOrDie("halt\n"));
        single.run(10);
        QVERIFY(!summaryJson(single, report).contains("stages"));
    }

    void aStagedFlightReplaysFromItsRecording() {
        // leo2.asm on earth-2stage through the separation and the first stage's fall: the
        // recording's checkpoints hold the spent stage, and the replay reproduces them.
        RecordedScenario recorded;
        recorded.source = "earth-2stage";
        const auto program = test::assembleProgramFile("programs/leo2.asm");
        const Recording recording = recordFlight(
            preset("earth-2stage"), recorded,
            {recordedProgram(0, "leo2.asm", test::readSourceFile("programs/leo2.asm"), *program)},
            {}, 420 * kTicksPerSecond);
        const Recording read = parseRecording(toJson(recording), "t.ofsflight");
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
    }

    void aStagedFlightIsDeterministicAndRestores() {
        Simulation a(twoStages(), assembleOrDie(kStageAt20s));
        Simulation b(twoStages(), assembleOrDie(kStageAt20s));
        a.run(30 * kTicksPerSecond);
        b.run(10 * kTicksPerSecond);
        const FlightState early = b.state();
        b.run(20 * kTicksPerSecond);
        QCOMPARE(a.digest(), b.digest());
        // Back to before the separation and on again: the same flight, stage switch included.
        const FlightState late = b.state();
        b.restore(early, &a);
        QCOMPARE(b.stack()->active, 0u);
        QCOMPARE(b.activeRocket().maxThrust_N, 0.6e6);
        b.run(20 * kTicksPerSecond);
        QCOMPARE(b.digest(), a.digest());
        // The spent stage is flight state: the digest sees it.
        FlightState moved = late;
        moved.loop.stack->spent[0].position_m.x += 1.0;
        Simulation c(twoStages(), assembleOrDie(kStageAt20s));
        c.restore(moved, &a);
        QVERIFY(c.digest() != a.digest());
        c.restore(late, &a);
        QCOMPARE(c.digest(), a.digest());
    }
};

QTEST_GUILESS_MAIN(TestStaging)
#include "test_staging.moc"
