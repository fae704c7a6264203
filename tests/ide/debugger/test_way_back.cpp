// SPDX-License-Identifier: GPL-3.0-or-later
// Stepping into a library routine shows the library's tab; the bar above the tabs says where
// execution is and where it was called from, and its button leads back to the student's tab.
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/way_back_bar.h"
#include "ide/main_window.h"
#include "tests/ide/ide_test_support.h"

#include <QFile>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

using namespace ofs::ide;

class TestWayBack : public QObject {
    Q_OBJECT

    // main.asm in `dir`: a call of the shipped math library's `abs`.
    static bool writeMainCallingAbs(const QTemporaryDir& dir) {
        QFile f(dir.filePath(QStringLiteral("main.asm")));
        return f.open(QIODevice::WriteOnly) &&
               f.write("        fset f0, -2.0\n"
                       "        call abs\n"
                       "        halt\n"
                       "        include \"math.asm\"\n") > 0; // from the shipped library
    }

    // F11, as the user presses it, until execution is inside `abs`, in math.asm's tab.
    static void stepIntoTheLibrary(EditorTabs* tabs, CodeEditor* main) {
        for (int i = 0; i < 4 && tabs->currentEditor() == main; ++i) {
            main->setFocus();
            QTest::keyClick(main, Qt::Key_F11);
            QTest::qWait(200);
        }
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void steppingIntoTheLibraryOffersTheWayBackToTheProgramsTab() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(writeMainCallingAbs(dir));
        MainWindow w(test::vmWindowOptions());
        w.resize(1280, 800);
        QVERIFY(test::showActive(w));
        CodeEditor* main = w.editors()->openFile(dir.filePath(QStringLiteral("main.asm")));
        QVERIFY(main);
        main->assembleNow();
        QVERIFY(main->program().ok());
        auto* bar = w.findChild<WayBackBar*>(QStringLiteral("wayBackBar"));
        auto* back = w.findChild<QPushButton*>(QStringLiteral("wayBackButton"));
        QVERIFY(bar && back);
        QVERIFY(!bar->isVisible());

        EditorTabs* tabs = w.editors();
        stepIntoTheLibrary(tabs, main);
        QTRY_VERIFY(tabs->currentEditor() != main);
        CodeEditor* math = tabs->currentEditor();
        QCOMPARE(QFileInfo(math->filePath()).fileName(), QStringLiteral("math.asm"));
        QTRY_VERIFY(bar->isVisible());
        QCOMPARE(bar->text(), QStringLiteral("In math.asm, called from main.asm line 2"));
        QCOMPARE(back->text(), QStringLiteral("Back to main.asm"));

        // The click leads back; execution stays in math.asm (its arrow too), the program is
        // the same.
        QTest::mouseClick(back, Qt::LeftButton);
        QCOMPARE(tabs->currentEditor(), main);
        QVERIFY(!bar->isVisible());
        QVERIFY(math->executionLine() > 0);
        QCOMPARE(w.session()->editor(), main);
    }

    // Back in the program's own tab (the routine returned), nothing is offered.
    void returningFromTheLibraryHidesTheBar() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(writeMainCallingAbs(dir));
        MainWindow w(test::vmWindowOptions());
        w.resize(1280, 800);
        QVERIFY(test::showActive(w));
        CodeEditor* main = w.editors()->openFile(dir.filePath(QStringLiteral("main.asm")));
        QVERIFY(main);
        auto* bar = w.findChild<WayBackBar*>(QStringLiteral("wayBackBar"));
        QVERIFY(bar);
        EditorTabs* tabs = w.editors();
        stepIntoTheLibrary(tabs, main);
        QTRY_VERIFY(bar->isVisible());
        tabs->currentEditor()->setFocus();
        // Ctrl+Shift+F11 steps out: back in main.asm, the bar goes.
        QTest::keyClick(tabs->currentEditor(), Qt::Key_F11,
                        Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_COMPARE(tabs->currentEditor(), main);
        QTRY_VERIFY(!bar->isVisible());
    }
};

QTEST_MAIN(TestWayBack)
#include "test_way_back.moc"
