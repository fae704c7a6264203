// SPDX-License-Identifier: GPL-3.0-or-later
// Debugging a Flight PL/0 program as a student does: typed into a new PL/0 tab (Ctrl+Shift+N),
// a breakpoint with F9, F5, then the line steps (F8 over, F7 into, Ctrl+Shift+F8 out,
// Shift+F8 back), the Variables dock's names, values and highlights, the generated assembly's
// current instruction, completion, and a PL/0 recording opened again.
#include "ide/debugger/call_stack_model.h"
#include "ide/debugger/debug_session.h"
#include "ide/debugger/pl0_debug_controls.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/generated_assembly.h"
#include "ide/main_window.h"
#include "ide/panels/variables/variables_dock.h"
#include "ide/panels/variables/variables_model.h"
#include "pl0/compiler.h"
#include "tests/ide/ide_test_support.h"

#include <QAction>
#include <QListWidget>
#include <QTableView>
#include <QTemporaryDir>
#include <QtTest>

using namespace ofs::ide;

namespace {

// How long a step may take before the test gives up: the line steps run thousands of
// instructions on the simulation thread, and a CI machine busy with other suites can take
// seconds where an idle one takes milliseconds (QTRY's default of 5 s was once too short).
constexpr int kSlowMachine_ms = 30000;

const char* const kSquares[] = {
    "var a, b: integer;",                // 1
    "    x: real;",                      // 2
    "function sq(n: integer): integer;", // 3
    "  var t: integer;",                 // 4
    "begin",                             // 5
    "  t := n * n;",                     // 6
    "  return t",                        // 7
    "end;",                              // 8
    "begin",                             // 9
    "  a := 3;",                         // 10
    "  b := sq(a);",                     // 11
    "  x := b / 2.0",                    // 12
    "end.",                              // 13
};

const char* const kThreeLines[] = {
    "var a, b;",     // 1
    "begin",         // 2
    "  a := 1;",     // 3
    "  b := a + 1;", // 4
    "  a := a * 10", // 5
    "end.",          // 6
};

const char* const kLibraryCall[] = {
    "var x: real;",       // 1
    "begin",              // 2
    "  x := sqrt(16.0);", // 3
    "  x := x + 1",       // 4
    "end.",               // 5
};

} // namespace

class TestPl0Debugging : public QObject {
    Q_OBJECT

    std::unique_ptr<MainWindow> window_;

    const SimSnapshot& latest() const { return window_->session()->latest(); }
    VariablesModel* variables() const { return window_->session()->variables(); }

    static MainWindow::Options flightOptions() {
        auto options = test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(); };
        return options;
    }

    // A step key does nothing while its action is disabled (the session enables the line
    // steps once the pause has reached it): wait for that, as a user waits for the button.
    bool lineStepsReady() const {
        return QTest::qWaitFor(
            [this] { return window_->pl0Debug()->stepIntoLineAction()->isEnabled(); },
            kSlowMachine_ms);
    }

    // A window with a new Flight PL/0 tab (from its key) holding `lines`, typed.
    template <std::size_t N>
    CodeEditor* typeProgram(const char* const (&lines)[N],
                            MainWindow::Options options = test::vmWindowOptions()) {
        window_ = std::make_unique<MainWindow>(std::move(options));
        window_->resize(1280, 800);
        window_->show();
        if (!QTest::qWaitForWindowExposed(window_.get())) return nullptr;
        window_->activateWindow();
        CodeEditor* first = window_->editors()->newFile();
        first->setFocus();
        QTest::keyClick(first, Qt::Key_N, Qt::ControlModifier | Qt::ShiftModifier);
        CodeEditor* e = window_->editors()->currentEditor();
        if (e == first || !e->isPl0()) return nullptr;
        e->setFocus();
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier); // the new program's starter text
        QTest::keyClick(e, Qt::Key_Delete);
        for (const char* line : lines) {
            QTest::keyClicks(e, QString::fromLatin1(line));
            if (e->isListActive()) e->cancelList(); // Enter ends the line, whatever is offered
            QTest::keyClick(e, Qt::Key_Return);
            QTest::keyClick(e, Qt::Key_Home); // past the auto-indent
            QTest::keyClick(e, Qt::Key_End, Qt::ShiftModifier);
            QTest::keyClick(e, Qt::Key_Delete);
        }
        e->assembleNow();
        if (!e->program().ok())
            qWarning("%s\n%s", qPrintable(e->text()),
                     e->program().diagnostics.empty()
                         ? ""
                         : e->program().diagnostics.front().message.c_str());
        return e->program().ok() ? e : nullptr;
    }

    QString value(const QString& name) const {
        const int row = variables()->rowOf(name);
        return row < 0 ? QStringLiteral("(none)")
                       : variables()
                             ->data(variables()->index(row, VariablesModel::ValueColumn),
                                    Qt::DisplayRole)
                             .toString();
    }
    bool changed(const QString& name) const {
        return variables()->isChanged(variables()->rowOf(name));
    }
    QStringList calls() const {
        QStringList out;
        QListWidget* list = window_->pl0Debug()->variablesDock()->callStackList();
        for (int i = 0; i < list->count(); ++i)
            out << list->item(i)->text();
        return out;
    }

    // The instruction the assembly pane marks is the one at the PC.
    void checkAssemblyMarksThePc() {
        GeneratedAssemblyView* view = window_->pl0Debug()->assemblyDock()->view();
        QTRY_VERIFY_WITH_TIMEOUT(view->executionLine() > 0, kSlowMachine_ms);
        const auto pl0 = window_->session()->pl0Program();
        int expected = 0;
        for (const auto& s : pl0->assemblySpans)
            if (s.file == 0 && s.isCode && s.address == latest().registers.pc) expected = s.line;
        QCOMPARE(view->executionLine(), expected);
        QVERIFY(view->markersAtLine(expected - 1) &
                (1u << GeneratedAssemblyView::ExecutionArrowMarker));
        const int first = view->firstVisibleLine();
        QVERIFY(expected - 1 >= first &&
                expected - 1 < first + view->SendScintilla(QsciScintilla::SCI_LINESONSCREEN));
    }

private slots:
    void initTestCase() { test::isolateSettings(); }
    void cleanup() { window_.reset(); }

    void theVariablesDockAndTheAssemblyFollowTheLineSteps() {
        CodeEditor* e = typeProgram(kSquares);
        QVERIFY(e);
        // The generated assembly from its key, beside the source.
        QAction* asmToggle = window_->pl0Debug()->assemblyDock()->toggleViewAction();
        QVERIFY(window_->pl0Debug()->assemblyDock()->isHidden());
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY_WITH_TIMEOUT(!window_->pl0Debug()->assemblyDock()->isHidden(), kSlowMachine_ms);
        QVERIFY(asmToggle->isChecked());
        GeneratedAssemblyView* view = window_->pl0Debug()->assemblyDock()->view();
        QVERIFY(view->text().contains(QStringLiteral("; 11: b := sq(a);")));
        QVERIFY(view->isReadOnly());

        e->setFocus();
        e->setCursorPosition(9, 0);
        QTest::keyClick(e, Qt::Key_F9);
        QCOMPARE(e->breakpointLines(), QList<int>{10});
        // The cursor's line tints its instructions in the assembly.
        QVERIFY(!view->sourceLineHighlights().isEmpty());
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_COMPARE_WITH_TIMEOUT(latest().pauseReason, PauseReason::Breakpoint, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 10, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("a"), QStringLiteral("0"), kSlowMachine_ms);
        QCOMPARE(value("x"), QStringLiteral("0"));
        // Brought to the front of its tabs, over Registers.
        QTRY_VERIFY_WITH_TIMEOUT(window_->pl0Debug()->variablesDock()->view()->isVisible(),
                                 kSlowMachine_ms);
        QCOMPARE(variables()->data(
                     variables()->index(variables()->rowOf("x"), VariablesModel::TypeColumn),
                     Qt::DisplayRole),
                 QVariant(QStringLiteral("real")));
        QCOMPARE(calls(), QStringList{QStringLiteral("main program, line 10")});
        checkAssemblyMarksThePc();

        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F8); // a := 3
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 11, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("a"), QStringLiteral("3"), kSlowMachine_ms);
        QVERIFY(changed("a"));
        QVERIFY(!changed("b"));
        QVERIFY(variables()
                    ->data(variables()->index(variables()->rowOf("a"), VariablesModel::ValueColumn),
                           Qt::BackgroundRole)
                    .isValid());
        checkAssemblyMarksThePc();
        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F7); // into sq: its first line, past the prologue
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 6, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("n"), QStringLiteral("3"), kSlowMachine_ms);
        QCOMPARE(value("t"), QStringLiteral("0"));
        QCOMPARE(calls(), (QStringList{QStringLiteral("sq(n: integer): integer, line 6"),
                                       QStringLiteral("main program, line 11")}));
        checkAssemblyMarksThePc();

        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F8); // t := n * n
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 7, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("t"), QStringLiteral("9"), kSlowMachine_ms);
        QVERIFY(changed("t"));
        QVERIFY(!changed("n"));
        // A click on the caller in the call stack shows the main program's variables.
        QListWidget* list = window_->pl0Debug()->variablesDock()->callStackList();
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {},
                          list->visualItemRect(list->item(1)).center());
        QTRY_COMPARE_WITH_TIMEOUT(variables()->selectedFrame(), 1, kSlowMachine_ms);
        QCOMPARE(variables()->rowOf("t"), -1);
        QCOMPARE(value("a"), QStringLiteral("3"));

        e->setFocus();
        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F8, Qt::ControlModifier | Qt::ShiftModifier); // out
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 12, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("b"), QStringLiteral("9"), kSlowMachine_ms);
        QVERIFY(changed("b"));
        QCOMPARE(calls(), QStringList{QStringLiteral("main program, line 12")});
        checkAssemblyMarksThePc();

        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F8);
        QTRY_COMPARE_WITH_TIMEOUT(latest().vmState, ofs::vm::MachineState::Halted, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("x"), QStringLiteral("4.5"), kSlowMachine_ms);
        QVERIFY(changed("x"));
    }

    // F7 enters the program's own routines, not the library's: sqrt runs through.
    void stepIntoLineRunsThroughALibraryCall() {
        CodeEditor* e = typeProgram(kLibraryCall);
        QVERIFY(e);
        const int tabs = window_->editors()->count();
        e->setCursorPosition(2, 0);
        QTest::keyClick(e, Qt::Key_F9);
        QTest::keyClick(e, Qt::Key_F5);
        // Line 3 is the program's first: the execution line reads 3 as soon as it is loaded,
        // before the run reaches the breakpoint, and F7 while it runs does nothing.
        QTRY_COMPARE_WITH_TIMEOUT(latest().pauseReason, PauseReason::Breakpoint, kSlowMachine_ms);
        QCOMPARE(e->executionLine(), 3);
        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F7);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 4, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("x"), QStringLiteral("4"), kSlowMachine_ms);
        QCOMPARE(window_->editors()->count(), tabs); // math.asm was not opened
        QCOMPARE(window_->editors()->currentEditor(), e);
    }

    // The Call Stack view of the Registers dock names a PL/0 routine as the source does.
    void theCallStackViewNamesPl0Routines() {
        CodeEditor* e = typeProgram(kSquares);
        QVERIFY(e);
        e->setCursorPosition(5, 0);
        QTest::keyClick(e, Qt::Key_F9);
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 6, kSlowMachine_ms);
        auto* callStack = window_->session()->callStack();
        QTRY_COMPARE_WITH_TIMEOUT(callStack->rowCount(), 1, kSlowMachine_ms);
        QCOMPARE(callStack->data(callStack->index(0, 0), Qt::DisplayRole).toString(),
                 QStringLiteral("sq(n: integer): integer"));
    }

    void stepBackLineReturnsToThePreviousLineWithItsValues() {
        CodeEditor* e = typeProgram(kThreeLines, flightOptions());
        QVERIFY(e);
        e->setCursorPosition(3, 0);
        QTest::keyClick(e, Qt::Key_F9);
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_COMPARE_WITH_TIMEOUT(latest().pauseReason, PauseReason::Breakpoint, 20000);
        QCOMPARE(e->executionLine(), 4);
        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F8);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 5, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("b"), QStringLiteral("2"), kSlowMachine_ms);
        QTRY_VERIFY_WITH_TIMEOUT(window_->pl0Debug()->stepBackLineAction()->isEnabled(),
                                 kSlowMachine_ms);
        const auto before = latest().instructions;
        QTest::keyClick(e, Qt::Key_F8, Qt::ShiftModifier);
        QTRY_VERIFY_WITH_TIMEOUT(latest().instructions < before, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 4, kSlowMachine_ms);
        QCOMPARE(latest().registers.pc, *window_->session()->pl0Program()->addressOfSourceLine(4));
        QTRY_COMPARE_WITH_TIMEOUT(value("b"), QStringLiteral("0"), kSlowMachine_ms);
        QCOMPARE(value("a"), QStringLiteral("1"));
        QTest::keyClick(e, Qt::Key_F8, Qt::ShiftModifier);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 3, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("a"), QStringLiteral("0"), kSlowMachine_ms);
        // And forward again, as before.
        QVERIFY(lineStepsReady());
        QTest::keyClick(e, Qt::Key_F8);
        QTRY_COMPARE_WITH_TIMEOUT(e->executionLine(), 4, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("a"), QStringLiteral("1"), kSlowMachine_ms);
    }

    void completionOffersKeywordsBuiltinsAndTheProgramsNames() {
        CodeEditor* e = typeProgram(kSquares);
        QVERIFY(e);
        const QStringList s = e->completionsFor(QStringLiteral("s"));
        QVERIFY(s.contains(QStringLiteral("sq")));   // declared here
        QVERIFY(s.contains(QStringLiteral("sqrt"))); // built in
        QVERIFY(!s.contains(QStringLiteral("sub"))); // an assembly mnemonic
        QVERIFY(e->completionsFor(QStringLiteral("wh")).contains(QStringLiteral("while")));
        QVERIFY(e->completionsFor(QStringLiteral("")).contains(QStringLiteral("t"))); // a local
        // Typed: two letters offer the list, even in a line with a ';' before them.
        e->setCursorPosition(9, 9); // after "  a := 3;"
        QTest::keyClick(e, Qt::Key_Return);
        QTest::keyClicks(e, QStringLiteral("x := tr"));
        QTRY_VERIFY_WITH_TIMEOUT(e->isListActive(), kSlowMachine_ms);
        QCOMPARE(e->SendScintilla(QsciScintilla::SCI_AUTOCGETCURRENT), 0L);
        QTest::keyClick(e, Qt::Key_Tab); // takes "trunc"
        QVERIFY2(e->text(10).contains(QStringLiteral("x := trunc")), qPrintable(e->text()));
        // Not inside a comment.
        QTest::keyClicks(e, QStringLiteral("(b) { al"));
        QVERIFY(!e->isListActive());
    }

    void aPl0RecordingOpensInPl0Tabs() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("squares.ofsflight"));
        {
            CodeEditor* e = typeProgram(kSquares, flightOptions());
            QVERIFY(e);
            QVERIFY(window_->session()->runUntil(e, 1.0));
            QTRY_COMPARE_WITH_TIMEOUT(latest().pauseReason, PauseReason::TimeReached, 20000);
            QStringList messages;
            connect(window_->session(), &DebugSession::message, this,
                    [&](const QString& m) { messages << m; });
            window_->timeTravel()->saveFlight(path);
            QTRY_VERIFY_WITH_TIMEOUT(messages.join(' ').contains(QStringLiteral("Saved")), 20000);
            window_.reset();
        }
        window_ = std::make_unique<MainWindow>(flightOptions());
        window_->show();
        QVERIFY(window_->timeTravel()->openFlight(path));
        CodeEditor* e = window_->editors()->currentEditor();
        QVERIFY(e->isPl0());
        QVERIFY(e->program().ok());
        QTRY_COMPARE_WITH_TIMEOUT(latest().knownEnd_s, 1.0, 20000);
        QVERIFY(window_->session()->pl0Program());
        window_->session()->jumpToTime(1.0);
        QTRY_COMPARE_WITH_TIMEOUT(latest().t_s, 1.0, kSlowMachine_ms);
        QTRY_COMPARE_WITH_TIMEOUT(value("b"), QStringLiteral("9"), kSlowMachine_ms);
    }
};

QTEST_MAIN(TestPl0Debugging)
#include "test_pl0_debugging.moc"
