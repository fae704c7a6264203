// The simulation loop (SPEC §5): the flight computer, the bus and the rocket advance together
// in 4 ms ticks. A Simulation is a value: copy it and the copy flies on, program included, bit
// for bit as the original would (the ghost run of prediction.h does exactly that).
#pragma once

#include "engine/bus.h"
#include "engine/events.h"
#include "engine/physics_model.h"
#include "engine/orbit.h"
#include "engine/physics_world.h"
#include "engine/readout.h"
#include "engine/history.h"
#include "engine/rocket.h"
#include "engine/scenario.h"
#include "engine/units.h"
#include "vm/assembler.h"
#include "vm/machine.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace ofs {

struct Impact {
    double time_s = 0.0;
    double speed_mps = 0.0;
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
};

enum class TickStatus {
    Done,     // the tick ran to its end
    MidTick,  // the VM stopped inside its slice (breakpoint, watchpoint, single step); the next
              // tick() or stepInstruction() resumes it
    Finished, // the flight is over (impact): nothing more happens
};

// A command the host (manual flight) put on the bus, and the tick before which it was offered:
// with the program and the scenario, these are what a flight is a function of (SPEC §1).
struct HostInput {
    std::uint64_t tick = 0; // tickCount() when offered: it joins the queue before that tick's slice
    std::uint32_t code = 0;
    double value = 0.0;
};

// Where a flight is in time, exactly (time travel, engine/timeline.h): a tick boundary, or
// inside a tick's VM slice after some of its instructions. Ordered as time runs.
struct TimePoint {
    std::uint64_t tick = 0;         // ticks completed
    bool inSlice = false;           // inside tick `tick`'s VM slice (its telemetry is written)
    std::uint64_t instructions = 0; // the VM's instruction count
    auto operator<=>(const TimePoint&) const = default;
};

// How far a flight's history reached at some moment: a re-run from there writes the same
// entries again.
struct HistoryMark {
    std::size_t samples = 0;
    std::size_t events = 0;
    std::size_t commandLog = 0;
    std::size_t hostInputs = 0;
};

struct FlightState;

namespace detail {

// Everything a flight is, except its recorded history (see Simulation::fork).
struct FlightCore {
    Scenario scenario_;
    PhysicsModel model_;
    std::shared_ptr<const vm::Program> program_;
    vm::Machine machine_;
    Bus bus_;
    RocketState rocket_;
    PhysicsWorld physics_;

    std::uint64_t tick_ = 0;
    std::uint64_t clockRemainder_ = 0; // clock/250 remainders carried: the long-run rate is exact
    std::uint64_t sliceLeft_ = 0;      // instructions left in this tick's VM slice
    bool sliceOpen_ = false;           // steps 1 and 2 began, the VM stopped mid-slice
    Surroundings surroundings_;        // at the start of this tick, for steps 1 and 4
    glm::dvec3 gravityHere_{0.0};      // at the current position, for the velocity hand-over
    glm::dvec3 padUp_{0.0, 1.0, 0.0};
    double lastRadialSpeed_ = 0.0;
    double lastAltitude_m_ = 0.0;
    double maxAltitude_m_ = 0.0;
    vm::MachineState lastVmState_ = vm::MachineState::Ready;
    vm::RunResult lastStop_;                  // why the VM last stopped running in a tick
    std::optional<std::uint32_t> resumeFrom_; // a stop the host saw here: the VM runs on over it
    std::vector<HostInput> hostInputs_;
    bool finished_ = false;
    std::optional<Impact> impact_;

    // What steps 2 to 4 saw, for step 5 to record.
    struct TickNotes {
        bool ignition = false;
        bool cutOff = false;
        bool liftOff = false;
        bool ranDry = false;
    } notes_;

    FlightCore(const Scenario& scenario, std::shared_ptr<const vm::Program> program);
};

} // namespace detail

// The whole state of a flight at one moment except its history (which it marks) and the VM's
// code caches: what a keyframe keeps. Restoring it into a Simulation of the same scenario puts
// the flight back there, and it flies on bit for bit.
struct FlightState {
    std::shared_ptr<const vm::Program> program;
    vm::MachineSnapshot machine; // memory: all kMemorySize bytes
    std::vector<Command> queued; // the bus queue, oldest first
    RocketState rocket;
    std::uint64_t tick = 0;
    std::uint64_t clockRemainder = 0;
    std::uint64_t sliceLeft = 0;
    bool sliceOpen = false;
    Surroundings surroundings;
    glm::dvec3 gravityHere{0.0};
    glm::dvec3 padUp{0.0, 1.0, 0.0};
    double lastRadialSpeed = 0.0;
    double lastAltitude_m = 0.0;
    double maxAltitude_m = 0.0;
    vm::MachineState lastVmState = vm::MachineState::Ready;
    vm::RunResult lastStop;
    std::optional<std::uint32_t> resumeFrom;
    bool finished = false;
    std::optional<Impact> impact;
    HistoryMark history;
};

class Simulation : private detail::FlightCore {
public:
    // The program's source map lets fault events name the source line.
    Simulation(const Scenario& scenario, std::shared_ptr<const vm::Program> program);
    // A bare image (no source map).
    Simulation(const Scenario& scenario, std::span<const std::uint8_t> image);

    // One tick (SPEC §5), or the rest of one the VM paused in.
    TickStatus tick();
    // The debugger's single step: one instruction of the VM's slice; when the slice is spent
    // (or the VM is not running) the tick's remaining steps follow.
    TickStatus stepInstruction();
    // Time warp: up to `ticks` ticks, fewer if the flight ends or the VM pauses. Returns how
    // many completed. Any split of the same ticks gives the same flight, bit for bit.
    std::uint64_t run(std::uint64_t ticks);

    // The host's side of the bus (manual flight): queues a command behind those already
    // queued, delivered one per tick and logged exactly like the program's (SPEC §3.2). False
    // when the queue is full, when the VM is stopped inside a tick (an input is placed by its
    // tick alone, so it must land between ticks for a replay to put it back in the same place)
    // or when the flight is over.
    bool offerCommand(std::uint32_t code, double value);
    // Every accepted host command, with its tick: offering the same ones at the same ticks
    // flies the same flight, bit for bit.
    [[nodiscard]] const std::vector<HostInput>& hostInputs() const { return hostInputs_; }

    // Why the VM last stopped running inside a tick: after a MidTick, Breakpoint or Watchpoint
    // (with its address) or Budget (a single step); otherwise how the slice ended (Budget,
    // CommandBusFull, Halted, Fault).
    [[nodiscard]] const vm::RunResult& lastStop() const { return lastStop_; }

    // A copy without the recorded history (the host inputs stay, being part of what the flight
    // is): for ghost runs and look-ahead.
    [[nodiscard]] Simulation fork() const;

    [[nodiscard]] std::uint64_t tickCount() const { return tick_; }
    [[nodiscard]] double time_s() const { return ticksToSeconds(tick_); }
    [[nodiscard]] bool finished() const { return finished_; }
    [[nodiscard]] bool midTick() const { return sliceOpen_; }
    [[nodiscard]] const std::optional<Impact>& impact() const { return impact_; }

    // The instruments now: what the next tick writes to the bus.
    [[nodiscard]] Readout readout() const;
    // The osculating orbit now, with the true anomaly and the times to the apsides.
    [[nodiscard]] OrbitalElements elements() const;
    [[nodiscard]] const RocketState& rocket() const { return rocket_; }
    [[nodiscard]] double mass_kg() const { return totalMass(scenario_.rocket, rocket_); }
    [[nodiscard]] double maxAltitude_m() const { return maxAltitude_m_; }
    [[nodiscard]] const Scenario& scenario() const { return scenario_; }
    [[nodiscard]] const PhysicsModel& model() const { return model_; }
    [[nodiscard]] const vm::Machine& machine() const { return machine_; }
    // For the debugger's breakpoints and watchpoints.
    vm::Machine& machine() {
        rebind();
        return machine_;
    }
    [[nodiscard]] const vm::Program* program() const { return program_.get(); }
    [[nodiscard]] const Bus& bus() const { return bus_; }
    [[nodiscard]] const History& history() const { return history_; }

    // Time travel (engine/timeline.h builds on these).
    [[nodiscard]] TimePoint position() const;
    [[nodiscard]] HistoryMark historyMark() const;
    [[nodiscard]] FlightState state() const;
    // Puts the flight at `state` (which must come from a flight of the same scenario). The
    // history is cut to the state's marks, or extended to them from `history`: the same flight
    // flown at least that far (nullptr: only cut). Breakpoints and watchpoints stay.
    void restore(const FlightState& state, const Simulation* history);
    // Empties the history (samples and events, command log, host inputs): a scratch flight of time
    // travel then holds only what it records after the moment it was restored to.
    void forgetHistory();
    // Inside the current tick's VM slice (opening it, with its telemetry, if needed), runs
    // until the VM has executed `instructionCount` instructions in all; the tick stays open
    // even when that spends the slice. Breakpoints are not honoured: a seek, not a run.
    void advanceInSlice(std::uint64_t instructionCount);
    // Re-fly from here: at a tick boundary, the VM restarts with `program` (PC 0, fresh
    // registers and memory, the telemetry block written); the rocket, the time, the bus queue
    // and log, the host inputs and the history stay. False mid-tick or after the flight.
    bool reprogram(std::shared_ptr<const vm::Program> program);
    // A 64-bit digest of the state: VM (registers, flags, state, fault, count, all memory),
    // bus queue, rocket, tick, the slice and every scalar the next tick reads, and the history
    // marks. The host's stop bookkeeping (lastStop, where the host last saw the VM stopped) and
    // breakpoints are not flight state and are left out. Equal digests: the same flight.
    [[nodiscard]] std::uint64_t digest() const;

private:
    Simulation(const Simulation& other, const History& history);
    // Copies share nothing, so the VM must post its commands to its own copy of the bus.
    void rebind() { machine_.setCommandSink(&bus_); }
    void start();
    TickStatus advance(std::uint64_t maxInstructions);

    // The five steps of a tick.
    void writeTelemetry();                          // (1)
    bool runVmSlice(std::uint64_t maxInstructions); // (2) false: stopped mid-slice
    void openSlice();
    void deliverCommand(); // (3)
    void advancePhysics(); // (4)
    void recordEvents();   // (5)

    [[nodiscard]] bool breakpointAhead() const;

    void addEvent(EventKind kind, double time_s, std::string text);
    [[nodiscard]] Readout makeReadout(const Surroundings& air) const;

    History history_;
};

} // namespace ofs
