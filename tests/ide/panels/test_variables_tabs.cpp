// SPDX-License-Identifier: GPL-3.0-or-later
// The Variables dock as tabs change under it: a .pl0 and an .asm from programs/ open, the tabs
// switched with Ctrl+Tab and clicks on the tab bar. With nothing debugged the dock speaks of the
// current tab (an assembly tab has no PL/0 variables); once the PL/0 program runs, its
// variables stay, and another current tab gets a note saying whose they are.
#include "ide/debugger/debug_session.h"
#include "ide/debugger/pl0_debug_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/variables/variables_dock.h"
#include "ide/panels/variables/variables_model.h"
#include "tests/ide/ide_test_support.h"

#include <QLabel>
#include <QTabBar>
#include <QtTest>

using namespace ofs::ide;

class TestVariablesTabs : public QObject {
    Q_OBJECT

    static void clickTab(EditorTabs* tabs, CodeEditor* e) {
        QTabBar* bar = tabs->tabBar();
        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(tabs->indexOf(e)).center());
    }

    static QString note(MainWindow& w) {
        auto* label =
            w.pl0Debug()->variablesDock()->findChild<QLabel*>(QStringLiteral("variablesNote"));
        return label && label->isVisibleTo(w.pl0Debug()->variablesDock()) ? label->text()
                                                                          : QString();
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void theDockSaysWhoseVariablesItShowsAsTabsChange() {
        MainWindow w(test::vmWindowOptions());
        w.resize(1280, 800);
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        CodeEditor* pl0 = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/climb.pl0"));
        CodeEditor* asm_ = w.openFile(QStringLiteral(OFS_SOURCE_DIR "/programs/leo2.asm"));
        QVERIFY(pl0 && asm_);
        EditorTabs* tabs = w.editors();
        VariablesModel* vars = w.session()->variables();
        QCOMPARE(tabs->currentEditor(), asm_);

        // Nothing debugged: the dock follows the current tab.
        QCOMPARE(vars->rowCount(), 0);
        QVERIFY2(note(w).contains(QLatin1String("leo2.asm is assembly")) &&
                     note(w).contains(QLatin1String("no Flight PL/0 variables")),
                 qPrintable(note(w)));
        clickTab(tabs, pl0);
        QCOMPARE(tabs->currentEditor(), pl0);
        QVERIFY2(note(w).contains(QLatin1String("Start climb.pl0 (F5)")), qPrintable(note(w)));

        // climb.pl0 runs: its variables, no note.
        pl0->setFocus();
        QTest::keyClick(pl0, Qt::Key_F5);
        QTRY_VERIFY(vars->rowOf(QStringLiteral("steps")) >= 0);
        QVERIFY(vars->rowOf(QStringLiteral("top")) >= 0);
        QCOMPARE(note(w), QString());

        // Ctrl+Tab to leo2.asm: still the debugged program's variables, labelled as such.
        QTest::keyClick(pl0, Qt::Key_Tab, Qt::ControlModifier);
        QCOMPARE(tabs->currentEditor(), asm_);
        QVERIFY(vars->rowOf(QStringLiteral("steps")) >= 0);
        QVERIFY2(note(w).contains(QLatin1String("Variables of climb.pl0, the program being "
                                                "debugged (the current tab is leo2.asm)")),
                 qPrintable(note(w)));

        // Back with a click on its tab: no note again.
        clickTab(tabs, pl0);
        QCOMPARE(tabs->currentEditor(), pl0);
        QCOMPARE(note(w), QString());
        QVERIFY(vars->rowOf(QStringLiteral("steps")) >= 0);
    }
};

QTEST_MAIN(TestVariablesTabs)
#include "test_variables_tabs.moc"
