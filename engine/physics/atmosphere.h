// SPDX-License-Identifier: GPL-3.0-or-later
// US Standard Atmosphere 1976: the layer formulas up to 86 km geometric altitude,
// the standard's tabulated values log-interpolated from 86 km to 1,000 km, vacuum above.
#pragma once

namespace ofs {

struct AtmosphereSample {
    double temperature_K = 0.0;
    double pressure_Pa = 0.0;
    double density_kgpm3 = 0.0;
    double speedOfSound_mps = 0.0;
};

inline constexpr double kSeaLevelPressure_Pa = 101325.0;
inline constexpr double kAtmosphereTop_m = 1.0e6;

// Geometric altitude above the mean surface, metres. Below 0 the sea-level values are returned.
AtmosphereSample ussa76(double altitude_m);

} // namespace ofs
