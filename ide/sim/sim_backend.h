// SPDX-License-Identifier: GPL-3.0-or-later
// The seam between the IDE's simulation thread and what it simulates: engine/'s Simulation,
// flown through a Timeline, in a scenario with a rocket or in the computer-only one (no rocket;
// the telemetry block reads zero but for the clock). It advances in 4 ms ticks and can stop
// inside a tick's VM slice.
#pragma once

#include "engine/conditions/watchpoints.h"
#include "engine/flight/simulation.h"
#include "ide/sim/sim_snapshot.h"

#include "vm/machine.h"
#include "vm/program.h"
#include <QObject>

#include <functional>
#include <memory>
#include <vector>

namespace ofs::ide {

class SimBackend {
public:
    virtual ~SimBackend() = default;

    virtual QString name() const = 0;
    virtual bool hasRocket() const = 0;
    // The scenario's air (engine/flight/readout_meaning.h: Mach and q-bar mean nothing without).
    virtual AtmosphereModel atmosphere() const { return AtmosphereModel::None; }

    // Resets everything and loads the program's image; the VM starts at PC 0, t = 0, and the
    // telemetry block already reads the start.
    virtual void load(std::shared_ptr<const vm::Program> program) = 0;
    // One tick, or the rest of the tick the VM stopped in. A breakpoint stops the VM before its
    // instruction, also when it is a slice's first, except where the VM was last seen stopped.
    virtual TickStatus tick() = 0;
    // One VM instruction; the rest of the tick follows when the slice is spent.
    virtual TickStatus stepInstruction() = 0;

    // The host's side of the command bus (manual flight): queued behind the commands already
    // there, delivered one per tick and logged like the program's. False when the queue is full,
    // when the VM is stopped inside a tick (inputs land between ticks) or when it is over: offer
    // it again before a later tick.
    virtual bool offerCommand(std::uint32_t code, double value) = 0;
    // Why the VM last stopped inside a tick: after MidTick, a breakpoint, a watchpoint (with the
    // address written) or a single step's budget.
    virtual vm::RunResult lastStop() const = 0;
    // What the latest completed tick did (events recorded, the command carried out), for
    // flight watchpoints.
    virtual TickFacts lastTickFacts() const = 0;

    virtual vm::Machine& machine() = 0;
    virtual double time_s() const = 0;
    virtual std::uint64_t tickCount() const = 0;
    virtual bool midTick() const = 0;
    // Whether the next tick() is a rail step (Simulation::onRails): a coast in long steps.
    virtual bool onRails() const { return false; }
    virtual double deltaVLeft_kmps() const { return std::nan(""); }
    // The telemetry block (vm::kTelemetryBase to the end) as it reads at this moment. The
    // memory's own block is written at each tick's start, so between ticks it is a tick old;
    // empty inside a tick's slice, where the memory's block is this moment's.
    virtual QByteArray presentTelemetry() { return {}; }
    virtual double maxThrust_MN() const { return 0.5; }
    // The scenario's rocket's greatest thrust over all its stages, MN, for the editor's check
    // before a flight; 0 without a rocket (nothing is checked).
    virtual double thrustLimit_MN() const { return 0.0; }

    // What was produced since the previous call. With time travel it is the known flight's
    // history, which runs ahead of the present after a jump back.
    virtual void takeOutput(std::vector<FlightSample>& samples, std::vector<LogLine>& commands,
                            std::vector<LogLine>& events) = 0;
    // Of the commands the last takeOutput() gave, the program's that were clamped.
    virtual void takeClamped(std::vector<ClampedCommand>& clamped) { (void)clamped; }

    // The console's lines printed since the previous call, of the known flight like
    // takeOutput()'s; and at the present moment, how many lines were printed and the line being
    // printed.
    virtual void takeConsole(std::vector<LogLine>& lines) { (void)lines; }
    virtual std::uint64_t consoleLines() const { return 0; }
    virtual QString consolePending() const { return {}; }

    // Time travel (engine/flight/timeline.h). Each returns false when it
    // cannot go anywhere and leaves the state as it was.
    virtual bool canTravel() const { return false; }
    // The furthest moment known (the end of the timeline slider).
    virtual double knownEnd_s() const { return time_s(); }
    virtual bool jumpToTime(double /*t_s*/) { return false; }
    virtual bool stepBackInstruction() { return false; }
    virtual bool stepBackTick() { return false; }
    // To the last moment before now when the VM was about to execute the instruction at one of
    // `addresses` and `accept` (a condition) holds; with none, to the program's first moment.
    virtual bool reverseContinue(const std::vector<std::uint32_t>& /*addresses*/,
                                 const std::function<bool(const vm::Machine&)>& /*accept*/) {
        return false;
    }
    // Re-fly from here: the VM restarts with `program`, the rocket flies on from this moment.
    virtual bool reflyFrom(std::shared_ptr<const vm::Program> /*program*/) { return false; }
    // True once after the known future was discarded (a new branch): the history that
    // takeOutput() gives next starts from the launch again.
    virtual bool takeHistoryRestart() { return false; }

    // Recordings (.ofsflight, engine/io/recording.h) of the known flight. `programFile` names its
    // program. False with `error` set when it cannot.
    virtual bool writeRecording(const QString& /*path*/, const QString& /*programFile*/,
                                QString* error) {
        *error = QObject::tr("only a flight with a rocket can be recorded");
        return false;
    }
    // Flies a recording (in its own scenario) and stands at its start with the whole flight
    // known. `report` says whether it reproduced bit for bit; false with it set on an error.
    virtual bool loadRecording(const QString& /*path*/, QString* report) {
        *report = QObject::tr("only a flight with a rocket can replay a recording");
        return false;
    }
    // The rocket, the path recorded since the previous call and the latest predictions, for
    // the 3D view; `settled`: the flight stands still (paused, stopped), so the predictions
    // must be those of this very state. Without a rocket `view` stays the pad.
    virtual void takeView(FlightViewState& view, bool settled) {
        (void)view;
        (void)settled;
    }
    // True while a prediction for the state last taken is still being computed (the ghost
    // run flies on its own thread): takeView again a little later to get it.
    virtual bool viewPending() const { return false; }
    // The ghost run's look-ahead in simulated seconds; 0 turns it off.
    virtual void setGhostSpan(double seconds) { (void)seconds; }

    // The mission the flight evaluates after every tick (none: null), and how far it has come
    // at the present moment: flight state, so time travel rewinds it.
    virtual std::shared_ptr<const Mission> mission() const { return nullptr; }
    virtual MissionProgress missionProgress() const { return {}; }
};

// A recording's flight flown again, in its own scenario, as history samples (to compare its
// plots with this flight's); empty with `error` set when it cannot be. It takes as long as
// flying the whole flight unpaced: call it off the UI thread.
std::vector<FlightSample> recordedFlightSamples(const QString& path, QString* error);

// The flight computer alone (engine/'s computer-only scenario), at `clock_Hz` instructions per
// simulated second.
std::unique_ptr<SimBackend> makeComputerOnlyBackend(std::uint64_t clock_Hz = 100000);

// The whole flight in the named scenario preset ("earth" by default).
std::unique_ptr<SimBackend> makeFlightBackend(const QString& scenario = QStringLiteral("earth"));

// The flight in `scenario` as given (a mission's world once the student leaves the mission);
// `source` is the name the window shows for it.
std::unique_ptr<SimBackend> makeScenarioBackend(Scenario scenario, const QString& source);

// A mission's flight: its scenario (the computer alone for a vm-only one) and time limit, the
// mission evaluated after every tick (ide/missions/).
std::unique_ptr<SimBackend> makeMissionBackend(std::shared_ptr<const Mission> mission);

} // namespace ofs::ide
