// SPDX-License-Identifier: GPL-3.0-or-later
// Time on rails (docs/design.md, "Time on rails"): while the program sleeps and the rocket
// coasts outside the air, one error-controlled step of many ticks (engine/physics/
// rail_integrator.h) instead of one 4 ms tick. When a step may be taken, how long it is, and
// what of the tick's five steps it does.
#include "engine/flight/simulation.h"

#include "engine/physics/moon.h"
#include "engine/physics/rail_integrator.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace ofs {

namespace {

// How close to the air's top (or to the Moon's surface) a rail step may pass.
constexpr double kRailMargin_m = 1000.0;
// The longest step: one hour, so that the instruments, the history and a window watching the
// flight still move while it coasts for days.
constexpr std::uint64_t kMaxRailTicks = 3600 * kTicksPerSecond;
// Step control (Hairer, Nørsett and Wanner's): a new length of 0.9 (tol/err)^(1/5) times the
// last, growing at most 5 and shrinking at most 5 times at once.
constexpr double kSafety = 0.9;
constexpr double kMaxGrowth = 5.0;
constexpr double kMinShrink = 0.2;

double stepFactor(double tolerance, double error) {
    if (!(error > 0.0)) return kMaxGrowth;
    return std::clamp(kSafety * std::pow(tolerance / error, 0.2), kMinShrink, kMaxGrowth);
}

std::uint64_t scaled(std::uint64_t ticks, double factor) {
    const double n = std::floor(static_cast<double>(ticks) * factor);
    return n < 1.0 ? 1 : std::min<std::uint64_t>(static_cast<std::uint64_t>(n), kMaxRailTicks);
}

} // namespace

std::uint64_t Simulation::wakeTickOf(double wake_ms) {
    if (!(wake_ms > 0.0)) return 0;
    const double ticks = std::ceil(wake_ms / kMillisecondsPerTick);
    if (!(ticks < 1.8e19)) return std::numeric_limits<std::uint64_t>::max();
    // The clock of tick k reads exactly k * 4 ms: the first k whose clock is at or past the
    // wake time, checked in the same doubles the machine compares.
    auto k = static_cast<std::uint64_t>(ticks);
    while (k > 0 && static_cast<double>(k - 1) * kMillisecondsPerTick >= wake_ms)
        --k;
    while (static_cast<double>(k) * kMillisecondsPerTick < wake_ms)
        ++k;
    return k;
}

std::uint64_t Simulation::railLimit() const {
    if (loop_.finished || loop_.sliceOpen || !machine_.sleeping() || bus_.queued() != 0) return 0;
    if (machine_.state() != vm::MachineState::Ready) return 0;
    // The end tick cuts a step that would cross it; past it, only the wake limits a step.
    std::uint64_t until = wakeTickOf(machine_.sleep().wake_ms);
    if (endTick_ > loop_.tick) until = std::min(until, endTick_);
    if (until <= loop_.tick) return 0;
    const std::uint64_t limit = until - loop_.tick;
    if (scenario_.computerOnly) return limit;
    const RocketState& rocket = loop_.rocket;
    if (rocket.thrust_N != 0.0 || rocket.onPad) return 0;
    if (loop_.ground && loop_.ground->resting) return 0;
    if (loop_.stack)
        for (const SpentStage& spent : loop_.stack->spent)
            if (!spent.impact) return 0; // still falling through the air, tick by tick
    if (loop_.attitude && (loop_.attitude->angularVelocity_radps != glm::dvec3(0.0) ||
                           loop_.attitude->rcsTorque_Nm != glm::dvec3(0.0)))
        return 0;
    if (model_.altitude(rocket.position_m) <= model_.airTop_m() + kRailMargin_m) return 0;
    if (scenario_.moon &&
        glm::length(rocket.position_m - moonPosition(*scenario_.moon, time_s())) <=
            scenario_.moon->radius_m + kRailMargin_m)
        return 0;
    return limit;
}

bool Simulation::railStep() {
    const std::uint64_t limit = railLimit();
    if (limit < kMinRailTicks) return false;
    // Among the sky's bodies, the sky integrated past the longest step this one may take.
    if (loop_.sky) keepSkyAhead(ticksToSeconds(loop_.tick + limit + 1));
    const std::uint64_t start = loop_.tick;
    const double t0 = time_s();

    std::uint64_t n = limit;
    RailStepResult step;
    if (!scenario_.computerOnly) {
        const RailGravity gravity = [this](const glm::dvec3& x, double t) {
            return model_.gravity(x, t);
        };
        const double top = model_.airTop_m() + kRailMargin_m;
        const RailClear clear = [this, top](const glm::dvec3& x, double t) {
            if (model_.altitude(x) <= top) return false;
            return !scenario_.moon || glm::length(x - moonPosition(*scenario_.moon, t)) >
                                          scenario_.moon->radius_m + kRailMargin_m;
        };
        const RailBody body{loop_.rocket.position_m, loop_.rocket.velocity_mps};
        const double tolerance = railTolerance_m(body.position_m);
        // The proposal: the step control's from the last rail step, or a thousandth of the
        // osculating period (the control corrects it at once).
        std::uint64_t proposed = 0;
        if (loop_.rails) {
            proposed = loop_.rails->nextTicks;
        } else {
            const double r = glm::length(body.position_m);
            const double period = 2.0 * std::numbers::pi * std::sqrt(r * r * r / model_.orbitMu());
            proposed = scaled(1, std::isfinite(period) ? period / 1000.0 * kTicksPerSecond : 1.0);
        }
        n = std::min(proposed, limit);
        for (;;) {
            step = ofs::railStep(gravity, clear, body, loop_.gravityHere, t0,
                                 ticksToSeconds(start + n) - t0);
            if (!step.clear) {
                n /= 2; // it would pass through the air or the Moon: shorter, or not at all
                if (n < kMinRailTicks) return false;
                continue;
            }
            if (step.error_m <= tolerance || n == 1) break;
            n = std::min(n - 1, scaled(n, stepFactor(tolerance, step.error_m)));
        }
        // From this step alone (not from how it was found, nor from what cut it short): a flight
        // cut at a tick it reached on its own then proposes what it proposed there.
        loop_.rails = RailState{scaled(n, stepFactor(tolerance, step.error_m))};
    }

    // Step (1) as a tick does it, at the step's start: the telemetry, and a history sample
    // when the step spans one of the 10 Hz sample ticks (at most as many as ticking).
    if (scenario_.computerOnly) {
        Bus::writeClockOnly(machine_, start);
    } else {
        loop_.surroundings =
            model_.surroundings(loop_.rocket.position_m, loop_.rocket.velocity_mps);
        const Readout readout = makeReadout(loop_.surroundings);
        Bus::writeTelemetry(machine_, readout);
        const std::uint64_t every = History::kTicksPerSample;
        if (History::isSampleTick(start) || start / every != (start + n - 1) / every)
            history_.record(readout);
    }
    // Step (2): the VM sleeps through every slice; the clock's remainders are carried as n
    // slices would carry them.
    loop_.clockRemainder =
        (loop_.clockRemainder + (n % kTicksPerSecond) * (scenario_.clock_Hz % kTicksPerSecond)) %
        kTicksPerSecond;
    // Steps (3) and (4): no command waits; the rocket coasts.
    if (!scenario_.computerOnly) {
        loop_.rocket.position_m = step.end.position_m;
        loop_.rocket.velocity_mps = step.end.velocity_mps;
        loop_.gravityHere = model_.gravity(loop_.rocket.position_m, ticksToSeconds(start + n));
    }
    loop_.tick = start + n;
    lastRailTicks_ = n;
    host_.lastStop = vm::RunResult{vm::StopReason::Sleeping, 0};
    // Step (5), and the mission, at the step's end.
    recordEvents();
    if (mission_) evaluateMission();
    return true;
}

} // namespace ofs
