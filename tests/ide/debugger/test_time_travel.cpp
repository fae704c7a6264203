// SPDX-License-Identifier: GPL-3.0-or-later
// Time travel in the IDE (engine/'s Timeline behind the flight backend): stepping back, the
// timeline slider, a click on a plot, reverse-continue and re-fly from here, as a user drives
// them through the window's actions and widgets.
#include "ide/debugger/call_stack_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/commands/commands_dock.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/plots/plot_series.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/sim/sim_controller.h"
#include "tests/ide/ide_test_support.h"

#include <QAction>
#include <QSlider>
#include <QtTest>
#include <qcustomplot.h>

using namespace ofs::ide;

namespace {

// Counts in r1 and doubles f1 each instruction pair; marks each simulated second at `mark`.
constexpr const char* kCounter = R"(        set r0, TM_TIMESTAMP
        fset f2, 1000.0
        fset f3, 1000.0
        fset f4, 1.5
        set r2, 1
wait:   add r1, r2
        fmul f5, f4
        fld f0, r0
        fcmp f0, f2
        jc wait
mark:   fadd f2, f3
        jmp wait
)";
constexpr int kMarkLine = 11;

// Thrust at the start, cut-off at T+5 s: two commands, five seconds apart.
constexpr const char* kTwoCommands = R"(        set r0, CMD_THRUST
        fset f0, 0.3
        cmd r0, f0
        set r1, TM_TIMESTAMP
        fset f2, 5000.0
wait:   fld f1, r1
        fcmp f1, f2
        jc wait
        fset f0, 0.0
        cmd r0, f0
idle:   jmp idle
)";

} // namespace

class TestTimeTravel : public QObject {
    Q_OBJECT

    static MainWindow::Options flightOptions() {
        auto options = ofs::ide::test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(); };
        return options;
    }

    // A window flying kCounter, paused at `t_s`.
    static CodeEditor* flyTo(MainWindow& w, double t_s) {
        CodeEditor* e = w.editors()->newFile();
        e->setText(QString::fromLatin1(kCounter));
        if (!w.session()->runUntil(e, t_s)) return nullptr;
        if (!QTest::qWaitFor(
                [&] { return w.session()->latest().pauseReason == PauseReason::TimeReached; },
                20000))
            return nullptr;
        return e;
    }

    static bool settles(MainWindow& w, std::uint64_t serial) {
        return QTest::qWaitFor([&] { return w.session()->latest().serial > serial; }, 10000);
    }

private slots:
    void initTestCase() { ofs::ide::test::isolateSettings(); }

    void stepsForwardThenBackRestoreTheRegisters() {
        MainWindow w(flightOptions());
        w.show();
        CodeEditor* e = flyTo(w, 1.0);
        QVERIFY(e);
        QAction* back = w.timeTravel()->stepBackAction();
        QCOMPARE(back->shortcut(), QKeySequence(Qt::SHIFT | Qt::Key_F11));
        std::vector<SimSnapshot> seen{w.session()->latest()};
        constexpr int kSteps = 900; // more than two ticks' slices
        for (int i = 0; i < kSteps; ++i) {
            const std::uint64_t serial = w.session()->latest().serial;
            w.stepInstructionAction()->trigger();
            QVERIFY(settles(w, serial));
            seen.push_back(w.session()->latest());
        }
        QVERIFY(seen.back().ticks > seen.front().ticks + 1);
        for (int i = kSteps - 1; i >= 0; --i) {
            QVERIFY(back->isEnabled());
            const std::uint64_t serial = w.session()->latest().serial;
            back->trigger();
            QVERIFY(settles(w, serial));
            const SimSnapshot& now = w.session()->latest();
            const SimSnapshot& then = seen[static_cast<std::size_t>(i)];
            QVERIFY2(now.registers == then.registers, qPrintable(QString::number(i)));
            QCOMPARE(now.instructions, then.instructions);
            QCOMPARE(now.ticks, then.ticks);
            QCOMPARE(now.memory, then.memory);
        }
        QCOMPARE(w.session()->latest().pauseReason, PauseReason::Travelled);
        // The editor's arrow is on the instruction about to run.
        QCOMPARE(e->executionLine(),
                 DebugSession::lineForAddress(*w.session()->program(),
                                              w.session()->latest().registers.pc));
        // A tick back, with Shift+F10.
        QCOMPARE(w.timeTravel()->stepBackTickAction()->shortcut(),
                 QKeySequence(Qt::SHIFT | Qt::Key_F10));
        const std::uint64_t ticks = w.session()->latest().ticks;
        const std::uint64_t serial = w.session()->latest().serial;
        w.timeTravel()->stepBackTickAction()->trigger();
        QVERIFY(settles(w, serial));
        QCOMPARE(w.session()->latest().ticks, ticks - 1);
    }

    void stepsBackAcrossCallsAndReturnsWithTheStack() {
        // A loop that calls a subroutine saving a register: F11 through calls, pushes, pops
        // and returns, then Shift+F11 back; each moment comes back whole, sp and stack included.
        MainWindow w(flightOptions());
        w.show();
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("        set r2, 1\n"
                                  "loop:   call inc\n"
                                  "        jmp loop\n"
                                  "inc:    push r3\n"
                                  "        add r1, r2\n"
                                  "        call leaf\n"
                                  "        pop r3\n"
                                  "        ret\n"
                                  "leaf:   ret\n"));
        QVERIFY(w.session()->runUntil(e, 0.5));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 20000);
        e->setFocus();
        CallStackModel* stack = w.session()->callStack();
        std::vector<SimSnapshot> seen{w.session()->latest()};
        std::vector<int> depths{stack->rowCount()};
        constexpr int kSteps = 40; // five trips round the loop
        for (int i = 0; i < kSteps; ++i) {
            const std::uint64_t serial = w.session()->latest().serial;
            QTest::keyClick(e, Qt::Key_F11);
            QVERIFY(settles(w, serial));
            seen.push_back(w.session()->latest());
            depths.push_back(stack->rowCount());
        }
        QVERIFY(std::find(depths.begin(), depths.end(), 2) != depths.end()); // inside leaf
        for (int i = kSteps - 1; i >= 0; --i) {
            const std::uint64_t serial = w.session()->latest().serial;
            QTest::keyClick(e, Qt::Key_F11, Qt::ShiftModifier);
            QVERIFY(settles(w, serial));
            const SimSnapshot& now = w.session()->latest();
            const SimSnapshot& then = seen[static_cast<std::size_t>(i)];
            QVERIFY2(now.registers == then.registers, qPrintable(QString::number(i)));
            QCOMPARE(now.registers.sp, then.registers.sp);
            QCOMPARE(now.memory, then.memory);
            QCOMPARE(stack->rowCount(), depths[static_cast<std::size_t>(i)]);
        }
    }

    void theTimelineSliderJumpsAndKeepsTheKnownFlight() {
        MainWindow w(flightOptions());
        w.show();
        QVERIFY(flyTo(w, 10.0));
        QSlider* slider = w.timeTravel()->timeline()->slider();
        QTRY_VERIFY(slider->isEnabled());
        QCOMPARE(slider->maximum(), 100); // 10 s, in tenths
        QCOMPARE(slider->value(), 100);
        slider->triggerAction(QAbstractSlider::SliderToMinimum);
        QTRY_COMPARE(w.session()->latest().t_s, 0.0);
        QCOMPARE(w.session()->latest().knownEnd_s, 10.0);
        // The plots keep the whole known flight, and mark the present in it.
        QVERIFY(w.session()->plotSeries()->size() >= 100);
        QCOMPARE(w.session()->plotSeries()->present(), 0.0);
        slider->setPageStep(35);
        slider->triggerAction(QAbstractSlider::SliderPageStepAdd);
        QTRY_COMPARE(w.session()->latest().t_s, 3.5);
        QCOMPARE(w.session()->latest().runState, RunState::Paused);
        QCOMPARE(slider->value(), 35);
        // Running on from there follows the known flight to its end and past it.
        QVERIFY(w.session()->runUntil(w.editors()->currentEditor(), 12.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 20000);
        QCOMPARE(w.session()->latest().knownEnd_s, 12.0);
        QVERIFY(w.session()->plotSeries()->size() >= 120);
        QVERIFY(w.session()->plotSeries()->size() <= 122);
    }

    void goingBackInTimeCutsTheCommandsAtThePresent() {
        MainWindow w(flightOptions());
        w.show();
        CodeEditor* e = w.editors()->newFile();
        e->setText(QString::fromLatin1(kTwoCommands));
        QVERIFY(w.session()->runUntil(e, 10.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 20000);
        LogModel* commands = w.session()->commands();
        QTRY_COMPARE(commands->rowCount(), 2);
        QTabWidget* tabs = w.commandsDock()->tabs();
        QCOMPARE(tabs->tabText(0), QStringLiteral("Commands (2)"));
        QSlider* slider = w.timeTravel()->timeline()->slider();
        QTRY_VERIFY(slider->isEnabled());
        slider->setPageStep(30);
        slider->triggerAction(QAbstractSlider::SliderToMinimum);
        QTRY_COMPARE(w.session()->latest().t_s, 0.0);
        QCOMPARE(commands->rowCount(), 1); // the thrust, given at T+0
        QCOMPARE(tabs->tabText(0), QStringLiteral("Commands (1)"));
        slider->triggerAction(QAbstractSlider::SliderPageStepAdd);
        QTRY_COMPARE(w.session()->latest().t_s, 3.0);
        QCOMPARE(commands->rowCount(), 1); // the thrust, not yet the cut-off
        QVERIFY2(commands->text(0).contains(QStringLiteral("0.300000")),
                 qPrintable(commands->text(0)));
        // Flying on brings the cut-off back once, not twice.
        QVERIFY(w.session()->runUntil(e, 12.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().t_s == 12.0, 20000);
        QCOMPARE(commands->rowCount(), 2);
    }

    void clickingAPlotJumpsToThatTime() {
        MainWindow w(flightOptions());
        w.resize(1280, 800);
        w.show();
        QVERIFY(flyTo(w, 10.0));
        PlotsDock* plots = w.plotsDock();
        plots->show();
        plots->raise();
        plots->refresh();
        QCustomPlot* plot = plots->plot();
        plot->replot();
        const int x = static_cast<int>(plot->xAxis->coordToPixel(4.0));
        const int y = plot->axisRect()->center().y();
        QTest::mouseClick(plot, Qt::LeftButton, {}, QPoint(x, y));
        QTRY_VERIFY(std::abs(w.session()->latest().t_s - 4.0) < 0.1);
        QCOMPARE(w.session()->latest().pauseReason, PauseReason::Travelled);
        QCOMPARE(w.session()->latest().knownEnd_s, 10.0);
    }

    void reverseContinueGoesBackToThePreviousBreakpointHit() {
        MainWindow w(flightOptions());
        w.show();
        CodeEditor* e = flyTo(w, 5.5);
        QVERIFY(e);
        e->setBreakpoint(kMarkLine, true);
        QAction* reverse = w.timeTravel()->reverseContinueAction();
        QCOMPARE(reverse->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F5));
        const std::uint32_t mark =
            *DebugSession::addressForLine(*w.session()->program(), kMarkLine);
        reverse->trigger();
        QTRY_COMPARE(w.session()->latest().pauseReason, PauseReason::Breakpoint);
        const SimSnapshot hit = w.session()->latest();
        QCOMPARE(hit.registers.pc, mark);
        QVERIFY2(hit.t_s > 4.9 && hit.t_s < 5.1, qPrintable(QString::number(hit.t_s)));
        QCOMPARE(hit.registers.f[2], 5000.0); // the 5 s mark, before its fadd
        reverse->trigger();
        QTRY_VERIFY(w.session()->latest().serial > hit.serial);
        QCOMPARE(w.session()->latest().registers.f[2], 4000.0);
        QCOMPARE(e->executionLine(), kMarkLine);
    }

    void reflyFromHereFliesTheEditedProgramOnFromThisMoment() {
        MainWindow w(flightOptions());
        w.show();
        CodeEditor* e = flyTo(w, 6.0);
        QVERIFY(e);
        w.session()->jumpToTime(2.0);
        QTRY_COMPARE(w.session()->latest().t_s, 2.0);
        const std::uint32_t r5Before = w.session()->latest().registers.r[5];
        QCOMPARE(r5Before, 0u);
        // The student changes the program and flies on from here.
        e->setText(QStringLiteral("        set r5, 77\nspin:   jmp spin\n"));
        QAction* refly = w.timeTravel()->reflyAction();
        QVERIFY(refly->isEnabled());
        refly->trigger();
        QTRY_COMPARE(w.session()->latest().knownEnd_s, 2.0); // the old future is gone
        QCOMPARE(w.session()->latest().t_s, 2.0);
        QCOMPARE(w.session()->latest().instructions, std::uint64_t{0});
        QCOMPARE(w.session()->latest().registers.pc, 0u);
        QTRY_VERIFY(w.session()->plotSeries()->size() <= 21); // the plots start over from 2 s
        const std::uint64_t serial = w.session()->latest().serial;
        w.stepTickAction()->trigger();
        QVERIFY(settles(w, serial));
        QCOMPARE(w.session()->latest().registers.r[5], 77u);
        QCOMPARE(w.session()->latest().ticks, std::uint64_t{501});
    }

    // The issue's walk-through: leo.asm to orbit, back to the pitch-over, backwards through the
    // instructions that commanded it (in the library it includes), a conditional breakpoint,
    // and a re-fly from there.
    void backToThePitchOverAndReflyFromThere() {
        MainWindow w(flightOptions());
        w.show();
        CodeEditor* e = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/leo.asm"));
        QVERIFY(e);
        QVERIFY(w.session()->runUntil(e, 1300.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 60000);
        QVERIFY(w.session()->plotSeries()->values(PlotSeries::Altitude).last() > 150.0);
        w.session()->jumpToTime(30.0);
        QTRY_COMPARE(w.session()->latest().t_s, 30.0);
        // The steering commands come from the library leo.asm includes: a breakpoint in the tab
        // of guidance.asm, on the cmd that turns the rocket.
        const ofs::vm::Program& program = *w.session()->program();
        int library = 0;
        for (std::size_t i = 0; i < program.includes.size(); ++i)
            if (QString::fromStdString(program.includes[i].path).endsWith("/guidance.asm"))
                library = static_cast<int>(i) + 1;
        QVERIFY(library > 0);
        CodeEditor* g = w.openFile(QString::fromStdString(program.fileNameOf(library)));
        QVERIFY(g);
        const int cmdLine =
            g->text().split(QLatin1Char('\n')).indexOf(QStringLiteral("        cmd r2, f0")) + 1;
        QVERIFY(cmdLine > 0);
        g->setBreakpoint(cmdLine, true);
        w.timeTravel()->reverseContinueAction()->trigger();
        QTRY_COMPARE(w.session()->latest().pauseReason, PauseReason::Breakpoint);
        const SimSnapshot hit = w.session()->latest();
        QCOMPARE(hit.registers.pc, *program.addressOfLine(library, cmdLine));
        QVERIFY(hit.t_s < 30.0 && hit.t_s > 29.0);
        QCOMPARE(g->executionLine(), cmdLine);
        for (int i = 0; i < 40; ++i) {
            const std::uint64_t serial = w.session()->latest().serial;
            w.timeTravel()->stepBackAction()->trigger();
            QVERIFY(settles(w, serial));
        }
        QCOMPARE(w.session()->latest().instructions, hit.instructions - 40);
        QVERIFY(g->executionLine() != cmdLine);
        g->setBreakpoint(cmdLine, false);

        // A conditional breakpoint in the program's own file, an edit, and the new branch from
        // this moment: it stops when the ascent is over and the coast begins.
        e->append(QStringLiteral("; re-flown from the pitch-over\n"));
        const int coastLine = e->text()
                                  .split(QLatin1Char('\n'))
                                  .indexOf(QStringLiteral("        call guide_coast_to_apoapsis")) +
                              1;
        QVERIFY(coastLine > 0);
        e->setBreakpoint(coastLine, true);
        e->setBreakpointCondition(coastLine, QStringLiteral("time > 40"));
        w.timeTravel()->reflyAction()->trigger();
        QTRY_VERIFY(w.session()->latest().knownEnd_s < 30.0);
        w.session()->setWarp(100);
        w.session()->run(e);
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::Breakpoint,
                                 30000);
        QVERIFY2(w.session()->latest().t_s > 40.0,
                 qPrintable(QString::number(w.session()->latest().t_s)));
        QCOMPARE(w.session()->latest().registers.pc,
                 *DebugSession::addressForLine(*w.session()->program(), coastLine));
    }

    // Save Flight… then Open Flight… in another window: the same flight, known to its end.
    void aSavedFlightOpensAndReplaysExactly() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("f.ofsflight"));
        SimSnapshot end;
        {
            MainWindow w(flightOptions());
            w.show();
            w.session()->setManual(true); // flown by hand: the inputs are in the recording
            w.session()->manualCommand(1, 0.45);
            w.session()->simulation()->post(&SimWorker::runUntil, 3.0);
            QTRY_COMPARE_WITH_TIMEOUT(w.session()->latest().t_s, 3.0, 20000);
            w.session()->manualCommand(4, 2.0);
            w.session()->simulation()->post(&SimWorker::runUntil, 8.0);
            QTRY_COMPARE_WITH_TIMEOUT(w.session()->latest().t_s, 8.0, 20000);
            end = w.session()->latest();
            QStringList messages;
            connect(w.session(), &DebugSession::message, this,
                    [&](const QString& m) { messages << m; });
            QVERIFY(w.timeTravel()->saveFlightAction()->isEnabled());
            w.timeTravel()->saveFlight(path);
            // Saving replays the flight: the window says it is busy until it is done.
            QVERIFY(w.busyIndicator()->isVisible());
            QTRY_VERIFY(!messages.isEmpty());
            QTRY_VERIFY(!w.busyIndicator()->isVisible());
            QVERIFY2(messages.last().startsWith(QStringLiteral("Saved the flight")),
                     qPrintable(messages.last()));
        }
        MainWindow w(flightOptions());
        w.show();
        QStringList messages;
        connect(w.session(), &DebugSession::message, this,
                [&](const QString& m) { messages << m; });
        QVERIFY(w.timeTravel()->openFlight(path));
        QVERIFY(w.busyIndicator()->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(
            messages.join(QLatin1Char('\n')).contains(QStringLiteral("bit for bit")), 20000);
        QTRY_VERIFY(!w.busyIndicator()->isVisible());
        QTRY_COMPARE(w.session()->latest().knownEnd_s, 8.0);
        QCOMPARE(w.session()->latest().t_s, 0.0);
        QVERIFY(w.session()->plotSeries()->size() >= 80);
        QVERIFY(w.editors()->currentEditor()->text().contains(QStringLiteral("idle:")));
        w.session()->jumpToTime(8.0);
        QTRY_COMPARE(w.session()->latest().t_s, 8.0);
        QVERIFY(w.session()->latest().registers == end.registers);
        QCOMPARE(w.session()->latest().memory, end.memory);
        QCOMPARE(w.session()->latest().instructions, end.instructions);
    }
};

QTEST_MAIN(TestTimeTravel)
#include "test_time_travel.moc"
