// SPDX-License-Identifier: GPL-3.0-or-later
// Newton's gravity among point masses: every body pulls every body. The accelerations, the
// energy and the momentum of the system, from the bodies' GM (m³/s²) and their barycentric
// states. Pairs are visited in one fixed order (i < j, by index), so the sums round the same way
// on every run.
#pragma once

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

// Σ GMᵢ vᵢ (the momentum times G), m⁴/s³: zero in the barycentric frame.
glm::dvec3 momentumTimesG(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> v);

// Σ GMᵢ qᵢ / Σ GMᵢ.
glm::dvec3 barycentre(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> q);

// The pull of the bodies at positions q on a massless point p: Σ GMᵢ (qᵢ − p)/|qᵢ − p|³.
glm::dvec3 pullAt(std::span<const double> gm_m3ps2, std::span<const glm::dvec3> q,
                  const glm::dvec3& p);

} // namespace ofs::sky
