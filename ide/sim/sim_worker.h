// The simulation thread's object: it owns the backend (VM, bus and rocket), runs ticks in
// lockstep at the chosen warp, and publishes a SimSnapshot at display rate. Every public slot
// is meant to be called through a queued connection from the UI thread (see SimController).
#pragma once

#include "engine/physics/units.h"
#include "ide/debugger/breakpoint_condition.h"
#include "ide/debugger/debug_points.h"
#include "ide/manual_flight.h"
#include "ide/sim/sim_backend.h"
#include "ide/sim/sim_snapshot.h"

#include <QElapsedTimer>
#include <QHash>
#include <QObject>
#include <QSet>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace ofs::ide {

// The worker is also the VM's breakpoint filter: a conditional breakpoint whose condition is
// false lets the VM run on inside its slice, without stopping the tick.
class SimWorker : public QObject, private vm::BreakpointFilter {
    Q_OBJECT
public:
    using BackendFactory = std::function<std::unique_ptr<SimBackend>()>;
    static constexpr int kFrameMs = 16;       // ~60 snapshots a second while running
    static constexpr int kFrameBudgetMs = 12; // wall time a frame may spend simulating
    static constexpr double kTick_s = kTickSeconds;
    static constexpr int kAchievedWindowMs = 500; // the achieved warp is measured over this

    explicit SimWorker(BackendFactory factory, QObject* parent = nullptr);
    ~SimWorker() override;

    void load(std::shared_ptr<const vm::Program> program, const QList<quint32>& breakpoints);
    void run();
    void pause();
    void stepInstruction();
    void stepTick();
    void stop(); // back to t = 0 with the same program
    void setWarp(double warp);
    void setBreakpoints(const QList<quint32>& addresses);
    // A breakpoint at an address with a condition stops only when the condition holds.
    void setBreakpointConditions(const QHash<quint32, BreakpointCondition>& conditions);
    // Stop after a store that touches one of these byte ranges.
    void setWatchpoints(const QList<vm::WatchRange>& ranges);
    // The same, each with an optional value: then only once the value is reached.
    void setMemoryWatchpoints(const QList<MemoryWatchpoint>& watches);
    // Checked after every tick; conditions fire when they turn true.
    void setFlightWatchpoints(const QList<FlightWatchpoint>& watches);
    // Manual flight: onto the backend's command bus at the next tick boundary (one delivered a
    // tick, logged like the program's); kept here, in order, while the bus is full.
    void manualCommand(std::uint32_t code, double value);
    // Runs unpaced (as fast as the host allows) until simulated time `t_s`, then pauses.
    void runUntil(double t_s);
    // Runs until the VM reaches `address` (or anything else stops it): Run to Cursor.
    void runTo(std::uint32_t address);
    // On a `call`: runs the whole subroutine, to the instruction after the call with the stack
    // as it was (a recursive call's returns to the same address run on). Elsewhere: one step.
    void stepOver();
    // Runs to the return of the subroutine the PC is in: the innermost return address on the
    // stack (ide/debugger/call_stack.h), reached with that address popped.
    void stepOut();
    // Runs to the next source line, over calls (Step Line).
    void stepLine();
    // Source-line stepping at any depth. `candidates` are the addresses a line step may stop
    // at (a Flight PL/0 program's own code without its routines' prologues); empty: every
    // instruction with a line. Into: to the next line, entering calls. Out: to the return of
    // the subroutine the PC is in, then on to the caller's next line.
    void stepIntoLine(const QList<quint32>& candidates);
    void stepOutLine(const QList<quint32>& candidates);
    // Time travel: back to the moment the line before began, at this depth or shallower (the
    // current line's start when the PC is inside it); calls in between are gone through.
    void stepBackLine(const QList<quint32>& candidates);

    // Time travel (a backend with canTravel()): each pauses the run and publishes the moment
    // it lands on.
    void jumpToTime(double t_s);
    void stepBackInstruction();
    void stepBackTick();
    // Back to the last breakpoint hit (its condition holding) before now.
    void reverseContinue();
    // Re-fly from here with `program` (the editor's, edited after rewinding).
    void reflyFrom(std::shared_ptr<const vm::Program> program, const QList<quint32>& breakpoints);
    // Recordings: the known flight to `path`; or a recording flown (in a fresh backend, its
    // own scenario) and shown from its start, `program` being its first program. Each says
    // how it went through notice().
    void saveRecording(const QString& path, const QString& programFile);
    void loadRecording(const QString& path, std::shared_ptr<const vm::Program> program,
                       const QList<quint32>& breakpoints);
    // The ghost run's look-ahead (simulated seconds, 0 = off), kept for later backends too.
    void setGhostSpan(double seconds);
    // Another scenario (or the VM alone): the loaded program starts over in it.
    void setBackendFactory(BackendFactory factory);

signals:
    void snapshotReady(const ofs::ide::SimSnapshot& snapshot);
    // For the status bar: what a recording's save or load did.
    void notice(const QString& text);
    // A Save or Open Flight has finished, well or not (the IDE hides its busy indicator).
    void fileWorkFinished();
    // A later look at the view alone (a ghost run finished while the flight stood still).
    void viewReady(const ofs::ide::FlightViewState& view);

private:
    void frame();
    // After a paced frame: the simulated time that wall time bought, over kAchievedWindowMs.
    void measureAchievedWarp();
    // One tick, or the rest of one; false when the run must stop (the reason is in stop_).
    bool advanceOneTick();
    // One tick through the backend, running on over stops that do not stand (a condition
    // that is false, a value not reached); `stop` says why a MidTick stands.
    TickStatus tickThrough(PauseReason& stop);
    void stopRunning(RunState state, PauseReason reason);
    // After a time-travel call that went `ok`: paused there (or finished) and published.
    void landed(bool ok, PauseReason reason = PauseReason::Travelled);
    void publish(PauseReason reason);
    void offerManualCommands();
    void clearCursorTarget();
    // The code addresses among `candidates` (all with a line, when empty) whose line is not
    // that of `address`.
    QSet<quint32> otherLines(const QList<quint32>& candidates, std::uint32_t address) const;
    void runToTarget(std::uint32_t address, std::uint32_t minSp, PauseReason reason);
    void runToTargets(const QSet<quint32>& addresses, std::uint32_t minSp, PauseReason reason);
    // The cursor target is at `machine`'s PC and its stack condition holds.
    bool cursorStops(const vm::Machine& machine) const;
    // Why the VM's stop inside the tick stands, or nullopt when the run goes on over it.
    std::optional<PauseReason> standingStop();
    // At a breakpoint: does it stop here (its condition holds, or it has none)?
    bool breakpointStops(std::uint32_t pc) const;
    // The condition on the breakpoint at `machine`'s PC holds, or it has none.
    bool conditionHolds(const vm::Machine& machine) const;
    // `backend` (loaded) becomes the one simulated, with this worker's breakpoints, watchpoints
    // and ghost-run span.
    void adopt(std::unique_ptr<SimBackend> backend, std::shared_ptr<const vm::Program> program,
               const QList<quint32>& breakpoints);
    bool stopsAt(const vm::Machine& machine) override;    // vm::BreakpointFilter
    PauseReason breakpointReason(std::uint32_t pc) const; // Breakpoint or Cursor
    // After a watched store: does one of the memory watchpoints stop (and which)?
    bool memoryWatchStops(const vm::RunResult& stop);
    // After a completed tick: the flight watchpoint that fired, if any.
    bool flightWatchFired();
    void primeFlightWatches();
    // After a tick: it passed or failed the mission (true once, on the deciding tick).
    bool missionDecided();

    BackendFactory factory_;
    std::unique_ptr<SimBackend> backend_;
    std::shared_ptr<const vm::Program> program_;
    QList<quint32> breakpoints_;
    QTimer frameTimer_;
    QTimer viewPoll_; // while stopped, until the backend's predictions are in
    QElapsedTimer frameClock_;
    RunState state_ = RunState::NoProgram;
    PauseReason stop_ = PauseReason::None;
    double warp_ = 1.0;
    double ticksOwed_ = 0.0;
    QElapsedTimer achievedClock_;
    double achievedFrom_s_ = 0.0; // simulated time when achievedClock_ started
    double achievedWarp_ = 0.0;
    std::optional<double> until_s_;
    QSet<quint32> cursorTargets_;   // one-shot breakpoints for runTo(), steps over/out/line
    std::uint32_t cursorMinSp_ = 0; // … that stops only with sp at least this
    PauseReason cursorReason_ = PauseReason::Cursor;
    QHash<quint32, BreakpointCondition> conditions_;
    std::uint32_t cachedPc_ = vm::kMemorySize;             // stopsAt()'s last lookup …
    const BreakpointCondition* cachedCondition_ = nullptr; // … and what it found
    QList<MemoryWatchpoint> memoryWatches_;
    QList<FlightWatchpoint> flightWatches_;
    FlightWatcher flightWatcher_;
    std::uint64_t watchedTick_ = 0; // the tick flight watchpoints were last checked after
    MissionStatus missionSeen_ = MissionStatus::Flying; // where missionDecided() last looked
    int firedWatch_ = -1;
    QString stopDetail_;
    std::deque<ManualCommand> manualQueue_;
    std::uint64_t serial_ = 0;
    bool restartHistory_ = false; // a recording was loaded: the UI's history starts over
    double ghostSpan_s_ = 0.0;
};

} // namespace ofs::ide
