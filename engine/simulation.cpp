#include "engine/simulation.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/geometric.hpp>
#include <limits>
#include <type_traits>

namespace ofs {

namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
    char text[160];
    std::snprintf(text, sizeof text, pattern, a, b, c);
    return text;
}

std::string placeText(double latitude_deg, double longitude_deg) {
    char text[80];
    std::snprintf(text, sizeof text, "%.3f°%c %.3f°%c", std::abs(latitude_deg),
                  latitude_deg < 0 ? 'S' : 'N', std::abs(longitude_deg),
                  longitude_deg < 0 ? 'W' : 'E');
    return text;
}

// stepInstruction()'s budget: a debugger's step rather than a tick, wherever the two differ.
constexpr std::uint64_t kSingleStep = 1;

std::shared_ptr<const vm::Program> programFromImage(std::span<const std::uint8_t> image) {
    auto program = std::make_shared<vm::Program>();
    program->image.assign(image.begin(), image.end());
    return program;
}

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
    template <typename T>
    void add(const T& value) {
        static_assert(std::is_arithmetic_v<T> || std::is_enum_v<T>);
        bytes(&value, sizeof value);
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

} // namespace

namespace detail {

FlightCore::FlightCore(const Scenario& scenario, std::shared_ptr<const vm::Program> program)
    : scenario_(scenario), model_(scenario), program_(std::move(program)),
      physics_(0.5 * scenario.rocket.diameter_m, scenario.rocket.length_m) {}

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
    : FlightCore(other), history_(history) {
    rebind();
}

Simulation Simulation::fork() const {
    return Simulation(*this, History{});
}

void Simulation::start() {
    machine_.load(program_->image);
    rebind();
    rocket_.propellant_kg = scenario_.rocket.propellant_kg;
    if (scenario_.initialState) {
        const InitialState& initial = *scenario_.initialState;
        rocket_.position_m = initial.position_m;
        rocket_.velocity_mps = initial.velocity_mps;
        glm::dvec3 axis = initial.thrustAxis.value_or(initial.velocity_mps);
        if (glm::length(axis) == 0.0) axis = initial.position_m;
        rocket_.orientation = orientationPointing(axis);
        rocket_.onPad = false;
    } else {
        const LaunchSite& site = scenario_.launchSite;
        rocket_.position_m =
            surfacePoint(scenario_.planet.radius_m, site.latitude_deg, site.longitude_deg);
        rocket_.velocity_mps = glm::dvec3(0.0);
        rocket_.orientation = orientationPointing(rocket_.position_m); // straight up
        rocket_.onPad = true;
    }
    padUp_ = glm::normalize(rocket_.position_m);
    gravityHere_ = model_.gravity(rocket_.position_m);
    lastAltitude_m_ = model_.altitude(rocket_.position_m);
    maxAltitude_m_ = lastAltitude_m_;
    lastRadialSpeed_ = glm::dot(padUp_, rocket_.velocity_mps);
    // The instruments read true from t = 0, not only from the first tick's step (1): a debugger
    // looking at the memory before launch, or a program stepped into its first slice, sees the
    // pad. Not recorded: the first tick's step (1) writes and keeps the same readout. A copy or
    // a fork carries the block in the VM's memory, so it needs nothing more.
    Bus::writeTelemetry(machine_, readout());
}

bool Simulation::offerCommand(std::uint32_t code, double value) {
    if (finished_ || sliceOpen_) return false;
    if (!bus_.offer(code, value)) return false;
    hostInputs_.push_back(HostInput{tick_, code, value});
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

// SPEC §5: (1) the bus writes telemetry, (2) the VM runs its slice, (3) the bus delivers at most
// one command, (4) Bullet advances one substep, (5) events are recorded.
TickStatus Simulation::advance(std::uint64_t maxInstructions) {
    if (finished_) return TickStatus::Finished;
    if (!sliceOpen_) writeTelemetry();
    const bool sliceDone = runVmSlice(maxInstructions);
    // The host now sees the VM stopped at this PC (a pause inside the slice, or the end of a
    // single step): resuming from here runs the instruction under a breakpoint instead of
    // stopping on it again.
    if (!sliceDone || maxInstructions == kSingleStep) resumeFrom_ = machine_.registers().pc;
    if (!sliceDone) return TickStatus::MidTick;
    deliverCommand();
    advancePhysics();
    ++tick_;
    recordEvents();
    return finished_ ? TickStatus::Finished : TickStatus::Done;
}

void Simulation::writeTelemetry() {
    surroundings_ = model_.surroundings(rocket_.position_m, rocket_.velocity_mps);
    const Readout readout = makeReadout(surroundings_);
    Bus::writeTelemetry(machine_, readout);
    if (History::isSampleTick(tick_)) history_.record(readout);
}

bool Simulation::runVmSlice(std::uint64_t maxInstructions) {
    if (!sliceOpen_) openSlice();
    rebind();
    // A single step always executes its instruction; a tick honours a breakpoint under the PC.
    if (maxInstructions != kSingleStep && breakpointAhead()) {
        lastStop_ = vm::RunResult{vm::StopReason::Breakpoint, 0, 0};
        return false;
    }
    std::uint64_t allowed = maxInstructions;
    while (sliceLeft_ > 0) {
        if (allowed == 0) return false; // single-stepping: the slice goes on at the next step
        lastStop_ = machine_.run(std::min(sliceLeft_, allowed));
        sliceLeft_ -= lastStop_.executed;
        allowed -= lastStop_.executed;
        if (lastStop_.executed > 0) resumeFrom_.reset();
        if (lastStop_.reason == vm::StopReason::Breakpoint ||
            lastStop_.reason == vm::StopReason::Watchpoint)
            return false;
        // Halted or faulted, the VM is done; a full bus stalls it on its cmd for the rest of the
        // slice (the queue drains by one command per tick).
        if (lastStop_.reason != vm::StopReason::Budget) break;
    }
    sliceOpen_ = false;
    sliceLeft_ = 0;
    return true;
}

void Simulation::openSlice() {
    const std::uint64_t cycles = scenario_.clock_Hz + clockRemainder_;
    sliceLeft_ = cycles / kTicksPerSecond;
    clockRemainder_ = cycles % kTicksPerSecond;
    sliceOpen_ = true;
}

// Machine::run steps over a breakpoint at the PC it starts from (that is how a resumed stop
// makes progress), so a breakpoint that a slice begins on would be passed unseen: the tick
// stops on it first, unless the host already saw the VM stopped right there.
bool Simulation::breakpointAhead() const {
    const std::uint32_t pc = machine_.registers().pc;
    return sliceLeft_ > 0 && machine_.state() == vm::MachineState::Ready &&
           machine_.hasBreakpoint(pc) && resumeFrom_ != pc;
}

void Simulation::deliverCommand() {
    const std::optional<Command> command = bus_.take();
    if (!command) return;
    const double before = rocket_.thrust_N;
    bus_.deliver(*command, time_s(), rocket_, scenario_.rocket.maxThrust_N,
                 rocket_.propellant_kg > 0.0);
    if (before == 0.0 && rocket_.thrust_N > 0.0) notes_.ignition = true;
    if (before > 0.0 && rocket_.thrust_N == 0.0) notes_.cutOff = true;
}

void Simulation::advancePhysics() {
    constexpr double h = kTickSeconds;
    const RocketSpec& spec = scenario_.rocket;

    // The engine over this step: if the tank runs dry inside it, burn what is left and count
    // the thrust as its average over the step.
    double thrust = rocket_.thrust_N;
    double burn = model_.massFlow(thrust, surroundings_.air.pressure_Pa) * h;
    const bool ranDry = thrust > 0.0 && burn > 0.0 && burn >= rocket_.propellant_kg;
    if (ranDry) {
        thrust *= rocket_.propellant_kg / burn;
        burn = rocket_.propellant_kg;
    }
    // The mid-step mass makes the burn's Δv exact to second order (SPEC §4.3).
    const double midMass = spec.dryMass_kg + rocket_.propellant_kg - 0.5 * burn;
    const glm::dvec3 thrustVector = rocket_.thrustAxis() * thrust;

    bool held = false;
    if (rocket_.onPad) {
        // The pad pushes back until the thrust's upward part exceeds the weight.
        held = glm::dot(thrustVector, padUp_) <= midMass * glm::length(gravityHere_);
        if (!held) {
            rocket_.onPad = false;
            notes_.liftOff = true;
        }
    }
    if (!held) {
        const glm::dvec3 nonGravity = (thrustVector + surroundings_.drag_N) / midMass;
        const glm::dvec3 accel = gravityHere_ + nonGravity;
        // Bullet's velocity lags its position by half a step: hand it v - (h/2)a, read back
        // v + (h/2)a with the gravity at the new position (velocity Verlet), SPEC §4.3.
        BodyState start;
        start.position_m = rocket_.position_m;
        start.velocity_mps = rocket_.velocity_mps - (0.5 * h) * accel;
        start.orientation = rocket_.orientation;
        const BodyState end =
            physics_.step(start, accel * midMass, midMass, spec.inertia(midMass), h);
        gravityHere_ = model_.gravity(end.position_m);
        rocket_.position_m = end.position_m;
        rocket_.velocity_mps = end.velocity_mps + (0.5 * h) * (gravityHere_ + nonGravity);
    }
    rocket_.propellant_kg -= burn;
    if (ranDry) {
        rocket_.propellant_kg = 0.0;
        rocket_.thrust_N = 0.0;
        notes_.ranDry = true;
    }
}

void Simulation::recordEvents() {
    const double tickStart = ticksToSeconds(tick_ - 1);
    const double now = time_s();
    const double altitude = model_.altitude(rocket_.position_m);

    const vm::MachineState vmState = machine_.state();
    if (vmState != lastVmState_) {
        if (vmState == vm::MachineState::Halted) {
            addEvent(EventKind::VmHalt, tickStart,
                     "program halted after " + std::to_string(machine_.instructionCount()) +
                         " instructions; the rocket flies on");
        } else if (vmState == vm::MachineState::Faulted) {
            std::string text = "program fault: " + machine_.fault().message();
            const std::string line = program_->sourceLineText(machine_.fault().pc);
            if (!line.empty()) text += " (" + line + ")";
            addEvent(EventKind::VmFault, tickStart, std::move(text));
        }
        lastVmState_ = vmState;
    }
    if (notes_.ignition)
        addEvent(EventKind::Ignition, tickStart,
                 format("engine ignition: thrust %.3f MN", rocket_.thrust_N / kNewtonsPerMN));
    if (notes_.cutOff)
        addEvent(EventKind::EngineCutOff, tickStart,
                 format("engine cut-off at %.3f km, %.3f t of propellant left",
                        lastAltitude_m_ / kMetresPerKm, rocket_.propellant_kg / kKgPerTonne));
    if (notes_.liftOff)
        addEvent(
            EventKind::LiftOff, tickStart,
            format("lift-off: thrust %.3f MN, weight %.3f MN", rocket_.thrust_N / kNewtonsPerMN,
                   mass_kg() * glm::length(model_.gravity(rocket_.position_m)) / kNewtonsPerMN));
    if (notes_.ranDry)
        addEvent(
            EventKind::PropellantExhausted, now,
            format("propellant exhausted at %.3f km; the engine stops", altitude / kMetresPerKm));
    notes_ = {};

    if (rocket_.onPad) return;
    maxAltitude_m_ = std::max(maxAltitude_m_, altitude);
    const double radialSpeed =
        glm::dot(rocket_.position_m, rocket_.velocity_mps) / glm::length(rocket_.position_m);
    if (lastRadialSpeed_ > 0.0 && radialSpeed <= 0.0)
        addEvent(EventKind::Apogee, now, format("apogee at %.3f km", altitude / kMetresPerKm));
    if (lastRadialSpeed_ < 0.0 && radialSpeed >= 0.0 && altitude > 0.0)
        addEvent(EventKind::Perigee, now, format("perigee at %.3f km", altitude / kMetresPerKm));
    lastRadialSpeed_ = radialSpeed;

    if (altitude <= 0.0) {
        // The surface was crossed inside this step: place the impact where, linearly.
        const double fraction =
            lastAltitude_m_ > altitude ? lastAltitude_m_ / (lastAltitude_m_ - altitude) : 1.0;
        const glm::dvec3 where =
            rocket_.position_m - (1.0 - fraction) * kTickSeconds * rocket_.velocity_mps;
        const LatLon place = latLonOf(where);
        Impact impact;
        impact.time_s = tickStart + fraction * kTickSeconds;
        impact.speed_mps = glm::length(rocket_.velocity_mps);
        impact.latitude_deg = place.latitude_deg;
        impact.longitude_deg = place.longitude_deg;
        impact_ = impact;
        finished_ = true;
        addEvent(EventKind::Impact, impact.time_s,
                 format("impact at %.3f km/s, ", impact.speed_mps / kMetresPerKm) +
                     placeText(impact.latitude_deg, impact.longitude_deg));
        history_.record(readout());
    }
    lastAltitude_m_ = altitude;
}

TimePoint Simulation::position() const {
    return TimePoint{tick_, sliceOpen_, machine_.instructionCount()};
}

HistoryMark Simulation::historyMark() const {
    return HistoryMark{history_.samples().size(), history_.events().size(), bus_.log().size(),
                       hostInputs_.size()};
}

FlightState Simulation::state() const {
    FlightState s;
    s.program = program_;
    s.machine = machine_.snapshot();
    s.queued = bus_.queuedCommands();
    s.rocket = rocket_;
    s.tick = tick_;
    s.clockRemainder = clockRemainder_;
    s.sliceLeft = sliceLeft_;
    s.sliceOpen = sliceOpen_;
    s.surroundings = surroundings_;
    s.gravityHere = gravityHere_;
    s.padUp = padUp_;
    s.lastRadialSpeed = lastRadialSpeed_;
    s.lastAltitude_m = lastAltitude_m_;
    s.maxAltitude_m = maxAltitude_m_;
    s.lastVmState = lastVmState_;
    s.lastStop = lastStop_;
    s.resumeFrom = resumeFrom_;
    s.finished = finished_;
    s.impact = impact_;
    s.history = historyMark();
    return s;
}

void Simulation::restore(const FlightState& s, const Simulation* history) {
    program_ = s.program;
    machine_.restore(s.machine);
    rebind();
    bus_.restoreQueue(s.queued);
    rocket_ = s.rocket;
    tick_ = s.tick;
    clockRemainder_ = s.clockRemainder;
    sliceLeft_ = s.sliceLeft;
    sliceOpen_ = s.sliceOpen;
    surroundings_ = s.surroundings;
    gravityHere_ = s.gravityHere;
    padUp_ = s.padUp;
    lastRadialSpeed_ = s.lastRadialSpeed;
    lastAltitude_m_ = s.lastAltitude_m;
    maxAltitude_m_ = s.maxAltitude_m;
    lastVmState_ = s.lastVmState;
    lastStop_ = s.lastStop;
    resumeFrom_ = s.resumeFrom;
    finished_ = s.finished;
    impact_ = s.impact;
    notes_ = {};
    history_.restorePrefix(history ? &history->history_ : nullptr, s.history.samples,
                            s.history.events);
    bus_.restoreLog(history ? &history->bus_.log() : nullptr, s.history.commandLog);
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
    if (finished_) return;
    if (!sliceOpen_) {
        writeTelemetry();
        openSlice();
    }
    rebind();
    while (sliceLeft_ > 0 && machine_.instructionCount() < instructionCount) {
        lastStop_ =
            machine_.run(std::min(sliceLeft_, instructionCount - machine_.instructionCount()));
        sliceLeft_ -= lastStop_.executed;
        if (lastStop_.reason != vm::StopReason::Budget || lastStop_.executed == 0) break;
    }
    resumeFrom_ = machine_.registers().pc;
}

bool Simulation::reprogram(std::shared_ptr<const vm::Program> program) {
    if (finished_ || sliceOpen_ || !program) return false;
    program_ = std::move(program);
    machine_.load(program_->image);
    rebind();
    lastVmState_ = machine_.state();
    lastStop_ = vm::RunResult{};
    resumeFrom_.reset();
    Bus::writeTelemetry(machine_, readout());
    return true;
}

std::uint64_t Simulation::digest() const {
    Digest d;
    const vm::Registers& regs = machine_.registers();
    for (const std::uint32_t r : regs.r)
        d.add(r);
    for (const double f : regs.f)
        d.add(f);
    d.add(regs.zf);
    d.add(regs.cf);
    d.add(regs.pc);
    d.add(machine_.state());
    d.add(machine_.fault().kind);
    d.add(machine_.fault().pc);
    d.add(machine_.fault().value);
    d.add(machine_.instructionCount());
    d.words(machine_.memory());
    for (const Command& c : bus_.queuedCommands()) {
        d.add(c.code);
        d.add(c.value);
    }
    d.add(bus_.queued());
    d.add(rocket_.position_m);
    d.add(rocket_.velocity_mps);
    d.add(rocket_.orientation);
    d.add(rocket_.propellant_kg);
    d.add(rocket_.thrust_N);
    d.add(rocket_.commandedRotation_deg);
    d.add(rocket_.onPad);
    d.add(tick_);
    d.add(clockRemainder_);
    d.add(sliceLeft_);
    d.add(sliceOpen_);
    d.add(surroundings_.altitude_m);
    d.add(surroundings_.air.temperature_K);
    d.add(surroundings_.air.pressure_Pa);
    d.add(surroundings_.air.density_kgpm3);
    d.add(surroundings_.air.speedOfSound_mps);
    d.add(surroundings_.speed_mps);
    d.add(surroundings_.mach);
    d.add(surroundings_.dynamicPressure_Pa);
    d.add(surroundings_.drag_N);
    d.add(gravityHere_);
    d.add(padUp_);
    d.add(lastRadialSpeed_);
    d.add(lastAltitude_m_);
    d.add(maxAltitude_m_);
    d.add(lastVmState_);
    d.add(finished_);
    d.add(impact_.has_value());
    if (impact_) {
        d.add(impact_->time_s);
        d.add(impact_->speed_mps);
        d.add(impact_->latitude_deg);
        d.add(impact_->longitude_deg);
    }
    const HistoryMark mark = historyMark();
    d.add(mark.samples);
    d.add(mark.events);
    d.add(mark.commandLog);
    d.add(mark.hostInputs);
    return d.value();
}

void Simulation::addEvent(EventKind kind, double time_s, std::string text) {
    history_.addEvent(Event{time_s, kind, std::move(text)});
}

OrbitalElements Simulation::elements() const {
    return osculatingElements(rocket_.position_m, rocket_.velocity_mps, model_.orbitMu(),
                              scenario_.planet.radius_m);
}

Readout Simulation::readout() const {
    return makeReadout(model_.surroundings(rocket_.position_m, rocket_.velocity_mps));
}

Readout Simulation::makeReadout(const Surroundings& air) const {
    Readout r;
    r.time_s = time_s();
    r.position_m = rocket_.position_m;
    r.velocity_mps = rocket_.velocity_mps;
    r.thrustAxis = rocket_.thrustAxis();
    r.commandedRotation_deg = rocket_.commandedRotation_deg;
    r.altitude_m = air.altitude_m;
    r.speed_mps = air.speed_mps;
    r.verticalSpeed_mps =
        glm::dot(rocket_.position_m, rocket_.velocity_mps) / glm::length(rocket_.position_m);
    r.mass_kg = mass_kg();
    r.propellant_kg = rocket_.propellant_kg;
    r.thrust_N = rocket_.thrust_N;
    const OrbitalElements orbit = shapeElements(rocket_.position_m, rocket_.velocity_mps,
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
        glm::length(r.thrustAxis * rocket_.thrust_N + air.drag_N) / r.mass_kg;
    return r;
}

} // namespace ofs
