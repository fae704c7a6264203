#include "engine/flight/simulation.h"

#include "engine/physics/attitude_dynamics.h"
#include "engine/physics/mass_properties.h"
#include "engine/physics/place_text.h"
#include "engine/physics/verlet.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <type_traits>

namespace ofs {

namespace {

bool isFinite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// CMD_STAGE's springs: the speed at which the released stage and the stack part.
constexpr double kSeparationSpeed_mps = 1.0;

// stepInstruction()'s budget: a debugger's step rather than a tick, wherever the two differ.
constexpr std::uint64_t kSingleStep = 1;

std::shared_ptr<const vm::Program> programFromImage(std::span<const std::uint8_t> image) {
    auto program = std::make_shared<vm::Program>();
    program->image.assign(image.begin(), image.end());
    return program;
}

template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <typename T>
struct IsLateField : std::false_type {};
template <typename T>
struct IsLateField<LateField<T>> : std::true_type {};
template <typename T>
struct IsVector : std::false_type {};
template <typename T>
struct IsVector<std::vector<T>> : std::true_type {};
template <typename T>
struct IsArray : std::false_type {};
template <typename T, std::size_t N>
struct IsArray<std::array<T, N>> : std::true_type {};

// A 64-bit digest over the fields fed to it, field by field (never a struct's padding).
// FNV-1a's offset and prime with a final avalanche: not cryptographic, only a fingerprint.
class Digest {
public:
    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i)
            hash_ = (hash_ ^ p[i]) * 0x100000001b3ULL;
    }
    // Memory goes by 8-byte words: 64 KiB per digest must stay cheap.
    void words(std::span<const std::uint8_t> data) {
        std::size_t i = 0;
        for (; i + 8 <= data.size(); i += 8) {
            std::uint64_t word;
            std::memcpy(&word, data.data() + i, 8);
            hash_ = (hash_ ^ word) * 0x100000001b3ULL;
            hash_ ^= hash_ >> 32;
        }
        bytes(data.data() + i, data.size() - i);
    }
    // Any field of the flight's state: numbers and enums by their bytes, vectors and quaternions
    // by their components, optionals by whether they hold a value and then the value, arrays
    // element by element, and structs through their field lists (engine/flight/flight_state.h).
    template <typename T>
    void add(const T& value) {
        if constexpr (HasFields<T>) {
            visitFields(value, [this](const auto& field) { add(field); });
        } else if constexpr (IsLateField<T>::value) {
            if (value) add(static_cast<const std::optional<typename T::value_type>&>(value));
        } else if constexpr (IsOptional<T>::value) {
            add(value.has_value());
            if (value) add(*value);
        } else if constexpr (IsArray<T>::value) {
            for (const auto& element : value)
                add(element);
        } else if constexpr (IsVector<T>::value) {
            add(value.size());
            for (const auto& element : value)
                add(element);
        } else {
            static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>,
                          "a state field the digest cannot read: give its type a field list");
            bytes(&value, sizeof value);
        }
    }
    void add(const glm::dvec3& v) {
        add(v.x);
        add(v.y);
        add(v.z);
    }
    void add(const glm::dquat& q) {
        add(q.w);
        add(q.x);
        add(q.y);
        add(q.z);
    }
    [[nodiscard]] std::uint64_t value() const {
        std::uint64_t h = hash_;
        h ^= h >> 33;
        h *= 0xff51afd7ed558ccdULL;
        h ^= h >> 33;
        return h;
    }

private:
    std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// Where and when a body crossed a surface inside the last step, linearly between its heights
// above it at the step's start and end. `position` and `velocity` are relative to the body hit.
Impact impactInStep(double tickStart, double heightBefore, double heightAfter,
                    const glm::dvec3& position, const glm::dvec3& velocity) {
    const double fraction =
        heightBefore > heightAfter ? heightBefore / (heightBefore - heightAfter) : 1.0;
    const LatLon place = latLonOf(position - (1.0 - fraction) * kTickSeconds * velocity);
    return {tickStart + fraction * kTickSeconds, glm::length(velocity), place.latitude_deg,
            place.longitude_deg};
}

// "0.244 km/s, 29.580°N 40.533°E"
std::string impactText(const Impact& impact) {
    return formatFigures("%.3f km/s, ", impact.speed_mps / kMetresPerKm) +
           formatLatLon(impact.latitude_deg, impact.longitude_deg);
}

} // namespace

namespace detail {

FlightCore::FlightCore(const Scenario& scenario, std::shared_ptr<const vm::Program> program)
    : scenario_(scenario), model_(scenario), program_(std::move(program)),
      physics_(0.5 * scenario.rocket.diameter_m, scenario.rocket.length_m), stack_(scenario.rocket),
      stages_(stagesOf(scenario.rocket)) {}

} // namespace detail

Simulation::Simulation(const Scenario& scenario, std::shared_ptr<const vm::Program> program)
    : FlightCore(scenario, std::move(program)) {
    start();
}

Simulation::Simulation(const Scenario& scenario, std::span<const std::uint8_t> image)
    : FlightCore(scenario, programFromImage(image)) {
    start();
}

Simulation::Simulation(const Simulation& other, const History& history)
    : FlightCore(other), history_(history) {}

Simulation Simulation::fork() const {
    return Simulation(*this, History{});
}

void Simulation::start() {
    machine_.load(program_->image);
    if (!scenario_.rocket.stages.empty()) {
        loop_.stack = StackState{};
        adoptStack();
    }
    loop_.rocket.propellant_kg = stack_.propellant_kg;
    if (scenario_.attitude == AttitudeModel::Dynamic) loop_.attitude = AttitudeState{};
    if (const std::optional<InitialState> inAir = startInAir(scenario_)) {
        const InitialState& initial = *inAir;
        loop_.rocket.position_m = initial.position_m;
        loop_.rocket.velocity_mps = initial.velocity_mps;
        glm::dvec3 axis = initial.thrustAxis.value_or(initial.velocity_mps);
        if (glm::length(axis) == 0.0) axis = initial.position_m;
        loop_.rocket.orientation = orientationPointing(axis);
        loop_.rocket.onPad = false;
    } else {
        const LaunchSite& site = scenario_.launchSite;
        loop_.rocket.position_m =
            surfacePoint(scenario_.planet.radius_m, site.latitude_deg, site.longitude_deg);
        loop_.rocket.velocity_mps = glm::dvec3(0.0);
        loop_.rocket.orientation = orientationPointing(loop_.rocket.position_m); // straight up
        loop_.rocket.onPad = true;
    }
    loop_.padUp = glm::normalize(loop_.rocket.position_m);
    if (scenario_.ground == GroundModel::Contact) loop_.ground = GroundState{};
    loop_.gravityHere = model_.gravity(loop_.rocket.position_m, time_s());
    loop_.lastAltitude_m = model_.altitude(loop_.rocket.position_m);
    loop_.maxAltitude_m = loop_.lastAltitude_m;
    loop_.lastRadialSpeed = glm::dot(loop_.padUp, loop_.rocket.velocity_mps);
    if (scenario_.moon) loop_.moon = moonTrackAt(0.0);
    // The instruments read true from t = 0, not only from the first tick's step (1): a debugger
    // looking at the memory before launch, or a program stepped into its first slice, sees the
    // pad. Not recorded: the first tick's step (1) writes and keeps the same readout. A copy or
    // a fork carries the block in the VM's memory, so it needs nothing more.
    writeTelemetryBlock();
}

void Simulation::writeTelemetryBlock() {
    if (scenario_.computerOnly)
        Bus::writeClockOnly(machine_, loop_.tick);
    else
        Bus::writeTelemetry(machine_, readout());
}

bool Simulation::offerCommand(std::uint32_t code, double value) {
    if (loop_.finished || loop_.sliceOpen) return false;
    if (!bus_.offer(code, value)) return false;
    hostInputs_.push_back(HostInput{loop_.tick, code, value});
    return true;
}

TickStatus Simulation::tick() {
    return advance(std::numeric_limits<std::uint64_t>::max());
}

TickStatus Simulation::stepInstruction() {
    return advance(kSingleStep);
}

std::uint64_t Simulation::run(std::uint64_t ticks) {
    std::uint64_t done = 0;
    while (done < ticks) {
        const TickStatus status = tick();
        if (status != TickStatus::Done) break;
        ++done;
    }
    return done;
}

// The tick's five steps (docs/design.md, "The tick loop"): (1) the bus writes telemetry, (2) the
// VM runs its slice, (3) the bus delivers at most one command, (4) Bullet advances one substep,
// (5) events are recorded.
TickStatus Simulation::advance(std::uint64_t maxInstructions) {
    if (loop_.finished) return TickStatus::Finished;
    if (!loop_.sliceOpen) writeTelemetry();
    const bool sliceDone = runVmSlice(maxInstructions);
    // The host now sees the VM stopped at this PC (a pause inside the slice, or the end of a
    // single step): resuming from here runs the instruction under a breakpoint instead of
    // stopping on it again.
    if (!sliceDone || maxInstructions == kSingleStep) host_.resumeFrom = machine_.registers().pc;
    if (!sliceDone) return TickStatus::MidTick;
    deliverCommand();
    advancePhysics();
    ++loop_.tick;
    recordEvents();
    if (mission_) evaluateMission();
    return loop_.finished ? TickStatus::Finished : TickStatus::Done;
}

void Simulation::writeTelemetry() {
    if (scenario_.computerOnly) {
        Bus::writeClockOnly(machine_, loop_.tick);
        return;
    }
    loop_.surroundings = model_.surroundings(loop_.rocket.position_m, loop_.rocket.velocity_mps);
    const Readout readout = makeReadout(loop_.surroundings);
    Bus::writeTelemetry(machine_, readout);
    if (History::isSampleTick(loop_.tick)) history_.record(readout);
}

bool Simulation::runVmSlice(std::uint64_t maxInstructions) {
    if (!loop_.sliceOpen) openSlice();
    // A single step always executes its instruction; a tick honours a breakpoint under the PC.
    if (maxInstructions != kSingleStep && breakpointAhead()) {
        host_.lastStop = vm::RunResult{vm::StopReason::Breakpoint, 0, 0};
        return false;
    }
    std::uint64_t allowed = maxInstructions;
    while (loop_.sliceLeft > 0) {
        if (allowed == 0) return false; // single-stepping: the slice goes on at the next step
        host_.lastStop = machine_.run(std::min(loop_.sliceLeft, allowed), &bus_);
        loop_.sliceLeft -= host_.lastStop.executed;
        allowed -= host_.lastStop.executed;
        if (host_.lastStop.executed > 0) host_.resumeFrom.reset();
        if (host_.lastStop.reason == vm::StopReason::Breakpoint ||
            host_.lastStop.reason == vm::StopReason::Watchpoint)
            return false;
        // Halted or faulted, the VM is done; a full bus stalls it on its cmd for the rest of the
        // slice (the queue drains by one command per tick).
        if (host_.lastStop.reason != vm::StopReason::Budget) break;
    }
    loop_.sliceOpen = false;
    loop_.sliceLeft = 0;
    return true;
}

void Simulation::openSlice() {
    const std::uint64_t cycles = scenario_.clock_Hz + loop_.clockRemainder;
    loop_.sliceLeft = cycles / kTicksPerSecond;
    loop_.clockRemainder = cycles % kTicksPerSecond;
    loop_.sliceOpen = true;
}

// Machine::run steps over a breakpoint at the PC it starts from (that is how a resumed stop
// makes progress), so a breakpoint that a slice begins on would be passed unseen: the tick
// stops on it first, unless the host already saw the VM stopped right there.
bool Simulation::breakpointAhead() const {
    const std::uint32_t pc = machine_.registers().pc;
    return loop_.sliceLeft > 0 && machine_.state() == vm::MachineState::Ready &&
           machine_.hasBreakpoint(pc) && host_.resumeFrom != pc;
}

void Simulation::deliverCommand() {
    const std::optional<Command> command = bus_.take();
    if (!command) return;
    if (scenario_.computerOnly) {
        bus_.logWithoutRocket(*command, time_s());
        return;
    }
    if (command->code == static_cast<std::uint32_t>(vm::CommandCode::CMD_STAGE)) {
        separateStage(*command);
        return;
    }
    const double before = loop_.rocket.thrust_N;
    if (loop_.attitude)
        bus_.deliverDynamic(*command, time_s(), loop_.rocket, *loop_.attitude, stack_.maxThrust_N,
                            loop_.rocket.propellant_kg > 0.0,
                            stages_[activeStage()].gimbalRange_deg, scenario_.rocket.rcsTorque_Nm);
    else
        bus_.deliver(*command, time_s(), loop_.rocket, stack_.maxThrust_N,
                     loop_.rocket.propellant_kg > 0.0);
    if (before == 0.0 && loop_.rocket.thrust_N > 0.0) notes_.ignition = true;
    if (before > 0.0 && loop_.rocket.thrust_N == 0.0) notes_.cutOff = true;
}

void Simulation::advancePhysics() {
    if (scenario_.computerOnly) return;
    constexpr double h = kTickSeconds;
    const RocketSpec& spec = stack_;

    // The engine over this step: if the tank runs dry inside it, burn what is left and count
    // the thrust as its average over the step.
    double thrust = loop_.rocket.thrust_N;
    double burn = model_.massFlow(thrust, loop_.surroundings.air.pressure_Pa) * h;
    const bool ranDry = thrust > 0.0 && burn > 0.0 && burn >= loop_.rocket.propellant_kg;
    if (ranDry) {
        thrust *= loop_.rocket.propellant_kg / burn;
        burn = loop_.rocket.propellant_kg;
    }
    // The mid-step mass makes the burn's Δv exact to second order.
    const double midMass = spec.dryMass_kg + loop_.rocket.propellant_kg - 0.5 * burn;
    const glm::dvec3 thrustVector = thrustDirection() * thrust;

    bool held = false;
    if (loop_.rocket.onPad) {
        // The pad pushes back until the thrust's upward part exceeds the weight.
        // (Where it landed, in contact mode, the local up.)
        const glm::dvec3 up = loop_.ground ? glm::normalize(loop_.rocket.position_m) : loop_.padUp;
        held = glm::dot(thrustVector, up) <= midMass * glm::length(loop_.gravityHere);
        if (!held) {
            loop_.rocket.onPad = false;
            notes_.liftOff = true;
        }
    }
    if (!held) {
        const glm::dvec3 nonGravity = (thrustVector + loop_.surroundings.drag_N) / midMass;
        const double midPropellant = loop_.rocket.propellant_kg - 0.5 * burn;
        const bool nearGround = loop_.ground && (loop_.attitude || !stagesJoined()) &&
                                groundNear(model_.altitude(loop_.rocket.position_m),
                                           glm::dot(glm::normalize(loop_.rocket.position_m),
                                                    loop_.rocket.velocity_mps));
        if (nearGround) {
            // The contact moves the rocket; with a dynamic attitude the torques still turn it
            // (on a copy of its motion, then dropped): the ground pushes, it does not twist.
            const glm::dquat start = loop_.rocket.orientation;
            if (loop_.attitude) {
                glm::dvec3 position = loop_.rocket.position_m;
                glm::dvec3 velocity = loop_.rocket.velocity_mps;
                glm::dvec3 gravity = loop_.gravityHere;
                integrateTurning(thrust, midPropellant, midMass, position, velocity, gravity);
            }
            notes_.touchdown = integrateNearGround(
                physics_, model_, scenario_.planet.radius_m, scenario_.substepsPerTick, loop_.tick,
                GroundBody{loop_.rocket.position_m, loop_.rocket.velocity_mps, loop_.gravityHere,
                           nonGravity, midMass, spec.inertia(midMass), start, 0.5 * spec.diameter_m,
                           spec.length_m});
        } else if (loop_.attitude)
            integrateTurning(thrust, midPropellant, midMass, loop_.rocket.position_m,
                             loop_.rocket.velocity_mps, loop_.gravityHere);
        else if (stagesJoined())
            integrateJoined(thrustVector + loop_.surroundings.drag_N, midPropellant);
        else
            integrate(loop_.rocket.position_m, loop_.rocket.velocity_mps, loop_.gravityHere,
                      nonGravity, midMass, spec.inertia(midMass), loop_.rocket.orientation);
    }
    advanceSpentStages();
    loop_.rocket.propellant_kg -= burn;
    if (ranDry) {
        loop_.rocket.propellant_kg = 0.0;
        loop_.rocket.thrust_N = 0.0;
        notes_.ranDry = true;
    }
}

// One tick of verletTick through PhysicsWorld::step, turning under a torque with `turning`.
void Simulation::integrate(glm::dvec3& position_m, glm::dvec3& velocity_mps,
                           glm::dvec3& gravityHere, const glm::dvec3& nonGravity, double mass_kg,
                           const glm::dvec3& inertia, const glm::dquat& orientation,
                           Turning* turning) {
    verletTick(model_, scenario_.substepsPerTick, loop_.tick, position_m, velocity_mps, gravityHere,
               nonGravity, [&](BodyState start, const glm::dvec3& accel, double hs, int) {
                   start.orientation = turning ? turning->orientation : orientation;
                   glm::dvec3 torque(0.0); // inertial frame, for Bullet
                   if (turning) {
                       start.angularVelocity_radps = turning->angularVelocity_radps;
                       torque = turning->orientation * turning->torque_Nm;
                   }
                   const BodyState end = physics_.step(start, accel * mass_kg, mass_kg, inertia, hs,
                                                       turning ? &torque : nullptr);
                   if (turning) {
                       turning->orientation = end.orientation;
                       turning->angularVelocity_radps = end.angularVelocity_radps;
                   }
                   return end;
               });
}

void Simulation::integrateTurning(double thrust_N, double midPropellant_kg, double mass_kg,
                                  glm::dvec3& position_m, glm::dvec3& velocity_mps,
                                  glm::dvec3& gravityHere) {
    AttitudeState& attitude = *loop_.attitude;
    const MassProperties mass = massProperties(stages_, activeStage(), midPropellant_kg);
    const Loads loads = attitudeLoads(loop_.rocket.orientation, thrust_N, attitude,
                                      loop_.surroundings.drag_N, mass);
    Turning turning{loads.torque_Nm, loop_.rocket.orientation, attitude.angularVelocity_radps};
    integrate(position_m, velocity_mps, gravityHere,
              (loads.thrust_N + loop_.surroundings.drag_N) / mass_kg, mass_kg, mass.inertia_kgm2,
              loop_.rocket.orientation, &turning);
    loop_.rocket.orientation = turning.orientation;
    attitude.angularVelocity_radps = turning.angularVelocity_radps;
}

// The attached stages as Bullet bodies joined by fixed constraints (PhysicsWorld::stepJoined):
// thrust and drag act on the lowest, gravity on each; the rocket's state is their centre of
// mass, handed over as in integrate().
void Simulation::integrateJoined(const glm::dvec3& pushOnLowest_N, double midPropellant_kg) {
    const RocketSpec& rocket = scenario_.rocket;
    const std::size_t lowest = loop_.stack->active;
    const double centre = rocket.stackCentreOfMass_m(lowest, midPropellant_kg);
    const glm::dvec3 axis = loop_.rocket.thrustAxis();
    std::vector<JoinedBody> bodies;
    std::vector<glm::dvec3> offsets;
    double mass = 0.0;
    double base = 0.0;
    for (std::size_t i = lowest; i < rocket.stages.size(); ++i) {
        const StageSpec& stage = rocket.stages[i];
        const double left = i == lowest ? midPropellant_kg : stage.propellant_kg;
        JoinedBody body;
        body.mass_kg = stage.dryMass_kg + left;
        RocketSpec shape;
        shape.diameter_m = stage.diameter_m;
        shape.length_m = stage.length_m;
        body.inertia_kgm2 = shape.inertia(body.mass_kg);
        body.state.orientation = loop_.rocket.orientation;
        offsets.push_back(axis * (base + stage.centreOfMass_m(left) - centre));
        bodies.push_back(body);
        mass += body.mass_kg;
        base += stage.length_m;
    }
    const glm::dvec3 nonGravity = pushOnLowest_N / mass;
    const int substeps = scenario_.substepsPerTick;
    const double hs = kTickSeconds / substeps;
    for (int k = 0; k < substeps; ++k) {
        const glm::dvec3 accel = loop_.gravityHere + nonGravity;
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            bodies[i].state.position_m = loop_.rocket.position_m + offsets[i];
            bodies[i].state.velocity_mps = loop_.rocket.velocity_mps - (0.5 * hs) * accel;
            bodies[i].force_N = bodies[i].mass_kg * loop_.gravityHere;
        }
        bodies.front().force_N += pushOnLowest_N;
        const std::vector<BodyState> end = physics_.stepJoined(bodies, hs);
        glm::dvec3 position(0.0);
        glm::dvec3 velocity(0.0);
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            position += bodies[i].mass_kg * (end[i].position_m - offsets[i]);
            velocity += bodies[i].mass_kg * end[i].velocity_mps;
        }
        const double endTime = k + 1 == substeps ? ticksToSeconds(loop_.tick + 1)
                                                 : ticksToSeconds(loop_.tick) + (k + 1) * hs;
        loop_.rocket.position_m = position / mass;
        loop_.gravityHere = model_.gravity(loop_.rocket.position_m, endTime);
        loop_.rocket.velocity_mps = velocity / mass + (0.5 * hs) * (loop_.gravityHere + nonGravity);
    }
}

void Simulation::adoptStack() {
    // A state restored from elsewhere may name stages this scenario lacks: the scenario's own
    // rocket then, never an index out of range.
    if (!loop_.stack || loop_.stack->active >= scenario_.rocket.stages.size()) {
        stack_ = scenario_.rocket;
        model_ = PhysicsModel(scenario_);
        return;
    }
    stack_ = scenario_.rocket.stackFrom(loop_.stack->active);
    model_ = PhysicsModel(scenario_, stack_);
}

glm::dvec3 Simulation::thrustDirection() const {
    return loop_.attitude
               ? loop_.rocket.orientation * gimballedThrustDirection(loop_.attitude->gimbal_deg)
               : loop_.rocket.thrustAxis();
}

bool Simulation::stagesJoined() const {
    return loop_.stack && loop_.stack->active + 1 < scenario_.rocket.stages.size();
}

void Simulation::separateStage(const Command& command) {
    std::string text = "stage separation";
    if (!stagesJoined()) {
        bus_.logCarriedOut(command, time_s(),
                           text + (loop_.stack ? " (rejected: the top stage is the last)"
                                               : " (rejected: a rocket of one stage)"));
        return;
    }
    if (loop_.rocket.onPad) {
        bus_.logCarriedOut(command, time_s(), text + " (rejected: on the pad)");
        return;
    }
    StackState& stack = *loop_.stack;
    const StageSpec& released = scenario_.rocket.stages[stack.active];
    const double spentMass = released.dryMass_kg + loop_.rocket.propellant_kg;
    const double upperMass = mass_kg() - spentMass;
    // The springs push the two apart at kSeparationSpeed_mps along the axis; the momentum
    // stays what it was.
    const glm::dvec3 push = loop_.rocket.thrustAxis() * kSeparationSpeed_mps;
    SpentStage spent;
    spent.number = stack.active + 1;
    spent.position_m = loop_.rocket.position_m;
    spent.velocity_mps = loop_.rocket.velocity_mps - push * (upperMass / (spentMass + upperMass));
    spent.gravityHere = loop_.gravityHere;
    spent.mass_kg = spentMass;
    spent.lastAltitude_m = model_.altitude(spent.position_m);
    loop_.rocket.velocity_mps += push * (spentMass / (spentMass + upperMass));
    stack.spent.push_back(spent);
    ++stack.active;
    adoptStack();
    // The next stage's engine starts off: the program lights it with CMD_THRUST.
    loop_.rocket.propellant_kg = stack_.propellant_kg;
    loop_.rocket.thrust_N = 0.0;
    notes_.separated = spent.number;
    bus_.logCarriedOut(command, time_s(),
                       text + ": stage " + std::to_string(spent.number) + " released, stage " +
                           std::to_string(spent.number + 1) + " active");
}

void Simulation::advanceSpentStages() {
    if (!loop_.stack) return;
    for (SpentStage& spent : loop_.stack->spent) {
        if (spent.impact || spent.number == 0 || spent.number > scenario_.rocket.stages.size() ||
            !(spent.mass_kg > 0.0))
            continue;
        RocketSpec shape;
        shape.diameter_m = scenario_.rocket.stages[spent.number - 1].diameter_m;
        shape.length_m = scenario_.rocket.stages[spent.number - 1].length_m;
        const Surroundings air =
            model_.surroundings(spent.position_m, spent.velocity_mps, shape.referenceArea_m2());
        integrate(spent.position_m, spent.velocity_mps, spent.gravityHere,
                  air.drag_N / spent.mass_kg, spent.mass_kg, shape.inertia(spent.mass_kg),
                  glm::dquat(1.0, 0.0, 0.0, 0.0));
    }
}

void Simulation::recordStageImpacts(double tickStart) {
    if (!loop_.stack) return;
    for (SpentStage& spent : loop_.stack->spent) {
        if (spent.impact) continue;
        const double altitude = model_.altitude(spent.position_m);
        if (altitude <= 0.0) {
            const Impact impact = impactInStep(tickStart, spent.lastAltitude_m, altitude,
                                               spent.position_m, spent.velocity_mps);
            spent.impact = impact;
            addEvent(EventKind::StageImpact, impact.time_s,
                     "stage " + std::to_string(spent.number) + " impact at " + impactText(impact));
        }
        spent.lastAltitude_m = altitude;
    }
}

void Simulation::recordEvents() {
    const double tickStart = ticksToSeconds(loop_.tick - 1);
    const double now = time_s();
    const double altitude = model_.altitude(loop_.rocket.position_m);

    const vm::MachineState vmState = machine_.state();
    if (vmState != loop_.lastVmState) {
        if (vmState == vm::MachineState::Halted) {
            addEvent(EventKind::VmHalt, tickStart,
                     "program halted after " + std::to_string(machine_.instructionCount()) +
                         (scenario_.computerOnly ? " instructions"
                          : loop_.ground && loop_.ground->resting
                              ? " instructions; the rocket stands where it landed"
                              : " instructions; the rocket flies on"));
        } else if (vmState == vm::MachineState::Faulted) {
            std::string text = "program fault: " + machine_.fault().message();
            const std::string line = program_->sourceLineText(machine_.fault().pc);
            if (!line.empty()) text += " (" + line + ")";
            addEvent(EventKind::VmFault, tickStart, std::move(text));
        }
        loop_.lastVmState = vmState;
    }
    if (scenario_.computerOnly) {
        // Nothing more happens once the program has stopped and its commands are out.
        loop_.finished = vmState != vm::MachineState::Ready && bus_.queued() == 0;
        return;
    }
    if (notes_.ignition)
        addEvent(EventKind::Ignition, tickStart,
                 formatFigures("engine ignition: thrust %.3f MN",
                               loop_.rocket.thrust_N / kNewtonsPerMN));
    if (notes_.cutOff)
        addEvent(EventKind::EngineCutOff, tickStart,
                 formatFigures("engine cut-off at %.3f km, %.3f t of propellant left",
                               loop_.lastAltitude_m / kMetresPerKm,
                               loop_.rocket.propellant_kg / kKgPerTonne));
    if (notes_.liftOff)
        addEvent(
            EventKind::LiftOff, tickStart,
            formatFigures("lift-off: thrust %.3f MN, weight %.3f MN",
                          loop_.rocket.thrust_N / kNewtonsPerMN,
                          mass_kg() * glm::length(model_.gravity(loop_.rocket.position_m, now)) /
                              kNewtonsPerMN));
    if (notes_.ranDry)
        addEvent(EventKind::PropellantExhausted, now,
                 formatFigures("propellant exhausted at %.3f km; the engine stops",
                               altitude / kMetresPerKm));
    if (notes_.separated != 0)
        addEvent(EventKind::StageSeparation, tickStart,
                 "stage " + std::to_string(notes_.separated) +
                     formatFigures(" separation at %.3f km; stage ",
                                   loop_.lastAltitude_m / kMetresPerKm) +
                     std::to_string(notes_.separated + 1) + " flies on");
    if (notes_.liftOff && loop_.ground) loop_.ground->resting = false;
    const std::optional<TouchdownMotion> touchdown = notes_.touchdown;
    notes_ = {};
    recordStageImpacts(tickStart);

    if (!stateFinite()) {
        // Nothing after this can be computed: the flight ends here, saying why.
        addEvent(EventKind::StateInvalid, now,
                 "the flight's state is no longer finite (" + nonFiniteParts() +
                     "): the simulation stops");
        loop_.finished = true;
        return;
    }
    if (touchdown) touchDown(*touchdown);
    if (loop_.finished || loop_.rocket.onPad) return;
    loop_.maxAltitude_m = std::max(loop_.maxAltitude_m, altitude);
    const double radialSpeed = glm::dot(loop_.rocket.position_m, loop_.rocket.velocity_mps) /
                               glm::length(loop_.rocket.position_m);
    if (loop_.lastRadialSpeed > 0.0 && radialSpeed <= 0.0)
        addEvent(EventKind::Apogee, now,
                 formatFigures("apogee at %.3f km", altitude / kMetresPerKm));
    if (loop_.lastRadialSpeed < 0.0 && radialSpeed >= 0.0 && altitude > 0.0)
        addEvent(EventKind::Perigee, now,
                 formatFigures("perigee at %.3f km", altitude / kMetresPerKm));
    loop_.lastRadialSpeed = radialSpeed;
    if (scenario_.moon) trackMoon(tickStart, now);
    if (loop_.finished) return;

    // In contact mode the ground stops the rocket itself; this is the backstop below it.
    const double floor = loop_.ground ? -kGroundBackstop_m : 0.0;
    if (altitude <= floor) {
        // The surface was crossed inside this step: place the impact where, linearly.
        endInImpact(impactInStep(tickStart, loop_.lastAltitude_m - floor, altitude - floor,
                                 loop_.rocket.position_m, loop_.rocket.velocity_mps),
                    "impact at ");
    }
    loop_.lastAltitude_m = altitude;
}

MoonTrack Simulation::moonTrackAt(double time_s) const {
    const MoonSpec& moon = *scenario_.moon;
    const glm::dvec3 fromMoon = loop_.rocket.position_m - moonPosition(moon, time_s);
    const glm::dvec3 relative = loop_.rocket.velocity_mps - moonVelocity(moon, time_s);
    const double distance = glm::length(fromMoon);
    return {glm::dot(fromMoon, relative) / distance, distance};
}

void Simulation::trackMoon(double tickStart, double now) {
    const MoonSpec& moon = *scenario_.moon;
    const MoonTrack track = moonTrackAt(now);
    const std::optional<MoonTrack> last = loop_.moon;
    loop_.moon = track;
    if (last && last->lastRangeRate_mps < 0.0 && track.lastRangeRate_mps >= 0.0)
        addEvent(EventKind::Perilune, now,
                 formatFigures("perilune at %.3f km above the Moon",
                               (track.lastDistance_m - moon.radius_m) / kMetresPerKm));
    if (track.lastDistance_m > moon.radius_m) return;
    // The Moon's surface was crossed inside this step; its place in the Moon's own
    // non-rotating axes.
    const double before = last ? last->lastDistance_m - moon.radius_m : 0.0;
    endInImpact(impactInStep(tickStart, before, track.lastDistance_m - moon.radius_m,
                             loop_.rocket.position_m - moonPosition(moon, now),
                             loop_.rocket.velocity_mps - moonVelocity(moon, now)),
                "impact on the Moon at ");
}

void Simulation::endInImpact(const Impact& impact, const char* what) {
    loop_.impact = impact;
    loop_.finished = true;
    addEvent(EventKind::Impact, impact.time_s, what + impactText(impact));
    history_.record(readout());
}

void Simulation::touchDown(const TouchdownMotion& motion) {
    const Landing touchdown = measureTouchdown(motion);
    // It stands only while its centre of mass is over its base (the lowest attached stage's).
    const MassProperties mass = massProperties(stages_, activeStage(), loop_.rocket.propellant_kg);
    const TouchdownLimits limits =
        standingLimits(scenario_.touchdown, tipOverTilt_deg(0.5 * stages_[activeStage()].diameter_m,
                                                            mass.centreOfMass_m));
    const TouchdownVerdict verdict = classifyTouchdown(touchdown, limits);
    if (verdict != TouchdownVerdict::Landed) {
        endInImpact(Impact{touchdown.time_s, glm::length(motion.velocity_mps),
                           touchdown.latitude_deg, touchdown.longitude_deg},
                    crashText(touchdown, verdict, limits).c_str());
        return;
    }
    // Held like on the pad: at rest where Bullet stopped it, until the thrust lifts it again.
    GroundState& ground = *loop_.ground;
    ground.resting = true;
    ++ground.landings;
    ground.lastLanding = touchdown;
    loop_.rocket.onPad = true;
    loop_.rocket.velocity_mps = glm::dvec3(0.0);
    if (loop_.attitude) loop_.attitude->angularVelocity_radps = glm::dvec3(0.0); // it stands
    loop_.lastRadialSpeed = 0.0;
    loop_.lastAltitude_m = model_.altitude(loop_.rocket.position_m);
    addEvent(EventKind::Landed, touchdown.time_s, landedText(touchdown));
}

bool Simulation::stateFinite() const {
    return isFinite(loop_.rocket.position_m) && isFinite(loop_.rocket.velocity_mps) &&
           std::isfinite(mass_kg());
}

// "position, velocity": what of the rocket's state is NaN or infinite.
std::string Simulation::nonFiniteParts() const {
    std::string parts;
    const auto add = [&parts](const char* part) {
        parts += (parts.empty() ? "" : ", ") + std::string(part);
    };
    if (!isFinite(loop_.rocket.position_m)) add("position");
    if (!isFinite(loop_.rocket.velocity_mps)) add("velocity");
    if (!std::isfinite(mass_kg())) add("mass");
    return parts;
}

void Simulation::keepHistorySamples(bool keep) {
    history_.keepSamples(keep);
}

TimePoint Simulation::position() const {
    return TimePoint{loop_.tick, loop_.sliceOpen, machine_.instructionCount()};
}

HistoryMark Simulation::historyMark() const {
    return HistoryMark{history_.sampleCount(), history_.events().size(), bus_.loggedTotal(),
                       hostInputs_.size()};
}

FlightState Simulation::state() const {
    return FlightState{program_, machine_.snapshot(), bus_.queuedCommands(), loop_,
                       host_,    historyMark(),       missionProgress_};
}

void Simulation::restore(const FlightState& s, const Simulation* history) {
    program_ = s.program;
    machine_.restore(s.machine);
    bus_.restoreQueue(s.queued);
    loop_ = s.loop;
    host_ = s.host;
    missionProgress_ = s.mission;
    notes_ = {};
    if (loop_.stack || !scenario_.rocket.stages.empty()) adoptStack();
    history_.restorePrefix(history ? &history->history_ : nullptr, s.history.samples,
                           s.history.events);
    bus_.restoreLog(history ? &history->bus_ : nullptr, s.history.commandLog);
    if (hostInputs_.size() > s.history.hostInputs) hostInputs_.resize(s.history.hostInputs);
    if (history != nullptr && history != this)
        for (std::size_t i = hostInputs_.size();
             i < std::min(s.history.hostInputs, history->hostInputs_.size()); ++i)
            hostInputs_.push_back(history->hostInputs_[i]);
}

void Simulation::forgetHistory() {
    history_.clear();
    bus_.restoreLog(nullptr, 0);
    hostInputs_.clear();
}

void Simulation::advanceInSlice(std::uint64_t instructionCount) {
    if (loop_.finished) return;
    if (!loop_.sliceOpen) {
        writeTelemetry();
        openSlice();
    }
    while (loop_.sliceLeft > 0 && machine_.instructionCount() < instructionCount) {
        host_.lastStop = machine_.run(
            std::min(loop_.sliceLeft, instructionCount - machine_.instructionCount()), &bus_);
        loop_.sliceLeft -= host_.lastStop.executed;
        if (host_.lastStop.reason != vm::StopReason::Budget || host_.lastStop.executed == 0) break;
    }
    host_.resumeFrom = machine_.registers().pc;
}

bool Simulation::reprogram(std::shared_ptr<const vm::Program> program) {
    if (loop_.finished || loop_.sliceOpen || !program) return false;
    program_ = std::move(program);
    machine_.load(program_->image);
    loop_.lastVmState = machine_.state();
    host_.lastStop = vm::RunResult{};
    host_.resumeFrom.reset();
    writeTelemetryBlock();
    return true;
}

void Simulation::setMission(std::shared_ptr<const Mission> mission) {
    mission_ = std::move(mission);
    missionProgress_ = {};
    // The state it is set in counts as the first evaluated: a hold from the start of the
    // flight lasts from t = 0.
    if (mission_) evaluateMission();
}

void Simulation::evaluateMission() {
    if (missionProgress_.status != MissionStatus::Flying) return;
    MissionTick now;
    now.tick = loop_.tick;
    now.machine = &machine_;
    now.finished = loop_.finished;
    now.propellant_kg = loop_.rocket.propellant_kg;
    now.context.impacted = loop_.impact.has_value();
    now.context.halted = machine_.state() == vm::MachineState::Halted;
    now.context.landed = loop_.ground && loop_.ground->resting;
    // The conditions read the instruments as the bus computes them for this moment, not the
    // program's memory (which it may have written over).
    TelemetryBlock block;
    if (mission_->needsTelemetry) {
        if (scenario_.computerOnly)
            block.write(static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP),
                        static_cast<double>(loop_.tick) * kMillisecondsPerTick);
        else
            block = Bus::telemetryBlock(readout());
    }
    now.context.telemetry = &block;
    advanceMission(*mission_, missionProgress_, now);
}

std::uint64_t Simulation::digest(DigestForm form, bool withMission) const {
    Digest d;
    const vm::Registers& regs = machine_.registers();
    if (form == DigestForm::Current) {
        d.add(regs);
    } else {
        visitFields(regs, [&](const auto& field) {
            if (static_cast<const void*>(&field) != &regs.sp) d.add(field);
        });
    }
    d.add(machine_.state());
    d.add(machine_.fault());
    d.add(machine_.instructionCount());
    if (form == DigestForm::Current) {
        d.words(machine_.memory());
    } else {
        // Those builds also had no latitude, longitude or downrange: their telemetry started
        // at TM_ACCEL and the words below it read zero, as they are hashed here.
        std::vector<std::uint8_t> memory(machine_.memory().begin(), machine_.memory().end());
        const auto from = static_cast<std::size_t>(vm::TelemetryAddress::TM_DOWNRANGE);
        const auto to = static_cast<std::size_t>(vm::TelemetryAddress::TM_ACCEL);
        std::fill(memory.begin() + static_cast<std::ptrdiff_t>(from),
                  memory.begin() + static_cast<std::ptrdiff_t>(to), std::uint8_t{0});
        d.words(memory);
    }
    for (const Command& c : bus_.queuedCommands())
        d.add(c);
    d.add(bus_.queued());
    d.add(loop_);
    d.add(historyMark());
    if (mission_ && withMission) d.add(missionProgress_);
    return d.value();
}

void Simulation::addEvent(EventKind kind, double time_s, std::string text) {
    history_.addEvent(Event{time_s, kind, std::move(text)});
}

OrbitalElements Simulation::elements() const {
    return osculatingElements(loop_.rocket.position_m, loop_.rocket.velocity_mps, model_.orbitMu(),
                              scenario_.planet.radius_m);
}

Readout Simulation::readout() const {
    return makeReadout(model_.surroundings(loop_.rocket.position_m, loop_.rocket.velocity_mps));
}

Readout Simulation::makeReadout(const Surroundings& air) const {
    Readout r;
    r.time_s = time_s();
    r.position_m = loop_.rocket.position_m;
    r.velocity_mps = loop_.rocket.velocity_mps;
    r.thrustAxis = loop_.rocket.thrustAxis();
    r.commandedRotation_deg = loop_.rocket.commandedRotation_deg;
    r.altitude_m = air.altitude_m;
    r.speed_mps = air.speed_mps;
    r.verticalSpeed_mps = glm::dot(loop_.rocket.position_m, loop_.rocket.velocity_mps) /
                          glm::length(loop_.rocket.position_m);
    r.mass_kg = mass_kg();
    r.propellant_kg = loop_.rocket.propellant_kg;
    r.thrust_N = loop_.rocket.thrust_N;
    const OrbitalElements orbit = shapeElements(loop_.rocket.position_m, loop_.rocket.velocity_mps,
                                                model_.orbitMu(), scenario_.planet.radius_m);
    r.apoapsisAltitude_m = orbit.apoapsisAltitude_m;
    r.periapsisAltitude_m = orbit.periapsisAltitude_m;
    r.eccentricity = orbit.eccentricity;
    r.inclination_rad = orbit.inclination_rad;
    r.semiMajorAxis_m = orbit.semiMajorAxis_m;
    r.period_s = orbit.period_s;
    r.dynamicPressure_Pa = air.dynamicPressure_Pa;
    r.mach = air.mach;
    r.nonGravitationalAccel_mps2 =
        glm::length(thrustDirection() * loop_.rocket.thrust_N + air.drag_N) / r.mass_kg;
    const LatLon place = latLonOf(loop_.rocket.position_m);
    r.latitude_deg = place.latitude_deg;
    r.longitude_deg = place.longitude_deg;
    // The angle from the start's ground point by atan2 of sine and cosine: exact near zero too.
    const glm::dvec3 up = glm::normalize(loop_.rocket.position_m);
    r.downrange_m = scenario_.planet.radius_m *
                    std::atan2(glm::length(glm::cross(loop_.padUp, up)), glm::dot(loop_.padUp, up));
    if (loop_.stack) r.stage = static_cast<std::int64_t>(loop_.stack->active + 1);
    if (loop_.attitude)
        r.bodyRates_degps =
            bodyRates_degps(loop_.rocket.orientation, loop_.attitude->angularVelocity_radps);
    if (scenario_.moon)
        r.moonDistance_m =
            glm::length(loop_.rocket.position_m - moonPosition(*scenario_.moon, r.time_s));
    return r;
}

} // namespace ofs
