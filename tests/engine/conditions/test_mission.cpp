// SPDX-License-Identifier: GPL-3.0-or-later
// engine/mission: the file format's checks, evaluation at tick resolution, and the mission's
// progress as flight state (restore, digest, recording).
#include "engine/conditions/mission.h"
#include "engine/flight/headless_flight.h"
#include "engine/flight/simulation.h"
#include "engine/io/grading.h"
#include "engine/io/mission_file.h"
#include "engine/io/recording.h"
#include "engine_test_support.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>

#include <string>

using namespace ofs;
using ofs::test::assembleOrDie;
using ofs::test::haltProgram;
using ofs::test::presetDir;

namespace {

Mission parse(const std::string& text) {
    return parseMission(text, "m.json", presetDir());
}

// The message of the MissionError that `text` throws, or "" when it parses.
std::string errorOf(const std::string& text) {
    try {
        parse(text);
    } catch (const MissionError& e) {
        return e.what();
    }
    return {};
}

// A mission with one objective, in leo-400 (a coast from a 400 km circular orbit).
std::shared_ptr<const Mission> coastMission(const std::string& objective,
                                            const std::string& extra = {}) {
    return std::make_shared<const Mission>(
        parse(R"({"id": "t", "title": "T", "briefing": "b", "scenario": "leo-400",
                  "t_max_s": 20, "objectives": [)" +
              objective + "]" + extra + "}"));
}

Simulation coast(const std::shared_ptr<const Mission>& mission) {
    Simulation sim(mission->scenario, haltProgram());
    sim.setMission(mission);
    return sim;
}

bool contains(const std::string& text, const char* piece) {
    if (text.find(piece) != std::string::npos) return true;
    qWarning("'%s' not in '%s'", piece, text.c_str());
    return false;
}

} // namespace

class TestMission : public QObject {
    Q_OBJECT
private slots:
    void aCompleteMissionParses();
    void everyErrorNamesItsField();
    void aHoldIsMetExactlyWhenItHasLasted();
    void aBreakRestartsTheHold();
    void aDeadlineCountsItsLastTick();
    void aFailureConditionAndTheTimeLimitFail();
    void aFaultFails();
    void textReadsTheMemoryOfAComputerOnlyFlight();
    void theProgressIsFlightState();
    void aRecordingReproducesTheMission();
    void aConditionOnAQuantityTheScenarioLacksIsRefused();
    void aRecordingKeepsItsMissionAndAnEditedOneRejudgesIt();
};
void TestMission::aCompleteMissionParses() {
    const Mission m = parse(R"({"id": "k", "title": "K", "briefing": ["# K", "go"],
        "scenario": "earth", "starter": "k.asm", "t_max_s": 300,
        "objectives": [{"id": "space", "text": "100 km", "when": "altitude > 100",
                        "by_s": 300, "hold_s": 2}],
        "failures": [{"id": "q", "text": "too hard", "when": "qbar > 30"}],
        "score": [{"measure": "propellant_t"}, {"measure": "time_s", "better": "lower"}],
        "hints": ["one", "two"]})");
    QCOMPARE(m.id, std::string("k"));
    QCOMPARE(m.briefing, std::string("# K\ngo\n"));
    QCOMPARE(m.objectives.size(), std::size_t{1});
    QCOMPARE(m.objectives[0].holdTicks, std::uint64_t{500});
    QCOMPARE(*m.objectives[0].byTick, std::uint64_t{75000});
    QCOMPARE(m.scenario.tMax_s, 300.0);
    QVERIFY(m.scores[0].higherIsBetter);
    QVERIFY(!m.scores[1].higherIsBetter);
    QVERIFY(m.needsTelemetry);
}

void TestMission::everyErrorNamesItsField() {
    const std::string head = R"({"id": "x", "title": "X", "briefing": "b", )";
    QVERIFY(contains(errorOf(head + R"("objectives": [], "colour": 1})"),
                     "m.json: colour: unknown field"));
    QVERIFY(contains(errorOf(head + R"("objectives": [{"id": "a", "text": "t",
                               "when": "altitud > 1"}]})"),
                     "objectives[0].when: column 1: unknown name 'altitud'"));
    QVERIFY(contains(errorOf(head + R"("t_max_s": 100, "objectives": [{"id": "a",
                               "text": "t", "when": "altitude > 1", "hold_s": 200}]})"),
                     "objectives[0].hold_s: a hold of 200.000 s cannot end by 100.000 s"));
    QVERIFY(contains(errorOf(head + R"("scenario": "mars", "objectives": [{"id": "a",
                               "text": "t", "when": "altitude > 1"}]})"),
                     "no preset named"));
    QVERIFY(contains(errorOf(head + R"("objectives": []})"), "objectives: a mission needs"));
    QVERIFY(
        contains(errorOf(R"({"title": "X", "briefing": "b", "objectives": []})"), "id: missing"));
    QVERIFY(contains(errorOf(head + R"("objectives": [{"id": "a", "text": "t",
                               "when": "altitude > 1", "speed": 2}]})"),
                     "objectives[0].speed: unknown field"));
    QVERIFY(contains(errorOf(head + R"("objectives": [{"id": "a", "text": "t",
                               "when": "1"}], "score": [{"measure": "luck"}]})"),
                     "score[0].measure: expected one of"));
    QVERIFY(contains(errorOf(head + R"("scenario": {"rocket": {"dry_mass_t": -1}},
                               "objectives": [{"id": "a", "text": "t", "when": "1"}]})"),
                     "m.json: scenario: rocket.dry_mass_t"));
    QVERIFY(contains(errorOf("[1, 2"), "invalid JSON"));
    std::string many = head + R"("objectives": [)";
    for (int i = 0; i < 17; ++i)
        many += (i ? "," : "") + std::string(R"({"id": "o)") + std::to_string(i) +
                R"(", "text": "t", "when": "1"})";
    QVERIFY(contains(errorOf(many + "]}"), "objectives: more than 16 entries"));
}

void TestMission::aHoldIsMetExactlyWhenItHasLasted() {
    // True from the start: 1 s of hold is 250 ticks from tick 0.
    const auto mission = coastMission(R"({"id": "h", "text": "hold",
                                          "when": "altitude > 300", "hold_s": 1})");
    Simulation sim = coast(mission);
    sim.run(249);
    QVERIFY(!sim.missionProgress().objectives[0].met);
    sim.run(1);
    QVERIFY(sim.missionProgress().objectives[0].met);
    QCOMPARE(sim.missionProgress().objectives[0].metTick, std::uint64_t{250});
    QCOMPARE(sim.missionProgress().status, MissionStatus::Passed);
}

void TestMission::aBreakRestartsTheHold() {
    // False from 1.000 s to 1.200 s: the hold starts again after it.
    const auto mission = coastMission(R"({"id": "h", "text": "hold",
        "when": "TM_TIMESTAMP < 1000 || TM_TIMESTAMP > 1200", "hold_s": 2})");
    Simulation sim = coast(mission);
    sim.run(5000);
    QCOMPARE(sim.missionProgress().objectives[0].metTick, std::uint64_t{301 + 500});
}

void TestMission::aDeadlineCountsItsLastTick() {
    const auto met = coastMission(R"({"id": "d", "text": "at 2 s", "when": "TM_TIMESTAMP >= 2000",
                                      "by_s": 2})");
    Simulation a = coast(met);
    a.run(1000);
    QCOMPARE(a.missionProgress().status, MissionStatus::Passed);
    QCOMPARE(a.missionProgress().decidedTick, std::uint64_t{500});
    const auto late = coastMission(R"({"id": "d", "text": "at 2.004 s",
                                       "when": "TM_TIMESTAMP >= 2004", "by_s": 2})");
    Simulation b = coast(late);
    b.run(1000);
    QCOMPARE(b.missionProgress().status, MissionStatus::Failed);
    QCOMPARE(b.missionProgress().failure, MissionFailureKind::Deadline);
    QCOMPARE(b.missionProgress().decidedTick, std::uint64_t{500});
    QVERIFY(
        contains(missionReason(*late, b.missionProgress()), "'at 2.004 s' was not met by 2.000 s"));
}

void TestMission::aFailureConditionAndTheTimeLimitFail() {
    const auto failing = coastMission(
        R"({"id": "never", "text": "never", "when": "altitude > 1000"})",
        R"(, "failures": [{"id": "late", "text": "too late", "when": "TM_TIMESTAMP > 3000"}])");
    Simulation a = coast(failing);
    a.run(10000);
    QCOMPARE(a.missionProgress().failure, MissionFailureKind::Condition);
    QCOMPARE(a.missionProgress().decidedTick, std::uint64_t{751});
    const auto slow = coastMission(R"({"id": "never", "text": "never",
                                       "when": "altitude > 1000"})");
    Simulation b = coast(slow);
    b.run(10000);
    QCOMPARE(b.missionProgress().failure, MissionFailureKind::TimeUp);
    QCOMPARE(b.missionProgress().decidedTick, std::uint64_t{5000});
}

void TestMission::aFaultFails() {
    const auto mission = coastMission(R"({"id": "n", "text": "n", "when": "0"})");
    Simulation sim(mission->scenario, assembleOrDie("set r0, 1\nset r1, 0\ndiv r0, r1\nhalt\n"));
    sim.setMission(mission);
    sim.run(10);
    QCOMPARE(sim.missionProgress().failure, MissionFailureKind::Fault);
    QCOMPARE(sim.missionProgress().decidedTick, std::uint64_t{1});
}

void TestMission::textReadsTheMemoryOfAComputerOnlyFlight() {
    const auto mission = std::make_shared<const Mission>(
        parse("{\"id\": \"hw\", \"title\": \"HW\", \"briefing\": \"b\", "
              "\"scenario\": \"vm-only\", \"t_max_s\": 10, \"objectives\": [{\"id\": \"t\", "
              "\"text\": \"t\", \"when\": \"text(256) == \\\"Hello world\\\"\"}]}"));
    QVERIFY(mission->scenario.computerOnly);
    Simulation good(mission->scenario,
                    assembleOrDie(test::readSourceFile("programs/hello_world.asm")));
    good.setMission(mission);
    fly(good, FlightOptions{});
    QCOMPARE(good.missionProgress().status, MissionStatus::Passed);
    // "Hello worlds" is not "Hello world": the text must end where the string does.
    Simulation bad(mission->scenario, assembleOrDie(R"(
        set r0, 256
        set r1, msg
    loop: bld r2, r1
        bst r0, r2
        set r3, 1
        add r0, r3
        add r1, r3
        vxor r4, r4
        cmp r2, r4
        jnz loop
        halt
    msg: db Hello worlds
    )"));
    bad.setMission(mission);
    fly(bad, FlightOptions{});
    QCOMPARE(bad.missionProgress().status, MissionStatus::Failed);
    QCOMPARE(bad.missionProgress().failure, MissionFailureKind::Stopped);
}

void TestMission::theProgressIsFlightState() {
    const auto mission = coastMission(R"({"id": "h", "text": "hold",
                                          "when": "altitude > 300", "hold_s": 1})");
    Simulation sim = coast(mission);
    sim.run(100);
    const FlightState before = sim.state();
    const std::uint64_t digest = sim.digest();
    sim.run(200);
    QVERIFY(sim.missionProgress().objectives[0].met);
    // Back in time: un-met, and flying on meets it at the same tick again.
    sim.restore(before, &sim);
    QVERIFY(!sim.missionProgress().objectives[0].met);
    QCOMPARE(sim.digest(), digest);
    sim.run(200);
    QCOMPARE(sim.missionProgress().objectives[0].metTick, std::uint64_t{250});
    // Each field of the progress moves the digest; without the mission's part none does.
    const auto check = [&](auto change) {
        FlightState changed = before;
        change(changed.mission);
        Simulation a = coast(mission);
        a.restore(before, &sim);
        Simulation b = coast(mission);
        b.restore(changed, &sim);
        QVERIFY(a.digest() != b.digest());
        QCOMPARE(a.digest(DigestForm::Current, false), b.digest(DigestForm::Current, false));
    };
    check([](MissionProgress& p) { p.status = MissionStatus::Failed; });
    check([](MissionProgress& p) { p.failure = MissionFailureKind::Impact; });
    check([](MissionProgress& p) { p.failureIndex = 3; });
    check([](MissionProgress& p) { p.decidedTick = 7; });
    check([](MissionProgress& p) { p.objectives[0].met = true; });
    check([](MissionProgress& p) { p.objectives[0].metTick = 9; });
    check([](MissionProgress& p) { p.objectives[0].holding = !p.objectives[0].holding; });
    check([](MissionProgress& p) { p.objectives[15].holdSince = 5; });
    check([](MissionProgress& p) { p.propellantLeft_kg = 1.5; });
    check([](MissionProgress& p) { p.instructions = 11; });
}

void TestMission::aRecordingReproducesTheMission() {
    const auto mission = std::make_shared<const Mission>(loadMission(
        "lift-off", presetDir(), std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "missions"));
    const std::string source = test::readSourceFile("tests/data/missions/lift-off.asm");
    Simulation sim(mission->scenario, assembleOrDie(source));
    sim.setMission(mission);
    Recording recording;
    recording.scenario.source = "earth";
    recording.scenario.tMax_s = mission->tMax_s;
    recording.mission = mission->id;
    recording.programs.push_back({0, "lift-off.asm", source});
    RecordingObserver recorder(recording, nullptr);
    FlightOptions options;
    options.tMax_s = mission->tMax_s;
    options.stopAtMissionEnd = true;
    fly(sim, options, &recorder);
    recorder.finish(sim);
    QCOMPARE(sim.missionProgress().status, MissionStatus::Passed);
    const Recording back = parseRecording(toJson(recording), "r.ofsflight");
    QCOMPARE(back.mission, std::string("lift-off"));
    qputenv("OFS_RESOURCES_DIR", QByteArray(OFS_SOURCE_DIR) + "/resources");
    QVERIFY(replayRecording(back, presetDir()).reproduced);
}

// issue 24.13: a condition that reads a constant (or can never hold) in the mission's scenario.
void TestMission::aConditionOnAQuantityTheScenarioLacksIsRefused() {
    const auto mission = [](const std::string& scenario, const std::string& when,
                            const char* list = "objectives") {
        return R"({"id": "x", "title": "X", "briefing": "b", "scenario": )" + scenario + ", \"" +
               list + R"(": [{"id": "a", "text": "t", "when": ")" + when + R"("}]})";
    };
    QVERIFY(contains(errorOf(mission(R"("earth")", "moon_dist < 100")),
                     "m.json: objectives[0].when: 'moon_dist' reads 0: scenario 'earth' has no "
                     "Moon"));
    QVERIFY(contains(errorOf(mission(R"("earth")", "rate_x == 0")),
                     "objectives[0].when: 'rate_x' reads 0: the attitude of scenario 'earth' is "
                     "commanded"));
    QVERIFY(contains(errorOf(mission(R"("earth")", "altitude > 1 && stage == 0")),
                     "objectives[0].when: 'stage' reads 0: the rocket of scenario 'earth' has one "
                     "stage"));
    QVERIFY(contains(errorOf(mission(R"("vm-only")", "altitude < 1")),
                     "objectives[0].when: 'altitude' is the rocket's, and scenario 'vm-only' is "
                     "the computer alone"));
    QVERIFY(
        contains(errorOf(mission(R"("earth")", "landed")),
                 "objectives[0].when: 'landed' can never hold: scenario 'earth' has no ground"));
    // Failures too (a failure that can never hold is no failure).
    const std::string withFailure =
        R"({"id": "x", "title": "X", "briefing": "b", "objectives": [{"id": "a", "text": "t",
            "when": "altitude > 1"}], "failures": [{"id": "f", "text": "t", "when": "TM_RATE_Z > 9"}]})";
    QVERIFY(contains(errorOf(withFailure), "failures[0].when: 'rate_z' reads 0"));
    // Where the scenario has them, they are fine.
    QVERIFY(errorOf(mission(R"("earth-moon")", "moon_dist < 100")).empty());
    QVERIFY(errorOf(mission(R"("earth-dynamic")", "rate_x == 0")).empty());
    QVERIFY(errorOf(mission(R"("earth-2stage")", "stage == 2")).empty());
    QVERIFY(errorOf(mission(R"("booster-landing")", "landed")).empty());
    QVERIFY(errorOf(mission(R"("vm-only")", "time > 1")).empty());
}

// issue 24.3 and 24.4: a recording keeps the mission it flew (its text, an inline scenario's
// text), replays with it, and grading judges it under the mission given.
void TestMission::aRecordingKeepsItsMissionAndAnEditedOneRejudgesIt() {
    const std::string text = R"({"id": "t", "title": "T", "briefing": "b",
        "scenario": {"preset": "earth", "launch_site": {"lat_deg": 5}}, "t_max_s": 60,
        "objectives": [{"id": "climb", "text": "climb", "when": "altitude > 1", "by_s": 50}]})";
    const auto mission = std::make_shared<const Mission>(parse(text));
    QCOMPARE(mission->sourceText, text);
    const std::string source = test::readSourceFile("tests/data/missions/lift-off.asm");
    Recording recording =
        recordFlight(mission->scenario, missionScenario(*mission),
                     {RecordedProgram{0, "lift-off.asm", source, {}, {}}}, {}, 3000, mission);
    QCOMPARE(recording.scenario.source, std::string("inline"));
    QVERIFY(!recording.scenario.fileText.empty());
    const Recording back = parseRecording(toJson(recording), "r.ofsflight");
    QCOMPARE(back.missionText, text);
    const ReplayCheck check = replayRecording(back, presetDir());
    QVERIFY2(check.reproduced, check.message.c_str());

    QTemporaryDir dir;
    const auto write = [&](const char* name, const Recording& r) {
        const std::string path = dir.filePath(name).toStdString();
        std::ofstream(path) << toJson(r);
        return path;
    };
    const std::string file = write("r.ofsflight", back);
    QCOMPARE(gradeFile(mission, file, presetDir()).status, std::string("passed"));
    std::string strict = text;
    strict.replace(strict.find("\"by_s\": 50"), 10, "\"by_s\":  5");
    const auto edited = std::make_shared<const Mission>(parse(strict));
    const GradeRow row = gradeFile(edited, file, presetDir());
    QCOMPARE(row.status, std::string("failed"));
    QVERIFY(contains(row.reason, "by 5.000 s"));
    // A recording without the mission's text (before mission_text) of a mission that is not
    // shipped: the digests cannot be checked with the edited one.
    Recording bare = back;
    bare.missionText.clear();
    QCOMPARE(gradeFile(mission, write("bare.ofsflight", bare), presetDir()).status,
             std::string("passed"));
    QCOMPARE(gradeFile(edited, write("bare2.ofsflight", bare), presetDir()).status,
             std::string("replay-diverged"));
}

QTEST_GUILESS_MAIN(TestMission)
#include "test_mission.moc"
