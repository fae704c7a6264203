// SPDX-License-Identifier: GPL-3.0-or-later
// The IDE flying the real rocket (engine/): plots, telemetry and responsiveness at high warp.
#include "ide/debugger/debug_session.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/memory/memory_dock.h"
#include "ide/panels/memory/telemetry_block_model.h"
#include "ide/panels/plots/plot_series.h"
#include "ide/panels/plots/plots_dock.h"
#include "ide/panels/telemetry/telemetry_model.h"
#include "ide/sim/sim_controller.h"
#include "ide/view3d/flight_view.h"
#include "tests/ide/ide_test_support.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QtTest>
#include <qcustomplot.h>

using namespace ofs::ide;

class TestFlightIde : public QObject {
    Q_OBJECT

    static MainWindow::Options flightOptions() {
        auto options = test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(); };
        return options;
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void plotsAndTelemetryFollowTheFlight() {
        MainWindow w(flightOptions());
        w.resize(1280, 800);
        w.show();
        CodeEditor* e = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.asm"));
        QVERIFY(e);
        QVERIFY(w.session()->runUntil(e, 20.0));
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().pauseReason == PauseReason::TimeReached,
                                 20000);
        PlotSeries* history = w.session()->plotSeries();
        QVERIFY2(history->size() >= 190, qPrintable(QString::number(history->size()))); // 10 Hz
        w.plotsDock()->refresh();
        QCOMPARE(w.plotsDock()->plot()->graph(0)->dataCount(), history->size());
        w.plotsDock()->setSecondSeries(PlotSeries::Thrust);
        QVERIFY(w.plotsDock()->secondGraph());
        QCOMPARE(w.plotsDock()->secondGraph()->dataCount(), history->size());
        w.plotsDock()->setSecondSeries(PlotsDock::kNoSeries);
        QVERIFY(!w.plotsDock()->secondGraph());
        QVERIFY(history->values(PlotSeries::Altitude).last() > 0.5);
        // The memory dock shows what the engine wrote, in the program's units.
        TelemetryBlockModel* block = w.session()->telemetryBlock();
        QVERIFY(block->value(block->rowOf(QStringLiteral("TM_ALTITUDE"))) > 0.5);
        QVERIFY(block->value(block->rowOf(QStringLiteral("TM_THRUST"))) > 0.29);
        QCOMPARE(w.session()->telemetry()->valueText(
                     TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_THRUST)),
                 QStringLiteral("0.3000"));
        QVERIFY(w.session()->commands()->rowCount() >= 1);
        QTemporaryDir dir;
        QVERIFY(w.plotsDock()->exportCsv(dir.filePath(QStringLiteral("f.csv"))));
        QVERIFY(w.plotsDock()->exportPng(dir.filePath(QStringLiteral("f.png"))));
        QVERIFY(QFileInfo(dir.filePath(QStringLiteral("f.png"))).size() > 1000);
    }

    void scenarioChoiceRestartsTheProgramInThatScenario() {
        auto options = test::vmWindowOptions();
        options.backend = {}; // the default: the flight, with the scenario box
        MainWindow w(options);
        QVERIFY(w.scenarioBox());
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("        halt\n"));
        QVERIFY(w.session()->start(e));
        QTRY_COMPARE(w.session()->latest().backendName, QStringLiteral("earth"));
        const int leo = w.scenarioBox()->findData(QStringLiteral("leo-400"));
        QVERIFY(leo >= 0);
        w.scenarioBox()->setCurrentIndex(leo);
        QTRY_COMPARE(w.session()->latest().backendName, QStringLiteral("leo-400"));
        const int vmOnly = w.scenarioBox()->findData(QString());
        w.scenarioBox()->setCurrentIndex(vmOnly);
        QTRY_VERIFY(!w.session()->latest().hasRocket);
    }

    // The computer alone has no rocket: the view says so instead of drawing a pad and a legend,
    // the Telemetry dock shows dashes, and Re-fly from Here waits for a flight to fly on from.
    void theComputerOnlyScenarioShowsNoRocketAndNothingToReFly() {
        auto options = test::vmWindowOptions();
        options.backend = {}; // the default: the flight, with the scenario box
        MainWindow w(options);
        w.resize(1280, 800);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QComboBox* box = w.scenarioBox();
        QVERIFY(box);
        view3d::FlightView* view = w.flightView();
        auto* note = view->findChild<QLabel*>(QStringLiteral("computerOnlyNote"));
        QVERIFY(note);
        QAction* refly = w.timeTravel()->reflyAction();
        QVERIFY(!view->showsComputerOnly());
        QVERIFY(!note->isVisible());
        QVERIFY(!refly->isEnabled()); // nothing flown yet

        // The student picks "VM only" with the keyboard: it is the box's last entry.
        box->setFocus();
        QTest::keyClick(box, Qt::Key_End);
        QCOMPARE(box->currentData().toString(), QString());
        QTRY_VERIFY(view->showsComputerOnly());
        QVERIFY(note->isVisible());
        QVERIFY(note->text().contains(QStringLiteral("no rocket")));
        QVERIFY(note->text().contains(QStringLiteral("Registers")));

        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("loop:   jmp loop\n"));
        QTest::keyClick(&w, Qt::Key_F10); // Step Tick: the computer runs a tick
        QTRY_COMPARE(w.session()->latest().ticks, std::uint64_t(1));
        QVERIFY(!w.session()->latest().hasRocket);
        QVERIFY(view->showsComputerOnly());
        QVERIFY(!refly->isEnabled()); // no rocket: no flight to re-fly
        TelemetryModel* telemetry = w.session()->telemetry();
        QCOMPARE(
            telemetry->valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_ALTITUDE)),
            QStringLiteral("—"));
        QCOMPARE(telemetry->valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_MACH)),
                 QStringLiteral("—"));
        QCOMPARE(
            telemetry->valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_TIMESTAMP)),
            QStringLiteral("0.004"));

        // Back to the rocket on its pad (Up from "VM only" until "earth"), and a tick flown.
        box->setFocus();
        while (box->currentData().toString() != QStringLiteral("earth") && box->currentIndex() > 0)
            QTest::keyClick(box, Qt::Key_Up);
        QCOMPARE(box->currentData().toString(), QStringLiteral("earth"));
        QTRY_VERIFY(!view->showsComputerOnly());
        QVERIFY(!note->isVisible());
        QTRY_VERIFY(w.session()->latest().hasRocket);
        QTRY_COMPARE(w.session()->latest().ticks, std::uint64_t(0)); // restarted on the pad
        QVERIFY(!refly->isEnabled());
        w.activateWindow();
        QTest::keyClick(&w, Qt::Key_F10);
        QTRY_COMPARE(w.session()->latest().ticks, std::uint64_t(1));
        QTRY_VERIFY(refly->isEnabled());
        // On the pad the rocket is at rest: no orbit plane, but air.
        QCOMPARE(telemetry->valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_INCL)),
                 QStringLiteral("—"));
        QCOMPARE(telemetry->valueText(TelemetryModel::rowOf(ofs::vm::TelemetryAddress::TM_MACH)),
                 QStringLiteral("0.00"));
    }

    void pauseStopsATightLoopAtWarp1000() {
        MainWindow w(flightOptions());
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("loop:   jmp loop\n"));
        w.session()->setWarp(1000);
        w.session()->run(e);
        QTRY_COMPARE(w.session()->latest().runState, RunState::Running);
        QTest::qWait(300);
        w.session()->pause();
        // It must pause at all; how fast (within 50 ms) is bench_ide's figure, not a
        // timed test.
        QTRY_COMPARE_WITH_TIMEOUT(w.session()->latest().runState, RunState::Paused, 2000);
    }
};

QTEST_MAIN(TestFlightIde)
#include "test_flight_ide.moc"
