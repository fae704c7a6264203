// SPDX-License-Identifier: GPL-3.0-or-later
// Files as a user handles them: open, save atomically, save as, prompts for unsaved changes.
#include "ide/editor/code_editor.h"
#include "ide/editor/editor_tabs.h"
#include "ide/editor/file_io.h"
#include "ide/editor/recovery_store.h"
#include "ide/main_window.h"
#include "tests/ide/ide_test_support.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QProcess>
#include <QtTest>

#include <sys/stat.h>

using namespace ofs::ide;

namespace {

QString readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll());
}

void writeFile(const QString& path, const QByteArray& text) {
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(text);
}

ino_t inodeOf(const QString& path) {
    struct stat st {};
    ::stat(QFile::encodeName(path).constData(), &st);
    return st.st_ino;
}

} // namespace

class TestEditorFiles : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { test::isolateSettings(); }

    void saveReplacesTheFileAtomically() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("flight.asm"));
        writeFile(path, "        halt\n");
        const ino_t before = inodeOf(path);

        EditorTabs tabs;
        CodeEditor* e = tabs.openFile(path);
        QVERIFY(e);
        e->setText(QStringLiteral("        set r0, 1\n        halt\n"));
        QVERIFY(e->isModified());
        QVERIFY(tabs.save(e));
        QVERIFY(!e->isModified());
        QCOMPARE(readAll(path), QStringLiteral("        set r0, 1\n        halt\n"));
        // QSaveFile wrote a new file and renamed it over the old one.
        QVERIFY(inodeOf(path) != before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(),
                 1); // no temporary left
    }

    void failedSaveLeavesTheOldFileAndReportsIt() {
        QString error;
        QVERIFY(!saveFileAtomically(QStringLiteral("/nonexistent-dir/x.asm"), "halt\n", &error));
        QVERIFY(!error.isEmpty());
    }

    void closingModifiedEditorAsksAndCancelKeepsIt() {
        EditorTabs tabs;
        int asked = 0;
        tabs.setUnsavedPrompt([&](CodeEditor*) {
            ++asked;
            return UnsavedChoice::Cancel;
        });
        CodeEditor* e = tabs.newFile();
        e->setText(QStringLiteral("halt\n"));
        QVERIFY(!tabs.closeEditor(e));
        QCOMPARE(asked, 1);
        QCOMPARE(tabs.count(), 1);
    }

    void discardClosesWithoutSaving() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.asm"));
        writeFile(path, "halt\n");
        EditorTabs tabs;
        tabs.setUnsavedPrompt([](CodeEditor*) { return UnsavedChoice::Discard; });
        CodeEditor* e = tabs.openFile(path);
        e->setText(QStringLiteral("jmp 0\n"));
        QVERIFY(tabs.closeEditor(e));
        QCOMPARE(tabs.count(), 0);
        QCOMPARE(readAll(path), QStringLiteral("halt\n"));
    }

    void saveChoiceOnUntitledAsksForAPathAndSaves() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("new.asm"));
        EditorTabs tabs;
        tabs.setUnsavedPrompt([](CodeEditor*) { return UnsavedChoice::Save; });
        tabs.setSavePathPrompt([&](CodeEditor*) { return path; });
        CodeEditor* e = tabs.newFile();
        e->setText(QStringLiteral("halt\n"));
        QVERIFY(tabs.closeAll());
        QCOMPARE(readAll(path), QStringLiteral("halt\n"));
    }

    void unmodifiedEditorClosesWithoutAsking() {
        EditorTabs tabs;
        bool asked = false;
        tabs.setUnsavedPrompt([&](CodeEditor*) {
            asked = true;
            return UnsavedChoice::Cancel;
        });
        QVERIFY(tabs.closeEditor(tabs.newFile()));
        QVERIFY(!asked);
    }

    void tabTitleMarksUnsavedChanges() {
        EditorTabs tabs;
        CodeEditor* e = tabs.newFile();
        QVERIFY(!tabs.tabText(0).endsWith(QLatin1Char('*')));
        e->setText(QStringLiteral("halt\n"));
        QVERIFY(tabs.tabText(0).endsWith(QLatin1Char('*')));
    }

    void openedFilesAreRecentNewestFirst() {
        QTemporaryDir dir;
        const QString a = dir.filePath(QStringLiteral("a.asm")),
                      b = dir.filePath(QStringLiteral("b.asm"));
        writeFile(a, "halt\n");
        writeFile(b, "halt\n");
        EditorTabs tabs;
        tabs.openFile(a);
        tabs.openFile(b);
        QCOMPARE(tabs.recentFiles().value(0), QFileInfo(b).absoluteFilePath());
        QCOMPARE(tabs.recentFiles().value(1), QFileInfo(a).absoluteFilePath());
    }

    void unsavedEditsSurviveACrashAndAreOfferedBack() {
        QTemporaryDir dir;
        const QString recoveryDir = dir.filePath(QStringLiteral("recovery"));
        const QString path = dir.filePath(QStringLiteral("flight.asm"));
        writeFile(path, "halt\n");
        auto options = test::vmWindowOptions();
        options.crashRecovery = true;
        options.recoveryDir = recoveryDir;
        {
            // A session that edits and "crashes": its files are never closed cleanly.
            auto* crashed = new MainWindow(options);
            CodeEditor* e = crashed->openFile(path);
            e->setText(QStringLiteral("        set r0, 1\n        halt\n"));
            crashed->editors()->saveRecoveryNow();
            QCOMPARE(crashed->recoveryStore()->entries().size(), 1);
            crashed->editors()->setRecoveryStore(nullptr); // what a crash leaves is left
            crashed->editors()->setUnsavedPrompt(
                [](CodeEditor*) { return UnsavedChoice::Discard; });
            delete crashed;
        }
        MainWindow next(options);
        int offered = 0;
        QCOMPARE(next.offerRecovery([&](int count) {
            offered = count;
            return true;
        }),
                 1);
        QCOMPARE(offered, 1);
        CodeEditor* recovered = next.editors()->currentEditor();
        QVERIFY(recovered);
        QCOMPARE(recovered->filePath(), QFileInfo(path).absoluteFilePath());
        QCOMPARE(recovered->text(), QStringLiteral("        set r0, 1\n        halt\n"));
        QVERIFY(recovered->isModified());
        QCOMPARE(readAll(path), QStringLiteral("halt\n")); // nothing written behind the user's back
    }

    void aSecondIdeNeitherOffersNorRemovesTheFirstOnesEdits() {
        QTemporaryDir dir;
        const QString recoveryDir = dir.filePath(QStringLiteral("recovery"));
        const QString path = dir.filePath(QStringLiteral("flight.asm"));
        writeFile(path, "halt\n");
        auto options = test::vmWindowOptions();
        options.crashRecovery = true;
        options.recoveryDir = recoveryDir;
        MainWindow first(options);
        CodeEditor* e = first.openFile(path);
        e->setText(QStringLiteral("        set r0, 7\n        halt\n"));
        first.editors()->saveRecoveryNow();
        {
            // A second IDE starts while the first one runs, is told nothing, and quits.
            MainWindow second(options);
            bool asked = false;
            QCOMPARE(second.offerRecovery([&](int) {
                asked = true;
                return false;
            }),
                     0);
            QVERIFY(!asked);
            second.editors()->setUnsavedPrompt([](CodeEditor*) { return UnsavedChoice::Discard; });
            QVERIFY(second.close());
        }
        // The first one's live edit is still kept for it.
        QCOMPARE(first.recoveryStore()->entries().size(), 1);
        QCOMPARE(first.recoveryStore()->entries().value(0).text,
                 QStringLiteral("        set r0, 7\n        halt\n"));
        first.editors()->setUnsavedPrompt([](CodeEditor*) { return UnsavedChoice::Discard; });
    }

    void aCrashedSessionWhoseProcessDiedIsOfferedBack() {
        QTemporaryDir dir;
        const QString recoveryDir = dir.filePath(QStringLiteral("recovery"));
        // What a killed IDE leaves: its folder, an edit and a lock naming a process now gone.
        const QString crashed = recoveryDir + QStringLiteral("/session-crashed");
        QVERIFY(QDir().mkpath(crashed));
        QProcess gone;
        gone.start(QStringLiteral("sleep"), {QStringLiteral("0.1")});
        QVERIFY(gone.waitForStarted());
        const qint64 deadPid = gone.processId(); // 0 once it has finished
        QVERIFY(gone.waitForFinished());
        const QString lockPath = crashed + QStringLiteral("/lock");
        QByteArray lockText;
        {
            // Qt's own lock file, then the process id in it replaced by one that has exited.
            QLockFile live(lockPath);
            QVERIFY(live.tryLock(0));
            QFile written(lockPath);
            QVERIFY(written.open(QIODevice::ReadOnly));
            lockText = written.readAll();
        }
        lockText = QByteArray::number(deadPid) + lockText.mid(lockText.indexOf('\n'));
        QFile lock(lockPath);
        QVERIFY(lock.open(QIODevice::WriteOnly));
        lock.write(lockText);
        lock.close();
        RecoveryStore::Entry entry{QStringLiteral("e1"), QString(), QStringLiteral("untitled-1"),
                                   QStringLiteral("halt\n")};
        QVERIFY(saveFileAtomically(
            crashed + QStringLiteral("/e1.json"),
            QJsonDocument(QJsonObject{{QStringLiteral("path"), entry.originalPath},
                                      {QStringLiteral("name"), entry.untitledName},
                                      {QStringLiteral("text"), entry.text}})
                .toJson()));
        RecoveryStore store(recoveryDir);
        const auto stranded = store.claimStranded();
        QCOMPARE(stranded.size(), 1);
        QCOMPARE(stranded.value(0).text, QStringLiteral("halt\n"));
        store.discardStranded();
        QVERIFY(!QFileInfo::exists(crashed));
    }

    void aBinaryFileIsRefusedNotOpenedCutShort() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("image.asm"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(QByteArray("halt\n\0\1\2 more after the zero\n", 30));
        }
        EditorTabs tabs;
        QString error;
        QVERIFY(!tabs.openFile(path, &error));
        QVERIFY2(error.contains(QStringLiteral("binary")), qPrintable(error));
        QCOMPARE(tabs.count(), 0);
        QCOMPARE(QFileInfo(path).size(), qint64{30}); // nothing written
    }

    void textThatIsNotUtf8IsRefused() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("latin1.asm"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("; caf\xE9\nhalt\n");
        }
        EditorTabs tabs;
        QString error;
        QVERIFY(!tabs.openFile(path, &error));
        QVERIFY2(error.contains(QStringLiteral("UTF-8")), qPrintable(error));
    }

    void aFolderIsRefusedAsAProgram() {
        QTemporaryDir dir;
        EditorTabs tabs;
        QString error;
        QVERIFY(!tabs.openFile(dir.path(), &error));
        QVERIFY2(error.contains(QStringLiteral("folder")), qPrintable(error));
    }

    // Opening a FIFO would wait for a writer forever: it is refused at once, saying what it is.
    void aFifoIsRefusedAtOnce() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("pipe.asm"));
        QCOMPARE(::mkfifo(QFile::encodeName(path).constData(), 0600), 0);
        EditorTabs tabs;
        QString error;
        QElapsedTimer timer;
        timer.start();
        QVERIFY(!tabs.openFile(path, &error));
        QVERIFY(timer.elapsed() < 5000);
        QVERIFY2(error.contains(QStringLiteral("FIFO")), qPrintable(error));
    }

    void ctrlShiftSSavesAsOnAnyDesktop() {
        // QKeySequence::SaveAs is empty on a plain X11 desktop (and on the offscreen platform):
        // the window gives Ctrl+Shift+S itself.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("first.asm"));
        const QString copy = dir.filePath(QStringLiteral("copy.asm"));
        writeFile(path, "halt\n");
        MainWindow w(test::vmWindowOptions());
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        w.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&w));
        CodeEditor* e = w.openFile(path);
        QVERIFY(e);
        int asked = 0;
        w.editors()->setSavePathPrompt([&](CodeEditor*) {
            ++asked;
            return copy;
        });
        e->setFocus();
        QTest::keyClick(e, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
        QTRY_COMPARE(asked, 1);
        QCOMPARE(readAll(copy), QStringLiteral("halt\n"));
        QCOMPARE(e->filePath(), QFileInfo(copy).absoluteFilePath());
    }

    void fileChangedOnDiskReloadsAnUnmodifiedEditor() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.asm"));
        writeFile(path, "halt\n");
        EditorTabs tabs;
        CodeEditor* e = tabs.openFile(path);
        QTest::qWait(50);
        writeFile(path, "        jmp 0\n");
        QTRY_COMPARE(e->text(), QStringLiteral("        jmp 0\n"));
        QVERIFY(!e->isModified());
    }

    void fileChangedOnDiskAsksBeforeDroppingUnsavedChanges() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.asm"));
        writeFile(path, "halt\n");
        EditorTabs tabs;
        int asked = 0;
        tabs.setReloadPrompt([&](CodeEditor*) {
            ++asked;
            return false;
        });
        CodeEditor* e = tabs.openFile(path);
        e->setText(QStringLiteral("; mine\n"));
        QTest::qWait(50);
        writeFile(path, "        jmp 0\n");
        QTRY_COMPARE(asked, 1);
        QCOMPARE(e->text(), QStringLiteral("; mine\n"));
    }

    void ownSaveDoesNotCountAsAnOutsideChange() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("a.asm"));
        writeFile(path, "halt\n");
        EditorTabs tabs;
        int asked = 0;
        tabs.setReloadPrompt([&](CodeEditor*) {
            ++asked;
            return false;
        });
        CodeEditor* e = tabs.openFile(path);
        e->setText(QStringLiteral("        halt\n"));
        QVERIFY(tabs.save(e));
        e->setText(QStringLiteral("; editing on\n"));
        QTest::qWait(300);
        QCOMPARE(asked, 0);
    }

    void openingAnOpenFileShowsItsTab() {
        QTemporaryDir dir;
        const QString a = dir.filePath(QStringLiteral("a.asm"));
        writeFile(a, "halt\n");
        EditorTabs tabs;
        CodeEditor* first = tabs.openFile(a);
        tabs.newFile();
        QCOMPARE(tabs.openFile(a), first);
        QCOMPARE(tabs.count(), 2);
        QCOMPARE(tabs.currentEditor(), first);
    }
};

QTEST_MAIN(TestEditorFiles)
#include "test_editor_files.moc"
