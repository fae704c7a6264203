// SPDX-License-Identifier: GPL-3.0-or-later
// Indentation as a user types it, key by key in a real editor: Return keeps the indent (Flight
// PL/0 opens one level after `begin`, `do`, `then`, `else`; assembly indents after a label),
// leading whitespace typed or pasted on a new line replaces its automatic indent instead of
// adding to it, and `end`, `begin` or a label typed at a line's start moves to its place.
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "tests/ide/ide_test_support.h"

#include <QClipboard>
#include <QGuiApplication>
#include <QtTest>

using namespace ofs::ide;

class TestAutoIndent : public QObject {
    Q_OBJECT

    std::unique_ptr<EditorTabs> tabs_;

    CodeEditor* freshEditor(bool pl0) {
        tabs_ = std::make_unique<EditorTabs>();
        tabs_->show();
        if (!QTest::qWaitForWindowExposed(tabs_.get())) return nullptr;
        CodeEditor* e = tabs_->newFile();
        e->setPl0(pl0);
        e->setFocus();
        return e;
    }

    // Each line typed as it stands, then Return; a list that completion offers is closed first
    // so that Return ends the line.
    static void typeLines(CodeEditor* e, const QStringList& lines) {
        for (const QString& line : lines) {
            QTest::keyClicks(e, line);
            if (e->isListActive()) e->cancelList();
            QTest::keyClick(e, Qt::Key_Return);
        }
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void pl0BlocksIndentOneLevelAndEndReturnsToItsBegin() {
        // climb.pl0's procedure typed with no indentation of its own: the editor gives the
        // shipped program's (Backspace takes the declarations' level back off before `begin`).
        CodeEditor* e = freshEditor(true);
        QVERIFY(e);
        typeLines(e, {QStringLiteral("procedure burnTo(ceiling: real);"),
                      QStringLiteral("  var h: real;")});
        QTest::keyClick(e, Qt::Key_Backspace);
        typeLines(e, {QStringLiteral("begin"), QStringLiteral("h := altitude;"),
                      QStringLiteral("while h < ceiling do"), QStringLiteral("begin"),
                      QStringLiteral("thrust(throttle(h));"),
                      QStringLiteral("wait until altitude >= h + 1;"),
                      QStringLiteral("h := altitude;"), QStringLiteral("steps := steps + 1"),
                      QStringLiteral("end;"), QStringLiteral("thrust(0)"), QStringLiteral("end;")});
        QCOMPARE(e->text(), QStringLiteral("procedure burnTo(ceiling: real);\n"
                                           "  var h: real;\n"
                                           "begin\n"
                                           "  h := altitude;\n"
                                           "  while h < ceiling do\n"
                                           "  begin\n"
                                           "    thrust(throttle(h));\n"
                                           "    wait until altitude >= h + 1;\n"
                                           "    h := altitude;\n"
                                           "    steps := steps + 1\n"
                                           "  end;\n"
                                           "  thrust(0)\n"
                                           "end;\n"));
    }

    void pl0DoBeginIsOneLevelAndALoneStatementEndsItsIndent() {
        CodeEditor* e = freshEditor(true);
        QVERIFY(e);
        typeLines(e, {QStringLiteral("begin"), QStringLiteral("while n < 10 do begin"),
                      QStringLiteral("n := n + 1"), QStringLiteral("end;"),
                      QStringLiteral("if altitude > 50 then"), QStringLiteral("thrust(0.25)"),
                      QStringLiteral("else"), QStringLiteral("thrust(0.3);"),
                      QStringLiteral("ending := 1;"), // a name that starts like `end` stays
                      QStringLiteral("halt"), QStringLiteral("END.")});
        QCOMPARE(e->text(), QStringLiteral("begin\n"
                                           "  while n < 10 do begin\n"
                                           "    n := n + 1\n"
                                           "  end;\n"
                                           "  if altitude > 50 then\n"
                                           "    thrust(0.25)\n"
                                           "  else\n"
                                           "    thrust(0.3);\n"
                                           "  ending := 1;\n"
                                           "  halt\n"
                                           "END.\n"));
    }

    void typedIndentReplacesTheAutomaticOneInsteadOfAddingToIt() {
        // Lines typed with their own indentation (as when copying a program by hand) come out
        // as typed, not as a staircase.
        CodeEditor* e = freshEditor(true);
        QVERIFY(e);
        typeLines(e, {QStringLiteral("begin"), QStringLiteral("  a := 1;"),
                      QStringLiteral("  while a < 3 do"), QStringLiteral("      a := a + 1;"),
                      QStringLiteral("  b := a"), QStringLiteral("end.")});
        QCOMPARE(e->text(), QStringLiteral("begin\n"
                                           "  a := 1;\n"
                                           "  while a < 3 do\n"
                                           "      a := a + 1;\n"
                                           "  b := a\n"
                                           "end.\n"));
        // Spaces typed after some text on the line are text, and a blank line keeps no blanks.
        e->setText(QString());
        typeLines(e, {QStringLiteral("begin"), QString(), QStringLiteral("x  :=  1")});
        QCOMPARE(e->text(), QStringLiteral("begin\n\n  x  :=  1\n  "));
    }

    void assemblyIndentsAfterALabelAndTabOrPasteReplacesTheIndent() {
        CodeEditor* e = freshEditor(false);
        QVERIFY(e);
        typeLines(e, {QStringLiteral("; count up"), QStringLiteral("start:"),
                      QStringLiteral("set r0, 1"), QStringLiteral("loop:"), // moves to column 0
                      QStringLiteral("add r0, r0")});
        // Tab on the new, automatically indented line is the indent, not eight more.
        QTest::keyClick(e, Qt::Key_Tab);
        typeLines(e, {QStringLiteral("jmp loop")});
        // Pasting an indented line there keeps the pasted indent alone.
        QGuiApplication::clipboard()->setText(QStringLiteral("        halt"));
        QTest::keyClick(e, Qt::Key_V, Qt::ControlModifier);
        QCOMPARE(e->text(), QStringLiteral("; count up\n"
                                           "start:\n"
                                           "        set r0, 1\n"
                                           "loop:\n"
                                           "        add r0, r0\n"
                                           "        jmp loop\n"
                                           "        halt"));
        e->assembleNow();
        QVERIFY(e->program().ok());
        // Undo takes the paste and the dropped indent back together.
        QTest::keyClick(e, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(e->text().endsWith(QLatin1String("jmp loop\n        ")));
    }
};

QTEST_MAIN(TestAutoIndent)
#include "test_auto_indent.moc"
