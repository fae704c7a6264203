// SPDX-License-Identifier: GPL-3.0-or-later
// `ofs-cli run` as a teacher uses it: summary JSON, CSV, exit codes, scenario errors.
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "cli_test_support.h"

#include <csignal>
#include <sys/types.h>

class TestCliRun : public QObject {
    Q_OBJECT
private slots:
    void ballisticSummaryHasEveryKey() {
        const CliResult r = cli({"run", "programs/ballistic.asm", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        for (const char* key :
             {"outcome", "t_end_s", "vm", "max_altitude_km", "apogee_km", "perigee_km",
              "eccentricity", "inclination_deg", "period_s", "speed_kmps", "mass_t", "propellant_t",
              "commands_executed", "events", "impact"})
            QVERIFY2(j.contains(key), key);
        QCOMPARE(j["outcome"].toString(), "impact");
        const QJsonObject vm = j["vm"].toObject();
        QCOMPARE(vm["state"].toString(), "halted");
        QVERIFY(vm["fault"].isNull());
        QVERIFY(vm["instructions"].toDouble() > 0);
        QVERIFY(j["max_altitude_km"].toDouble() > 100.0);
        const QJsonObject impact = j["impact"].toObject();
        for (const char* key : {"t_s", "speed_kmps", "lat_deg", "lon_deg"})
            QVERIFY2(impact.contains(key), key);
        QCOMPARE(j["commands_executed"].toInt(), 3);
        const QJsonObject first = j["events"].toArray().first().toObject();
        for (const char* key : {"t_s", "kind", "text"})
            QVERIFY2(first.contains(key), key);
    }
    // Flight PL/0 flies like assembly: ballistic.pl0 is ballistic.asm line for line, and its
    // flight is the same to the last digit; its recording replays from the PL/0 text.
    void aPl0ProgramFliesLikeItsAssemblyTwin() {
        const CliResult a = cli({"run", "programs/ballistic.asm", "--json", "-"});
        const CliResult p = cli({"run", "programs/ballistic.pl0", "--json", "-"});
        QCOMPARE(p.exitCode, 0);
        const QJsonObject ja = parseJson(a.out), jp = parseJson(p.out);
        for (const char* key : {"outcome", "t_end_s", "max_altitude_km", "impact", "commands"})
            QVERIFY2(ja[key] == jp[key], key);
        QTemporaryDir dir;
        const QString flight = dir.filePath("p.ofsflight");
        QCOMPARE(
            cli({"run", "programs/ballistic.pl0", "--t-max", "30", "--record", flight}).exitCode,
            0);
        const CliResult rep = cli({"run", "--replay", flight});
        QCOMPARE(rep.exitCode, 0);
        QVERIFY2(rep.err.contains("bit for bit"), rep.err.constData());
    }

    void compileWritesCommentedAssemblyAndAsmListsPl0Lines() {
        const CliResult c = cli({"compile", "programs/ballistic.pl0", "-o", "-"});
        QCOMPARE(c.exitCode, 0);
        QVERIFY2(c.out.contains("; 7: thrust(0.3);"), c.out.constData());
        QVERIFY(c.out.contains("cmd r13,"));
        const CliResult l =
            cli({"asm", "programs/ballistic.pl0", "--listing", "-o", "/tmp/ofs_pl0_listing.bin"});
        QCOMPARE(l.exitCode, 0);
        QVERIFY2(l.out.contains("; 7: thrust(0.3);"), l.out.constData());
        QVERIFY(l.out.contains("0000  "));
        QFile::remove("/tmp/ofs_pl0_listing.bin");
        QTemporaryDir dir;
        const QString bad = dir.filePath("bad.pl0");
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("var h: real;\nbegin\n  h := altitud\nend.\n");
        f.close();
        const CliResult e = cli({"compile", bad});
        QCOMPARE(e.exitCode, 1);
        QVERIFY2(e.err.contains(
                     "bad.pl0:3:8: error: 'altitud' is not declared (did you mean 'altitude'?)"),
                 e.err.constData());
    }

    void untilHaltEndsAtTheHalt() {
        const CliResult r =
            cli({"run", "programs/ballistic.asm", "--until", "halt", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["outcome"].toString(), "halt");
        QVERIFY(j["t_end_s"].toDouble() < 120.0);
        QVERIFY(j["impact"].isNull());
    }
    void stopWhenEndsTheFlightAtAFlightWatchpoint() {
        const CliResult r = cli({"run", "programs/ballistic.asm", "--stop-when", "altitude > 50",
                                 "--stop-when", "event apogee", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["outcome"].toString(), "watch");
        QCOMPARE(j["stopped_by"].toString(), "altitude > 50");
        const QJsonArray events = j["events"].toArray();
        for (const QJsonValue& e : events)
            QVERIFY(e.toObject()["kind"].toString() != "apogee");
        const CliResult apogee =
            cli({"run", "programs/ballistic.asm", "--stop-when", "event apogee"});
        QCOMPARE(apogee.exitCode, 0);
        QVERIFY2(apogee.out.contains("stopped by 'event apogee' at"), qPrintable(apogee.out));
    }
    void aBadStopWhenIsAUsageErrorWithAHint() {
        const CliResult r = cli({"run", "programs/ballistic.asm", "--stop-when", "event apogy"});
        QCOMPARE(r.exitCode, 3);
        QVERIFY2(r.err.contains("did you mean 'apogee'?"), qPrintable(r.err));
    }
    void tMaxEndsTheFlight() {
        const CliResult r = cli({"run", "programs/ballistic.asm", "--t-max", "30", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["outcome"].toString(), "t-max");
        QCOMPARE(j["t_end_s"].toDouble(), 30.0);
    }
    void csvHasTheSpecColumnsAndFinalRow() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("t.csv");
        const CliResult r = cli({"run", "programs/ballistic.asm", "--t-max", "10.05", "--csv", csv,
                                 "--sample-hz", "2", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        const QList<QByteArray> header = lines.first().split(',');
        for (const char* column :
             {"t_s", "altitude_km", "pos_x_km", "pos_y_km", "pos_z_km", "vel_x_kmps", "vel_y_kmps",
              "vel_z_kmps", "speed_kmps", "mass_t", "propellant_t", "thrust_MN", "apogee_km",
              "perigee_km", "qbar_kPa", "mach", "accel_mps2"})
            QVERIFY2(header.contains(column), column);
        QCOMPARE(lines.size(), 1 + 21 + 1); // header, 0..10 s at 2 Hz, the final state at 10.052
        QVERIFY(lines.last().startsWith("10.052"));
    }
    void csvNumbersReadBackExactly() {
        QTemporaryDir dir;
        const QString csv = dir.filePath("t.csv");
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--t-max", "5", "--csv", csv}).exitCode, 0);
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = f.readAll().trimmed().split('\n');
        const QList<QByteArray> header = lines.first().split(',');
        const QList<QByteArray> row = lines.last().split(',');
        QCOMPARE(row.size(), header.size());
        for (qsizetype i = 0; i < row.size(); ++i) {
            const QByteArray& cell = row[i];
            // 5 s into a vertical climb: the inclination has no meaning, its cell is empty.
            if (cell.isEmpty()) {
                QCOMPARE(header[i], QByteArray("inclination_deg"));
                continue;
            }
            bool ok = false;
            const double v = cell.toDouble(&ok);
            QVERIFY(ok);
            QCOMPARE(QByteArray::number(v, 'g', 17).toDouble(), v);
        }
    }
    void sameRunTwiceGivesIdenticalCsv() {
        QTemporaryDir dir;
        const QString a = dir.filePath("a.csv"), b = dir.filePath("b.csv");
        QCOMPARE(cli({"run", "programs/leo.asm", "--t-max", "300", "--csv", a}).exitCode, 0);
        QCOMPARE(cli({"run", "programs/leo.asm", "--t-max", "300", "--csv", b}).exitCode, 0);
        QFile fa(a), fb(b);
        QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
        QCOMPARE(fa.readAll(), fb.readAll());
    }
    void vmFaultExitsTwo() {
        QTemporaryDir dir;
        const QString path = writeTemp(dir, "f.asm", "set r0, TM_ALTITUDE\nfst r0, f0\nhalt\n");
        const CliResult r = cli({"run", path, "--json", "-"});
        QCOMPARE(r.exitCode, 2);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["outcome"].toString(), "fault");
        const QJsonObject fault = j["vm"].toObject()["fault"].toObject();
        QCOMPARE(fault["kind"].toString(), "telemetry-write");
        QCOMPARE(fault["line"].toInt(), 2);
    }
    void assemblyErrorsExitOne() {
        const CliResult r = cli({"run", "tests/data/listing_5_3.asm"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("did you mean 'vxor'?"));
    }
    void assemblyErrorsAreInTheJsonForAGradingScript() {
        for (const char* command : {"run", "exec"}) {
            const CliResult r = cli({command, "tests/data/listing_5_3.asm", "--json", "-"});
            QCOMPARE(r.exitCode, 1);
            const QJsonObject j = parseJson(r.out);
            QCOMPARE(j["state"].toString(), QStringLiteral("assembly-errors"));
            const QJsonObject d = j["diagnostics"].toArray().at(0).toObject();
            QCOMPARE(d["severity"].toString(), QStringLiteral("error"));
            QCOMPARE(d["line"].toInt(), 7);
            QCOMPARE(d["column"].toInt(), 9);
            QVERIFY(d["hint"].toString().contains(QStringLiteral("vxor")));
        }
    }
    void badScenarioNamesTheFieldAndExitsFive() {
        QTemporaryDir dir;
        const QString path =
            writeTemp(dir, "s.json", R"({"preset": "earth", "rocket": {"dry_mass_t": "abc"}})");
        const CliResult r = cli({"run", "programs/ballistic.asm", "--scenario", path});
        QCOMPARE(r.exitCode, 5);
        QVERIFY2(r.err.contains("rocket.dry_mass_t"), r.err.constData());
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--scenario", "nosuch"}).exitCode, 5);
    }
    void scenarioFileOverridesOnlyWhatItNames() {
        QTemporaryDir dir;
        const QString path =
            writeTemp(dir, "s.json", R"({"preset": "leo-400", "vm": {"clock_hz": 1000000}})");
        const CliResult r = cli(
            {"run", "programs/ballistic.asm", "--scenario", path, "--t-max", "2", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QVERIFY(j["max_altitude_km"].toDouble() > 390.0); // still the preset's orbit
        QVERIFY(j["vm"].toObject()["instructions"].toDouble() > 1'000'000);
    }
    void badUsageExitsThree() {
        QCOMPARE(cli({"run"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--until", "never"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--clock", "5"}).exitCode, 3);
    }
    void helpDescribesTheCommand() {
        const CliResult r = cli({"run", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.startsWith("usage: ofs-cli run"));
        QVERIFY(r.out.contains("--replay FILE"));
        QVERIFY(r.out.contains("6 the replay diverged"));
    }
    // Recordings: --record writes one, --replay flies it again and checks every digest.
    void recordThenReplayReproducesBitForBit() {
        QTemporaryDir dir;
        const QString flight = dir.filePath("b.ofsflight");
        const CliResult rec = cli({"run", "programs/ballistic.asm", "--scenario", "leo-400",
                                   "--t-max", "40", "--record", flight, "--json", "-"});
        QCOMPARE(rec.exitCode, 0);
        const QJsonObject recorded = parseJson(rec.out);
        QFile f(flight);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject doc = parseJson(f.readAll());
        QCOMPARE(doc["format"].toString(), "ofsflight");
        QCOMPARE(doc["version"].toInt(), 4); // Recording::kVersion
        QVERIFY(!doc["build"].toString().isEmpty());
        QCOMPARE(doc["scenario"].toObject()["source"].toString(), "leo-400");
        QCOMPARE(doc["checkpoints"].toArray().size(), 41); // t = 0 to 40 s, one a second
        QVERIFY(doc["programs"].toArray()[0].toObject()["text"].toString().contains("halt"));

        const CliResult rep = cli({"run", "--replay", flight, "--json", "-"});
        QCOMPARE(rep.exitCode, 0);
        QVERIFY2(rep.err.contains("bit for bit"), rep.err.constData());
        QJsonObject replayed = parseJson(rep.out);
        QVERIFY(replayed["replay"].toObject()["reproduced"].toBool());
        replayed.remove("replay");
        QCOMPARE(replayed, recorded); // the same summary, to the last digit
    }
    void replayWritesTheCsvToo() {
        QTemporaryDir dir;
        const QString flight = dir.filePath("b.ofsflight");
        const QString a = dir.filePath("a.csv");
        const QString b = dir.filePath("b.csv");
        QCOMPARE(
            cli({"run", "programs/ballistic.asm", "--t-max", "20", "--record", flight, "--csv", a})
                .exitCode,
            0);
        QCOMPARE(cli({"run", "--replay", flight, "--csv", b}).exitCode, 0);
        QFile fa(a), fb(b);
        QVERIFY(fa.open(QIODevice::ReadOnly) && fb.open(QIODevice::ReadOnly));
        const QByteArray rows = fa.readAll();
        QVERIFY(rows.count('\n') > 200);
        QCOMPARE(fb.readAll(), rows);
    }
    void tamperedRecordingNamesTheFirstDivergentTick() {
        QTemporaryDir dir;
        const QString flight = dir.filePath("b.ofsflight");
        QCOMPARE(
            cli({"run", "programs/ballistic.asm", "--t-max", "30", "--record", flight}).exitCode,
            0);
        QFile f(flight);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject doc = parseJson(f.readAll());
        f.close();
        // A manual thrust cut at t = 12 s that the recorded flight never had.
        doc["inputs"] = QJsonArray{QJsonObject{{"tick", 3000}, {"code", 1}, {"value", 0.0}}};
        const QString tampered =
            writeTemp(dir, "t.ofsflight", QJsonDocument(doc).toJson(QJsonDocument::Compact));
        const CliResult r = cli({"run", "--replay", tampered, "--json", "-"});
        QCOMPARE(r.exitCode, 6);
        QVERIFY2(r.err.contains("diverges from the recording at tick 3000 (t = 12.000 s)"),
                 r.err.constData());
        QVERIFY(r.err.contains("identical up to tick 2750"));
        const QJsonObject replay = parseJson(r.out)["replay"].toObject();
        QVERIFY(!replay["reproduced"].toBool());
        QCOMPARE(replay["first_divergent_tick"].toInt(), 3000);

        // Another program text: the start itself differs.
        QJsonArray programs = doc["programs"].toArray();
        QJsonObject program = programs[0].toObject();
        program["text"] = program["text"].toString().replace("0.3", "0.31");
        programs[0] = program;
        doc["programs"] = programs;
        doc["inputs"] = QJsonArray{};
        const QString other =
            writeTemp(dir, "p.ofsflight", QJsonDocument(doc).toJson(QJsonDocument::Compact));
        const CliResult p = cli({"run", "--replay", other});
        QCOMPARE(p.exitCode, 6);
        QVERIFY2(p.err.contains("at tick 0 (t = 0.000 s): the start already differs"),
                 p.err.constData());
    }
    void badRecordingsGetClearErrors() {
        QTemporaryDir dir;
        const CliResult missing = cli({"run", "--replay", dir.filePath("none.ofsflight")});
        QCOMPARE(missing.exitCode, 4);
        QVERIFY(missing.err.contains("cannot read"));
        const QString garbage = writeTemp(dir, "g.ofsflight", "not json at all");
        const CliResult g = cli({"run", "--replay", garbage});
        QCOMPARE(g.exitCode, 4);
        QVERIFY2(g.err.contains("g.ofsflight: JSON: not valid JSON"), g.err.constData());
        const QString wrong = writeTemp(dir, "w.ofsflight", R"({"format": "ofsflight",
            "version": 1, "build": "x", "scenario": {"source": "earth", "clock_hz": 100000,
            "t_max_s": 10}, "until": "impact", "programs": [{"from_tick": 0, "file": "a.asm"}]})");
        const CliResult w = cli({"run", "--replay", wrong});
        QCOMPARE(w.exitCode, 4);
        QVERIFY2(w.err.contains("w.ofsflight: programs[0].text: missing"), w.err.constData());
        const QString mars = writeTemp(dir, "m.ofsflight", R"({"format": "ofsflight",
            "version": 1, "build": "x", "scenario": {"source": "mars", "clock_hz": 100000,
            "t_max_s": 10}, "until": "impact", "programs": [{"from_tick": 0, "file": "a.asm",
            "text": "halt"}], "inputs": [], "checkpoint_ticks": 250,
            "checkpoints": ["0123456789abcdef"],
            "end": {"tick": 10, "digest": "0123456789abcdef"}})");
        const CliResult m = cli({"run", "--replay", mars});
        QCOMPARE(m.exitCode, 5);
        QVERIFY2(m.err.contains("no preset named \"mars\""), m.err.constData());
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--replay", mars}).exitCode, 3);
        // A tampered end: past the recording's own time limit, or not covered by the
        // checkpoints (a cut file).
        const QByteArray whole = readAll(mars);
        const CliResult e =
            cli({"run", "--replay",
                 writeTemp(dir, "e.ofsflight",
                           QByteArray(whole).replace("\"tick\": 10", "\"tick\": 1000000000000"))});
        QCOMPARE(e.exitCode, 4);
        QVERIFY2(e.err.contains("end.tick: tick 1000000000000 is after the scenario's time limit"),
                 e.err.constData());
        const CliResult c =
            cli({"run", "--replay",
                 writeTemp(dir, "c.ofsflight",
                           QByteArray(whole).replace("\"tick\": 10", "\"tick\": 2000"))});
        QCOMPARE(c.exitCode, 4);
        QVERIFY2(c.err.contains("checkpoints: expected 9 for an end at tick 2000, got 1"),
                 c.err.constData());
        QCOMPARE(cli({"run", "--replay", mars, "--t-max", "5"}).exitCode, 3);
    }
    void progressNeverGoesIntoPipes() {
        const CliResult r = cli({"run", "programs/orbital.asm", "--t-max", "3600", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!r.err.contains('\r'));
        QVERIFY(parseJson(r.out).contains("outcome"));
    }

    // ---- Hardening: limits, and outputs that never destroy the user's work ----------------

    void timesAndRatesAreRangeChecked() {
        // --t-max 1e17 used to overflow the tick count: "still flying at the time limit, 0.0 s".
        const CliResult far = cli({"run", "programs/ballistic.asm", "--t-max", "1e17"});
        QCOMPARE(far.exitCode, 3);
        QVERIFY2(far.err.contains("--t-max"), far.err.constData());
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--t-max", "1000000001"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--t-max", "inf"}).exitCode, 3);
        const CliResult most =
            cli({"run", "programs/ballistic.asm", "--t-max", "1e9", "--json", "-"});
        QCOMPARE(most.exitCode, 0);
        QCOMPARE(parseJson(most.out)["outcome"].toString(), "impact");
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--clock", "999"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--clock", "100000001"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--clock", "1e5"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--sample-hz", "0"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--sample-hz", "250.5"}).exitCode, 3);
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--t-max", "1", "--sample-hz", "250",
                      "--clock", "1000", "--csv", "-"})
                     .exitCode,
                 0);
    }
    void runNeverOverwritesItsInputs() {
        QTemporaryDir dir;
        const QByteArray source = readAll(OFS_SOURCE_DIR "/programs/ballistic.asm");
        const QString program = writeTemp(dir, "p.asm", source);
        const QByteArray scenarioText = R"({"preset": "earth"})";
        const QString scenario = writeTemp(dir, "s.json", scenarioText);
        for (const char* option : {"--csv", "--record", "--json"}) {
            const CliResult r = cli({"run", program, "--t-max", "1", option, program});
            QCOMPARE(r.exitCode, 3);
            QVERIFY2(r.err.contains("input"), r.err.constData());
        }
        QCOMPARE(cli({"run", program, "--scenario", scenario, "--t-max", "1", "--json", scenario})
                     .exitCode,
                 3);
        const QString flight = dir.filePath("f.ofsflight");
        QCOMPARE(cli({"run", program, "--t-max", "2", "--record", flight}).exitCode, 0);
        const QByteArray recording = readAll(flight);
        QCOMPARE(cli({"run", "--replay", flight, "--csv", flight}).exitCode, 3);
        QCOMPARE(readAll(program), source);
        QCOMPARE(readAll(scenario), scenarioText);
        QCOMPARE(readAll(flight), recording);
    }
    void twoOutputsNeverShareAFile() {
        QTemporaryDir dir;
        const QString out = dir.filePath("out");
        const CliResult same =
            cli({"run", "programs/ballistic.asm", "--t-max", "1", "--csv", out, "--json", out});
        QCOMPARE(same.exitCode, 3);
        QVERIFY2(same.err.contains("--csv and --json both write"), same.err.constData());
        // The same file spelled another way, before it exists.
        const QString other = dir.path() + "/./sub/../out";
        QVERIFY(QDir().mkdir(dir.filePath("sub")));
        QCOMPARE(
            cli({"run", "programs/ballistic.asm", "--t-max", "1", "--csv", out, "--record", other})
                .exitCode,
            3);
        QVERIFY(!QFileInfo::exists(out));
        const CliResult stdoutTwice =
            cli({"run", "programs/ballistic.asm", "--t-max", "1", "--csv", "-", "--json", "-"});
        QCOMPARE(stdoutTwice.exitCode, 3);
        QVERIFY2(stdoutTwice.err.contains("standard output"), stdoutTwice.err.constData());
    }
    void outputsAreCheckedBeforeFlying() {
        // The CSV used to be written, and only at the end the JSON found unwritable.
        QTemporaryDir dir;
        const QString csv = dir.filePath("t.csv");
        const CliResult r = cli({"run", "programs/ballistic.asm", "--csv", csv, "--json",
                                 dir.filePath("no/such/folder/s.json")});
        QCOMPARE(r.exitCode, 4);
        QVERIFY2(r.err.contains("cannot write"), r.err.constData());
        QVERIFY(!QFileInfo::exists(csv));
        const CliResult d =
            cli({"run", "programs/ballistic.asm", "--csv", csv, "--record", dir.path()});
        QCOMPARE(d.exitCode, 4);
        QVERIFY2(d.err.contains("is a directory"), d.err.constData());
        QVERIFY(!QFileInfo::exists(csv));
    }
    void concurrentRunsNeverMixTheirCsv() {
        // Both runs used to share one temporary name and write into each other's file.
        QTemporaryDir dir;
        const auto args = [](const QString& csv, const char* hz) {
            return QStringList{"run", "programs/leo.asm", "--t-max", "600", "--csv",
                               csv,   "--sample-hz",      hz};
        };
        const QString ten = dir.filePath("ten.csv"), seven = dir.filePath("seven.csv");
        QCOMPARE(cli(args(ten, "10")).exitCode, 0);
        QCOMPARE(cli(args(seven, "7")).exitCode, 0);
        const QString csv = dir.filePath("same.csv");
        QProcess a, b;
        startCli(a, args(csv, "10"));
        startCli(b, args(csv, "7"));
        QVERIFY(a.waitForFinished(120'000) && b.waitForFinished(120'000));
        QCOMPARE(a.exitCode(), 0);
        QCOMPARE(b.exitCode(), 0);
        // Exactly one run's whole file, not a mix of rows.
        const QByteArray result = readAll(csv);
        QVERIFY(result == readAll(ten) || result == readAll(seven));
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden),
                 (QStringList{"same.csv", "seven.csv", "ten.csv"}));
    }
    void aSignalRemovesTheTemporaryFile() {
        QTemporaryDir dir;
        const QString program = writeTemp(dir, "loop.asm", "loop: jmp loop\n");
        QTemporaryDir out;
        for (int signal : {SIGTERM, SIGINT}) {
            QProcess p;
            // A test run from a background job inherits SIGINT ignored; ofs-cli keeps that.
            p.setChildProcessModifier([] { ::signal(SIGINT, SIG_DFL); });
            startCli(p, {"run", program, "--scenario", "leo-400", "--until", "t-max", "--t-max",
                         "1e8", "--csv", out.filePath("t.csv")});
            QTRY_VERIFY_WITH_TIMEOUT(!QDir(out.path()).isEmpty(QDir::Files | QDir::Hidden), 20'000);
            ::kill(static_cast<pid_t>(p.processId()), signal);
            QVERIFY(p.waitForFinished(20'000));
            QCOMPARE(p.exitStatus(), QProcess::CrashExit); // ended by the signal
            QVERIFY2(QDir(out.path()).isEmpty(QDir::Files | QDir::Hidden),
                     qPrintable(QDir(out.path()).entryList(QDir::Files | QDir::Hidden).join(' ')));
        }
    }
    void csvWritesThroughASymlink() {
        // The rename used to replace the link with a regular file.
        QTemporaryDir dir;
        QVERIFY(QDir().mkdir(dir.filePath("real")) && QDir().mkdir(dir.filePath("links")));
        const QString target = writeTemp(dir, "real/t.csv", "old");
        const QString link = dir.filePath("links/t.csv");
        QVERIFY(QFile::link("../real/t.csv", link));
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--t-max", "2", "--csv", link}).exitCode, 0);
        QVERIFY(QFileInfo(link).isSymLink());
        QVERIFY(readAll(target).startsWith("t_s,"));
        QCOMPARE(QDir(dir.filePath("links")).entryList(QDir::Files | QDir::System | QDir::Hidden),
                 QStringList{"t.csv"});
        QCOMPARE(QDir(dir.filePath("real")).entryList(QDir::Files | QDir::Hidden),
                 QStringList{"t.csv"});
        // A link to a file not there yet is written through too.
        const QString dangling = dir.filePath("links/new.csv");
        QVERIFY(QFile::link("../real/new.csv", dangling));
        QCOMPARE(cli({"run", "programs/ballistic.asm", "--t-max", "2", "--csv", dangling}).exitCode,
                 0);
        QVERIFY(QFileInfo(dangling).isSymLink());
        QCOMPARE(readAll(dir.filePath("real/new.csv")), readAll(target));
    }
    void scenarioErrorsEscapeControlCharacters() {
        // A JSON key with an ESC sequence used to be echoed raw in the error.
        QTemporaryDir dir;
        // (Not a raw string: moc stops parsing the file at a \u inside one.)
        const QString path = writeTemp(dir, "s.json", "{\"rocket\": {\"\\u001b[31m\": 1}}");
        const CliResult r = cli({"run", "programs/ballistic.asm", "--scenario", path});
        QCOMPARE(r.exitCode, 5);
        QVERIFY(!r.err.contains('\x1b'));
        QVERIFY2(r.err.contains("\\x1B[31m"), r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestCliRun)
#include "test_cli_run.moc"
