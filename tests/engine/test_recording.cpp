// Recordings (.ofsflight): the JSON form, its errors, and replays of flights with host inputs
// and a re-fly branch, as the IDE saves them.
#include "engine/recording.h"
#include "engine/timeline.h"
#include "engine_test_support.h"
#include "vm/memory_map.h"

#include <QTest>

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
};

QTEST_GUILESS_MAIN(TestRecording)
#include "test_recording.moc"
