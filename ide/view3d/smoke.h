// SPDX-License-Identifier: GPL-3.0-or-later
// The exhaust's smoke: puffs left behind the nozzle while the engine burns in the air, coming
// to rest in the (non-rotating) air, growing and fading. It lives in simulated time (a pause
// freezes it, a warp speeds it up) but is display only, with its own fixed random sequence.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace ofs::ide::view3d {

struct SmokePuff {
    glm::dvec3 position{0.0};
    glm::dvec3 velocity{0.0};
    double age_s = 0.0;
    double life_s = 6.0;
    double size_m = 2.0;
    double growth_mps = 3.0;
    float alpha = 0.5f;
};

struct SmokeSource {
    glm::dvec3 nozzle{0.0};   // the rocket's base
    glm::dvec3 axis{0, 1, 0}; // its thrust axis
    double thrustFraction = 0.0;
    double altitude_m = 0.0;
    bool onPad = false;
};

class Smoke {
public:
    static constexpr std::size_t kMaxPuffs = 600;
    static constexpr double kPuffsPerSecond = 30.0;

    // Advances by `dt_s` of simulated time, the nozzle having moved to `source.nozzle`.
    void update(double dt_s, const SmokeSource& source);
    void clear() { puffs_.clear(); }
    [[nodiscard]] const std::vector<SmokePuff>& puffs() const { return puffs_; }

private:
    double random(); // [-1, 1)

    std::vector<SmokePuff> puffs_;
    glm::dvec3 lastNozzle_{0.0};
    double owed_ = 0.0; // puffs due but not yet emitted (fractions carried)
    bool haveLast_ = false;
    std::uint64_t seed_ = 0x9E3779B97F4A7C15ull;
};

} // namespace ofs::ide::view3d
