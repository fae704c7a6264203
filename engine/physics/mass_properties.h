// SPDX-License-Identifier: GPL-3.0-or-later
// The rocket's mass distribution for attitude that obeys torques (docs/design.md, "Attitude
// that obeys torques"): mass, centre of mass and principal moments of inertia of the attached
// stack as its lowest tank drains.
//
// Each stage is two coaxial solid cylinders of its diameter: its dry mass spread evenly over
// its length, and its propellant filling the tank from the tank's bottom up to the height the
// fill fraction gives. The moments about the stack's centre of mass follow from each
// cylinder's own and the parallel-axis theorem.
#pragma once

#include "engine/physics/rocket.h"

#include <cstddef>
#include <glm/vec3.hpp>
#include <span>

namespace ofs {

struct MassProperties {
    double mass_kg = 0.0;
    double centreOfMass_m = 0.0; // above the base of the stack (its lowest attached stage)
    double length_m = 0.0;       // of the attached stack
    double centreOfPressure_m = 0.0;
    // Principal moments about the centre of mass, body axes: X, Y (the long axis), Z.
    glm::dvec3 inertia_kgm2{0.0};
};

// The stack of `stages` from `lowest` up, with `propellant_kg` in the lowest stage's tank and
// the upper tanks full. `lowest` must be below stages.size().
MassProperties massProperties(std::span<const StageSpec> stages, std::size_t lowest,
                              double propellant_kg);

} // namespace ofs
