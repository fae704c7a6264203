// The rocket: what it is (RocketSpec, from the scenario) and where it is (RocketState).
// Its attitude is the body's orientation; the thrust axis is the body's +Y (its long axis).
#pragma once

#include <cstddef>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ofs {

enum class EngineModel {
    SpecificImpulse, // ṁ = F / (Isp(p) g0), Isp linear in ambient pressure
    ConstantFlow,    // ofs-classic's: a fixed ṁ while the thrust exceeds a threshold
};

// One stage of a stacked rocket (bottom first in RocketSpec::stages). Its engine is always the
// specific-impulse model. Lengths are along the stage from its base.
struct StageSpec {
    double dryMass_kg = 1000.0;
    double propellant_kg = 9000.0;
    double maxThrust_N = 0.5e6;
    double ispVacuum_s = 450.0;
    double ispSeaLevel_s = 380.0;
    double gimbalRange_deg = 0.0; // the engine's deflection either way
    double length_m = 12.0;
    double diameter_m = 1.2;
    // The tank spans these heights; the propellant lies at its bottom, so its centre of mass
    // sinks as it drains. The dry mass is taken to sit at mid-length.
    double tankBottom_m = 0.0;
    double tankTop_m = 12.0;
    // Attitude that obeys torques (Scenario::attitude): the centre of pressure of the stack
    // whose lowest stage this is, above this stage's base; none: kDefaultCentreOfPressure of the
    // stack's length.
    std::optional<double> cpFromBase_m;

    // The stage's centre of mass above its base, with `left_kg` of propellant in the tank.
    [[nodiscard]] double centreOfMass_m(double left_kg) const;
};

inline constexpr std::size_t kMaxStages = 8;

// Where the centre of pressure lies when a scenario does not say, as a fraction of the stack's
// length above its base: below the centre of mass of a rocket like ofs-1 all through its burn
// (2.9 m at the lowest, at 12 m long), so that it is mildly stable.
inline constexpr double kDefaultCentreOfPressure = 0.2;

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
    // For attitude that obeys torques (Scenario::attitude; commanded attitude reads none of
    // these). A one-stage rocket's engine gimbal, tank and centre of pressure, as a stage's
    // (StageSpec); a staged rocket's are its stages' own. The tank's top, none: the rocket's top.
    double gimbalRange_deg = 0.0;
    double tankBottom_m = 0.0;
    std::optional<double> tankTop_m;
    std::optional<double> cpFromBase_m;
    // The reaction control's most torque about each body axis, N·m (any number of stages).
    double rcsTorque_Nm = 0.0;
    // Bottom first; empty: one stage, the fields above. With stages, the fields above describe
    // the whole stack at lift-off (stackFrom(0)).
    std::vector<StageSpec> stages;

    // The stack from stage `lowest` up, as one stage would fly: the engine, Isp and tank of stage
    // `lowest`, the upper stages' propellant counted as dry mass, their lengths summed and the
    // widest diameter. `lowest` must be below stages.size().
    [[nodiscard]] RocketSpec stackFrom(std::size_t lowest) const;
    // The stack's centre of mass above the base of stage `lowest`, with `propellant_kg` in that
    // stage's tank and the upper tanks full.
    [[nodiscard]] double stackCentreOfMass_m(std::size_t lowest, double propellant_kg) const;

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

// A solid cylinder's principal moments about its own centre (X, Y = its axis, Z).
glm::dvec3 cylinderInertia(double mass_kg, double radius_m, double height_m);

inline double totalMass(const RocketSpec& spec, const RocketState& state) {
    return spec.dryMass_kg + state.propellant_kg;
}

// Rotate the rocket about an inertial axis (a unit vector) by `angle_deg`, right-handed.
void rotateAboutInertialAxis(RocketState& state, const glm::dvec3& axis, double angle_deg);

// The orientation that points the thrust axis (body +Y) along `direction` (a unit vector),
// by the shortest rotation from the reference attitude.
glm::dquat orientationPointing(const glm::dvec3& direction);

} // namespace ofs
