// The rocket: what it is (RocketSpec, from the scenario) and where it is (RocketState).
// Its attitude is the body's orientation; the thrust axis is the body's +Y (its long axis).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string>

namespace ofs {

enum class EngineModel {
    SpecificImpulse, // ṁ = F / (Isp(p) g0), Isp linear in ambient pressure
    ConstantFlow,    // ofs-classic's: a fixed ṁ while the thrust exceeds a threshold
};

struct RocketSpec {
    std::string name = "ofs-1";
    double dryMass_kg = 1000.0;
    double propellant_kg = 9000.0; // full tank at the start
    double maxThrust_N = 0.5e6;
    EngineModel engine = EngineModel::SpecificImpulse;
    double ispVacuum_s = 450.0;
    double ispSeaLevel_s = 380.0;
    double massFlow_kgps = 33.3;     // ConstantFlow only
    double minFlowThrust_N = 0.01e6; // ConstantFlow: no flow at or below this thrust
    double diameter_m = 1.2;
    double length_m = 12.0;

    [[nodiscard]] double referenceArea_m2() const;
    // Principal moments of a uniform cylinder of this size and `mass_kg`, about the body axes
    // (X, Y = long axis, Z).
    [[nodiscard]] glm::dvec3 inertia(double mass_kg) const;
};

struct RocketState {
    glm::dvec3 position_m{0.0};   // planet-centred inertial frame
    glm::dvec3 velocity_mps{0.0}; // true velocity at the state's time (not Bullet's half step)
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0}; // body to inertial
    double propellant_kg = 0.0;
    double thrust_N = 0.0; // what the engine delivers now; 0 when it is off
    // TM_ROT_*: the sum of the rotations commanded about each inertial axis, degrees.
    glm::dvec3 commandedRotation_deg{0.0};
    bool onPad = false; // held by the pad until the thrust exceeds the weight

    [[nodiscard]] glm::dvec3 thrustAxis() const;
};

inline double totalMass(const RocketSpec& spec, const RocketState& state) {
    return spec.dryMass_kg + state.propellant_kg;
}

// Rotate the rocket about an inertial axis (a unit vector) by `angle_deg`, right-handed.
void rotateAboutInertialAxis(RocketState& state, const glm::dvec3& axis, double angle_deg);

// The orientation that points the thrust axis (body +Y) along `direction` (a unit vector),
// by the shortest rotation from the reference attitude.
glm::dquat orientationPointing(const glm::dvec3& direction);

} // namespace ofs
