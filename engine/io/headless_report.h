// SPDX-License-Identifier: GPL-3.0-or-later
// What a headless flight reports: the JSON summary a grading script reads, the same
// summary for a person, and the CSV telemetry.
#pragma once

#include "engine/flight/headless_flight.h"
#include "engine/flight/simulation.h"

#include <nlohmann/json.hpp>
#include <string>

namespace ofs {

struct FlightReport {
    std::string programName;  // as the user named it, e.g. "programs/leo.asm"
    std::string scenarioName; // the preset name or file given
    Outcome outcome = Outcome::TMax;
    std::string stoppedBy = {}; // Outcome::Watch: the flight watchpoint, as written
};

// The simulation's mission as its result: id, title, status ("flying", "passed", "failed"),
// reason (empty unless failed), t_s (when decided, or null), objectives [{id, text, met_s or
// null}], failure ({kind, id, t_s} or null) and scores {name: value or null}. Null without one.
nlohmann::json missionJson(const Simulation& simulation);
// "passed at 123.456 s" or "failed: impact at …" (empty without a mission).
std::string missionLine(const Simulation& simulation);

nlohmann::json summaryJson(const Simulation& simulation, const FlightReport& report);
std::string summaryText(const Simulation& simulation, const FlightReport& report);

// CSV telemetry: one header row, then one row per readout, every number with 17 significant
// digits so that it reads back to the same double. A quantity without meaning at that moment
// (engine/flight/readout_meaning.h: Mach and q-bar without air, the inclination without an
// orbit plane) is an empty cell, as spreadsheets read a missing value.
std::string csvHeader();
std::string csvRow(const Readout& readout, AtmosphereModel atmosphere);

} // namespace ofs
