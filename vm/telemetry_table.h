// SPDX-License-Identifier: GPL-3.0-or-later
// The telemetry block's words: ONE table that the assembler's predefined names, the engine's
// bus, the condition language, the IDE's Telemetry and Memory docks, docs/isa.md (checked by
// tests/vm/test_isa_doc.cpp) and the digest of older recordings all read (docs/design.md,
// "Adding a telemetry word").
//
// It includes nothing and defines nothing but the macro, so that every layer can read it:
// vm/ uses the name, address, unit and description; the engine the readout and conversion
// (engine/flight/bus.cpp), the condition name (engine/conditions/condition.cpp) and the
// version (the digest); the IDE the dock row (ide/panels/telemetry). Columns a reader does not
// use are never expanded there, so `r.` and the conversion and style names mean nothing to vm/.
//
// X(NAME, address, unit, description, readout, conversion, condition, dock, version)
//   NAME        the predefined name; address: the word's first byte (doubles, 8 bytes each)
//   unit        the word's unit as docs/isa.md writes it ("" for none)
//   readout     the expression of the engine's `Readout r` (SI units) the word is computed from
//   conversion  how that value becomes the word (engine/flight/bus.cpp, namespace convert):
//               Same, Km (m -> km), Tonnes (kg -> t), MN (N -> MN), KPa (Pa -> kPa), Degrees
//               (radians -> degrees), WholeMs (s -> whole ms, rounded), ApoapsisKm (Km, or 1e9
//               when unbound), Count (an integer, as a double)
//   condition   the word's name in the condition language ("altitude"); TM_ALTITUDE works too
//   dock        the Telemetry dock's row: OFS_TM_DOCK(order, label, unit, decimals, style) or
//               OFS_TM_NO_DOCK. Rows are shown by ascending order; words of the same order share
//               one row, their values joined by ", " in table order ("Thrust axis": x, y, z).
//               style: Plain, Seconds (a ms word shown in s), Unbound ("unbound" from 1e9 up),
//               DashUnlessPositive ("—" for 0 and below: a feature the flight lacks)
//   version     the recording version (engine/io/recording.h) that introduced the word: a
//               recording of an older version is checked with the word read as zero, as its
//               builds had it
//
// Rows are in the order the words were allocated: new words go at the end, at the next free
// address downward from the lowest one here.
#pragma once

#define OFS_TELEMETRY_TABLE(X)                                                                     \
    X(TM_TIMESTAMP, 65432, "ms", "simulated milliseconds since the start", r.time_s, WholeMs,      \
      "timestamp", OFS_TM_DOCK(10, "Time", "s", 3, Seconds), 1)                                    \
    X(TM_ALTITUDE, 65440, "km", "altitude above the planet's mean surface", r.altitude_m, Km,      \
      "altitude", OFS_TM_DOCK(20, "Altitude", "km", 3, Plain), 1)                                  \
    X(TM_THRUST, 65448, "MN", "current thrust magnitude", r.thrust_N, MN, "thrust",                \
      OFS_TM_DOCK(70, "Thrust", "MN", 4, Plain), 1)                                                \
    X(TM_MASS, 65456, "t", "total mass", r.mass_kg, Tonnes, "mass",                                \
      OFS_TM_DOCK(50, "Mass", "t", 3, Plain), 1)                                                   \
    X(TM_POS_X, 65464, "km", "position X, planet-centred inertial frame", r.position_m.x, Km,      \
      "pos_x", OFS_TM_NO_DOCK, 1)                                                                  \
    X(TM_POS_Y, 65472, "km", "position Y (towards the north pole)", r.position_m.y, Km, "pos_y",   \
      OFS_TM_NO_DOCK, 1)                                                                           \
    X(TM_POS_Z, 65480, "km", "position Z", r.position_m.z, Km, "pos_z", OFS_TM_NO_DOCK, 1)         \
    X(TM_VEL_X, 65488, "km/s", "velocity X, same frame", r.velocity_mps.x, Km, "vel_x",            \
      OFS_TM_NO_DOCK, 1)                                                                           \
    X(TM_VEL_Y, 65496, "km/s", "velocity Y", r.velocity_mps.y, Km, "vel_y", OFS_TM_NO_DOCK, 1)     \
    X(TM_VEL_Z, 65504, "km/s", "velocity Z", r.velocity_mps.z, Km, "vel_z", OFS_TM_NO_DOCK, 1)     \
    X(TM_ROT_X, 65512, "deg", "accumulated rotation commanded about X", r.commandedRotation_deg.x, \
      Same, "rot_x", OFS_TM_DOCK(90, "Commanded rotation", "deg", 1, Plain), 1)                    \
    X(TM_ROT_Y, 65520, "deg", "accumulated rotation commanded about Y", r.commandedRotation_deg.y, \
      Same, "rot_y", OFS_TM_DOCK(90, "Commanded rotation", "deg", 1, Plain), 1)                    \
    X(TM_ROT_Z, 65528, "deg", "accumulated rotation commanded about Z", r.commandedRotation_deg.z, \
      Same, "rot_z", OFS_TM_DOCK(90, "Commanded rotation", "deg", 1, Plain), 1)                    \
    X(TM_SPEED, 65424, "km/s", "speed", r.speed_mps, Km, "speed",                                  \
      OFS_TM_DOCK(30, "Speed", "km/s", 4, Plain), 1)                                               \
    X(TM_VSPEED, 65416, "km/s", "radial speed, positive = climbing", r.verticalSpeed_mps, Km,      \
      "vspeed", OFS_TM_DOCK(40, "Vertical speed", "km/s", 4, Plain), 1)                            \
    X(TM_APOGEE, 65408, "km", "apoapsis altitude of the osculating orbit (1e9 when unbound)",      \
      r.apoapsisAltitude_m, ApoapsisKm, "apogee", OFS_TM_DOCK(140, "Apogee", "km", 3, Unbound), 1) \
    X(TM_PERIGEE, 65400, "km", "periapsis altitude of the osculating orbit",                       \
      r.periapsisAltitude_m, Km, "perigee", OFS_TM_DOCK(150, "Perigee", "km", 3, Plain), 1)        \
    X(TM_ECC, 65392, "", "eccentricity", r.eccentricity, Same, "ecc",                              \
      OFS_TM_DOCK(160, "Eccentricity", "", 5, Plain), 1)                                           \
    X(TM_INCL, 65384, "deg", "inclination", r.inclination_rad, Degrees, "incl",                    \
      OFS_TM_DOCK(170, "Inclination", "deg", 3, Plain), 1)                                         \
    X(TM_SMA, 65376, "km", "semi-major axis (negative when hyperbolic)", r.semiMajorAxis_m, Km,    \
      "sma", OFS_TM_NO_DOCK, 1)                                                                    \
    X(TM_PERIOD, 65368, "s", "orbital period (0 when unbound)", r.period_s, Same, "period",        \
      OFS_TM_DOCK(180, "Period", "s", 1, DashUnlessPositive), 1)                                   \
    X(TM_PROPELLANT, 65360, "t", "propellant mass", r.propellant_kg, Tonnes, "propellant",         \
      OFS_TM_DOCK(60, "Propellant", "t", 3, Plain), 1)                                             \
    X(TM_QBAR, 65352, "kPa", "dynamic pressure", r.dynamicPressure_Pa, KPa, "qbar",                \
      OFS_TM_DOCK(110, "Dynamic pressure", "kPa", 3, Plain), 1)                                    \
    X(TM_DIR_X, 65344, "", "thrust axis unit vector X", r.thrustAxis.x, Same, "dir_x",             \
      OFS_TM_DOCK(80, "Thrust axis", "x, y, z", 3, Plain), 1)                                      \
    X(TM_DIR_Y, 65336, "", "thrust axis unit vector Y", r.thrustAxis.y, Same, "dir_y",             \
      OFS_TM_DOCK(80, "Thrust axis", "x, y, z", 3, Plain), 1)                                      \
    X(TM_DIR_Z, 65328, "", "thrust axis unit vector Z", r.thrustAxis.z, Same, "dir_z",             \
      OFS_TM_DOCK(80, "Thrust axis", "x, y, z", 3, Plain), 1)                                      \
    X(TM_MACH, 65320, "", "Mach number", r.mach, Same, "mach",                                     \
      OFS_TM_DOCK(120, "Mach", "", 2, Plain), 1)                                                   \
    X(TM_ACCEL, 65312, "m/s^2", "magnitude of non-gravitational acceleration",                     \
      r.nonGravitationalAccel_mps2, Same, "accel",                                                 \
      OFS_TM_DOCK(130, "Acceleration", "m/s²", 2, Plain), 1)                                       \
    X(TM_LAT, 65304, "deg", "latitude of the point below the rocket, north positive",              \
      r.latitude_deg, Same, "lat", OFS_TM_DOCK(190, "Latitude", "deg", 3, Plain), 2)               \
    X(TM_LON, 65296, "deg", "longitude of the point below the rocket, east positive, -180..180",   \
      r.longitude_deg, Same, "lon", OFS_TM_DOCK(200, "Longitude", "deg", 3, Plain), 2)             \
    X(TM_DOWNRANGE, 65288, "km", "great-circle distance along the surface from the launch site",   \
      r.downrange_m, Km, "downrange", OFS_TM_DOCK(210, "Downrange", "km", 3, Plain), 2)            \
    X(TM_MOON_DIST, 65280, "km", "distance from the Moon's centre (0 in a scenario without one)",  \
      r.moonDistance_m, Km, "moon_dist",                                                           \
      OFS_TM_DOCK(220, "Moon distance", "km", 3, DashUnlessPositive), 2)                           \
    X(TM_STAGE, 65272, "",                                                                         \
      "number of the active (lowest) stage, 1 = bottom (0 for a one-stage rocket)", r.stage,       \
      Count, "stage", OFS_TM_DOCK(230, "Stage", "", 0, DashUnlessPositive), 2)                     \
    X(TM_RATE_X, 65264, "deg/s",                                                                   \
      "angular velocity about the body X axis (attitude \"dynamic\"; 0 when commanded)",           \
      r.bodyRates_degps.x, Same, "rate_x", OFS_TM_DOCK(100, "Turning rate", "deg/s", 2, Plain), 2) \
    X(TM_RATE_Y, 65256, "deg/s", "angular velocity about the body Y (thrust) axis: the roll rate", \
      r.bodyRates_degps.y, Same, "rate_y", OFS_TM_DOCK(100, "Turning rate", "deg/s", 2, Plain), 2) \
    X(TM_RATE_Z, 65248, "deg/s", "angular velocity about the body Z axis", r.bodyRates_degps.z,    \
      Same, "rate_z", OFS_TM_DOCK(100, "Turning rate", "deg/s", 2, Plain), 2)                      \
    X(TM_BODY, 65240, "",                                                                          \
      "id of the reference body (0 Sun ... 10 Pluto; 3 without the sky's bodies)", r.body, Count,  \
      "body", OFS_TM_DOCK(240, "Reference body", "", 0, Plain), 4)                                 \
    X(TM_TARGET, 65232, "", "id of the target CMD_TARGET selected (-1 for none)", r.target, Count, \
      "target", OFS_TM_DOCK(250, "Target", "", 0, Plain), 4)                                       \
    X(TM_TGT_DIST, 65224, "km", "distance to the target's centre (0 without a target)",            \
      r.targetDistance_m, Km, "tgt_dist",                                                          \
      OFS_TM_DOCK(260, "Target distance", "km", 3, DashUnlessPositive), 4)                         \
    X(TM_TGT_POS_X, 65216, "km", "target position X relative to the rocket", r.targetPosition_m.x, \
      Km, "tgt_pos_x", OFS_TM_NO_DOCK, 4)                                                          \
    X(TM_TGT_POS_Y, 65208, "km", "target position Y relative to the rocket", r.targetPosition_m.y, \
      Km, "tgt_pos_y", OFS_TM_NO_DOCK, 4)                                                          \
    X(TM_TGT_POS_Z, 65200, "km", "target position Z relative to the rocket", r.targetPosition_m.z, \
      Km, "tgt_pos_z", OFS_TM_NO_DOCK, 4)                                                          \
    X(TM_TGT_VEL_X, 65192, "km/s", "target velocity X relative to the rocket",                     \
      r.targetVelocity_mps.x, Km, "tgt_vel_x", OFS_TM_NO_DOCK, 4)                                  \
    X(TM_TGT_VEL_Y, 65184, "km/s", "target velocity Y relative to the rocket",                     \
      r.targetVelocity_mps.y, Km, "tgt_vel_y", OFS_TM_NO_DOCK, 4)                                  \
    X(TM_TGT_VEL_Z, 65176, "km/s", "target velocity Z relative to the rocket",                     \
      r.targetVelocity_mps.z, Km, "tgt_vel_z", OFS_TM_NO_DOCK, 4)                                  \
    X(TM_SURF_SPEED, 65168, "km/s", "speed relative to the turning surface", r.surfaceSpeed_mps,   \
      Km, "surf_speed", OFS_TM_DOCK(35, "Surface speed", "km/s", 4, Plain), 4)                     \
    X(TM_SUN_X, 65160, "", "unit vector to the Sun X (0 without the sky's bodies)",                \
      r.sunDirection.x, Same, "sun_x", OFS_TM_DOCK(270, "Sun direction", "x, y, z", 3, Plain), 4)  \
    X(TM_SUN_Y, 65152, "", "unit vector to the Sun Y", r.sunDirection.y, Same, "sun_y",            \
      OFS_TM_DOCK(270, "Sun direction", "x, y, z", 3, Plain), 4)                                   \
    X(TM_SUN_Z, 65144, "", "unit vector to the Sun Z", r.sunDirection.z, Same, "sun_z",            \
      OFS_TM_DOCK(270, "Sun direction", "x, y, z", 3, Plain), 4)                                   \
    X(TM_SUNLIT, 65136, "",                                                                        \
      "1 in sunlight, 0 in the reference body's shadow (0 without the sky's bodies)", r.sunlit,    \
      Count, "sunlit", OFS_TM_DOCK(280, "Sunlit", "", 0, Plain), 4)                                \
    X(TM_EPOCH_JD, 65128, "d", "Julian date (TDB) of the current time (0 without an epoch)",       \
      r.epochJd, Same, "epoch_jd",                                                                 \
      OFS_TM_DOCK(290, "Julian date (TDB)", "d", 5, DashUnlessPositive), 4)
