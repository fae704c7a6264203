// SPDX-License-Identifier: GPL-3.0-or-later
// Thrust above what the rocket gives, in the IDE: warned about before the flight (the Problems
// dock and the editor, from the scenario's rocket), and once the flight clamped it, the cmd's
// line marked with what was flown.
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/commands/log_model.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/sim/sim_controller.h"
#include "tests/ide/ide_test_support.h"

#include <QTableView>
#include <QtTest>

using namespace ofs::ide;

namespace {

// The program: 30 MN asked of the earth preset's 0.5 MN engine.
const QString kOverLimit = QStringLiteral("        set r1, CMD_THRUST\n"
                                          "        fset f2, 30.0\n"
                                          "        cmd r1, f2\n"
                                          "wait:   jmp wait\n");

bool hasMarker(CodeEditor* e, int line, int marker) {
    return (e->markersAtLine(line - 1) & (1u << marker)) != 0;
}

} // namespace

class TestThrustWarnings : public QObject {
    Q_OBJECT

    static MainWindow::Options flightOptions() {
        auto options = test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(QStringLiteral("earth")); };
        return options;
    }

private slots:
    void initTestCase() { test::isolateSettings(); }

    void aConstantThrustAboveTheMaximumIsWarnedBeforeTheFlight() {
        MainWindow w(flightOptions());
        w.resize(1280, 800);
        QVERIFY(test::showActive(w));
        CodeEditor* e = w.editors()->newFile();
        e->setText(kOverLimit);
        // The scenario's limit comes with the simulation's first word.
        QTRY_COMPARE(e->thrustLimit_N(), 0.5e6);
        e->assembleNow();
        QVERIFY(e->program().ok());
        QCOMPARE(e->program().diagnostics.size(), std::size_t{1});
        const ofs::vm::Diagnostic& d = e->program().diagnostics[0];
        QCOMPARE(d.severity, ofs::vm::Diagnostic::Severity::Warning);
        QCOMPARE(d.line, 3);
        QVERIFY(QString::fromStdString(d.message).startsWith(
            QStringLiteral("thrust 30 MN is above the rocket's maximum of 0.5 MN")));
        QVERIFY(hasMarker(e, 3, CodeEditor::WarningMarker));
        QVERIFY(!hasMarker(e, 2, CodeEditor::WarningMarker));
        // The Problems dock lists it.
        QTableView* problems = w.problemsDock()->view();
        QTRY_COMPARE(problems->model()->rowCount(), 1);
        bool listed = false;
        for (int c = 0; c < problems->model()->columnCount(); ++c)
            listed |= problems->model()->index(0, c).data().toString().contains(
                QLatin1String("above the rocket's maximum"));
        QVERIFY(listed);
        // Within the limit: no warning.
        e->setText(QString(kOverLimit).replace(QStringLiteral("30.0"), QStringLiteral("0.4")));
        e->assembleNow();
        QVERIFY(e->program().diagnostics.empty());
    }

    void aClampedCommandMarksItsCmdLineWhenTheFlightDeliversIt() {
        MainWindow w(flightOptions());
        w.resize(1280, 800);
        QVERIFY(test::showActive(w));
        CodeEditor* e = w.editors()->newFile();
        e->setText(kOverLimit);
        e->assembleNow();
        QVERIFY(e->runtimeWarningLines().isEmpty());
        e->setFocus();
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_VERIFY_WITH_TIMEOUT(e->runtimeWarningLines() == QList<int>{3}, 10000);
        QCOMPARE(e->runtimeWarning(3), QStringLiteral("thrust 30 MN clamped to 0.5 MN"));
        QVERIFY(hasMarker(e, 3, CodeEditor::RuntimeWarningMarker));
        QCOMPARE(e->annotation(2), QStringLiteral("thrust 30 MN clamped to 0.5 MN"));
        QVERIFY(e->hoverTextAt(e->positionAt(3, 10))
                    .startsWith(QStringLiteral("thrust 30 MN clamped to 0.5 MN")));
        // The command log says so too.
        LogModel* commands = w.session()->commands();
        QTRY_VERIFY(commands->rowCount() >= 1);
        QVERIFY2(commands->text(commands->rowCount() - 1)
                     .endsWith(QStringLiteral("change of the thrust magnitude: 30.000000 MN "
                                              "(clamped to 0.500000 MN, the rocket's maximum)")),
                 qPrintable(commands->text(commands->rowCount() - 1)));
        // Stop (Shift+F5): back on the pad, the flight's marks go.
        QTest::keyClick(e, Qt::Key_F5, Qt::ShiftModifier);
        QTRY_VERIFY(e->runtimeWarningLines().isEmpty());
        QVERIFY(!hasMarker(e, 3, CodeEditor::RuntimeWarningMarker));
        QVERIFY(e->annotation(2).isEmpty());
    }
};

QTEST_MAIN(TestThrustWarnings)
#include "test_thrust_warnings.moc"
