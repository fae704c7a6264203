// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/sky/srkn_integrator.h"

namespace ofs::sky {

namespace {

// x += d, compensated: `carry` holds what the previous sums lost.
inline void addCompensated(double& x, double& carry, double d) {
    const double y = d - carry;
    const double t = x + y;
    carry = (t - x) - y;
    x = t;
}

inline void addCompensated(glm::dvec3& x, glm::dvec3& carry, const glm::dvec3& d) {
    addCompensated(x.x, carry.x, d.x);
    addCompensated(x.y, carry.y, d.y);
    addCompensated(x.z, carry.z, d.z);
}

} // namespace

SrknState::SrknState(std::vector<glm::dvec3> positions, std::vector<glm::dvec3> velocities)
    : q(std::move(positions)), v(std::move(velocities)), qCarry(q.size(), glm::dvec3(0.0)),
      vCarry(q.size(), glm::dvec3(0.0)), a(q.size(), glm::dvec3(0.0)) {}

void srknStep(const SrknMethod& method, const AccelerationField& field, double h, SrknState& s) {
    const std::size_t n = s.size();
    if (!s.accelerationCurrent) {
        field(s.q, s.a);
        s.accelerationCurrent = true;
    }
    const std::size_t drifts = method.drifts.size();
    for (std::size_t stage = 0; stage <= drifts; ++stage) {
        const double kick = method.kicks[stage] * h;
        if (kick != 0.0)
            for (std::size_t i = 0; i < n; ++i)
                addCompensated(s.v[i], s.vCarry[i], kick * s.a[i]);
        if (stage == drifts) break;
        const double drift = method.drifts[stage] * h;
        for (std::size_t i = 0; i < n; ++i)
            addCompensated(s.q[i], s.qCarry[i], drift * s.v[i]);
        field(s.q, s.a);
    }
}

} // namespace ofs::sky
