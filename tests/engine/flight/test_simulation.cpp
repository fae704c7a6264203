// SPDX-License-Identifier: GPL-3.0-or-later
// The simulation loop: the tick's five steps, the pad, the clock, the
// events, the history and determinism.
#include "engine/flight/simulation.h"
#include "engine_test_support.h"
#include "vm/memory_map.h"

#include <QTest>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <type_traits>

using namespace ofs;
using test::assembleOrDie;
using test::preset;
using test::sameBits;

namespace {

// Lights the engine at 1 s with `thrust` MN, then loops forever.
std::string igniteAt1s(const char* thrust) {
    return std::string(R"(
        set r0, TM_TIMESTAMP
        fset f1, 1000.0
wait:   fld f0, r0
        fcmp f0, f1
        jc wait
        set r2, CMD_THRUST
        fset f2, )") +
           thrust + R"(
        cmd r2, f2
spin:   jmp spin
)";
}

bool hasEvent(const Simulation& sim, EventKind kind) {
    for (const Event& e : sim.history().events())
        if (e.kind == kind) return true;
    return false;
}

const Event* findEvent(const Simulation& sim, EventKind kind) {
    for (const Event& e : sim.history().events())
        if (e.kind == kind) return &e;
    return nullptr;
}

// Readout is all doubles, without padding: equal bytes are equal bits.
bool sameReadout(const Readout& a, const Readout& b) {
    return std::memcmp(&a, &b, sizeof(Readout)) == 0;
}

constexpr std::uint32_t kThrust = static_cast<std::uint32_t>(vm::CommandCode::CMD_THRUST);
constexpr std::uint32_t kRotX = static_cast<std::uint32_t>(vm::CommandCode::CMD_ROT_X);
constexpr std::uint32_t kRotZ = static_cast<std::uint32_t>(vm::CommandCode::CMD_ROT_Z);

// Four one-instruction lines then halt; at 500 Hz (two instructions a tick) the third line,
// `set r2, 3`, is the first instruction of the second tick's slice.
constexpr const char* kFourSets = R"(
    set r0, 1
    set r1, 2
    set r2, 3
    set r3, 4
    halt
)";

Scenario twoInstructionsATick() {
    Scenario s = preset("earth");
    s.clock_Hz = 500;
    return s;
}

std::vector<std::uint8_t> telemetryBlock(const Simulation& sim) {
    const auto memory = sim.machine().memory();
    return {memory.begin() + vm::kTelemetryBase, memory.end()};
}

// A manual flight: full thrust at once, then a pitch and a roll while climbing.
void flyByHand(Simulation& sim) {
    QVERIFY(sim.offerCommand(kThrust, 0.5));
    sim.run(250);
    QVERIFY(sim.offerCommand(kRotX, -2.0));
    sim.run(125);
    QVERIFY(sim.offerCommand(kRotZ, 3.0));
    QVERIFY(sim.offerCommand(kRotX, -1.5));
    sim.run(2000);
}

// Changes one leaf of a state (a number, a flag, a vector, an optional) to another value.
template <typename T>
void perturb(T& value) {
    if constexpr (std::is_same_v<T, bool>) {
        value = !value;
    } else if constexpr (std::is_enum_v<T>) {
        value = static_cast<T>(static_cast<std::underlying_type_t<T>>(value) + 1);
    } else if constexpr (std::is_arithmetic_v<T>) {
        value = static_cast<T>(value + 1);
    } else if constexpr (std::is_same_v<T, glm::dvec3>) {
        value.z += 1.0;
    } else if constexpr (std::is_same_v<T, glm::dquat>) {
        value.z += 0.5;
    } else if constexpr (requires { value.has_value(); }) {
        if (value)
            value.reset();
        else
            value.emplace();
    } else {
        value.back() = static_cast<std::remove_reference_t<decltype(value.back())>>(
            value.back() + 1); // std::array: the last element
    }
}

// Calls `f` with each leaf of a state struct, through its field list
// (engine/flight/flight_state.h).
template <typename T, typename F>
void forEachLeaf(T& value, F& f) {
    if constexpr (HasFields<T>)
        visitFields(value, [&f](auto& field) { forEachLeaf(field, f); });
    else
        f(value);
}

// The digest of `state` restored into a new flight of `source`'s scenario, its history taken
// from `source`.
std::uint64_t digestOf(const Simulation& source, const FlightState& state) {
    Simulation sim(source.scenario(), state.program);
    sim.restore(state, &source);
    return sim.digest();
}

// How many leaves `pick` reaches in a state, and each changed in turn: every change must move
// the digest. A leaf the digest did not read would leave it equal.
template <typename Pick>
void checkEveryLeafMovesTheDigest(const Simulation& source, const FlightState& base, Pick pick) {
    const std::uint64_t digest = digestOf(source, base);
    FlightState copy = base;
    int leaves = 0;
    auto count = [&leaves](auto&) { ++leaves; };
    forEachLeaf(pick(copy), count);
    QVERIFY(leaves > 0);
    for (int i = 0; i < leaves; ++i) {
        FlightState changed = base;
        int k = 0;
        auto change = [&](auto& leaf) {
            if (k++ == i) perturb(leaf);
        };
        forEachLeaf(pick(changed), change);
        if (digestOf(source, changed) == digest)
            QFAIL(qPrintable(
                QStringLiteral("leaf %1 of %2 is not in the digest").arg(i).arg(leaves)));
    }
}

// Bullet's whole pipeline for every substep while it lives (setFullBulletPipeline), whatever
// a check in between returns by.
struct FullBulletPipeline {
    FullBulletPipeline() { setFullBulletPipeline(true); }
    ~FullBulletPipeline() { setFullBulletPipeline(false); }
    FullBulletPipeline(const FullBulletPipeline&) = delete;
    FullBulletPipeline& operator=(const FullBulletPipeline&) = delete;
};

bool sameRocketBits(const RocketState& a, const RocketState& b) {
    for (int i = 0; i < 3; ++i)
        if (!sameBits(a.position_m[i], b.position_m[i]) ||
            !sameBits(a.velocity_mps[i], b.velocity_mps[i]))
            return false;
    for (int i = 0; i < 4; ++i)
        if (!sameBits(a.orientation[i], b.orientation[i])) return false;
    return sameBits(a.propellant_kg, b.propellant_kg) && sameBits(a.thrust_N, b.thrust_N);
}

// Flies `scenario` with `program` twice, tick by tick: once as always (a lone body skips
// Bullet's collision detection) and once through Bullet's whole pipeline. The rocket's bits
// must agree after every tick, and the digest (every leaf of the state, the angular velocity
// and the spent stages with them) every simulated second and at the end.
void flyBothPipelines(const Scenario& scenario, const std::shared_ptr<const vm::Program>& program,
                      int ticks) {
    Simulation light(scenario, program);
    Simulation full(scenario, program);
    for (int i = 0; i < ticks; ++i) {
        const TickStatus status = light.tick();
        {
            const FullBulletPipeline whole;
            QCOMPARE(full.tick(), status);
        }
        if (!sameRocketBits(light.rocket(), full.rocket()))
            QFAIL(qPrintable(QStringLiteral("the rocket differs after tick %1").arg(i + 1)));
        if ((i + 1) % 250 == 0 || i + 1 == ticks || status != TickStatus::Done)
            QCOMPARE(light.digest(), full.digest());
        if (status != TickStatus::Done) break;
    }
    QCOMPARE(light.tickCount(), full.tickCount());
}

} // namespace

class TestSimulation : public QObject {
    Q_OBJECT
private slots:
    void theRocketRestsOnThePadWithoutDrifting() {
        Simulation sim(preset("earth"), test::haltProgram());
        const double start = sim.readout().altitude_m;
        sim.run(60 * 250);
        QVERIFY(std::abs(sim.readout().altitude_m - start) < 1e-3);
        QCOMPARE(glm::length(sim.rocket().velocity_mps), 0.0);
        QVERIFY(!hasEvent(sim, EventKind::LiftOff));
    }

    void theGroundPointAndTheDownrangeFollowTheRocket() {
        Simulation pad(preset("earth"), test::haltProgram());
        QVERIFY(std::abs(pad.readout().latitude_deg - 30.0) < 1e-9);
        QVERIFY(std::abs(pad.readout().longitude_deg - 30.0) < 1e-9);
        QCOMPARE(pad.readout().downrange_m, 0.0);
        // In the 400 km orbit the ground point runs at v·R/r along the equator.
        Simulation orbit(preset("leo-400"), test::haltProgram());
        orbit.run(100 * 250);
        const Readout r = orbit.readout();
        const double expected = 7672.6 * 100.0 * 6371.0 / 6771.0;
        QVERIFY(std::abs(r.downrange_m - expected) < 100.0);
        QVERIFY(std::abs(r.latitude_deg) < 1e-9);
        QVERIFY(r.longitude_deg > 0.0); // prograde is east
    }

    void thrustBelowTheWeightLeavesItOnThePad() {
        // 0.05 MN against a weight of about 0.098 MN.
        Simulation sim(preset("earth"), assembleOrDie(igniteAt1s("0.05")));
        const double start = sim.readout().altitude_m;
        sim.run(60 * 250);
        QVERIFY(std::abs(sim.readout().altitude_m - start) < 1e-3);
        QVERIFY(hasEvent(sim, EventKind::Ignition));
        QVERIFY(!hasEvent(sim, EventKind::LiftOff));
        QVERIFY(sim.rocket().propellant_kg < 9000.0); // the engine burns all the same
    }

    void itLiftsOffWhenTheThrustExceedsTheWeight() {
        Simulation sim(preset("earth"), assembleOrDie(igniteAt1s("0.3")));
        sim.run(5 * 250);
        const Event* liftOff = findEvent(sim, EventKind::LiftOff);
        QVERIFY(liftOff);
        QCOMPARE(liftOff->time_s, 1.0);
        QVERIFY(sim.readout().altitude_m > 100.0);
        QVERIFY(sim.readout().verticalSpeed_mps > 0.0);
    }

    void theRocketStandsOnItsPadPointingUp() {
        Simulation sim(preset("earth"), test::haltProgram());
        const glm::dvec3 up = glm::normalize(sim.rocket().position_m);
        QVERIFY(glm::length(sim.rocket().thrustAxis() - up) < 1e-12);
        QVERIFY(std::abs(sim.readout().altitude_m) < 1e-6);
    }

    void eachTickRunsClockOver250Instructions() {
        Simulation sim(preset("earth"), assembleOrDie("loop: jmp loop\n"));
        sim.tick();
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{400});
        sim.run(249);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{100000});
    }

    void theClockRemainderIsCarried() {
        Scenario s = preset("earth");
        s.clock_Hz = 1001; // 4.004 instructions a tick
        Simulation sim(s, assembleOrDie("loop: jmp loop\n"));
        sim.run(250);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{1001});
        sim.run(2500);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{11011});
    }

    void telemetryIsWrittenBeforeTheVmsSlice() {
        // The program copies the timestamp it sees into f-registers, one per tick.
        Scenario s = preset("earth");
        s.clock_Hz = 500; // 2 instructions per tick
        Simulation sim(s, assembleOrDie(R"(
            set r0, TM_TIMESTAMP
            fld f0, r0
            fld f1, r0
            nop: jmp nop
        )"));
        sim.tick();
        QCOMPARE(sim.machine().registers().f[0], 0.0);
        sim.tick();
        QCOMPARE(sim.machine().registers().f[1], 4.0); // ms: written before the second slice
    }

    void theBusDeliversOneCommandPerTick() {
        Simulation sim(preset("earth"), assembleOrDie(R"(
            set r1, 2
            fset f1, 1.0
            cmd r1, f1
            cmd r1, f1
            cmd r1, f1
            halt
        )"));
        sim.tick();
        QCOMPARE(sim.bus().log().size(), std::size_t{1});
        QCOMPARE(sim.bus().queued(), std::size_t{2});
        sim.run(2);
        QCOMPARE(sim.bus().log().size(), std::size_t{3});
        QCOMPARE(sim.bus().log()[2].time_s, 0.008);
        QCOMPARE(sim.rocket().commandedRotation_deg.x, 3.0);
    }

    void aFullBusStallsTheVmAndLosesNothing() {
        // 100 commands as fast as the VM can: the queue fills at 64, the VM waits, all arrive.
        Simulation sim(preset("earth"), assembleOrDie(R"(
            set r1, CMD_ROT_Z
            fset f1, 1.0
            set r2, 100
            set r3, 1
            set r4, 0
loop:       cmd r1, f1
            sub r2, r3
            cmp r2, r4
            jnz loop
            halt
        )"));
        sim.tick();
        QCOMPARE(sim.bus().queued(), std::size_t{64 - 1});
        QVERIFY(sim.machine().state() == vm::MachineState::Ready); // stalled, not faulted
        sim.run(200);
        QCOMPARE(sim.bus().log().size(), std::size_t{100});
        QCOMPARE(sim.rocket().commandedRotation_deg.z, 100.0);
        QVERIFY(sim.machine().state() == vm::MachineState::Halted);
    }

    void rotationCommandsTurnTheThrustAxisInTelemetry() {
        Simulation sim(preset("earth"), assembleOrDie(R"(
            set r1, CMD_GYRO_Y
            fset f1, 90.0
            cmd r1, f1
            halt
        )"));
        const glm::dvec3 before = sim.rocket().thrustAxis();
        sim.run(2);
        const glm::dvec3 after = sim.rocket().thrustAxis();
        // About +Y by 90°: (x, y, z) -> (z, y, -x).
        QVERIFY(glm::length(after - glm::dvec3(before.z, before.y, -before.x)) < 1e-12);
        QCOMPARE(
            sim.machine().readDouble(static_cast<std::uint32_t>(vm::TelemetryAddress::TM_ROT_Y)),
            90.0);
        QCOMPARE(
            sim.machine().readDouble(static_cast<std::uint32_t>(vm::TelemetryAddress::TM_DIR_X)),
            after.x);
    }

    void theEngineStopsWhenThePropellantRunsOut() {
        Scenario s = preset("earth");
        s.rocket.stages[0].propellant_kg = 500.0;
        Simulation sim(s, assembleOrDie(igniteAt1s("0.5")));
        sim.run(60 * 250);
        QVERIFY(hasEvent(sim, EventKind::PropellantExhausted));
        QCOMPARE(sim.rocket().propellant_kg, 0.0);
        QCOMPARE(sim.rocket().thrust_N, 0.0);
        QCOMPARE(sim.mass_kg(), 1000.0);
    }

    void anImpactEndsTheFlight() {
        Scenario s = preset("earth");
        s.rocket.stages[0].propellant_kg = 500.0;
        Simulation sim(s, assembleOrDie(igniteAt1s("0.5")));
        sim.run(3600 * 250);
        QVERIFY(sim.finished());
        QVERIFY(sim.impact().has_value());
        QVERIFY(sim.impact()->speed_mps > 10.0);
        QVERIFY(std::abs(sim.impact()->latitude_deg - 30.0) < 0.1);
        QCOMPARE(sim.tick(), TickStatus::Finished);
        const std::uint64_t ticks = sim.tickCount();
        sim.run(100);
        QCOMPARE(sim.tickCount(), ticks);
        QCOMPARE(sim.history().events().back().kind, EventKind::Impact);
    }

    void aFlightRecordsItsEventsInOrder() {
        Scenario s = preset("earth");
        s.rocket.stages[0].propellant_kg = 1500.0;
        Simulation sim(s, assembleOrDie(std::string(R"(
            set r0, TM_ALTITUDE
            set r2, CMD_THRUST
            fset f2, 0.3
            cmd r2, f2
            fset f1, 5.0
climb:      fld f0, r0
            fcmp f0, f1
            jc climb
            fset f2, 0.0
            cmd r2, f2
            halt
        )")));
        sim.run(3600 * 250);
        std::vector<EventKind> kinds;
        for (const Event& e : sim.history().events())
            kinds.push_back(e.kind);
        const std::vector<EventKind> expected{EventKind::Ignition, EventKind::LiftOff,
                                              EventKind::VmHalt,   EventKind::EngineCutOff,
                                              EventKind::Apogee,   EventKind::Impact};
        QVERIFY(kinds == expected);
    }

    void aVmFaultIsAnEventAndTheRocketFliesOn() {
        Simulation sim(preset("earth"), assembleOrDie(R"(
            set r0, 1
            set r1, 0
            div r0, r1
        )"));
        sim.run(10);
        const Event* fault = findEvent(sim, EventKind::VmFault);
        QVERIFY(fault);
        QVERIFY2(fault->text.find("line 4") != std::string::npos, fault->text.c_str());
        QVERIFY(!sim.finished());
        QCOMPARE(sim.tickCount(), std::uint64_t{10});
    }

    void theRecorderKeepsTenSamplesASecond() {
        Simulation sim(preset("earth"), test::haltProgram());
        sim.run(250 * 3);
        QCOMPARE(sim.history().samples().size(), std::size_t{30});
        QCOMPARE(sim.history().samples()[10].time_s, 1.0);
    }

    void theSameProgramAndScenarioGiveBitIdenticalTelemetry() {
        const auto program = assembleOrDie(test::readSourceFile("programs/ballistic.asm"));
        Simulation a(preset("earth"), program);
        Simulation b(preset("earth"), program);
        a.run(300 * 250);
        b.run(300 * 250);
        QCOMPARE(a.history().samples().size(), b.history().samples().size());
        for (std::size_t i = 0; i < a.history().samples().size(); ++i)
            QVERIFY(sameReadout(a.history().samples()[i], b.history().samples()[i]));
        QVERIFY(std::memcmp(a.machine().memory().data(), b.machine().memory().data(), 65536) == 0);
    }

    void oneTickAtATimeAndTenThousandAtOnceAgreeBitForBit() {
        const auto program = assembleOrDie(test::readSourceFile("programs/ballistic.asm"));
        Simulation single(preset("earth"), program);
        Simulation warped(preset("earth"), program);
        for (int i = 0; i < 50000; ++i)
            single.tick();
        for (int i = 0; i < 5; ++i)
            warped.run(10000);
        QCOMPARE(single.tickCount(), warped.tickCount());
        const Readout a = single.readout();
        const Readout b = warped.readout();
        QVERIFY(std::memcmp(&a, &b, sizeof a) == 0);
        QVERIFY(single.machine().registers() == warped.machine().registers());
    }

    void aCopyFliesOnExactlyAsTheOriginal() {
        const auto program = assembleOrDie(test::readSourceFile("programs/ballistic.asm"));
        Simulation original(preset("earth"), program);
        original.run(20 * 250);
        Simulation copy = original;
        original.run(40 * 250);
        copy.run(40 * 250);
        const Readout a = original.readout();
        const Readout b = copy.readout();
        QVERIFY(std::memcmp(&a, &b, sizeof a) == 0);
        QCOMPARE(copy.bus().log().size(), original.bus().log().size());
    }

    void aForkLeavesTheHistoryBehind() {
        Simulation sim(preset("earth"), test::haltProgram());
        sim.run(250);
        const Simulation fork = sim.fork();
        QVERIFY(fork.history().samples().empty());
        QCOMPARE(fork.tickCount(), sim.tickCount());
        QVERIFY(!sim.history().samples().empty());
    }

    void stepInstructionWalksThroughOneSlice() {
        Simulation sim(preset("earth"), assembleOrDie("loop: jmp loop\n"));
        QCOMPARE(sim.stepInstruction(), TickStatus::MidTick);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{1});
        QCOMPARE(sim.tickCount(), std::uint64_t{0});
        for (int i = 1; i < 399; ++i)
            sim.stepInstruction();
        QCOMPARE(sim.stepInstruction(), TickStatus::Done); // the 400th ends the tick
        QCOMPARE(sim.tickCount(), std::uint64_t{1});
        sim.tick();
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{800});
    }

    void aBreakpointPausesTheTickAndTickResumesIt() {
        const auto program = assembleOrDie(R"(
            set r0, 0
            set r1, 1
loop:       add r0, r1
            jmp loop
        )");
        Simulation sim(preset("earth"), program);
        sim.machine().setBreakpoint(*program->addressOfLine(4));
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QVERIFY(sim.midTick());
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{2});
        sim.machine().clearBreakpoints();
        QCOMPARE(sim.tick(), TickStatus::Done);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{400});
    }

    void aHostCommandIsDeliveredAndLoggedLikeTheProgramsCommands() {
        Simulation sim(preset("earth"), test::haltProgram());
        QVERIFY(sim.offerCommand(kThrust, 0.3));
        QCOMPARE(sim.bus().queued(), std::size_t{1});
        sim.tick();
        QCOMPARE(sim.bus().log().size(), std::size_t{1});
        QCOMPARE(sim.bus().log()[0].text,
                 std::string("0.000s: change of the thrust magnitude: 0.300000 MN"));
        QCOMPARE(sim.rocket().thrust_N, 0.3 * kNewtonsPerMN);
        QVERIFY(hasEvent(sim, EventKind::Ignition));
    }

    void hostCommandsAreDeliveredOnePerTickInOrder() {
        Simulation sim(preset("earth"), test::haltProgram());
        QVERIFY(sim.offerCommand(kRotX, 1.0));
        QVERIFY(sim.offerCommand(kRotZ, 2.0));
        QVERIFY(sim.offerCommand(kThrust, 0.1));
        sim.tick();
        QCOMPARE(sim.bus().log().size(), std::size_t{1});
        sim.run(2);
        const auto& log = sim.bus().log();
        QCOMPARE(log.size(), std::size_t{3});
        QCOMPARE(log[0].code, kRotX);
        QCOMPARE(log[1].code, kRotZ);
        QCOMPARE(log[2].code, kThrust);
        QCOMPARE(log[1].time_s, 0.004);
        QCOMPARE(log[2].time_s, 0.008);
    }

    void aHostCommandQueuesAheadOfTheNextSlicesCommands() {
        // The program puts a roll on the bus in its first slice; the host's pitch, offered
        // before that tick, is already queued, so it goes first.
        Simulation sim(preset("earth"), assembleOrDie(R"(
            set r1, CMD_ROT_Z
            fset f1, 1.0
            cmd r1, f1
            halt
        )"));
        QVERIFY(sim.offerCommand(kRotX, 1.0));
        sim.run(2);
        QCOMPARE(sim.bus().log().size(), std::size_t{2});
        QCOMPARE(sim.bus().log()[0].code, kRotX);
        QCOMPARE(sim.bus().log()[1].code, kRotZ);
    }

    void offerCommandRefusesWhenTheQueueIsFull() {
        Simulation sim(preset("earth"), test::haltProgram());
        for (std::size_t i = 0; i < Bus::kQueueCapacity; ++i)
            QVERIFY(sim.offerCommand(kRotX, 1.0));
        QVERIFY(!sim.offerCommand(kRotX, 1.0));
        QCOMPARE(sim.hostInputs().size(), Bus::kQueueCapacity); // the refused one is not kept
        sim.tick();
        QVERIFY(sim.offerCommand(kRotX, 1.0)); // one delivered, one place free
    }

    void offerCommandRefusesWhileTheVmIsStoppedInsideATick() {
        Simulation sim(preset("earth"), assembleOrDie(kFourSets));
        sim.machine().setBreakpoint(0);
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QVERIFY(!sim.offerCommand(kThrust, 0.3));
        QVERIFY(sim.hostInputs().empty());
        QCOMPARE(sim.tick(), TickStatus::Done);
        QVERIFY(sim.offerCommand(kThrust, 0.3));
    }

    void hostInputsKeepTheTickAtWhichEachWasOffered() {
        Simulation sim(preset("earth"), test::haltProgram());
        QVERIFY(sim.offerCommand(kThrust, 0.5));
        sim.run(10);
        QVERIFY(sim.offerCommand(kRotX, -2.0));
        const auto& inputs = sim.hostInputs();
        QCOMPARE(inputs.size(), std::size_t{2});
        QCOMPARE(inputs[0].tick, std::uint64_t{0});
        QCOMPARE(inputs[0].code, kThrust);
        QCOMPARE(inputs[0].value, 0.5);
        QCOMPARE(inputs[1].tick, std::uint64_t{10});
        QCOMPARE(inputs[1].code, kRotX);
        QCOMPARE(inputs[1].value, -2.0);
    }

    void theSameHostInputsAtTheSameTicksGiveBitIdenticalTelemetry() {
        Simulation flown(preset("earth"), test::haltProgram());
        flyByHand(flown);
        // A replay: the recorded inputs offered again at their ticks.
        Simulation replay(preset("earth"), test::haltProgram());
        for (const HostInput& input : flown.hostInputs()) {
            replay.run(input.tick - replay.tickCount());
            QVERIFY(replay.offerCommand(input.code, input.value));
        }
        replay.run(flown.tickCount() - replay.tickCount());
        QVERIFY(flown.readout().altitude_m > 1000.0); // it did fly
        QCOMPARE(replay.history().samples().size(), flown.history().samples().size());
        for (std::size_t i = 0; i < flown.history().samples().size(); ++i)
            QVERIFY(sameReadout(replay.history().samples()[i], flown.history().samples()[i]));
        QVERIFY(telemetryBlock(replay) == telemetryBlock(flown));
        QCOMPARE(replay.bus().log().size(), flown.bus().log().size());
    }

    void aBreakpointOnTheFirstInstructionOfASliceStopsTheTick() {
        const auto program = assembleOrDie(kFourSets);
        Simulation sim(twoInstructionsATick(), program);
        sim.machine().setBreakpoint(*program->addressOfLine(4)); // set r2, 3
        QCOMPARE(sim.tick(), TickStatus::Done);
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.machine().registers().pc, *program->addressOfLine(4));
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{2});
        QCOMPARE(sim.machine().registers().r[2], 0u);
    }

    void aBreakpointOnTheVeryFirstInstructionStopsTheFirstTick() {
        Simulation sim(preset("earth"), assembleOrDie("loop: jmp loop\n"));
        sim.machine().setBreakpoint(0);
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{0});
    }

    void resumingFromABreakpointOnTheFirstInstructionMakesProgress() {
        const auto program = assembleOrDie(kFourSets);
        Simulation sim(twoInstructionsATick(), program);
        sim.machine().setBreakpoint(*program->addressOfLine(4));
        sim.tick();
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.tick(), TickStatus::Done); // the breakpoint is still set
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{4});
        QCOMPARE(sim.machine().registers().r[2], 3u);
        QCOMPARE(sim.machine().registers().r[3], 4u);
    }

    void aBreakpointStopsEachTimeTheVmComesBackToIt() {
        Scenario s = preset("earth");
        s.clock_Hz = 250; // one instruction a tick: every instruction starts a slice
        Simulation sim(s, assembleOrDie("loop: jmp loop\n"));
        sim.machine().setBreakpoint(0);
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.tick(), TickStatus::Done);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{1});
        QCOMPARE(sim.tick(), TickStatus::MidTick); // back at the loop's head: stops again
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{1});
    }

    void aTickAfterASingleStepRunsOnOverTheBreakpointItReached() {
        const auto program = assembleOrDie(kFourSets);
        Simulation sim(twoInstructionsATick(), program);
        sim.machine().setBreakpoint(*program->addressOfLine(4));
        sim.stepInstruction();
        QCOMPARE(sim.stepInstruction(), TickStatus::Done); // the slice is spent on the breakpoint
        QCOMPARE(sim.tick(), TickStatus::Done);            // the step was the stop
        QCOMPARE(sim.machine().registers().r[2], 3u);
    }

    void aSingleStepExecutesTheInstructionUnderABreakpoint() {
        Simulation sim(preset("earth"), assembleOrDie(kFourSets));
        sim.machine().setBreakpoint(0);
        QCOMPARE(sim.stepInstruction(), TickStatus::MidTick);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{1});
        QCOMPARE(sim.machine().registers().r[0], 1u);
    }

    void theTelemetryBlockReadsTheStartingStateBeforeTheFirstTick() {
        Simulation sim(preset("leo-400"), assembleOrDie("loop: jmp loop\n"));
        const auto at = [&](vm::TelemetryAddress a) {
            return sim.machine().readDouble(static_cast<std::uint32_t>(a));
        };
        QVERIFY(std::abs(at(vm::TelemetryAddress::TM_ALTITUDE) - 400.0) < 0.1);
        QCOMPARE(at(vm::TelemetryAddress::TM_MASS), sim.mass_kg() / kKgPerTonne);
        QVERIFY(at(vm::TelemetryAddress::TM_SPEED) > 7.0);
        // The very block the first tick writes before its slice.
        const std::vector<std::uint8_t> before = telemetryBlock(sim);
        sim.machine().setBreakpoint(0);
        QCOMPARE(sim.tick(), TickStatus::MidTick); // step (1) done, nothing executed
        QVERIFY(telemetryBlock(sim) == before);
    }

    void theTelemetryAtTheStartIsNotARecordedSample() {
        Simulation sim(preset("earth"), test::haltProgram());
        QVERIFY(sim.history().samples().empty());
        sim.tick();
        QCOMPARE(sim.history().samples().size(), std::size_t{1});
    }

    void lastStopSaysABreakpointStoppedTheTick() {
        const auto program = assembleOrDie(kFourSets);
        Simulation sim(preset("earth"), program);
        sim.machine().setBreakpoint(*program->addressOfLine(3));
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.lastStop().reason, vm::StopReason::Breakpoint);
    }

    void lastStopSaysAWatchpointStoppedTheTickAndWhere() {
        const auto program = assembleOrDie(R"(
            set r0, 258
            set r1, 7
            st r0, r1
            set r2, 1
            halt
        )");
        Simulation sim(preset("earth"), program);
        sim.machine().addWatchpoint({256, 264});
        // A breakpoint on the next line too: the reason is what stopped the VM, not the PC's line.
        sim.machine().setBreakpoint(*program->addressOfLine(5));
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.lastStop().reason, vm::StopReason::Watchpoint);
        QCOMPARE(sim.lastStop().watchAddress, 258u);
        QCOMPARE(sim.machine().registers().pc, *program->addressOfLine(5));
    }

    void lastStopOfASingleStepIsItsBudget() {
        Simulation sim(preset("earth"), assembleOrDie("loop: jmp loop\n"));
        QCOMPARE(sim.stepInstruction(), TickStatus::MidTick);
        QCOMPARE(sim.lastStop().reason, vm::StopReason::Budget);
        QCOMPARE(sim.lastStop().executed, std::uint64_t{1});
    }

    void theElementsAreThoseOfTheCurrentState() {
        Simulation sim(preset("leo-400"), test::haltProgram());
        const OrbitalElements e = sim.elements();
        QVERIFY(std::abs(e.semiMajorAxis_m - 6771e3) < 10.0);
        QVERIFY(std::abs(e.period_s - 5544.9) < 0.1);
        QVERIFY(e.timeToApoapsis_s >= 0.0 && e.timeToApoapsis_s < e.period_s);
    }

    void aScenarioMayStartInOrbit() {
        Simulation sim(preset("leo-400"), test::haltProgram());
        QVERIFY(!sim.rocket().onPad);
        sim.run(1000 * 250);
        QVERIFY(!sim.finished());
        QVERIFY(std::abs(sim.readout().altitude_m - 400e3) < 100.0);
    }

    void theDigestSeesEveryFieldOfTheLoopState() {
        Simulation sim(preset("earth"), assembleOrDie(igniteAt1s("0.4")));
        sim.run(5 * 250);
        const FlightState state = sim.state();
        QCOMPARE(digestOf(sim, state), sim.digest());
        checkEveryLeafMovesTheDigest(sim, state,
                                     [](FlightState& s) -> LoopState& { return s.loop; });
        // A flight that has hit the ground: the impact's own fields.
        Simulation fallen(preset("earth"), assembleOrDie(igniteAt1s("0.4")));
        FlightState impacted = fallen.state();
        impacted.loop.impact = Impact{1.0, 2.0, 3.0, 4.0};
        checkEveryLeafMovesTheDigest(fallen, impacted,
                                     [](FlightState& s) -> Impact& { return *s.loop.impact; });
    }

    void theDigestSeesTheMachinesRegistersAndFault() {
        Simulation sim(preset("earth"), assembleOrDie(igniteAt1s("0.4")));
        sim.run(300);
        const FlightState state = sim.state();
        checkEveryLeafMovesTheDigest(
            sim, state, [](FlightState& s) -> vm::Registers& { return s.machine.registers; });
        checkEveryLeafMovesTheDigest(sim, state,
                                     [](FlightState& s) -> vm::Fault& { return s.machine.fault; });
    }

    void theDigestLeavesOutWhereTheHostSawTheVmStop() {
        Simulation sim(preset("earth"), assembleOrDie(igniteAt1s("0.4")));
        sim.run(300);
        FlightState state = sim.state();
        state.host.resumeFrom = 1234;
        state.host.lastStop.reason = vm::StopReason::Breakpoint;
        QCOMPARE(digestOf(sim, state), sim.digest());
    }

    void aStateRestoredIsTheSameFlight() {
        Simulation sim(preset("earth"), assembleOrDie(igniteAt1s("0.4")));
        sim.run(3 * 250);
        const FlightState state = sim.state();
        Simulation other(preset("earth"), assembleOrDie(igniteAt1s("0.4")));
        other.restore(state, &sim);
        QCOMPARE(other.digest(), sim.digest());
        sim.run(500);
        other.run(500);
        QCOMPARE(other.digest(), sim.digest());
        QVERIFY(sameBits(other.readout().position_m.y, sim.readout().position_m.y));
    }

    // --- Hardening: a state gone non-finite, a history that only counts, a bounded log -------

    void aStateNoLongerFiniteEndsTheFlightSayingWhy() {
        // A NaN position flew on for ever, printing "-nan km".
        Simulation sim(preset("leo-400"), test::haltProgram());
        sim.run(10);
        QVERIFY(sim.stateFinite());
        FlightState state = sim.state();
        state.loop.rocket.position_m.x = std::nan("");
        sim.restore(state, nullptr);
        QVERIFY(!sim.stateFinite());
        QCOMPARE(sim.tick(), TickStatus::Finished);
        QVERIFY(sim.finished() && !sim.impact());
        const Event* e = findEvent(sim, EventKind::StateInvalid);
        QVERIFY(e != nullptr);
        QCOMPARE(e->text, std::string("the flight's state is no longer finite (position, "
                                      "velocity): the simulation stops"));
        QCOMPARE(e->time_s, ticksToSeconds(11));
        QCOMPARE(eventKindName(EventKind::StateInvalid), std::string_view("state-invalid"));
        const std::size_t events = sim.history().events().size();
        QCOMPARE(sim.tick(), TickStatus::Finished);
        QCOMPARE(sim.history().events().size(), events); // nothing more happens
    }

    void anInfiniteMassIsCaughtToo() {
        Simulation sim(preset("leo-400"), test::haltProgram());
        FlightState state = sim.state();
        state.loop.rocket.propellant_kg = std::numeric_limits<double>::infinity();
        sim.restore(state, nullptr);
        QCOMPARE(sim.tick(), TickStatus::Finished);
        QCOMPARE(findEvent(sim, EventKind::StateInvalid)->text,
                 std::string("the flight's state is no longer finite (mass): the simulation "
                             "stops"));
    }

    void aHistoryThatOnlyCountsItsSamplesIsTheSameFlight() {
        // A long headless flight kept a readout every 0.1 s it never read: 129 MB at 10 hours.
        auto program = assembleOrDie(igniteAt1s("0.3"));
        Simulation kept(preset("earth"), program), counted(preset("earth"), program);
        counted.keepHistorySamples(false);
        kept.run(2500);
        counted.run(2500);
        QCOMPARE(counted.digest(), kept.digest());
        QVERIFY(counted.history().samples().empty());
        QCOMPARE(counted.history().sampleCount(), kept.history().samples().size());
        QCOMPARE(counted.history().sampleCount(), std::size_t{100});
        // Time travel marks the count, kept or not.
        const FlightState earlier = kept.state();
        kept.run(100);
        counted.run(100);
        counted.restore(earlier, &kept);
        kept.restore(earlier, &kept);
        QCOMPARE(counted.digest(), kept.digest());
        QCOMPARE(counted.history().sampleCount(), std::size_t{100});
    }

    void theCommandLogKeepsItsFirstEntriesAndCountsTheRest() {
        // A program commanding every tick grew the log without bound.
        constexpr std::uint32_t kCount = Bus::kMaxLoggedCommands + 5;
        Simulation sim(preset("earth"), assembleOrDie(test::commandStream(kCount)));
        QCOMPARE(sim.run(kCount + 3), std::uint64_t{kCount + 3});
        const Bus& bus = sim.bus();
        QCOMPARE(bus.loggedTotal(), std::size_t{kCount + 1});
        QCOMPARE(bus.log().size(), Bus::kMaxLoggedCommands);
        QCOMPARE(bus.logDropped(), std::size_t{6});
        QCOMPARE(bus.log().back().code, kRotX);
        QCOMPARE(bus.lastDelivered()->code, kThrust);
        QCOMPARE(bus.lastDelivered()->time_s, ticksToSeconds(kCount));
        // The digest marks the total, as the history marks do.
        QCOMPARE(sim.historyMark().commandLog, std::size_t{kCount + 1});
    }

    // --- The computer-only scenario: the VM alone, no rocket ---------------------------------

    void computerOnlyTelemetryIsZeroButTheClock() {
        Simulation sim(computerOnlyScenario(), assembleOrDie("loop: jmp loop\n"));
        sim.run(10);
        const vm::Machine& m = sim.machine();
        QCOMPARE(m.readDouble(static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP)),
                 9 * 4.0); // written before the 10th tick's slice
        for (std::uint32_t a = vm::kTelemetryBase; a < vm::kMemorySize; a += 8)
            if (a != static_cast<std::uint32_t>(vm::TelemetryAddress::TM_TIMESTAMP))
                QCOMPARE(m.readDouble(a), 0.0);
        QVERIFY(sim.history().samples().empty()); // nothing to plot without a rocket
    }

    void computerOnlyCommandsAreLoggedOnePerTickAndDropped() {
        Simulation sim(computerOnlyScenario(), assembleOrDie(R"(
            set r0, CMD_THRUST
            fset f0, 0.3
            cmd r0, f0
            cmd r0, f0
            halt
        )"));
        QCOMPARE(sim.tick(), TickStatus::Done); // one command delivered, one still queued
        QCOMPARE(sim.bus().log().size(), std::size_t{1});
        QCOMPARE(sim.bus().log()[0].text,
                 std::string("0.000s: CMD_THRUST: 0.300000 (no rocket: the VM runs alone)"));
        QCOMPARE(sim.rocket().thrust_N, 0.0);
        // The program has halted; the flight ends once its last command is out.
        QCOMPARE(sim.tick(), TickStatus::Finished);
        QCOMPARE(sim.bus().log().size(), std::size_t{2});
        QVERIFY(hasEvent(sim, EventKind::VmHalt));
        QCOMPARE(sim.tick(), TickStatus::Finished);
    }

    void computerOnlyRunsClockOver250InstructionsATick() {
        Simulation sim(computerOnlyScenario(1000), assembleOrDie("loop: jmp loop\n"));
        sim.run(3);
        QCOMPARE(sim.machine().instructionCount(), std::uint64_t{12});
    }

    void computerOnlyStopsAtBreakpointsLikeAFlight() {
        auto program = assembleOrDie("set r0, 1\nset r1, 2\nloop: jmp loop\n");
        Simulation sim(computerOnlyScenario(), program);
        sim.machine().setBreakpoint(*program->addressOfLine(2));
        QCOMPARE(sim.tick(), TickStatus::MidTick);
        QCOMPARE(sim.machine().registers().pc, *program->addressOfLine(2));
        QCOMPARE(sim.tick(), TickStatus::Done);
    }

    void computerOnlyIsDeterministic() {
        auto program = assembleOrDie(igniteAt1s("0.3"));
        Simulation a(computerOnlyScenario(), program), b(computerOnlyScenario(), program);
        a.run(700);
        for (int i = 0; i < 7; ++i)
            b.run(100);
        QCOMPARE(a.digest(), b.digest());
    }

    // The light substep of a lone body (no collision detection) against Bullet's whole
    // pipeline: the same bits, in an ascent to orbit, a tumble in orbit with the gyroscopic
    // term, an ascent turning under torques and a staged flight (joined, then the upper stage
    // alone beside the spent one falling).
    void aLoneBodyStepsToTheSameBitsAsBulletsWholePipeline() {
        flyBothPipelines(preset("earth"), test::assembleProgramFile("programs/leo.asm"), 75000);
    }

    void aTumbleInOrbitStepsToTheSameBitsAsBulletsWholePipeline() {
        const Scenario scenario = parseScenario(
            R"({"preset": "leo-400", "attitude": "dynamic", "rocket": {"rcs_torque_nm": 100}})",
            "test.json", test::presetDir());
        flyBothPipelines(scenario, assembleOrDie(R"(
        set r0, CMD_GYRO_X
        fset f0, 100.0
        cmd r0, f0
        set r0, CMD_GYRO_Z
        fset f0, -30.0
        cmd r0, f0
spin:   jmp spin
)"),
                         10000);
    }

    void aTurningAscentStepsToTheSameBitsAsBulletsWholePipeline() {
        const Scenario scenario = parseScenario(R"({"preset": "earth", "attitude": "dynamic"})",
                                                "test.json", test::presetDir());
        flyBothPipelines(scenario, test::assembleProgramFile("programs/attitude_hold.asm"), 50000);
    }

    void aStagedFlightStepsToTheSameBitsAsBulletsWholePipeline() {
        flyBothPipelines(preset("earth-2stage"), test::assembleProgramFile("programs/leo2.asm"),
                         50000);
    }
};

QTEST_GUILESS_MAIN(TestSimulation)
#include "test_simulation.moc"
