// SPDX-License-Identifier: GPL-3.0-or-later
// `ofs-cli ephemeris` as a user runs it: the JSON's frame and bodies, the table, the moment given
// either way, a scenario's sky, the refusals; and `run` refusing a scenario whose bodies the
// flight does not integrate yet.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include "cli_test_support.h"

#include <cmath>

namespace {

double distance(const QJsonArray& a, const QJsonArray& b) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i)
        sum += std::pow(a[i].toDouble() - b[i].toDouble(), 2);
    return std::sqrt(sum);
}

QJsonObject bodyNamed(const QJsonObject& doc, const char* name) {
    for (const auto& b : doc["bodies"].toArray())
        if (b.toObject()["name"].toString() == name) return b.toObject();
    return {};
}

} // namespace

class TestCliEphemeris : public QObject {
    Q_OBJECT
private slots:
    void theJsonHoldsEveryBodyInTheIcrfFromTheBarycentre() {
        const CliResult r = cli({"ephemeris", "--after-s", "0", "--json", "-"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject j = parseJson(r.out);
        QCOMPARE(j["frame"].toString(), "ICRF");
        QCOMPARE(j["center"].toString(), "SSB");
        QCOMPARE(j["time_scale"].toString(), "TDB");
        // 2027-01-01T00:00:00Z: TT is UTC + 69.184 s, TDB 83 µs behind it.
        QVERIFY(std::abs(j["jd_tdb"].toDouble() - 2461406.5008007409) < 2e-9);
        const QJsonArray bodies = j["bodies"].toArray();
        QCOMPARE(bodies.size(), 11);
        for (int i = 0; i < 11; ++i) {
            const QJsonObject b = bodies[i].toObject();
            QCOMPARE(b["id"].toInt(), i);
            QCOMPARE(b["position_km"].toArray().size(), 3);
            QCOMPARE(b["velocity_kmps"].toArray().size(), 3);
        }
        // Early January: the Earth near perihelion, the Moon some 0.36–0.41 million km away.
        const QJsonObject sun = bodyNamed(j, "Sun");
        const QJsonObject earth = bodyNamed(j, "Earth");
        const QJsonObject moon = bodyNamed(j, "Moon");
        const double au = distance(earth["position_km"].toArray(), sun["position_km"].toArray());
        QVERIFY2(au > 147.0e6 && au < 147.3e6, qPrintable(QString::number(au)));
        const double lunar =
            distance(earth["position_km"].toArray(), moon["position_km"].toArray());
        QVERIFY(lunar > 356.0e3 && lunar < 407.0e3);
    }

    void atAndAfterSecondsNameTheSameMoment() {
        const CliResult at = cli({"ephemeris", "--epoch", "2027-03-01T12:00:00Z", "--at",
                                  "2027-03-02T12:00:00Z", "--bodies", "Moon", "--json", "-"});
        QCOMPARE(at.exitCode, 0);
        const QJsonObject a = parseJson(at.out);
        const double after = a["after_s"].toDouble();
        QVERIFY(std::abs(after - 86400.0) < 5e-5); // TDB − TT moves by up to 29 µs a day
        const CliResult s = cli({"ephemeris", "--epoch", "2027-03-01T12:00:00Z", "--after-s",
                                 QString::number(after, 'g', 17), "--bodies", "4", "--json", "-"});
        const QJsonObject b = parseJson(s.out);
        QCOMPARE(b["bodies"].toArray().size(), 1);
        QVERIFY(distance(bodyNamed(a, "Moon")["position_km"].toArray(),
                         bodyNamed(b, "Moon")["position_km"].toArray()) < 1e-6);
    }

    void theTableIsReadable() {
        const CliResult r = cli({"ephemeris", "--after-s", "86400", "--bodies", "earth,moon"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("x (km)") && r.out.contains("vz (km/s)"), r.out.constData());
        QVERIFY(r.out.contains("  3  Earth "));
        QVERIFY(r.out.contains("  4  Moon "));
        QVERIFY(!r.out.contains("Mars"));
        QVERIFY(r.out.contains("ICRF from the solar system barycentre"));
    }

    void aScenarioGivesTheEpochAndTheBodies() {
        QTemporaryDir dir;
        const QString sky = writeTemp(
            dir, "sky.json", R"({"epoch": "2027-03-01T12:00:00Z", "bodies": "solar-system"})");
        const CliResult s = cli({"ephemeris", "--scenario", sky, "--after-s", "0", "--json", "-"});
        QCOMPARE(s.exitCode, 0);
        const CliResult e =
            cli({"ephemeris", "--epoch", "2027-03-01T12:00:00Z", "--after-s", "0", "--json", "-"});
        QCOMPARE(parseJson(s.out)["jd_tdb"], parseJson(e.out)["jd_tdb"]);
        QCOMPARE(parseJson(s.out)["bodies"], parseJson(e.out)["bodies"]);
        const CliResult none = cli({"ephemeris", "--scenario", "earth", "--after-s", "0"});
        QCOMPARE(none.exitCode, 5);
        QVERIFY2(none.err.contains("no sky"), none.err.constData());
        const QString bad = writeTemp(dir, "bad.json", R"({"epoch": "2027-02-30T00:00:00Z"})");
        const CliResult b = cli({"ephemeris", "--scenario", bad, "--after-s", "0"});
        QCOMPARE(b.exitCode, 5);
        QVERIFY2(b.err.contains("epoch: no day 30 in that month"), b.err.constData());
    }

    void aMomentBadlyGivenIsAUsageError() {
        QCOMPARE(cli({"ephemeris"}).exitCode, 3);
        QCOMPARE(cli({"ephemeris", "--after-s", "1", "--at", "2027-02-01T00:00:00Z"}).exitCode, 3);
        const CliResult before = cli({"ephemeris", "--at", "2026-12-31T23:00:00Z"});
        QCOMPARE(before.exitCode, 3);
        QVERIFY(before.err.contains("before the epoch"));
        QCOMPARE(cli({"ephemeris", "--after-s", "-5"}).exitCode, 3);
        QCOMPARE(cli({"ephemeris", "--after-s", "2e9"}).exitCode, 3);
        const CliResult form = cli({"ephemeris", "--at", "tomorrow"});
        QCOMPARE(form.exitCode, 3);
        QVERIFY(form.err.contains("YYYY-MM-DDTHH:MM:SS"));
        const CliResult body = cli({"ephemeris", "--after-s", "0", "--bodies", "Vulcan"});
        QCOMPARE(body.exitCode, 3);
        QVERIFY(body.err.contains("no body 'Vulcan'"));
    }

    void theOutputMayNotBeAnInput() {
        QTemporaryDir dir;
        const QString sky = writeTemp(dir, "sky.json", R"({"bodies": "solar-system"})");
        const CliResult r = cli({"ephemeris", "--scenario", sky, "--after-s", "0", "--json", sky});
        QCOMPARE(r.exitCode, 3);
        QCOMPARE(readAll(sky), QByteArray(R"({"bodies": "solar-system"})"));
    }

    void missingEphemerisDataIsAFileErrorThatSaysWhatToInstall() {
        QProcess p;
        p.setWorkingDirectory(OFS_SOURCE_DIR);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("SE_EPHE_PATH", "/nonexistent/ephe");
        p.setProcessEnvironment(env);
        p.start(OFS_CLI_PATH, {"ephemeris", "--after-s", "0"});
        QVERIFY(p.waitForFinished(60'000));
        QCOMPARE(p.exitCode(), 4);
        const QByteArray err = p.readAllStandardError();
        QVERIFY2(err.contains("/nonexistent/ephe/sepl_18.se1") && err.contains("swe-basic-data"),
                 err.constData());
    }

    // A scenario with the bodies flies among them: the Moon's orbit about the Moon, a replay of
    // its recording bit for bit.
    void runFliesTheSkyAndItsRecordingReplays() {
        QTemporaryDir dir;
        const QString flight = dir.filePath("sky.ofsflight");
        const CliResult r =
            cli({"run", "programs/hello_world.asm", "--scenario", "moon-orbit", "--until", "t-max",
                 "--t-max", "20", "--json", "-", "--record", flight});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(std::abs(parseJson(r.out)["altitude_km"].toDouble() - 100.0) < 0.1,
                 r.out.constData());
        const CliResult replay = cli({"run", "--replay", flight});
        QCOMPARE(replay.exitCode, 0);
        QVERIFY2(replay.err.contains("bit for bit"), replay.err.constData());
        // An epoch alone changes nothing in a flight: it flies as before.
        const QString epoch = writeTemp(dir, "epoch.json", R"({"epoch": "2027-01-01T00:00:00Z"})");
        const CliResult plain = cli({"run", "programs/ballistic.asm", "--json", "-"});
        const CliResult dated =
            cli({"run", "programs/ballistic.asm", "--scenario", epoch, "--json", "-"});
        QCOMPARE(dated.exitCode, 0);
        QCOMPARE(parseJson(dated.out)["t_end_s"], parseJson(plain.out)["t_end_s"]);
        QCOMPARE(parseJson(dated.out)["impact"], parseJson(plain.out)["impact"]);
    }
};

QTEST_GUILESS_MAIN(TestCliEphemeris)
#include "test_cli_ephemeris.moc"
