// SPDX-License-Identifier: GPL-3.0-or-later
// Newton's gravity among point masses: every body pulls every body. The accelerations, the
// energy and the momentum of the system, from the bodies' GM (m³/s²) and their barycentric
// states. Pairs are visited in one fixed order (i < j, by index), so the sums round the same way
// on every run.
#pragma once

#include <cstddef>
#include <glm/vec3.hpp>
#include <span>

namespace ofs::sky {

// a[i] = Σⱼ GMⱼ (qⱼ − qᵢ)/|qⱼ − qᵢ|³.
void pointMassAccelerations(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> q,
                            std::span<glm::dvec3> a);

// The system's energy times G (so that GMs suffice): Σ ½ GMᵢ vᵢ² − Σᵢ<ⱼ GMᵢ GMⱼ/|qⱼ − qᵢ|, in
// m⁵/s⁴. Conserved by the dynamics; its drift measures an integrator.
double pointMassEnergyTimesG(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> q,
                             std::span<const glm::dvec3> v);

// The J2 of body `body` (its oblateness, about a pole fixed in space) pulling body `on` as a
// point; `on` pulls `body` back equally (momentum is kept; the torque on the spin is not
// modelled). The potential of the pair times G: GM_b GM_o J2 R² (3z² − 1)/(2r³), z the sine of
// `on`'s latitude above `body`'s equator.
struct ZonalCoupling {
    std::size_t body = 0;
    std::size_t on = 0;
    double j2 = 0.0;
    double radius_m = 0.0;
    glm::dvec3 pole{0.0, 0.0, 1.0}; // unit vector
};

// The J2 pull of the couplings, added to `a` (after pointMassAccelerations).
void addZonalAccelerations(std::span<const double> gm_m3ps2, std::span<const ZonalCoupling> j2,
                           std::span<const glm::dvec3> q, std::span<glm::dvec3> a);
// Their potential energy times G, m⁵/s⁴, to add to pointMassEnergyTimesG.
double zonalEnergyTimesG(std::span<const double> gm_m3ps2, std::span<const ZonalCoupling> j2,
                         std::span<const glm::dvec3> q);

// Σ GMᵢ vᵢ (the momentum times G), m⁴/s³: zero in the barycentric frame.
glm::dvec3 momentumTimesG(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> v);

// Σ GMᵢ qᵢ / Σ GMᵢ.
glm::dvec3 barycentre(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> q);

// The pull of the bodies at positions q on a massless point p: Σ GMᵢ (qᵢ − p)/|qᵢ − p|³.
glm::dvec3 pullAt(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> q,
                  const glm::dvec3& p);

} // namespace ofs::sky
