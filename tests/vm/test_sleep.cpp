// SPDX-License-Identifier: GPL-3.0-or-later
// `sleep fS` (docs/isa.md, "Sleeping"): the machine waits on its telemetry clock, runs nothing
// meanwhile, faults on a bad time and keeps the wake time in its snapshot.
#include "vm/assembler.h"
#include "vm/disassembler.h"
#include "vm/fault_report.h"
#include "vm/machine.h"
#include "vm/memory_map.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace ofs::vm;

namespace {

constexpr auto kClock = static_cast<std::uint32_t>(TelemetryAddress::TM_TIMESTAMP);

Machine loaded(const char* source) {
    const Program program = assemble(source);
    if (!program.ok()) qFatal("does not assemble: %s", source);
    Machine machine;
    machine.load(program.image);
    return machine;
}

// Sets the clock to `ms`, as the bus does at the start of each tick.
void setClock(Machine& machine, double ms) {
    machine.writeTelemetryDouble(kClock, ms);
}

const char* const kSleep250 = "        fset f0, 250.0\n"
                              "        sleep f0\n"
                              "        set r1, 7\n"
                              "        halt\n";

} // namespace

class TestSleep : public QObject {
    Q_OBJECT
private slots:
    void sleepEndsTheRunAndRecordsTheWakeTime() {
        Machine m = loaded(kSleep250);
        setClock(m, 1000.0);
        const RunResult result = m.run(1000);
        QCOMPARE(result.reason, StopReason::Sleeping);
        QCOMPARE(result.executed, std::uint64_t{2}); // fset and the sleep itself
        QVERIFY(m.sleeping());
        QCOMPARE(m.sleep().wake_ms, 1250.0);
        QCOMPARE(m.registers().r[1], 0u);
    }

    void aSleepingMachineRunsNothingUntilTheClockReadsTheWakeTime() {
        Machine m = loaded(kSleep250);
        setClock(m, 1000.0);
        m.run(1000);
        for (const double clock : {1004.0, 1100.0, 1246.0}) {
            setClock(m, clock);
            QVERIFY(m.asleepNow());
            const RunResult result = m.run(1000);
            QCOMPARE(result.reason, StopReason::Sleeping);
            QCOMPARE(result.executed, std::uint64_t{0});
        }
        QCOMPARE(m.instructionCount(), std::uint64_t{2});
        setClock(m, 1250.0);
        QVERIFY(!m.asleepNow());
        const RunResult result = m.run(1000);
        QCOMPARE(result.reason, StopReason::Halted);
        QVERIFY(!m.sleeping());
        QCOMPARE(m.registers().r[1], 7u);
    }

    void sleepOfZeroGivesUpTheRestOfTheSliceOnly() {
        Machine m = loaded("        sleep f0\n        set r1, 1\n        halt\n");
        setClock(m, 8.0);
        QCOMPARE(m.run(100).reason, StopReason::Sleeping);
        QCOMPARE(m.sleep().wake_ms, 8.0);
        // The next tick's clock (or this one's, read again) is at the wake time: it goes on.
        QCOMPARE(m.run(100).reason, StopReason::Halted);
        QCOMPARE(m.registers().r[1], 1u);
    }

    void aNegativeInfiniteOrNanTimeIsABadSleepFault() {
        for (const double bad :
             {-1.0, -std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
            Machine m = loaded("        sleep f3\n        halt\n");
            Registers regs = m.registers();
            regs.f[3] = bad;
            m.setRegisters(regs);
            const RunResult result = m.run(10);
            QCOMPARE(result.reason, StopReason::Fault);
            QCOMPARE(result.executed, std::uint64_t{0}); // the faulting sleep did not execute
            QCOMPARE(m.fault().kind, FaultKind::BadSleep);
            QCOMPARE(m.fault().value, 3u); // the register
            QCOMPARE(m.fault().pc, 0u);
            QVERIFY(!m.sleeping());
            QVERIFY(QString::fromStdString(m.fault().message()).contains("f3"));
            QCOMPARE(faultKindName(FaultKind::BadSleep), std::string_view("bad-sleep"));
        }
    }

    void theSnapshotKeepsTheWakeTime() {
        Machine m = loaded(kSleep250);
        setClock(m, 40.0);
        m.run(1000);
        const MachineSnapshot asleep = m.snapshot();
        QVERIFY(asleep.sleep.asleep);
        QCOMPARE(asleep.sleep.wake_ms, 290.0);

        Machine other;
        other.restore(asleep);
        QVERIFY(other.sleeping());
        QCOMPARE(other.sleep(), m.sleep());
        setClock(other, 286.0);
        QCOMPARE(other.run(100).reason, StopReason::Sleeping);
        setClock(other, 290.0);
        QCOMPARE(other.run(100).reason, StopReason::Halted);

        // A copy sleeps too; a reset or a load wakes.
        const Machine copy = m;
        QVERIFY(copy.sleeping());
        m.reset();
        QVERIFY(!m.sleeping());
    }

    void wakeEndsTheSleepAtOnce() {
        Machine m = loaded(kSleep250);
        m.run(1000);
        QVERIFY(m.sleeping());
        m.wake();
        QCOMPARE(m.run(100).reason, StopReason::Halted);
    }

    void breakpointsStopTheRunThatWakes() {
        // (A breakpoint right after the sleep is where that run starts, which run() steps over:
        // the engine's tick stops on it first, tests/engine/flight/test_rails.cpp.)
        const Program program = assemble(kSleep250);
        Machine m;
        m.load(program.image);
        const std::uint32_t haltAddress = 10 + 2 + 6; // after fset, sleep and set
        m.setBreakpoint(haltAddress);
        m.run(1000);
        setClock(m, 100.0);
        QCOMPARE(m.run(1000).reason, StopReason::Sleeping);
        setClock(m, 250.0);
        const RunResult result = m.run(1000);
        QCOMPARE(result.reason, StopReason::Breakpoint);
        QCOMPARE(m.registers().pc, haltAddress);
        QCOMPARE(m.registers().r[1], 7u);
    }

    void sleepAssemblesDisassemblesAndTakesAFloatRegister() {
        const Program program = assemble("sleep f5\n");
        QVERIFY(program.ok());
        QCOMPARE(program.image.size(), std::size_t{2});
        QCOMPARE(program.image[0], std::uint8_t{0x2E});
        QCOMPARE(program.image[1], std::uint8_t{5});
        QVERIFY(QString::fromStdString(disassemble(program.image)).contains("sleep f5"));
        const Program wrong = assemble("sleep r5\n");
        QVERIFY(!wrong.ok());
    }
};

QTEST_GUILESS_MAIN(TestSleep)
#include "test_sleep.moc"
