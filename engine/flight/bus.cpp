// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/bus.h"

#include "engine/physics/units.h"
#include "vm/memory_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace ofs {

namespace {

using vm::CommandCode;
using vm::TelemetryAddress;

// "0.500000" as a program's figures are written; from a billion on "1e+308", never a row of
// digits cut at the buffer's end.
std::string formatValue(double value) {
    char text[64];
    std::snprintf(text, sizeof text, std::abs(value) < 1e9 ? "%f" : "%.6g", value);
    return text;
}

const char* axisName(int axis) {
    return axis == 0 ? "X" : axis == 1 ? "Y" : "Z";
}

glm::dvec3 unitAxis(int axis) {
    glm::dvec3 a(0.0);
    a[axis] = 1.0;
    return a;
}

// The last recording version flown with the legacy map: its builds had no later words.
constexpr int kLastLegacyMapVersion = 2;

// A machine of the legacy map (a recording made before the block grew) has no words below its
// block: there the program's own memory lies, which the bus must not touch. Nor does it have the
// words added since (inside its block they read zero, as they did there).
void put(vm::Machine& machine, TelemetryAddress address, double value, int version) {
    const bool legacy = machine.telemetryBase() == vm::kLegacyTelemetryBase;
    if (static_cast<std::uint32_t>(address) >= machine.telemetryBase() &&
        !(legacy && version > kLastLegacyMapVersion))
        machine.writeTelemetryDouble(static_cast<std::uint32_t>(address), value);
}

void put(TelemetryBlock& block, TelemetryAddress address, double value, int) {
    block.write(static_cast<std::uint32_t>(address), value);
}

} // namespace

std::string formatLogTime(double time_s) {
    char text[48];
    std::snprintf(text, sizeof text, "%.3fs", time_s);
    return text;
}

bool Bus::offer(std::uint32_t code, double value) {
    return offerFrom(kNoCommandPc, code, value);
}

bool Bus::offerFrom(std::uint32_t pc, std::uint32_t code, double value) {
    if (count_ == kQueueCapacity) return false;
    queue_[(head_ + count_) % kQueueCapacity] = Command{code, value};
    pcs_[(head_ + count_) % kQueueCapacity] = pc;
    ++count_;
    return true;
}

std::optional<Command> Bus::take() {
    if (count_ == 0) return std::nullopt;
    const Command command = queue_[head_];
    takenPc_ = pcs_[head_];
    head_ = (head_ + 1) % kQueueCapacity;
    --count_;
    return command;
}

std::vector<Command> Bus::queuedCommands() const {
    std::vector<Command> commands;
    commands.reserve(count_);
    for (std::size_t i = 0; i < count_; ++i)
        commands.push_back(queue_[(head_ + i) % kQueueCapacity]);
    return commands;
}

void Bus::restoreQueue(const std::vector<Command>& commands) {
    head_ = 0;
    count_ = std::min(commands.size(), kQueueCapacity);
    std::copy_n(commands.begin(), count_, queue_.begin());
    pcs_.fill(kNoCommandPc);
}

std::uint32_t Bus::takenPc() {
    return std::exchange(takenPc_, kNoCommandPc);
}

void Bus::restoreLog(const Bus* source, std::size_t length) {
    const std::size_t kept = std::min(length, kMaxLoggedCommands);
    if (log_.size() > kept) log_.resize(kept);
    if (source != nullptr && source != this) {
        const std::size_t end = std::min(kept, source->log_.size());
        for (std::size_t i = log_.size(); i < end; ++i)
            log_.push_back(source->log_[i]);
    }
    // The last delivery is known where it was kept, or where the source stands right there.
    if (length == 0)
        last_.reset();
    else if (length <= log_.size())
        last_ = log_[length - 1];
    else if (source != nullptr && source->total_ == length)
        last_ = source->last_;
    else
        last_.reset();
    total_ = length;
}

void Bus::append(CommandLogEntry entry) {
    ++total_;
    if (log_.size() < kMaxLoggedCommands) log_.push_back(entry);
    last_ = std::move(entry);
}

void Bus::deliver(const Command& command, double time_s, RocketState& rocket, double maxThrust_N,
                  bool canBurn) {
    std::string text = formatLogTime(time_s) + ": ";
    const double v = command.value;
    const auto code = command.code;
    std::optional<double> clamped;
    if (code == static_cast<std::uint32_t>(CommandCode::CMD_THRUST)) {
        text += "change of the thrust magnitude: " + formatValue(v) + " MN";
        if (std::isnan(v)) {
            text += " (rejected: not a number)";
        } else if (v > 0.0 && !canBurn) {
            text += " (rejected: no propellant left)";
            rocket.thrust_N = 0.0;
        } else {
            const double max_MN = maxThrust_N / kNewtonsPerMN;
            double applied_MN = v;
            if (v < 0.0) applied_MN = 0.0;
            if (v > max_MN) applied_MN = max_MN;
            // Unclamped lines keep the original design's wording exactly.
            if (applied_MN != v) {
                text += " (clamped to " + formatValue(applied_MN) +
                        (v < 0.0 ? " MN, no thrust below zero)" : " MN, the rocket's maximum)");
                clamped = applied_MN;
            }
            rocket.thrust_N = applied_MN * kNewtonsPerMN;
        }
    } else if (code >= static_cast<std::uint32_t>(CommandCode::CMD_ROT_X) &&
               code <= static_cast<std::uint32_t>(CommandCode::CMD_GYRO_Z)) {
        const bool gyro = code >= static_cast<std::uint32_t>(CommandCode::CMD_GYRO_X);
        const int axis =
            static_cast<int>(code - static_cast<std::uint32_t>(gyro ? CommandCode::CMD_GYRO_X
                                                                    : CommandCode::CMD_ROT_X));
        text += gyro ? "gyroscope rotation about the " : "rotation of the thrust vector about the ";
        text += axisName(axis);
        text += " axis: " + formatValue(v) + " deg";
        if (!std::isfinite(v)) {
            text += " (rejected: not a finite angle)";
        } else {
            rotateAboutInertialAxis(rocket, unitAxis(axis), v);
            rocket.commandedRotation_deg[axis] += v;
        }
    } else {
        text += "unknown command " + std::to_string(code);
    }
    append(CommandLogEntry{time_s, code, v, std::move(text), takenPc(), clamped});
}

void Bus::deliverDynamic(const Command& command, double time_s, RocketState& rocket,
                         AttitudeState& attitude, double maxThrust_N, bool canBurn,
                         double gimbalRange_deg, double rcsTorque_Nm) {
    const auto code = command.code;
    if (code < static_cast<std::uint32_t>(CommandCode::CMD_ROT_X) ||
        code > static_cast<std::uint32_t>(CommandCode::CMD_GYRO_Z)) {
        deliver(command, time_s, rocket, maxThrust_N, canBurn);
        return;
    }
    const double v = command.value;
    const bool gyro = code >= static_cast<std::uint32_t>(CommandCode::CMD_GYRO_X);
    const int axis = static_cast<int>(
        code - static_cast<std::uint32_t>(gyro ? CommandCode::CMD_GYRO_X : CommandCode::CMD_ROT_X));
    std::string text = formatLogTime(time_s) + ": ";
    text += gyro ? "reaction control torque about the body " : "engine gimbal about the body ";
    text += axisName(axis);
    text += " axis: " + formatValue(v) + (gyro ? " N*m" : " deg");
    const double limit = gyro ? rcsTorque_Nm : gimbalRange_deg;
    if (!std::isfinite(v)) {
        text += gyro ? " (rejected: not a finite torque)" : " (rejected: not a finite angle)";
    } else if (!gyro && axis == 1) {
        text += " (rejected: one engine cannot roll the rocket; CMD_GYRO_Y does)";
    } else {
        const double applied = std::clamp(v, -limit, limit);
        if (applied != v)
            text += " (clamped to " + formatValue(applied) + (gyro ? " N*m)" : " deg)");
        (gyro ? attitude.rcsTorque_Nm : attitude.gimbal_deg)[axis] = applied;
    }
    append(CommandLogEntry{time_s, code, v, std::move(text), takenPc(), {}});
}

void Bus::logCarriedOut(const Command& command, double time_s, const std::string& text) {
    append(CommandLogEntry{
        time_s, command.code, command.value, formatLogTime(time_s) + ": " + text, takenPc(), {}});
}

void Bus::logWithoutRocket(const Command& command, double time_s) {
    std::string name = "unknown command " + std::to_string(command.code);
    for (const vm::PredefinedName& p : vm::predefinedNames())
        if (p.kind == vm::PredefinedName::Kind::Command && p.value == command.code)
            name = std::string(p.name);
    append(CommandLogEntry{time_s,
                           command.code,
                           command.value,
                           formatLogTime(time_s) + ": " + name + ": " + formatValue(command.value) +
                               " (no rocket: the VM runs alone)",
                           takenPc(),
                           {}});
}

void Bus::writeClockOnly(vm::Machine& machine, std::uint64_t tick) {
    // tick * 4 ms exactly: a product of integers in a double, not ticks / 250 * 1000.
    machine.writeTelemetryDouble(static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP),
                                 static_cast<double>(tick) * kMillisecondsPerTick);
}

namespace {

// How a Readout's SI value becomes a telemetry word: the conversion column of
// OFS_TELEMETRY_TABLE (vm/telemetry_table.h).
namespace convert {
double Same(double v) {
    return v;
}
double Km(double metres) {
    return metres / kMetresPerKm;
}
double Tonnes(double kg) {
    return kg / kKgPerTonne;
}
double MN(double newtons) {
    return newtons / kNewtonsPerMN;
}
double KPa(double pascals) {
    return pascals / kPascalsPerKPa;
}
double Degrees(double radians) {
    return toDegrees(radians);
}
double WholeMs(double seconds) {
    return std::round(seconds * 1000.0);
}
double ApoapsisKm(double metres) {
    return std::isfinite(metres) ? Km(metres) : kUnboundApoapsis_km;
}
double Count(std::int64_t n) {
    return static_cast<double>(n);
}
} // namespace convert

// The one encoding of a readout into telemetry units, into the VM's memory or a block: every
// row of the table, its readout converted.
template <typename Target>
void encodeTelemetry(Target& target, const Readout& r) {
#define OFS_TM_ENCODE(name, address, unit, desc, readout, conversion, condition, dock, version)    \
    put(target, TelemetryAddress::name, convert::conversion(readout), version);
    OFS_TELEMETRY_TABLE(OFS_TM_ENCODE)
#undef OFS_TM_ENCODE
}

} // namespace

void Bus::writeTelemetry(vm::Machine& machine, const Readout& r) {
    encodeTelemetry(machine, r);
}

TelemetryBlock Bus::telemetryBlock(const Readout& r) {
    TelemetryBlock block;
    encodeTelemetry(block, r);
    return block;
}

} // namespace ofs
