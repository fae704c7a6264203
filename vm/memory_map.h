// SPDX-License-Identifier: GPL-3.0-or-later
// The flight computer's memory map and the names the assembly language predefines for it:
// telemetry addresses and command codes (docs/design.md, "The ODDMA bus"). The engine's bus writes
// the telemetry block through these constants; the assembler, the IDE and docs/isa.md read the
// tables. The telemetry words themselves are rows of vm/telemetry_table.h.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "vm/telemetry_table.h" // OFS_TELEMETRY_TABLE

namespace ofs::vm {

inline constexpr std::uint32_t kMemorySize = 65536;
// The read-only block the bus writes: 64,512-65,535 (1 KiB, 128 doubles).
inline constexpr std::uint32_t kTelemetryBase = 64512; // first byte of the read-only block
// The block's first byte before it grew (65,232-65,535): what recordings made before use. The
// engine tells a machine which one a flight uses (Machine::setTelemetryBase) before load.
inline constexpr std::uint32_t kLegacyTelemetryBase = 65232;
inline constexpr std::uint32_t kTelemetryEnd = kMemorySize;
// The stack grows down from just below the telemetry block (a machine's own base: see
// Machine::telemetryBase(); this is the default).
inline constexpr std::uint32_t kStackTop = kTelemetryBase;

enum class TelemetryAddress : std::uint32_t {
#define OFS_TM_ENUM(name, address, ...) name = address,
    OFS_TELEMETRY_TABLE(OFS_TM_ENUM)
#undef OFS_TM_ENUM
};

// X(NAME, code, description)
#define OFS_COMMAND_TABLE(X)                                                                       \
    X(CMD_THRUST, 1, "set thrust magnitude to V MN, clamped to [0, maximum]; 0 shuts down")        \
    X(CMD_ROT_X, 2,                                                                                \
      "rotate the rocket about the inertial X axis by V degrees (attitude \"dynamic\": steer the " \
      "engine V degrees about body X)")                                                            \
    X(CMD_ROT_Y, 3,                                                                                \
      "rotate the rocket about the inertial Y axis by V degrees (attitude \"dynamic\": rejected)") \
    X(CMD_ROT_Z, 4,                                                                                \
      "rotate the rocket about the inertial Z axis by V degrees (attitude \"dynamic\": steer the " \
      "engine V degrees about body Z)")                                                            \
    X(CMD_GYRO_X, 5,                                                                               \
      "gyroscope: rotate about X by V degrees, as CMD_ROT_X (attitude \"dynamic\": reaction "      \
      "control torque V N*m about body X)")                                                        \
    X(CMD_GYRO_Y, 6,                                                                               \
      "gyroscope: rotate about Y by V degrees, as CMD_ROT_Y (attitude \"dynamic\": reaction "      \
      "control torque V N*m about body Y)")                                                        \
    X(CMD_GYRO_Z, 7,                                                                               \
      "gyroscope: rotate about Z by V degrees, as CMD_ROT_Z (attitude \"dynamic\": reaction "      \
      "control torque V N*m about body Z)")                                                        \
    X(CMD_STAGE, 8, "release the lowest stage (V is ignored); the next stage's engine starts off") \
    X(CMD_TARGET, 9, "select the sky's body of id V as the target (-1 clears it)")

enum class CommandCode : std::uint32_t {
#define OFS_CMD_ENUM(name, code, desc) name = code,
    OFS_COMMAND_TABLE(OFS_CMD_ENUM)
#undef OFS_CMD_ENUM
};

struct PredefinedName {
    enum class Kind { Telemetry, Command };
    Kind kind;
    std::string_view name;
    std::uint32_t value;   // address for telemetry, code for commands
    std::string_view unit; // telemetry only
    std::string_view description;
};

// Every predefined name, telemetry first (in address order as listed above), then commands.
std::span<const PredefinedName> predefinedNames();
const PredefinedName* findPredefinedName(std::string_view name);
// The telemetry entry whose 8-byte slot contains `address`, or nullptr.
const PredefinedName* telemetryAt(std::uint32_t address);

} // namespace ofs::vm
