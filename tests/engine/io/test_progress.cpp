// SPDX-License-Identifier: GPL-3.0-or-later
// The progress file (engine/io/progress.h): nothing lost, nothing silently dropped, never
// written over what could not be read; a write that fails leaves the old file whole.
#include "engine/io/progress.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>
#include <sstream>

using namespace ofs;

namespace {

std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

Mission missionNamed(const std::string& id) {
    Mission m;
    m.id = id;
    m.scores.push_back(MissionScore{ScoreMeasure::PropellantLeft, true});
    return m;
}

} // namespace

class TestProgress : public QObject {
    Q_OBJECT
private slots:
    void passesMergeAndKeepTheBest() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.path().toStdString() + "/ofs/progress.json";
        QVERIFY(recordPass(missionNamed("a"), {2.0}, file).ok());
        QVERIFY(recordPass(missionNamed("a"), {1.0}, file).ok());
        QVERIFY(recordPass(missionNamed("b"), {std::nullopt}, file).ok());
        const ProgressRead read = loadProgress(file);
        QVERIFY(read.problem.empty());
        QCOMPARE(read.missions.size(), std::size_t{2});
        QCOMPARE(read.missions.at("a").best.at("propellant_t"), 2.0);
        QVERIFY(read.missions.at("b").passed);
    }

    // A full disk: the writer fails; the pass is an error and the old file is as it was.
    void aFailedWriteIsAnErrorAndChangesNothing() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.path().toStdString() + "/progress.json";
        QVERIFY(recordPass(missionNamed("a"), {1.0}, file).ok());
        const std::string before = slurp(file);
        const PassRecorded failed = recordPass(missionNamed("b"), {1.0}, file,
                                               [](const std::filesystem::path&, std::string_view) {
                                                   return std::string("No space left on device");
                                               });
        QVERIFY(!failed.ok());
        QVERIFY(failed.error.find("No space left on device") != std::string::npos);
        QCOMPARE(slurp(file), before);
    }

    void aBadEntryIsAProblemNotASilentStop() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.path().toStdString() + "/progress.json";
        std::ofstream(file) << R"({"missions": {"a": {"passed": "yes"}, "b": {"passed": true},
                                  "c": {"passed": true, "best": {"propellant_t": "lots"}}}})";
        const ProgressRead read = loadProgress(file);
        QVERIFY(read.damaged);
        QVERIFY2(read.problem.find("missions.a.passed: expected true or false, got \"yes\"") !=
                     std::string::npos,
                 read.problem.c_str());
        QCOMPARE(read.missions.size(), std::size_t{1}); // b; a and c are damaged
        QVERIFY(read.missions.at("b").passed);
        const std::string damaged = slurp(file);
        const PassRecorded kept = recordPass(missionNamed("d"), {1.0}, file);
        QVERIFY(kept.ok());
        QVERIFY(kept.notice.find("kept as " + file.string() + ".damaged-") != std::string::npos);
        const std::string aside = kept.notice.substr(kept.notice.find(file.string() + ".damaged-"));
        QCOMPARE(slurp(aside.substr(0, aside.find(','))), damaged);
        QCOMPARE(loadProgress(file).missions.size(), std::size_t{2}); // b and d
    }

    void whatCannotBeReadIsNeverReplaced() {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.path().toStdString() + "/progress.json";
        std::filesystem::create_directory(file); // not a file at all
        const PassRecorded r = recordPass(missionNamed("a"), {1.0}, file);
        QVERIFY(!r.ok());
        QVERIFY(std::filesystem::is_directory(file));
    }
};

QTEST_GUILESS_MAIN(TestProgress)
#include "test_progress.moc"
