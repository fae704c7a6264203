// The simulation thread's object: it owns the backend (VM, bus and rocket), runs ticks in
// lockstep at the chosen warp, and publishes a SimSnapshot at display rate. Every public slot
// is meant to be called through a queued connection from the UI thread (see SimController).
#pragma once

#include "ide/breakpoint_condition.h"
#include "ide/manual_flight.h"
#include "ide/sim_backend.h"
#include "ide/sim_snapshot.h"

#include <QElapsedTimer>
#include <QHash>
#include <QObject>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>
#include <optional>

namespace ofs::ide {

class SimWorker : public QObject {
    Q_OBJECT
public:
    using BackendFactory = std::function<std::unique_ptr<SimBackend>()>;
    static constexpr int kFrameMs = 16;       // ~60 snapshots a second while running
    static constexpr int kFrameBudgetMs = 12; // wall time a frame may spend simulating
    static constexpr double kTick_s = 0.004;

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
    // Manual flight: onto the backend's command bus at the next tick boundary (one delivered a
    // tick, logged like the program's); kept here, in order, while the bus is full.
    void manualCommand(std::uint32_t code, double value);
    // Runs unpaced (as fast as the host allows) until simulated time `t_s`, then pauses.
    void runUntil(double t_s);
    // Runs until the VM reaches `address` (or anything else stops it): Run to Cursor.
    void runTo(std::uint32_t address);
    void publishNow() { publish(StopReason::None); }
    // The ghost run's look-ahead (simulated seconds, 0 = off), kept for later backends too.
    void setGhostSpan(double seconds);
    // Another scenario (or the VM alone): the loaded program starts over in it.
    void setBackendFactory(BackendFactory factory);

signals:
    void snapshotReady(const ofs::ide::SimSnapshot& snapshot);
    // A later look at the view alone (a ghost run finished while the flight stood still).
    void viewReady(const ofs::ide::FlightViewState& view);

private:
    void frame();
    // One tick, or the rest of one; false when the run must stop (the reason is in stop_).
    bool advanceOneTick();
    void stopRunning(RunState state, StopReason reason);
    void publish(StopReason reason);
    void offerManualCommands();
    void clearCursorTarget();
    // Why a tick stopped inside its slice, from the backend's last VM stop.
    StopReason midTickReason() const;
    // At a breakpoint: does it stop here (its condition holds, or it has none)?
    bool breakpointStops(std::uint32_t pc) const;

    BackendFactory factory_;
    std::unique_ptr<SimBackend> backend_;
    std::shared_ptr<const vm::Program> program_;
    QList<quint32> breakpoints_;
    QTimer frameTimer_;
    QTimer viewPoll_; // while stopped, until the backend's predictions are in
    QElapsedTimer frameClock_;
    RunState state_ = RunState::NoProgram;
    StopReason stop_ = StopReason::None;
    double warp_ = 1.0;
    double ticksOwed_ = 0.0;
    std::optional<double> until_s_;
    std::optional<std::uint32_t> cursorTarget_; // a one-shot breakpoint for runTo()
    QHash<quint32, BreakpointCondition> conditions_;
    QList<vm::WatchRange> watchpoints_;
    std::deque<ManualCommand> manualQueue_;
    std::uint64_t serial_ = 0;
    double ghostSpan_s_ = 0.0;
};

} // namespace ofs::ide
