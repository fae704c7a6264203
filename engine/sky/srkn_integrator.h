// SPDX-License-Identifier: GPL-3.0-or-later
// One fixed step of a symplectic Runge–Kutta–Nyström method (engine/sky/srkn_method.h) for a
// system of points q'' = a(q). Positions and velocities are summed with compensation (Kahan):
// each keeps the rounding error of its last sums and feeds it back, so over millions of steps the
// state drifts by the round-off of a few steps, not of all of them. Pure double arithmetic in a
// fixed order: the same state and step give the same bits.
#pragma once

#include "engine/sky/srkn_method.h"

#include <functional>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

namespace ofs::sky {

// a(q): the accelerations of all points at positions q (same lengths).
using AccelerationField =
    std::function<void(std::span<const glm::dvec3> q, std::span<glm::dvec3> a)>;

struct SrknState {
    std::vector<glm::dvec3> q;
    std::vector<glm::dvec3> v;
    std::vector<glm::dvec3> qCarry; // compensation: what the last sums rounded away
    std::vector<glm::dvec3> vCarry;
    std::vector<glm::dvec3> a; // a(q), kept for the next step's first kick
    bool accelerationCurrent = false;

    SrknState() = default;
    SrknState(std::vector<glm::dvec3> positions, std::vector<glm::dvec3> velocities);
    [[nodiscard]] std::size_t size() const { return q.size(); }
};

// Advances `state` by one step h with `method` in `field`.
void srknStep(const SrknMethod& method, const AccelerationField& field, double h, SrknState& state);

} // namespace ofs::sky
