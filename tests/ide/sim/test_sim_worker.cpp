// SPDX-License-Identifier: GPL-3.0-or-later
// The simulation thread's object on its own: pacing, breakpoints at slice boundaries, runUntil,
// time travel, and the flight's telemetry and samples reaching the snapshots.
#include "ide/editor/file_io.h"
#include "ide/manual_flight.h"
#include "ide/panels/memory/telemetry_block_model.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_controller.h"
#include "ide/sim/sim_worker.h"
#include "vm/assembler.h"
#include "vm/memory_map.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace ofs::ide;

namespace {

std::shared_ptr<const ofs::vm::Program> assembled(const char* source) {
    auto p = std::make_shared<ofs::vm::Program>(ofs::vm::assemble(source));
    return p;
}

struct SnapshotLog {
    std::vector<SimSnapshot> snapshots;
    std::vector<FlightSample> samples;
    const SimSnapshot& last() const { return snapshots.back(); }
    void attach(SimWorker* worker) {
        QObject::connect(worker, &SimWorker::snapshotReady, [this](const SimSnapshot& s) {
            snapshots.push_back(s);
            samples.insert(samples.end(), s.newSamples.begin(), s.newSamples.end());
        });
    }
};

} // namespace

class TestSimWorker : public QObject {
    Q_OBJECT
private slots:
    void freshRunStopsAtABreakpointOnTheFirstInstruction() {
        SimWorker worker([] { return makeComputerOnlyBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("loop: jmp loop\n"), {0u});
        worker.run();
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().pauseReason == PauseReason::Breakpoint);
        QCOMPARE(rec.last().instructions, 0u);
    }

    void breakpointOnASliceBoundaryIsNotSteppedOver() {
        // At 250 Hz the slice is one instruction, so every instruction starts a tick.
        SimWorker worker([] { return makeComputerOnlyBackend(250); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(
            assembled("        set r0, 1\n        set r1, 2\n        set r2, 3\n        halt\n"),
            {12u});
        worker.setWarp(1000);
        worker.run();
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().runState != RunState::Running);
        QCOMPARE(rec.last().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(rec.last().registers.pc, 12u);
        QCOMPARE(rec.last().registers.r[2], 0u);
        // Continue steps over it.
        worker.run();
        QTRY_VERIFY(rec.last().runState == RunState::Finished);
        QCOMPARE(rec.last().registers.r[2], 3u);
    }

    void runUntilPausesAtTheRequestedTime() {
        SimWorker worker([] { return makeComputerOnlyBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("loop: jmp loop\n"), {});
        worker.runUntil(2.0);
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().pauseReason == PauseReason::TimeReached);
        QCOMPARE(rec.last().ticks, 500u);
        QCOMPARE(rec.last().instructions, 500u * 400u);
        QCOMPARE(readMemoryDouble(rec.last().memory, 65432),
                 499 * 4.0); // written at the last tick's start
    }

    void stepInstructionCrossesIntoTheNextTickOnlyWhenTheSliceIsSpent() {
        SimWorker worker([] { return makeComputerOnlyBackend(500); }); // two instructions a tick
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("loop: jmp loop\n"), {});
        worker.stepInstruction();
        QCOMPARE(rec.last().ticks, 0u);
        worker.stepInstruction();
        QCOMPARE(rec.last().ticks, 1u);
        worker.stepInstruction();
        QCOMPARE(rec.last().ticks, 1u);
    }

    void commandsAreLoggedOnePerTick() {
        SimWorker worker([] { return makeComputerOnlyBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("        set r0, 1\n        fset f0, 0.25\n        cmd r0, f0\n      "
                              "  cmd r0, f0\n        halt\n"),
                    {});
        worker.runUntil(1.0);
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().runState != RunState::Running);
        std::vector<LogLine> commands;
        for (const auto& s : rec.snapshots)
            commands.insert(commands.end(), s.newCommands.begin(), s.newCommands.end());
        QCOMPARE(commands.size(), std::size_t(2));
        QVERIFY(commands[1].t_s > commands[0].t_s);
    }

    void manualCommandsReachTheBusOnePerTick() {
        SimWorker worker([] { return makeComputerOnlyBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled(manualIdleSource()), {});
        worker.manualCommand(1, 0.25);
        worker.manualCommand(2, -2.0);
        worker.runUntil(0.1);
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().pauseReason == PauseReason::TimeReached);
        std::vector<LogLine> commands;
        for (const auto& s : rec.snapshots)
            commands.insert(commands.end(), s.newCommands.begin(), s.newCommands.end());
        QCOMPARE(commands.size(), std::size_t(2));
        QVERIFY2(commands[0].text.contains(QLatin1String("CMD_THRUST")),
                 qPrintable(commands[0].text));
        QVERIFY2(commands[0].text.contains(QLatin1String("0.250000")),
                 qPrintable(commands[0].text));
        QVERIFY(commands[1].text.contains(QLatin1String("CMD_ROT_X")));
        QCOMPARE(commands[1].t_s, commands[0].t_s + 0.004);
    }

    void manualCommandsBeyondAFullBusWaitTheirTurn() {
        SimWorker worker([] { return makeComputerOnlyBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled(manualIdleSource()), {});
        for (int i = 0; i < 70; ++i) // the bus holds 64
            worker.manualCommand(2, i);
        worker.runUntil(0.5);
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().pauseReason == PauseReason::TimeReached);
        std::vector<LogLine> commands;
        for (const auto& s : rec.snapshots)
            commands.insert(commands.end(), s.newCommands.begin(), s.newCommands.end());
        QCOMPARE(commands.size(), std::size_t(70));
        QVERIFY2(commands[69].text.contains(QLatin1String("69.000000")),
                 qPrintable(commands[69].text));
    }

    void aWatchpointStopIsReportedAsOneEvenBeforeABreakpoint() {
        SimWorker worker([] { return makeComputerOnlyBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        // The store is watched; the next instruction (halt) has a breakpoint.
        const auto program =
            assembled("        set r0, 256\n        set r1, 7\n        st r0, r1\n        halt\n");
        const std::uint32_t next = *program->addressOfLine(4);
        worker.load(program, {next});
        worker.setWatchpoints({{256, 260}});
        worker.run();
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().runState != RunState::Running);
        QCOMPARE(rec.last().pauseReason, PauseReason::Watchpoint);
        QCOMPARE(rec.last().watchAddress, 256u);
        QCOMPARE(rec.last().registers.pc, next);
        // Continue: the breakpoint under the PC was shown with the watchpoint; the VM runs on.
        worker.run();
        QTRY_VERIFY(rec.last().runState == RunState::Finished);
    }

    void aConditionalBreakpointOnASliceBoundaryRunsOnWhileItsConditionIsFalse() {
        SimWorker worker([] { return makeComputerOnlyBackend(250); }); // one instruction a tick
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("        set r0, 1\n        set r1, 2\n        halt\n"), {6u});
        const auto never = parseBreakpointCondition(QStringLiteral("r0 == 5"));
        QVERIFY(never);
        worker.setBreakpointConditions({{6u, *never}});
        worker.setWarp(1000);
        worker.run();
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().runState == RunState::Finished);
        QCOMPARE(rec.last().registers.r[1], 2u);
    }

    void theVmAloneTravelsBackInTimeLikeAFlight() {
        // The computer-only scenario is engine/'s Simulation in a Timeline, like a flight.
        SimWorker worker([] { return makeComputerOnlyBackend(250); }); // one instruction a tick
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("set r0, 1\nset r1, 2\nset r2, 3\nloop: jmp loop\n"), {});
        for (int i = 0; i < 3; ++i)
            worker.stepInstruction();
        QTRY_COMPARE(rec.last().registers.r[2], 3u);
        QVERIFY(rec.last().canTravel);
        QVERIFY(!rec.last().hasRocket);
        worker.stepBackInstruction();
        QTRY_COMPARE(rec.last().pauseReason, PauseReason::Travelled);
        QCOMPARE(rec.last().instructions, std::uint64_t{2});
        QCOMPARE(rec.last().registers.r[1], 2u);
        QCOMPARE(rec.last().registers.r[2], 0u);
    }

    void aHostileRecordingIsRefusedAndTheWorkerLivesOn() {
        // A value nested 100,000 levels deep inside a recording used to overflow the stack of
        // the simulation thread (echoed whole into the error) and take the IDE with it.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("deep.ofsflight"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(R"({"format":"ofsflight","version":1,"scenario":)");
            f.write(QByteArray(100000, '['));
            f.write(QByteArray(100000, ']'));
            f.write("}");
        }
        SimWorker worker([] { return makeFlightBackend(); });
        QStringList notices;
        QObject::connect(&worker, &SimWorker::notice, [&](const QString& n) { notices << n; });
        worker.loadRecording(path, assembled("halt\n"), {});
        QTRY_VERIFY(!notices.isEmpty());
        QVERIFY2(notices.last().startsWith(QStringLiteral("Could not open the flight")),
                 qPrintable(notices.last()));
        QVERIFY(notices.last().size() < 400); // the value is not echoed whole
        // The worker still flies.
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("halt\n"), {});
        worker.stepTick();
        QTRY_VERIFY(!rec.snapshots.empty() && rec.last().ticks == 1);
    }

    // A recording flown before the telemetry block grew opens with its map: it reproduces, and
    // the snapshots say where its stack starts (65232), for the Registers dock and the call
    // stack. A program loaded after it flies the grown block again.
    void aLegacyRecordingOpensWithItsMemoryMap() {
        SimWorker worker([] { return makeFlightBackend(); });
        QStringList notices;
        QObject::connect(&worker, &SimWorker::notice, [&](const QString& n) { notices << n; });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.loadRecording(QStringLiteral(OFS_SOURCE_DIR "/tests/data/leo2_40s_v2.ofsflight"),
                             assembled("halt\n"), {});
        QTRY_VERIFY_WITH_TIMEOUT(!notices.isEmpty(), 60000);
        QVERIFY2(notices.last().contains(QStringLiteral("reproduces bit for bit")),
                 qPrintable(notices.last()));
        QTRY_VERIFY(!rec.snapshots.empty());
        QCOMPARE(rec.last().telemetryBase, ofs::vm::kLegacyTelemetryBase);
        QCOMPARE(rec.last().registers.sp, ofs::vm::kLegacyTelemetryBase); // at the launch
        worker.load(assembled("halt\n"), {});
        QTRY_COMPARE(rec.last().telemetryBase, ofs::vm::kTelemetryBase);
        QCOMPARE(rec.last().registers.sp, ofs::vm::kTelemetryBase);
    }

    void controllerRunsTheWorkerOnItsOwnThread() {
        SimController sim([] { return makeComputerOnlyBackend(); });
        QSignalSpy spy(&sim, &SimController::snapshot);
        sim.post(&SimWorker::load, assembled("loop: jmp loop\n"), {});
        sim.post(&SimWorker::run);
        QTRY_VERIFY(sim.latest().ticks > 10);
        sim.post(&SimWorker::pause);
        QTRY_COMPARE(sim.latest().runState, RunState::Paused);
    }

    void manualThrustFliesTheRocket() {
        SimWorker worker([] { return makeFlightBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled(manualIdleSource()), {});
        worker.manualCommand(1, 0.4);
        worker.runUntil(3.0);
        QTRY_VERIFY_WITH_TIMEOUT(
            !rec.snapshots.empty() && rec.last().pauseReason == PauseReason::TimeReached, 30000);
        QCOMPARE(readMemoryDouble(rec.last().memory, 65448), 0.4);  // TM_THRUST
        QVERIFY(readMemoryDouble(rec.last().memory, 65440) > 0.01); // lifted off
    }

    void theFlightsTelemetryReadsThePadBeforeLaunch() {
        SimWorker worker([] { return makeFlightBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(assembled("loop: jmp loop\n"), {});
        QCOMPARE(rec.last().ticks, 0u);
        TelemetryBlockModel block;
        block.setMemory(rec.last().memory);
        QVERIFY(block.value(block.rowOf(QStringLiteral("TM_MASS"))) > 5.0);
        QVERIFY(block.value(block.rowOf(QStringLiteral("TM_PROPELLANT"))) > 1.0);
    }

    void flightPublishesTelemetryAndRecorderSamples() {
        QString source;
        QVERIFY(readTextFile(QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.asm"), &source));
        auto program = std::make_shared<ofs::vm::Program>(ofs::vm::assemble(source.toStdString()));
        QVERIFY(program->ok());
        SimWorker worker([] { return makeFlightBackend(); });
        SnapshotLog rec;
        rec.attach(&worker);
        worker.load(program, {});
        worker.runUntil(5.0);
        QTRY_VERIFY_WITH_TIMEOUT(
            !rec.snapshots.empty() && rec.last().pauseReason == PauseReason::TimeReached, 30000);
        const SimSnapshot& s = rec.last();
        QVERIFY(s.hasRocket);
        // The memory dock's table shows what the engine wrote into the telemetry block.
        TelemetryBlockModel block;
        block.setMemory(s.memory);
        const double mass = block.value(block.rowOf(QStringLiteral("TM_MASS")));
        QVERIFY2(mass > 5 && mass < 10.001, qPrintable(QString::number(mass)));
        QVERIFY(block.value(block.rowOf(QStringLiteral("TM_ALTITUDE"))) >
                0);                        // lit at 1 s, climbing
        QVERIFY(rec.samples.size() >= 45); // 10 Hz
        QVERIFY(rec.samples.back().thrust_mn > 0.29);
    }
};

QTEST_MAIN(TestSimWorker)
#include "test_sim_worker.moc"
