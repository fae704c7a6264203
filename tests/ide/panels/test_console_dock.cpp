// SPDX-License-Identifier: GPL-3.0-or-later
// The Console dock as a user meets it: a program that prints, run with F5 and paused with F6;
// the dock lists each line with its time; stepping back in time (Shift+F10) takes away the
// lines not yet printed at that moment, flying on brings them back; Stop (Shift+F5) clears it.
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/console/console_dock.h"
#include "ide/panels/console/console_model.h"
#include "tests/ide/ide_test_support.h"

#include <QAction>
#include <QApplication>
#include <QTableView>
#include <QtTest>

using namespace ofs::ide;

namespace {

// "hello" at once, then "tick N" every 100 ms of simulated time, N from 1.
constexpr const char* kTicker = R"(        set r0, hello
        out r0
        set r0, TM_TIMESTAMP
        fset f1, 100.0
        fset f2, 100.0
        set r3, 1
        set r4, 1
wait:   fld f0, r0
        fcmp f0, f1
        jc wait
        fadd f1, f2
        set r5, word
        out r5
        outi r3
        set r5, newline
        out r5
        add r3, r4
        jmp wait
hello:  db "hello\n"
word:   db "tick "
newline: db "\n"
)";

QWidget* focused() {
    if (!QApplication::focusWidget())
        for (QWidget* top : QApplication::topLevelWidgets())
            if (qobject_cast<MainWindow*>(top) && top->isVisible()) {
                top->activateWindow();
                (void)QTest::qWaitForWindowActive(top, 1000);
            }
    return QApplication::focusWidget();
}
void press(Qt::Key key, Qt::KeyboardModifiers modifiers = {}) {
    QTest::keyClick(focused(), key, modifiers);
}

QString cell(const QTableView* view, int row, int column) {
    return view->model()->index(row, column).data().toString();
}

} // namespace

class TestConsoleDock : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { ofs::ide::test::isolateSettings(); }

    void theDockListsTheLinesAndRewindsWithTime() {
        MainWindow w(ofs::ide::test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        ConsoleDock* dock = w.consoleDock();
        QVERIFY(dock);
        QCOMPARE(dock->objectName(), QStringLiteral("consoleDock"));
        QVERIFY(w.docks().contains(dock)); // in the View menu with the others
        QTableView* view = dock->view();
        QCOMPARE(view->model()->rowCount(), 0);

        CodeEditor* e = w.editors()->newFile();
        e->setText(QString::fromLatin1(kTicker));
        e->setFocus();
        press(Qt::Key_F5); // Run
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().t_s > 0.65, 20000);
        press(Qt::Key_F6); // Pause
        QTRY_COMPARE(w.session()->latest().runState, RunState::Paused);
        const SimSnapshot paused = w.session()->latest();
        const int lines = static_cast<int>(paused.consoleLines);
        QVERIFY(lines >= 7); // hello, tick 1 … tick 6 at least
        QTRY_COMPARE(view->model()->rowCount(), lines);
        QCOMPARE(cell(view, 0, ConsoleModel::Time), QStringLiteral("T+0.000"));
        QCOMPARE(cell(view, 0, ConsoleModel::Text), QStringLiteral("hello"));
        QCOMPARE(cell(view, 3, ConsoleModel::Time), QStringLiteral("T+0.300"));
        QCOMPARE(cell(view, 3, ConsoleModel::Text), QStringLiteral("tick 3"));
        QCOMPARE(cell(view, lines - 1, ConsoleModel::Text),
                 QStringLiteral("tick %1").arg(lines - 1));

        // Back in time, tick by tick, to before the last line was printed: it goes.
        const double lastLine_s = 0.1 * (lines - 1);
        e->setFocus();
        int guard = 0;
        while (w.session()->latest().t_s >= lastLine_s - 1e-9 && guard++ < 60) {
            const std::uint64_t serial = w.session()->latest().serial;
            press(Qt::Key_F10, Qt::ShiftModifier); // Step Back Tick
            QTRY_VERIFY(w.session()->latest().serial > serial);
        }
        QVERIFY(w.session()->latest().t_s < lastLine_s);
        QCOMPARE(w.session()->latest().pauseReason, PauseReason::Travelled);
        QTRY_COMPARE(view->model()->rowCount(), lines - 1);
        for (int row = 0; row < view->model()->rowCount(); ++row) {
            const double t = cell(view, row, ConsoleModel::Time).mid(2).toDouble();
            QVERIFY(t <= w.session()->latest().t_s + 1e-9);
        }

        // A step forward over that tick prints it again.
        while (view->model()->rowCount() < lines && guard++ < 120) {
            const std::uint64_t serial = w.session()->latest().serial;
            press(Qt::Key_F10); // Step Tick
            QTRY_VERIFY(w.session()->latest().serial > serial);
        }
        QCOMPARE(view->model()->rowCount(), lines);
        QCOMPARE(cell(view, lines - 1, ConsoleModel::Text),
                 QStringLiteral("tick %1").arg(lines - 1));

        // Stop resets the flight: the console is empty.
        press(Qt::Key_F5, Qt::ShiftModifier);
        QTRY_COMPARE(w.session()->latest().runState, RunState::Stopped);
        QTRY_COMPARE(view->model()->rowCount(), 0);
        QCOMPARE(dock->windowTitle(), QStringLiteral("Console"));
        QCOMPARE(dock->toggleViewAction()->text(), QStringLiteral("Console"));
    }

    void aLineNotEndedYetIsShownLastAndControlBytesAreEscaped() {
        MainWindow w(ofs::ide::test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("        set r0, t\n        out r0\n        set r1, -5\n"
                                  "        outi r1\nidle:   jmp idle\n"
                                  "t:      db \"bell\\x07\\nnum \"\n"));
        e->setFocus();
        press(Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(w.session()->latest().t_s > 0.1, 20000);
        press(Qt::Key_F6);
        QTRY_COMPARE(w.session()->latest().runState, RunState::Paused);
        QTableView* view = w.consoleDock()->view();
        QTRY_COMPARE(view->model()->rowCount(), 2);
        QCOMPARE(cell(view, 0, ConsoleModel::Text), QStringLiteral("bell\\x07"));
        QCOMPARE(cell(view, 1, ConsoleModel::Text), QStringLiteral("num -5"));
        QVERIFY(w.consoleDock()->model()->unfinished(1));
        QVERIFY(
            view->model()->index(1, ConsoleModel::Text).data(Qt::FontRole).value<QFont>().italic());
    }
};

QTEST_MAIN(TestConsoleDock)
#include "test_console_dock.moc"
