// SPDX-License-Identifier: GPL-3.0-or-later
// ODDMA, the bus between the flight computer and the rocket (docs/design.md, "The ODDMA bus").
//
// Down the bus: each tick, the telemetry block is written into the VM's memory before its
// slice. Up the bus: `cmd` offers a command to a queue of 64; a full queue refuses it and the
// VM stalls on the cmd until there is room (back-pressure, nothing lost). The simulation
// delivers at most one command per tick, and every delivered command is logged in the original
// design's wording, with what was clamped or rejected. The log keeps the first
// kMaxLoggedCommands entries and counts the rest, so that a program commanding every tick for
// hours cannot fill the memory; the count of all is flight state (the history marks), the
// entries kept are not.
#pragma once

#include "engine/flight/readout.h"
#include "engine/physics/attitude_dynamics.h"
#include "engine/physics/rocket.h"
#include "vm/machine.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ofs {

// The telemetry block as values, outside any machine: what a mission's conditions read, so that
// a program writing over its own telemetry cannot fool them.
struct TelemetryBlock {
    static constexpr std::size_t kSlots = (vm::kTelemetryEnd - vm::kTelemetryBase) / 8;
    std::array<double, kSlots> values{};
    // `address` must lie in the block (a telemetry name's address).
    [[nodiscard]] double read(std::uint32_t address) const {
        return values[(address - vm::kTelemetryBase) / 8];
    }
    void write(std::uint32_t address, double value) {
        values[(address - vm::kTelemetryBase) / 8] = value;
    }
};

// The address of no instruction: a command the host put on the bus (manual flight).
inline constexpr std::uint32_t kNoCommandPc = 0xFFFFFFFFu;

struct Command {
    std::uint32_t code = 0;
    double value = 0.0;
};

struct CommandLogEntry {
    double time_s = 0.0;
    std::uint32_t code = 0;
    double value = 0.0;
    std::string text; // "121.167s: change of the thrust magnitude: 0.001000 MN"
    // The address of the `cmd` that offered it, for the IDE to point at its line.
    std::uint32_t pc = kNoCommandPc;
    // A CMD_THRUST carried out with another value than asked: the thrust flown, MN.
    std::optional<double> clampedTo_MN;
};

class Bus final : public vm::CommandSink {
public:
    static constexpr std::size_t kQueueCapacity = 64;
    // About 7 hours of a command every tick, some 10 MB of log.
    static constexpr std::size_t kMaxLoggedCommands = 100000;

    // The VM's side: false when the queue is full. offerFrom() also keeps the cmd's address;
    // offer() is a host's command (kNoCommandPc).
    bool offer(std::uint32_t code, double value) override;
    bool offerFrom(std::uint32_t pc, std::uint32_t code, double value) override;

    // The oldest queued command, if any (the simulation takes one per tick). The next
    // deliver*() or log*() call logs the address of its cmd with it.
    std::optional<Command> take();
    [[nodiscard]] std::size_t queued() const { return count_; }

    // Carry out `command` on the rocket and log it. `maxThrust_N` bounds CMD_THRUST;
    // `canBurn` is false once the tank is dry (a thrust command is then rejected).
    void deliver(const Command& command, double time_s, RocketState& rocket, double maxThrust_N,
                 bool canBurn);
    // Attitude that obeys torques: CMD_ROT_X / CMD_ROT_Z steer the engine to V degrees about
    // body X / Z (clamped to ±gimbalRange_deg), CMD_ROT_Y is rejected (one engine cannot roll
    // the rocket), CMD_GYRO_X/Y/Z set the reaction control's torque about that body axis to V
    // N·m (clamped to ±rcsTorque_Nm). Any other command goes to deliver(). Logged like it.
    void deliverDynamic(const Command& command, double time_s, RocketState& rocket,
                        AttitudeState& attitude, double maxThrust_N, bool canBurn,
                        double gimbalRange_deg, double rcsTorque_Nm);
    // A command the simulation carried out itself (CMD_STAGE), logged with `text` after its
    // time: "12.000s: stage separation: …".
    void logCarriedOut(const Command& command, double time_s, const std::string& text);
    // With no rocket (a computer-only flight) a command acts on nothing: it is only logged,
    // by its predefined name ("0.004s: CMD_THRUST: 0.300000 (no rocket: the VM runs alone)").
    void logWithoutRocket(const Command& command, double time_s);
    // The entries kept: the first kMaxLoggedCommands delivered.
    [[nodiscard]] const std::vector<CommandLogEntry>& log() const { return log_; }
    // Every command delivered, kept or not, and how many of them the log dropped.
    [[nodiscard]] std::size_t loggedTotal() const { return total_; }
    [[nodiscard]] std::size_t logDropped() const { return total_ - log_.size(); }
    // The command delivered last, kept in the log or not (nullptr before the first, or when a
    // restore could not know it): what a tick did, for flight watchpoints.
    [[nodiscard]] const CommandLogEntry* lastDelivered() const { return last_ ? &*last_ : nullptr; }

    // Time travel: the queued commands, oldest first, and putting such a queue back.
    [[nodiscard]] std::vector<Command> queuedCommands() const;
    void restoreQueue(const std::vector<Command>& commands);
    // The log as it was after `length` deliveries: its entries cut to that, or extended to it
    // (up to kMaxLoggedCommands) from `source`, the same flight's bus flown at least that far
    // (entries a re-run would write again identically); the total becomes `length`.
    void restoreLog(const Bus* source, std::size_t length);

    // Writes the original block and its extensions (docs/design.md, "Telemetry map") in their
    // units.
    static void writeTelemetry(vm::Machine& machine, const Readout& readout);
    // The same values as a block of their own.
    static TelemetryBlock telemetryBlock(const Readout& readout);
    // A computer-only flight's block: zero but for TM_TIMESTAMP, the clock at `tick`.
    static void writeClockOnly(vm::Machine& machine, std::uint64_t tick);

private:
    std::array<Command, kQueueCapacity> queue_{};
    // Beside the queue, each command's cmd address: not flight state (the digest and the
    // keyframes hold the commands only; a queue put back by time travel comes from no known
    // instruction), so recordings and digests are what they were.
    std::array<std::uint32_t, kQueueCapacity> pcs_{};
    std::uint32_t takenPc_ = kNoCommandPc; // of the command take() gave last, until logged
    std::size_t head_ = 0;
    std::size_t count_ = 0;
    std::vector<CommandLogEntry> log_;
    std::size_t total_ = 0;
    std::optional<CommandLogEntry> last_;

    void append(CommandLogEntry entry);
    std::uint32_t takenPc(); // takenPc_, once
};

// "121.167s" — the timestamp of a log line, as the original design wrote it.
std::string formatLogTime(double time_s);

} // namespace ofs
