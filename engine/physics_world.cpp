#include "engine/physics_world.h"

#include <btBulletDynamicsCommon.h>

namespace ofs {

namespace {

btVector3 toBt(const glm::dvec3& v) {
    return {v.x, v.y, v.z};
}
glm::dvec3 fromBt(const btVector3& v) {
    return {v.x(), v.y(), v.z()};
}

} // namespace

struct PhysicsWorld::Impl {
    double radius_m;
    double length_m;
    btDefaultCollisionConfiguration collisionConfiguration;
    btCollisionDispatcher dispatcher{&collisionConfiguration};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collisionConfiguration};
    btCylinderShape shape;
    std::unique_ptr<btRigidBody> body;
    btVector3 pendingForce{0, 0, 0};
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

    // Bullet calls this before integrating each substep. Its world gravity has already been
    // added to the body's force accumulator, so clear it before applying ours.
    static void preTick(btDynamicsWorld* world, btScalar /*step*/) {
        auto* self = static_cast<Impl*>(world->getWorldUserInfo());
        world->clearForces();
        self->body->applyCentralForce(self->pendingForce);
    }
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
                             const glm::dvec3& inertia_kgm2, double step_s) {
    Impl& w = *impl_;
    btRigidBody& body = *w.body;
    const btVector3 inertia = toBt(inertia_kgm2);
    if (mass_kg != w.mass_kg || inertia != w.inertia) {
        body.setMassProps(mass_kg, inertia);
        body.updateInertiaTensor();
        w.mass_kg = mass_kg;
        w.inertia = inertia;
    }
    btTransform transform;
    transform.setOrigin(toBt(start.position_m));
    transform.setRotation(btQuaternion(start.orientation.x, start.orientation.y,
                                       start.orientation.z, start.orientation.w));
    body.setWorldTransform(transform);
    body.setLinearVelocity(toBt(start.velocity_mps));
    body.setAngularVelocity(btVector3(0, 0, 0));
    w.pendingForce = toBt(force_N);
    w.world.stepSimulation(step_s, 1, step_s);

    BodyState end;
    end.position_m = fromBt(body.getWorldTransform().getOrigin());
    end.velocity_mps = fromBt(body.getLinearVelocity());
    end.orientation = start.orientation; // attitude is ours: commands turn it, Bullet does not
    return end;
}

} // namespace ofs
