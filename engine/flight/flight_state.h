// SPDX-License-Identifier: GPL-3.0-or-later
// The state of a flight at one moment, as ONE list: what Simulation::state() exports, what
// restore() puts back and what digest() hashes. A keyframe of time travel is a FlightState.
//
// Each struct's fields are walked by a visitFields() overload that names them all in a
// structured binding, so a field added to a struct and not to its visitor does not compile;
// the digest walks the same visitors down to their leaves (tests/engine/flight/test_simulation.cpp
// changes every leaf in turn and checks that the digest sees it).
#pragma once

#include "engine/conditions/mission_state.h"
#include "engine/flight/bus.h"
#include "engine/flight/console.h"
#include "engine/physics/atmosphere.h"
#include "engine/physics/attitude_dynamics.h"
#include "engine/physics/physics_model.h"
#include "engine/physics/rocket.h"
#include "engine/sky/flight_sky.h"
#include "vm/machine.h"
#include "vm/program.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include <compare>
#include <cstdint>
#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

namespace ofs {

struct Impact {
    double time_s = 0.0;
    double speed_mps = 0.0;
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
};

// A command the host (manual flight) put on the bus, and the tick before which it was offered:
// with the program and the scenario, these are what a flight is a function of.
struct HostInput {
    std::uint64_t tick = 0; // tickCount() when offered: it joins the queue before that tick's slice
    std::uint32_t code = 0;
    double value = 0.0;
};

// Where a flight is in time, exactly (time travel, engine/flight/timeline.h): a tick boundary, or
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

// State that only some scenarios have, added after flights had digests that recordings keep:
// absent, it adds nothing to the digest, so a flight without it keeps the digest it had before
// the field existed; present, it is hashed as an optional is.
template <typename T>
struct LateField : std::optional<T> {
    using std::optional<T>::optional;
    using std::optional<T>::operator=;
};

// Near the Moon: how the distance to it changed over the last tick (closest approach).
struct MoonTrack {
    double lastRangeRate_mps = 0.0;
    double lastDistance_m = 0.0;
};

// A touchdown that was a landing (GroundModel::Contact): the rocket's motion when the ground
// first pushed on it, relative to the ground, and where.
struct Landing {
    double time_s = 0.0;
    double verticalSpeed_mps = 0.0;   // downward
    double horizontalSpeed_mps = 0.0; // along the ground
    double tilt_deg = 0.0;            // between the thrust axis and the local up
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
};

// The ground of a contact-mode flight (engine/physics/ground_contact.h).
struct GroundState {
    bool resting = false;       // landed and held by the ground (RocketState::onPad too)
    std::uint32_t landings = 0; // touchdowns classified as landings so far
    std::optional<Landing> lastLanding;
};

// A stage CMD_STAGE released: a point mass of its own under gravity and drag until it lands.
struct SpentStage {
    std::uint32_t number = 0; // 1 = the bottom stage
    glm::dvec3 position_m{0.0};
    glm::dvec3 velocity_mps{0.0};
    glm::dvec3 gravityHere{0.0}; // at its position, for the velocity hand-over
    double mass_kg = 0.0;        // dry, and the propellant left when it was released
    double lastAltitude_m = 0.0;
    std::optional<Impact> impact; // where and when it landed; none: still flying
};

// A flight among the real sky's bodies (Scenario::bodies): the sky it flies in, shared read-only
// with its copies and hashed by its setup (FlightSky::setupDigest, whatever it covers), the body
// whose sphere of influence holds the rocket (positions and velocities are relative to it) and
// the target CMD_TARGET selected, by their ids (-1: none).
struct SkyState {
    std::shared_ptr<const sky::FlightSky> sky;
    std::int64_t reference = sky::kEarth;
    std::int64_t target = -1;
};

// A staged rocket's stack: which stages are still attached, and those released.
struct StackState {
    std::uint32_t active = 0;      // index of the lowest attached stage (bottom = 0)
    std::vector<SpentStage> spent; // in the order released
};

// Time on rails (engine/flight/rails.cpp): while the rocket coasts on long steps, the length the
// step control proposes for the next one, in ticks.
struct RailState {
    std::uint64_t nextTicks = 0;
};

// The rocket and every scalar the next tick reads: the tick loop's own state, besides the VM
// and the bus queue (objects of their own) and the history (which HistoryMark marks).
struct LoopState {
    RocketState rocket;
    std::uint64_t tick = 0;
    std::uint64_t clockRemainder = 0; // clock/250 remainders carried: the long-run rate is exact
    std::uint64_t sliceLeft = 0;      // instructions left in this tick's VM slice
    bool sliceOpen = false;           // steps 1 and 2 began, the VM stopped mid-slice
    Surroundings surroundings;        // at the start of this tick, for steps 1 and 4
    glm::dvec3 gravityHere{0.0};      // at the current position, for the velocity hand-over
    glm::dvec3 padUp{0.0, 1.0, 0.0};
    double lastRadialSpeed = 0.0;
    double lastAltitude_m = 0.0;
    double maxAltitude_m = 0.0;
    vm::MachineState lastVmState = vm::MachineState::Ready;
    bool finished = false;
    std::optional<Impact> impact;
    LateField<MoonTrack> moon;         // a scenario with a Moon only
    LateField<StackState> stack;       // a rocket of stages only
    LateField<GroundState> ground;     // a scenario with "ground": "contact" only
    LateField<AttitudeState> attitude; // attitude that obeys torques only (Scenario::attitude)
    LateField<ConsoleState> console;   // from the program's first print on
    LateField<SkyState> sky;           // a scenario with bodies only
    LateField<RailState> rails;        // while the flight is on rails only
};

// Where the host last saw the VM stop. Not flight state (the digest leaves it out: two flights
// are the same whoever watched them), but a restore puts it back so that Continue behaves.
struct HostStops {
    vm::RunResult lastStop;                  // why the VM last stopped running in a tick
    std::optional<std::uint32_t> resumeFrom; // a stop the host saw here: the VM runs on over it
};

// The whole state of a flight at one moment except its history (which it marks) and the VM's
// code caches. Restoring it into a Simulation of the same scenario puts the flight back there,
// and it flies on bit for bit.
struct FlightState {
    std::shared_ptr<const vm::Program> program;
    vm::MachineSnapshot machine; // memory: all kMemorySize bytes
    std::vector<Command> queued; // the bus queue, oldest first
    LoopState loop;
    HostStops host;
    HistoryMark history;
    MissionProgress mission; // untouched (Flying, nothing met) in a flight without a mission
    // The flight's memory map (Simulation's telemetryBase): the machine's snapshot leaves it
    // out, being host configuration, yet a state means its flight only with it.
    std::uint32_t telemetryBase = vm::kTelemetryBase;
};

// --- The field lists --------------------------------------------------------------------------
// `State` is the struct or a const one; `visit` is called with each field in declaration order.

#define OFS_VISIT_FIELDS(Type, ...)                                                                \
    template <typename State, typename Visitor>                                                    \
    requires std::is_same_v<std::remove_cvref_t<State>, Type>                                      \
    void visitFields(State&& state, Visitor&& visit) {                                             \
        auto& [__VA_ARGS__] = state;                                                               \
        [&visit](auto&... field) { (visit(field), ...); }(__VA_ARGS__);                            \
    }

OFS_VISIT_FIELDS(RocketState, position_m, velocity_mps, orientation, propellant_kg, thrust_N,
                 commandedRotation_deg, onPad)
OFS_VISIT_FIELDS(AtmosphereSample, temperature_K, pressure_Pa, density_kgpm3, speedOfSound_mps)
OFS_VISIT_FIELDS(Surroundings, altitude_m, air, speed_mps, mach, dynamicPressure_Pa, drag_N)
OFS_VISIT_FIELDS(Impact, time_s, speed_mps, latitude_deg, longitude_deg)
OFS_VISIT_FIELDS(LoopState, rocket, tick, clockRemainder, sliceLeft, sliceOpen, surroundings,
                 gravityHere, padUp, lastRadialSpeed, lastAltitude_m, maxAltitude_m, lastVmState,
                 finished, impact, moon, stack, ground, attitude, console, sky, rails)
OFS_VISIT_FIELDS(MoonTrack, lastRangeRate_mps, lastDistance_m)
OFS_VISIT_FIELDS(SpentStage, number, position_m, velocity_mps, gravityHere, mass_kg, lastAltitude_m,
                 impact)
OFS_VISIT_FIELDS(StackState, active, spent)
OFS_VISIT_FIELDS(SkyState, sky, reference, target)
OFS_VISIT_FIELDS(Landing, time_s, verticalSpeed_mps, horizontalSpeed_mps, tilt_deg, latitude_deg,
                 longitude_deg)
OFS_VISIT_FIELDS(GroundState, resting, landings, lastLanding)
OFS_VISIT_FIELDS(AttitudeState, angularVelocity_radps, gimbal_deg, rcsTorque_Nm)
OFS_VISIT_FIELDS(HistoryMark, samples, events, commandLog, hostInputs)
OFS_VISIT_FIELDS(ConsoleState, pending, lines)
OFS_VISIT_FIELDS(RailState, nextTicks)
OFS_VISIT_FIELDS(vm::Registers, r, f, zf, cf, pc, sp)
OFS_VISIT_FIELDS(vm::Fault, kind, pc, value)
OFS_VISIT_FIELDS(Command, code, value)
OFS_VISIT_FIELDS(ObjectiveProgress, met, metTick, holding, holdSince)
OFS_VISIT_FIELDS(MissionProgress, status, failure, failureIndex, decidedTick, objectives,
                 propellantLeft_kg, instructions)

#undef OFS_VISIT_FIELDS

// A value with a field list of its own (the visitor recurses into it).
template <typename T>
concept HasFields = requires(const T& value) {
    visitFields(value, [](const auto&) {});
};

} // namespace ofs
