// SPDX-License-Identifier: GPL-3.0-or-later
// What the simulation thread publishes to the UI at display rate, and what the UI may read.
// A snapshot is a value: the UI never touches the simulation itself (docs/design.md,
// "Threading in the IDE").
#pragma once

#include "engine/conditions/mission.h"
#include "engine/physics/scenario.h"
#include "ide/view3d/view_state.h"
#include "vm/machine.h"

#include <QByteArray>
#include <QMetaType>
#include <QString>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace ofs::ide {

// One history sample, in the units the plots and the telemetry show (the telemetry block's).
struct FlightSample {
    double t_s = 0;
    double altitude_km = 0;
    double speed_kmps = 0;
    double mass_t = 0;
    double thrust_mn = 0;
    double qbar_kpa = 0;
    double accel_mps2 = 0;
};

struct LogLine {
    double t_s = 0;
    QString text;
};

// A thrust command delivered with another value than the program asked (clamped to what the
// engine gives), and the address of the `cmd` that asked: the editor marks that line.
struct ClampedCommand {
    double t_s = 0;
    quint32 pc = 0;
    double asked_MN = 0;
    double flown_MN = 0;
};

enum class RunState {
    NoProgram, // nothing loaded yet
    Stopped,   // loaded, at t = 0
    Running,
    Paused,
    Finished, // the flight is over (impact, or a VM-only run whose program stopped)
};

enum class PauseReason {
    None,
    Paused,     // the user asked
    Breakpoint, // the VM is about to execute a breakpoint's instruction
    Watchpoint,
    Step, // a single step ended
    TimeReached,
    Cursor, // run to cursor arrived
    FlightOver,

    // After a tick: a flight watchpoint's condition became true, or its event or command
    // happened. (Watchpoint is a store into a watched range, its value reached if one was given.)
    FlightWatchpoint,
    Travelled, // a jump or a step back landed (time travel)
    Mission,   // the mission was passed or failed by the tick just flown
};

QString runStateName(RunState state);
QString vmStateName(vm::MachineState state);
// The status bar's warp: "warp ×1000", and "warp ×1000 (×675 achieved)" while the host cannot
// keep up with the chosen warp (the achieved one more than 5 % below it).
QString warpText(const struct SimSnapshot& snapshot);

struct SimSnapshot {
    std::uint64_t serial = 0; // increases with every snapshot
    RunState runState = RunState::NoProgram;
    PauseReason pauseReason = PauseReason::None;
    std::uint32_t watchAddress = 0; // PauseReason::Watchpoint: the first byte the program wrote
    bool hasRocket = false;         // false: the VM alone, telemetry reads zero
    AtmosphereModel atmosphere = AtmosphereModel::None; // the scenario's air
    QString backendName;
    // (Flight)Watchpoint: the id of the one that fired (-1 if it had none) and, for a flight
    // watchpoint, what happened ("altitude < 50 became true").
    int watchId = -1;
    QString stopDetail;

    vm::Registers registers;
    vm::MachineState vmState = vm::MachineState::Ready;
    vm::Fault fault;
    std::uint64_t instructions = 0;
    QByteArray memory; // all kMemorySize bytes
    // The first byte of the flight's telemetry block, the stack's top: kTelemetryBase, or
    // kLegacyTelemetryBase in a recording made before the block grew.
    std::uint32_t telemetryBase = vm::kTelemetryBase;
    // The telemetry block at t_s (SimBackend::presentTelemetry): between ticks the next slice
    // reads it; the memory's block above is then a tick older. Empty inside a slice.
    QByteArray presentTelemetry;

    double t_s = 0;
    std::uint64_t ticks = 0;
    double warp = 1;
    // While running paced: the warp the host kept up over the last half second or so (below
    // `warp` when it cannot simulate that fast); 0 until measured, and when not running.
    double achievedWarp = 0;
    // The program sleeps (`sleep`) until the flight time wake_s; onRails: the flight coasts in
    // long steps meanwhile (Simulation::onRails), so the warp may go past ×1000.
    bool sleeping = false;
    double wake_s = 0;
    bool onRails = false;
    double deltaVLeft_kmps = std::nan("");
    double maxThrust_MN = 0.5;
    double thrustLimit_MN = 0; // SimBackend::thrustLimit_MN

    // Time travel: whether the backend has it, and the furthest moment known (after a jump
    // back the history below runs ahead of t_s, which marks the present in it).
    bool canTravel = false;
    double knownEnd_s = 0;
    // The known future was discarded (a new branch): the history below starts from the launch.
    bool historyRestarts = false;

    // The mission the flight evaluates (null: none) and how far it had come at t_s.
    std::shared_ptr<const Mission> mission;
    MissionProgress missionProgress;

    // Produced since the previous snapshot.
    std::vector<FlightSample> newSamples;
    std::vector<LogLine> newCommands;
    std::vector<LogLine> newEvents;
    std::vector<ClampedCommand> newClamped; // of the commands in newCommands
    // The console: the known flight's lines printed since the previous snapshot (after a jump
    // back they run ahead of the present), how many lines the present has printed, and the
    // line it is printing (not ended by a newline yet).
    std::vector<LogLine> newConsole;
    std::uint64_t consoleLines = 0;
    QString consolePending;

    FlightViewState view; // what the 3D view draws
};

// A double of the telemetry block as the program reads it (little-endian in memory).
double readMemoryDouble(const QByteArray& memory, std::uint32_t address);

} // namespace ofs::ide

Q_DECLARE_METATYPE(ofs::ide::SimSnapshot)
Q_DECLARE_METATYPE(ofs::ide::FlightViewState)
