// SPDX-License-Identifier: GPL-3.0-or-later
// The sky's bodies from their data file (resources/sky/bodies.json: GMs, radii, J2, IAU rotation
// elements, with their sources) into engine/sky/body.h's BodyCatalogue, SI. Every number has a
// range, every error names the file and the field (`bodies[3].gm_km3ps2: …`).
#pragma once

#include "engine/sky/body.h"

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace ofs {

class BodiesFileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

inline constexpr std::size_t kMaxBodiesFileBytes = std::size_t{1} << 20;
inline constexpr std::size_t kMaxBodies = 64;
inline constexpr std::size_t kMaxRotationTerms = 32;

// resourcesDir() / "sky" / "bodies.json".
std::filesystem::path bodiesFile();

// Throws BodiesFileError, whatever the text.
sky::BodyCatalogue parseBodies(std::string_view jsonText, std::string_view sourceName);
// Reads the file (BodiesFileError when it cannot be read), then parseBodies.
sky::BodyCatalogue loadBodies(const std::filesystem::path& file = bodiesFile());

} // namespace ofs
