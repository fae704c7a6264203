// SPDX-License-Identifier: GPL-3.0-or-later
// engine/'s Simulation, flown through a Timeline, behind the IDE's backend seam: the whole
// flight, or the computer-only scenario (the IDE's "VM only").
#include "ide/sim/sim_backend.h"

#include "ide/editor/file_io.h"
#include "ide/view3d/view_feed.h"

#include "engine/flight/bus.h"
#include "engine/flight/simulation.h"
#include "engine/flight/thrust_check.h"
#include "engine/flight/timeline.h"
#include "engine/io/mission_file.h"
#include "engine/io/recording.h"
#include "engine/io/resources.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"
#include "engine/physics/units.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ofs::ide {

namespace {

// The program's text as the assembler read it: its lines, joined again.
std::string programText(const vm::Program& program) {
    return program.lines.joined();
}

class FlightBackend final : public SimBackend {
public:
    FlightBackend(Scenario scenario, QString preset,
                  std::shared_ptr<const Mission> mission = nullptr)
        : scenario_(std::move(scenario)), preset_(std::move(preset)), mission_(std::move(mission)) {
    }

    QString name() const override {
        return scenario_.computerOnly ? QObject::tr("VM only")
                                      : QString::fromStdString(scenario_.name);
    }
    bool hasRocket() const override { return !scenario_.computerOnly; }
    AtmosphereModel atmosphere() const override { return scenario_.atmosphere; }

    void load(std::shared_ptr<const vm::Program> program) override {
        Timeline::Options options;
        options.mission = mission_;
        timeline_ = std::make_unique<Timeline>(scenario_, std::move(program), options);
        samplesTaken_ = commandsTaken_ = eventsTaken_ = consoleTaken_ = 0;
        clamped_.clear();
        droppedNoted_ = false;
        branchesSeen_ = 0;
        facts_ = {};
        view_.reset();
    }
    TickStatus tick() override {
        return noteTick([this] { return timeline_->tick(); });
    }
    TickStatus stepInstruction() override {
        return noteTick([this] { return timeline_->stepInstruction(); });
    }
    TickFacts lastTickFacts() const override { return facts_; }
    bool offerCommand(std::uint32_t code, double value) override {
        return timeline_ && timeline_->offerCommand(code, value);
    }
    vm::RunResult lastStop() const override {
        return timeline_ ? timeline_->present().lastStop() : vm::RunResult{};
    }

    vm::Machine& machine() override { return timeline_->machine(); }
    double time_s() const override { return timeline_ ? timeline_->present().time_s() : 0.0; }
    std::uint64_t tickCount() const override {
        return timeline_ ? timeline_->present().tickCount() : 0;
    }
    bool midTick() const override { return timeline_ && timeline_->present().midTick(); }
    bool onRails() const override { return timeline_ && timeline_->present().onRails(); }

    bool canTravel() const override { return timeline_ != nullptr; }
    double knownEnd_s() const override { return timeline_ ? timeline_->known().time_s() : 0.0; }
    bool jumpToTime(double t_s) override { return timeline_ && timeline_->jumpToTime(t_s); }
    bool stepBackInstruction() override { return timeline_ && timeline_->stepBackInstruction(); }
    bool stepBackTick() override { return timeline_ && timeline_->stepBackTick(); }
    bool reverseContinue(const std::vector<std::uint32_t>& addresses,
                         const std::function<bool(const vm::Machine&)>& accept) override {
        if (!timeline_) return false;
        return timeline_->reverseContinue(addresses, [&accept](const Simulation& sim) {
            return !accept || accept(sim.machine());
        });
    }
    bool reflyFrom(std::shared_ptr<const vm::Program> program) override {
        return timeline_ && timeline_->reflyFrom(std::move(program));
    }
    bool takeHistoryRestart() override {
        if (!timeline_ || timeline_->branches() == branchesSeen_) return false;
        branchesSeen_ = timeline_->branches();
        samplesTaken_ = commandsTaken_ = eventsTaken_ = consoleTaken_ = 0;
        clamped_.clear();
        droppedNoted_ = false;
        return true;
    }

    QByteArray presentTelemetry() override {
        if (!timeline_ || timeline_->present().midTick()) return {};
        // What the next tick's step (1) will write: the same readout of the same state.
        if (!scratch_) scratch_ = std::make_unique<vm::Machine>();
        const Simulation& sim = timeline_->present();
        if (scenario_.computerOnly)
            Bus::writeClockOnly(*scratch_, sim.tickCount());
        else
            Bus::writeTelemetry(*scratch_, sim.readout());
        const auto memory = scratch_->memory();
        return QByteArray(reinterpret_cast<const char*>(memory.data()) + vm::kTelemetryBase,
                          static_cast<qsizetype>(vm::kMemorySize - vm::kTelemetryBase));
    }

    double thrustLimit_MN() const override {
        return scenario_.computerOnly ? 0.0 : greatestMaxThrust_N(scenario_.rocket) / kNewtonsPerMN;
    }

    // The attached stack's engine: after a separation, the upper stage's.
    double maxThrust_MN() const override {
        if (!timeline_) return scenario_.rocket.stackFrom(0).maxThrust_N / kNewtonsPerMN;
        return timeline_->present().activeRocket().maxThrust_N / kNewtonsPerMN;
    }

    double deltaVLeft_kmps() const override {
        if (!timeline_ || scenario_.computerOnly) return std::nan("");
        const Simulation& sim = timeline_->present();
        // Tsiolkovsky with the vacuum exhaust speed: what the tanks could still give, the
        // attached stack's engine first (the upper tanks count as its dry mass), then each
        // upper stage on its own tank.
        const StageSpec& active = sim.activeRocket();
        double deltaV = burnDeltaV(active.ispVacuum_s, sim.mass_kg(), active.dryMass_kg);
        if (const StackState* stack = sim.stack()) {
            const auto& stages = scenario_.rocket.stages;
            for (std::size_t i = stack->active + 1; i < stages.size(); ++i) {
                double mass = 0.0;
                for (std::size_t j = i; j < stages.size(); ++j)
                    mass += stages[j].dryMass_kg + stages[j].propellant_kg;
                deltaV += burnDeltaV(stages[i].ispVacuum_s, mass, mass - stages[i].propellant_kg);
            }
        }
        return deltaV / kMetresPerKm;
    }

    static double burnDeltaV(double ispVacuum_s, double mass_kg, double dryMass_kg) {
        if (dryMass_kg <= 0 || mass_kg <= dryMass_kg) return 0.0;
        return ispVacuum_s * kStandardGravity * std::log(mass_kg / dryMass_kg);
    }

    void takeOutput(std::vector<FlightSample>& samples, std::vector<LogLine>& commands,
                    std::vector<LogLine>& events) override {
        if (!timeline_) return;
        // The known flight: after a jump back it runs ahead of the present, and the plots
        // show all of it with the present marked.
        const Simulation* sim = &timeline_->known();
        const auto& recorded = sim->history().samples();
        std::optional<LogLine> insertion;
        for (; samplesTaken_ < recorded.size(); ++samplesTaken_) {
            const Readout& r = recorded[samplesTaken_];
            samples.push_back(toFlightSample(r));
            // Orbit insertion has no engine event: named here, as the 3D view marks it.
            if (samplesTaken_ == 0) insertionNoted_ = inOrbit(r); // started in orbit: none
            if (!insertionNoted_ && inOrbit(r)) {
                insertionNoted_ = true;
                insertion = LogLine{r.time_s, QObject::tr("%1s: orbit insertion (perigee %2 km, "
                                                          "apogee %3 km)")
                                                  .arg(r.time_s, 0, 'f', 3)
                                                  .arg(r.periapsisAltitude_m / 1000.0, 0, 'f', 1)
                                                  .arg(r.apoapsisAltitude_m / 1000.0, 0, 'f', 1)};
            }
        }
        const auto& log = sim->bus().log();
        for (; commandsTaken_ < log.size(); ++commandsTaken_) {
            const CommandLogEntry& entry = log[commandsTaken_];
            commands.push_back({entry.time_s, QString::fromStdString(entry.text)});
            if (entry.clampedTo_MN && entry.pc != kNoCommandPc)
                clamped_.push_back({entry.time_s, entry.pc, entry.value, *entry.clampedTo_MN});
        }
        // Past the bus's bound the commands are counted, not kept: say so once.
        if (sim->bus().logDropped() > 0 && !droppedNoted_) {
            droppedNoted_ = true;
            commands.push_back(
                {sim->time_s(), QObject::tr("(the log keeps the first %1 commands; later ones "
                                            "are carried out but not listed)")
                                    .arg(log.size())});
        }
        const auto& recordedEvents = sim->history().events();
        for (; eventsTaken_ < recordedEvents.size(); ++eventsTaken_) {
            const Event& e = recordedEvents[eventsTaken_];
            events.push_back({e.time_s, QStringLiteral("%1s: %2")
                                            .arg(e.time_s, 0, 'f', 3)
                                            .arg(QString::fromStdString(e.text))});
        }
        if (insertion) {
            // In time order among this call's events.
            const auto at = std::find_if(events.begin(), events.end(),
                                         [&](const LogLine& l) { return l.t_s > insertion->t_s; });
            events.insert(at, *insertion);
        }
    }

    void takeClamped(std::vector<ClampedCommand>& clamped) override {
        clamped.insert(clamped.end(), clamped_.begin(), clamped_.end());
        clamped_.clear();
    }

    void takeConsole(std::vector<LogLine>& lines) override {
        if (!timeline_) return;
        const auto& printed = timeline_->known().consoleLines();
        for (; consoleTaken_ < printed.size(); ++consoleTaken_)
            lines.push_back({printed[consoleTaken_].time_s,
                             QString::fromStdString(printed[consoleTaken_].text)});
    }
    std::uint64_t consoleLines() const override {
        return timeline_ ? timeline_->present().consoleLineCount() : 0;
    }
    QString consolePending() const override {
        if (!timeline_) return {};
        const std::string_view pending = timeline_->present().consolePending();
        return QString::fromUtf8(pending.data(), static_cast<qsizetype>(pending.size()));
    }

    bool writeRecording(const QString& path, const QString& programFile, QString* error) override {
        if (scenario_.computerOnly) {
            *error = QObject::tr("only a flight with a rocket can be recorded");
            return false;
        }
        if (!timeline_) {
            *error = QObject::tr("nothing has flown yet");
            return false;
        }
        std::vector<RecordedProgram> programs;
        for (const Timeline::Segment& segment : timeline_->segments())
            programs.push_back(recordedProgram(segment.fromTick, programFile.toStdString(),
                                               programText(*segment.program), *segment.program));
        RecordedScenario recorded;
        recorded.source = (recordedSource_.isEmpty() ? preset_ : recordedSource_).toStdString();
        recorded.fileText = recordedFileText_;
        recorded.clock_Hz = scenario_.clock_Hz;
        recorded.tMax_s = scenario_.tMax_s;
        const Simulation& known = timeline_->known();
        try {
            // The checkpoints come from flying it once more, from the launch to the end known.
            const Recording recording =
                recordFlight(scenario_, recorded, std::move(programs), known.hostInputs(),
                             known.tickCount(), mission_);
            const std::string json = toJson(recording);
            QString why;
            if (!saveFileAtomically(path, QByteArray::fromStdString(json), &why)) {
                *error = QObject::tr("cannot write %1: %2").arg(path, why);
                return false;
            }
        } catch (const std::exception& e) {
            *error = QString::fromStdString(e.what());
            return false;
        }
        return true;
    }

    bool loadRecording(const QString& path, QString* report) override {
        try {
            const Recording recording = readRecording(path.toStdString());
            Scenario scenario = recordedScenario(recording.scenario, scenariosDir());
            const auto programs = assemblePrograms(recording);
            scenario_ = std::move(scenario);
            recordedSource_ = QString::fromStdString(recording.scenario.source);
            recordedFileText_ = recording.scenario.fileText;
            // A recording flies with the mission it was flown with (its digests cover it),
            // whatever this backend's.
            if (recording.mission.empty())
                mission_.reset();
            else if (!mission_ || recording.mission != mission_->id)
                mission_ =
                    std::make_shared<const Mission>(loadMission(recording.mission, scenariosDir()));
            Timeline::Options options;
            options.mission = mission_;
            options.telemetryBase = recordedTelemetryBase(recording); // the map it was flown with
            options.endTick = recording.endTick; // where its rail steps were cut
            timeline_ = std::make_unique<Timeline>(scenario_, programs.front(), options);
            samplesTaken_ = commandsTaken_ = eventsTaken_ = consoleTaken_ = 0;
            clamped_.clear();
            droppedNoted_ = false;
            branchesSeen_ = 0;
            view_.reset();
            const bool same = flyRecording(*timeline_, recording, programs);
            *report = same ? QObject::tr("the recording reproduces bit for bit (%1 s)")
                                 .arg(timeline_->present().time_s(), 0, 'f', 3)
                           : QObject::tr("the recording does NOT reproduce exactly in this build "
                                         "(recorded by %1); check it with ofs-cli run --replay")
                                 .arg(QString::fromStdString(recording.build));
            timeline_->jumpToTick(0);
        } catch (const std::exception& e) {
            *report = QString::fromStdString(e.what());
            return false;
        }
        return true;
    }

    void takeView(FlightViewState& view, bool settled) override {
        if (timeline_ && !scenario_.computerOnly) view_.fill(timeline_->present(), view, settled);
    }
    void setGhostSpan(double seconds) override { view_.setGhostSpan(seconds); }
    bool viewPending() const override { return view_.pending(); }

    std::shared_ptr<const Mission> mission() const override { return mission_; }
    MissionProgress missionProgress() const override {
        return timeline_ && mission_ ? timeline_->present().missionProgress() : MissionProgress{};
    }

private:
    // Runs one tick (or its rest, or one instruction) and, when a tick completed, keeps what it
    // did (its events and the command carried out) for the flight watchpoints.
    template <typename Advance>
    TickStatus noteTick(Advance advance) {
        const Simulation& before = timeline_->present();
        const std::uint64_t tick = before.tickCount();
        const std::size_t events = before.history().events().size();
        const std::size_t commands = before.bus().loggedTotal();
        const TickStatus status = advance();
        // The present may be a new object after the call (a rewound flight catching up).
        const Simulation& after = timeline_->present();
        if (after.tickCount() != tick) {
            const auto& newEvents = after.history().events();
            // The log keeps only its first entries; the tick's command is the last delivered.
            const CommandLogEntry* delivered = after.bus().lastDelivered();
            const bool carriedOut = after.bus().loggedTotal() > commands && delivered != nullptr;
            facts_ = tickFacts(std::span(newEvents).subspan(std::min(events, newEvents.size())),
                               carriedOut ? std::span(delivered, 1)
                                          : std::span<const CommandLogEntry>());
        }
        return status;
    }

    Scenario scenario_;
    QString preset_;
    std::shared_ptr<const Mission> mission_;
    // A loaded recording's scenario, to record it again as it came.
    QString recordedSource_;
    std::string recordedFileText_;
    std::unique_ptr<Timeline> timeline_;
    std::uint64_t branchesSeen_ = 0;
    ViewFeed view_;
    std::unique_ptr<vm::Machine> scratch_; // presentTelemetry()'s block is written here
    std::size_t samplesTaken_ = 0;
    std::size_t commandsTaken_ = 0;
    std::vector<ClampedCommand> clamped_; // the clamped commands takeOutput() passed, not yet taken
    bool droppedNoted_ = false;
    bool insertionNoted_ = false; // set from the first sample taken on
    std::size_t eventsTaken_ = 0;
    std::size_t consoleTaken_ = 0;
    TickFacts facts_;
};

} // namespace

std::vector<FlightSample> recordedFlightSamples(const QString& path, QString* error) {
    std::vector<FlightSample> samples;
    try {
        const Recording recording = readRecording(path.toStdString());
        const Scenario scenario = recordedScenario(recording.scenario, scenariosDir());
        const auto programs = assemblePrograms(recording);
        Timeline::Options options;
        options.telemetryBase = recordedTelemetryBase(recording);
        options.endTick = recording.endTick;
        Timeline timeline(scenario, programs.front(), options);
        flyRecording(timeline, recording, programs);
        for (const Readout& r : timeline.known().history().samples())
            samples.push_back(toFlightSample(r));
    } catch (const std::exception& e) {
        *error = QString::fromStdString(e.what());
        samples.clear();
    }
    return samples;
}

std::unique_ptr<SimBackend> makeComputerOnlyBackend(std::uint64_t clock_Hz) {
    return std::make_unique<FlightBackend>(computerOnlyScenario(clock_Hz), QString());
}

std::unique_ptr<SimBackend> makeFlightBackend(const QString& scenario) {
    Scenario s;
    try {
        s = loadScenario(scenario.toStdString(), scenariosDir());
    } catch (const std::exception&) {
        // A missing preset directory must not keep the IDE from flying: the defaults are
        // the "earth" preset's values.
        s = Scenario{};
    }
    return std::make_unique<FlightBackend>(std::move(s), scenario);
}

std::unique_ptr<SimBackend> makeScenarioBackend(Scenario scenario, const QString& source) {
    return std::make_unique<FlightBackend>(std::move(scenario), source);
}

std::unique_ptr<SimBackend> makeMissionBackend(std::shared_ptr<const Mission> mission) {
    Scenario scenario = mission->scenario; // the mission's t_max_s is its tMax_s
    const QString source = QString::fromStdString(mission->scenarioSource);
    return std::make_unique<FlightBackend>(std::move(scenario), source, std::move(mission));
}

} // namespace ofs::ide
