// SPDX-License-Identifier: GPL-3.0-or-later
// Attitude that obeys torques (scenario "attitude": "dynamic"; engine/physics/attitude_dynamics.h,
// engine/physics/mass_properties.h): commanded flights unchanged, the gimbal's and the reaction
// control's torques against τ/I, the centre of mass as the tank drains, aerodynamic
// (in)stability, attitude_hold.asm through max-Q, angular momentum, determinism and time travel.
#include "engine/flight/timeline.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/attitude_dynamics.h"
#include "engine/physics/mass_properties.h"
#include "engine_test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

using namespace ofs;

namespace {

Scenario scenarioText(const std::string& json) {
    return parseScenario(json, "scenario.json", test::presetDir());
}

// earth-dynamic in a circular orbit at 400 km with no air: torques from the engine and the
// reaction control alone.
Scenario inVacuum() {
    return scenarioText(R"({"preset": "earth-dynamic", "atmosphere": "none",
        "initial_state": {"position_km": [6771.0, 0.0, 0.0], "velocity_kmps": [0.0, 0.0, -7.6726]}})");
}

AttitudeState attitudeOf(const Simulation& sim) {
    return *sim.state().loop.attitude;
}

// The programme attitude_hold.asm flies: theta = 90° min(1, h / 80 km)^0.3 from the local
// vertical toward N x up, N the launch site's local north.
glm::dvec3 programmeDirection(const glm::dvec3& padUp, const glm::dvec3& position_m,
                              double altitude_m) {
    const glm::dvec3 north = glm::normalize(glm::dvec3(0.0, 1.0, 0.0) - padUp.y * padUp);
    const glm::dvec3 up = glm::normalize(position_m);
    const glm::dvec3 ahead = glm::cross(north, up);
    const double x = std::clamp(altitude_m / 80.0e3, 0.0, 1.0);
    const double theta = 0.5 * kPi * (x > 0.0 ? std::pow(x, 0.3) : 0.0);
    return std::cos(theta) * up + std::sin(theta) * ahead;
}

double angleBetween_deg(const glm::dvec3& a, const glm::dvec3& b) {
    return toDegrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// A flight up to 150 s (or its end), and through max-Q (every tick while the dynamic pressure
// is at least half the flight's peak): the largest angle of attack and the largest angle from
// attitude_hold's programme.
struct Sample {
    double time_s, q_Pa, angleOfAttack_deg, programmeError_deg;
};

struct ThroughMaxQ {
    std::vector<Sample> samples; // every tick
    double maxQ_Pa = 0.0;
    double maxQTime_s = 0.0;
    double windowStart_s = -1.0;
    double windowEnd_s = -1.0;
    double maxAngleOfAttack_deg = 0.0;
    double maxProgrammeError_deg = 0.0;
    double turnedOver_s = -1.0; // when the angle of attack first passed 20°
};

ThroughMaxQ flyThroughMaxQ(Simulation& sim) {
    ThroughMaxQ r;
    std::vector<Sample>& samples = r.samples;
    const glm::dvec3 padUp = glm::normalize(sim.rocket().position_m);
    while (!sim.finished() && sim.time_s() < 150.0) {
        sim.tick();
        const Readout now = sim.readout();
        samples.push_back(
            {now.time_s, now.dynamicPressure_Pa,
             angleOfAttack_deg(now.thrustAxis, now.velocity_mps),
             angleBetween_deg(now.thrustAxis,
                              programmeDirection(padUp, now.position_m, now.altitude_m))});
        if (now.dynamicPressure_Pa > r.maxQ_Pa) {
            r.maxQ_Pa = now.dynamicPressure_Pa;
            r.maxQTime_s = now.time_s;
        }
    }
    for (const Sample& s : samples) {
        if (r.turnedOver_s < 0.0 && s.angleOfAttack_deg > 20.0) r.turnedOver_s = s.time_s;
        if (s.q_Pa < 0.5 * r.maxQ_Pa) continue;
        if (r.windowStart_s < 0.0) r.windowStart_s = s.time_s;
        r.windowEnd_s = s.time_s;
        r.maxAngleOfAttack_deg = std::max(r.maxAngleOfAttack_deg, s.angleOfAttack_deg);
        r.maxProgrammeError_deg = std::max(r.maxProgrammeError_deg, s.programmeError_deg);
    }
    return r;
}

// No control: 0.2 MN, a 0.1° kick of the gimbal about body X for a second, then the engine
// straight and the program halted.
std::shared_ptr<const vm::Program> kickOnly() {
    return test::assembleOrDie("        set r0, CMD_THRUST\n"
                               "        fset f0, 0.2\n"
                               "        cmd r0, f0\n"
                               "        set r0, CMD_ROT_X\n"
                               "        fset f0, 0.1\n"
                               "        cmd r0, f0\n"
                               "        set r1, TM_TIMESTAMP\n"
                               "        fset f1, 1000.0\n"
                               "wait:   fld f2, r1\n"
                               "        fcmp f2, f1\n"
                               "        jc wait\n"
                               "        fset f0, 0.0\n"
                               "        cmd r0, f0\n"
                               "        halt\n");
}

// In vacuum with the engine off: the reaction control's torques about X and Y for a second,
// then none for 10 s. How |L| changed (relative, the largest), against the implicit scheme's
// h²Ω²/2 a step summed; how far L turned, and how far ω did (the precession).
struct Spin {
    double rate_radps = 0.0;
    double worst = 0.0;
    double predicted = 0.0;
    double direction_deg = 0.0;
    double precession_deg = 0.0;
};

Spin spinTorqueFree(double torqueX_Nm, double torqueY_Nm) {
    const std::string program = "        set r0, CMD_GYRO_Y\n"
                                "        fset f0, " +
                                std::to_string(torqueY_Nm) +
                                "\n"
                                "        cmd r0, f0\n"
                                "        set r0, CMD_GYRO_X\n"
                                "        fset f0, " +
                                std::to_string(torqueX_Nm) +
                                "\n"
                                "        cmd r0, f0\n"
                                "        set r1, TM_TIMESTAMP\n"
                                "        fset f1, 1000.0\n"
                                "wait:   fld f2, r1\n"
                                "        fcmp f2, f1\n"
                                "        jc wait\n"
                                "        fset f0, 0.0\n"
                                "        cmd r0, f0\n"
                                "        set r0, CMD_GYRO_Y\n"
                                "        cmd r0, f0\n"
                                "        halt\n";
    Simulation sim(inVacuum(), test::assembleOrDie(program));
    sim.run(1000);
    if (glm::length(attitudeOf(sim).rcsTorque_Nm) != 0.0) qFatal("the torque is still on");
    const glm::dvec3 inertia =
        massProperties(sim.scenario().rocket.stages, 0, sim.rocket().propellant_kg).inertia_kgm2;
    const auto momentum = [&] {
        return angularMomentum(sim.rocket().orientation, inertia,
                               attitudeOf(sim).angularVelocity_radps);
    };
    Spin spin;
    const glm::dvec3 start = momentum();
    const glm::dvec3 w0 = attitudeOf(sim).angularVelocity_radps;
    spin.rate_radps = glm::length(w0);
    for (int i = 0; i < 2500; ++i) {
        sim.tick();
        const glm::dvec3 now = momentum();
        const glm::dvec3 w = attitudeOf(sim).angularVelocity_radps;
        const double omega = glm::length(glm::cross(w, now)) / glm::length(now);
        spin.predicted += 0.5 * kTickSeconds * kTickSeconds * omega * omega;
        spin.worst = std::max(spin.worst, std::abs(glm::length(now) / glm::length(start) - 1.0));
        spin.direction_deg = std::max(spin.direction_deg, angleBetween_deg(now, start));
    }
    spin.precession_deg = angleBetween_deg(w0, attitudeOf(sim).angularVelocity_radps);
    return spin;
}

// The same flight under two memory maps: the same ticks, rocket, readout (byte for byte), bus
// log and events; only where the stack lies differs.
bool sameFlight(const Simulation& a, const Simulation& b) {
    const Readout ra = a.readout(), rb = b.readout();
    return a.tickCount() == b.tickCount() && std::memcmp(&ra, &rb, sizeof ra) == 0 &&
           a.rocket().position_m == b.rocket().position_m &&
           a.rocket().velocity_mps == b.rocket().velocity_mps &&
           a.rocket().propellant_kg == b.rocket().propellant_kg &&
           a.bus().loggedTotal() == b.bus().loggedTotal() &&
           a.history().events().size() == b.history().events().size() &&
           a.machine().instructionCount() == b.machine().instructionCount() &&
           a.machine().state() == b.machine().state();
}

} // namespace

class TestAttitude : public QObject {
    Q_OBJECT
private slots:
    // (a) A scenario that does not name the attitude, or names it "commanded", flies as before
    // this mode existed: the digests are those of the build before it (taken with its ofs-cli:
    // `ofs-cli run programs/leo.asm --t-max 200 --record …`, the recording's end digest). Those
    // builds had the telemetry block of the legacy map (sp started at 65232): so flown, the
    // digests are theirs; under this build's map (sp from 64512) the flight is the same one,
    // its rocket and readout bit for bit.
    void commandedFlightsAreUnchanged() {
        const auto leo = test::assembleProgramFile("programs/leo.asm");
        Simulation plain(test::preset("earth"), leo, vm::kLegacyTelemetryBase);
        Simulation named(scenarioText(R"({"attitude": "commanded"})"), leo,
                         vm::kLegacyTelemetryBase);
        plain.run(50000);
        named.run(50000);
        QCOMPARE(plain.digest(), std::uint64_t{0x65f92ebabef65ad3});
        QCOMPARE(named.digest(), plain.digest());
        QVERIFY(!plain.state().loop.attitude.has_value());
        const Readout r = plain.readout();
        QCOMPARE(r.bodyRates_degps, glm::dvec3(0.0));
        Simulation grown(test::preset("earth"), leo);
        grown.run(50000);
        QVERIFY(sameFlight(grown, plain));

        const auto leo2 = test::assembleProgramFile("programs/leo2.asm");
        Simulation staged(test::preset("earth-2stage"), leo2, vm::kLegacyTelemetryBase);
        staged.run(50000);
        QCOMPARE(staged.digest(), std::uint64_t{0x67600275eedd7a4a});
        Simulation stagedGrown(test::preset("earth-2stage"), leo2);
        stagedGrown.run(50000);
        QVERIFY(sameFlight(stagedGrown, staged));
    }

    // (b) In vacuum, the engine steered 2° about body X turns the rocket about body X at
    // α = F sin 2° · h / I: the thrust across the axis times its lever (the engine at the base,
    // the centre of mass h above it) over the transverse moment, from the hand figures of ofs-1
    // full (h = 6 m, I = 120,900 kg·m², below).
    void gimbalTorqueSpinsAtTorqueOverInertia() {
        Simulation sim(inVacuum(), test::assembleOrDie("        set r0, CMD_ROT_X\n"
                                                       "        fset f0, 2.0\n"
                                                       "        cmd r0, f0\n"
                                                       "        set r0, CMD_THRUST\n"
                                                       "        fset f0, 0.5\n"
                                                       "        cmd r0, f0\n"
                                                       "        halt\n"));
        sim.run(1); // the gimbal; the thrust comes with the next tick and acts in its step
        QCOMPARE(attitudeOf(sim).gimbal_deg.x, 2.0);
        sim.run(50); // 0.2 s of thrust
        const double alpha = 0.5e6 * std::sin(toRadians(2.0)) * 6.0 / 120900.0;
        const double predicted_degps = toDegrees(alpha * 0.2);
        const glm::dvec3 rates = sim.readout().bodyRates_degps;
        qInfo("gimbal 2°: body X rate after 0.2 s %.6f deg/s, predicted %.6f (α %.4f rad/s²)",
              rates.x, predicted_degps, alpha);
        QVERIFY(std::abs(rates.x / predicted_degps - 1.0) < 0.01);
        QVERIFY(std::abs(rates.y) < 1e-9 && std::abs(rates.z) < 1e-6 * std::abs(rates.x));
        // The telemetry reads the same, in deg/s.
        const TelemetryBlock block = Bus::telemetryBlock(sim.readout());
        QCOMPARE(block.read(static_cast<std::uint32_t>(vm::TelemetryAddress::TM_RATE_X)), rates.x);
        QVERIFY(sim.bus().log().size() >= 2);
        QVERIFY(sim.bus().log()[0].text.find("engine gimbal about the body X axis: 2.000000 deg") !=
                std::string::npos);
    }

    // (c) The centre of mass as the tank drains, against the hand computation: ofs-1 (1 t dry
    // spread over 12 m, 9 t of propellant in a tank of the whole length) and ofs-2.
    void centreOfMassTravelsAsTheTankDrains() {
        const std::vector<StageSpec> one = test::preset("earth").rocket.stages;
        // Full: both pieces centred at 6 m. I = 1000 (3 · 0.6² + 12²) / 12 + 9000 (same) / 12.
        const MassProperties full = massProperties(one, 0, 9000.0);
        QCOMPARE(full.mass_kg, 10000.0);
        QVERIFY(std::abs(full.centreOfMass_m - 6.0) < 1e-12);
        QVERIFY(std::abs(full.inertia_kgm2.x - 120900.0) < 1e-8);
        QVERIFY(std::abs(full.inertia_kgm2.y - 0.5 * 10000.0 * 0.36) < 1e-9);
        QCOMPARE(full.inertia_kgm2.z, full.inertia_kgm2.x);
        // Half: 4.5 t filling 6 m, centred at 3 m: (1000 · 6 + 4500 · 3) / 5500 = 3.545454… m;
        // I = 1000 (1.08 + 144) / 12 + 1000 (6 - h)² + 4500 (1.08 + 36) / 12 + 4500 (3 - h)².
        const MassProperties half = massProperties(one, 0, 4500.0);
        const double h = 19500.0 / 5500.0;
        QVERIFY(std::abs(half.centreOfMass_m - 3.5454545454545454) < 1e-12);
        const double inertia =
            12090.0 + 1000.0 * (6.0 - h) * (6.0 - h) + 13905.0 + 4500.0 * (3.0 - h) * (3.0 - h);
        QVERIFY(std::abs(half.inertia_kgm2.x - inertia) < 1e-8);
        qInfo("ofs-1: centre of mass 6.000 m full, %.4f m half, %.4f m at a tenth, 6.000 m dry; "
              "I %.0f, %.0f kg·m²",
              half.centreOfMass_m, massProperties(one, 0, 900.0).centreOfMass_m,
              full.inertia_kgm2.x, half.inertia_kgm2.x);
        // Dry: the structure alone, at mid-length.
        const MassProperties dry = massProperties(one, 0, 0.0);
        QVERIFY(std::abs(dry.centreOfMass_m - 6.0) < 1e-12);
        QVERIFY(std::abs(dry.inertia_kgm2.x - 12090.0) < 1e-9);
        // The same as the centre of mass RocketSpec gives a staged stack: ofs-2 full,
        // (4000 · 9 + 36000 · 9.25 + 1200 · 22 + 8000 · 21.9) / 49200 = 11.597561 m.
        const RocketSpec ofs2 = test::preset("earth-2stage").rocket;
        const MassProperties stack = massProperties(ofs2.stages, 0, 36000.0);
        QVERIFY(std::abs(stack.centreOfMass_m - 570600.0 / 49200.0) < 1e-12);
        QVERIFY(std::abs(stack.centreOfMass_m - ofs2.stackCentreOfMass_m(0, 36000.0)) < 1e-12);
        QVERIFY(std::abs(massProperties(ofs2.stages, 0, 9000.0).centreOfMass_m -
                         ofs2.stackCentreOfMass_m(0, 9000.0)) < 1e-12);
        QCOMPARE(stack.length_m, 26.0);
        QCOMPARE(stack.centreOfPressure_m, 0.2 * 26.0);
        QCOMPARE(massProperties(ofs2.stages, 1, 8000.0).length_m, 8.0);
    }

    // (d) With no control after a small kick, the rocket whose centre of pressure lies ahead
    // of its centre of mass (earth-dynamic: 9 m, the centre of mass 2.9 to 6 m) turns away from
    // its flight path through max-Q; with the centre of pressure at 1 m, behind it, it
    // weathervanes into the flight path.
    void unstableTumblesStableWeathervanes() {
        Simulation unstable(test::preset("earth-dynamic"), kickOnly());
        const ThroughMaxQ u = flyThroughMaxQ(unstable);
        Simulation stable(scenarioText(R"({"preset": "earth-dynamic",
                                           "rocket": {"cp_from_base_m": 1.0}})"),
                          kickOnly());
        const ThroughMaxQ s = flyThroughMaxQ(stable);
        qInfo("no control, CP ahead: max-Q %.1f kPa at %.1f s, angle of attack up to %.1f° "
              "(%.1f s to %.1f s), past 20° at %.1f s",
              u.maxQ_Pa / 1000.0, u.maxQTime_s, u.maxAngleOfAttack_deg, u.windowStart_s,
              u.windowEnd_s, u.turnedOver_s);
        qInfo("no control, CP behind: max-Q %.1f kPa at %.1f s, angle of attack up to %.2f° "
              "(%.1f s to %.1f s)",
              s.maxQ_Pa / 1000.0, s.maxQTime_s, s.maxAngleOfAttack_deg, s.windowStart_s,
              s.windowEnd_s);
        QVERIFY(u.maxAngleOfAttack_deg > 20.0);
        QVERIFY(s.maxAngleOfAttack_deg < 2.0);
    }

    // (e) attitude_hold.asm holds the programme within 2° through max-Q on the unstable
    // rocket that (d) shows tumbling without control.
    void attitudeHoldFliesTheProgrammeThroughMaxQ() {
        Simulation sim(test::preset("earth-dynamic"),
                       test::assembleProgramFile("programs/attitude_hold.asm"));
        const ThroughMaxQ r = flyThroughMaxQ(sim);
        qInfo("attitude_hold: max-Q %.1f kPa at %.1f s; through max-Q (%.1f s to %.1f s) the "
              "pitch is within %.3f° of the programme, angle of attack up to %.2f°",
              r.maxQ_Pa / 1000.0, r.maxQTime_s, r.windowStart_s, r.windowEnd_s,
              r.maxProgrammeError_deg, r.maxAngleOfAttack_deg);
        QVERIFY(r.windowEnd_s > r.maxQTime_s);
        QVERIFY(r.maxProgrammeError_deg < 2.0);
        // From the pad to 150 s (the first seconds pitch over from the vertical), and after
        // max-Q, where the thrust falls with the mass and the air no longer helps or hinders.
        double all_deg = 0.0;
        double after_deg = 0.0;
        for (const Sample& s : r.samples) {
            all_deg = std::max(all_deg, s.programmeError_deg);
            if (s.time_s > r.windowEnd_s) after_deg = std::max(after_deg, s.programmeError_deg);
        }
        qInfo("attitude_hold: within %.3f° of the programme from the pad to 150 s, %.3f° after "
              "max-Q",
              all_deg, after_deg);
        QVERIFY(after_deg < 0.5);
        // Four physics substeps a tick: the same flight, near enough.
        Simulation fine(scenarioText(R"({"preset": "earth-dynamic", "substeps_per_tick": 4})"),
                        test::assembleProgramFile("programs/attitude_hold.asm"));
        const ThroughMaxQ f = flyThroughMaxQ(fine);
        qInfo("attitude_hold, 4 substeps: within %.3f° of the programme through max-Q",
              f.maxProgrammeError_deg);
        QVERIFY(f.maxProgrammeError_deg < 2.0);
        // Without control (the kick of (d)), the same rocket's angle of attack over the same
        // span of time.
        Simulation loose(test::preset("earth-dynamic"), kickOnly());
        double loose_deg = 0.0;
        for (const Sample& s : flyThroughMaxQ(loose).samples)
            if (s.time_s >= r.windowStart_s && s.time_s <= r.windowEnd_s)
                loose_deg = std::max(loose_deg, s.angleOfAttack_deg);
        qInfo("without control, %.1f s to %.1f s: angle of attack up to %.1f°", r.windowStart_s,
              r.windowEnd_s, loose_deg);
        QVERIFY(loose_deg > 20.0);
    }

    // (f) The reaction control's torque about body Y (the long axis) rolls the rocket at τ/I,
    // I = ½ m r² = 1800 kg·m² (ofs-1 full, the engine off); torque-free, a body spinning about
    // two axes keeps its angular momentum (Bullet's implicit gyroscopic term).
    void reactionControlAndAngularMomentum() {
        Simulation roll(inVacuum(), test::assembleOrDie("        set r0, CMD_GYRO_Y\n"
                                                        "        fset f0, 1000.0\n"
                                                        "        cmd r0, f0\n"
                                                        "        halt\n"));
        roll.run(250); // the torque acts from the first tick's step: 1 s
        const double predicted = toDegrees(1000.0 / 1800.0 * 1.0);
        const glm::dvec3 rates = roll.readout().bodyRates_degps;
        qInfo("RCS 1 kN·m about Y: %.9f deg/s after 1 s, predicted %.9f", rates.y, predicted);
        QVERIFY(std::abs(rates.y / predicted - 1.0) < 1e-9);

        // Slow spins (a few mrad/s about X and about Y): |L| within 1e-6 over 10 s.
        const Spin slow = spinTorqueFree(700.0, 10.0);
        qInfo("torque-free 10 s, ω %.4f rad/s: |L| relative change at most %.3g (the implicit "
              "scheme's h²Ω²/2 a step sums to %.3g), direction within %.3g°; ω precessed %.2f°",
              slow.rate_radps, slow.worst, slow.predicted, slow.direction_deg, slow.precession_deg);
        QVERIFY(slow.precession_deg > 1.0); // the body precesses: ω is not constant
        QVERIFY(slow.worst < 1e-6);
        QVERIFY(slow.direction_deg < 1e-3);
        // Ten times faster: Bullet's implicit gyroscopic step loses |L| as h²Ω²/2 a step
        // (Ω = |ω × L| / |L|), a hundred times more; the figure is that scheme's, not a leak.
        const Spin fast = spinTorqueFree(5000.0, 100.0);
        qInfo("torque-free 10 s, ω %.4f rad/s: |L| relative change at most %.3g (h²Ω²/2 a step "
              "sums to %.3g), direction within %.3g°; ω precessed %.2f°",
              fast.rate_radps, fast.worst, fast.predicted, fast.direction_deg, fast.precession_deg);
        QVERIFY(fast.worst < 1e-4);
        QVERIFY(fast.worst > 0.5 * fast.predicted && fast.worst < 2.0 * fast.predicted);
    }

    // (g) A dynamic flight split into different run() chunks is the same flight bit for bit,
    // and time travel across it lands on the same states.
    void dynamicFlightsAreDeterministic() {
        const auto program = test::assembleProgramFile("programs/attitude_hold.asm");
        const Scenario scenario = test::preset("earth-dynamic");
        Simulation whole(scenario, program);
        whole.run(6000);
        Simulation chunks(scenario, program);
        for (const std::uint64_t n : {1u, 7u, 250u, 1742u, 3000u, 1000u})
            chunks.run(n);
        QCOMPARE(chunks.tickCount(), whole.tickCount());
        QCOMPARE(chunks.digest(), whole.digest());
        QVERIFY(chunks.state().loop.attitude.has_value());
        // The angular velocity is part of the digest in this mode.
        FlightState changed = whole.state();
        changed.loop.attitude->angularVelocity_radps.x += 1e-12;
        Simulation other = whole.fork();
        other.restore(changed, nullptr);
        QVERIFY(other.digest() != whole.digest());

        // A copy flies on as the original.
        Simulation copy = whole;
        copy.run(500);
        whole.run(500);
        QCOMPARE(copy.digest(), whole.digest());

        Timeline timeline(scenario, program);
        timeline.run(5000);
        Simulation reference(scenario, program);
        reference.run(2345);
        const std::uint64_t at2345 = reference.digest();
        QVERIFY(timeline.jumpToTick(2345));
        QCOMPARE(timeline.present().digest(), at2345);
        timeline.run(5000 - 2345);
        reference.run(5000 - 2345);
        QCOMPARE(timeline.present().digest(), reference.digest());
    }

    // A staged rocket: the attached stack turns as one body; after CMD_STAGE the upper stage
    // alone, with its own gimbal range (ofs-2's upper stage: 4°) and centre of mass. In vacuum,
    // the upper stage steered 9° (clamped to 4°) turns at F sin 4° · h / I, from hand figures:
    // 1.2 t dry over 8 m, 8 t in its tank from 0.8 m to 7 m (centre 3.9 m), diameter 1.8 m.
    void stagedRocketTurnsAsOneBody() {
        Simulation sim(
            scenarioText(R"({"preset": "earth-2stage", "attitude": "dynamic", "atmosphere": "none",
                "initial_state": {"position_km": [6771.0, 0.0, 0.0],
                                  "velocity_kmps": [0.0, 0.0, -7.6726]}})"),
            test::assembleOrDie("        set r0, CMD_STAGE\n"
                                "        cmd r0, f0\n"
                                "        set r0, CMD_ROT_X\n"
                                "        fset f0, 9.0\n"
                                "        cmd r0, f0\n"
                                "        set r0, CMD_THRUST\n"
                                "        fset f0, 0.35\n"
                                "        cmd r0, f0\n"
                                "        halt\n"));
        sim.run(2); // released, then steered
        QCOMPARE(sim.stack()->active, 1u);
        QCOMPARE(attitudeOf(sim).gimbal_deg.x, 4.0);
        sim.run(50); // the thrust, from this tick's step on: 0.2 s of it
        const double h = (1200.0 * 4.0 + 8000.0 * 3.9) / 9200.0;
        const double r2 = 0.81;
        const double inertia = 1200.0 * (3.0 * r2 + 64.0) / 12.0 + 1200.0 * (4.0 - h) * (4.0 - h) +
                               8000.0 * (3.0 * r2 + 6.2 * 6.2) / 12.0 +
                               8000.0 * (3.9 - h) * (3.9 - h);
        const double predicted = toDegrees(0.35e6 * std::sin(toRadians(4.0)) * h / inertia * 0.2);
        const double rate = sim.readout().bodyRates_degps.x;
        qInfo("ofs-2's upper stage, 4°: %.6f deg/s after 0.2 s, predicted %.6f (h %.4f m, I %.1f "
              "kg·m²)",
              rate, predicted, h, inertia);
        QVERIFY(std::abs(rate / predicted - 1.0) < 0.01);
        QVERIFY(sim.stack()->spent.size() == 1);
    }

    // The scenario's fields: ranges, and errors that name the field.
    void scenarioFieldsAreChecked() {
        const Scenario s = test::preset("earth-dynamic");
        QCOMPARE(s.attitude, AttitudeModel::Dynamic);
        QCOMPARE(s.rocket.stages[0].gimbalRange_deg, 5.0);
        QCOMPARE(s.rocket.rcsTorque_Nm, 5000.0);
        QCOMPARE(*s.rocket.stages[0].cpFromBase_m, 9.0);
        QCOMPARE(test::preset("earth").attitude, AttitudeModel::Commanded);
        const auto fails = [](const char* json, const char* words) {
            try {
                scenarioText(json);
            } catch (const ScenarioError& e) {
                if (std::string(e.what()).find(words) != std::string::npos) return true;
                qWarning("%s", e.what());
                return false;
            }
            return false;
        };
        QVERIFY(fails(R"({"attitude": "free"})", "attitude: expected one of"));
        QVERIFY(fails(R"({"rocket": {"gimbal_deg": 50}})", "rocket.gimbal_deg: expected"));
        QVERIFY(fails(R"({"rocket": {"rcs_torque_nm": -1}})", "rocket.rcs_torque_nm: expected"));
        QVERIFY(fails(R"({"rocket": {"cp_from_base_m": 13}})",
                      "rocket.cp_from_base_m: expected at most the rocket's length_m"));
        QVERIFY(fails(R"({"rocket": {"tank_top_m": 12.5}})", "rocket.tank_top_m"));
        QVERIFY(fails(R"({"rocket": {"tank_bottom_m": 12}})", "rocket.tank_bottom_m"));
        QVERIFY(fails(R"({"preset": "earth-2stage", "rocket": {"stages": [
            {"dry_mass_t": 1, "propellant_t": 1, "max_thrust_mn": 1, "isp_vacuum_s": 300,
             "length_m": 10, "diameter_m": 1},
            {"dry_mass_t": 1, "propellant_t": 1, "max_thrust_mn": 1, "isp_vacuum_s": 300,
             "length_m": 5, "diameter_m": 1, "cp_from_base_m": 6}]}})",
                      "rocket.stages[1].cp_from_base_m: expected at most"));
        QVERIFY(fails(R"({"preset": "earth-2stage", "rocket": {"gimbal_deg": 2}})",
                      "rocket.gimbal_deg: not with rocket.stages"));
    }

    // The commands in dynamic mode: the gimbal clamped to its range, roll by the engine
    // rejected, the reaction control clamped to its torque; all logged as carried out.
    void commandsAreClampedAndLogged() {
        Simulation sim(inVacuum(), test::assembleOrDie("        set r0, CMD_ROT_Z\n"
                                                       "        fset f0, -9.0\n"
                                                       "        cmd r0, f0\n"
                                                       "        set r0, CMD_ROT_Y\n"
                                                       "        fset f0, 1.0\n"
                                                       "        cmd r0, f0\n"
                                                       "        set r0, CMD_GYRO_X\n"
                                                       "        fset f0, 7000.0\n"
                                                       "        cmd r0, f0\n"
                                                       "        halt\n"));
        sim.run(3);
        const AttitudeState a = attitudeOf(sim);
        QCOMPARE(a.gimbal_deg, glm::dvec3(0.0, 0.0, -5.0));
        QCOMPARE(a.rcsTorque_Nm, glm::dvec3(5000.0, 0.0, 0.0));
        const auto& log = sim.bus().log();
        QCOMPARE(log.size(), std::size_t{3});
        QCOMPARE(log[0].text, std::string("0.000s: engine gimbal about the body Z axis: -9.000000 "
                                          "deg (clamped to -5.000000 deg)"));
        QCOMPARE(log[1].text, std::string("0.004s: engine gimbal about the body Y axis: 1.000000 "
                                          "deg (rejected: one engine cannot roll the rocket; "
                                          "CMD_GYRO_Y does)"));
        QCOMPARE(log[2].text, std::string("0.008s: reaction control torque about the body X axis: "
                                          "7000.000000 N*m (clamped to 5000.000000 N*m)"));
        // The engine is off: no turning from the gimbal; the reaction control turns it.
        sim.run(250);
        QVERIFY(std::abs(sim.readout().bodyRates_degps.z) < 1e-12);
        QVERIFY(sim.readout().bodyRates_degps.x > 0.0);
    }
};

QTEST_GUILESS_MAIN(TestAttitude)
#include "test_attitude.moc"
