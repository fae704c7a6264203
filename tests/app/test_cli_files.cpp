// SPDX-License-Identifier: GPL-3.0-or-later
// What ofs-cli reads and writes, tried as a hostile class or a full disk would: special files
// (FIFOs) refused without hanging, outputs never over an input (a mission, an included file,
// the progress file), the progress file kept whole (parallel runs, damage, a full disk), no
// temporary file left by a signal, a grade that shows no other file's content, and a CSV a
// spreadsheet reads as it is (issue 24, items 6 and 8 to 12).
#include "cli_test_support.h"

#include <QDir>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QTest>

#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

namespace {

QProcessEnvironment withData(const QString& dataHome) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", dataHome);
    return env;
}

// ofs-cli with its user data in `dataHome`, killed after `timeoutMs` (exitCode -1).
CliResult cliData(const QStringList& args, const QString& dataHome, int timeoutMs = 60'000) {
    QProcess p;
    p.setWorkingDirectory(OFS_SOURCE_DIR);
    p.setProcessEnvironment(withData(dataHome));
    p.start(OFS_CLI_PATH, args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, p.readAllStandardError()};
    }
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

void makeFifo(const QString& path) {
    QVERIFY(::mkfifo(QFile::encodeName(path).constData(), 0600) == 0);
}

const char* kReference = "tests/data/missions/lift-off.asm";

QStringList filesIn(const QString& dir) {
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::System);
}

} // namespace

class TestCliFiles : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;

private slots:
    // ---- 6. Special files --------------------------------------------------------------------

    void aFifoInTheClassIsAFileErrorNotAHang() {
        QTemporaryDir d;
        QFile::copy(QString(OFS_SOURCE_DIR) + "/" + kReference, d.filePath("alice.asm"));
        makeFifo(d.filePath("bob.asm"));
        const CliResult r = cliWithin({"grade", "lift-off", d.path(), "--csv", "-"}, 30'000);
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("bob.asm,file-error,\"cannot read"), r.out.constData());
        QVERIFY(r.out.contains("FIFO"));
        QVERIFY(r.out.contains("alice.asm,passed"));
    }

    void aFifoAsMissionScenarioRecordingOrProgressIsRefused() {
        QTemporaryDir d;
        makeFifo(d.filePath("mission.json"));
        makeFifo(d.filePath("scenario.json"));
        makeFifo(d.filePath("flight.ofsflight"));
        makeFifo(d.filePath("prog.asm"));
        const CliResult mission =
            cliWithin({"grade", d.filePath("mission.json"), kReference}, 20'000);
        QCOMPARE(mission.exitCode, 4);
        QVERIFY2(mission.err.contains("FIFO"), mission.err.constData());
        const CliResult scenario =
            cliWithin({"run", kReference, "--scenario", d.filePath("scenario.json")}, 20'000);
        QCOMPARE(scenario.exitCode, 4);
        QCOMPARE(cliWithin({"run", "--replay", d.filePath("flight.ofsflight")}, 20'000).exitCode,
                 4);
        QCOMPARE(cliWithin({"run", d.filePath("prog.asm")}, 20'000).exitCode, 4);
        // The progress file: `missions` says so and lists; a pass is not written over it.
        const QString data = d.filePath("data");
        QDir().mkpath(data + "/ofs");
        makeFifo(data + "/ofs/progress.json");
        const CliResult missions = cliData({"missions"}, data, 20'000);
        QCOMPARE(missions.exitCode, 0);
        QVERIFY2(missions.err.contains("FIFO"), missions.err.constData());
        const CliResult pass = cliData({"run", kReference, "--mission", "lift-off"}, data, 20'000);
        QCOMPARE(pass.exitCode, 4);
        QVERIFY2(pass.err.contains("the pass is not kept"), pass.err.constData());
        struct stat status {};
        QVERIFY(::stat(QFile::encodeName(data + "/ofs/progress.json").constData(), &status) == 0);
        QVERIFY(S_ISFIFO(status.st_mode));
    }

    void aFifoIncludeEndsTheAssembly() {
        QTemporaryDir d;
        makeFifo(d.filePath("pipe.asm"));
        const QString main = writeTemp(d, "main.asm", "include \"pipe.asm\"\nhalt\n");
        const CliResult r = cliWithin({"asm", main, "-o", d.filePath("main.bin")}, 20'000);
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("not a regular file"), r.err.constData());
        const CliResult g = cliWithin({"grade", "lift-off", main, "--csv", "-"}, 20'000);
        QCOMPARE(g.exitCode, 0);
        QVERIFY(g.out.contains("assembly-error"));
    }

    // ---- 8. Outputs over inputs
    // ------------------------------------------------------------------

    void noOutputOverwritesTheMissionOrAnInclude() {
        QTemporaryDir d;
        const QByteArray missionText =
            readAll(QString(OFS_SOURCE_DIR) + "/resources/missions/lift-off.json");
        const QString mission = writeTemp(d, "my.json", missionText);
        QCOMPARE(cli({"grade", mission, kReference, "--csv", mission}).exitCode, 3);
        QCOMPARE(readAll(mission), missionText);
        const QByteArray valText = "val: dd 1\n";
        const QString val = writeTemp(d, "val.asm", valText);
        const QString main = writeTemp(d, "main.asm", "include \"val.asm\"\nset r0, 1\nhalt\n");
        // A hard link to it is the same file under another name.
        const QString link = d.filePath("link.asm");
        QVERIFY(::link(QFile::encodeName(val).constData(), QFile::encodeName(link).constData()) ==
                0);
        const QList<QStringList> tries{{"asm", main, "-o", val},
                                       {"asm", main, "-o", link},
                                       {"exec", main, "--json", val},
                                       {"run", main, "--csv", val},
                                       {"run", main, "--record", val},
                                       {"run", main, "--json", val},
                                       {"grade", "lift-off", main, "--csv", val}};
        for (const QStringList& args : tries) {
            const CliResult r = cli(args);
            QVERIFY2(r.exitCode == 3, qPrintable(args.join(' ') + ": " + r.err));
            QVERIFY(r.err.contains("refusing to write over an input"));
            QCOMPARE(readAll(val), valText);
        }
    }

    void noOutputOverwritesTheProgressFile() {
        QTemporaryDir d;
        const QString data = d.filePath("data");
        QCOMPARE(cliData({"run", kReference, "--mission", "lift-off"}, data).exitCode, 0);
        const QString progress = data + "/ofs/progress.json";
        const QByteArray before = readAll(progress);
        QVERIFY(before.contains("lift-off"));
        const CliResult r =
            cliData({"run", kReference, "--mission", "lift-off", "--csv", progress}, data);
        QCOMPARE(r.exitCode, 3);
        QCOMPARE(readAll(progress), before);
    }

    // ---- 9. The progress file
    // --------------------------------------------------------------------

    // 8 runs at once, 10 passes each, of 80 missions: every pass is kept.
    void parallelPassesAreAllKept() {
        QTemporaryDir d;
        const QByteArray hello =
            readAll(QString(OFS_SOURCE_DIR) + "/resources/missions/hello-world.json");
        QVERIFY(hello.contains("\"id\": \"hello-world\""));
        for (int i = 0; i < 80; ++i) {
            QByteArray text = hello;
            text.replace("\"id\": \"hello-world\"", "\"id\": \"p" + QByteArray::number(i) + "\"");
            writeTemp(d, QString("p%1.json").arg(i), text);
        }
        const QString data = d.filePath("data");
        QList<QProcess*> writers;
        for (int w = 0; w < 8; ++w) {
            QString script;
            for (int k = 0; k < 10; ++k)
                script += QString("\"$0\" run programs/hello_world.asm --mission '%1' >/dev/null "
                                  "|| exit 1\n")
                              .arg(d.filePath(QString("p%1.json").arg(w * 10 + k)));
            auto* p = new QProcess(this);
            p->setWorkingDirectory(OFS_SOURCE_DIR);
            p->setProcessEnvironment(withData(data));
            p->start("/bin/sh", {"-c", script, OFS_CLI_PATH});
            writers << p;
        }
        for (QProcess* p : writers) {
            QVERIFY(p->waitForFinished(120'000));
            QCOMPARE(p->exitCode(), 0);
            delete p;
        }
        const QJsonObject missions =
            parseJson(readAll(data + "/ofs/progress.json"))["missions"].toObject();
        QCOMPARE(missions.size(), 80);
        for (int i = 0; i < 80; ++i)
            QVERIFY(missions[QString("p%1").arg(i)].toObject()["passed"].toBool());
        // No temporary file left beside it.
        for (const QString& name : filesIn(data + "/ofs"))
            QVERIFY2(name == "progress.json" || name == "progress.json.lock", qPrintable(name));
    }

    void aDamagedFileIsKeptAsideAndSaidSo() {
        QTemporaryDir d;
        const QString data = d.filePath("data");
        QDir().mkpath(data + "/ofs");
        const QString progress = data + "/ofs/progress.json";
        const QByteArray damaged = "{\"missions\": {\"hello-world\": {\"passed\": true}, \"x\": ";
        writeTemp(d, "data/ofs/progress.json", damaged);
        const CliResult missions = cliData({"missions"}, data);
        QCOMPARE(missions.exitCode, 0);
        QVERIFY2(missions.err.contains("invalid JSON"), missions.err.constData());
        const CliResult r = cliData({"run", kReference, "--mission", "lift-off"}, data);
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("the damaged file is kept as"), r.err.constData());
        QStringList aside = QDir(data + "/ofs").entryList({"progress.json.damaged-*"});
        QCOMPARE(aside.size(), 1);
        QCOMPARE(readAll(data + "/ofs/" + aside[0]), damaged);
        QVERIFY(parseJson(readAll(progress))["missions"]
                    .toObject()["lift-off"]
                    .toObject()["passed"]
                    .toBool());
        // Over 1 MiB: the same.
        writeTemp(d, "data/ofs/progress.json", QByteArray(2 << 20, ' '));
        const CliResult big = cliData({"run", kReference, "--mission", "lift-off"}, data);
        QCOMPARE(big.exitCode, 0);
        QVERIFY2(big.err.contains("larger than 1 MiB"), big.err.constData());
    }

    // "passed": "yes" silently dropped the entries after it.
    void aBadEntryIsReportedAndTheOthersKept() {
        QTemporaryDir d;
        const QString data = d.filePath("data");
        QDir().mkpath(data + "/ofs");
        writeTemp(d, "data/ofs/progress.json",
                  R"({"missions": {"a-first": {"passed": "yes"}, "hello-world": {"passed": true},
                      "karman-line": {"passed": true, "best": {}}}})");
        const CliResult missions = cliData({"missions"}, data);
        QVERIFY2(
            missions.err.contains("missions.a-first.passed: expected true or false, got \"yes\""),
            missions.err.constData());
        QVERIFY(missions.out.contains(" 1  [x]  hello-world"));
        QVERIFY(missions.out.contains(" 3  [x]  karman-line"));
        const CliResult r = cliData({"run", kReference, "--mission", "lift-off"}, data);
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.err.contains("kept as"));
        const QJsonObject kept =
            parseJson(readAll(data + "/ofs/progress.json"))["missions"].toObject();
        QVERIFY(kept["hello-world"].toObject()["passed"].toBool());
        QVERIFY(kept["karman-line"].toObject()["passed"].toBool());
        QVERIFY(kept["lift-off"].toObject()["passed"].toBool());
    }

    // The temporary name was fixed (progress.json.tmp) and followed a planted symlink.
    void thePlantedTemporaryNameIsNotFollowed() {
        QTemporaryDir d;
        const QString data = d.filePath("data");
        QDir().mkpath(data + "/ofs");
        const QString victim = writeTemp(d, "victim.txt", "precious\n");
        QVERIFY(QFile::link(victim, data + "/ofs/progress.json.tmp"));
        QCOMPARE(cliData({"run", kReference, "--mission", "lift-off"}, data).exitCode, 0);
        QCOMPARE(readAll(victim), QByteArray("precious\n"));
    }

    // A full disk: the pass is an error (exit 4), the old file stays whole. A tmpfs of 64 KiB,
    // filled, in a mount namespace of its own (skipped where none can be made).
    void aFullDiskKeepsTheOldFileAndFails() {
        if (QProcess::execute("unshare", {"-rm", "true"}) != 0)
            QSKIP("no mount namespace here (unshare -rm)");
        QTemporaryDir d;
        const QString data = d.filePath("data");
        QDir().mkpath(data + "/ofs");
        const QString script = QString(R"(set -e
mount -t tmpfs -o size=64k none "%1/ofs"
printf '{"missions": {"hello-world": {"passed": true, "best": {}}}}\n' > "%1/ofs/progress.json"
dd if=/dev/zero of="%1/ofs/fill" bs=4k 2>/dev/null || true
set +e
XDG_DATA_HOME="%1" "%2" run %3 --mission lift-off > /dev/null 2> "%1/err"
echo "rc=$?"
cat "%1/err"
cat "%1/ofs/progress.json"
ls -a "%1/ofs"
)")
                                   .arg(data, OFS_CLI_PATH, kReference);
        QProcess p;
        p.setWorkingDirectory(OFS_SOURCE_DIR);
        p.start("unshare", {"-rm", "sh", "-c", script});
        QVERIFY(p.waitForFinished(60'000));
        const QByteArray out = p.readAllStandardOutput();
        QVERIFY2(out.contains("rc=4"), out.constData());
        QVERIFY2(out.contains("No space left on device"), out.constData());
        QVERIFY2(out.contains(R"({"missions": {"hello-world": {"passed": true, "best": {}}}})"),
                 out.constData());
        // No temporary file left (the lock file stays).
        QVERIFY2(!QString(out).contains(QRegularExpression("progress\\.json\\.(?!lock)")),
                 out.constData());
    }

    // ---- 10. Signals
    // ------------------------------------------------------------------------------

    void everyTerminatingSignalRemovesTheTemporaryFile() {
        const QString spin = writeTemp(dir_, "spin.asm", "spin: jmp spin\n");
        for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM,
                              SIGXCPU, SIGXFSZ, SIGVTALRM, SIGPROF}) {
            QTemporaryDir d;
            QProcess p;
            p.setWorkingDirectory(OFS_SOURCE_DIR);
            // What the test runner ignores (SIGPIPE, often) would stay ignored in the child.
            p.setChildProcessModifier([] {
                for (int s = 1; s < 32; ++s)
                    ::signal(s, SIG_DFL);
            });
            p.start(OFS_CLI_PATH, {"run", spin, "--t-max", "1e9", "--until", "t-max", "--csv",
                                   d.filePath("out.csv")});
            QVERIFY(p.waitForStarted());
            QElapsedTimer timer;
            timer.start();
            while (!filesIn(d.path()).join(' ').contains("out.csv.ofs-") &&
                   timer.elapsed() < 20'000)
                QTest::qWait(20);
            QVERIFY2(filesIn(d.path()).join(' ').contains("out.csv.ofs-"), "no temporary file");
            ::kill(static_cast<pid_t>(p.processId()), sig);
            QVERIFY2(p.waitForFinished(20'000), qPrintable(QString("signal %1").arg(sig)));
            QCOMPARE(p.exitStatus(), QProcess::CrashExit); // ended by the signal, as sent
            QVERIFY2(
                filesIn(d.path()).isEmpty(),
                qPrintable(QString("signal %1 left %2").arg(sig).arg(filesIn(d.path()).join(' '))));
        }
    }

    // ---- 11. What a grade may show -----------------------------------------------------------

    void includesOutsideTheFolderAreFileErrorsWithoutContent() {
        QTemporaryDir d;
        QDir(d.path()).mkdir("class");
        const QString secret = writeTemp(d, "secret.txt", "SECRET-LINE\n");
        writeTemp(d, "class/abs.asm", ("include \"" + secret + "\"\nhalt\n").toUtf8());
        writeTemp(d, "class/up.asm", "include \"../secret.txt\"\nhalt\n");
        writeTemp(d, "class/etc.asm", "include \"/etc/passwd\"\nhalt\n");
        QVERIFY(QFile::link(secret, d.filePath("class/inside.txt")));
        writeTemp(d, "class/link.asm", "include \"inside.txt\"\nhalt\n");
        const CliResult r = cli({"grade", "lift-off", "--json", "-", d.filePath("class/abs.asm"),
                                 d.filePath("class/up.asm"), d.filePath("class/etc.asm"),
                                 d.filePath("class/link.asm")});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!r.out.contains("SECRET"));
        QVERIFY(!r.out.contains("root:"));
        const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(rows.size(), 4);
        for (const auto& row : rows) {
            QCOMPARE(row.toObject()["status"].toString(), QString("file-error"));
            QVERIFY(row.toObject()["reason"].toString().contains("outside the program's folder"));
        }
        QVERIFY(rows[1].toObject()["reason"].toString().contains("include \"../secret.txt\""));
        // The library is still there: leo.asm includes it.
        QVERIFY(
            cli({"grade", "lift-off", "programs/leo.asm", "--csv", "-"}).out.contains(",passed,"));
    }

    void binaryFilesAreNotProgramsAndAFolderIsItsPrograms() {
        QTemporaryDir d;
        QFile::copy(QString(OFS_SOURCE_DIR) + "/" + kReference, d.filePath("alice.asm"));
        writeTemp(d, "alice.bin", QByteArray("\x01\x00\x02\x00", 4));
        writeTemp(d, "notes.txt", "hello\n");
        const CliResult folder = cli({"grade", "lift-off", d.path(), "--csv", "-"});
        QCOMPARE(folder.exitCode, 0);
        QCOMPARE(folder.out.trimmed().split('\n').size(), 2); // the header and alice.asm
        const CliResult pattern = cli({"grade", "lift-off", d.path() + "/*", "--csv", "-"});
        QCOMPARE(pattern.out, folder.out);
        const CliResult named = cli({"grade", "lift-off", d.filePath("alice.bin"), "--csv", "-"});
        QVERIFY2(named.out.contains("alice.bin,file-error,not a program"), named.out.constData());
    }

    // ---- 12. The CSV --------------------------------------------------------------------------

    void theCsvCannotBeInjectedOrSplit() {
        QTemporaryDir d;
        const QString cr = writeTemp(d, "a\rb.asm", "halt\n");
        const QString formula = writeTemp(d, "=HYPERLINK(1).asm", "halt\n");
        const QString at = writeTemp(d, "@x.asm", "sett r0, 1\nhalt\n");
        const CliResult r = cli({"grade", "hello-world", cr, formula, at, "--csv", "-"});
        QCOMPARE(r.exitCode, 0);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 4);
        QVERIFY(!r.out.contains('\r'));
        QVERIFY2(lines[1].contains("a\\x0Db.asm"), lines[1].constData());
        // Every text cell starting with =, +, -, @ is led by a quote.
        QVERIFY2(lines[2].contains(",'=HYPERLINK(1)"), lines[2].constData()); // student column
        QVERIFY(!lines[2].contains(",=") && !lines[3].contains(",@"));
        // The assembler's hint is kept.
        QVERIFY2(lines[3].contains("did you mean"), lines[3].constData());
    }

    void numbersAreShortestAndTheTerminalHasASummary() {
        const CliResult csv = cli({"grade", "lift-off", kReference, "--csv", "-"});
        const QList<QByteArray> cells = csv.out.trimmed().split('\n')[1].split(',');
        QCOMPARE(cells[1], QByteArray("passed"));
        QVERIFY2(cells[3].size() <= 6, cells[3].constData()); // 9.792, not 9.7919999999999998
        QCOMPARE(csv.out.trimmed().split('\n')[0],
                 QByteArray("file,status,reason,climb_s,student"));
        QCOMPARE(cells[4], QByteArray("lift-off"));
        QVERIFY(csv.err.contains("1 of 1 passed"));
        const CliResult table = cli({"grade", "lift-off", kReference, "missing.asm"});
        QVERIFY2(table.out.endsWith("1 of 2 passed (1 file-error)\n"), table.out.constData());
    }

    void aRosterNamesTheStudents() {
        QTemporaryDir d;
        const QString roster = writeTemp(
            d, "roster.csv", QString("file,student\n%1,\"Doe, Jane\"\n").arg(kReference).toUtf8());
        const CliResult r = cli(
            {"grade", "lift-off", kReference, "missing.asm", "--roster", roster, "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(rows[0].toObject()["student"].toString(), QString("Doe, Jane"));
        QCOMPARE(rows[1].toObject()["student"].toString(), QString());
    }

    // ---- Messages -------------------------------------------------------------------------------

    void aHugeStopWhenIsEchoedClipped() {
        const QString value = "altitude < " + QString(100'000, '1') + "x";
        const CliResult r = cli({"run", "programs/hello_world.asm", "--stop-when", value});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.size() < 1000, r.err.left(300).constData());
    }

    void aConditionNamesAWholeCharacterAndAControlByte() {
        QTemporaryDir d;
        const QString u = writeTemp(d, "u.json", R"({"id": "u", "title": "U", "briefing": "x",
            "objectives": [{"id": "a", "text": "t", "when": "altitude > 1 ü"}]})");
        const CliResult r = cli({"grade", u, kReference});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("unexpected character 'ü'"), r.err.constData());
        const QString nul = writeTemp(d, "n.json", R"({"id": "n", "title": "N", "briefing": "x",
            "objectives": [{"id": "a", "text": "t", "when": "altitude > 1 \u0000 more"}]})");
        const CliResult n = cli({"grade", nul, kReference});
        QCOMPARE(n.exitCode, 5);
        QVERIFY2(n.err.contains("unexpected character byte 0x00"), n.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliFiles)
#include "test_cli_files.moc"
