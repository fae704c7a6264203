// ofs-cli run: a headless flight (SPEC §7). Only argument parsing and output lives here; the
// flight and its report are engine/flight.h and engine/flight_report.h.
#include "app/cli.h"
#include "app/cli_common.h"

#include "engine/flight.h"
#include "engine/flight_report.h"
#include "engine/resources.h"
#include "engine/scenario.h"
#include "engine/simulation.h"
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
                    [--sample-hz N] [--json FILE|-]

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
Exit codes: 0 done, 1 assembly errors, 2 VM fault, 3 bad usage, 4 file error, 5 bad scenario.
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

} // namespace

int runCommand(const Args& args) {
    std::string file;
    std::string scenarioArg = "earth";
    std::optional<double> tMax;
    std::optional<std::uint64_t> clock;
    StopAt until = StopAt::Impact;
    std::string csvPath;
    double sampleHz = 10.0;
    std::string jsonPath;
    std::vector<std::string> stopWhenText; // parsed once the program is there: it may name labels

    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (isHelp(arg)) {
            std::cout << kRunHelp;
            return kOk;
        }
        const auto value = [&](const char* option) -> std::optional<std::string> {
            if (i + 1 >= args.size()) return std::nullopt;
            (void)option;
            return args[++i];
        };
        if (arg == "--scenario" || arg == "--t-max" || arg == "--clock" || arg == "--until" ||
            arg == "--csv" || arg == "--sample-hz" || arg == "--json" || arg == "--stop-when") {
            const auto v = value(arg.c_str());
            if (!v) return usageError(arg + " needs a value");
            if (arg == "--scenario") {
                scenarioArg = *v;
            } else if (arg == "--t-max") {
                tMax = parseNumber(*v);
                if (!tMax || *tMax <= 0.0)
                    return usageError("--t-max: expected a positive number of seconds, got '" + *v +
                                      "'");
            } else if (arg == "--clock") {
                clock = parseUnsigned(*v);
                if (!clock || *clock < kMinClock_Hz || *clock > kMaxClock_Hz)
                    return usageError("--clock: expected an integer from 1000 to 100000000, got '" +
                                      *v + "'");
            } else if (arg == "--until") {
                if (*v == "impact")
                    until = StopAt::Impact;
                else if (*v == "halt")
                    until = StopAt::Halt;
                else if (*v == "t-max")
                    until = StopAt::TMax;
                else
                    return usageError("--until: expected impact, halt or t-max, got '" + *v + "'");
            } else if (arg == "--stop-when") {
                stopWhenText.push_back(*v);
            } else if (arg == "--csv") {
                csvPath = *v;
            } else if (arg == "--sample-hz") {
                const auto hz = parseNumber(*v);
                if (!hz || *hz <= 0.0 || *hz > 250.0)
                    return usageError(
                        "--sample-hz: expected a number above 0 and at most 250, got '" + *v + "'");
                sampleHz = *hz;
            } else {
                jsonPath = *v;
            }
        } else if (!arg.empty() && arg[0] == '-' && arg != "-") {
            return usageError("unknown option '" + arg + "'");
        } else if (file.empty()) {
            file = arg;
        } else {
            return usageError("one program at a time (got '" + file + "' and '" + arg + "')");
        }
    }
    if (file.empty()) return usageError("no program given");

    std::optional<vm::Program> assembled = assembleFile(file);
    if (!assembled) return kFileError;
    if (!assembled->ok()) return kAsmErrors;
    auto program = std::make_shared<vm::Program>(std::move(*assembled));
    std::vector<FlightWatch> stopWhen;
    for (const std::string& text : stopWhenText) {
        ConditionError error;
        auto watch = parseFlightWatch(text, &error, program.get());
        if (!watch) return usageError("--stop-when '" + text + "': " + error.text());
        stopWhen.push_back(std::move(*watch));
    }

    if (looksLikeFile(scenarioArg) && !readFile(scenarioArg)) return kFileError;
    Scenario scenario;
    try {
        scenario = loadScenario(scenarioArg, scenariosDir());
    } catch (const ScenarioError& e) {
        std::cerr << e.what() << "\n";
        return kBadScenario;
    }
    if (clock) scenario.clock_Hz = *clock;
    if (tMax) scenario.tMax_s = *tMax;

    // The CSV streams as the flight goes; open it first so a bad path fails before flying.
    std::ofstream csvFile;
    std::ostream* csv = nullptr;
    const std::string csvTemp = csvPath + ".tmp-ofs";
    if (csvPath == "-") {
        csv = &std::cout;
    } else if (!csvPath.empty()) {
        csvFile.open(csvTemp, std::ios::binary | std::ios::trunc);
        if (!csvFile) {
            std::cerr << "ofs-cli: cannot write " << csvPath << "\n";
            return kFileError;
        }
        csv = &csvFile;
    }

    Simulation simulation(scenario, program);
    FlightOptions options;
    options.until = until;
    options.tMax_s = scenario.tMax_s;
    options.sampleHz = csv ? sampleHz : 0.0;
    options.stopWhen = std::move(stopWhen);
    RunObserver observer(csv, isatty(STDERR_FILENO) != 0);
    const Outcome outcome = fly(simulation, options, &observer);
    observer.erase();

    if (csvFile.is_open()) {
        csvFile.close();
        std::error_code error;
        if (!csvFile || (std::filesystem::rename(csvTemp, csvPath, error), error)) {
            std::cerr << "ofs-cli: cannot write " << csvPath << "\n";
            std::filesystem::remove(csvTemp, error);
            return kFileError;
        }
    }

    FlightReport report;
    report.programName = file;
    report.scenarioName = scenarioArg;
    report.outcome = outcome;
    report.stoppedBy = observer.stoppedBy();
    if (!jsonPath.empty()) {
        if (!writeOutput(jsonPath, summaryJson(simulation, report).dump(2) + "\n"))
            return kFileError;
    }
    if (jsonPath != "-" && csvPath != "-") std::cout << summaryText(simulation, report);

    const vm::Machine& machine = std::as_const(simulation).machine();
    if (machine.state() == vm::MachineState::Faulted) {
        std::cerr << vm::formatFault(file, machine.fault(), program.get()) << "\n";
        return kVmFault;
    }
    return kOk;
}

} // namespace ofs::cli
