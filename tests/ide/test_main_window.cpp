// The window's frame: the 3D view in the centre, the docks and their restoration, the layout
// setting.
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/programs/programs_model.h"
#include "ide/panels/registers/registers_dock.h"
#include "ide/panels/telemetry/telemetry_dock.h"
#include "ide/view3d/flight_view.h"
#include "tests/ide/ide_test_support.h"

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QSettings>
#include <QTreeView>
#include <QtTest>

using namespace ofs::ide;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void init() { test::isolateSettings(); }

    void centralAreaIsTheFlightView() {
        MainWindow w(test::vmWindowOptions());
        auto* view = qobject_cast<view3d::FlightView*>(w.centralWidget());
        QVERIFY(view);
        QCOMPARE(view, w.flightView());
        // The offscreen platform has no OpenGL: the view says so in words, never a blank.
        QVERIFY(!view->hasGl());
        bool found = false;
        for (QLabel* l : view->findChildren<QLabel*>())
            found |= l->text() == view->unavailableReason() && l->text().contains("OpenGL");
        QVERIFY(found);
    }

    void manualFlightShowsTheKeyMapOverTheView() {
        MainWindow w(test::vmWindowOptions());
        w.manualFlightAction()->trigger();
        QVERIFY(w.flightView()->note().contains("Shift"));
        w.manualFlightAction()->trigger();
        QVERIFY(w.flightView()->note().isEmpty());
    }

    void viewMenuHasTheCameraModesAndTheGhostRun() {
        MainWindow w(test::vmWindowOptions());
        QStringList texts;
        for (QAction* a : w.viewMenu()->actions()) {
            texts << a->text();
            if (a->menu())
                for (QAction* b : a->menu()->actions())
                    texts << b->text();
        }
        for (const char* expected : {"&Chase Camera", "&Free Camera", "&Map (Trajectory)",
                                     "Moon &Demo Flight", "&Ghost Run", "120 s ahead"})
            QVERIFY2(texts.contains(QString::fromUtf8(expected)), expected);
        QCOMPARE(w.flightView()->cameraActions().at(2)->shortcut(), QKeySequence(Qt::Key_M));
        QCOMPARE(w.flightView()->cameraActions().at(2)->shortcutContext(),
                 Qt::WidgetWithChildrenShortcut); // typing M in the editor is not a shortcut
    }

    void viewMenuListsEveryDock() {
        MainWindow w(test::vmWindowOptions());
        const QList<QAction*> actions = w.viewMenu()->actions();
        for (QDockWidget* d : w.docks()) {
            QVERIFY2(!d->objectName().isEmpty(),
                     qPrintable(d->windowTitle())); // saveState needs it
            if (d == w.problemsDock()) continue;    // its own entry, see below
            QVERIFY2(actions.contains(d->toggleViewAction()), qPrintable(d->windowTitle()));
        }
        QCOMPARE(w.docks().size(), 9);
    }

    void firstStartLaysTheDocksOutForTheSizeTheWindowGetsAfterShowing() {
        // As under a window manager or -geometry: shown at one size, then resized.
        MainWindow w(test::vmWindowOptions());
        w.resize(800, 600);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.resize(1280, 800);
        QTest::qWait(100);
        QVERIFY2(w.docks().at(0)->width() >= 1280 / 4,
                 qPrintable(QString::number(w.docks().at(0)->width())));
        QVERIFY2(w.registersDock()->width() >= 1280 * 32 / 100 - 8,
                 qPrintable(QString::number(w.registersDock()->width())));
        QVERIFY2(w.telemetryDock()->missingHeight() <= 0,
                 qPrintable(QString::number(w.telemetryDock()->missingHeight())));
    }

    void problemsEntryInTheViewMenuKeepsItsNameWhileTheTitleCounts() {
        MainWindow w(test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        CodeEditor* e = w.editors()->newFile();
        e->setText(QStringLiteral("        vxnz r0, r0\n"));
        e->assembleNow();
        QTRY_COMPARE(w.problemsDock()->windowTitle(),
                     QStringLiteral("Problems (1 error, 0 warnings)"));
        QAction* entry = w.viewMenu()->findChild<QAction*>(QStringLiteral("viewProblemsAction"));
        if (!entry)
            for (QAction* a : w.viewMenu()->actions())
                if (a->objectName() == QLatin1String("viewProblemsAction")) entry = a;
        QVERIFY(entry);
        QCOMPARE(entry->text(), QStringLiteral("Problems"));
        QVERIFY(entry->isChecked());
        entry->trigger();
        QVERIFY(!w.problemsDock()->isVisible());
        QVERIFY(!entry->isChecked());
        entry->trigger();
        QVERIFY(w.problemsDock()->isVisible());
        e->setText(QStringLiteral("        vxnz r0, r0\n        vxnz r0, r0\n"));
        e->assembleNow();
        QTRY_COMPARE(w.problemsDock()->windowTitle(),
                     QStringLiteral("Problems (2 errors, 0 warnings)"));
    }

    void closedDockComesBackFromTheViewMenu() {
        MainWindow w(test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QDockWidget* dock = w.docks().at(2);
        dock->close();
        QVERIFY(!dock->isVisible());
        dock->toggleViewAction()->trigger();
        QVERIFY(dock->isVisible());
    }

    void layoutIsSavedAndRestored() {
        auto options = test::vmWindowOptions();
        options.saveLayout = true;
        options.restoreLayout = true;
        QString closedName;
        {
            MainWindow w(options);
            w.show();
            QVERIFY(QTest::qWaitForWindowExposed(&w));
            QDockWidget* dock = w.docks().at(3);
            closedName = dock->objectName();
            dock->close();
            w.close();
        }
        QVERIFY(QSettings().contains(QStringLiteral("mainWindow/state")));
        MainWindow again(options);
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        for (QDockWidget* d : again.docks())
            if (d->objectName() == closedName) QVERIFY(!d->isVisible());
    }

    void programsDockLoadsAShippedProgramOnActivation() {
        MainWindow w(test::vmWindowOptions());
        ProgramsModel* model = w.programs();
        const QString path = model->pathOf(QStringLiteral("ballistic.asm"));
        QVERIFY2(!path.isEmpty(), qPrintable(ProgramsModel::shippedDir()));
        QModelIndex found;
        for (int g = 0; g < model->rowCount() && !found.isValid(); ++g)
            for (int r = 0; r < model->rowCount(model->index(g, 0)); ++r)
                if (model->index(r, 0, model->index(g, 0)).data().toString() ==
                    QStringLiteral("ballistic.asm"))
                    found = model->index(r, 0, model->index(g, 0));
        QVERIFY(found.isValid());
        emit w.programsDock()->view()->activated(found);
        QVERIFY(w.editors()->currentEditor());
        QCOMPARE(w.editors()->currentEditor()->filePath(), path);
        QVERIFY(w.editors()->currentEditor()->program().ok());
    }

    void programDescriptionIsItsHeaderComment() {
        const QString d =
            ProgramsModel::describe(QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.asm"));
        QVERIFY2(d.contains(QLatin1String("sounding-rocket")), qPrintable(d));
    }

    void closingTheWindowAsksAboutUnsavedChangesAndCancelKeepsItOpen() {
        MainWindow w(test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        int asked = 0;
        w.editors()->setUnsavedPrompt([&](CodeEditor*) {
            ++asked;
            return UnsavedChoice::Cancel;
        });
        w.editors()->newFile()->setText(QStringLiteral("halt\n"));
        QVERIFY(!w.close());
        QCOMPARE(asked, 1);
        QVERIFY(w.isVisible());
    }

    void statusBarShowsTimeWarpAndVmState() {
        MainWindow w(test::vmWindowOptions());
        const QString status = w.statusText();
        QVERIFY2(status.contains(QLatin1String("T+00:00:00.000")), qPrintable(status));
        QVERIFY2(status.contains(QStringLiteral("warp ×1")), qPrintable(status));
        QVERIFY2(status.contains(QLatin1String("instructions")), qPrintable(status));
        // Each state says whose it is: the program's and the flight's.
        QVERIFY2(status.contains(QStringLiteral("program ready · flight ")), qPrintable(status));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
