// The flight computer's memory map and the names the assembly language predefines for it:
// telemetry addresses and command codes (docs/design.md, "The ODDMA bus"). The engine's bus writes
// the telemetry block through these constants; the assembler, the IDE and docs/isa.md read the
// tables.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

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

// X(NAME, address, unit, description)
#define OFS_TELEMETRY_TABLE(X)                                                                     \
    X(TM_TIMESTAMP, 65432, "ms", "simulated milliseconds since the start")                         \
    X(TM_ALTITUDE, 65440, "km", "altitude above the planet's mean surface")                        \
    X(TM_THRUST, 65448, "MN", "current thrust magnitude")                                          \
    X(TM_MASS, 65456, "t", "total mass")                                                           \
    X(TM_POS_X, 65464, "km", "position X, planet-centred inertial frame")                          \
    X(TM_POS_Y, 65472, "km", "position Y (towards the north pole)")                                \
    X(TM_POS_Z, 65480, "km", "position Z")                                                         \
    X(TM_VEL_X, 65488, "km/s", "velocity X, same frame")                                           \
    X(TM_VEL_Y, 65496, "km/s", "velocity Y")                                                       \
    X(TM_VEL_Z, 65504, "km/s", "velocity Z")                                                       \
    X(TM_ROT_X, 65512, "deg", "accumulated rotation commanded about X")                            \
    X(TM_ROT_Y, 65520, "deg", "accumulated rotation commanded about Y")                            \
    X(TM_ROT_Z, 65528, "deg", "accumulated rotation commanded about Z")                            \
    X(TM_SPEED, 65424, "km/s", "speed")                                                            \
    X(TM_VSPEED, 65416, "km/s", "radial speed, positive = climbing")                               \
    X(TM_APOGEE, 65408, "km", "apoapsis altitude of the osculating orbit (1e9 when unbound)")      \
    X(TM_PERIGEE, 65400, "km", "periapsis altitude of the osculating orbit")                       \
    X(TM_ECC, 65392, "", "eccentricity")                                                           \
    X(TM_INCL, 65384, "deg", "inclination")                                                        \
    X(TM_SMA, 65376, "km", "semi-major axis (negative when hyperbolic)")                           \
    X(TM_PERIOD, 65368, "s", "orbital period (0 when unbound)")                                    \
    X(TM_PROPELLANT, 65360, "t", "propellant mass")                                                \
    X(TM_QBAR, 65352, "kPa", "dynamic pressure")                                                   \
    X(TM_DIR_X, 65344, "", "thrust axis unit vector X")                                            \
    X(TM_DIR_Y, 65336, "", "thrust axis unit vector Y")                                            \
    X(TM_DIR_Z, 65328, "", "thrust axis unit vector Z")                                            \
    X(TM_MACH, 65320, "", "Mach number")                                                           \
    X(TM_ACCEL, 65312, "m/s^2", "magnitude of non-gravitational acceleration")                     \
    X(TM_LAT, 65304, "deg", "latitude of the point below the rocket, north positive")              \
    X(TM_LON, 65296, "deg", "longitude of the point below the rocket, east positive, -180..180")   \
    X(TM_DOWNRANGE, 65288, "km", "great-circle distance along the surface from the launch site")   \
    X(TM_MOON_DIST, 65280, "km", "distance from the Moon's centre (0 in a scenario without one)")  \
    X(TM_STAGE, 65272, "",                                                                         \
      "number of the active (lowest) stage, 1 = bottom (0 for a one-stage rocket)")                \
    X(TM_RATE_X, 65264, "deg/s",                                                                   \
      "angular velocity about the body X axis (attitude \"dynamic\"; 0 when commanded)")           \
    X(TM_RATE_Y, 65256, "deg/s", "angular velocity about the body Y (thrust) axis: the roll rate") \
    X(TM_RATE_Z, 65248, "deg/s", "angular velocity about the body Z axis")

enum class TelemetryAddress : std::uint32_t {
#define OFS_TM_ENUM(name, address, unit, desc) name = address,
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
    X(CMD_STAGE, 8, "release the lowest stage (V is ignored); the next stage's engine starts off")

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
