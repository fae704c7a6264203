// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/rocket.h"

#include "engine/physics/units.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace ofs {

namespace {
constexpr glm::dvec3 kBodyThrustAxis{0.0, 1.0, 0.0};
}

double StageSpec::centreOfMass_m(double left_kg) const {
    // The fraction of the tank's height the propellant fills.
    const double fill =
        left_kg > 0.0 && propellant_kg > 0.0 ? std::min(1.0, left_kg / propellant_kg) : 0.0;
    const double propellantCentre = tankBottom_m + 0.5 * fill * (tankTop() - tankBottom_m);
    return (dryMass_kg * 0.5 * length_m + left_kg * propellantCentre) / (dryMass_kg + left_kg);
}

StageSpec RocketSpec::stackFrom(std::size_t lowest) const {
    StageSpec stack = stages.at(lowest);
    stack.dryMass_kg = 0.0;
    stack.length_m = 0.0;
    stack.diameter_m = 0.0;
    for (std::size_t i = lowest; i < stages.size(); ++i) {
        stack.dryMass_kg += stages[i].dryMass_kg + (i > lowest ? stages[i].propellant_kg : 0.0);
        stack.length_m += stages[i].length_m;
        stack.diameter_m = std::max(stack.diameter_m, stages[i].diameter_m);
    }
    return stack;
}

RocketSpec RocketSpec::asOneStage() const {
    RocketSpec one = *this;
    StageSpec stage = stackFrom(0);
    stage.gimbalRange_deg = 0.0;
    stage.tankBottom_m = 0.0;
    stage.tankTop_m.reset();
    stage.cpFromBase_m.reset();
    one.stages = {stage};
    one.staged = false;
    return one;
}

double RocketSpec::stackCentreOfMass_m(std::size_t lowest, double propellant_kg) const {
    double base = 0.0;
    double mass = 0.0;
    double moment = 0.0;
    for (std::size_t i = lowest; i < stages.size(); ++i) {
        const StageSpec& stage = stages[i];
        const double left = i == lowest ? propellant_kg : stage.propellant_kg;
        const double stageMass = stage.dryMass_kg + left;
        moment += stageMass * (base + stage.centreOfMass_m(left));
        mass += stageMass;
        base += stage.length_m;
    }
    return moment / mass;
}

double StageSpec::referenceArea_m2() const {
    const double radius = 0.5 * diameter_m;
    return kPi * radius * radius;
}

glm::dvec3 cylinderInertia(double mass_kg, double radius_m, double height_m) {
    const double axial = 0.5 * mass_kg * radius_m * radius_m;
    const double transverse = mass_kg * (3.0 * radius_m * radius_m + height_m * height_m) / 12.0;
    return {transverse, axial, transverse};
}

glm::dvec3 StageSpec::inertia(double mass_kg) const {
    return cylinderInertia(mass_kg, 0.5 * diameter_m, length_m);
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
