// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <atomic>
#include <vector>

namespace ofs {

namespace {

btVector3 toBt(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}
glm::dvec3 fromBt(const btVector3& v) {
    return {v.x(), v.y(), v.z()};
}

// Puts `body` where `state` has it, moving and turning as it does.
void place(btRigidBody& body, const BodyState& state) {
    btTransform transform;
    transform.setOrigin(toBt(state.position_m));
    const glm::dquat& q = state.orientation;
    transform.setRotation(btQuaternion(q.x, q.y, q.z, q.w));
    body.setWorldTransform(transform);
    body.setLinearVelocity(toBt(state.velocity_mps));
    body.setAngularVelocity(toBt(state.angularVelocity_radps));
}

std::atomic<bool> fullPipeline{false};

// btDiscreteDynamicsWorld, but a substep of a world that holds one rigid body and nothing else
// (no constraint, no action: step() and its free attitude) skips what only matters between two
// objects: the AABB update, the broadphase and narrowphase, predictive contacts and the islands.
// What is left is what Bullet 3.24's internalSingleStepSimulation does to a lone body, in its
// order: the pre-tick callback, predictUnconstraintMotion (damping, none here), the solver's
// group for the body alone (the same solveGroup that solveConstraints reaches through its island
// callback: it adds force and torque impulses, and the implicit gyroscopic term, to the
// velocities), integrateTransforms, updateActivationState, the post-tick callback. The bits are
// the same as the whole pipeline's (engine_physics_world holds the two to it over long flights).
class LoneBodyWorld : public btDiscreteDynamicsWorld {
public:
    using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;

protected:
    void internalSingleStepSimulation(btScalar timeStep) override {
        if (fullPipeline.load(std::memory_order_relaxed) || m_collisionObjects.size() != 1 ||
            m_nonStaticRigidBodies.size() != 1 || m_constraints.size() != 0 ||
            m_actions.size() != 0) {
            btDiscreteDynamicsWorld::internalSingleStepSimulation(timeStep);
            return;
        }
        if (m_internalPreTickCallback != nullptr) (*m_internalPreTickCallback)(this, timeStep);
        predictUnconstraintMotion(timeStep);
        getSolverInfo().m_timeStep = timeStep;
        btCollisionObject* body = m_nonStaticRigidBodies[0];
        m_constraintSolver->prepareSolve(1, 0);
        m_constraintSolver->solveGroup(&body, 1, nullptr, 0, nullptr, 0, getSolverInfo(),
                                       m_debugDrawer, m_dispatcher1);
        m_constraintSolver->allSolved(getSolverInfo(), m_debugDrawer);
        integrateTransforms(timeStep);
        updateActivationState(timeStep);
        if (m_internalTickCallback != nullptr) (*m_internalTickCallback)(this, timeStep);
    }
};

} // namespace

void setFullBulletPipeline(bool on) {
    fullPipeline.store(on, std::memory_order_relaxed);
}

struct PhysicsWorld::Impl {
    double radius_m;
    double length_m;
    btDefaultCollisionConfiguration collisionConfiguration;
    btCollisionDispatcher dispatcher{&collisionConfiguration};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    LoneBodyWorld world{&dispatcher, &broadphase, &solver, &collisionConfiguration};
    btCylinderShape shape;
    std::unique_ptr<btRigidBody> body;
    btVector3 pendingForce{0, 0, 0};
    const btVector3* pendingTorque = nullptr; // a free attitude's, while step() steps
    double mass_kg = 0.0;
    btVector3 inertia{0, 0, 0};

    Impl(double radius, double length)
        : radius_m(radius), length_m(length), shape(btVector3(radius, 0.5 * length, radius)) {
        // Gravity is not Bullet's: inverse-square gravity is one of our forces.
        world.setGravity(btVector3(0, 0, 0));
        world.setInternalTickCallback(&Impl::preTick, this, /*isPreTick=*/true);
        mass_kg = 1.0;
        inertia = btVector3(1, 1, 1);
        btRigidBody::btRigidBodyConstructionInfo info(mass_kg, nullptr, &shape, inertia);
        info.m_linearDamping = 0.0;
        info.m_angularDamping = 0.0;
        body = std::make_unique<btRigidBody>(info);
        body->setDamping(0.0, 0.0);
        // A body at rest on the pad would fall asleep and then ignore the thrust.
        body->setActivationState(DISABLE_DEACTIVATION);
        // The attitude is ours and the body never spins: skip Bullet's gyroscopic term.
        body->setFlags(body->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
        // Nothing to collide with: impact is detected from the altitude.
        body->setCollisionFlags(body->getCollisionFlags() |
                                btCollisionObject::CF_NO_CONTACT_RESPONSE);
        world.addRigidBody(body.get());
    }

    ~Impl() { world.removeRigidBody(body.get()); }

    // A body for stepJoined: no damping, no sleep, no contacts, like the one above.
    std::unique_ptr<btRigidBody> joinedBody(const JoinedBody& spec) {
        btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, &shape,
                                                      toBt(spec.inertia_kgm2));
        auto made = std::make_unique<btRigidBody>(info);
        made->setDamping(0.0, 0.0);
        made->setActivationState(DISABLE_DEACTIVATION);
        made->setFlags(made->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
        made->setCollisionFlags(made->getCollisionFlags() |
                                btCollisionObject::CF_NO_CONTACT_RESPONSE);
        place(*made, spec.state);
        return made;
    }

    // Bullet calls this before integrating each substep. Its world gravity has already been
    // added to the body's force accumulator, so clear it before applying ours.
    static void preTick(btDynamicsWorld* world, btScalar /*step*/) {
        auto* self = static_cast<Impl*>(world->getWorldUserInfo());
        world->clearForces();
        if (self->joined.empty()) {
            self->body->applyCentralForce(self->pendingForce);
            if (self->pendingTorque != nullptr) self->body->applyTorque(*self->pendingTorque);
            return;
        }
        for (std::size_t i = 0; i < self->joined.size(); ++i)
            self->joined[i]->applyCentralForce(self->joinedForces[i]);
    }

    // stepJoined's bodies and their forces while it steps (empty otherwise).
    std::vector<btRigidBody*> joined;
    std::vector<btVector3> joinedForces;
};

PhysicsWorld::PhysicsWorld(double radius_m, double length_m)
    : impl_(std::make_unique<Impl>(radius_m, length_m)) {}
PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(const PhysicsWorld& other)
    : impl_(std::make_unique<Impl>(other.impl_->radius_m, other.impl_->length_m)) {}
PhysicsWorld& PhysicsWorld::operator=(const PhysicsWorld& other) {
    if (this != &other)
        impl_ = std::make_unique<Impl>(other.impl_->radius_m, other.impl_->length_m);
    return *this;
}
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

BodyState PhysicsWorld::step(const BodyState& start, const glm::dvec3& force_N, double mass_kg,
                             const glm::dvec3& inertia_kgm2, double step_s,
                             const glm::dvec3* torque_Nm) {
    Impl& w = *impl_;
    btRigidBody& body = *w.body;
    const btVector3 inertia = toBt(inertia_kgm2);
    if (mass_kg != w.mass_kg || inertia != w.inertia) {
        body.setMassProps(mass_kg, inertia);
        body.updateInertiaTensor();
        w.mass_kg = mass_kg;
        w.inertia = inertia;
    }
    place(body, start);
    if (torque_Nm != nullptr) return stepFree(force_N, *torque_Nm, step_s);
    body.setAngularVelocity(btVector3(0, 0, 0)); // the attitude is the caller's: no turning
    w.pendingForce = toBt(force_N);
    w.world.stepSimulation(step_s, 1, step_s);

    BodyState end;
    end.position_m = fromBt(body.getWorldTransform().getOrigin());
    end.velocity_mps = fromBt(body.getLinearVelocity());
    end.orientation = start.orientation; // attitude is ours: commands turn it, Bullet does not
    return end;
}

GroundStep PhysicsWorld::stepOnGround(const BodyState& start, const glm::dvec3& force_N,
                                      double mass_kg, const glm::dvec3& inertia_kgm2, double step_s,
                                      const GroundPlane& ground, double radius_m, double length_m) {
    Impl& w = *impl_;
    // The single body sits out, as in stepJoined: this one collides.
    w.world.removeRigidBody(w.body.get());
    btCylinderShape cylinder(btVector3(radius_m, 0.5 * length_m, radius_m));
    btCompoundShape shape(/*enableDynamicAabbTree=*/false, 1);
    btTransform base;
    base.setIdentity();
    base.setOrigin(btVector3(0, 0.5 * length_m, 0)); // the cylinder stands on the origin
    shape.addChildShape(base, &cylinder);
    btRigidBody rocket(
        btRigidBody::btRigidBodyConstructionInfo(mass_kg, nullptr, &shape, toBt(inertia_kgm2)));
    rocket.setDamping(0.0, 0.0);
    rocket.setActivationState(DISABLE_DEACTIVATION);
    rocket.setFlags(rocket.getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    rocket.setAngularFactor(0.0); // the contact pushes, it does not turn: attitude is ours
    place(rocket, start);
    rocket.setAngularVelocity(btVector3(0, 0, 0));

    const btVector3 normal = toBt(ground.normal);
    btStaticPlaneShape planeShape(normal, normal.dot(toBt(ground.point)));
    btRigidBody plane(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &planeShape));
    w.world.addRigidBody(&plane);
    w.world.addRigidBody(&rocket);
    w.joined.push_back(&rocket);
    w.joinedForces.push_back(toBt(force_N));
    w.world.stepSimulation(step_s, 1, step_s);

    GroundStep result;
    for (int i = 0; i < w.dispatcher.getNumManifolds(); ++i) {
        const btPersistentManifold* manifold = w.dispatcher.getManifoldByIndexInternal(i);
        for (int j = 0; j < manifold->getNumContacts(); ++j)
            if (manifold->getContactPoint(j).getAppliedImpulse() > 0.0) result.pushed = true;
    }
    result.end.position_m = fromBt(rocket.getWorldTransform().getOrigin());
    result.end.velocity_mps = fromBt(rocket.getLinearVelocity());
    result.end.orientation = start.orientation;

    w.world.removeRigidBody(&rocket);
    w.world.removeRigidBody(&plane);
    w.joined.clear();
    w.joinedForces.clear();
    w.world.addRigidBody(w.body.get());
    return result;
}

// step() with the attitude free: the body placed (turning as it was) and its mass set, it turns
// under the torque.
BodyState PhysicsWorld::stepFree(const glm::dvec3& force_N, const glm::dvec3& torque_Nm,
                                 double step_s) {
    Impl& w = *impl_;
    btRigidBody& body = *w.body;
    // The world-frame inverse inertia follows the orientation just set (Bullet updates it only
    // when it moves the body itself).
    body.updateInertiaTensor();
    body.setFlags(body.getFlags() | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
    const btVector3 torque = toBt(torque_Nm);
    w.pendingForce = toBt(force_N);
    w.pendingTorque = &torque;
    w.world.stepSimulation(step_s, 1, step_s);
    w.pendingTorque = nullptr;
    body.setFlags(body.getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);

    BodyState end;
    end.position_m = fromBt(body.getWorldTransform().getOrigin());
    end.velocity_mps = fromBt(body.getLinearVelocity());
    const btQuaternion q = body.getWorldTransform().getRotation();
    end.orientation = glm::normalize(glm::dquat(q.w(), q.x(), q.y(), q.z()));
    end.angularVelocity_radps = fromBt(body.getAngularVelocity());
    return end;
}

std::vector<BodyState> PhysicsWorld::stepJoined(std::span<const JoinedBody> bodies, double step_s) {
    Impl& w = *impl_;
    // The single body sits out: only the stack's bodies are in the world for this substep.
    w.world.removeRigidBody(w.body.get());
    std::vector<std::unique_ptr<btRigidBody>> made;
    std::vector<std::unique_ptr<btFixedConstraint>> joints;
    for (const JoinedBody& spec : bodies) {
        made.push_back(w.joinedBody(spec));
        w.world.addRigidBody(made.back().get());
        w.joined.push_back(made.back().get());
        w.joinedForces.push_back(toBt(spec.force_N));
    }
    for (std::size_t i = 1; i < made.size(); ++i) {
        // The joint at the upper body's centre, in each body's frame: it holds them as they are.
        btRigidBody& below = *made[i - 1];
        btRigidBody& above = *made[i];
        const btTransform joint = above.getWorldTransform();
        joints.push_back(std::make_unique<btFixedConstraint>(
            below, above, below.getWorldTransform().inverse() * joint,
            above.getWorldTransform().inverse() * joint));
        w.world.addConstraint(joints.back().get(), /*disableCollisionsBetweenLinkedBodies=*/true);
    }
    w.world.stepSimulation(step_s, 1, step_s);

    std::vector<BodyState> end;
    for (std::size_t i = 0; i < made.size(); ++i) {
        BodyState state;
        state.position_m = fromBt(made[i]->getWorldTransform().getOrigin());
        state.velocity_mps = fromBt(made[i]->getLinearVelocity());
        state.orientation = bodies[i].state.orientation; // attitude is ours, as in step()
        state.angularVelocity_radps = fromBt(made[i]->getAngularVelocity());
        end.push_back(state);
    }
    for (auto& joint : joints)
        w.world.removeConstraint(joint.get());
    for (auto& body : made)
        w.world.removeRigidBody(body.get());
    w.joined.clear();
    w.joinedForces.clear();
    w.world.addRigidBody(w.body.get());
    return end;
}

} // namespace ofs
