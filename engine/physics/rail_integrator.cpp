// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/rail_integrator.h"

#include <array>
#include <glm/geometric.hpp>

namespace ofs {

namespace {

// Dormand and Prince (1980), RK5(4)7M: nodes, the stage matrix (its last row holds the
// fifth-order weights) and the difference of the fifth- and fourth-order weights.
constexpr std::array<double, 7> kC{0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
constexpr double kA[7][6] = {
    {},
    {1.0 / 5.0},
    {3.0 / 40.0, 9.0 / 40.0},
    {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0},
    {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0},
    {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0},
    {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0},
};
constexpr std::array<double, 7> kE{
    71.0 / 57600.0,      0.0,          -71.0 / 16695.0, 71.0 / 1920.0,
    -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0};

} // namespace

RailStepResult railStep(const RailGravity& gravity, const RailClear& clear, const RailBody& start,
                        const glm::dvec3& gravityStart, double t0_s, double h_s) {
    // y = (x, v), y' = (v, g(x, t)): kx the stages' velocities, kv their accelerations.
    std::array<glm::dvec3, 7> kx;
    std::array<glm::dvec3, 7> kv;
    kx[0] = start.velocity_mps;
    kv[0] = gravityStart;
    RailStepResult result;
    for (int s = 1; s < 7; ++s) {
        glm::dvec3 x = start.position_m;
        glm::dvec3 v = start.velocity_mps;
        for (int j = 0; j < s; ++j) {
            x += (h_s * kA[s][j]) * kx[j];
            v += (h_s * kA[s][j]) * kv[j];
        }
        const double t = t0_s + kC[s] * h_s;
        if (!clear(x, t)) result.clear = false;
        kx[s] = v;
        kv[s] = gravity(x, t);
        if (s == 6) {
            // The last stage is the fifth-order solution itself (first same as last).
            result.end = RailBody{x, v};
            result.gravityEnd = kv[s];
        }
    }
    glm::dvec3 ex(0.0);
    glm::dvec3 ev(0.0);
    for (int s = 0; s < 7; ++s) {
        ex += kE[s] * kx[s];
        ev += kE[s] * kv[s];
    }
    result.error_m = h_s * glm::length(ex) + h_s * h_s * glm::length(ev);
    return result;
}

double railTolerance_m(const glm::dvec3& position_m) {
    return 1e-6 + 1e-13 * glm::length(position_m);
}

} // namespace ofs
