// ofs-cli run: a headless flight. Only argument parsing and output lives here; the
// flight and its report are engine/headless_flight.h and engine/headless_report.h.
#include "app/cli.h"
#include "app/cli_common.h"

#include "engine/headless_flight.h"
#include "engine/headless_report.h"
#include "engine/recording.h"
#include "engine/resources.h"
#include "engine/scenario.h"
#include "engine/simulation.h"
#include "engine/units.h"
#include "vm/assembler.h"
#include "vm/fault_report.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <unistd.h>

namespace ofs::cli {

namespace {

constexpr const char* kRunHelp =
    R"(usage: ofs-cli run FILE.asm [--scenario NAME|FILE.json] [--t-max SECONDS] [--clock HZ]
                    [--until impact|halt|t-max] [--stop-when WATCH]... [--csv FILE]
                    [--sample-hz N] [--json FILE|-] [--record FILE.ofsflight]
       ofs-cli run --replay FILE.ofsflight [--csv FILE] [--sample-hz N] [--json FILE|-]

Fly a program headless: the flight computer, the bus and the rocket in lockstep, 4 ms a tick,
as fast as the host allows. Prints a summary of the flight (or JSON with --json -).
  --scenario NAME|FILE   a preset (earth, leo-400, ofs-classic) or a scenario JSON file
                         (default: earth)
  --t-max SECONDS        end the flight at this simulated time (default: the scenario's, 3600)
  --clock HZ             instructions per simulated second, 1000 to 100000000
                         (default: the scenario's, 100000)
  --until impact         end at impact, a VM fault or t-max (the default)
  --until halt           also end when the program halts
  --until t-max          fly on after a halt or a fault, to impact or t-max
  --stop-when WATCH      end the flight when a flight watchpoint fires (repeatable): a
                         condition becoming true ('altitude < 50', 'TM_VSPEED < 0'),
                         'event apogee' (or lift-off, engine-cut-off, perigee, ...), or
                         'cmd 1' (a command with that code carried out); outcome "watch"
  --csv FILE|-           write the telemetry as CSV (header row, 17 significant digits)
  --sample-hz N          CSV rows per simulated second (default 10, at most 250); the final
                         state is always the last row
  --json FILE|-          write the summary as JSON to FILE, or to standard output with -
  --record FILE          also save the flight as a recording (.ofsflight: program, scenario,
                         inputs, build and state digests), written when the flight ends
  --replay FILE          fly a recording again and check that it reproduces bit for bit; if
                         not, names the first tick known to differ and exits with 6
Exit codes: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error (also a
recording that cannot be read), 5 bad scenario, 6 the replay diverged from its recording.
)";

int usageError(const std::string& message) {
    return cli::usageError("ofs-cli run", message, kRunHelp);
}

std::optional<double> parseNumber(const std::string& text) {
    try {
        std::size_t used = 0;
        const double value = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(value)) return std::nullopt;
        return value;
    } catch (...) {
        return std::nullopt;
    }
}

bool looksLikeFile(const std::string& scenario) {
    return scenario.find('/') != std::string::npos ||
           (scenario.size() > 5 && scenario.compare(scenario.size() - 5, 5, ".json") == 0);
}

// CSV rows as the flight goes, and a one-line progress display on a terminal.
class RunObserver final : public FlightObserver {
public:
    RunObserver(std::ostream* csv, bool showProgress) : csv_(csv), showProgress_(showProgress) {
        if (csv_) *csv_ << csvHeader();
    }

    void sample(const Readout& readout) override {
        if (csv_) *csv_ << csvRow(readout);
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
    std::ostream* csv_;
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
    std::vector<std::string> stopWhen; // parsed once the program is there: it may name labels
};

// Parses the options; returns an exit code when the command must end here.
std::optional<int> parseArgs(const Args& args, RunArgs& out) {
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (isHelp(arg)) {
            std::cout << kRunHelp;
            return kOk;
        }
        if (arg == "--scenario" || arg == "--t-max" || arg == "--clock" || arg == "--until" ||
            arg == "--csv" || arg == "--sample-hz" || arg == "--json" || arg == "--record" ||
            arg == "--replay" || arg == "--stop-when") {
            if (i + 1 >= args.size()) return usageError(arg + " needs a value");
            const std::string& v = args[++i];
            if (arg == "--scenario") {
                out.scenario = v;
                out.scenarioGiven = true;
            } else if (arg == "--t-max") {
                out.tMax = parseNumber(v);
                if (!out.tMax || *out.tMax <= 0.0)
                    return usageError("--t-max: expected a positive number of seconds, got '" + v +
                                      "'");
            } else if (arg == "--clock") {
                out.clock = parseUnsigned(v);
                if (!out.clock || *out.clock < kMinClock_Hz || *out.clock > kMaxClock_Hz)
                    return usageError("--clock: expected an integer from 1000 to 100000000, got '" +
                                      v + "'");
            } else if (arg == "--until") {
                out.until = stopAtFromName(v);
                if (!out.until)
                    return usageError("--until: expected impact, halt or t-max, got '" + v + "'");
            } else if (arg == "--stop-when") {
                out.stopWhen.push_back(v);
            } else if (arg == "--csv") {
                out.csvPath = v;
            } else if (arg == "--sample-hz") {
                const auto hz = parseNumber(v);
                // At most one sample a tick.
                if (!hz || *hz <= 0.0 || *hz > static_cast<double>(kTicksPerSecond))
                    return usageError(
                        "--sample-hz: expected a number above 0 and at most 250, got '" + v + "'");
                out.sampleHz = *hz;
            } else if (arg == "--json") {
                out.jsonPath = v;
            } else if (arg == "--record") {
                out.recordPath = v;
            } else {
                out.replayPath = v;
            }
        } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
            return usageError("unknown option '" + arg + "'");
        } else if (out.file.empty()) {
            out.file = arg;
        } else {
            return usageError("one program at a time (got '" + out.file + "' and '" + arg + "')");
        }
    }
    if (!out.replayPath.empty()) {
        // A recording says what it flies, and how far.
        if (!out.file.empty())
            return usageError("--replay flies the recording's own program (got '" + out.file +
                              "' too)");
        if (out.scenarioGiven || out.tMax || out.clock || out.until || !out.stopWhen.empty())
            return usageError("--replay takes the scenario, clock, t-max, --until and "
                              "--stop-when from the recording");
        if (!out.recordPath.empty()) return usageError("--record and --replay together");
        return std::nullopt;
    }
    if (out.file.empty()) return usageError("no program given");
    return std::nullopt;
}

// The CSV streams as the flight goes into a temporary file, renamed at the end.
class CsvOutput {
public:
    explicit CsvOutput(std::string path) : path_(std::move(path)), temp_(path_ + ".tmp-ofs") {}

    // False (after saying why) when the file cannot be written: before flying.
    bool open() {
        if (path_ == "-") {
            stream_ = &std::cout;
        } else if (!path_.empty()) {
            file_.open(temp_, std::ios::binary | std::ios::trunc);
            if (!file_) {
                std::cerr << "ofs-cli: cannot write " << path_ << "\n";
                return false;
            }
            stream_ = &file_;
        }
        return true;
    }
    [[nodiscard]] std::ostream* stream() const { return stream_; }
    bool close() {
        if (!file_.is_open()) return true;
        file_.close();
        std::error_code error;
        if (!file_ || (std::filesystem::rename(temp_, path_, error), error)) {
            std::cerr << "ofs-cli: cannot write " << path_ << "\n";
            std::filesystem::remove(temp_, error);
            return false;
        }
        return true;
    }

private:
    std::string path_;
    std::string temp_;
    std::ofstream file_;
    std::ostream* stream_ = nullptr;
};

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
        if (!writeOutput(a.jsonPath, summary.dump(2) + "\n")) return kFileError;
    }
    if (a.jsonPath != "-" && a.csvPath != "-") std::cout << summaryText(simulation, report);
    if (replay) std::cerr << "ofs-cli: " << replay->message << "\n";
    if (replay && !replay->reproduced) return kReplayDiverged;

    const vm::Machine& machine = std::as_const(simulation).machine();
    if (machine.state() == vm::MachineState::Faulted) {
        std::cerr << vm::formatFault(programName, machine.fault(), simulation.program()) << "\n";
        return kVmFault;
    }
    return kOk;
}

int replayCommand(const RunArgs& a) {
    const std::optional<std::string> text = readFile(a.replayPath);
    if (!text) return kFileError;
    Recording recording;
    try {
        recording = parseRecording(*text, a.replayPath);
    } catch (const RecordingError& e) {
        std::cerr << "ofs-cli: " << e.what() << "\n";
        return kFileError;
    }
    Scenario scenario;
    try {
        scenario = recordedScenario(recording.scenario, scenariosDir());
    } catch (const ScenarioError& e) {
        std::cerr << a.replayPath << ": " << e.what() << "\n";
        return kBadScenario;
    }
    std::vector<std::shared_ptr<const vm::Program>> programs;
    try {
        programs = assemblePrograms(recording);
    } catch (const RecordingError& e) {
        std::cerr << a.replayPath << ": " << e.what() << "\n";
        return kAsmErrors;
    }

    CsvOutput csv(a.csvPath);
    if (!csv.open()) return kFileError;
    Simulation simulation(scenario, programs.front());
    FlightOptions options = recordedOptions(recording);
    options.sampleHz = csv.stream() ? a.sampleHz : 0.0;
    RunObserver observer(csv.stream(), isatty(STDERR_FILENO) != 0);
    ReplayObserver replay(recording, programs, &observer);
    const Outcome outcome = fly(simulation, options, &replay);
    observer.erase();
    if (!csv.close()) return kFileError;
    const ReplayCheck check = replay.finish(simulation);
    return report(a, recording.programs.back().file, recording.scenario.source, simulation, outcome,
                  &check);
}

int flyCommand(const RunArgs& a) {
    const std::optional<std::string> source = readFile(a.file);
    if (!source) return kFileError;
    std::optional<vm::Program> assembled = assembleFile(a.file);
    if (!assembled) return kFileError;
    if (!assembled->ok()) return kAsmErrors;
    auto program = std::make_shared<vm::Program>(std::move(*assembled));
    std::vector<FlightWatch> stopWhen;
    for (const std::string& text : a.stopWhen) {
        ConditionError error;
        auto watch = parseFlightWatch(text, &error, program.get());
        if (!watch) return usageError("--stop-when '" + text + "': " + error.text());
        stopWhen.push_back(std::move(*watch));
    }

    std::optional<std::string> scenarioText;
    if (looksLikeFile(a.scenario)) {
        scenarioText = readFile(a.scenario);
        if (!scenarioText) return kFileError;
    }
    Scenario scenario;
    try {
        scenario = loadScenario(a.scenario, scenariosDir());
    } catch (const ScenarioError& e) {
        std::cerr << e.what() << "\n";
        return kBadScenario;
    }
    if (a.clock) scenario.clock_Hz = *a.clock;
    if (a.tMax) scenario.tMax_s = *a.tMax;

    CsvOutput csv(a.csvPath);
    if (!csv.open()) return kFileError;
    Simulation simulation(scenario, program);
    FlightOptions options;
    options.until = a.until.value_or(StopAt::Impact);
    options.tMax_s = scenario.tMax_s;
    options.sampleHz = csv.stream() ? a.sampleHz : 0.0;
    options.stopWhen = std::move(stopWhen);
    RunObserver observer(csv.stream(), isatty(STDERR_FILENO) != 0);

    Recording recording;
    recording.scenario.source = a.scenario;
    recording.scenario.fileText = scenarioText.value_or("");
    recording.scenario.clock_Hz = scenario.clock_Hz;
    recording.scenario.tMax_s = scenario.tMax_s;
    recording.until = options.until;
    recording.programs.push_back(RecordedProgram{0, a.file, *source});
    RecordingObserver recorder(recording, &observer);
    const bool recording_ = !a.recordPath.empty();
    const Outcome outcome =
        fly(simulation, options, recording_ ? static_cast<FlightObserver*>(&recorder) : &observer);
    observer.erase();
    if (!csv.close()) return kFileError;
    if (recording_) {
        recording.inputs = simulation.hostInputs();
        recorder.finish(simulation);
        if (!writeFileAtomic(a.recordPath, toJson(recording))) return kFileError;
    }
    return report(a, a.file, a.scenario, simulation, outcome, nullptr, observer.stoppedBy());
}

} // namespace

int runCommand(const Args& args) {
    RunArgs a;
    if (const std::optional<int> done = parseArgs(args, a)) return *done;
    return a.replayPath.empty() ? flyCommand(a) : replayCommand(a);
}

} // namespace ofs::cli
