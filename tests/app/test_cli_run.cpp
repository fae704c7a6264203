// `ofs-cli run` as a teacher uses it (SPEC §7): summary JSON, CSV, exit codes, scenario errors.
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "cli_test_support.h"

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
              "vel_z_kmps", "speed_kmps", "mass_t", "propellant_t", "thrust_mn", "apogee_km",
              "perigee_km", "qbar_kpa", "mach", "accel_mps2"})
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
        const QList<QByteArray> row = f.readAll().trimmed().split('\n').last().split(',');
        for (const QByteArray& cell : row) {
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
        const CliResult r = cli({"run", "tests/data/seed_listing_5_3.asm"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.err.contains("did you mean 'vxor'?"));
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
    }
    void progressNeverGoesIntoPipes() {
        const CliResult r = cli({"run", "programs/orbital.asm", "--t-max", "3600", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!r.err.contains('\r'));
        QVERIFY(parseJson(r.out).contains("outcome"));
    }
};

QTEST_GUILESS_MAIN(TestCliRun)
#include "test_cli_run.moc"
