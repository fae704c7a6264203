// SPDX-License-Identifier: GPL-3.0-or-later
// The rocket's rigid body in Bullet (docs/design.md, "Bullet integration"). The only file that
// includes Bullet headers.
//
// Bullet integrates semi-implicit Euler: v += (F/m) h, then x += v h. The world holds no state
// that outlives a step: every step is handed the body's full state, so a copy of a simulation
// rebuilds a fresh world and continues bit for bit.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <memory>
#include <span>
#include <vector>

namespace ofs {

struct BodyState {
    glm::dvec3 position_m{0.0};
    glm::dvec3 velocity_mps{0.0}; // Bullet's own: half a step behind the position
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    // Inertial frame. Only a step with a torque (a free attitude) reads and changes it.
    glm::dvec3 angularVelocity_radps{0.0};
};

// One stage of a stack for PhysicsWorld::stepJoined: its state, its mass properties and the
// force on it (its weight, and the thrust on the lowest).
struct JoinedBody {
    BodyState state;
    double mass_kg = 1.0;
    glm::dvec3 inertia_kgm2{1.0};
    glm::dvec3 force_N{0.0};
};

// The ground for PhysicsWorld::stepOnGround: the plane through `point` with the outward unit
// `normal`, planet-centred like the body.
struct GroundPlane {
    glm::dvec3 point{0.0};
    glm::dvec3 normal{0.0, 1.0, 0.0};
};

struct GroundStep {
    BodyState end;
    bool pushed = false; // the ground pushed on the body in this substep
};

// A substep of a world holding the lone body (step(), in free flight) skips Bullet's collision
// detection, which one body never needs, for the same bits. With this on (process-wide; off by
// default) every substep runs Bullet's whole pipeline: for the tests that hold the two paths to
// the same bits.
void setFullBulletPipeline(bool on);

class PhysicsWorld {
public:
    PhysicsWorld(double radius_m, double length_m);
    ~PhysicsWorld();
    // A copy is a fresh world for the same body shape: nothing else persists between steps.
    PhysicsWorld(const PhysicsWorld& other);
    PhysicsWorld& operator=(const PhysicsWorld& other);
    PhysicsWorld(PhysicsWorld&&) noexcept;
    PhysicsWorld& operator=(PhysicsWorld&&) noexcept;

    // One fixed substep of `step_s`: the body starts at `start`, with mass and principal
    // inertia as given, and `force_N` applied at its centre of mass by the pre-tick callback.
    // Without `torque_Nm` the attitude is the caller's: the body does not turn, and the end
    // state keeps the start's orientation. With it (inertial frame, about the centre of mass)
    // the attitude is free: the body starts turning at start.angularVelocity_radps, Bullet's
    // implicit gyroscopic term is on, and the end state has the orientation and angular
    // velocity Bullet integrated.
    BodyState step(const BodyState& start, const glm::dvec3& force_N, double mass_kg,
                   const glm::dvec3& inertia_kgm2, double step_s,
                   const glm::dvec3* torque_Nm = nullptr);

    // step() with the ground: the body a cylinder of `radius_m` and `length_m` standing on its
    // base (the body's position is the base's centre) and a static plane, and Bullet resolves
    // the contact. The body does not turn (attitude is ours); the two exist for this substep
    // alone, like everything else in the world.
    GroundStep stepOnGround(const BodyState& start, const glm::dvec3& force_N, double mass_kg,
                            const glm::dvec3& inertia_kgm2, double step_s,
                            const GroundPlane& ground, double radius_m, double length_m);

    // One substep of a stack: each body a btRigidBody, each joined to the one below by a
    // btFixedConstraint that holds them as they stand at the start, so the stack moves as one
    // under the sum of the forces. Bodies are bottom first; the result is in the same order.
    // Like step(), nothing persists: the bodies and joints are made for this substep alone.
    std::vector<BodyState> stepJoined(std::span<const JoinedBody> bodies, double step_s);

private:
    BodyState stepFree(const glm::dvec3& force_N, const glm::dvec3& torque_Nm, double step_s);

    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace ofs
