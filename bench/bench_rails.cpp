// SPDX-License-Identifier: GPL-3.0-or-later
// Time on rails (docs/design.md, "Time on rails"): the wall time of a sleeping program's long
// coast, headless on one core. Targets: 8.6 days (a translunar coast) under 2 s, 259 days (an
// Earth-Mars cruise's length) under 30 s.
//  - BM_LunarCoast: the earth-moon preset, a translunar-like ellipse (perigee 7,500 km from the
//    centre, above the air; apogee 400,000 km) slept through for 8.6 days, the Moon pulling;
//  - BM_HighOrbitCoast: 259 days on a 42,164 km circular orbit with the Moon pulling;
//  - BM_LowOrbitCoast: 259 days on a 400 km circular orbit without air, the worst case (the
//    shortest steps);
//  - BM_LowOrbitTicking: one simulated hour of the same orbit tick by tick, for comparison.
// Counters: the simulated days, the rail steps, and the simulated seconds a wall second.
//   build/bench/bench_rails --benchmark_filter=Coast
// Figures measured: docs/design.md, "Time on rails".
#include "engine/flight/simulation.h"
#include "engine/io/scenario_file.h"
#include "engine/physics/scenario.h"
#include "vm/assembler.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

using namespace ofs;

Scenario presetNamed(const char* name) {
    return loadPreset(name, std::filesystem::path(OFS_SOURCE_DIR) / "resources" / "scenarios");
}

std::shared_ptr<const vm::Program> sleeper(double days) {
    const std::string source = "        fset f0, " + std::to_string(days * 86400.0 * 1000.0) +
                               "\n        sleep f0\n        halt\n";
    return std::make_shared<vm::Program>(vm::assemble(source));
}

// In the plane of the equator (engine X, Z), prograde as leo-400: at +X moving along -Z.
Scenario orbitAbout(const char* preset, double perigee_m, double apogee_m, bool air) {
    Scenario s = presetNamed(preset);
    if (!air) s.atmosphere = AtmosphereModel::None;
    const double mu = s.planet.mu_m3ps2;
    const double v = std::sqrt(mu * (2.0 / perigee_m - 2.0 / (perigee_m + apogee_m)));
    InitialState initial;
    initial.position_m = glm::dvec3(perigee_m, 0.0, 0.0);
    initial.velocity_mps = glm::dvec3(0.0, 0.0, -v);
    s.initialState = initial;
    s.airStart.reset();
    return s;
}

void coast(benchmark::State& state, const Scenario& scenario, double days) {
    const auto program = sleeper(days);
    const std::uint64_t wake = Simulation::wakeTickOf(days * 86400.0 * 1000.0);
    std::uint64_t steps = 0;
    for (auto _ : state) {
        Simulation sim(scenario, program);
        sim.keepHistorySamples(false);
        steps = 0;
        while (sim.tickCount() < wake && !sim.finished()) {
            sim.tick();
            ++steps;
        }
        benchmark::DoNotOptimize(sim.rocket().position_m);
        if (sim.tickCount() != wake) state.SkipWithError("the coast did not reach its end");
    }
    state.counters["sim_days"] = days;
    state.counters["steps"] = static_cast<double>(steps);
    state.counters["sim_s_per_s"] =
        benchmark::Counter(days * 86400.0, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_LunarCoast(benchmark::State& state) {
    coast(state, orbitAbout("earth-moon", 7.5e6, 4.0e8, true), 8.6);
}
BENCHMARK(BM_LunarCoast)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_HighOrbitCoast(benchmark::State& state) {
    coast(state, orbitAbout("earth-moon", 42.164e6, 42.164e6, true), 259.0);
}
BENCHMARK(BM_HighOrbitCoast)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_LowOrbitCoast(benchmark::State& state) {
    coast(state, orbitAbout("earth", 6.771e6, 6.771e6, false), 259.0);
}
BENCHMARK(BM_LowOrbitCoast)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_LowOrbitTicking(benchmark::State& state) {
    const Scenario scenario = orbitAbout("earth", 6.771e6, 6.771e6, false);
    const auto program = std::make_shared<vm::Program>(vm::assemble("halt\n"));
    for (auto _ : state) {
        Simulation sim(scenario, program);
        sim.keepHistorySamples(false);
        sim.run(3600 * kTicksPerSecond);
        benchmark::DoNotOptimize(sim.rocket().position_m);
    }
    state.counters["sim_s_per_s"] =
        benchmark::Counter(3600.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LowOrbitTicking)->Unit(benchmark::kMillisecond)->Iterations(1);

} // namespace

BENCHMARK_MAIN();
