// SPDX-License-Identifier: GPL-3.0-or-later
// Breakpoints that speak the user's language: compound conditions, disabled breakpoints, value
// watchpoints, flight watchpoints on the real rocket, and the Breakpoints dock that lists,
// disables, edits and removes them.
#include "ide/debugger/breakpoints_dock.h"
#include "ide/debugger/breakpoints_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/commands/log_model.h"
#include "ide/sim/sim_controller.h"
#include "tests/ide/ide_test_support.h"
#include "vm/memory_map.h"

#include <QAction>
#include <QTableView>
#include <QtTest>

using namespace ofs::ide;

namespace {

const QString kCountingLoop = QStringLiteral("        set r0, 0\n"
                                             "        set r1, 1\n"
                                             "loop:   add r0, r1\n" // 12
                                             "        jmp loop\n");

// Stores 1, 2, 3, … into the word at 256.
const QString kStoringLoop = QStringLiteral("        set r0, 256\n"
                                            "        set r1, 0\n"
                                            "        set r2, 1\n"
                                            "loop:   add r1, r2\n" // 18
                                            "        st r0, r1\n"  // 21
                                            "        jmp loop\n"); // 24

// Full thrust straight up for 20 s, then the engine off: a coast to an apogee near 40 km.
const QString kHop = QStringLiteral("        set r2, CMD_THRUST\n"
                                    "        fset f2, 0.5\n"
                                    "        cmd r2, f2\n"
                                    "        set r0, TM_TIMESTAMP\n"
                                    "        fset f1, 20000.0\n"
                                    "wait:   fld f0, r0\n"
                                    "        fcmp f0, f1\n"
                                    "        jc wait\n"
                                    "        fset f2, 0.0\n"
                                    "        cmd r2, f2\n"
                                    "        halt\n");

double telemetry(const SimSnapshot& s, ofs::vm::TelemetryAddress a) {
    return readMemoryDouble(s.memory, static_cast<std::uint32_t>(a));
}

} // namespace

class TestBreakpoints : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> window_;
    CodeEditor* editor_ = nullptr;

    const SimSnapshot& latest() const { return window_->session()->latest(); }
    BreakpointsModel* model() const { return window_->session()->breakpoints(); }

    void openProgram(const QString& text, bool flight = false) {
        auto options = test::vmWindowOptions();
        if (flight) options.backend = [] { return makeFlightBackend(); };
        window_ = std::make_unique<MainWindow>(options);
        window_->resize(1280, 800);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        editor_ = window_->editors()->newFile();
        editor_->setText(text);
        editor_->assembleNow();
        QVERIFY(editor_->program().ok());
    }

    // Runs unpaced (as fast as the host allows) until something stops the run.
    void runUntilStop(double t_s = 600.0) {
        const std::uint64_t before = latest().serial;
        QVERIFY(window_->session()->runUntil(editor_, t_s));
        QTRY_VERIFY_WITH_TIMEOUT(latest().serial > before &&
                                     latest().runState != RunState::Running &&
                                     latest().pauseReason != PauseReason::None,
                                 30000);
    }

    int rowOfFlightWatch() const {
        for (int row = 0; row < model()->rowCount(); ++row)
            if (model()->kindAt(row) == BreakpointsModel::Kind::Flight) return row;
        return -1;
    }

private slots:
    void initTestCase() {
        test::isolateSettings();
        qRegisterMetaType<ofs::ide::CodeEditor*>();
    }
    void cleanup() { window_.reset(); }

    void aCompoundConditionStopsOnlyWhenItHolds() {
        openProgram(kCountingLoop);
        editor_->setBreakpointCondition(3, QStringLiteral("(r0 == 5 || r0 == 7) && !(r1 == 0)"));
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.r[0], 5u);
        QCOMPARE(latest().registers.pc, 12u);
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().registers.r[0], 7u);
        QTRY_COMPARE(latest().runState, RunState::Paused);
        QCOMPARE(latest().pauseReason, PauseReason::Breakpoint);
    }

    void aConditionOverTimeAndRegistersWaitsForBoth() {
        openProgram(kCountingLoop);
        editor_->setBreakpointCondition(3, QStringLiteral("r0 > 100 && time >= 0.5"));
        runUntilStop(10.0);
        QCOMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QVERIFY(latest().t_s >= 0.5 && latest().t_s < 0.51);
        QVERIFY(latest().registers.r[0] > 20000u);
        QCOMPARE(model()->hits(0), 1);
    }

    void aDisabledBreakpointDoesNotStop() {
        openProgram(kCountingLoop);
        editor_->setBreakpoint(3, true);
        QCOMPARE(model()->rowCount(), 1);
        QVERIFY(model()->setData(model()->index(0, BreakpointsModel::KindColumn), Qt::Unchecked,
                                 Qt::CheckStateRole));
        QVERIFY(editor_->hasDisabledBreakpoint(3));
        QVERIFY(editor_->breakpointLines().isEmpty());
        QVERIFY(editor_->markersAtLine(2) & (1u << CodeEditor::DisabledBreakpointMarker));
        runUntilStop(0.2);
        QCOMPARE(latest().pauseReason, PauseReason::TimeReached);
        // Enabled again, it stops.
        QVERIFY(model()->setEnabled(0, true));
        QCOMPARE(editor_->breakpointLines(), QList<int>{3});
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.pc, 12u);
    }

    void breakpointsStillStopAfterStopReset() {
        openProgram(kCountingLoop);
        editor_->setBreakpoint(3, true);
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        window_->stopAction()->trigger();
        QTRY_COMPARE(latest().runState, RunState::Stopped);
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.pc, 12u);
        QCOMPARE(latest().registers.r[0], 0u);
    }

    void conditionsAndWatchpointsNameTheProgramsLabels() {
        openProgram(QStringLiteral("        set r0, counter\n"
                                   "        set r1, 0\n"
                                   "        set r2, 1\n"
                                   "loop:   add r1, r2\n" // 18
                                   "        st r0, r1\n"  // 21
                                   "        jmp loop\n"   // 24
                                   "counter: dw 0\n"));
        editor_->setBreakpointCondition(4, QStringLiteral("[counter] == 4"));
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.r[1], 4u); // the add has not run yet
        window_->stopAction()->trigger();
        QTRY_COMPARE(latest().runState, RunState::Stopped);
        editor_->setBreakpoint(4, false);
        QString error;
        QVERIFY2(model()->addMemoryWatch(QStringLiteral("counter == 9"), &error),
                 qPrintable(error));
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Watchpoint);
        QCOMPARE(latest().registers.r[1], 9u);
    }

    void aDisabledBreakpointKeepsItsCondition() {
        openProgram(kCountingLoop);
        editor_->setBreakpointCondition(3, QStringLiteral("r0 == 9"));
        editor_->setBreakpointEnabled(3, false);
        QCOMPARE(editor_->breakpointCondition(3), QStringLiteral("r0 == 9"));
        editor_->setBreakpointEnabled(3, true);
        QCOMPARE(editor_->breakpointCondition(3), QStringLiteral("r0 == 9"));
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.r[0], 9u);
    }

    void aValueWatchpointStopsWhenTheValueIsWritten() {
        openProgram(kStoringLoop);
        QString error;
        QVERIFY2(model()->addMemoryWatch(QStringLiteral("256, 4 == 10"), &error),
                 qPrintable(error));
        runUntilStop(10.0);
        QCOMPARE(latest().pauseReason, PauseReason::Watchpoint);
        QCOMPARE(latest().registers.r[1], 10u);
        QCOMPARE(latest().registers.pc, 24u); // the store has run
        QCOMPARE(latest().watchAddress, 256u);
        QCOMPARE(model()->hits(0), 1);
        // Any write stops once the value is gone.
        QVERIFY(model()->setConditionText(0, QString()));
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().registers.r[1], 11u);
        QTRY_COMPARE(latest().runState, RunState::Paused);
    }

    void aBreakpointRightAfterAnUnmetValueWatchStillStops() {
        openProgram(kStoringLoop);
        QVERIFY(model()->addMemoryWatch(QStringLiteral("256 == 1000000")));
        editor_->setBreakpointCondition(6, QStringLiteral("r1 == 3")); // the jmp after the store
        runUntilStop(10.0);
        QCOMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.r[1], 3u);
        QCOMPARE(latest().registers.pc, 24u);
    }

    void aFlightWatchpointOnAltitudeStopsWhenItBecomesTrue() {
        openProgram(kHop, true);
        QVERIFY(model()->addFlightWatch(QStringLiteral("altitude > 1")));
        runUntilStop();
        QCOMPARE(latest().pauseReason, PauseReason::FlightWatchpoint);
        const double altitude = telemetry(latest(), ofs::vm::TelemetryAddress::TM_ALTITUDE);
        QVERIFY2(altitude > 1.0 && altitude < 1.01, qPrintable(QString::number(altitude)));
        QCOMPARE(latest().stopDetail, QStringLiteral("altitude > 1 became true"));
        QCOMPARE(model()->hits(rowOfFlightWatch()), 1);
        QVERIFY(window_->statusText().contains(QLatin1String("paused")));
    }

    void aFlightWatchpointOnApogeeStopsAtTheApogee() {
        openProgram(kHop, true);
        QVERIFY(model()->addFlightWatch(QStringLiteral("event apogee")));
        runUntilStop();
        QCOMPARE(latest().pauseReason, PauseReason::FlightWatchpoint);
        QTRY_VERIFY(window_->session()->events()->rowCount() > 0);
        LogModel* events = window_->session()->events();
        QStringList lines;
        for (int row = 0; row < events->rowCount(); ++row)
            lines << events->data(events->index(row), Qt::DisplayRole).toString();
        QVERIFY2(lines.join(QLatin1Char('\n')).contains(QLatin1String("apogee")),
                 qPrintable(lines.join(QLatin1Char('\n'))));
        QVERIFY(telemetry(latest(), ofs::vm::TelemetryAddress::TM_ALTITUDE) > 30.0);
        QVERIFY(std::abs(telemetry(latest(), ofs::vm::TelemetryAddress::TM_VSPEED)) < 0.01);
    }

    void aFlightWatchpointOnACommandStopsWhenItIsCarriedOut() {
        openProgram(kHop, true);
        QVERIFY(model()->addFlightWatch(QStringLiteral("cmd 1")));
        runUntilStop();
        QCOMPARE(latest().pauseReason, PauseReason::FlightWatchpoint);
        QVERIFY(latest().t_s < 0.1);
        QTRY_COMPARE(window_->session()->commands()->rowCount(), 1);
        // The next one is the cut-off at 20 s.
        runUntilStop();
        QCOMPARE(latest().pauseReason, PauseReason::FlightWatchpoint);
        QVERIFY(latest().t_s > 20.0 && latest().t_s < 20.1);
        QTRY_COMPARE(window_->session()->commands()->rowCount(), 2);
    }

    void aDisabledFlightWatchpointDoesNotStop() {
        openProgram(kHop, true);
        QVERIFY(model()->addFlightWatch(QStringLiteral("cmd 1")));
        QVERIFY(model()->setEnabled(rowOfFlightWatch(), false));
        runUntilStop(1.0);
        QCOMPARE(latest().pauseReason, PauseReason::TimeReached);
    }

    void theDockListsEditsDisablesAndRemoves() {
        openProgram(kCountingLoop);
        BreakpointsDock* dock = window_->breakpointsDock();
        QVERIFY(window_->docks().contains(dock));
        editor_->setBreakpoint(3, true);
        editor_->setBreakpointCondition(4, QStringLiteral("r0 > 3"));
        dock->setTextPrompt([](const QString& title, const QString&) -> std::optional<QString> {
            return title.contains(QLatin1String("flight")) ? QStringLiteral("event apogee")
                                                           : QStringLiteral("0x100, 1 == 42");
        });
        dock->addWatchpoint();
        dock->addFlightWatchpoint();
        BreakpointsModel* m = model();
        QCOMPARE(m->rowCount(), 4);
        QCOMPARE(dock->windowTitle(), QStringLiteral("Breakpoints"));
        const auto text = [m](int row, int column) {
            return m->data(m->index(row, column), Qt::DisplayRole).toString();
        };
        QCOMPARE(text(0, BreakpointsModel::KindColumn), QStringLiteral("Line"));
        QVERIFY(text(0, BreakpointsModel::LocationColumn).endsWith(QLatin1String(":3")));
        QCOMPARE(text(0, BreakpointsModel::AddressColumn), QStringLiteral("0x000c"));
        QCOMPARE(text(1, BreakpointsModel::ConditionColumn), QStringLiteral("r0 > 3"));
        QCOMPARE(text(2, BreakpointsModel::KindColumn), QStringLiteral("Memory"));
        QCOMPARE(text(2, BreakpointsModel::AddressColumn), QStringLiteral("0x0100"));
        QCOMPARE(text(2, BreakpointsModel::ConditionColumn), QStringLiteral("== 42 (byte)"));
        QCOMPARE(text(3, BreakpointsModel::KindColumn), QStringLiteral("Flight"));
        QCOMPARE(text(3, BreakpointsModel::ConditionColumn), QStringLiteral("event apogee"));

        // Editing a condition goes to the editor's margin; a bad one is refused, with a column.
        QVERIFY(m->setData(m->index(0, BreakpointsModel::ConditionColumn),
                           QStringLiteral("r0 == 2 && r1 == 1"), Qt::EditRole));
        QCOMPARE(editor_->breakpointCondition(3), QStringLiteral("r0 == 2 && r1 == 1"));
        QSignalSpy refused(m, &BreakpointsModel::editRefused);
        QVERIFY(!m->setData(m->index(0, BreakpointsModel::ConditionColumn),
                            QStringLiteral("r0 == 2 && altitud > 1"), Qt::EditRole));
        QCOMPARE(refused.size(), 1);
        QVERIFY(refused.at(0).at(0).toString().contains(QLatin1String("column 12")));
        QVERIFY(refused.at(0).at(0).toString().contains(QLatin1String("'altitude'")));
        QCOMPARE(editor_->breakpointCondition(3), QStringLiteral("r0 == 2 && r1 == 1"));

        // The checkbox disables in the margin too; Remove takes the selected row away.
        QVERIFY(m->setData(m->index(1, BreakpointsModel::KindColumn), Qt::Unchecked,
                           Qt::CheckStateRole));
        QVERIFY(editor_->hasDisabledBreakpoint(4));
        QCOMPARE(m->data(m->index(1, 0), Qt::CheckStateRole).toInt(), int(Qt::Unchecked));
        dock->view()->selectRow(0);
        dock->removeSelected();
        QVERIFY(!editor_->hasBreakpoint(3));
        QCOMPARE(m->rowCount(), 3);
        dock->view()->selectRow(2);
        dock->removeSelected();
        QCOMPARE(m->rowCount(), 2);
        QCOMPARE(m->kindAt(1), BreakpointsModel::Kind::Memory);
    }

    void doubleClickingALineBreakpointGoesToItsLine() {
        openProgram(kCountingLoop);
        editor_->setBreakpoint(4, true);
        editor_->setCursorPosition(0, 0);
        BreakpointsDock* dock = window_->breakpointsDock();
        QSignalSpy activated(dock, &BreakpointsDock::lineActivated);
        emit dock->view()->activated(model()->index(0, BreakpointsModel::KindColumn));
        QCOMPARE(activated.size(), 1);
        int line = 0, index = 0;
        editor_->getCursorPosition(&line, &index);
        QCOMPARE(line, 3);
    }

    void aBadWatchpointIsRefusedAndSaysWhy() {
        openProgram(kCountingLoop);
        QString error;
        QVERIFY(!model()->addMemoryWatch(QStringLiteral("0x100, 3 == 1"), &error));
        QVERIFY(error.contains(QLatin1String("1 (byte), 4 (int32) or 8 (double)")));
        QVERIFY(!model()->addFlightWatch(QStringLiteral("event apogy"), &error));
        QVERIFY(error.contains(QLatin1String("did you mean 'apogee'?")));
        QCOMPARE(model()->rowCount(), 0);
    }
};

QTEST_MAIN(TestBreakpoints)
#include "test_breakpoints.moc"
