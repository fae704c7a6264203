// SPDX-License-Identifier: GPL-3.0-or-later
// Flight PL/0's sleep(ms), and `wait until time >= E`, which sleeps until E is near: the
// program waits simulated time without running (docs/pl0.md, "Waiting").
#include "pl0/compiler.h"
#include "vm/include_files.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <QtTest>

#include <string>

using namespace ofs;

namespace {

constexpr auto kClock = static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP);

vm::AssembleOptions options() {
    vm::AssembleOptions o;
    o.fileName = "test.pl0";
    o.resolver = vm::diskIncludes({vm::shippedLibraryDir()});
    return o;
}

std::string errorsOf(const pl0::Pl0Program& built) {
    std::string out;
    for (const auto& d : built.program.diagnostics)
        out += vm::formatDiagnostic("test.pl0", d) + "\n";
    return out;
}

// Ticks of 4 ms: the clock written, then a slice of 400 instructions, until the halt.
struct Ticking {
    vm::Machine machine;
    int ticks = 0;
    std::uint64_t executed = 0;
    int sleepingTicks = 0; // slices in which the program ran nothing, asleep
    explicit Ticking(const pl0::Pl0Program& built, int maxTicks = 100000) {
        machine.load(built.program.image);
        for (; ticks < maxTicks && machine.state() == vm::MachineState::Ready; ++ticks) {
            machine.writeTelemetryDouble(kClock, ticks * 4.0);
            const vm::RunResult r = machine.run(400);
            executed += r.executed;
            if (r.reason == vm::StopReason::Sleeping && r.executed == 0) ++sleepingTicks;
        }
    }
};

} // namespace

class TestPl0Sleep : public QObject {
    Q_OBJECT
private slots:
    void sleepCompilesToTheSleepInstructionAndWaitsItsMilliseconds() {
        const pl0::Pl0Program built =
            pl0::build("var t: real;\nbegin sleep(1000); t := time end.", options());
        QVERIFY2(built.ok(), errorsOf(built).c_str());
        QVERIFY(built.compiled.assembly.find("sleep f") != std::string::npos);
        const Ticking run(built);
        QCOMPARE(run.machine.state(), vm::MachineState::Halted);
        // Asleep from tick 0's clock for 1,000 ms: it wakes in tick 250.
        QCOMPARE(run.ticks, 251);
        QVERIFY(run.sleepingTicks >= 249);
        QVERIFY(run.executed < 200);
    }

    void sleepTakesAnIntegerOrARealAndANegativeTimeSleepsNone() {
        const pl0::Pl0Program built =
            pl0::build("var n: integer; x: real;\nbegin n := 8; sleep(n); x := -5.0; sleep(x); "
                       "sleep(2 * n + 0.5) end.",
                       options());
        QVERIFY2(built.ok(), errorsOf(built).c_str());
        const Ticking run(built);
        QCOMPARE(run.machine.state(), vm::MachineState::Halted); // no bad-sleep fault
        // 8 ms (ticks 0 → 2), a negative time as none (one tick), 16.5 ms (→ 5 ticks).
        QCOMPARE(run.ticks, 2 + 1 + 5 + 1);
    }

    void sleepIsAProcedureWithOneArgument() {
        const pl0::Pl0Program noValue =
            pl0::build("var x: real;\nbegin x := sleep(3) end.", options());
        QVERIFY(!noValue.ok());
        QVERIFY(errorsOf(noValue).find("'sleep' is a procedure") != std::string::npos);
        const pl0::Pl0Program twoArgs = pl0::build("begin sleep(3, 4) end.", options());
        QVERIFY(!twoArgs.ok());
    }

    void waitUntilATimeSleepsAndHoldsAtTheSameTickAsPolling() {
        const char* source = "var n;\nbegin wait until time >= 1.0; n := 1 end.";
        const pl0::Pl0Program sleeping = pl0::build(source, options());
        const pl0::Pl0Program polling =
            pl0::build(source, options(), pl0::CompileOptions{/*waitSleeps=*/false});
        QVERIFY(sleeping.ok() && polling.ok());
        QVERIFY(sleeping.compiled.assembly.find("sleep f") != std::string::npos);
        QVERIFY(polling.compiled.assembly.find("sleep f") == std::string::npos);
        const Ticking a(sleeping);
        const Ticking b(polling);
        QCOMPARE(a.ticks, 251); // the check at T+1.000 (tick 250) holds, as it always did
        QCOMPARE(b.ticks, 251);
        QVERIFY(a.sleepingTicks >= 248);
        QVERIFY(a.executed * 10 < b.executed); // the polling loop spends each tick's budget
    }

    void waitUntilAStrictTimeOrAVariableTimeToo() {
        const pl0::Pl0Program built = pl0::build(
            "var n; t0: real;\nbegin t0 := 0.5; wait until time > t0 + 0.25; n := 1 end.",
            options());
        QVERIFY2(built.ok(), errorsOf(built).c_str());
        QVERIFY(built.compiled.assembly.find("sleep f") != std::string::npos);
        const Ticking run(built);
        QCOMPARE(run.ticks, 189); // time > 0.75 first at tick 188 (0.752 s)
    }

    void waitUntilOnTelemetryKeepsThePollingLoop() {
        // The altitude can change while the program sleeps: that wait polls every tick, with
        // the code it always had.
        const char* source = "begin wait until altitude >= 100 end.";
        const pl0::Pl0Program now = pl0::build(source, options());
        const pl0::Pl0Program before =
            pl0::build(source, options(), pl0::CompileOptions{/*waitSleeps=*/false});
        QVERIFY(now.ok());
        QCOMPARE(now.compiled.assembly, before.compiled.assembly);
        QVERIFY(now.compiled.assembly.find("sleep f") == std::string::npos);
        const pl0::Pl0Program mixed =
            pl0::build("begin wait until time >= altitude end.", options());
        QVERIFY(mixed.compiled.assembly.find("sleep f") == std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestPl0Sleep)
#include "test_pl0_sleep.moc"
