// The debugger as a user drives it: breakpoints from the margin, F5, F11, faults, stop.
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/memory/memory_model.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/registers/registers_model.h"
#include "ide/sim/sim_controller.h"
#include "tests/ide/ide_test_support.h"
#include "tests/ide/modal_dialogs.h"

#include <QMessageBox>
#include <QPushButton>

#include <QAction>
#include <QDockWidget>
#include <QtTest>

using namespace ofs::ide;

namespace {

const QString kAddProgram = QStringLiteral("        set r1, 5\n"  // 0: 6 bytes
                                           "        set r2, 7\n"  // 6
                                           "        add r1, r2\n" // 12: 3 bytes
                                           "        halt\n");     // 15

QPoint breakpointMarginPoint(CodeEditor& e, int line) {
    const int x =
        e.marginWidth(CodeEditor::NumbersMargin) + e.marginWidth(CodeEditor::MarkersMargin) / 2;
    const int y = static_cast<int>(e.SendScintilla(QsciScintillaBase::SCI_POINTYFROMPOSITION, 0,
                                                   e.positionAt(line, 1))) +
                  e.textHeight(line - 1) / 2;
    return {x, y};
}

} // namespace

class TestDebugger : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> window_;
    CodeEditor* editor_ = nullptr;

    const SimSnapshot& latest() const { return window_->session()->latest(); }

    void openProgram(const QString& text) {
        window_ = std::make_unique<MainWindow>(test::vmWindowOptions());
        window_->resize(1280, 800);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        editor_ = window_->editors()->newFile();
        editor_->setText(text);
        editor_->assembleNow();
        QVERIFY(editor_->program().ok());
    }

private slots:
    void initTestCase() { test::isolateSettings(); }
    void cleanup() { window_.reset(); }

    void marginClickSetsBreakpointAndRunStopsThere() {
        openProgram(QStringLiteral("        set r0, 0\n"
                                   "        set r1, 1\n"
                                   "loop:   add r0, r1\n"
                                   "        jmp loop\n"));
        window_->editorDock()->raise();
        QTest::mouseClick(editor_->viewport(), Qt::LeftButton, {},
                          breakpointMarginPoint(*editor_, 3));
        QCOMPARE(editor_->breakpointLines(), QList<int>{3});
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.pc, 12u);
        QCOMPARE(latest().registers.r[0], 0u); // the instruction at the breakpoint has not run
        QCOMPARE(editor_->executionLine(), 3);
        // Continue runs the loop once more and stops at the same place.
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().registers.r[0], 1u);
        QTRY_COMPARE(latest().runState, RunState::Paused);
        QCOMPARE(latest().registers.pc, 12u);
    }

    void conditionalBreakpointStopsOnlyWhenItsConditionHolds() {
        openProgram(QStringLiteral("        set r0, 0\n"
                                   "        set r1, 1\n"
                                   "loop:   add r0, r1\n"
                                   "        jmp loop\n"));
        editor_->setBreakpointCondition(3, QStringLiteral("r0 == 1000"));
        QCOMPARE(editor_->breakpointLines(), QList<int>{3});
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.r[0], 1000u);
        QCOMPARE(latest().registers.pc, 12u);
    }

    void watchpointStopsAfterTheWatchedStore() {
        openProgram(QStringLiteral("        set r0, 256\n"
                                   "        set r1, 42\n"
                                   "        set r2, 0\n"
                                   "        st r0, r1\n" // 18: the store
                                   "        set r2, 7\n" // 21
                                   "        halt\n"));
        window_->session()->addWatchpoint(256, 4);
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Watchpoint);
        QCOMPARE(latest().registers.pc, 21u); // the store has run, the next has not
        QCOMPARE(window_->session()->memory()->byteAt(256), std::uint8_t(42));
        QCOMPARE(latest().registers.r[2], 0u);
    }

    void f9TogglesBreakpointOnTheCursorLine() {
        openProgram(kAddProgram);
        editor_->setFocus();
        editor_->setCursorPosition(2, 0);
        QTest::keyClick(editor_, Qt::Key_F9);
        QCOMPARE(editor_->breakpointLines(), QList<int>{3});
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.pc, 12u);
    }

    void f11AdvancesPcByOneInstructionAndHighlightsTheChangedRegister() {
        openProgram(kAddProgram);
        editor_->setFocus();
        RegistersModel* regs = window_->session()->registers();
        QTest::keyClick(editor_, Qt::Key_F11);
        QTRY_COMPARE(latest().registers.pc, 6u);
        QCOMPARE(latest().instructions, 1u);
        QVERIFY(regs->isChanged(1));
        QVERIFY(!regs->isChanged(2));
        QVERIFY(regs->isChanged(RegistersModel::kPcRow));
        QVERIFY(
            regs->data(regs->index(1, RegistersModel::ValueColumn), Qt::BackgroundRole).isValid());
        QCOMPARE(
            regs->data(regs->index(1, RegistersModel::ValueColumn), Qt::DisplayRole).toString(),
            QStringLiteral("5"));
        QCOMPARE(editor_->executionLine(), 2);

        QTest::keyClick(editor_, Qt::Key_F11);
        QTRY_COMPARE(latest().registers.pc, 12u);
        QVERIFY(!regs->isChanged(1)); // only what the last step changed
        QVERIFY(regs->isChanged(2));
        QCOMPARE(editor_->executionLine(), 3);
    }

    void runToCursorStopsAtTheCursorLineOnce() {
        openProgram(kAddProgram);
        editor_->setFocus();
        editor_->setCursorPosition(2, 4); // line 3: add r1, r2
        QTest::keyClick(editor_, Qt::Key_F10, Qt::ControlModifier);
        QTRY_COMPARE(latest().pauseReason, PauseReason::Cursor);
        QCOMPARE(latest().registers.pc, 12u);
        QCOMPARE(editor_->executionLine(), 3);
        QVERIFY(editor_->breakpointLines().isEmpty()); // no breakpoint left behind
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().vmState, ofs::vm::MachineState::Halted);
        QCOMPARE(latest().registers.r[1], 12u);
    }

    void vmFaultMarksTheLineAndReportsIt() {
        openProgram(QStringLiteral("        set r0, 0\n"
                                   "        set r1, 5\n"
                                   "        div r1, r0\n"
                                   "        halt\n"));
        QSignalSpy faulted(window_->session(), &DebugSession::faulted);
        window_->runAction()->trigger();
        QTRY_COMPARE(faulted.count(), 1);
        QCOMPARE(editor_->faultLine(), 3);
        QVERIFY(editor_->markersAtLine(2) & (1u << CodeEditor::FaultLineMarker));
        const QString report = faulted.first().first().toString();
        QVERIFY2(report.contains(QLatin1String("division-by-zero")), qPrintable(report));
        QVERIFY2(report.contains(QLatin1String(":3:")), qPrintable(report));
    }

    void stopResetsToTheStart() {
        openProgram(kAddProgram);
        window_->stepInstructionAction()->trigger();
        window_->stepInstructionAction()->trigger();
        QTRY_COMPARE(latest().registers.pc, 12u);
        window_->stopAction()->trigger();
        QTRY_COMPARE(latest().registers.pc, 0u);
        QCOMPARE(latest().runState, RunState::Stopped);
        QCOMPARE(latest().registers.r[1], 0u);
        QCOMPARE(editor_->executionLine(), 1);
    }

    void runRefusesAProgramWithErrorsAndShowsProblems() {
        openProgram(kAddProgram);
        editor_->setText(QStringLiteral("        vxnz r0, r0\n"));
        QSignalSpy failed(window_->session(), &DebugSession::assemblyFailed);
        QSignalSpy message(window_->session(), &DebugSession::message);
        window_->runAction()->trigger();
        QCOMPARE(failed.count(), 1);
        QVERIFY(!message.isEmpty());
        const QString said = message.last().at(0).toString();
        QVERIFY2(said.contains(QLatin1String("has 1 assembly error: fix it")), qPrintable(said));
        QVERIFY(window_->problemsDock()->isVisible());
    }

    void pauseStopsATightLoopAtHighWarp() {
        openProgram(QStringLiteral("loop:   jmp loop\n"));
        window_->session()->setWarp(1000);
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().runState, RunState::Running);
        QTest::qWait(200);
        window_->pauseAction()->trigger(); // the latency is bench_ide's figure
        QTRY_COMPARE_WITH_TIMEOUT(latest().runState, RunState::Paused, 1000);
        QVERIFY(latest().ticks > 0);
    }

    void manualFlightSendsKeysThroughTheCommandBus() {
        openProgram(kAddProgram);
        window_->manualFlightAction()->trigger();
        QVERIFY(window_->session()->isManual());
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().runState, RunState::Running);
        editor_->setFocus();
        const QString before = editor_->text();
        QTest::keyClick(editor_, Qt::Key_Z);
        QTRY_VERIFY(window_->session()->commands()->rowCount() >= 1);
        QVERIFY2(window_->session()->commands()->text(0).contains(QLatin1String("0.500000")),
                 qPrintable(window_->session()->commands()->text(0)));
        QCOMPARE(editor_->text(), before); // the key flew the rocket, it did not type
        // Off ends the flight in progress: asked first.
        const auto asked = test::answerNextDialog([](QWidget* dialog) {
            qobject_cast<QMessageBox*>(dialog)->button(QMessageBox::Yes)->click();
        });
        window_->manualFlightAction()->trigger();
        QVERIFY(*asked);
        QVERIFY(!window_->session()->isManual());
    }

    void memoryViewMarksCodeAndThePc() {
        openProgram(kAddProgram);
        window_->stepInstructionAction()->trigger();
        QTRY_COMPARE(latest().registers.pc, 6u);
        MemoryModel* m = window_->session()->memory();
        QCOMPARE(m->regionAt(0), MemoryModel::Region::Code);
        QCOMPARE(m->regionAt(100), MemoryModel::Region::Free);
        QCOMPARE(m->regionAt(65440), MemoryModel::Region::Telemetry);
        QCOMPARE(m->byteAt(0), std::uint8_t(0x03)); // set
        QCOMPARE(m->data(m->index(0, 6), Qt::DisplayRole).toString(), QStringLiteral("03"));
    }
};

QTEST_MAIN(TestDebugger)
#include "test_debugger.moc"
