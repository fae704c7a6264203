// SPDX-License-Identifier: GPL-3.0-or-later
// ofs-cli grade, missions and run --mission, run as a teacher and a student would: a class
// folder with a file for every status, the table, CSV and JSON, the same rows whatever the
// number of threads, and the progress file.
#include "cli_test_support.h"

#include <QDir>
#include <QJsonArray>
#include <QProcessEnvironment>
#include <QTest>

namespace {

// ofs-cli with its user data in `dataHome` (so the progress file is the test's own).
CliResult cliWithData(const QStringList& args, const QString& dataHome) {
    QProcess p;
    p.setWorkingDirectory(OFS_SOURCE_DIR);
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_DATA_HOME", dataHome);
    p.setProcessEnvironment(env);
    p.start(OFS_CLI_PATH, args);
    if (!p.waitForFinished(120'000)) qFatal("ofs-cli did not finish");
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}

const char* kReference = "tests/data/missions/lift-off.asm";

} // namespace

class TestCliGrade : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString data_;
    QStringList class_; // the fixture class, one file per case
    QStringList statuses_;

private slots:
    // Programs are read as ofs-cli run reads them: leo.asm includes the guidance library, and
    // a .pl0 is compiled (ballistic.pl0 is ballistic.asm's flight).
    void gradesProgramsWithIncludesAndFlightPl0() {
        const CliResult r = cli({"grade", "karman-line", "programs/ballistic.pl0",
                                 "programs/ballistic.asm", "--csv", "-"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("programs/ballistic.pl0,passed"), r.out.constData());
        QVERIFY2(r.out.contains("programs/ballistic.asm,passed"), r.out.constData());
        const CliResult leo = cli({"grade", "lift-off", "programs/leo.asm", "--csv", "-"});
        QCOMPARE(leo.exitCode, 0);
        QVERIFY2(leo.out.contains("programs/leo.asm,passed"), leo.out.constData());
    }
    void initTestCase() {
        QVERIFY(dir_.isValid());
        data_ = dir_.filePath("data");
        const QString ref = QString(OFS_SOURCE_DIR) + "/" + kReference;
        const auto add = [this](const QString& path, const char* status) {
            class_ << path;
            statuses_ << status;
        };
        add(ref, "passed");
        add(QString(OFS_SOURCE_DIR) + "/resources/missions/lift-off.asm", "failed");
        add(writeTemp(dir_, "typo.asm", "set r0\nhalt\n"), "assembly-error");
        add(writeTemp(dir_, "fault.asm", "set r0, 1\nset r1, 0\ndiv r0, r1\nhalt\n"), "fault");
        add(writeTemp(dir_, "forever.asm", "spin: jmp spin\n"), "failed");
        add(writeTemp(dir_, "binary.asm",
                      QByteArray("\x7f"
                                 "ELF\0\0\x01\x02",
                                 8)),
            "file-error"); // not a program
        add(dir_.filePath("missing.asm"), "file-error");
        QDir(dir_.path()).mkdir("folder.asm");
        add(dir_.filePath("folder.asm"), "file-error");
        // Recordings: with the mission, without one, of another mission, and tampered with.
        const QString good = dir_.filePath("good.ofsflight");
        QCOMPARE(
            cliWithData({"run", ref, "--mission", "lift-off", "--record", good}, data_).exitCode,
            0);
        add(good, "passed");
        const QString plain = dir_.filePath("plain.ofsflight");
        QCOMPARE(cli({"run", ref, "--t-max", "30", "--record", plain}).exitCode, 0);
        add(plain, "passed");
        const QString other = dir_.filePath("other.ofsflight");
        QCOMPARE(cliWithData({"run", "programs/ballistic.asm", "--mission", "karman-line",
                              "--record", other},
                             data_)
                     .exitCode,
                 0);
        add(other, "failed");
        QByteArray text = readAll(good);
        QVERIFY(text.contains("fset f2, 0.3"));
        text.replace("fset f2, 0.3", "fset f2, 0.4");
        add(writeTemp(dir_, "tampered.ofsflight", text), "replay-diverged");
        QVERIFY(class_.size() >= 8);
    }

    void everyFileGetsARowWithItsStatus() {
        const CliResult r = cli(QStringList{"grade", "lift-off", "--json", "-"} + class_);
        QCOMPARE(r.exitCode, 0);
        const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(rows.size(), class_.size());
        for (int i = 0; i < rows.size(); ++i) {
            const QJsonObject row = rows[i].toObject();
            QCOMPARE(row["file"].toString(), class_[i]);
            QCOMPARE(row["status"].toString(), statuses_[i]);
            QCOMPARE(row["mission"].toString(), QString("lift-off"));
            QCOMPARE(row["reason"].toString().isEmpty(), statuses_[i] == "passed");
            QCOMPARE(row["objectives"].toObject()["climb"].isDouble(), statuses_[i] == "passed");
        }
        QVERIFY(rows[4].toObject()["reason"].toString().contains("was not met by 60.000 s"));
        QVERIFY(rows[10].toObject()["reason"].toString().contains("mission 'karman-line'"));
        QVERIFY(rows[3].toObject()["reason"].toString().contains("line 3"));
    }

    void theCsvHasAColumnPerObjectiveAndScore() {
        const CliResult r = cli({"grade", "frugal-orbit", "--csv", "-", kReference,
                                 "resources/missions/frugal-orbit.asm"});
        QCOMPARE(r.exitCode, 0);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 3);
        QCOMPARE(lines[0],
                 QByteArray("file,status,reason,orbit_s,propellant_t,program_bytes,student"));
        // Straight up is no orbit: no time, no scores.
        QVERIFY(lines[1].startsWith("tests/data/missions/lift-off.asm,failed,"));
        QVERIFY(lines[1].endsWith(",,,,lift-off"));
    }

    void theRowsAreTheSameOnOneThreadOrMany() {
        const CliResult one =
            cli(QStringList{"grade", "lift-off", "--csv", "-", "--jobs", "1"} + class_);
        const CliResult many =
            cli(QStringList{"grade", "lift-off", "--csv", "-", "--jobs", "5"} + class_);
        QCOMPARE(one.exitCode, 0);
        QCOMPARE(many.out, one.out);
    }

    void aTerminalGetsATable() {
        const CliResult r = cli({"grade", "lift-off", kReference, "missing.asm"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.startsWith("Mission lift-off: Lift-off\n"));
        QVERIFY(r.out.contains("passed"));
        QVERIFY(r.out.contains("file-error"));
    }

    void aBadMissionIsExitFiveAndAMissingOneFour() {
        const QString bad = writeTemp(dir_, "bad.json",
                                      R"({"id": "b", "title": "B", "briefing": "x",
                                          "objectives": [{"id": "a", "text": "t",
                                          "when": "altitud > 1"}]})");
        const CliResult r = cli({"grade", bad, kReference});
        QCOMPARE(r.exitCode, 5);
        QVERIFY(r.err.contains("bad.json: objectives[0].when: column 1: unknown name 'altitud'"));
        QCOMPARE(cli({"grade", "no-such-mission", kReference}).exitCode, 4);
        QCOMPARE(cli({"grade", "lift-off"}).exitCode, 3);
    }

    void runWithAMissionReportsItAndKeepsThePass() {
        const QString home = dir_.filePath("student");
        const CliResult before = cliWithData({"missions"}, home);
        QCOMPARE(before.exitCode, 0);
        QVERIFY(before.out.contains(" 1  [ ]  hello-world      Hello world"));
        QVERIFY(before.out.contains("10  [ ]  frugal-orbit"));
        QVERIFY(before.out.contains("11  [ ]  booster-landing"));
        const CliResult run =
            cliWithData({"run", kReference, "--mission", "lift-off", "--json", "-"}, home);
        QCOMPARE(run.exitCode, 0);
        const QJsonObject mission = parseJson(run.out)["mission"].toObject();
        QCOMPARE(mission["status"].toString(), QString("passed"));
        QCOMPARE(mission["objectives"].toArray()[0].toObject()["id"].toString(), QString("climb"));
        QVERIFY(mission["objectives"].toArray()[0].toObject()["met_s"].toDouble() > 1.0);
        QCOMPARE(parseJson(run.out)["outcome"].toString(), QString("mission"));
        const CliResult text = cliWithData({"run", kReference, "--mission", "lift-off"}, home);
        QVERIFY(text.out.contains("Mission       lift-off: passed at "));
        const CliResult after = cliWithData({"missions"}, home);
        QVERIFY(after.out.contains(" 2  [x]  lift-off"));
        QVERIFY(after.out.contains(" 3  [ ]  karman-line"));
        QVERIFY(QFile::exists(home + "/ofs/progress.json"));
    }

    void aFailedRunIsNotKept() {
        const QString home = dir_.filePath("other-student");
        const CliResult run =
            cliWithData({"run", "resources/missions/lift-off.asm", "--mission", "lift-off"}, home);
        QCOMPARE(run.exitCode, 0);
        QVERIFY(run.out.contains("FAILED: 'Climb above 1 km' was not met by 60.000 s"));
        QVERIFY(!QFile::exists(home + "/ofs/progress.json"));
    }

    // issue 24.1: the scenario is compared by its content; the name in the file proves nothing.
    void aRecordingsScenarioIsComparedByContentNotName() {
        const QString scenario =
            writeTemp(dir_, "earth.json", R"({"preset":"earth","rocket":{"max_thrust_mn":5}})");
        const QString easy = dir_.filePath("easy.ofsflight");
        QCOMPARE(cli({"run", kReference, "--scenario", scenario, "--t-max", "60", "--record", easy})
                     .exitCode,
                 0);
        QByteArray text = readAll(easy);
        const QByteArray source = "\"source\": \"" + scenario.toUtf8() + "\"";
        QVERIFY(text.contains(source));
        text.replace(source, "\"source\": \"earth\"");
        const QString renamed = writeTemp(dir_, "renamed.ofsflight", text);
        const CliResult r = cli({"grade", "lift-off", "--json", "-", easy, renamed});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(rows.size(), 2);
        for (const QJsonValue& row : rows) {
            QCOMPARE(row["status"].toString(), QString("wrong-conditions"));
            QVERIFY2(row["reason"].toString().contains("rocket.max_thrust_mn differs"),
                     qPrintable(row["reason"].toString()));
        }
        // The same content under another name is the mission's scenario.
        const QString same = writeTemp(dir_, "same-earth.json", R"({"preset":"earth"})");
        const QString honest = dir_.filePath("same-earth.ofsflight");
        QCOMPARE(cli({"run", kReference, "--scenario", same, "--t-max", "60", "--record", honest})
                     .exitCode,
                 0);
        const CliResult ok = cli({"grade", "lift-off", "--csv", "-", honest});
        QVERIFY2(ok.out.contains(",passed,"), ok.out.constData());
    }

    // issue 24.2: the clock is the mission's.
    void aFasterClockIsRefusedAndGradedWrongConditions() {
        const QString slow = writeTemp(dir_, "slow.pl0",
                                       "var i;\nbegin\n  i := 0;\n  while i < 2000000 do i := i + "
                                       "1;\n  thrust(0.3)\nend.\n");
        const QString home = dir_.filePath("fast-student");
        const QString fast = dir_.filePath("fast.ofsflight");
        const CliResult run = cliWithData(
            {"run", slow, "--clock", "100000000", "--mission", "lift-off", "--record", fast}, home);
        QCOMPARE(run.exitCode, 3);
        QVERIFY2(run.err.contains("--clock"), run.err.constData());
        QVERIFY(!QFile::exists(fast));
        QVERIFY(!QFile::exists(home + "/ofs/progress.json"));
        // Without --mission it flies; grading then refuses the clock.
        QCOMPARE(
            cli({"run", slow, "--clock", "100000000", "--t-max", "60", "--record", fast}).exitCode,
            0);
        // And the clock of a mission's own recording edited to the fast one.
        QByteArray text = readAll(dir_.filePath("good.ofsflight")); // flown with --mission lift-off
        QVERIFY(text.contains("\"clock_hz\": 100000,"));
        text.replace("\"clock_hz\": 100000,", "\"clock_hz\": 100000000,");
        const QString edited = writeTemp(dir_, "fast-edited.ofsflight", text);
        const CliResult r = cli({"grade", "lift-off", "--json", "-", fast, edited});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(rows.size(), 2);
        for (const QJsonValue& row : rows) {
            QCOMPARE(row["status"].toString(), QString("wrong-conditions"));
            QVERIFY2(row["reason"].toString().contains("100000000 Hz"),
                     qPrintable(row["reason"].toString()));
        }
        // The slow program at the mission's clock simply fails.
        QVERIFY(cli({"grade", "lift-off", "--csv", "-", slow}).out.contains(",failed,"));
    }

    // issue 24.3: a mission whose scenario is its own object grades as a preset mission does.
    void aMissionWithAnInlineScenarioGradesItsOwnRecordings() {
        const QString mission = writeTemp(dir_, "south.json", R"({"id": "south", "title": "S",
            "briefing": "x", "scenario": {"preset": "earth", "launch_site": {"lat_deg": -10}},
            "t_max_s": 60, "objectives": [{"id": "climb", "text": "Climb above 1 km",
            "when": "altitude > 1"}]})");
        const QString home = dir_.filePath("south-student");
        const QString flown = dir_.filePath("south.ofsflight");
        QCOMPARE(cliWithData({"run", kReference, "--mission", mission, "--record", flown}, home)
                     .exitCode,
                 0);
        const CliResult replay = cli({"run", "--replay", flown});
        QVERIFY2(replay.exitCode == 0, replay.err.constData());
        const CliResult r = cli({"grade", mission, "--json", "-", flown,
                                 dir_.filePath("plain.ofsflight") /* in earth */});
        QCOMPARE(r.exitCode, 0);
        const QJsonArray rows = QJsonDocument::fromJson(r.out).array();
        QCOMPARE(rows.size(), 2);
        QCOMPARE(rows[0]["status"].toString(), QString("passed"));
        QCOMPARE(rows[1]["status"].toString(), QString("wrong-conditions"));
        QVERIFY2(rows[1]["reason"].toString().contains("launch_site.lat_deg"),
                 qPrintable(rows[1]["reason"].toString()));
    }

    // issue 24.4: an edited mission of the same id judges the honest flight again.
    void anEditedMissionRejudgesTheSameFlight() {
        QByteArray shipped = readAll(QString(OFS_SOURCE_DIR) + "/resources/missions/lift-off.json");
        QVERIFY(shipped.contains("\"by_s\": 60"));
        QDir(dir_.path()).mkpath("strict");
        QDir(dir_.path()).mkpath("lenient");
        QByteArray strict = shipped, lenient = shipped;
        strict.replace("\"by_s\": 60", "\"by_s\": 5");
        lenient.replace("\"by_s\": 60", "\"by_s\": 30");
        const QString strictFile = writeTemp(dir_, "strict/lift-off.json", strict);
        const QString lenientFile = writeTemp(dir_, "lenient/lift-off.json", lenient);
        const QString good = dir_.filePath("good.ofsflight");
        const CliResult s = cli({"grade", strictFile, "--json", "-", good});
        const QJsonObject strictRow = QJsonDocument::fromJson(s.out).array()[0].toObject();
        QCOMPARE(strictRow["status"].toString(), QString("failed"));
        QVERIFY2(strictRow["reason"].toString().contains("by 5.000 s"),
                 qPrintable(strictRow["reason"].toString()));
        const CliResult l = cli({"grade", lenientFile, "--json", "-", good});
        QCOMPARE(QJsonDocument::fromJson(l.out).array()[0].toObject()["status"].toString(),
                 QString("passed"));
        // The tampered one stays what it is.
        const CliResult t =
            cli({"grade", lenientFile, "--json", "-", dir_.filePath("tampered.ofsflight")});
        QCOMPARE(QJsonDocument::fromJson(t.out).array()[0].toObject()["status"].toString(),
                 QString("replay-diverged"));
    }

    // issue 24.13: a mission that a program doing nothing passes is no mission.
    // booster-landing's id is longer than the others': every title still starts in one column.
    void missionsListsTheTitlesInOneColumn() {
        const CliResult r = cli({"missions"});
        QCOMPARE(r.exitCode, 0);
        int column = -1;
        for (const QByteArray& line : r.out.split('\n')) {
            if (!line.contains("[ ]") && !line.contains("[x]")) continue;
            int title = static_cast<int>(line.indexOf(' ', 9)); // "11  [ ]  " then the id
            while (title < line.size() && line[title] == ' ')
                ++title;
            if (column < 0) column = title;
            QVERIFY2(title == column, line.constData());
        }
        QVERIFY(r.out.contains("booster-landing  Booster landing"));
    }

    void missionsCheckFailsAMissionThatHaltPasses() {
        const QString empty = writeTemp(dir_, "empty.json", R"({"id": "empty", "title": "E",
            "briefing": "x", "objectives": [{"id": "low", "text": "Stay low",
            "when": "altitude < 1"}]})");
        const CliResult r = cli({"missions", "--check", empty});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("empty.json: a program that does nothing (halt) passes the "
                                "mission: objectives[0] 'low' (altitude < 1) is met at 0.000 s"),
                 r.err.constData());
        const CliResult ok = cli({"missions", "--check", "resources/missions/lift-off.json"});
        QCOMPARE(ok.exitCode, 0);
        QVERIFY(ok.out.contains("resources/missions/lift-off.json: ok"));
        const QString moon = writeTemp(dir_, "moon.json", R"({"id": "moon", "title": "M",
            "briefing": "x", "objectives": [{"id": "near", "text": "Near the Moon",
            "when": "moon_dist < 100"}]})");
        const CliResult m = cli({"missions", "--check", moon});
        QCOMPARE(m.exitCode, 5);
        QVERIFY2(m.err.contains("moon.json: objectives[0].when: 'moon_dist' reads 0"),
                 m.err.constData());
    }

    void aComputerOnlySummaryHasNoRocket() {
        const CliResult run = cliWithData(
            {"run", "programs/hello_world.asm", "--mission", "hello-world"}, dir_.filePath("vm2"));
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(!run.out.contains("Mass") && !run.out.contains("Orbit") &&
                     !run.out.contains("Highest"),
                 run.out.constData());
    }

    // The JSON summary of the computer alone has no rocket either: no mass, orbit or altitude.
    void aComputerOnlyJsonSummaryHasNoRocket() {
        const CliResult run = cliWithData(
            {"run", "programs/hello_world.asm", "--mission", "hello-world", "--json", "-"},
            dir_.filePath("vm3"));
        QCOMPARE(run.exitCode, 0);
        const QJsonObject summary = QJsonDocument::fromJson(run.out).object();
        QVERIFY2(!summary.isEmpty(), run.out.constData());
        for (const char* key : {"mass_t", "apogee_km", "altitude_km", "max_altitude_km",
                                "propellant_t", "speed_kmps"})
            QVERIFY2(!summary.contains(QLatin1String(key)), key);
        QVERIFY(summary.contains(QStringLiteral("vm")));
    }

    void theComputerOnlyMissionSaysSoAndHitsNoGround() {
        const CliResult run = cliWithData(
            {"run", "programs/hello_world.asm", "--mission", "hello-world"}, dir_.filePath("vm"));
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.out.startsWith("Flight of programs/hello_world.asm in scenario vm-only: the "
                                    "mission was decided at 0.004 s"),
                 qPrintable(run.out));
        QVERIFY(run.out.contains("hello-world: passed at 0.004 s"));
        QVERIFY(!run.out.contains("impact"));
    }
};

QTEST_GUILESS_MAIN(TestCliGrade)
#include "test_cli_grade.moc"
