// SPDX-License-Identifier: GPL-3.0-or-later
// The window as a student lives in it, driven by keys and clicks: a new PL/0 program saved as
// PL/0, quitting with several unsaved tabs asked once (and Cancel changing nothing), a program
// double-clicked in the Programs dock coming to the front with the keys in it, and the status
// bar saying what the program does (running, paused at line N, halted, faulted).
#include "ide/debugger/debug_session.h"
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/main_window.h"
#include "ide/panels/programs/programs_dock.h"
#include "ide/panels/programs/programs_model.h"
#include "tests/ide/ide_test_support.h"
#include "tests/ide/modal_dialogs.h"

#include <QAbstractButton>
#include <QDockWidget>
#include <QFileDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTreeView>
#include <QtTest>

using namespace ofs::ide;

class TestStudentWindow : public QObject {
    Q_OBJECT

    static QWidget* focused() { return QApplication::focusWidget(); }
    static void typeLines(const QStringList& lines) {
        for (const QString& line : lines) {
            QTest::keyClicks(focused(), line);
            QTest::keyClick(focused(), Qt::Key_Return);
        }
    }
    static QAbstractButton* buttonWithText(QWidget* dialog, const QString& text) {
        for (QAbstractButton* b : dialog->findChildren<QAbstractButton*>())
            if (b->text().remove(QLatin1Char('&')) == text) return b;
        return nullptr;
    }
    static QString readAll(const QString& path) {
        QFile f(path);
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    }

private slots:
    void init() { test::isolateSettings(); }

    void aNewPl0ProgramIsOfferedAndSavedAsPl0() {
        QTemporaryDir home;
        ProgramsModel::setUserDir(home.filePath(QStringLiteral("OFS")));
        MainWindow w(test::vmWindowOptions());
        QVERIFY(test::showActive(w));
        QTest::keyClick(focused(), Qt::Key_N, Qt::ControlModifier | Qt::ShiftModifier);
        CodeEditor* e = w.editors()->currentEditor();
        QVERIFY(e && e->isPl0());
        QTRY_COMPARE(focused(), static_cast<QWidget*>(e));
        QTest::keyClick(e, Qt::Key_A, Qt::ControlModifier); // over the new program's template
        typeLines({QStringLiteral("var x;"), QStringLiteral("begin"), QStringLiteral("x := 1"),
                   QStringLiteral("end.")});
        QString suggested;
        const auto answered = test::answerNextDialog([&](QWidget* dialog) {
            auto* files = qobject_cast<QFileDialog*>(dialog);
            QVERIFY(files);
            QTest::qWaitFor([&] { return !files->selectedFiles().isEmpty(); }, 10000);
            suggested = QFileInfo(files->selectedFiles().value(0)).fileName();
            QCOMPARE(files->selectedNameFilter(), QStringLiteral("Flight PL/0 programs (*.pl0)"));
            QTest::keyClick(dialog->focusWidget(), Qt::Key_Return);
        });
        QTest::keyClick(focused(), Qt::Key_S, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QVERIFY2(suggested.endsWith(QStringLiteral(".pl0")), qPrintable(suggested));
        QTRY_VERIFY(e->filePath().endsWith(QStringLiteral(".pl0")));
        QVERIFY(e->isPl0());
        e->assembleNow();
        QVERIFY2(e->program().ok(), qPrintable(e->text()));
        // Opened again, it is PL/0.
        const QString path = e->filePath();
        QVERIFY(w.editors()->closeEditor(e));
        CodeEditor* again = w.openFile(path);
        QVERIFY(again && again->isPl0() && again->program().ok());
    }

    void aPl0TabStaysPl0WhateverNameItIsSavedUnder() {
        QTemporaryDir dir;
        EditorTabs tabs;
        CodeEditor* e = tabs.newFile();
        e->setPl0(true);
        e->setText(QStringLiteral("var x;\nbegin\n  x := 2\nend.\n"));
        // A name typed without an extension gets the tab's.
        QVERIFY(tabs.saveAs(e, dir.filePath(QStringLiteral("hello"))));
        QCOMPARE(QFileInfo(e->filePath()).fileName(), QStringLiteral("hello.pl0"));
        QVERIFY(tabs.saveAs(e, dir.filePath(QStringLiteral("notes.txt"))));
        QVERIFY(e->isPl0());
        e->assembleNow();
        QVERIFY(e->program().ok());
    }

    void quittingWithUnsavedTabsAsksOnceAndCancelKeepsEveryTab() {
        QTemporaryDir dir;
        MainWindow w(test::vmWindowOptions());
        QVERIFY(test::showActive(w));
        // A clean tab with a conditional breakpoint, then two with unsaved changes.
        const QString cleanPath = dir.filePath(QStringLiteral("clean.asm"));
        QFile clean(cleanPath);
        QVERIFY(clean.open(QIODevice::WriteOnly));
        clean.write("start:\n    set r0, 1\n    jmp start\n");
        clean.close();
        CodeEditor* kept = w.openFile(cleanPath);
        QVERIFY(kept);
        kept->setBreakpointCondition(2, QStringLiteral("r0 == 1"));
        const QString onePath = dir.filePath(QStringLiteral("one.asm"));
        QFile one(onePath);
        QVERIFY(one.open(QIODevice::WriteOnly));
        one.write("halt\n");
        one.close();
        CodeEditor* first = w.openFile(onePath);
        first->setFocus();
        QTest::keyClicks(first, QStringLiteral("; edited"));
        w.editors()->setSavePathPrompt(
            [&](CodeEditor*) { return dir.filePath(QStringLiteral("two.asm")); });
        QTest::keyClick(focused(), Qt::Key_N, Qt::ControlModifier);
        QTest::keyClicks(focused(), QStringLiteral("halt"));
        const int tabs = w.editors()->count();

        QString listed;
        auto answered = test::answerNextDialog([&](QWidget* dialog) {
            auto* box = qobject_cast<QMessageBox*>(dialog);
            QVERIFY(box);
            listed = box->text() + QLatin1Char('\n') + box->informativeText();
            QAbstractButton* cancel = buttonWithText(dialog, QStringLiteral("Cancel"));
            QVERIFY(cancel && buttonWithText(dialog, QStringLiteral("Save All")) &&
                    buttonWithText(dialog, QStringLiteral("Discard All")));
            QTest::mouseClick(cancel, Qt::LeftButton);
        });
        QTest::keyClick(focused(), Qt::Key_Q, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QVERIFY2(listed.contains(QStringLiteral("one.asm")) &&
                     listed.contains(QStringLiteral("untitled")),
                 qPrintable(listed));
        QVERIFY(w.isVisible());
        QCOMPARE(w.editors()->count(), tabs); // the clean tab too
        QCOMPARE(kept->breakpointCondition(2), QStringLiteral("r0 == 1"));

        // Save All writes both, then the window closes.
        answered = test::answerNextDialog([&](QWidget* dialog) {
            QTest::mouseClick(buttonWithText(dialog, QStringLiteral("Save All")), Qt::LeftButton);
        });
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        QTest::keyClick(focused(), Qt::Key_Q, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QTRY_VERIFY(!w.isVisible());
        QVERIFY(readAll(onePath).startsWith(QStringLiteral("; edited")));
        QCOMPARE(readAll(dir.filePath(QStringLiteral("two.asm"))), QStringLiteral("halt"));
    }

    void discardAllClosesWithoutSaving() {
        QTemporaryDir dir;
        MainWindow w(test::vmWindowOptions());
        QVERIFY(test::showActive(w));
        for (int i = 0; i < 2; ++i) {
            QTest::keyClick(focused(), Qt::Key_N, Qt::ControlModifier);
            QTRY_COMPARE(focused(), static_cast<QWidget*>(w.editors()->currentEditor()));
            QTest::keyClicks(focused(), QStringLiteral("halt"));
            QTest::keyClick(focused(), Qt::Key_Escape); // the completion list closed
        }
        QCOMPARE(w.editors()->count(), 2);
        const auto answered = test::answerNextDialog([&](QWidget* dialog) {
            QTest::mouseClick(buttonWithText(dialog, QStringLiteral("Discard All")),
                              Qt::LeftButton);
        });
        QTest::keyClick(focused(), Qt::Key_Q, Qt::ControlModifier);
        QTRY_VERIFY(*answered);
        QTRY_VERIFY(!w.isVisible());
        QCOMPARE(w.editors()->count(), 0);
    }

    void doubleClickingAProgramBringsTheEditorForwardWithTheKeys() {
        MainWindow w(test::vmWindowOptions());
        QVERIFY(test::showActive(w));
        QDockWidget* programs = w.programsDock();
        programs->show();
        programs->raise();
        QTreeView* view = w.programsDock()->view();
        ProgramsModel* model = w.programs();
        const QModelIndex found = model->indexOf(QStringLiteral("ballistic.asm"));
        QVERIFY(found.isValid());
        view->scrollTo(found);
        const QPoint at = view->visualRect(found).center();
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, at);
        QTest::mouseDClick(view->viewport(), Qt::LeftButton, {}, at);
        QTRY_VERIFY(
            w.editors()->currentEditor() &&
            w.editors()->currentEditor()->filePath().endsWith(QStringLiteral("ballistic.asm")));
        QTRY_COMPARE(focused(), static_cast<QWidget*>(w.editors()->currentEditor()));
        QVERIFY(!w.editorDock()->visibleRegion().isEmpty());
    }

    void theStatusBarSaysWhatTheProgramDoes() {
        MainWindow w(test::vmWindowOptions(1000));
        QVERIFY(test::showActive(w));
        QTest::keyClick(focused(), Qt::Key_N, Qt::ControlModifier);
        CodeEditor* e = w.editors()->currentEditor();
        e->setText(QStringLiteral("loop:\n    add r0, r1\n    jmp loop\n"));
        e->assembleNow();
        e->setFocus();
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_VERIFY2(w.statusText().contains(QStringLiteral("program running")),
                     qPrintable(w.statusText()));
        QVERIFY(!w.statusText().contains(QStringLiteral("ready")));
        // A breakpoint on line 2: paused at line 2.
        e->setCursorPosition(1, 0);
        QTest::keyClick(e, Qt::Key_F9);
        QTRY_VERIFY2(w.statusText().contains(QStringLiteral("program paused at line 2")),
                     qPrintable(w.statusText()));
        // Halted (the breakpoint off first).
        QTest::keyClick(e, Qt::Key_F9);
        QTest::keyClick(e, Qt::Key_F5, Qt::ShiftModifier);
        QTRY_VERIFY2(w.statusText().contains(QStringLiteral("program ready")),
                     qPrintable(w.statusText()));
        e->setText(QStringLiteral("    halt\n"));
        e->assembleNow();
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_VERIFY2(w.statusText().contains(QStringLiteral("program halted")),
                     qPrintable(w.statusText()));
        // Faulted, at its line.
        QTest::keyClick(e, Qt::Key_F5, Qt::ShiftModifier);
        e->setText(QStringLiteral("    set r1, 0\n    div r0, r1\n    halt\n"));
        e->assembleNow();
        QTest::keyClick(e, Qt::Key_F5);
        QTRY_VERIFY2(w.statusText().contains(QStringLiteral("program faulted at line 2")),
                     qPrintable(w.statusText()));
    }
};

QTEST_MAIN(TestStudentWindow)
#include "test_student_window.moc"
