// SPDX-License-Identifier: GPL-3.0-or-later
// The editor as a user meets it: errors flagged while typing, hover help, completion, the
// breakpoint margin.
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/problems/problems_model.h"
#include "tests/ide/ide_test_support.h"
#include "tests/ide/modal_dialogs.h"

#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>

#include <QtTest>

using namespace ofs::ide;

class TestCodeEditor : public QObject {
    Q_OBJECT

    static bool indicatorAt(CodeEditor& e, int indicator, int position) {
        return e.SendScintilla(QsciScintillaBase::SCI_INDICATORVALUEAT, indicator, position) != 0;
    }

    // The window-relative centre of a line in the breakpoint margin.
    static QPoint breakpointMarginPoint(CodeEditor& e, int line) {
        const int x =
            e.marginWidth(CodeEditor::NumbersMargin) + e.marginWidth(CodeEditor::MarkersMargin) / 2;
        const int pos = e.positionAt(line, 1);
        const int y =
            static_cast<int>(e.SendScintilla(QsciScintillaBase::SCI_POINTYFROMPOSITION, 0, pos)) +
            e.textHeight(line - 1) / 2;
        return {x, y};
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void assemblyErrorShowsSquiggleMarkerAndProblemsEntry() {
        MainWindow window(test::vmWindowOptions());
        CodeEditor* e = window.editors()->newFile();
        e->setText(QStringLiteral("        set r1, 5\n        addd r1, r1\n        halt\n"));
        // Assembled as typed, after the debounce, without anyone asking.
        QVERIFY(e->assemblyPending());
        QTRY_VERIFY(!e->assemblyPending());
        QCOMPARE(e->program().errorCount(), 1);
        const ofs::vm::Diagnostic& d = e->program().diagnostics.front();
        QCOMPARE(d.line, 2);
        QVERIFY(indicatorAt(*e, CodeEditor::ErrorIndicator, e->positionAt(2, d.column)));
        QVERIFY(indicatorAt(*e, CodeEditor::ErrorIndicator, e->positionAt(2, d.endColumn - 1)));
        QVERIFY(!indicatorAt(*e, CodeEditor::ErrorIndicator, e->positionAt(1, 9)));
        QVERIFY(e->markersAtLine(1) & (1u << CodeEditor::ErrorMarker));
        QCOMPARE(window.problems()->rowCount(), 1);
        const QString message =
            window.problems()
                ->data(window.problems()->index(0, ProblemsModel::MessageColumn), Qt::DisplayRole)
                .toString();
        QVERIFY2(message.contains(QLatin1String("add")), qPrintable(message)); // the hint
        QCOMPARE(window.problems()
                     ->data(window.problems()->index(0, 0), ProblemsModel::LineRole)
                     .toInt(),
                 2);
        // The squiggle's tooltip is the message.
        QVERIFY(e->hoverTextAt(e->positionAt(2, d.column)).contains(QLatin1String("error")));
    }

    void fixingTheErrorClearsSquiggleAndProblems() {
        MainWindow window(test::vmWindowOptions());
        CodeEditor* e = window.editors()->newFile();
        e->setText(QStringLiteral("        addd r1, r1\n"));
        e->assembleNow();
        QCOMPARE(window.problems()->rowCount(), 1);
        e->setText(QStringLiteral("        add r1, r1\n"));
        QTRY_COMPARE(window.problems()->rowCount(), 0);
        QVERIFY(!indicatorAt(*e, CodeEditor::ErrorIndicator, e->positionAt(1, 9)));
        QVERIFY(!(e->markersAtLine(0) & (1u << CodeEditor::ErrorMarker)));
    }

    void hoverOnMnemonicShowsDescriptionAndOperands() {
        CodeEditor e;
        e.setText(QStringLiteral("        fld f0, r1\n"));
        const QString text = e.hoverTextAt(e.positionAt(1, 10));
        QVERIFY2(text.contains(QLatin1String("fld")), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("double at address")), qPrintable(text));
        // The operands carry the description's role letters: fD = double at address rA.
        QVERIFY2(text.contains(QLatin1String("fld</b> fD, rA")), qPrintable(text));
    }

    void hoverSignatureUsesTheDescriptionsRoleLetters() {
        CodeEditor e;
        e.setText(QStringLiteral("        fset f0, 0.5\n        st r0, r1\n"));
        const QString fset = e.hoverTextAt(e.positionAt(1, 10));
        QVERIFY2(fset.contains(QLatin1String("fset</b> fD, value")), qPrintable(fset));
        const QString st = e.hoverTextAt(e.positionAt(2, 10));
        QVERIFY2(st.contains(QLatin1String("st</b> rA, rS")), qPrintable(st));
    }

    void hoverOnTelemetryNameShowsAddressAndUnit() {
        CodeEditor e;
        e.setText(QStringLiteral("        set r3, TM_ALTITUDE\n"));
        const QString text = e.hoverTextAt(e.positionAt(1, 20));
        QVERIFY2(text.contains(QLatin1String("65440")), qPrintable(text));
        QVERIFY2(text.contains(QLatin1String("km")), qPrintable(text));
    }

    void completionListClosesWhenTheWordIsCompleteAndOnSave() {
        QTemporaryDir dir;
        EditorTabs tabs;
        tabs.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tabs));
        CodeEditor* e = tabs.newFile();
        e->setFocus();
        QTest::keyClicks(e, QStringLiteral("fs"));
        QVERIFY(e->isListActive());
        QTest::keyClick(e, Qt::Key_E);
        QVERIFY(e->isListActive()); // "fse" could still become "fset"
        QTest::keyClick(e, Qt::Key_T);
        QVERIFY(!e->isListActive()); // "fset" is complete

        QTest::keyClicks(e, QStringLiteral(" f0"));
        QTest::keyClick(e, Qt::Key_Return);
        QTest::keyClicks(e, QStringLiteral("fs"));
        QVERIFY(e->isListActive());
        QSignalSpy saved(&tabs, &EditorTabs::fileSaved);
        QVERIFY(tabs.saveAs(e, dir.filePath(QStringLiteral("x.asm"))));
        QVERIFY(!e->isListActive());
        QCOMPARE(saved.count(), 1);
    }

    void enterAfterACompleteRegisterEndsTheLine() {
        // "f1" is whole although f10…f15 start with it: no list, and Enter is a new line, never
        // "f10" with the next line joined on.
        EditorTabs tabs;
        tabs.show();
        QVERIFY(QTest::qWaitForWindowExposed(&tabs));
        CodeEditor* e = tabs.newFile();
        e->setText(QStringLiteral("\n        halt\n"));
        e->setCursorPosition(0, 0);
        e->setFocus();
        QTest::keyClicks(e, QStringLiteral("        fcmp f0, f1"));
        QVERIFY(!e->isListActive());
        QTest::keyClick(e, Qt::Key_Return);
        QCOMPARE(e->text(0), QStringLiteral("        fcmp f0, f1\n"));
        QCOMPARE(e->lines(), 4);
        QCOMPARE(e->text(2), QStringLiteral("        halt\n"));

        // Asked for with Ctrl+Space, the list offers the longer names; Enter still ends the line.
        e->setText(QString());
        QTest::keyClicks(e, QStringLiteral("        fmov f2, f1"));
        QTest::keyClick(e, Qt::Key_Space, Qt::ControlModifier);
        QVERIFY(e->isListActive());
        QTest::keyClick(e, Qt::Key_Return);
        QCOMPARE(e->text(0), QStringLiteral("        fmov f2, f1\n"));
        QCOMPARE(e->lines(), 2);

        // A mnemonic typed whole closes the list it had opened.
        e->setText(QString());
        QTest::keyClicks(e, QStringLiteral("fcm"));
        QVERIFY(e->isListActive());
        QTest::keyClick(e, Qt::Key_P);
        QVERIFY(!e->isListActive());
        QTest::keyClick(e, Qt::Key_Return);
        QCOMPARE(e->text(0), QStringLiteral("fcmp\n"));
    }

    void completionOffersMnemonicsLabelsAndPredefinedNames() {
        CodeEditor e;
        e.setText(QStringLiteral("liftoff: halt\n"));
        e.assembleNow();
        QVERIFY(e.completionsFor(QStringLiteral("fs")).contains(QStringLiteral("fset")));
        QVERIFY(e.completionsFor(QStringLiteral("fs")).contains(QStringLiteral("fst")));
        QVERIFY(e.completionsFor(QStringLiteral("TM_AL")).contains(QStringLiteral("TM_ALTITUDE")));
        QVERIFY(e.completionsFor(QStringLiteral("lif")).contains(QStringLiteral("liftoff")));
        QVERIFY(e.completionsFor(QStringLiteral("r1")).contains(QStringLiteral("r15")));
        QVERIFY(e.completionsFor(QStringLiteral("CMD_T")).contains(QStringLiteral("CMD_THRUST")));
    }

    void keysThatWouldSilentlyChangeTheTextDoNothing() {
        // Ctrl+L (cut the line), Ctrl+T (swap lines), Ctrl+U / Ctrl+Shift+U (case), and the
        // line-part deletions: Scintilla's defaults, shown in no menu.
        CodeEditor e;
        e.show();
        QVERIFY(QTest::qWaitForWindowExposed(&e));
        const QString text = QStringLiteral("        set r0, 1\n        halt\n");
        e.setText(text);
        e.setCursorPosition(0, 10);
        e.setSelection(0, 8, 0, 11);
        const std::pair<Qt::Key, Qt::KeyboardModifiers> keys[] = {
            {Qt::Key_L, Qt::ControlModifier},
            {Qt::Key_L, Qt::ControlModifier | Qt::ShiftModifier},
            {Qt::Key_T, Qt::ControlModifier},
            {Qt::Key_U, Qt::ControlModifier},
            {Qt::Key_U, Qt::ControlModifier | Qt::ShiftModifier},
            {Qt::Key_Backspace, Qt::ControlModifier | Qt::ShiftModifier},
            {Qt::Key_Delete, Qt::ControlModifier | Qt::ShiftModifier},
        };
        for (const auto& [key, modifiers] : keys) {
            QTest::keyClick(&e, key, modifiers);
            QCOMPARE(e.text(), text);
        }
        // Typing still types.
        e.setCursorPosition(1, 12);
        QTest::keyClicks(&e, QStringLiteral(" ; done"));
        QVERIFY(e.text().contains(QStringLiteral("halt ; done")));
    }

    // A PL/0 string is drawn in the string colour; the same quotes inside a comment are not.
    void pl0StringsAreColouredAndCommentsAreNot() {
        CodeEditor e;
        e.setPl0(true);
        e.resize(600, 300);
        e.show();
        QVERIFY(QTest::qWaitForWindowExposed(&e));
        e.setFocus();
        QTest::keyClicks(&e,
                         QStringLiteral("begin { \"not\" } print(\"x is \\\"one\\\"\", 1) end."));
        // Coloured when the tab compiles, as the typing pauses.
        QTRY_VERIFY_WITH_TIMEOUT(e.pl0Program() && e.program().ok(), 5000);
        const auto coloured = [&](const QString& inside) {
            const int at = static_cast<int>(e.text().toUtf8().indexOf(inside.toUtf8()));
            return e.SendScintilla(QsciScintillaBase::SCI_INDICATORVALUEAT,
                                   CodeEditor::StringIndicator, at) != 0;
        };
        QVERIFY(coloured(QStringLiteral("x is")));
        QVERIFY(coloured(QStringLiteral("one"))); // past the escaped quote: still the string
        QVERIFY(!coloured(QStringLiteral("not")));
        QVERIFY(!coloured(QStringLiteral("print")));
        QVERIFY(!coloured(QStringLiteral(", 1")));
        // An assembly tab has no PL/0 strings.
        e.setPl0(false);
        e.assembleNow();
        QVERIFY(!coloured(QStringLiteral("x is")));
    }

    void marginClickTogglesBreakpoint() {
        CodeEditor e;
        e.resize(600, 300);
        e.setText(QStringLiteral("        set r1, 1\n        set r2, 2\n        halt\n"));
        e.show();
        QVERIFY(QTest::qWaitForWindowExposed(&e));
        QSignalSpy changed(&e, &CodeEditor::breakpointsChanged);
        QTest::mouseClick(e.viewport(), Qt::LeftButton, {}, breakpointMarginPoint(e, 2));
        QCOMPARE(e.breakpointLines(), QList<int>{2});
        QCOMPARE(changed.count(), 1);
        QTest::mouseClick(e.viewport(), Qt::LeftButton, {}, breakpointMarginPoint(e, 2));
        QVERIFY(e.breakpointLines().isEmpty());
    }

    void marginRightClickEditsTheConditionAndNothingElse() {
        CodeEditor e;
        e.resize(600, 300);
        e.setText(QStringLiteral("        set r1, 1\n        set r2, 2\n        halt\n"));
        e.show();
        QVERIFY(QTest::qWaitForWindowExposed(&e));
        e.assembleNow();
        const QString before = e.text();
        const auto answered = test::answerNextDialog([](QWidget* dialog) {
            QVERIFY(qobject_cast<QInputDialog*>(dialog));
            QTest::keyClicks(dialog->focusWidget(), QStringLiteral("r1 == 1"));
            QTest::keyClick(dialog->focusWidget(), Qt::Key_Return);
        });
        // Through the window system, as a mouse does it: the press becomes a context menu event.
        const QPoint at = e.viewport()->mapTo(&e, breakpointMarginPoint(e, 2));
        QTest::mouseClick(e.windowHandle(), Qt::RightButton, {}, at);
        QTRY_VERIFY(*answered);
        QCOMPARE(e.breakpointCondition(2), QStringLiteral("r1 == 1"));
        QCOMPARE(e.text(), before); // what was typed went to the dialog
        QTest::qWait(50);
        QVERIFY(!QApplication::activePopupWidget()); // no text menu after the dialog
    }

    void aConditionWithAnErrorComesBackWithTheTextKept() {
        CodeEditor e;
        e.resize(600, 300);
        e.setText(QStringLiteral("        set r1, 1\n        halt\n"));
        e.show();
        QVERIFY(QTest::qWaitForWindowExposed(&e));
        e.assembleNow();
        QString secondLabel, secondText;
        auto second = std::make_shared<std::shared_ptr<bool>>();
        const auto first = test::answerNextDialog([&](QWidget* dialog) {
            QTest::keyClicks(dialog->focusWidget(), QStringLiteral("r1 == == 2"));
            *second = test::answerNextDialog([&](QWidget* again) {
                for (QLabel* l : again->findChildren<QLabel*>())
                    secondLabel += l->text();
                const auto* field = again->findChild<QLineEdit*>();
                secondText = field ? field->text() : QString();
                QTest::keyClick(again->focusWidget(), Qt::Key_A, Qt::ControlModifier);
                QTest::keyClicks(again->focusWidget(), QStringLiteral("r1 == 2"));
                QTest::keyClick(again->focusWidget(), Qt::Key_Return);
            });
            QTest::keyClick(dialog->focusWidget(), Qt::Key_Return);
        });
        QTest::mouseClick(e.windowHandle(), Qt::RightButton, {},
                          e.viewport()->mapTo(&e, breakpointMarginPoint(e, 1)));
        QTRY_VERIFY(*first);
        QTRY_VERIFY(*second && **second);
        QCOMPARE(secondText, QStringLiteral("r1 == == 2"));
        QVERIFY2(secondLabel.contains(QLatin1String("Error")), qPrintable(secondLabel));
        QTRY_COMPARE(e.breakpointCondition(1), QStringLiteral("r1 == 2"));
    }

    void breakpointsFollowTheirLineWhenTextIsInserted() {
        CodeEditor e;
        e.setText(QStringLiteral("        set r1, 1\n        halt\n"));
        e.setBreakpoint(2, true);
        e.insertAt(QStringLiteral("; a comment\n"), 0, 0);
        QCOMPARE(e.breakpointLines(), QList<int>{3});
    }

    void executionLineShowsArrowAndTint() {
        CodeEditor e;
        e.setText(QStringLiteral("        set r1, 1\n        halt\n"));
        e.setExecutionLine(2);
        QVERIFY(e.markersAtLine(1) & (1u << CodeEditor::ExecutionArrowMarker));
        QVERIFY(e.markersAtLine(1) & (1u << CodeEditor::ExecutionLineMarker));
        e.setExecutionLine(0);
        QCOMPARE(e.markersAtLine(1) & (1u << CodeEditor::ExecutionArrowMarker), 0u);
    }
};

QTEST_MAIN(TestCodeEditor)
#include "test_code_editor.moc"
