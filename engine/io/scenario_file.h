// SPDX-License-Identifier: GPL-3.0-or-later
// Scenarios from JSON (docs/design.md, "Scenarios and presets"): a file starts from a preset
// (resources/scenarios/NAME.json; "earth" when it names none) and overrides only the fields it
// names. Every error names the file, the field and the form expected; every number has a range
// (kNumberRanges in scenario_file.cpp) that keeps the physics finite.
#pragma once

#include "engine/physics/scenario.h"

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ofs {

class ScenarioError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The scenario's file itself could not be read: missing, a directory, unreadable, larger than
// kMaxScenarioBytes (engine/io/resources.h) or empty. What it holds was never looked at.
class ScenarioFileError : public ScenarioError {
public:
    using ScenarioError::ScenarioError;
};

// How deeply a scenario's arrays and objects may nest (the top level is one; the deepest
// real field, initial_state.position_km, is three).
inline constexpr std::size_t kMaxScenarioDepth = 32;

// `sourceName` prefixes every error message ("scenario.json: rocket.dry_mass_t: …").
// Presets named by "preset" are read from `presetDir`. Reads nothing but the presets and, for a
// scenario with "bodies", the bodies' file and the ephemeris data (engine/io/scenario_sky.h,
// which sets up Scenario::skySetup), and throws only ScenarioError (ScenarioFileError for a
// preset file that cannot be read), whatever the text.
Scenario parseScenario(std::string_view jsonText, std::string_view sourceName,
                       const std::filesystem::path& presetDir);
// Throws ScenarioFileError when the file cannot be read, else as parseScenario.
Scenario loadScenarioFile(const std::filesystem::path& file,
                          const std::filesystem::path& presetDir);
// A preset is a name, not a path: letters, digits, '_' and '-' (isPresetName).
Scenario loadPreset(std::string_view name, const std::filesystem::path& presetDir);
[[nodiscard]] bool isPresetName(std::string_view name);
// --scenario NAME|FILE: a value ending in .json or containing a '/' is a file, else a preset.
[[nodiscard]] bool namesScenarioFile(std::string_view nameOrFile);
Scenario loadScenario(std::string_view nameOrFile, const std::filesystem::path& presetDir);

} // namespace ofs
