// SPDX-License-Identifier: GPL-3.0-or-later
// ofs-cli run: a headless flight. Only argument parsing and output lives here; the
// flight and its report are engine/flight/headless_flight.h and engine/io/headless_report.h.
#include "app/cli.h"
#include "app/cli_common.h"
#include "app/cli_values.h"
#include "app/output_file.h"
#include "app/printable.h"

#include "engine/conditions/mission.h"
#include "engine/flight/headless_flight.h"
#include "engine/flight/simulation.h"
#include "engine/io/grading.h"
#include "engine/io/headless_report.h"
#include "engine/io/mission_file.h"
#include "engine/io/progress.h"
#include "engine/io/recording.h"
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"
#include "engine/physics/units.h"
#include "vm/fault_report.h"
#include "vm/program.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

namespace ofs::cli {

// cli_values.h cannot include the engine's scenario.h (the VM-only CLI has no engine).
static_assert(kClockMin_Hz == ofs::kMinClock_Hz && kClockMax_Hz == ofs::kMaxClock_Hz);
static_assert(kMaxProgramBytes == ofs::kMaxProgramBytes);

namespace {

constexpr const char* kRunAbout = R"(fly the program headless in a scenario
The flight computer, the bus and the rocket in lockstep, 4 ms a tick, as fast as the host
allows. Prints the lines the program printed ([T+12.345] text) and a summary of the flight
(or JSON with --json -, its "console" the lines). With --replay FILE.ofsflight
instead of FILE, flies a recording again and checks that it reproduces bit for bit.)";

constexpr const char* kRunExitCodes =
    R"(Exit codes: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error (also a
recording that cannot be read), 5 bad scenario, 6 the replay diverged from its recording.)";

// CSV rows as the flight goes, and a one-line progress display on a terminal.
class RunObserver final : public FlightObserver {
public:
    RunObserver(OutputFile* csv, AtmosphereModel atmosphere, bool showProgress)
        : csv_(csv), atmosphere_(atmosphere), showProgress_(showProgress) {
        if (csv_) csv_->write(csvHeader());
    }

    void sample(const Readout& readout) override {
        if (csv_) csv_->write(csvRow(readout, atmosphere_));
    }

    void progress(const Simulation& sim) override {
        if (!showProgress_) return;
        const auto now = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double>(now - start_).count();
        if (wall < 1.0 || now - lastShown_ < std::chrono::milliseconds(100)) return;
        lastShown_ = now;
        const Readout r = sim.readout();
        std::fprintf(
            stderr, "\r  t %9.1f s   altitude %9.3f km   speed %7.3f km/s   x%.0f real time \033[K",
            r.time_s, r.altitude_m / 1000.0, r.speed_mps / 1000.0, r.time_s / wall);
        std::fflush(stderr);
        shown_ = true;
    }

    void erase() {
        if (shown_) std::fputs("\r\033[K", stderr);
        std::fflush(stderr);
    }

    void stopped(const FlightWatch& watch) override { stoppedBy_ = watch.text; }
    const std::string& stoppedBy() const { return stoppedBy_; }

private:
    OutputFile* csv_;
    AtmosphereModel atmosphere_;
    std::string stoppedBy_;
    bool showProgress_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point lastShown_{};
};

struct RunArgs {
    std::string file;
    std::string scenario = "earth";
    bool scenarioGiven = false;
    std::optional<double> tMax;
    std::optional<std::uint64_t> clock;
    std::optional<StopAt> until;
    std::string csvPath;
    double sampleHz = 10.0;
    std::string jsonPath;
    std::string recordPath;
    std::string replayPath;
    std::string mission;               // --mission: its scenario and t_max_s, evaluated every tick
    std::vector<std::string> stopWhen; // parsed once the program is there: it may name labels
};

// The CSV of --csv, streamed as the flight goes into a temporary file that the end renames;
// none without --csv. False, after saying why, when it cannot be created: before flying.
bool openCsv(const std::string& path, std::optional<OutputFile>& csv) {
    if (path.empty()) return true;
    csv.emplace(path);
    return csv->open();
}

// The scenario of --scenario: a preset, or a file read once, so that a recording holds the
// very text that was flown. An exit code when it cannot be had (after saying why).
int loadRunScenario(const std::string& nameOrFile, Scenario& scenario, std::string& fileText) {
    try {
        if (namesScenarioFile(nameOrFile)) {
            fileText = readFileText(nameOrFile, kMaxScenarioBytes);
            scenario = parseScenario(fileText, nameOrFile, scenariosDir());
        } else {
            scenario = loadPreset(nameOrFile, scenariosDir());
        }
    } catch (const FileReadError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    } catch (const ScenarioError& e) {
        std::cerr << printable(e.what()) << "\n";
        return kBadScenario;
    }
    return kOk;
}

// A passed mission goes into the user's progress file, with its best scores. False, after
// saying why, when it could not be kept.
bool recordMissionPass(const Mission& mission, const Simulation& simulation) {
    const MissionProgress& progress = simulation.missionProgress();
    if (progress.status != MissionStatus::Passed) return true;
    std::vector<std::optional<double>> scores;
    const std::size_t bytes = simulation.program() ? simulation.program()->image.size() : 0;
    for (const MissionScore& score : mission.scores)
        scores.push_back(scoreValue(score, progress, bytes));
    const PassRecorded recorded = recordPass(mission, scores);
    if (!recorded.notice.empty()) std::cerr << "ofs-cli: " << printable(recorded.notice) << "\n";
    if (!recorded.ok()) std::cerr << "ofs-cli: " << printable(recorded.error) << "\n";
    return recorded.ok();
}

// The lines the program printed, before the summary: "[T+12.345] text", an unfinished last
// line at the time the flight ended.
void printConsole(const Simulation& simulation) {
    std::string out;
    for (const ConsoleLine& line : simulation.consoleLines())
        out += consoleLine(line.time_s, line.text);
    if (const std::uint64_t more = simulation.consoleLineCount() - simulation.consoleLines().size())
        out += "(the console keeps the first " + std::to_string(simulation.consoleLines().size()) +
               " lines; " + std::to_string(more) + " more were printed)\n";
    if (!simulation.consolePending().empty())
        out += consoleLine(simulation.time_s(), simulation.consolePending());
    if (!out.empty()) std::cout << out << "\n";
}

// What a flight was, for the summary and the exit code.
int report(const RunArgs& a, const std::string& programName, const std::string& scenarioName,
           const Simulation& simulation, Outcome outcome, const ReplayCheck* replay,
           const std::string& stoppedBy = {}) {
    FlightReport report;
    report.programName = programName;
    report.scenarioName = scenarioName;
    report.outcome = outcome;
    report.stoppedBy = stoppedBy;
    if (!a.jsonPath.empty()) {
        nlohmann::json summary = summaryJson(simulation, report);
        if (replay) {
            summary["replay"] = {{"reproduced", replay->reproduced},
                                 {"first_divergent_tick", nullptr},
                                 {"message", replay->message}};
            if (replay->firstDivergentTick)
                summary["replay"]["first_divergent_tick"] = *replay->firstDivergentTick;
        }
        if (!writeOutput(a.jsonPath, jsonText(summary))) return kFileError;
    }
    if (a.jsonPath != "-" && a.csvPath != "-") {
        printConsole(simulation);
        std::cout << printableLines(summaryText(simulation, report));
    }
    if (replay) std::cerr << "ofs-cli: " << printable(replay->message) << "\n";
    if (replay && !replay->reproduced) return kReplayDiverged;
    if (outcome == Outcome::Invalid) {
        // The scenario's figures passed their ranges but the physics still broke down.
        std::cerr << "ofs-cli: the simulation stopped: the flight's state is no longer finite "
                     "(check the scenario's figures)\n";
        return kBadScenario;
    }

    const vm::Machine& machine = std::as_const(simulation).machine();
    if (machine.state() == vm::MachineState::Faulted) {
        std::cerr << printableLines(
                         vm::formatFault(programName, machine.fault(), simulation.program()))
                  << "\n";
        return kVmFault;
    }
    return kOk;
}

// The recording of --replay, its scenario and its programs. An exit code when one of them
// cannot be had (after saying why).
struct Replayed {
    Recording recording;
    Scenario scenario;
    std::vector<std::shared_ptr<const vm::Program>> programs;
};

int loadReplay(const std::string& path, Replayed& out) {
    try {
        out.recording = parseRecording(readFileText(path, kMaxRecordingBytes), path);
    } catch (const FileReadError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    } catch (const RecordingError& e) {
        std::cerr << "ofs-cli: " << printable(e.what()) << "\n";
        return kFileError;
    }
    try {
        out.scenario = recordedScenario(out.recording.scenario, scenariosDir());
    } catch (const ScenarioError& e) {
        std::cerr << printable(path + ": " + e.what()) << "\n";
        return kBadScenario;
    }
    try {
        out.programs = assemblePrograms(out.recording);
    } catch (const RecordingError& e) {
        std::cerr << printableLines(path + ": " + e.what()) << "\n";
        return kAsmErrors;
    }
    return kOk;
}

int replayCommand(const RunArgs& a) {
    OutputCheck outputs;
    outputs.input(a.replayPath);
    outputs.output("--csv", a.csvPath);
    outputs.output("--json", a.jsonPath);
    if (const int code = outputs.check()) return code;
    Replayed replayed;
    if (const int code = loadReplay(a.replayPath, replayed)) return code;
    const Recording& recording = replayed.recording;

    std::optional<OutputFile> csv;
    if (!openCsv(a.csvPath, csv)) return kFileError;
    Simulation simulation(replayed.scenario, replayed.programs.front(),
                          recordedTelemetryBase(recording));
    // A flight recorded with a mission replays with it: its digests cover the mission's part.
    // It carries the mission's text (older recordings only its id, a shipped mission).
    if (!recording.mission.empty()) {
        std::shared_ptr<const Mission> mission;
        if (recording.missionText.empty()) {
            if (const int code = loadCliMission(recording.mission, mission)) return code;
        } else {
            try {
                mission = recordedMission(recording, scenariosDir());
            } catch (const RecordingError& e) {
                std::cerr << printable(a.replayPath + ": " + e.what()) << "\n";
                return kBadScenario;
            }
        }
        simulation.setMission(mission);
    }
    FlightOptions options = recordedOptions(recording);
    options.sampleHz = csv ? a.sampleHz : 0.0;
    // The CSV rows come from the observer, the summary from the events: no 10 Hz history, so
    // memory does not grow with the flight's length.
    options.keepHistory = false;
    RunObserver observer(csv ? &*csv : nullptr, simulation.scenario().atmosphere,
                         isatty(STDERR_FILENO) != 0);
    ReplayObserver replay(recording, replayed.programs, &observer);
    const Outcome outcome = fly(simulation, options, &replay);
    observer.erase();
    if (csv && !csv->commit()) return kFileError;
    const ReplayCheck check = replay.finish(simulation);
    return report(a, recording.programs.back().file, recording.scenario.source, simulation, outcome,
                  &check);
}

// The program of a flight, assembled from the text read once (the text a recording keeps),
// and its --stop-when watchpoints, which may name its labels.
struct FlightProgram {
    std::string source;
    std::shared_ptr<const vm::Program> program;
    std::vector<FlightWatch> stopWhen;
};

// `outputs` checked again once the program's includes are known: they are inputs too.
int loadProgram(const CLI::App& app, const RunArgs& a, FlightProgram& out, OutputCheck& outputs) {
    std::optional<std::string> source = readFile(a.file);
    if (!source) return kFileError;
    out.source = std::move(*source);
    auto program = std::make_shared<vm::Program>(assembleSource(a.file, out.source));
    outputs.inputs(*program);
    if (const int code = outputs.check()) return code;
    if (!program->ok()) {
        // A grading script reading --json learns why there is no flight.
        if (!a.jsonPath.empty())
            writeOutput(a.jsonPath, jsonText(assemblyErrorsJson(a.file, *program)));
        return kAsmErrors;
    }
    out.program = program;
    for (const std::string& text : a.stopWhen) {
        ConditionError error;
        auto watch = parseFlightWatch(text, &error, program.get());
        if (!watch)
            return usageError(app, "--stop-when '" + clipText(text) +
                                       "': " + clipText(error.text(), 200));
        out.stopWhen.push_back(std::move(*watch));
    }
    return kOk;
}

Recording recordingOf(const RunArgs& a, const FlightProgram& flight, const Scenario& scenario,
                      std::string scenarioText, StopAt until) {
    Recording recording;
    recording.scenario.source = a.scenario;
    recording.scenario.fileText = std::move(scenarioText);
    recording.scenario.clock_Hz = scenario.clock_Hz;
    recording.scenario.tMax_s = scenario.tMax_s;
    recording.until = until;
    recording.programs.push_back(recordedProgram(0, a.file, flight.source, *flight.program));
    return recording;
}

// The JSON writer throws on text that is not UTF-8 (a program's file name may be any bytes):
// that is an output that cannot be written, not a crash.
bool writeRecording(const std::string& path, const Recording& recording) {
    std::string text;
    try {
        text = toJson(recording);
    } catch (const std::exception& e) {
        std::cerr << "ofs-cli: cannot write " << printable(path) << ": " << printable(e.what())
                  << "\n";
        return false;
    }
    return writeOutput(path, text);
}

int flyCommand(const CLI::App& app, const RunArgs& a) {
    OutputCheck outputs;
    outputs.input(a.file);
    if (namesScenarioFile(a.scenario)) outputs.input(a.scenario);
    if (!a.mission.empty()) {
        outputs.input(missionFilePath(a.mission).string());
        outputs.input(progressFile().string());
        outputs.input(progressFile().string() + ".lock");
    }
    outputs.output("--csv", a.csvPath);
    outputs.output("--json", a.jsonPath);
    outputs.output("--record", a.recordPath);
    if (const int code = outputs.check()) return code;
    FlightProgram flight;
    if (const int code = loadProgram(app, a, flight, outputs)) return code;
    Scenario scenario;
    std::string scenarioText;
    std::shared_ptr<const Mission> mission;
    if (!a.mission.empty()) {
        if (const int code = loadCliMission(a.mission, mission)) return code;
        scenario = mission->scenario;
    } else if (const int code = loadRunScenario(a.scenario, scenario, scenarioText)) {
        return code;
    }
    if (a.clock) scenario.clock_Hz = *a.clock;
    if (a.tMax) scenario.tMax_s = *a.tMax;

    std::optional<OutputFile> csv;
    if (!openCsv(a.csvPath, csv)) return kFileError;
    Simulation simulation(scenario, flight.program);
    if (mission) simulation.setMission(mission);
    FlightOptions options;
    options.stopAtMissionEnd = mission != nullptr;
    options.until = a.until.value_or(StopAt::Impact);
    options.tMax_s = scenario.tMax_s;
    options.sampleHz = csv ? a.sampleHz : 0.0;
    options.keepHistory = false; // as for a replay: memory independent of the flight's length
    options.stopWhen = std::move(flight.stopWhen);
    RunObserver observer(csv ? &*csv : nullptr, simulation.scenario().atmosphere,
                         isatty(STDERR_FILENO) != 0);
    Recording recording = recordingOf(a, flight, scenario, std::move(scenarioText), options.until);
    if (mission) {
        recording.mission = mission->id;
        recording.missionText = mission->sourceText;
        const double tMax_s = recording.scenario.tMax_s;
        recording.scenario = missionScenario(*mission);
        recording.scenario.tMax_s = tMax_s;
    }
    RecordingObserver recorder(recording, &observer);
    const bool recorded = !a.recordPath.empty();
    const Outcome outcome =
        fly(simulation, options, recorded ? static_cast<FlightObserver*>(&recorder) : &observer);
    observer.erase();
    if (csv && !csv->commit()) return kFileError;
    if (recorded) {
        recording.inputs = simulation.hostInputs();
        recorder.finish(simulation);
        if (!writeRecording(a.recordPath, recording)) return kFileError;
    }
    const bool kept = !mission || recordMissionPass(*mission, simulation);
    const std::string& scenarioName = mission ? mission->scenarioSource : a.scenario;
    const int code =
        report(a, a.file, scenarioName, simulation, outcome, nullptr, observer.stoppedBy());
    return code == kOk && !kept ? kFileError : code; // a pass that was lost is no success
}

// What the parser cannot say alone: a replay takes everything but its outputs from the
// recording, and a flight needs a program.
int runCommand(const CLI::App& app, RunArgs& a) {
    a.scenarioGiven = app.count("--scenario") > 0;
    if (!a.mission.empty() && a.scenarioGiven)
        return usageError(app, "--mission flies in the mission's own scenario (no --scenario)");
    // The clock is part of the mission's conditions: ten times the instructions a second is
    // another, easier mission (grade refuses such a recording as wrong-conditions).
    if (!a.mission.empty() && a.clock)
        return usageError(app, "--mission flies at the mission's own clock (no --clock)");
    if (a.replayPath.empty())
        return a.file.empty() ? usageError(app, "no program given") : flyCommand(app, a);
    if (!a.file.empty())
        return usageError(app,
                          "--replay flies the recording's own program (got '" + a.file + "' too)");
    if (a.scenarioGiven || a.tMax || a.clock || a.until || !a.stopWhen.empty())
        return usageError(app, "--replay takes the scenario, clock, t-max, --until and "
                               "--stop-when from the recording");
    if (!a.recordPath.empty()) return usageError(app, "--record and --replay together");
    if (!a.mission.empty()) return usageError(app, "--mission flies a program, not a recording");
    return replayCommand(a);
}

ValueParser parseUntil(std::optional<StopAt>& out) {
    return [&out](const std::string& text) -> std::string {
        const std::optional<StopAt> until = stopAtFromName(text);
        if (!until) return "expected impact, halt or t-max, got '" + text + "'";
        out = until;
        return {};
    };
}

void addFlightOptions(CLI::App& app, RunArgs& a) {
    app.add_option("FILE", a.file, "the program, FILE.asm")->type_name("");
    app.add_option("--scenario", a.scenario,
                   "a preset (earth, leo-400, ofs-classic) or a scenario JSON\n"
                   "file (default: earth)")
        ->type_name("NAME|FILE");
    addValueOption(app, "--t-max", storeInto(a.tMax, parseTMax), "SECONDS",
                   "end the flight at this simulated time, at most 1e9 s\n"
                   "(default: the scenario's, 3600)");
    addValueOption(app, "--clock", storeInto(a.clock, parseClock), "HZ",
                   "instructions per simulated second, 1000 to 100000000\n"
                   "(default: the scenario's, 100000)");
    addValueOption(app, "--until", parseUntil(a.until), "WHEN",
                   "impact: end at impact, a VM fault or t-max (the default)\n"
                   "halt: also end when the program halts\n"
                   "t-max: fly on after a halt or a fault, to impact or t-max");
    app.add_option("--stop-when", a.stopWhen,
                   "end the flight when a flight watchpoint fires (repeatable):\n"
                   "a condition becoming true ('altitude < 50', 'TM_VSPEED < 0'),\n"
                   "'event apogee' (or lift-off, engine-cut-off, perigee, ...),\n"
                   "or 'cmd 1' (a command with that code carried out); outcome\n"
                   "\"watch\"")
        ->type_name("WATCH")
        ->allow_extra_args(false);
    app.add_option("--mission", a.mission,
                   "fly against a mission (an id from `ofs-cli missions`, or a\n"
                   "mission file): its scenario and time limit, the flight ends\n"
                   "when it is passed or failed, the summary and the JSON say\n"
                   "which (\"mission\"), and a pass is kept in your progress file")
        ->type_name("ID|FILE");
}

void addOutputOptions(CLI::App& app, RunArgs& a) {
    app.add_option("--csv", a.csvPath,
                   "write the telemetry as CSV (header row, 17 significant\ndigits)")
        ->type_name("FILE|-");
    addValueOption(app, "--sample-hz", storeInto(a.sampleHz, parseSampleHz), "N",
                   "CSV rows per simulated second (default 10, at most 250);\n"
                   "the final state is always the last row");
    app.add_option("--json", a.jsonPath,
                   "write the summary as JSON to FILE, or to standard output\nwith -")
        ->type_name("FILE|-");
    app.add_option("--record", a.recordPath,
                   "also save the flight as a recording (.ofsflight: program,\n"
                   "scenario, inputs, build and state digests), written when\n"
                   "the flight ends")
        ->type_name("FILE");
    app.add_option("--replay", a.replayPath,
                   "fly a recording again and check that it reproduces bit for\n"
                   "bit; if not, names the first tick known to differ and\n"
                   "exits with 6")
        ->type_name("FILE");
}

} // namespace

Subcommand addRunCommand(CLI::App& root) {
    auto a = std::make_shared<RunArgs>();
    CLI::App* app = root.add_subcommand("run", kRunAbout);
    app->footer(kRunExitCodes);
    addFlightOptions(*app, *a);
    addOutputOptions(*app, *a);
    return {app, [app, a] { return runCommand(*app, *a); }};
}

} // namespace ofs::cli
