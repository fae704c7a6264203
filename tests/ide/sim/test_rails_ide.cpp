// SPDX-License-Identifier: GPL-3.0-or-later
// Time on rails in the IDE: the status bar says the program sleeps and until when, the warp
// says the rails' and what it achieves, and the rails warp box makes a long sleep short.
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/sim/sim_snapshot.h"
#include "ide/status_fields.h"
#include "tests/ide/ide_test_support.h"

#include <QComboBox>
#include <QtTest>

using namespace ofs;
using namespace ofs::ide;

class TestRailsIde : public QObject {
    Q_OBJECT
private slots:
    void theStatusSaysTheProgramSleepsAndUntilWhen() {
        SimSnapshot s;
        s.runState = RunState::Running;
        s.sleeping = true;
        s.wake_s = 3600.0;
        QCOMPARE(programStateText(s, {}), QStringLiteral("program sleeping until t = 3600.000 s"));
        s.onRails = true;
        QCOMPARE(programStateText(s, {}),
                 QStringLiteral("program sleeping until t = 3600.000 s (on rails)"));
        s.runState = RunState::Paused;
        QVERIFY(programStateText(s, {}).endsWith(QStringLiteral(" · flight paused")));
        s.sleeping = false;
        s.runState = RunState::Running;
        QCOMPARE(programStateText(s, {}), QStringLiteral("program running"));
    }

    void theWarpOnRailsSaysWhatItAchieves() {
        SimSnapshot s;
        s.warp = 1e7;
        s.onRails = true;
        s.achievedWarp = 9.9e6; // within 5 %, but past ×1000 it is always said
        QCOMPARE(warpText(s), QStringLiteral("warp ×10000000 (×9900000 achieved) · on rails"));
    }

    void theRailsWarpMakesADaysLongSleepShort() {
        // The VM alone sleeping 11.6 days: at ×1 that would take as long; on rails at ×10^7
        // it is a tenth of a second.
        MainWindow w(test::vmWindowOptions());
        QVERIFY(test::showActive(w));
        QComboBox* rails = nullptr;
        for (QComboBox* box : w.findChildren<QComboBox*>())
            if (box->findText(QStringLiteral("rails ×10⁷")) >= 0) rails = box;
        QVERIFY(rails);
        rails->setCurrentIndex(rails->findText(QStringLiteral("rails ×10⁷")));
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("        fset f0, 1e9\n        sleep f0\n        halt\n"));
        QTest::keyClick(&w, Qt::Key_F5);
        QTRY_VERIFY2_WITH_TIMEOUT(
            w.statusText().contains(QLatin1String("program halted")),
            qPrintable(w.statusText() + QStringLiteral(" state %1 ticks %2 warp %3 rails %4")
                                            .arg(int(w.session()->latest().runState))
                                            .arg(w.session()->latest().ticks)
                                            .arg(w.session()->latest().warp)
                                            .arg(w.session()->latest().onRails)),
            10000);
        QVERIFY(w.session()->latest().t_s >= 1e6);
    }
};

QTEST_MAIN(TestRailsIde)
#include "test_rails_ide.moc"
