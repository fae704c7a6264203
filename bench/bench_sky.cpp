// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's cost (engine/sky/): integrating the eleven bodies for one simulated day, by method
// and step; a query of all positions (what a vessel's integrator asks at each stage); and the
// 100-year energy run of docs/design.md's accuracy table.
//   build/bench/bench_sky --benchmark_filter=SkyDay
#include "engine/io/bodies_file.h"
#include "engine/sky/ephemeris.h"
#include "engine/sky/n_body.h"
#include "engine/sky/solar_system.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>

using namespace ofs;
using namespace ofs::sky;

namespace {

const EphemerisSetup& setup() {
    static const EphemerisSetup s = solarSystemSetup(
        loadBodies(std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "sky" / "bodies.json"),
        *tdbFromIso("2027-01-01T00:00:00Z"), solarSystemIds());
    return s;
}

// 30 simulated days per iteration (items_per_second: simulated days per CPU second).
void BM_SkyDay(benchmark::State& state, const SrknMethod* method, double step_s) {
    constexpr double kDays = 30.0;
    for (auto _ : state) {
        EphemerisSetup s = setup();
        s.method = method;
        s.step_s = step_s;
        Ephemeris e(std::move(s));
        e.integrateTo(kDays * 86400.0);
        benchmark::DoNotOptimize(e.state(kMoon, kDays * 86400.0));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kDays));
}
BENCHMARK_CAPTURE(BM_SkyDay, blanes_moan_1h, &kBlanesMoan2002Srkn11B, 3600.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SkyDay, blanes_moan_2h, &kBlanesMoan2002Srkn11B, 7200.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SkyDay, yoshida8_1h, &kYoshida1990Order8D, 3600.0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SkyDay, verlet_10min, &kVelocityVerlet, 600.0)->Unit(benchmark::kMillisecond);

void BM_SkyPositions(benchmark::State& state) {
    Ephemeris e(setup());
    e.integrateTo(30.0 * 86400.0);
    std::vector<glm::dvec3> q(e.bodyCount());
    double t = 0.0;
    for (auto _ : state) {
        e.positions(t, q);
        benchmark::DoNotOptimize(q.data());
        t = std::fmod(t + 4321.123, 29.0 * 86400.0);
    }
}
BENCHMARK(BM_SkyPositions);

void BM_SkyCentury(benchmark::State& state) {
    for (auto _ : state) {
        const Ephemeris e(setup());
        const AccelerationField field = e.field();
        SrknState x = e.integratorState();
        const auto energy = [&] {
            return pointMassEnergyTimesG(e.gm_m3ps2(), x.q, x.v) +
                   zonalEnergyTimesG(e.gm_m3ps2(), e.setup().j2, x.q);
        };
        const double e0 = energy();
        double worst = 0.0;
        const long steps = std::lround(100.0 * 365.25 * 86400.0 / e.step_s());
        for (long k = 1; k <= steps; ++k) {
            srknStep(*e.setup().method, field, e.step_s(), x);
            if (k % 24 == 0) worst = std::max(worst, std::abs(energy() / e0 - 1.0));
        }
        state.counters["worst_dE_over_E"] = worst;
    }
}
BENCHMARK(BM_SkyCentury)->Unit(benchmark::kSecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
