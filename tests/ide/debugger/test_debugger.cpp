// SPDX-License-Identifier: GPL-3.0-or-later
// The debugger as a user drives it: breakpoints from the margin, F5, F11, faults, stop.
#include "ide/debugger/call_stack_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/pl0_lexer.h"
#include "ide/main_window.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/memory/memory_model.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/registers/registers_dock.h"
#include "ide/panels/registers/registers_model.h"
#include "ide/sim/sim_controller.h"
#include "tests/ide/ide_test_support.h"
#include "tests/ide/modal_dialogs.h"

#include <QMessageBox>
#include <QPushButton>

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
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

// r0 = 2, doubled by a subroutine.
const QString kCallProgram = QStringLiteral("        set r0, 2\n"   // 0
                                            "        call double\n" // 6: 5 bytes
                                            "        set r1, 1\n"   // 11
                                            "        halt\n"        // 17
                                            "double: add r0, r0\n"  // 18
                                            "        ret\n");       // 21

} // namespace

class TestDebugger : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> window_;
    CodeEditor* editor_ = nullptr;

    const SimSnapshot& latest() const { return window_->session()->latest(); }

    // main.asm and the util.asm it includes, written to `dir`; main.asm opened in a new window.
    void openMainIncludingUtil(const QTemporaryDir& dir, const QByteArray& util,
                               const QByteArray& main) {
        QVERIFY(dir.isValid());
        for (const auto& [name, text] : {std::pair{QStringLiteral("util.asm"), util},
                                         std::pair{QStringLiteral("main.asm"), main}}) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        }
        window_ = std::make_unique<MainWindow>(test::vmWindowOptions());
        window_->resize(1280, 800);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
        editor_ = window_->editors()->openFile(dir.filePath(QStringLiteral("main.asm")));
    }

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

    // ---- subroutines: Step Over (Ctrl+F11), Step Out (Ctrl+Shift+F11), the call stack ------

    void ctrlF11StepsOverACallAsOneStep() {
        openProgram(kCallProgram);
        editor_->setFocus();
        QTest::keyClick(editor_, Qt::Key_F11); // set r0, 2
        QTRY_COMPARE(latest().registers.pc, 6u);
        QTest::keyClick(editor_, Qt::Key_F11, Qt::ControlModifier); // over `call double`
        QTRY_COMPARE(latest().pauseReason, PauseReason::Step);
        QTRY_COMPARE(latest().registers.pc, 11u);
        QCOMPARE(latest().runState, RunState::Paused);
        QCOMPARE(latest().registers.r[0], 4u);                    // the subroutine ran
        QCOMPARE(latest().registers.sp, ofs::vm::kTelemetryBase); // the block's first byte
        QCOMPARE(latest().instructions, 4u);
        QCOMPARE(editor_->executionLine(), 3);
        // Not on a call: one instruction.
        QTest::keyClick(editor_, Qt::Key_F11, Qt::ControlModifier);
        QTRY_COMPARE(latest().registers.pc, 17u);
        QCOMPARE(latest().instructions, 5u);
        QCOMPARE(window_->stepOverAction()->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_F11));
    }

    void stepOverRunsARecursionToTheMatchingReturn() {
        // fact calls itself: the inner returns reach the same address with a deeper stack.
        openProgram(QStringLiteral("        set r0, 5\n"
                                   "        call fact\n" // 6
                                   "        halt\n"      // 11
                                   "fact:   set r2, 1\n"
                                   "        cmp r0, r2\n"
                                   "        jnc deeper\n"
                                   "        set r1, 1\n"
                                   "        ret\n"
                                   "deeper: push r0\n"
                                   "        sub r0, r2\n"
                                   "        call fact\n"
                                   "        pop r0\n"
                                   "        mul r1, r0\n"
                                   "        ret\n"));
        editor_->setFocus();
        QTest::keyClick(editor_, Qt::Key_F11);
        QTRY_COMPARE(latest().registers.pc, 6u);
        QTest::keyClick(editor_, Qt::Key_F11, Qt::ControlModifier);
        QTRY_COMPARE(latest().pauseReason, PauseReason::Step);
        QTRY_COMPARE(latest().registers.pc, 11u);
        QCOMPARE(latest().registers.r[1], 120u);
        QCOMPARE(latest().registers.sp, ofs::vm::kTelemetryBase); // the block's first byte
    }

    void ctrlShiftF11StepsOutOfTheSubroutine() {
        openProgram(kCallProgram);
        editor_->setFocus();
        QTest::keyClick(editor_, Qt::Key_F11);
        QTest::keyClick(editor_, Qt::Key_F11); // into the call
        QTRY_COMPARE(latest().registers.pc, 18u);
        CallStackModel* stack = window_->session()->callStack();
        QTRY_COMPARE(stack->rowCount(), 1);
        QCOMPARE(
            stack->data(stack->index(0, CallStackModel::RoutineColumn), Qt::DisplayRole).toString(),
            QStringLiteral("double"));
        QCOMPARE(stack->frames()[0].returnAddress, 11u);
        QCOMPARE(stack->frames()[0].slot, ofs::vm::kTelemetryBase - 4); // just below the block
        QTest::keyClick(editor_, Qt::Key_F11, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_COMPARE(latest().pauseReason, PauseReason::Step);
        QTRY_COMPARE(latest().registers.pc, 11u);
        QCOMPARE(latest().registers.r[0], 4u);
        QCOMPARE(latest().registers.sp, ofs::vm::kTelemetryBase); // the block's first byte
        QCOMPARE(stack->rowCount(), 0);
        QCOMPARE(editor_->executionLine(), 3);
        // Outside any subroutine, Step Out says so and does nothing.
        const std::uint64_t instructions = latest().instructions;
        QTest::keyClick(editor_, Qt::Key_F11, Qt::ControlModifier | Qt::ShiftModifier);
        QTest::qWait(100);
        QCOMPARE(latest().instructions, instructions);
        QCOMPARE(window_->stepOutAction()->shortcut(),
                 QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F11));
    }

    void theCallStackListsEveryReturnAddressWithItsLabel() {
        openProgram(QStringLiteral("        call outer\n" // 0
                                   "        halt\n"       // 5
                                   "outer:  push r1\n"    // 6
                                   "        call inner\n" // 8
                                   "        pop r1\n"     // 13
                                   "        ret\n"
                                   "inner:  set r0, 1\n" // 16
                                   "        ret\n"));
        editor_->setFocus();
        for (int i = 0; i < 3; ++i)
            QTest::keyClick(editor_, Qt::Key_F11);
        QTRY_COMPARE(latest().registers.pc, 16u);
        CallStackModel* stack = window_->session()->callStack();
        QTRY_COMPARE(stack->rowCount(), 2); // the pushed r1 (0) is no return address
        const auto cell = [&](int row, int column) {
            return stack->data(stack->index(row, column), Qt::DisplayRole).toString();
        };
        QCOMPARE(cell(0, CallStackModel::RoutineColumn), QStringLiteral("inner"));
        QCOMPARE(cell(0, CallStackModel::ReturnColumn), QStringLiteral("outer+7 (line 4)"));
        QCOMPARE(cell(1, CallStackModel::RoutineColumn), QStringLiteral("outer"));
        QCOMPARE(cell(1, CallStackModel::ReturnColumn), QStringLiteral("0x0005 (line 1)"));
        QCOMPARE(cell(1, CallStackModel::SlotColumn), QStringLiteral("0xFBFC"));
        // The view in the Registers dock shows it.
        QCOMPARE(window_->registersDock()->callStackView()->model(), stack);
    }

    void theStackPointerIsShownAndHighlightedWhenItChanges() {
        openProgram(QStringLiteral("        set r0, 9\n        push r0\n        pop r1\n"
                                   "        halt\n"));
        editor_->setFocus();
        RegistersModel* regs = window_->session()->registers();
        const auto sp = [&](int column) {
            return regs->data(regs->index(RegistersModel::kSpRow, column), Qt::DisplayRole)
                .toString();
        };
        QTest::keyClick(editor_, Qt::Key_F11);
        QTRY_COMPARE(latest().registers.pc, 6u);
        QCOMPARE(sp(RegistersModel::NameColumn), QStringLiteral("SP"));
        QCOMPARE(sp(RegistersModel::ValueColumn), QStringLiteral("64512")); // the block's start
        QVERIFY(!regs->isChanged(RegistersModel::kSpRow));
        QTest::keyClick(editor_, Qt::Key_F11); // push
        QTRY_COMPARE(latest().registers.pc, 8u);
        QVERIFY(regs->isChanged(RegistersModel::kSpRow));
        QCOMPARE(sp(RegistersModel::ValueColumn), QStringLiteral("64508"));
        QCOMPARE(sp(RegistersModel::HexColumn), QStringLiteral("0xFBFC"));
        QCOMPARE(sp(RegistersModel::SignedColumn), QStringLiteral("4 byte(s) used"));
        QVERIFY(regs->data(regs->index(RegistersModel::kSpRow, RegistersModel::ValueColumn),
                           Qt::BackgroundRole)
                    .isValid());
    }

    // Flight PL/0 in the window: a new PL/0 program from its key, errors in PL/0's words on
    // its lines, and the debugger stopping at and marking PL/0 lines.
    void aFlightPl0ProgramIsEditedAndDebuggedByItsOwnLines() {
        openProgram(QStringLiteral("halt\n"));
        window_->editorDock()->raise();
        editor_->setFocus();
        QTest::keyClick(editor_, Qt::Key_N, Qt::ControlModifier | Qt::ShiftModifier);
        CodeEditor* pl0 = window_->editors()->currentEditor();
        QVERIFY(pl0 != editor_);
        QVERIFY(pl0->isPl0());
        QVERIFY(qobject_cast<Pl0Lexer*>(pl0->lexer()));
        QTRY_VERIFY(pl0->hasFocus()); // the keys go to the new program
        pl0->selectAll();
        pl0->setFocus();
        for (const char* line : {"var n;", "begin", "  n := 1;", "  n := nn + 1", "end."}) {
            QTest::keyClicks(pl0, QString::fromLatin1(line));
            QTest::keyClick(pl0, Qt::Key_Return);
            QTest::keyClick(pl0, Qt::Key_Home); // past the auto-indent
            QTest::keyClick(pl0, Qt::Key_End, Qt::ShiftModifier);
            QTest::keyClick(pl0, Qt::Key_Delete);
        }
        pl0->assembleNow();
        QVERIFY(!pl0->program().ok());
        QCOMPARE(pl0->program().diagnostics.front().line, 4);
        QVERIFY(pl0->program().diagnostics.front().hint.find("'n'") != std::string::npos);
        // Fix it as a student would: delete the extra n.
        pl0->setCursorPosition(3, 8);
        QTest::keyClick(pl0, Qt::Key_Backspace);
        pl0->assembleNow();
        QVERIFY2(pl0->program().ok(), pl0->program().diagnostics.empty()
                                          ? ""
                                          : pl0->program().diagnostics[0].message.c_str());
        pl0->setCursorPosition(3, 0);
        QTest::keyClick(pl0, Qt::Key_F9);
        QCOMPARE(pl0->breakpointLines(), QList<int>{4});
        QTest::keyClick(pl0, Qt::Key_F5);
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(pl0->executionLine(), 4);
        QTest::keyClick(pl0, Qt::Key_F5);
        QTRY_COMPARE(latest().vmState, ofs::vm::MachineState::Halted);
        const auto& symbols = pl0->program().symbols;
        QVERIFY(symbols.count("v.n"));
        QCOMPARE(latest().memory.at(static_cast<int>(symbols.at("v.n").value)), char(2));
    }

    // F8 steps a source line at a time: through a call, to the next PL/0 line.
    void f8StepsAFlightPl0LineAtATimeThroughCalls() {
        openProgram(QStringLiteral("halt\n"));
        window_->editorDock()->raise();
        editor_->setFocus();
        QTest::keyClick(editor_, Qt::Key_N, Qt::ControlModifier | Qt::ShiftModifier);
        CodeEditor* pl0 = window_->editors()->currentEditor();
        QVERIFY(pl0->isPl0());
        pl0->setText(QStringLiteral("var a, b;\n"
                                    "function sq(n: integer): integer;\n"
                                    "begin\n"
                                    "  return n * n\n"
                                    "end;\n"
                                    "begin\n"
                                    "  a := sq(3);\n"
                                    "  b := a + 1\n"
                                    "end.\n"));
        pl0->assembleNow();
        QVERIFY(pl0->program().ok());
        const auto& symbols = pl0->program().symbols;
        const auto word = [&](const char* name) {
            const auto at = static_cast<int>(symbols.at(name).value);
            return static_cast<unsigned char>(latest().memory.at(at));
        };
        pl0->setFocus();
        QTest::keyClick(pl0, Qt::Key_F11); // start: the first instruction, on line 7
        QTRY_COMPARE(pl0->executionLine(), 7);
        QTest::keyClick(pl0, Qt::Key_F8); // the whole of line 7, the call included
        QTRY_COMPARE(pl0->executionLine(), 8);
        QCOMPARE(latest().pauseReason, PauseReason::Step);
        QCOMPARE(word("v.a"), 9);
        QCOMPARE(word("v.b"), 0);
        QTest::keyClick(pl0, Qt::Key_F8); // line 8 and the program's end
        QTRY_COMPARE(latest().vmState, ofs::vm::MachineState::Halted);
        QCOMPARE(word("v.b"), 10);
    }

    void executionEntersAnIncludedFileInItsTabWhereBreakpointsStop() {
        QTemporaryDir dir;
        openMainIncludingUtil(dir,
                              "; doubles r0\n"
                              "double: add r0, r0\n"
                              "        ret\n",
                              "        set r0, 2\n"
                              "        call double\n"
                              "        call double\n"
                              "        halt\n"
                              "        include \"util.asm\"\n");
        QVERIFY(editor_);
        EditorTabs* tabs = window_->editors();
        QVERIFY2(editor_->program().ok(), editor_->program().diagnostics.empty()
                                              ? ""
                                              : editor_->program().diagnostics[0].message.c_str());
        editor_->setFocus();
        QTest::keyClick(editor_, Qt::Key_F11);
        QTest::keyClick(editor_, Qt::Key_F11); // into `double`, in util.asm
        QTRY_COMPARE(latest().registers.pc, 17u);
        QTRY_VERIFY(tabs->currentEditor() != editor_);
        CodeEditor* util = tabs->currentEditor();
        QCOMPARE(QFileInfo(util->filePath()).fileName(), QStringLiteral("util.asm"));
        QCOMPARE(util->executionLine(), 2);
        QCOMPARE(editor_->executionLine(), 0);
        // Stepping on from the included file's tab goes on with the same program.
        util->setFocus();
        QTest::keyClick(util, Qt::Key_F11); // add
        QTRY_COMPARE(latest().registers.pc, 20u);
        QCOMPARE(util->executionLine(), 3);
        QCOMPARE(window_->session()->editor(), editor_);
        // A breakpoint set there with F9 stops the second call inside util.asm.
        util->setCursorPosition(1, 0);
        QTest::keyClick(util, Qt::Key_F9);
        QCOMPARE(util->breakpointLines(), QList<int>{2});
        QTest::keyClick(util, Qt::Key_F11); // ret: back in main.asm
        QTRY_COMPARE(latest().registers.pc, 11u);
        QTRY_COMPARE(tabs->currentEditor(), editor_);
        QCOMPARE(editor_->executionLine(), 3);
        QCOMPARE(util->executionLine(), 0);
        window_->runAction()->trigger();
        QTRY_COMPARE(latest().pauseReason, PauseReason::Breakpoint);
        QCOMPARE(latest().registers.pc, 17u);
        QCOMPARE(latest().registers.r[0], 4u);
        QTRY_COMPARE(tabs->currentEditor(), util);
        QCOMPARE(util->executionLine(), 2);
        QCOMPARE(window_->statusBar()->currentMessage(),
                 QStringLiteral("Breakpoint at line 2 of util.asm"));
    }

    void aProblemInAnIncludedFileOpensThatFileAtItsLine() {
        QTemporaryDir dir;
        openMainIncludingUtil(dir,
                              "; doubles r0\n"
                              "double: add r0, r0\n"
                              "        rte\n",
                              "        call double\n"
                              "        halt\n"
                              "        include \"util.asm\"\n");
        QVERIFY(editor_);
        EditorTabs* tabs = window_->editors();
        QVERIFY(!editor_->program().ok());
        window_->problemsDock()->show();
        QTableView* view = window_->problemsDock()->view();
        QTRY_VERIFY(view->model()->rowCount() >= 1);
        QVERIFY(view->model()->index(0, 1).data().toString().contains(QLatin1String("util.asm")));
        // Double-click the problem, as a student would.
        const QRect cell = view->visualRect(view->model()->index(0, 1));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, cell.center());
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, cell.center());
        QTRY_VERIFY(tabs->currentEditor() != editor_);
        CodeEditor* util = tabs->currentEditor();
        QCOMPARE(QFileInfo(util->filePath()).fileName(), QStringLiteral("util.asm"));
        int line = 0, column = 0;
        util->getCursorPosition(&line, &column);
        QCOMPARE(line, 2); // 0-based: the third line, `rte`
    }
};

QTEST_MAIN(TestDebugger)
#include "test_debugger.moc"
