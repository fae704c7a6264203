// SPDX-License-Identifier: GPL-3.0-or-later
// The window's frame: the 3D view in the centre, the docks and their restoration, the layout
// setting.
#include "ide/debugger/debug_session.h"
#include "ide/debugger/time_travel_controls.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/find_bar.h"
#include "ide/help/help_window.h"
#include "ide/main_window.h"
#include "ide/panels/problems/problems_dock.h"
#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/programs/programs_model.h"
#include "ide/panels/registers/registers_dock.h"
#include "ide/panels/telemetry/telemetry_dock.h"
#include "ide/sim/sim_backend.h"
#include "ide/theme.h"
#include "ide/view3d/flight_view.h"
#include "tests/ide/ide_test_support.h"
#include "tests/ide/modal_dialogs.h"

#include "engine/io/recording.h"

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QTabBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QTreeView>
#include <QtTest>

using namespace ofs::ide;

class TestMainWindow : public QObject {
    Q_OBJECT

    static QAction* action(MainWindow& w, const char* name) {
        return w.findChild<QAction*>(QString::fromLatin1(name));
    }

    // A shown, active window with one editor holding `text`, the focus in it.
    static CodeEditor* editorIn(MainWindow& w, const QString& text) {
        w.show();
        w.activateWindow();
        if (!QTest::qWaitForWindowActive(&w)) return nullptr;
        CodeEditor* e = w.editors()->newFile();
        e->setText(text);
        e->setFocus();
        return e;
    }

    static bool shows80Columns(CodeEditor* e) {
        const long columns80 =
            e->SendScintilla(QsciScintillaBase::SCI_TEXTWIDTH, QsciScintillaBase::STYLE_DEFAULT,
                             QByteArray(80, '0').constData());
        int margins = 0;
        for (int m = 0; m < 3; ++m)
            margins += e->marginWidth(m);
        if (e->viewport()->width() - margins >= columns80) return true;
        qWarning() << e->viewport()->width() << "-" << margins << "<" << columns80;
        return false;
    }

    // Keys as the user types them: to whatever has the focus.
    // (Once a closed dialog gave it back: a window manager activates the window again when a
    // dialog closes; the offscreen platform does not.)
    static QWidget* focused() {
        if (!QApplication::focusWidget())
            for (QWidget* top : QApplication::topLevelWidgets())
                if (qobject_cast<MainWindow*>(top) && top->isVisible()) {
                    top->activateWindow();
                    (void)QTest::qWaitForWindowActive(top, 1000);
                }
        return QApplication::focusWidget();
    }
    static void type(const QString& text) { QTest::keyClicks(focused(), text); }
    static void press(Qt::Key key, Qt::KeyboardModifiers modifiers = {}) {
        QTest::keyClick(focused(), key, modifiers);
    }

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
        QCOMPARE(w.docks().size(), 13); // with Mission, Variables, Generated Assembly, Console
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
        const QModelIndex found = model->indexOf(QStringLiteral("ballistic.asm"));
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
        // A PL/0 program's { … } header too.
        const QString pl0 =
            ProgramsModel::describe(QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.pl0"));
        QVERIFY2(pl0.startsWith(QLatin1String("the sounding-rocket flight")), qPrintable(pl0));
        const QString shortOne =
            ProgramsModel::describe(QStringLiteral(OFS_SOURCE_DIR "/programs/hello_console.pl0"));
        QVERIFY2(shortOne.startsWith(QLatin1String("a sounding rocket")), qPrintable(shortOne));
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
        // The program's state in words (no program loaded yet in a new window).
        QVERIFY2(status.contains(QStringLiteral("no program")), qPrintable(status));
    }
    void saveOnAShippedProgramSavesACopyInTheUsersFolder() {
        QTemporaryDir home;
        const QString mine = home.filePath(QStringLiteral("OFS"));
        ProgramsModel::setUserDir(mine); // ~/OFS, not there yet
        const QString shipped = QStringLiteral(OFS_SOURCE_DIR "/programs/ballistic.asm");
        QFile original(shipped);
        QVERIFY(original.open(QIODevice::ReadOnly));
        const QByteArray before = original.readAll();
        MainWindow w(test::vmWindowOptions());
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        CodeEditor* e = w.openFile(shipped);
        QVERIFY(e);
        e->setFocus();
        type(QStringLiteral("; mine"));
        press(Qt::Key_Return);
        QString startedIn, suggested;
        const QString expected = QDir(mine).absoluteFilePath(QStringLiteral("ballistic.asm"));
        const auto answered = test::answerNextDialog([&](QWidget* dialog) {
            auto* files = qobject_cast<QFileDialog*>(dialog);
            QVERIFY(files);
            startedIn = files->directory().absolutePath();
            // The dialog settles its directory and selection as it loads the folder: under load
            // Return could come first, with the name still taken in the shipped program's
            // folder (where the file exists, so Qt asks to replace it and the test hangs).
            QTest::qWaitFor([&] { return files->selectedFiles().value(0) == expected; }, 10000);
            suggested = files->selectedFiles().value(0);
            if (suggested != expected) {
                files->reject(); // never answer yes to replacing the shipped program
                return;
            }
            QTest::keyClick(dialog->focusWidget(), Qt::Key_Return);
        });
        press(Qt::Key_S, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QCOMPARE(startedIn, QDir(mine).absolutePath()); // made, and where Save As starts
        QCOMPARE(suggested, expected);
        QTRY_COMPARE(e->filePath(), QDir(mine).absoluteFilePath(QStringLiteral("ballistic.asm")));
        QVERIFY(!e->isModified());
        QFile copy(e->filePath());
        QVERIFY(copy.open(QIODevice::ReadOnly));
        QVERIFY(copy.readAll().startsWith("; mine\n"));
        original.close();
        QVERIFY(original.open(QIODevice::ReadOnly));
        QCOMPARE(original.readAll(), before); // the shipped program is untouched
    }

    void aFailedSaveSaysSoInADialog() {
        QTemporaryDir dir;
        QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("gone")));
        const QString path = dir.filePath(QStringLiteral("gone/x.asm"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("halt\n");
        f.close();
        MainWindow w(test::vmWindowOptions());
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        CodeEditor* e = w.openFile(path);
        QVERIFY(e);
        QVERIFY(QDir(dir.filePath(QStringLiteral("gone"))).removeRecursively());
        e->setFocus();
        type(QStringLiteral("x"));
        QString shown;
        const auto answered = test::answerNextDialog([&](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            QVERIFY(box);
            shown = box->text();
            QTest::keyClick(dialog, Qt::Key_Return);
        });
        press(Qt::Key_S, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QVERIFY2(shown.contains(QLatin1String("Cannot save")), qPrintable(shown));
        QVERIFY(e->isModified());
    }

    void manualFlightSaysTheProgramInTheEditorIsNotRun() {
        MainWindow w(test::vmWindowOptions());
        CodeEditor* e = editorIn(w, QStringLiteral("loop:\n        jmp loop\n"));
        QVERIFY(e);
        QCOMPARE(w.flightView()->note(), QString());
        press(Qt::Key_M, Qt::ControlModifier);
        QVERIFY(w.session()->isManual());
        const QString note = w.flightView()->note();
        QVERIFY2(note.contains(QLatin1String("W / S")), qPrintable(note)); // the key map
        QVERIFY2(note.contains(QStringLiteral("The program in the editor (%1) is not run while "
                                              "you fly by hand")
                                   .arg(e->displayName())),
                 qPrintable(note));
        QVERIFY2(note.contains(QLatin1String("Ctrl+M")) && note.contains(QLatin1String("F5")),
                 qPrintable(note));
        // Another tab current: the note names it.
        CodeEditor* other = w.editors()->newFile();
        QVERIFY(other != e);
        QVERIFY2(w.flightView()->note().contains(other->displayName()),
                 qPrintable(w.flightView()->note()));
        // Off again from the Debug menu's action: no note.
        w.manualFlightAction()->trigger();
        QVERIFY(!w.session()->isManual());
        QCOMPARE(w.flightView()->note(), QString());
    }

    void manualFlightAsksBeforeEndingAFlight() {
        MainWindow w(test::vmWindowOptions());
        CodeEditor* e = editorIn(w, QStringLiteral("loop:\n        jmp loop\n"));
        QVERIFY(e);
        press(Qt::Key_M, Qt::ControlModifier); // nothing flies yet: no question
        QVERIFY(w.session()->isManual());
        press(Qt::Key_F5);
        QTRY_VERIFY(w.session()->latest().ticks > 10);
        press(Qt::Key_F6); // Pause
        QTRY_COMPARE(w.session()->latest().runState, RunState::Paused);
        const double t_s = w.session()->latest().t_s;

        QString asked;
        auto answered = test::answerNextDialog([&](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            QVERIFY(box);
            asked = box->text();
            box->button(QMessageBox::No)->click();
        });
        press(Qt::Key_M, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QVERIFY2(asked.contains(QLatin1String("launch pad")), qPrintable(asked));
        QVERIFY(w.session()->isManual());
        QVERIFY(w.manualFlightAction()->isChecked());
        QTest::qWait(50);
        QCOMPARE(w.session()->latest().t_s, t_s); // kept

        answered = test::answerNextDialog([](QWidget* dialog) {
            qobject_cast<QMessageBox*>(dialog)->button(QMessageBox::Yes)->click();
        });
        press(Qt::Key_M, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QVERIFY(!w.session()->isManual());
        QVERIFY(!w.manualFlightAction()->isChecked());
    }

    void pauseHasAKeyShownInTheMenu() {
        MainWindow w(test::vmWindowOptions());
        CodeEditor* e = editorIn(w, QStringLiteral("loop:\n        jmp loop\n"));
        QVERIFY(e);
        QCOMPARE(w.pauseAction()->shortcut(), QKeySequence(Qt::Key_F6));
        press(Qt::Key_F5);
        QTRY_COMPARE(w.session()->latest().runState, RunState::Running);
        press(Qt::Key_F6);
        QTRY_COMPARE(w.session()->latest().runState, RunState::Paused);
    }

    void anOpenedRecordingShowsEveryProgramVersion() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("twice.ofsflight"));
        auto options = test::vmWindowOptions();
        options.backend = [] { return makeFlightBackend(); };
        {
            MainWindow w(options);
            w.show();
            CodeEditor* e = w.editors()->newFile();
            e->setText(QStringLiteral("loop:\n        jmp loop\n"));
            QVERIFY(w.session()->runUntil(e, 2.0));
            QTRY_COMPARE_WITH_TIMEOUT(w.session()->latest().t_s, 2.0, 20000);
            e->append(QStringLiteral("; the second version\n"));
            QVERIFY(w.session()->reflyFromHere(e));
            QVERIFY(w.session()->runUntil(e, 4.0));
            QTRY_COMPARE_WITH_TIMEOUT(w.session()->latest().t_s, 4.0, 20000);
            w.timeTravel()->saveFlight(path);
            QTRY_VERIFY(QFileInfo::exists(path));
        }
        QCOMPARE(ofs::readRecording(path.toStdString()).programs.size(), std::size_t{2});
        MainWindow w(options);
        w.show();
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        const auto answered = test::answerNextDialog([&](QWidget* dialog) {
            QVERIFY(qobject_cast<QFileDialog*>(dialog));
            auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
            QVERIFY(name);
            name->setText(path); // typed, its completer would take the Enter
            QTest::keyClick(name, Qt::Key_Return);
        });
        w.timeTravel()->openFlightAction()->trigger();
        QTRY_VERIFY(*answered);
        QTRY_COMPARE(w.editors()->count(), 2);
        QCOMPARE(w.editors()->tabText(0), QStringLiteral("twice v1 (from T+0.000 s)"));
        QCOMPARE(w.editors()->tabText(1), QStringLiteral("twice v2 (from T+2.000 s)"));
        QVERIFY(!w.editors()->editorAt(0)->isModified());
        QVERIFY(!w.editors()->editorAt(1)->isModified());
        QVERIFY(!w.editors()->editorAt(0)->text().contains(QLatin1String("second version")));
        QVERIFY(w.editors()->editorAt(1)->text().contains(QLatin1String("second version")));
    }

    void findFindNextPreviousAndReplaceAll() {
        MainWindow w(test::vmWindowOptions());
        CodeEditor* e = editorIn(w, QStringLiteral("alpha beta\nbeta gamma\nalpha\n"));
        QVERIFY(e);
        e->setCursorPosition(0, 0);
        press(Qt::Key_F, Qt::ControlModifier);
        QVERIFY(w.findBar()->isVisible());
        QCOMPARE(QApplication::focusWidget(), w.findBar()->findField());
        type(QStringLiteral("beta"));
        int line = -1, index = -1;
        e->getCursorPosition(&line, &index);
        QCOMPARE(e->selectedText(), QStringLiteral("beta"));
        QCOMPARE(line, 0);
        press(Qt::Key_F3);
        e->getCursorPosition(&line, &index);
        QCOMPARE(line, 1);
        press(Qt::Key_F3); // wraps to the first again
        e->getCursorPosition(&line, &index);
        QCOMPARE(line, 0);
        press(Qt::Key_F3, Qt::ShiftModifier);
        e->getCursorPosition(&line, &index);
        QCOMPARE(line, 1);
        press(Qt::Key_Escape);
        QVERIFY(!w.findBar()->isVisible());
        QCOMPARE(QApplication::focusWidget(), e);

        press(Qt::Key_H, Qt::ControlModifier);
        QVERIFY(w.findBar()->replaceField()->isVisible());
        press(Qt::Key_A, Qt::ControlModifier);
        type(QStringLiteral("alpha"));
        w.findBar()->replaceField()->setFocus();
        type(QStringLiteral("omega"));
        QPushButton* all = nullptr;
        for (QPushButton* b : w.findBar()->findChildren<QPushButton*>())
            if (b->text() == QLatin1String("Replace All")) all = b;
        QVERIFY(all);
        QTest::mouseClick(all, Qt::LeftButton);
        QCOMPARE(e->text(), QStringLiteral("omega beta\nbeta gamma\nomega\n"));
        e->setFocus();
        press(Qt::Key_Z, Qt::ControlModifier); // one step undoes them all
        QCOMPARE(e->text(), QStringLiteral("alpha beta\nbeta gamma\nalpha\n"));
    }

    void goToLineAndToggleComment() {
        MainWindow w(test::vmWindowOptions());
        QString text;
        for (int i = 1; i <= 30; ++i)
            text += QStringLiteral("        set r1, %1\n").arg(i);
        CodeEditor* e = editorIn(w, text);
        QVERIFY(e);
        const auto answered = test::answerNextDialog([](QWidget* dialog) {
            QVERIFY(qobject_cast<QInputDialog*>(dialog));
            QTest::keyClick(dialog->focusWidget(), Qt::Key_A, Qt::ControlModifier);
            QTest::keyClicks(dialog->focusWidget(), QStringLiteral("12"));
            QTest::keyClick(dialog->focusWidget(), Qt::Key_Return);
        });
        press(Qt::Key_G, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        int line = -1, index = -1;
        e->getCursorPosition(&line, &index);
        QCOMPARE(line, 11);
        QCOMPARE(w.focusWidget(), e); // the keys go back to the text

        press(Qt::Key_Down, Qt::ShiftModifier);
        press(Qt::Key_Down, Qt::ShiftModifier); // lines 12 and 13 selected
        press(Qt::Key_Slash, Qt::ControlModifier);
        QCOMPARE(e->text(11), QStringLiteral(";         set r1, 12\n"));
        QCOMPARE(e->text(12), QStringLiteral(";         set r1, 13\n"));
        QCOMPARE(e->text(13), QStringLiteral("        set r1, 14\n"));
        press(Qt::Key_Slash, Qt::ControlModifier);
        QCOMPARE(e->text(), text);
    }

    void zoomIsKeptInTheSettings() {
        {
            MainWindow w(test::vmWindowOptions());
            CodeEditor* e = editorIn(w, QStringLiteral("halt\n"));
            QVERIFY(e);
            press(Qt::Key_Plus, Qt::ControlModifier);
            press(Qt::Key_Plus, Qt::ControlModifier);
            press(Qt::Key_Plus, Qt::ControlModifier);
            press(Qt::Key_Minus, Qt::ControlModifier);
            QCOMPARE(e->SendScintilla(QsciScintillaBase::SCI_GETZOOM), 2L);
            CodeEditor* other = w.editors()->newFile();
            QCOMPARE(other->SendScintilla(QsciScintillaBase::SCI_GETZOOM), 2L);
        }
        MainWindow w(test::vmWindowOptions()); // a restart
        CodeEditor* e = editorIn(w, QStringLiteral("halt\n"));
        QVERIFY(e);
        QCOMPARE(e->SendScintilla(QsciScintillaBase::SCI_GETZOOM), 2L);
        press(Qt::Key_0, Qt::ControlModifier);
        QCOMPARE(e->SendScintilla(QsciScintillaBase::SCI_GETZOOM), 0L);
    }

    void editMenuHasEveryEditingActionWithItsKey() {
        MainWindow w(test::vmWindowOptions());
        w.editors()->newFile();
        const std::pair<const char*, const char*> expected[] = {
            {"undoAction", "Ctrl+Z"},          {"redoAction", ""},
            {"cutAction", "Ctrl+X"},           {"copyAction", "Ctrl+C"},
            {"pasteAction", "Ctrl+V"},         {"findAction", "Ctrl+F"},
            {"findNextAction", "F3"},          {"findPreviousAction", "Shift+F3"},
            {"replaceAction", "Ctrl+H"},       {"goToLineAction", "Ctrl+G"},
            {"toggleCommentAction", "Ctrl+/"}, {"zoomInAction", "Ctrl++"},
            {"zoomOutAction", "Ctrl+-"},       {"zoomResetAction", "Ctrl+0"},
        };
        for (const auto& [name, key] : expected) {
            QAction* a = action(w, name);
            QVERIFY2(a, name);
            QVERIFY2(w.editMenu()->actions().contains(a), name);
            QVERIFY2(!a->shortcut().isEmpty(), name);
            if (*key) QCOMPARE(a->shortcut(), QKeySequence(QString::fromLatin1(key)));
        }
    }

    void f1OnAMnemonicOpensItsReferenceEntry() {
        MainWindow w(test::vmWindowOptions());
        CodeEditor* e =
            editorIn(w, QStringLiteral("        fld f0, r1\n        set r3, TM_ALTITUDE\n"));
        QVERIFY(e);
        e->setCursorPosition(0, 9);
        press(Qt::Key_F1);
        QVERIFY(w.helpWindow() && w.helpWindow()->isVisible());
        QTextBrowser* reference = w.helpWindow()->browser(HelpWindow::Page::Reference);
        QVERIFY(reference->isVisible());
        QCOMPARE(reference->textCursor().selectedText(), QStringLiteral("fld"));
        // Its row is on the screen, not somewhere below.
        QVERIFY(reference->viewport()->rect().contains(reference->cursorRect().center()));
        w.activateWindow(); // back from the help window, as a click does it
        QVERIFY(QTest::qWaitForWindowActive(&w));
        e->setFocus();
        e->setCursorPosition(1, 20);
        QTest::keyClick(e, Qt::Key_F1);
        QCOMPARE(reference->textCursor().selectedText(), QStringLiteral("TM_ALTITUDE"));

        QTextBrowser* guide = w.helpWindow()->browser(HelpWindow::Page::Guide);
        QVERIFY(guide->toPlainText().contains(QLatin1String("Saving your work")));
        QVERIFY(!guide->document()->find(QStringLiteral("Saving your work")).isNull());
        QVERIFY(aboutText().contains(QString::fromStdString(std::string(ofs::buildVersion()))));
    }

    void firstStartFillsMostOfTheScreenAndTheEditorShows80Columns() {
        MainWindow w(test::vmWindowOptions());

        const QRect screen = QGuiApplication::primaryScreen()->availableGeometry();
        QVERIFY2(w.width() >= screen.width() * 8 / 10 && w.width() <= screen.width(),
                 qPrintable(QString::number(w.width())));
        QVERIFY(w.height() >= screen.height() * 8 / 10);
        // A screen under 1800 pixels wide is all the window's.
        if (screen.width() < 1800) QVERIFY(w.windowState() & Qt::WindowMaximized);
        // At 85 % of a 1920×1080 screen the editor shows 80 columns and their margins.
        w.setWindowState(Qt::WindowNoState);
        w.resize(1632, 918);
        CodeEditor* e = w.editors()->newFile();
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QTest::qWait(100);
        QVERIFY(shows80Columns(e));
        // A 1600×900 screen: the window takes all of it (less a panel), still 80 columns.
        w.resize(1600, 860);
        QTest::qWait(100);
        QVERIFY(shows80Columns(e));
        // The generated assembly beside it (Ctrl+Shift+A) takes its room from the 3D view and
        // the right-hand column: the editor keeps its 80 columns. Hidden, all is as it was.
        QDockWidget* assembly = w.findChild<QDockWidget*>(QStringLiteral("generatedAssemblyDock"));
        QVERIFY(assembly && assembly->isHidden());
        const int editorWidth = w.editorDock()->width();
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY(assembly->isVisible());
        QTest::qWait(100);
        QVERIFY(shows80Columns(e));
        QVERIFY(assembly->width() >=
                QFontMetrics(monospaceFont()).horizontalAdvance(QString(24, u'0')));
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_VERIFY(assembly->isHidden());
        QTRY_COMPARE(w.editorDock()->width(), editorWidth);
        // Handles between the docks wide enough to grab.
        QVERIFY(w.style()->pixelMetric(QStyle::PM_DockWidgetSeparatorExtent, nullptr, &w) >= 6);
    }

    void aClickOnTheEditorsTabsGivesTheKeysToTheEditor() {
        MainWindow w(test::vmWindowOptions());
        CodeEditor* e = editorIn(w, QString());
        QVERIFY(e);
        // The focus elsewhere (a table, or the 3D view after a drag), then a click on the tabs.
        auto* table = w.registersDock()->findChild<QTableView*>();
        QVERIFY(table);
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, QPoint(5, 5));
        QCOMPARE(QApplication::focusWidget(), table);
        QTabBar* tabs = w.editors()->tabBar();
        QTest::mouseClick(tabs, Qt::LeftButton, {}, tabs->tabRect(0).center());
        QTRY_COMPARE(QApplication::focusWidget(), e);
        type(QStringLiteral("halt"));
        QCOMPARE(e->text(), QStringLiteral("halt"));
        // And a click in the text, after the view had the keys.
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, QPoint(5, 5));
        QTest::mouseClick(e->viewport(), Qt::LeftButton, {}, QPoint(100, 5));
        QTRY_COMPARE(QApplication::focusWidget(), e);
        type(QStringLiteral(" ; ok"));
        QCOMPARE(e->text(), QStringLiteral("halt ; ok"));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
