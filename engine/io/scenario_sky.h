// SPDX-License-Identifier: GPL-3.0-or-later
// A scenario's real sky set up for its flight (docs/design.md, "The real sky"): for "bodies":
// "solar-system", the bodies of resources/sky/bodies.json (engine/io/bodies_file.h) with their
// states at the epoch from the Swiss Ephemeris (engine/sky/solar_system.h), the epoch defaulting
// to kDefaultSkyEpoch. The scenario reader calls it on every scenario it returns.
#pragma once

#include "engine/physics/scenario.h"

#include <string>

namespace ofs {

// The epoch of a scenario with bodies and no "epoch".
inline constexpr const char* kDefaultSkyEpoch = "2027-01-01T00:00:00Z";

// Sets Scenario::skySetup (and the default epoch) for a scenario with bodies; nothing for one
// without. Throws ScenarioError (prefixed with `source`) when the bodies' file or the
// ephemeris data cannot be read, or when the planet names none of the sky's bodies.
void setUpSky(Scenario& scenario, const std::string& source);

} // namespace ofs
