// SPDX-License-Identifier: GPL-3.0-or-later
// Time on rails (docs/design.md, "Time on rails"): a sleeping program's coast in long steps,
// as accurate as 4 ms ticking, the same at any warp, cut at the wake and the end, and never
// where the engine burns, a command waits or the air drags.
#include "engine/flight/timeline.h"
#include "engine/io/recording.h"
#include "engine_test_support.h"

#include <QTest>

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

using namespace ofs;
using ofs::test::assembleOrDie;
using ofs::test::preset;

namespace {

// A 400 km circular orbit with no air (so that it is outside every atmosphere).
Scenario vacuumLeo() {
    Scenario s = preset("leo-400");
    s.atmosphere = AtmosphereModel::None;
    return s;
}

std::string sleepProgram(double ms) {
    return "        fset f0, " + std::to_string(ms) +
           "\n"
           "        sleep f0\n"
           "        set r1, 1\n"
           "        halt\n";
}

// Sleeps `times` times for `ms` each, reading the altitude in between.
std::string napsProgram(int times, double ms) {
    return "        set r2, " + std::to_string(times) +
           "\n"
           "        set r3, 1\n"
           "        set r4, TM_ALTITUDE\n"
           "        fset f0, " +
           std::to_string(ms) +
           "\n"
           "again:  sleep f0\n"
           "        fld f1, r4\n"
           "        sub r2, r3\n"
           "        vxor r5, r5\n"
           "        cmp r2, r5\n"
           "        jnz again\n"
           "        halt\n";
}

constexpr double kOrbitPeriod_s = 5545.0; // 400 km circular, roughly

} // namespace

class TestRails : public QObject {
    Q_OBJECT
private slots:
    void aSleepingCoastTakesLongStepsThatEndAtTheWakeTick() {
        const double ms = 100000.0; // 100 s
        Simulation sim(vacuumLeo(), assembleOrDie(sleepProgram(ms)));
        sim.tick(); // fset and sleep run: the program sleeps from tick 0's clock
        QVERIFY(sim.machine().sleeping());
        const std::uint64_t wake = Simulation::wakeTickOf(ms);
        QCOMPARE(wake, std::uint64_t{25000});
        std::uint64_t steps = 0;
        while (sim.tickCount() < wake) {
            QVERIFY(sim.onRails());
            sim.tick();
            QVERIFY(sim.lastRailTicks() >= 1);
            QVERIFY(sim.tickCount() <= wake);
            ++steps;
        }
        QCOMPARE(sim.tickCount(), wake); // exactly there, never past it
        QVERIFY(steps < 200);            // far fewer than 25,000 ticks
        QVERIFY(!sim.onRails());         // it wakes in this tick
        sim.tick();
        QVERIFY(!sim.machine().sleeping());
        QCOMPARE(sim.machine().registers().r[1], 1u);
        QCOMPARE(sim.lastRailTicks(), std::uint64_t{0});
    }

    void tenOrbitsOnRailsAgreeWithTickingWithinAMetre() {
        const double ms = 10.0 * kOrbitPeriod_s * 1000.0;
        Simulation rails(vacuumLeo(), assembleOrDie(sleepProgram(ms)));
        const std::uint64_t wake = Simulation::wakeTickOf(ms);
        rails.run(wake);
        QCOMPARE(rails.tickCount(), wake);
        // The same coast tick by tick: a program that never sleeps.
        Simulation ticking(vacuumLeo(), assembleOrDie("halt\n"));
        ticking.run(wake);
        const double dr = glm::length(rails.rocket().position_m - ticking.rocket().position_m);
        const double dv = glm::length(rails.rocket().velocity_mps - ticking.rocket().velocity_mps);
        qInfo("10 orbits: position differs by %.6f m, velocity by %.3g m/s", dr, dv);
        QVERIFY2(dr < 1.0, qPrintable(QString::number(dr)));
        QVERIFY(dv < 1e-3);
    }

    void theFlightIsTheSameInChunksOfOneTickAThousandOrAllAtOnce() {
        const auto program = assembleOrDie(napsProgram(6, 700000.0));
        const std::uint64_t end = 6 * 700 * kTicksPerSecond + 50;
        Simulation whole(vacuumLeo(), program);
        whole.run(end);
        Simulation ones(vacuumLeo(), program);
        while (ones.tickCount() < whole.tickCount())
            ones.run(1);
        Simulation thousands(vacuumLeo(), program);
        while (thousands.tickCount() < whole.tickCount())
            thousands.run(std::min<std::uint64_t>(1000, whole.tickCount() - thousands.tickCount()));
        QCOMPARE(ones.tickCount(), whole.tickCount());
        QCOMPARE(thousands.tickCount(), whole.tickCount());
        QCOMPARE(ones.digest(), whole.digest());
        QCOMPARE(thousands.digest(), whole.digest());
        const auto& a = whole.history().samples();
        const auto& b = ones.history().samples();
        QCOMPARE(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            QCOMPARE(a[i].time_s, b[i].time_s);
            QCOMPARE(a[i].altitude_m, b[i].altitude_m);
        }
        QVERIFY(a.size() < end / History::kTicksPerSample); // fewer than ticking's 10 Hz
        QCOMPARE(whole.machine().state(), vm::MachineState::Halted);
    }

    void noRailStepCrossesTheEndTick() {
        Simulation sim(vacuumLeo(), assembleOrDie(sleepProgram(3.0e6)));
        sim.setEndTick(12345);
        while (sim.tickCount() < 12345)
            sim.tick();
        QCOMPARE(sim.tickCount(), std::uint64_t{12345});
        QVERIFY(sim.onRails()); // past the end, the wake alone limits the steps
        sim.tick();
        QVERIFY(sim.lastRailTicks() > 1);
    }

    void noRailsInTheAirWithTheEngineOnOrWithACommandWaiting() {
        // In the standard atmosphere a 400 km orbit is inside the air (it ends at 1,000 km).
        Simulation air(preset("leo-400"), assembleOrDie(sleepProgram(60000.0)));
        air.tick();
        QVERIFY(air.machine().sleeping());
        QVERIFY(!air.onRails());
        air.run(100);
        QCOMPARE(air.tickCount(), std::uint64_t{101});

        // The engine burning while the program sleeps: tick by tick.
        Simulation burning(vacuumLeo(), assembleOrDie("        set r1, CMD_THRUST\n"
                                                      "        fset f1, 0.1\n"
                                                      "        cmd r1, f1\n"
                                                      "        fset f0, 60000.0\n"
                                                      "        sleep f0\n"
                                                      "        halt\n"));
        burning.tick();
        QVERIFY(!burning.onRails());
        burning.tick();
        QVERIFY(burning.rocket().thrust_N > 0.0);
        QVERIFY(!burning.onRails());

        // Commands queued before the sleep are delivered one a tick, and then the rails begin.
        Simulation queued(vacuumLeo(), assembleOrDie("        set r1, CMD_ROT_X\n"
                                                     "        fset f1, 1.0\n"
                                                     "        cmd r1, f1\n"
                                                     "        cmd r1, f1\n"
                                                     "        cmd r1, f1\n"
                                                     "        fset f0, 60000.0\n"
                                                     "        sleep f0\n"
                                                     "        halt\n"));
        queued.tick(); // the first is delivered in this tick
        QCOMPARE(queued.bus().queued(), std::size_t{2});
        QVERIFY(!queued.onRails());
        queued.tick();
        QVERIFY(!queued.onRails());
        queued.tick();
        QCOMPARE(queued.bus().queued(), std::size_t{0});
        QVERIFY(queued.onRails());
        QCOMPARE(queued.bus().loggedTotal(), std::size_t{3});
    }

    void aHostCommandEndsTheRailsUntilItIsDelivered() {
        Simulation sim(vacuumLeo(), assembleOrDie(sleepProgram(600000.0)));
        sim.run(1000);
        QVERIFY(sim.onRails());
        QVERIFY(sim.offerCommand(static_cast<std::uint32_t>(vm::CommandCode::CMD_ROT_X), 5.0));
        QVERIFY(!sim.onRails());
        const std::uint64_t before = sim.tickCount();
        sim.tick();
        QCOMPARE(sim.tickCount(), before + 1);
        QVERIFY(sim.onRails());
    }

    void aBreakpointAfterTheSleepStopsTheFlightAtTheWakeTick() {
        const auto program = assembleOrDie(sleepProgram(50000.0));
        Simulation sim(vacuumLeo(), program);
        const std::uint32_t after = 10 + 2; // fset, sleep
        sim.machine().setBreakpoint(after);
        std::uint64_t ticks = 0;
        TickStatus status = TickStatus::Done;
        while (status == TickStatus::Done && ticks < 20000) {
            status = sim.tick();
            ++ticks;
        }
        QCOMPARE(status, TickStatus::MidTick);
        QCOMPARE(sim.tickCount(), Simulation::wakeTickOf(50000.0));
        QCOMPARE(sim.machine().registers().pc, after);
        QCOMPARE(sim.lastStop().reason, vm::StopReason::Breakpoint);
        QCOMPARE(sim.tick(), TickStatus::Done); // Continue runs on
        QCOMPARE(sim.machine().registers().r[1], 1u);
    }

    void theDigestSeesTheWakeTimeAndAFlightThatNeverSleptKeepsItsOwn() {
        Simulation a(vacuumLeo(), assembleOrDie(sleepProgram(1000.0)));
        Simulation b(vacuumLeo(), assembleOrDie(sleepProgram(1000.0)));
        a.tick();
        b.tick();
        QCOMPARE(a.digest(), b.digest());
        FlightState s = b.state();
        QVERIFY(s.machine.sleep.asleep);
        s.machine.sleep.wake_ms += 4.0;
        b.restore(s, nullptr);
        QVERIFY(a.digest() != b.digest());
        // Restored, a state keeps the wake time.
        Simulation c(vacuumLeo(), assembleOrDie(sleepProgram(1000.0)));
        c.restore(a.state(), nullptr);
        QCOMPARE(c.digest(), a.digest());
        QCOMPARE(c.machine().sleep().wake_ms, 1000.0);
    }

    void timeTravelOverACoastComesBackBitForBit() {
        const auto program = assembleOrDie(napsProgram(3, 2000000.0));
        Timeline timeline(vacuumLeo(), program);
        timeline.run(3 * 2000 * kTicksPerSecond + 10);
        const std::uint64_t end = timeline.present().tickCount();
        const std::uint64_t digest = timeline.present().digest();
        QVERIFY(timeline.keyframeCount() < 2000);
        // Inside a rail step, a jump lands at the step's start; Step Back Tick from a step's
        // end goes to its start.
        QVERIFY(timeline.jumpToTick(end / 3));
        const std::uint64_t landed = timeline.present().tickCount();
        QVERIFY2(
            landed <= end / 3,
            qPrintable(
                QStringLiteral("landed %1, target %2, end %3").arg(landed).arg(end / 3).arg(end)));
        QVERIFY(landed + 3600 * kTicksPerSecond > end / 3); // within a step of an hour at most
        QVERIFY(timeline.present().onRails());
        timeline.tick();
        const std::uint64_t stepEnd = timeline.present().tickCount();
        QVERIFY(stepEnd > end / 3);
        QVERIFY(timeline.stepBackTick());
        QCOMPARE(timeline.present().tickCount(), landed);
        QVERIFY(timeline.jumpToTick(end));
        QCOMPARE(timeline.present().tickCount(), end);
        QCOMPARE(timeline.present().digest(), digest);
    }

    void aRecordingOfACoastReplaysBitForBitInTheCliAndInATimeline() {
        const std::string scenarioText = R"({"preset": "leo-400", "atmosphere": "none"})";
        const RecordedScenario recorded{"inline", scenarioText, 100000, 7200.0};
        const Scenario scenario = recordedScenario(recorded, test::presetDir());
        const std::string text = napsProgram(4, 900000.0);
        const auto program = assembleOrDie(text);
        // The end falls inside a rail step of the uncut flight: the recording cuts it there.
        const std::uint64_t end = 3000 * kTicksPerSecond + 77;
        const Recording recording = recordFlight(
            scenario, recorded, {recordedProgram(0, "naps.asm", text, *program)}, {}, end);
        QCOMPARE(recording.endTick, end);
        QCOMPARE(recording.checkpoints.size(), std::size_t{end / 250 + 1});
        const Recording read = parseRecording(toJson(recording), "naps.ofsflight");
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
        // The IDE's way: into a timeline, with the recording's end as its end tick.
        Timeline::Options options;
        options.endTick = recording.endTick;
        Timeline timeline(scenario, assemblePrograms(read).front(), options);
        QVERIFY(flyRecording(timeline, read, assemblePrograms(read)));
    }
};

QTEST_GUILESS_MAIN(TestRails)
#include "test_rails.moc"
