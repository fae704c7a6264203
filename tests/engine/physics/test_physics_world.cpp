// SPDX-License-Identifier: GPL-3.0-or-later
// Bullet as measured (docs/design.md, "Bullet integration"): semi-implicit Euler, no damping,
// no sleep, forces applied by the pre-tick callback and cleared each step, a world that copies
// fresh.
#include "engine/physics/physics_world.h"

#include <QTest>

#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>

using namespace ofs;

namespace {
constexpr double h = 0.004;

bool sameBits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

bool sameState(const BodyState& a, const BodyState& b) {
    for (int i = 0; i < 3; ++i)
        if (!sameBits(a.position_m[i], b.position_m[i]) ||
            !sameBits(a.velocity_mps[i], b.velocity_mps[i]) ||
            !sameBits(a.angularVelocity_radps[i], b.angularVelocity_radps[i]))
            return false;
    for (int i = 0; i < 4; ++i)
        if (!sameBits(a.orientation[i], b.orientation[i])) return false;
    return true;
}

// 10,000 substeps of an orbit at 400 km, in two worlds: one as always (the lone body skips
// collision detection), one through Bullet's whole pipeline (setFullBulletPipeline). With
// `torque`, the attitude is free and turns under it (the gyroscopic term on), its sign
// flipping every 500 steps. Every bit of every state must agree.
void flyBothPipelines(bool torque) {
    PhysicsWorld light(0.6, 12.0);
    PhysicsWorld full(0.6, 12.0);
    BodyState a;
    a.position_m = {6771e3, 0.0, 0.0};
    a.velocity_mps = {0.0, 0.0, -7672.6};
    a.orientation = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2));
    a.angularVelocity_radps = {0.01, -0.002, 0.0};
    BodyState b = a;
    const glm::dvec3 inertia{1.2e5, 1.8e3, 1.2e5};
    for (int i = 0; i < 10000; ++i) {
        const double mass = 1e4 - 0.1 * i; // a burn: the mass properties change every step
        const glm::dvec3 r = a.position_m;
        const glm::dvec3 force = r * (-3.986004418e14 * mass / (glm::dot(r, r) * glm::length(r))) +
                                 glm::dvec3(50.0, -20.0, 3e3);
        const glm::dvec3 kick = ((i / 500) % 2 == 0 ? 1.0 : -1.0) * glm::dvec3(30.0, -5.0, 12.0);
        a = light.step(a, force, mass, inertia * (mass / 1e4), h, torque ? &kick : nullptr);
        setFullBulletPipeline(true);
        b = full.step(b, force, mass, inertia * (mass / 1e4), h, torque ? &kick : nullptr);
        setFullBulletPipeline(false);
        if (!sameState(a, b)) QFAIL(("the states differ after step " + std::to_string(i)).c_str());
    }
}
} // namespace

class TestPhysicsWorld : public QObject {
    Q_OBJECT
private slots:
    void aStepIsSemiImplicitEuler() {
        PhysicsWorld world(0.6, 12.0);
        BodyState start;
        start.position_m = {7e6, 1e3, -2e3};
        start.velocity_mps = {10.0, -20.0, 7500.0};
        const glm::dvec3 force{-8e4, 2e3, 5e2};
        const double mass = 1e4;
        const BodyState end = world.step(start, force, mass, {1, 1, 1}, h);
        const glm::dvec3 v1 = start.velocity_mps + force * (1.0 / mass * h);
        const glm::dvec3 x1 = start.position_m + v1 * h;
        QVERIFY(glm::length(end.velocity_mps - v1) < 1e-12);
        QVERIFY(glm::length(end.position_m - x1) < 1e-9);
    }

    void withoutForceTheVelocityIsKeptExactly() {
        // No damping: (1 - 0)^h is 1, so nothing is lost step after step.
        PhysicsWorld world(0.6, 12.0);
        BodyState state;
        state.velocity_mps = {1234.5, -0.25, 3.0};
        for (int i = 0; i < 1000; ++i)
            state = world.step(state, {0, 0, 0}, 500.0, {1, 1, 1}, h);
        QCOMPARE(state.velocity_mps.x, 1234.5);
        QCOMPARE(state.velocity_mps.y, -0.25);
        QCOMPARE(state.velocity_mps.z, 3.0);
    }

    void aBodyAtRestNeverFallsAsleep() {
        // After seconds at rest Bullet would deactivate it; then a force must still move it.
        PhysicsWorld world(0.6, 12.0);
        BodyState state;
        state.position_m = {6371e3, 0, 0};
        for (int i = 0; i < 2000; ++i)
            state = world.step(state, {0, 0, 0}, 1e4, {1, 1, 1}, h);
        QCOMPARE(state.position_m.x, 6371e3);
        state = world.step(state, {1e5, 0, 0}, 1e4, {1, 1, 1}, h);
        QVERIFY(state.velocity_mps.x > 0.0);
    }

    void forcesDoNotCarryOverToTheNextStep() {
        PhysicsWorld world(0.6, 12.0);
        BodyState state;
        state = world.step(state, {1e4, 0, 0}, 1e3, {1, 1, 1}, h);
        const double afterKick = state.velocity_mps.x;
        state = world.step(state, {0, 0, 0}, 1e3, {1, 1, 1}, h);
        QCOMPARE(state.velocity_mps.x, afterKick);
    }

    void theMassOfEachStepIsTheOneGiven() {
        PhysicsWorld world(0.6, 12.0);
        BodyState state;
        state = world.step(state, {1e3, 0, 0}, 1e3, {1, 1, 1}, h);
        QVERIFY(std::abs(state.velocity_mps.x - 1.0 * h) < 1e-15);
        BodyState other;
        other = world.step(other, {1e3, 0, 0}, 2e3, {1, 1, 1}, h);
        QVERIFY(std::abs(other.velocity_mps.x - 0.5 * h) < 1e-15);
    }

    void theAttitudeIsLeftAsHanded() {
        PhysicsWorld world(0.6, 12.0);
        BodyState state;
        state.orientation = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2));
        const BodyState end = world.step(state, {5, 6, 7}, 10.0, {1, 2, 3}, h);
        QCOMPARE(end.orientation.w, state.orientation.w);
        QCOMPARE(end.orientation.x, state.orientation.x);
    }

    void aCopiedWorldStepsBitForBitTheSame() {
        PhysicsWorld a(0.6, 12.0);
        BodyState sa;
        sa.position_m = {6771e3, 0, 0};
        sa.velocity_mps = {0, 0, -7672.6};
        for (int i = 0; i < 100; ++i)
            sa = a.step(sa, {-1.0 * i, 2.0, 3.0}, 1e4, {1, 1, 1}, h);
        PhysicsWorld b(a);
        BodyState sb = sa;
        for (int i = 0; i < 100; ++i) {
            sa = a.step(sa, {-1.0 * i, 2.0, 3.0}, 1e4, {1, 1, 1}, h);
            sb = b.step(sb, {-1.0 * i, 2.0, 3.0}, 1e4, {1, 1, 1}, h);
        }
        QCOMPARE(sa.position_m.x, sb.position_m.x);
        QCOMPARE(sa.position_m.z, sb.position_m.z);
        QCOMPARE(sa.velocity_mps.z, sb.velocity_mps.z);
    }

    void aLoneBodyStepsToTheSameBitsAsBulletsWholePipeline() { flyBothPipelines(false); }

    void aTurningLoneBodyStepsToTheSameBitsAsBulletsWholePipeline() { flyBothPipelines(true); }

    void aJoinedStackOfOneIsTheSingleBody() {
        PhysicsWorld world(0.6, 12.0);
        JoinedBody body;
        body.state.position_m = {7e6, 1e3, -2e3};
        body.state.velocity_mps = {10.0, -20.0, 7500.0};
        body.mass_kg = 1e4;
        body.force_N = {-8e4, 2e3, 5e2};
        const BodyState single = world.step(body.state, body.force_N, body.mass_kg, {1, 1, 1}, h);
        const std::vector<BodyState> joined = world.stepJoined({&body, 1}, h);
        QCOMPARE(joined.size(), std::size_t{1});
        QVERIFY(glm::length(joined[0].velocity_mps - single.velocity_mps) < 1e-12);
        QVERIFY(glm::length(joined[0].position_m - single.position_m) < 1e-9);
        // And the single body is back in its world afterwards.
        const BodyState again = world.step(body.state, body.force_N, body.mass_kg, {1, 1, 1}, h);
        QVERIFY(glm::length(again.position_m - single.position_m) < 1e-9);
    }

    void fixedJointsCarryTheUpperStagesWithTheThrust() {
        // A 3 t stage pushed by 60 kN with a 1 t stage fixed 10 m above it: both accelerate at
        // 60 kN / 4 t = 15 m/s², and the joint keeps them 10 m apart.
        PhysicsWorld world(0.6, 12.0);
        JoinedBody stack[2];
        stack[0].state.position_m = {7e6, 0.0, 0.0};
        stack[1].state.position_m = {7e6 + 10.0, 0.0, 0.0};
        for (JoinedBody& body : stack) {
            body.state.velocity_mps = {0.0, 0.0, 7500.0};
            body.state.orientation = glm::angleAxis(-1.5707963267948966, glm::dvec3(0, 0, 1));
            body.inertia_kgm2 = {1e4, 1e3, 1e4};
        }
        stack[0].mass_kg = 3000.0;
        stack[1].mass_kg = 1000.0;
        stack[0].force_N = {6e4, 0.0, 0.0};
        for (int i = 0; i < 250; ++i) {
            const std::vector<BodyState> end = world.stepJoined(stack, h);
            stack[0].state = end[0];
            stack[1].state = end[1];
        }
        const double expected = 15.0 * 1.0; // m/s after a second
        for (const JoinedBody& body : stack)
            QVERIFY2(std::abs(body.state.velocity_mps.x - expected) < 1e-6,
                     std::to_string(body.state.velocity_mps.x).c_str());
        const double apart = glm::length(stack[1].state.position_m - stack[0].state.position_m);
        qInfo("joined: velocities %.9f and %.9f m/s (15 expected), %.9f m apart",
              stack[0].state.velocity_mps.x, stack[1].state.velocity_mps.x, apart);
        QVERIFY2(std::abs(apart - 10.0) < 1e-6, std::to_string(apart).c_str());
    }
};

QTEST_GUILESS_MAIN(TestPhysicsWorld)
#include "test_physics_world.moc"
