// SPDX-License-Identifier: GPL-3.0-or-later
// A headless flight from start to its end: what `ofs-cli run` and the program tests fly.
#pragma once

#include "engine/conditions/watchpoints.h"
#include "engine/flight/simulation.h"

#include <optional>
#include <string_view>
#include <vector>

namespace ofs {

enum class StopAt {
    Impact, // default: impact, a VM fault, or the time limit
    Halt,   // also when the program halts
    TMax,   // only impact or the time limit: fly on after a halt or a fault
};
// "impact", "halt", "t-max": the words of `ofs-cli run --until` and of a recording's "until".
std::string_view stopAtName(StopAt until);
std::optional<StopAt> stopAtFromName(std::string_view name); // nullopt for any other word

// Invalid: the rocket's state stopped being finite (EventKind::StateInvalid); the flight
// ended there, without an impact.
// Mission: the simulation's mission passed or failed (FlightOptions::stopAtMissionEnd).
enum class Outcome { Impact, TMax, Halt, Fault, Watch, Invalid, Mission };
// "impact", "t-max", "halt", "fault", "watch", "invalid", "mission"
std::string_view outcomeName(Outcome outcome);

// The tick a flight limited to `tMax_s` ends at: the first at or after it, with `tMax_s` taken
// within [0, kMaxFlightTime_s] (so no time limit can overflow the tick count).
std::uint64_t endTickOf(double tMax_s);

struct FlightOptions {
    StopAt until = StopAt::Impact;
    double tMax_s = 3600.0;
    double sampleHz = 0.0; // FlightObserver::sample calls a second; 0 for none
    // Flight watchpoints (engine/conditions/watchpoints.h), checked after every tick: the first to
    // fire ends the flight (Outcome::Watch) and is told to FlightObserver::stopped.
    std::vector<FlightWatch> stopWhen;
    // Whether the simulation's history keeps its 10 Hz readouts (Simulation::keepHistorySamples).
    // fly() itself never reads them, and FlightObserver::sample gets its own readouts: a
    // headless run that plots nothing afterwards sets this false, and its memory then stays
    // flat however long it flies.
    bool keepHistory = true;
    // The exact last tick, instead of tMax_s's (a replay ends where its recording did: a tick
    // count turned into seconds and back is one tick off past some 36 hours of flight).
    std::optional<std::uint64_t> endTick;
    // End the flight once the simulation's mission is decided (grading needs no more of it).
    bool stopAtMissionEnd = false;

    // The tick the flight ends at, at the latest.
    [[nodiscard]] std::uint64_t lastTick() const { return endTick.value_or(endTickOf(tMax_s)); }
};

class FlightObserver {
public:
    virtual ~FlightObserver() = default;
    // At the sample rate from t = 0, and once more at the end.
    virtual void sample(const Readout& /*readout*/) {}
    // Every 10 simulated seconds, for a progress display.
    virtual void progress(const Simulation& /*simulation*/) {}
    // The flight watchpoint of FlightOptions::stopWhen that ended the flight.
    virtual void stopped(const FlightWatch& /*watch*/) {}
    // At every tick boundary, before anything else looks at it (the last one included): where
    // a recording takes its checkpoints and a replay puts the host inputs back.
    virtual void beforeTick(Simulation& /*simulation*/) {}
};

Outcome fly(Simulation& simulation, const FlightOptions& options,
            FlightObserver* observer = nullptr);

} // namespace ofs
