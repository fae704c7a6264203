#include "engine/rocket.h"

#include "engine/units.h"

#include <cmath>
#include <glm/geometric.hpp>

namespace ofs {

namespace {
constexpr glm::dvec3 kBodyThrustAxis{0.0, 1.0, 0.0};
}

double RocketSpec::referenceArea_m2() const {
    const double radius = 0.5 * diameter_m;
    return kPi * radius * radius;
}

glm::dvec3 RocketSpec::inertia(double mass_kg) const {
    const double r = 0.5 * diameter_m;
    const double axial = 0.5 * mass_kg * r * r;
    const double transverse = mass_kg * (3.0 * r * r + length_m * length_m) / 12.0;
    return {transverse, axial, transverse};
}

glm::dvec3 RocketState::thrustAxis() const {
    return orientation * kBodyThrustAxis;
}

void rotateAboutInertialAxis(RocketState& state, const glm::dvec3& axis, double angle_deg) {
    const glm::dquat turn = glm::angleAxis(toRadians(angle_deg), axis);
    // Applied on the left: about the inertial axis, not the body's.
    state.orientation = glm::normalize(turn * state.orientation);
}

glm::dquat orientationPointing(const glm::dvec3& direction) {
    const glm::dvec3 to = glm::normalize(direction);
    const double c = glm::dot(kBodyThrustAxis, to);
    if (c < -1.0 + 1e-12) return glm::angleAxis(kPi, glm::dvec3(1.0, 0.0, 0.0));
    // Half-angle quaternion from the two unit vectors, exact for any angle but 180°.
    const glm::dvec3 axis = glm::cross(kBodyThrustAxis, to);
    return glm::normalize(glm::dquat(1.0 + c, axis.x, axis.y, axis.z));
}

} // namespace ofs
