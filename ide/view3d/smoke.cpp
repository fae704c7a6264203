// SPDX-License-Identifier: GPL-3.0-or-later
#include "ide/view3d/smoke.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace ofs::ide::view3d {

namespace {

constexpr double kSmokeScaleHeight_m = 12000.0; // thins with the air; none above ~75 km
constexpr int kMaxPuffsPerUpdate = 60;

} // namespace

double Smoke::random() {
    seed_ = seed_ * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed_ >> 11) / static_cast<double>(1ull << 52) - 1.0;
}

void Smoke::update(double dt_s, const SmokeSource& source) {
    for (SmokePuff& p : puffs_) {
        p.age_s += dt_s;
        p.position += p.velocity * dt_s;
        p.velocity *= std::exp(-dt_s / 1.5); // the air stops it
        p.size_m += p.growth_mps * dt_s;
    }
    std::erase_if(puffs_, [](const SmokePuff& p) { return p.age_s >= p.life_s; });

    const double density = std::exp(-std::max(0.0, source.altitude_m) / kSmokeScaleHeight_m);
    if (source.thrustFraction > 0.0 && density > 0.002 && dt_s > 0.0) {
        const glm::dvec3 from = haveLast_ ? lastNozzle_ : source.nozzle;
        // Puffs spread along the stretch flown since the last update, so that a fast rocket
        // leaves a trail and not a dotted line.
        owed_ += dt_s * kPuffsPerSecond;
        const int count = std::min(kMaxPuffsPerUpdate, static_cast<int>(owed_));
        owed_ -= count;
        // Puffs wide enough to overlap their neighbours: a trail, not a dotted line.
        const double spacing = count ? glm::length(source.nozzle - from) / count : 0.0;
        for (int k = 0; k < count && puffs_.size() < kMaxPuffs; ++k) {
            const double f = (k + 0.5 * (random() + 1.0)) / count;
            SmokePuff p;
            p.position = from + (source.nozzle - from) * f;
            glm::dvec3 jitter(random(), random(), random());
            if (source.onPad) {
                // Held down: the exhaust hits the pit and billows out sideways.
                glm::dvec3 side = jitter - glm::dot(jitter, source.axis) * source.axis;
                p.velocity = side * 25.0 + source.axis * 2.0;
                p.life_s = 5.0;
            } else {
                p.velocity = -source.axis * 30.0 * source.thrustFraction + jitter * 4.0;
                p.life_s = 8.0;
            }
            p.size_m = std::max(2.0, 2.5 * spacing) * (1.0 + 0.25 * random());
            p.growth_mps = 2.5 + random();
            p.alpha = static_cast<float>(0.75 * std::min(1.0, density * 3.0));
            puffs_.push_back(p);
        }
    }
    lastNozzle_ = source.nozzle;
    haveLast_ = true;
}

} // namespace ofs::ide::view3d
