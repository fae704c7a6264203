// SPDX-License-Identifier: GPL-3.0-or-later
// The real sky's ephemeris set up: bodies from the catalogue (resources/sky/bodies.json, read by
// engine/io/bodies_file.h), their states at the epoch from the Swiss Ephemeris
// (engine/sky/swiss_ephemeris.h), the default method and step.
#pragma once

#include "engine/sky/body.h"
#include "engine/sky/ephemeris.h"
#include "engine/sky/time_scale.h"

#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

namespace ofs::sky {

// The ids of "solar-system": the Sun, the planets, the Moon and Pluto (0 … 10).
std::vector<int> solarSystemIds();

// The setup for `ids` of `catalogue` at `epoch`. Throws EphemerisDataError when the data files
// cannot be read, EphemerisError for an id the catalogue lacks.
EphemerisSetup solarSystemSetup(const BodyCatalogue& catalogue, Tdb epoch, std::span<const int> ids,
                                const std::filesystem::path& dataDir = {});

// A body named by its name (any case) or its id, among `catalogue`'s; nullptr when none.
const BodySpec* findBody(const BodyCatalogue& catalogue, std::string_view nameOrId);

} // namespace ofs::sky
