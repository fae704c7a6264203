// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/flight/headless_flight.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

namespace ofs {

namespace {

constexpr StopAt kStopAts[] = {StopAt::Impact, StopAt::Halt, StopAt::TMax};

} // namespace

std::string_view stopAtName(StopAt until) {
    switch (until) {
    case StopAt::Impact:
        return "impact";
    case StopAt::Halt:
        return "halt";
    case StopAt::TMax:
        return "t-max";
    }
    return "impact";
}

std::optional<StopAt> stopAtFromName(std::string_view name) {
    for (StopAt until : kStopAts)
        if (stopAtName(until) == name) return until;
    return std::nullopt;
}

std::string_view outcomeName(Outcome outcome) {
    switch (outcome) {
    case Outcome::Impact:
        return "impact";
    case Outcome::TMax:
        return "t-max";
    case Outcome::Halt:
        return "halt";
    case Outcome::Fault:
        return "fault";
    case Outcome::Watch:
        return "watch";
    case Outcome::Invalid:
        return "invalid";
    case Outcome::Mission:
        return "mission";
    }
    return "?";
}

namespace {

// The tick of the k-th sample at `hz`: ticks are the only clock, so samples land on ticks.
std::uint64_t sampleTick(std::uint64_t k, double hz) {
    return static_cast<std::uint64_t>(
        std::ceil(static_cast<double>(k) * kTicksPerSecond / hz - 1e-9));
}

// The command the tick just flown carried out, if any (one a tick), whether or not the log still
// keeps its entries: by the bus's total count, not the log's length.
std::span<const CommandLogEntry> commandOfTick(const Simulation& simulation,
                                               std::size_t deliveredBefore) {
    const Bus& bus = simulation.bus();
    if (bus.loggedTotal() == deliveredBefore || bus.lastDelivered() == nullptr) return {};
    return {bus.lastDelivered(), 1};
}

} // namespace

std::uint64_t endTickOf(double tMax_s) {
    if (!(tMax_s > 0.0)) return 0; // NaN too
    const double seconds = std::min(tMax_s, kMaxFlightTime_s);
    return static_cast<std::uint64_t>(std::ceil(seconds * kTicksPerSecond - 1e-9));
}

namespace {
// A computer-only flight finishes when its program has stopped: nothing hit the ground.
Outcome finishedOutcome(const Simulation& simulation, const FlightOptions& options) {
    if (!simulation.stateFinite()) return Outcome::Invalid;
    if (!simulation.scenario().computerOnly) return Outcome::Impact;
    if (options.stopAtMissionEnd && simulation.missionDecided()) return Outcome::Mission;
    return simulation.machine().state() == vm::MachineState::Faulted ? Outcome::Fault
                                                                     : Outcome::Halt;
}
} // namespace

Outcome fly(Simulation& simulation, const FlightOptions& options, FlightObserver* observer) {
    constexpr std::uint64_t kProgressTicks = 10 * kTicksPerSecond;
    const std::uint64_t endTick = options.lastTick();
    simulation.setEndTick(endTick); // a rail step ends there at the latest
    const bool sampling = observer != nullptr && options.sampleHz > 0.0;
    std::uint64_t sampleIndex = 0;
    std::uint64_t nextSample = 0;
    std::uint64_t lastSampled = UINT64_MAX;
    Outcome outcome = Outcome::TMax;
    FlightWatcher watcher;
    watcher.setWatches(options.stopWhen, std::as_const(simulation).machine());
    simulation.keepHistorySamples(options.keepHistory);
    std::size_t eventsSeen = simulation.history().events().size();
    std::size_t commandsSeen = simulation.bus().loggedTotal();
    for (;;) {
        if (observer != nullptr) observer->beforeTick(simulation);
        const std::uint64_t tick = simulation.tickCount();
        if (sampling) {
            while (nextSample < tick)
                nextSample = sampleTick(++sampleIndex, options.sampleHz);
            if (nextSample == tick) {
                observer->sample(simulation.readout());
                lastSampled = tick;
            }
        }
        if (observer != nullptr && tick % kProgressTicks == 0) observer->progress(simulation);
        const vm::MachineState vm = std::as_const(simulation).machine().state();
        if (simulation.finished()) {
            outcome = finishedOutcome(simulation, options);
            break;
        }
        if (vm == vm::MachineState::Faulted && options.until != StopAt::TMax) {
            outcome = Outcome::Fault;
            break;
        }
        if (options.stopAtMissionEnd && simulation.missionDecided()) {
            outcome = Outcome::Mission;
            break;
        }
        if (vm == vm::MachineState::Halted && options.until == StopAt::Halt) {
            outcome = Outcome::Halt;
            break;
        }
        if (tick >= endTick) {
            outcome = Outcome::TMax;
            break;
        }
        simulation.tick();
        if (watcher.empty()) continue;
        const auto& events = simulation.history().events();
        const TickFacts facts = tickFacts(std::span(events).subspan(eventsSeen),
                                          commandOfTick(simulation, commandsSeen));
        eventsSeen = events.size();
        commandsSeen = simulation.bus().loggedTotal();
        if (const auto fired = watcher.check(std::as_const(simulation).machine(), facts)) {
            if (observer != nullptr) observer->stopped(watcher.watches()[*fired]);
            outcome = Outcome::Watch;
            break;
        }
    }
    if (sampling && lastSampled != simulation.tickCount()) observer->sample(simulation.readout());
    return outcome;
}

} // namespace ofs
