// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/mass_properties.h"

#include <algorithm>
#include <vector>

namespace ofs {

MassProperties massProperties(std::span<const StageSpec> stages, std::size_t lowest,
                              double propellant_kg) {
    // Each piece: its mass, its centre's height above the stack's base, its own moments.
    struct Piece {
        double mass_kg;
        double centre_m;
        glm::dvec3 inertia;
    };
    std::vector<Piece> pieces;
    MassProperties p;
    double base = 0.0;
    for (std::size_t i = lowest; i < stages.size(); ++i) {
        const StageSpec& stage = stages[i];
        const double radius = 0.5 * stage.diameter_m;
        pieces.push_back({stage.dryMass_kg, base + 0.5 * stage.length_m,
                          cylinderInertia(stage.dryMass_kg, radius, stage.length_m)});
        const double left = i == lowest ? propellant_kg : stage.propellant_kg;
        if (left > 0.0) {
            // The fill as StageSpec::centreOfMass_m takes it: the same centre of mass.
            const double fill =
                stage.propellant_kg > 0.0 ? std::min(1.0, left / stage.propellant_kg) : 0.0;
            const double height = fill * (stage.tankTop() - stage.tankBottom_m);
            pieces.push_back({left, base + stage.tankBottom_m + 0.5 * height,
                              cylinderInertia(left, radius, height)});
        }
        base += stage.length_m;
    }
    double moment = 0.0;
    for (const Piece& piece : pieces) {
        p.mass_kg += piece.mass_kg;
        moment += piece.mass_kg * piece.centre_m;
    }
    p.centreOfMass_m = moment / p.mass_kg;
    p.length_m = base;
    for (const Piece& piece : pieces) {
        const double d = piece.centre_m - p.centreOfMass_m;
        // Parallel axes: the transverse moments gain m d²; the long axis is shared.
        p.inertia_kgm2 +=
            piece.inertia + glm::dvec3(piece.mass_kg * d * d, 0.0, piece.mass_kg * d * d);
    }
    p.centreOfPressure_m =
        stages[lowest].cpFromBase_m.value_or(kDefaultCentreOfPressure * p.length_m);
    return p;
}

} // namespace ofs
