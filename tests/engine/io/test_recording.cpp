// SPDX-License-Identifier: GPL-3.0-or-later
// Recordings (.ofsflight): the JSON form, its errors, and replays of flights with host inputs
// and a re-fly branch, as the IDE saves them.
#include "engine/conditions/mission.h"
#include "engine/flight/timeline.h"
#include "engine/io/mission_file.h"
#include "engine/io/recording.h"
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "engine_test_support.h"
#include "vm/include_files.h"
#include "vm/memory_map.h"

#include <QTemporaryDir>
#include <QTest>

#include <fstream>

using namespace ofs;
using test::assembleOrDie;
using test::preset;

namespace {

constexpr auto kThrust = static_cast<std::uint32_t>(vm::CommandCode::CMD_THRUST);
constexpr auto kRotZ = static_cast<std::uint32_t>(vm::CommandCode::CMD_ROT_Z);

constexpr const char* kIdle = "spin: jmp spin\n";
constexpr const char* kCut = "set r1, CMD_THRUST\nfset f1, 0.0\ncmd r1, f1\nhalt\n";

Recording sample() {
    Recording r;
    r.scenario.source = "earth";
    r.programs.push_back(RecordedProgram{0, "a.asm", "halt\n"});
    r.programs.push_back(RecordedProgram{500, "b.asm", "spin: jmp spin\n"});
    r.inputs.push_back(HostInput{12, kThrust, 0.1 + 0.2});
    r.checkpoints = {0x0123456789abcdefULL, 0xfedcba9876543210ULL, 7};
    r.endTick = 600;
    r.endDigest = 42;
    return r;
}

// The message parseRecording gives `text`, or "no error".
std::string errorOf(const std::string& text) {
    try {
        parseRecording(text, "f.ofsflight");
    } catch (const RecordingError& e) {
        return e.what();
    }
    return "no error";
}

std::string errorOf(const Recording& r) {
    return errorOf(toJson(r));
}

// `text` with its one `from` replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
        qFatal("'%s' is not in the text exactly once", from.c_str());
    return text.replace(at, from.size(), to);
}

// The file error readRecording gives `path`, or why there was none.
std::string fileErrorOf(const std::filesystem::path& path) {
    try {
        readRecording(path);
    } catch (const RecordingFileError& e) {
        return e.what();
    } catch (const RecordingError& e) {
        return std::string("(not a file error) ") + e.what();
    }
    return "no error";
}

} // namespace

class TestRecording : public QObject {
    Q_OBJECT
private slots:
    void jsonRoundTripsEveryField() {
        const Recording r = sample();
        const Recording back = parseRecording(toJson(r), "x.ofsflight");
        QCOMPARE(back.build, std::string(buildVersion()));
        QCOMPARE(back.scenario.source, r.scenario.source);
        QCOMPARE(back.programs.size(), std::size_t{2});
        QCOMPARE(back.programs[1].fromTick, std::uint64_t{500});
        QCOMPARE(back.programs[1].text, r.programs[1].text);
        QCOMPARE(back.inputs.size(), std::size_t{1});
        QVERIFY(test::sameBits(back.inputs[0].value, 0.1 + 0.2)); // doubles exactly
        QCOMPARE(back.checkpoints, r.checkpoints);
        QCOMPARE(back.endTick, r.endTick);
        QCOMPARE(back.endDigest, r.endDigest);
    }

    void errorsNameTheField() {
        auto message = [](const std::string& text) {
            try {
                parseRecording(text, "f.ofsflight");
            } catch (const RecordingError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        QCOMPARE(message("{"), message("{")); // deterministic
        QVERIFY(message("{").starts_with("f.ofsflight: JSON: not valid JSON"));
        QCOMPARE(message(R"({"format": "csv"})"),
                 std::string("f.ofsflight: format: expected \"ofsflight\": not a recorded flight"));
        std::string text = toJson(sample());
        const std::string digest = "0123456789abcdef";
        text.replace(text.find(digest), digest.size(), "0123456789abcdeZ");
        QCOMPARE(message(text),
                 std::string("f.ofsflight: checkpoints[0]: expected 16 hexadecimal digits"));
        Recording cut = sample();
        cut.checkpoints.pop_back(); // a file cut short, or an end moved on
        QCOMPARE(message(toJson(cut)),
                 std::string("f.ofsflight: checkpoints: expected 3 for an end at tick 600, got 2"));
    }

    // Hardening: each of these once crashed the reader or sent a replay flying for ever.

    void aNumberBeyondADoubleSaysWhere() {
        // nlohmann's out_of_range escaped the parser: the program aborted.
        const std::string text =
            replaced(toJson(sample()), "\"t_max_s\": 3600.0", "\"t_max_s\": 1e400");
        const std::string e = errorOf(text);
        QVERIFY2(e.starts_with("f.ofsflight: JSON: not valid JSON (number out of range at line "),
                 e.c_str());
        QVERIFY2(e.ends_with("(scenario.t_max_s): 1e400 does not fit a double)"), e.c_str());
    }

    void deepNestingIsRefusedInTheRecordingAndInItsScenario() {
        // 100,000 '[' crashed the stack, in the file and in the scenario it carries.
        QCOMPARE(errorOf(std::string(100000, '[')),
                 std::string("f.ofsflight: JSON: not valid JSON (nesting too deep at line 1, "
                             "column 33: more than 32 levels of arrays and objects)"));
        Recording r = sample();
        r.scenario.source = "deep.json";
        r.scenario.fileText = std::string(100000, '[');
        const Recording read = parseRecording(toJson(r), "f.ofsflight");
        try {
            recordedScenario(read.scenario, test::presetDir());
            QFAIL("a scenario nested 100,000 deep was read");
        } catch (const ScenarioError& e) {
            QCOMPARE(std::string(e.what()),
                     std::string("deep.json: invalid JSON: nesting too deep at line 1, column 33: "
                                 "more than 32 levels of arrays and objects"));
        }
    }

    void anEndAfterTheTimeLimitIsRefused() {
        // checkpoint_ticks = end.tick = 1e12 passed the coverage check with two checkpoints,
        // and the replay (or the IDE's Open Flight) flew for ever.
        Recording r = sample();
        r.checkpointTicks = r.endTick = 1000000000000ULL;
        r.checkpoints = {1, 2};
        QCOMPARE(errorOf(r), std::string("f.ofsflight: checkpoint_ticks: expected an integer "
                                         "from 1 to 250"));
        Recording late = sample();
        late.endTick = 3600 * 250 + 1;
        late.checkpoints.assign(late.endTick / 250 + 1, 0);
        QCOMPARE(errorOf(late),
                 std::string("f.ofsflight: end.tick: tick 900001 is after the scenario's time "
                             "limit (scenario.t_max_s 3600 s: tick 900000 (t = 3600.000 s))"));
        late.endTick = 3600 * 250;
        QCOMPARE(errorOf(late), std::string("no error"));
    }

    void theCheckpointCountCannotWrap() {
        // end.tick = 2^64 - 1 every tick: the expected count wrapped to 0, and an empty list
        // passed.
        Recording r = sample();
        r.checkpointTicks = 1;
        r.endTick = UINT64_MAX;
        r.checkpoints.clear();
        QVERIFY(
            errorOf(r).starts_with("f.ofsflight: end.tick: tick 18446744073709551615 is after"));
        r.scenario.tMax_s = kMaxFlightTime_s;
        QVERIFY(
            errorOf(r).starts_with("f.ofsflight: end.tick: tick 18446744073709551615 is after"));
    }

    void theTimeLimitAndClockAreThoseAFlightCanHave() {
        Recording r = sample();
        r.scenario.tMax_s = 1e30;
        QCOMPARE(errorOf(r), std::string("f.ofsflight: scenario.t_max_s: expected a number above 0 "
                                         "and at most 1e+09 s"));
        r.scenario.tMax_s = -1.0;
        QVERIFY(errorOf(r).starts_with("f.ofsflight: scenario.t_max_s: expected"));
        r = sample();
        r.scenario.clock_Hz = 5;
        QCOMPARE(errorOf(r), std::string("f.ofsflight: scenario.clock_hz: expected an integer "
                                         "from 1000 to 100000000"));
        RecordedScenario bad;
        bad.tMax_s = 1e30;
        QVERIFY_THROWS_EXCEPTION(ScenarioError, recordedScenario(bad, test::presetDir()));
    }

    void noMoreInputsAtATickThanTheBusHolds() {
        Recording r = sample();
        r.inputs.assign(Bus::kQueueCapacity, HostInput{12, kThrust, 0.1});
        QCOMPARE(errorOf(r), std::string("no error"));
        r.inputs.push_back(HostInput{12, kThrust, 0.1});
        QCOMPARE(errorOf(r), std::string("f.ofsflight: inputs[64].tick: more than 64 inputs at one "
                                         "tick (the bus queue holds no more)"));
    }

    void fileProblemsAreRecordingFileErrors() {
        QTemporaryDir dir;
        const std::filesystem::path root = dir.path().toStdString();
        std::ofstream(root / "empty.ofsflight") << "";
        QCOMPARE(fileErrorOf(root), "cannot read " + root.string() + ": it is a directory");
        QCOMPARE(fileErrorOf(root / "empty.ofsflight"),
                 "cannot read " + (root / "empty.ofsflight").string() + ": it is empty");
        QVERIFY(fileErrorOf(root / "none.ofsflight").ends_with(": No such file or directory"));
    }

    void aDebuggersFlightPastTheTimeLimitStillMakesARecording() {
        // The IDE flies on past t_max: the recording's limit must cover its end.
        Scenario scenario = preset("earth");
        scenario.tMax_s = 1.0;
        RecordedScenario recorded;
        recorded.tMax_s = 1.0;
        const Recording recording =
            recordFlight(scenario, recorded, {RecordedProgram{0, "idle.asm", kIdle}}, {}, 600);
        const Recording read = parseRecording(toJson(recording), "t.ofsflight");
        QCOMPARE(read.endTick, std::uint64_t{600});
        QCOMPARE(read.scenario.tMax_s, 2.4);
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
    }

    void aDebuggersMissionFlightRecordsItsMission() {
        // The IDE's Save Flight during a mission: the mission in the file and its digests.
        const auto mission =
            std::make_shared<const Mission>(loadMission("lift-off", test::presetDir()));
        RecordedScenario recorded;
        recorded.source = mission->scenarioSource;
        recorded.tMax_s = mission->tMax_s;
        const Recording recording = recordFlight(
            mission->scenario, recorded,
            {RecordedProgram{0, "lift-off.asm",
                             test::readSourceFile("tests/data/missions/lift-off.asm")}},
            {}, 3000, mission);
        const Recording read = parseRecording(toJson(recording), "t.ofsflight");
        QCOMPARE(read.mission, std::string("lift-off"));
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
        Recording without = read; // the same digests read without the mission: they differ
        without.mission.clear();
        QVERIFY(!replayRecording(without, test::presetDir()).reproduced);
    }

    void aReplayEndsAtTheRecordedTickExactly() {
        // The end went through seconds and back: past 36 hours of flight, one tick too far, and
        // the replay reported a divergence at the end.
        Recording r = sample();
        r.endTick = 32768010;
        QCOMPARE(endTickOf(ticksToSeconds(r.endTick)), r.endTick + 1);
        QCOMPARE(recordedOptions(r).lastTick(), r.endTick);
    }

    void aBranchedFlightWithInputsReplaysBitForBit() {
        const Scenario scenario = preset("earth");
        Timeline timeline(scenario, assembleOrDie(kIdle));
        timeline.run(250);
        QVERIFY(timeline.offerCommand(kThrust, 0.45));
        timeline.run(2500);
        QVERIFY(timeline.offerCommand(kRotZ, 3.0));
        timeline.run(2500);
        timeline.jumpToTick(4000);
        QVERIFY(timeline.reflyFrom(assembleOrDie(kCut)));
        timeline.run(1000);
        const Simulation& flown = timeline.known();

        std::vector<RecordedProgram> programs;
        programs.push_back(RecordedProgram{0, "idle.asm", kIdle});
        programs.push_back(RecordedProgram{timeline.segments()[1].fromTick, "cut.asm", kCut});
        RecordedScenario recorded;
        recorded.source = "earth";
        const Recording recording =
            recordFlight(scenario, recorded, programs, flown.hostInputs(), flown.tickCount());
        QCOMPARE(recording.endDigest, flown.digest());
        QCOMPARE(recording.checkpoints.size(), std::size_t{5000 / 250 + 1});

        const Recording read = parseRecording(toJson(recording), "t.ofsflight");
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());

        Recording changed = read;
        changed.inputs[1].value = 3.5;
        const ReplayCheck diverged = replayRecording(changed, test::presetDir());
        QVERIFY(!diverged.reproduced);
        // The first checkpoint at or after the changed input (taken once its tick's inputs are in).
        const std::uint64_t tick = changed.inputs[1].tick;
        QCOMPARE(*diverged.firstDivergentTick, (tick + 249) / 250 * 250);
    }

    // --- Versions and included files --------------------------------------------------------

    void aRecordingOfTheVersionBeforeTheStackStillReplays() {
        // Flown by the build before sp existed (ofs-cli run programs/leo.asm --t-max 30
        // --record): its digests leave sp out, and the replay checks them as they were taken.
        const Recording old = readRecording(OFS_SOURCE_DIR "/tests/data/leo_30s_v1.ofsflight");
        QCOMPARE(old.version, 1);
        QVERIFY(old.programs[0].files.empty());
        QCOMPARE(recordedDigest(old), DigestForm::BeforeStack);
        const ReplayCheck check = replayRecording(old, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
        // The same file claiming the current version fails its checkpoints: the digest differs.
        Recording relabelled = old;
        relabelled.version = Recording::kVersion;
        QVERIFY(!replayRecording(relabelled, test::presetDir()).reproduced);
    }

    void newRecordingsAreWrittenInTheCurrentVersion() {
        Recording r = sample();
        r.version = 1;
        QCOMPARE(parseRecording(toJson(r), "x").version, Recording::kVersion);
        QCOMPARE(Recording::kVersion, 4);
        QCOMPARE(errorOf(replaced(toJson(r), "\"version\": 4", "\"version\": 5")),
                 std::string("f.ofsflight: version: version 5 is not known to this build (") +
                     std::string(buildVersion()) + ")");
        QVERIFY(errorOf(replaced(toJson(r), "\"version\": 4", "\"version\": 0")) != "no error");
    }

    // Flown by the build before the telemetry block grew (ofs-cli run programs/leo2.asm
    // --scenario earth-2stage --t-max 40 --record): its stack started at 65232, and the
    // replay flies it so, bit for bit, with its version's digest.
    void aRecordingOfTheLegacyMapReplaysWithIt() {
        const Recording old = readRecording(OFS_SOURCE_DIR "/tests/data/leo2_40s_v2.ofsflight");
        QCOMPARE(old.version, 2);
        QCOMPARE(recordedTelemetryBase(old), vm::kLegacyTelemetryBase);
        QCOMPARE(recordedDigest(old), DigestForm{2});
        const ReplayCheck check = replayRecording(old, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
        // Claiming the grown map, it diverges from the start: sp and memory differ.
        Recording relabelled = old;
        relabelled.version = Recording::kVersion;
        const ReplayCheck grown = replayRecording(relabelled, test::presetDir());
        QVERIFY(!grown.reproduced);
        QCOMPARE(*grown.firstDivergentTick, std::uint64_t{0});
        // Into a timeline, for time travel: only with its map.
        const Scenario scenario = recordedScenario(old.scenario, test::presetDir());
        const auto programs = assemblePrograms(old);
        Timeline::Options options;
        options.telemetryBase = recordedTelemetryBase(old);
        Timeline legacy(scenario, programs.front(), options);
        QVERIFY(flyRecording(legacy, old, programs));
        QCOMPARE(legacy.present().machine().telemetryBase(), vm::kLegacyTelemetryBase);
        legacy.jumpToTick(5000);
        QCOMPARE(legacy.present().state().telemetryBase, vm::kLegacyTelemetryBase);
        QCOMPARE(legacy.present().digest(recordedDigest(old)), old.checkpoints[20]);
        Timeline wrong(scenario, programs.front());
        QVERIFY(!flyRecording(wrong, old, programs));
    }

    // A new recording is flown with the grown block: sp from 64512, and it replays so.
    void aNewRecordingFliesTheGrownMap() {
        const std::string text = "loop: call f\njmp loop\nf: push r0\ngetsp r1\npop r0\nret\n";
        const Recording recording =
            recordFlight(preset("earth"), RecordedScenario{},
                         {RecordedProgram{0, "f.asm", text, {}, {}}}, {}, 2500);
        QCOMPARE(recording.version, Recording::kVersion);
        QCOMPARE(recordedTelemetryBase(recording), vm::kTelemetryBase);
        const Recording read = parseRecording(toJson(recording), "t.ofsflight");
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
    }

    void aRecordingCarriesTheFilesItsProgramIncluded() {
        QTemporaryDir dir;
        const std::filesystem::path root = dir.path().toStdString();
        std::filesystem::create_directories(root / "lib");
        const std::string main =
            "include \"util.asm\"\ninclude \"far.asm\"\nstart: call idle\njmp start\n";
        std::ofstream(root / "main.asm") << main;
        std::ofstream(root / "util.asm") << "include \"far.asm\"\nidle: ret\n";
        std::ofstream(root / "lib" / "far.asm") << "far: dw 1\n";
        const vm::Program program =
            vm::assemble(main, vm::fileOptions(root / "main.asm", {root / "lib"}));
        QVERIFY(program.ok());
        QCOMPARE(program.includes.size(), std::size_t{2});
        const RecordedProgram recorded =
            recordedProgram(0, (root / "main.asm").string(), main, program);
        QCOMPARE(recorded.files.size(), std::size_t{2});
        QCOMPARE(recorded.includes.size(), std::size_t{3});
        QCOMPARE(recorded.files[1].text, std::string("far: dw 1\n"));

        RecordedScenario scenario;
        const Recording recording = recordFlight(preset("earth"), scenario, {recorded}, {}, 500);
        const std::string json = toJson(recording);
        // Replayed where the files are gone: the recording's own copies are assembled.
        std::filesystem::remove_all(root);
        const Recording read = parseRecording(json, "t.ofsflight");
        QCOMPARE(read.programs[0].files.size(), std::size_t{2});
        QCOMPARE(read.programs[0].includes[2].path, recorded.includes[2].path);
        const auto assembled = assemblePrograms(read);
        QCOMPARE(assembled[0]->image, program.image);
        const ReplayCheck check = replayRecording(read, test::presetDir());
        QVERIFY2(check.reproduced, check.message.c_str());
    }

    void anIncludeThatNamesNoRecordedFileIsRefused() {
        Recording r = sample();
        r.programs[0].text = "include \"a.asm\"\nhalt\n";
        r.programs[0].files = {RecordedFile{"a.asm", "dw 1\n"}};
        r.programs[0].includes = {RecordedInclude{"a.asm", "a.asm", "b.asm"}};
        QCOMPARE(errorOf(r),
                 std::string("f.ofsflight: programs[0].includes[0].path: names no file of "
                             "programs[0].files"));
        // A lookup the recording does not hold fails as an assembly error, never a search.
        r.programs[0].includes.clear();
        const Recording read = parseRecording(toJson(r), "t");
        try {
            assemblePrograms(read);
            QFAIL("assembled an include the recording does not hold");
        } catch (const RecordingError& e) {
            QVERIFY2(std::string(e.what()).find("a.asm:1:9: error: cannot include \"a.asm\": the "
                                                "recording holds no file for it") !=
                         std::string::npos,
                     e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestRecording)
#include "test_recording.moc"
