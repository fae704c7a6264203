// SPDX-License-Identifier: GPL-3.0-or-later
// The flight's console: lines with the time of the tick that finished them, flight state that
// time travel rewinds, the bound on what is kept, and digests that stay what they were for a
// flight that prints nothing.
#include "engine/flight/console.h"
#include "engine/flight/timeline.h"
#include "engine_test_support.h"
#include "vm/console.h"

#include <QTest>

#include <string>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

namespace {

// Prints "tick N" once every 100 ms of flight (25 ticks), the number counting up from 1, and
// an unfinished "tail" after the third.
constexpr const char* kTicker = R"(
        set r0, TM_TIMESTAMP
        fset f1, 100.0
        fset f2, 100.0
        set r3, 1
        set r4, 1
wait:   fld f0, r0
        fcmp f0, f1
        jc wait
        fadd f1, f2
        set r5, word
        out r5
        outi r3
        set r5, newline
        out r5
        add r3, r4
        jmp wait
word:   db "tick "
newline: db "\n"
)";

// The ticker's line `n` (from 1), finished in the tick at 100 ms * n.
QString tickerLine(int n) {
    return QStringLiteral("tick %1").arg(n);
}

} // namespace

class TestConsole : public QObject {
    Q_OBJECT
private slots:
    void linesCarryTheTimeOfTheTickThatFinishedThem() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(kTicker));
        sim.run(251); // ticks 0 … 250: t = 0 … 1.000 s
        QCOMPARE(sim.consoleLineCount(), std::uint64_t{10});
        const auto& lines = sim.consoleLines();
        QCOMPARE(lines.size(), std::size_t{10});
        for (int i = 0; i < 10; ++i) {
            QCOMPARE(QString::fromStdString(lines[static_cast<std::size_t>(i)].text),
                     tickerLine(i + 1));
            QCOMPARE(lines[static_cast<std::size_t>(i)].time_s, 0.1 * (i + 1));
        }
        QVERIFY(sim.consolePending().empty());
    }

    void piecesWithoutANewlineWaitAsTheLineBeingPrinted() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(R"(
            set r0, a
            out r0
            set r1, 7
            outi r1
            halt
        a:  db "seven "
        )"));
        sim.run(2);
        QCOMPARE(sim.consoleLineCount(), std::uint64_t{0});
        QCOMPARE(QString::fromStdString(std::string(sim.consolePending())),
                 QStringLiteral("seven 7"));
    }

    void aFlightThatPrintsNothingHasNoConsoleState() {
        // The digests of flights recorded before the console existed: nothing is added to them.
        Simulation sim(preset("earth"), assembleOrDie("set r0, 1\nhalt\n"));
        sim.run(50);
        QVERIFY(!sim.state().loop.console.has_value());
        // An out of an empty text prints nothing, and creates nothing.
        Simulation empty(preset("earth"), assembleOrDie("set r0, z\nout r0\nhalt\nz: db \"\"\n"));
        empty.run(50);
        QVERIFY(!empty.state().loop.console.has_value());
    }

    void theDigestSeesTheConsole() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(kTicker));
        sim.run(80);
        Simulation other(computerOnlyScenario(), assembleOrDie(kTicker));
        other.run(80);
        QCOMPARE(sim.digest(), other.digest());
        FlightState state = sim.state();
        QVERIFY(state.loop.console.has_value());
        state.loop.console->pending = "x";
        Simulation changed(computerOnlyScenario(), state.program);
        changed.restore(state, &sim);
        QVERIFY(changed.digest() != sim.digest());
        state = sim.state();
        ++state.loop.console->lines;
        Simulation counted(computerOnlyScenario(), state.program);
        counted.restore(state, &sim);
        QVERIFY(counted.digest() != sim.digest());
    }

    void aRestoredStateCutsTheLinesToItsMoment() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(kTicker));
        sim.run(60); // lines 1 and 2 (0.1 s, 0.2 s)
        const FlightState early = sim.state();
        sim.run(200);
        QCOMPARE(sim.consoleLines().size(), std::size_t{10});
        sim.restore(early, nullptr);
        QCOMPARE(sim.consoleLines().size(), std::size_t{2});
        QCOMPARE(sim.consoleLineCount(), std::uint64_t{2});
        // Flying on prints the same lines again, at the same times.
        sim.run(200);
        QCOMPARE(sim.consoleLines().size(), std::size_t{10});
        QCOMPARE(QString::fromStdString(sim.consoleLines()[9].text), tickerLine(10));
        QCOMPARE(sim.consoleLines()[9].time_s, 1.0);
        // Restored into another flight, the lines come from the flight given as history.
        Simulation fresh(computerOnlyScenario(), early.program);
        FlightState late = sim.state();
        fresh.restore(late, &sim);
        QCOMPARE(fresh.consoleLines().size(), std::size_t{10});
        QCOMPARE(fresh.digest(), sim.digest());
    }

    void timeTravelRewindsTheConsole() {
        Timeline timeline(computerOnlyScenario(), assembleOrDie(kTicker));
        for (int i = 0; i < 600; ++i)
            timeline.tick();
        QCOMPARE(timeline.present().consoleLineCount(), std::uint64_t{23});
        QVERIFY(timeline.jumpToTime(0.55));
        QCOMPARE(timeline.present().consoleLineCount(), std::uint64_t{5});
        QCOMPARE(timeline.present().consoleLines().size(), std::size_t{5});
        QCOMPARE(timeline.known().consoleLines().size(), std::size_t{23}); // the future stays known
        QVERIFY(timeline.stepBackTick());
        QVERIFY(timeline.jumpToTick(75)); // before the tick that prints line 3 (0.3 s)
        QCOMPARE(timeline.present().consoleLineCount(), std::uint64_t{2});
        timeline.tick();
        QCOMPARE(timeline.present().consoleLineCount(), std::uint64_t{3});
        QCOMPARE(timeline.present().consoleLines().back().time_s, 0.3);
        // Stepping back one instruction at a time un-prints the line, and its pieces.
        while (timeline.present().consoleLineCount() == 3)
            QVERIFY(timeline.stepBackInstruction());
        QCOMPARE(timeline.present().consoleLines().size(), std::size_t{2});
        QCOMPARE(QString::fromStdString(std::string(timeline.present().consolePending())),
                 QStringLiteral("tick 3"));
    }

    void reFlyingDropsTheUnfinishedLineAndKeepsTheFinishedOnes() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(R"(
            set r0, a
            out r0
        idle: jmp idle
        a:  db "done\nhalf"
        )"));
        sim.run(2);
        QCOMPARE(sim.consoleLineCount(), std::uint64_t{1});
        QVERIFY(sim.reprogram(assembleOrDie("idle: jmp idle\n")));
        QVERIFY(sim.consolePending().empty());
        QCOMPARE(sim.consoleLines().size(), std::size_t{1});
    }

    void theLogKeepsItsFirstLinesAndCountsTheRest() {
        std::optional<ConsoleState> state;
        ConsoleLog log;
        ConsoleWriter writer(state, log, 1.5);
        for (std::size_t i = 0; i < ConsoleLog::kMaxKeptLines + 10; ++i)
            writer.print("x\n");
        QCOMPARE(log.lines().size(), ConsoleLog::kMaxKeptLines);
        QCOMPARE(state->lines, std::uint64_t{ConsoleLog::kMaxKeptLines + 10});
        QCOMPARE(log.lines().front().time_s, 1.5);
        // Cut back below the bound and extended again from a full log.
        ConsoleLog other = log;
        other.restorePrefix(nullptr, 3);
        QCOMPARE(other.lines().size(), std::size_t{3});
        other.restorePrefix(&log, ConsoleLog::kMaxKeptLines + 5);
        QCOMPARE(other.lines().size(), ConsoleLog::kMaxKeptLines);
        // A log that forgot its lines keeps none of the later ones (no gaps).
        ConsoleLog forgot;
        forgot.append(7, ConsoleLine{0.0, "late"});
        QVERIFY(forgot.lines().empty());
    }

    void aProgramPrintingInALoopWithoutNewlinesStaysBounded() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(R"(
            set r1, 12345
        loop: outi r1
            jmp loop
        )"));
        sim.run(5); // 2000 instructions: 1000 outi of 5 bytes
        QCOMPARE(sim.consoleLineCount(), std::uint64_t{5000 / vm::kMaxConsoleLineBytes});
        QCOMPARE(sim.consolePending().size(), 5000 % vm::kMaxConsoleLineBytes);
        for (const ConsoleLine& line : sim.consoleLines())
            QCOMPARE(line.text.size(), vm::kMaxConsoleLineBytes);
    }

    void aForkFliesOnWithoutTheLines() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(kTicker));
        sim.run(60);
        Simulation ghost = sim.fork();
        QVERIFY(ghost.consoleLines().empty());
        QCOMPARE(ghost.consoleLineCount(), std::uint64_t{2});
        ghost.run(100);
        sim.run(100);
        QCOMPARE(ghost.digest(), sim.digest());
    }
};

QTEST_GUILESS_MAIN(TestConsole)
#include "test_console.moc"
