// SPDX-License-Identifier: GPL-3.0-or-later
// Recordings (`.ofsflight`): one small JSON file that flies a flight again, exactly. It holds
// what a flight is a function of (docs/design.md, "Determinism"): the program text (a program
// per branch when the flight was re-flown from some moment), the scenario as the preset or file
// it was read from plus the clock and time limit, the host inputs with their ticks; and, to
// check a replay, the build that flew it and a 64-bit digest of the whole state
// (Simulation::digest) every `checkpointTicks` ticks from the launch, and at the end. A
// program's included files travel with it (their text and where each include found them), so
// a recording replays on a machine that has none of them.
//
// Version 1 is the format of builds before the stack pointer: the same fields without included
// files, checked with the digest of those builds (DigestForm::BeforeStack), so that such
// recordings still replay and check. Version 2 has the same fields as 3; both were flown with
// the telemetry block at 65,232-65,535 (vm::kLegacyTelemetryBase: sp started there, and the
// memory below it was the program's), version 3 with the block grown to 64,512-65,535. Each
// replays with the map it was flown with (recordedTelemetryBase) and is checked with the digest
// of its version (recordedDigest). Version 4 has the fields and the map of 3, the real sky's
// telemetry words (TM_BODY … TM_EPOCH_JD), which a recording of 3 or older is checked without,
// and Flight PL/0 programs that compile `wait until time >= E` to a sleep (those of the
// versions before to the polling loop they were flown with). A build writes the current version.
//
// A replay compares its own digests at the same ticks: the first checkpoint that differs
// names the first tick known to diverge; the flights were identical up to the checkpoint
// before it, so the divergence began within those ticks (1 s apart by default). That is as
// exact as the digests allow without keeping every tick's state.
#pragma once

#include "engine/flight/headless_flight.h"
#include "engine/flight/simulation.h"
#include "engine/flight/timeline.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"
#include "vm/assembler.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ofs {

// The project version and `git describe` of the build, fixed at configure time.
std::string_view buildVersion();

class RecordingError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The recording's file itself could not be read: missing, a directory, unreadable, larger
// than kMaxRecordingBytes (engine/io/resources.h) or empty.
class RecordingFileError : public RecordingError {
public:
    using RecordingError::RecordingError;
};

// How deeply a recording's arrays and objects may nest (its own need is three; the scenario
// it carries is text, parsed with the scenario's own bound).
inline constexpr std::size_t kMaxRecordingDepth = 32;

// A file a program's includes read.
struct RecordedFile {
    std::string path; // as the include lookup found it
    std::string text;
};

// Where one include found its file: `include "name"` in the file `from` read `path`.
struct RecordedInclude {
    std::string from;
    std::string name;
    std::string path;
};

struct RecordedProgram {
    std::uint64_t fromTick = 0;      // the first program from 0; later ones from a re-fly's tick
    std::string file;                // its file name, for messages and the IDE's tab
    std::string text;                // the source as assembled
    std::vector<RecordedFile> files; // every file its includes read
    std::vector<RecordedInclude> includes; // and every lookup they made
};

// A program as recorded: its text, and the included files `assembled` read.
RecordedProgram recordedProgram(std::uint64_t fromTick, std::string file, std::string text,
                                const vm::Program& assembled);
// How a recorded program assembles: under its file name, its includes found among its files.
vm::AssembleOptions assembleOptionsOf(const RecordedProgram& program);

struct RecordedScenario {
    std::string source = "earth"; // a preset name, the scenario file's name, or "inline"
    std::string fileText;         // the scenario's JSON when `source` is a file or "inline"
    std::uint64_t clock_Hz = 100000;
    double tMax_s = 3600.0;
};

struct Recording {
    static constexpr std::string_view kFormat = "ofsflight";
    static constexpr int kVersion = 4;
    // The first version whose PL/0 programs compile `wait until time >= E` to a sleep
    // (pl0::CompileOptions::waitSleeps); before, to the polling loop they were flown with.
    static constexpr int kSleepingWaitVersion = 4;
    // The first version flown with the grown telemetry block (vm::kTelemetryBase).
    static constexpr int kGrownTelemetryVersion = 3;
    static constexpr int kOldestVersion = 1;

    int version = kVersion; // the one it was read in; toJson() writes kVersion
    std::string build{buildVersion()};
    RecordedScenario scenario;
    StopAt until = StopAt::Impact;
    std::vector<RecordedProgram> programs;
    std::vector<HostInput> inputs;
    std::uint64_t checkpointTicks = 250;
    std::vector<std::uint64_t> checkpoints; // the digest at tick i * checkpointTicks
    std::uint64_t endTick = 0;
    std::uint64_t endDigest = 0;
    // The mission flown with it (engine/conditions/mission.h), whose progress the digests then
    // cover; empty for none. A flight recorded without one can still be graded: its digests are
    // checked without the mission's part.
    std::string mission;
    // The mission file's text as flown (Mission::sourceText; "mission_text", absent in older
    // files): a replay flies with it, so that a teacher's mission file need not be at hand and
    // an edited mission of the same id still checks the recording it did not fly.
    std::string missionText;
};

std::string toJson(const Recording& recording);
// Throws RecordingError naming `sourceName` and the field at fault, and nothing else whatever
// the text. Besides the form, it refuses what no flight can be, so that a replay always ends:
// a time limit beyond kMaxFlightTime_s, an end after the time limit, checkpoints that do not
// cover the end once every `checkpoint_ticks` (at most a second apart, so the length of a
// replay is bounded by the file's size), inputs or programs after the end, more inputs at one
// tick than the bus queue holds.
Recording parseRecording(std::string_view text, std::string_view sourceName);
// Reads and parses the file at `path`; a file that cannot be read is a RecordingFileError.
Recording readRecording(const std::filesystem::path& path);

// The scenario the recording was flown in. Throws ScenarioError.
Scenario recordedScenario(const RecordedScenario& recorded, const std::filesystem::path& presetDir);
// Each program assembled; throws RecordingError (with the assembler's messages) if one fails.
std::vector<std::shared_ptr<const vm::Program>> assemblePrograms(const Recording& recording);

// Takes a recording's checkpoints while fly() flies: pass it as the observer (it hands
// everything on to `next`). The caller fills in the rest and calls finish() at the end.
class RecordingObserver final : public FlightObserver {
public:
    RecordingObserver(Recording& recording, FlightObserver* next);
    void sample(const Readout& readout) override;
    void progress(const Simulation& simulation) override;
    void beforeTick(Simulation& simulation) override;
    void stopped(const FlightWatch& watch) override;
    void finish(const Simulation& simulation);

private:
    Recording& recording_;
    FlightObserver* next_;
};

// What a replay found.
struct ReplayCheck {
    bool reproduced = false;
    // The first checkpoint tick whose digest differs (or the end tick, if only the end does),
    // and the last checkpoint tick that still agreed (none: it differs from the start).
    std::optional<std::uint64_t> firstDivergentTick;
    std::optional<std::uint64_t> lastAgreeingTick;
    std::string message; // for people: what differs and where
};

// Flies a recording again in `simulation` (built from recordedScenario() and the first of
// assemblePrograms()): puts the inputs and program changes back at their ticks and compares
// the digests. `next` sees the flight as fly() shows it (CSV rows, progress).
class ReplayObserver final : public FlightObserver {
public:
    ReplayObserver(const Recording& recording,
                   std::vector<std::shared_ptr<const vm::Program>> programs, FlightObserver* next);
    void sample(const Readout& readout) override;
    void progress(const Simulation& simulation) override;
    void beforeTick(Simulation& simulation) override;
    void stopped(const FlightWatch& watch) override;
    // After fly(): the end compared, and the verdict.
    [[nodiscard]] ReplayCheck finish(const Simulation& simulation) const;

private:
    const Recording& recording_;
    std::vector<std::shared_ptr<const vm::Program>> programs_;
    FlightObserver* next_;
    std::size_t nextInput_ = 0;
    std::size_t nextProgram_ = 1; // the first flies from the launch
    std::size_t nextCheckpoint_ = 0;
    std::optional<std::uint64_t> firstBad_;
    std::optional<std::uint64_t> lastGood_;
};

// The digest a recording's checkpoints were taken with.
DigestForm recordedDigest(const Recording& recording);
// The memory map it was flown with: vm::kTelemetryBase from version 3, before it
// vm::kLegacyTelemetryBase. Pass it to the Simulation (or Timeline::Options) that replays it.
std::uint32_t recordedTelemetryBase(const Recording& recording);

// The FlightOptions a recording was flown with.
FlightOptions recordedOptions(const Recording& recording);

// A recording of a flight known by its parts (the IDE's flight, from its Timeline): flies it
// once from the launch to `endTick` to take the checkpoints. `programs` are the texts of the
// programs flown, each from its tick; `inputs` the host inputs. With a `mission` (a shipped
// one: the recording names it by id) its progress is in the digests, as ofs-cli records it.
// Throws RecordingError when a program does not assemble.
Recording recordFlight(const Scenario& scenario, const RecordedScenario& recorded,
                       std::vector<RecordedProgram> programs, std::vector<HostInput> inputs,
                       std::uint64_t endTick, std::shared_ptr<const Mission> mission = nullptr);

// The mission a recording was flown against: its recorded text, else the shipped mission of
// its id; none without one. Throws RecordingError when it cannot be had.
std::shared_ptr<const Mission> recordedMission(const Recording& recording,
                                               const std::filesystem::path& presetDir);

// The recorded scenario of a flight in `mission`: its preset, or its inline scenario's JSON.
RecordedScenario missionScenario(const Mission& mission);

// Flies `recording` again and checks it (what `ofs-cli run --replay` does, without output).
// Throws RecordingError or ScenarioError as the parts do.
ReplayCheck replayRecording(const Recording& recording, const std::filesystem::path& presetDir);

// Flies `recording` into `timeline`, which stands at its launch with `programs.front()` and
// flies with the recording's map (Options::telemetryBase = recordedTelemetryBase): the
// program changes and host inputs at their ticks, to the recorded end, so that the whole
// flight is known for time travel. True when the end is the recorded one, bit for bit.
bool flyRecording(Timeline& timeline, const Recording& recording,
                  const std::vector<std::shared_ptr<const vm::Program>>& programs);

} // namespace ofs
