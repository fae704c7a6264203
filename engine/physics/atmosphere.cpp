// SPDX-License-Identifier: GPL-3.0-or-later
#include "engine/physics/atmosphere.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace ofs {

namespace {

// Constants of the standard (USSA76 Table 2), so the layer formulas give its published values.
constexpr double kG0 = 9.80665;              // m/s², the standard's g0
constexpr double kGasConstant = 8.31432;     // J/(mol·K), the standard's R*
constexpr double kMolarMass = 0.0289644;     // kg/mol, sea-level mean molecular weight
constexpr double kEarthRadius_m = 6356766.0; // the standard's r0 for geopotential altitude
constexpr double kAirGasConstant = kGasConstant / kMolarMass;
constexpr double kGamma = 1.4;
constexpr double kLayersTop_m = 86000.0; // geometric; 84,852 m geopotential

struct Layer {
    double base_m;       // geopotential altitude of the layer's base
    double baseTemp_K;   // molecular-scale temperature there
    double lapse_Kpm;    // dT/dH
    double basePressure; // Pa
};

// USSA76 Table 4 (the base pressures follow from it and are quoted to seven figures).
constexpr std::array<Layer, 7> kLayers{{
    {0.0, 288.15, -0.0065, 101325.0},
    {11000.0, 216.65, 0.0, 22632.06},
    {20000.0, 216.65, 0.001, 5474.889},
    {32000.0, 228.65, 0.0028, 868.0187},
    {47000.0, 270.65, 0.0, 110.9063},
    {51000.0, 270.65, -0.0028, 66.93887},
    {71000.0, 214.65, -0.002, 3.956420},
}};

struct TableRow {
    double altitude_m; // geometric
    double temperature_K;
    double pressure_Pa;
    double density_kgpm3;
};

// USSA76 tabulated values above 86 km (Tables I and II of the standard).
constexpr std::array<TableRow, 27> kUpper{{
    {86e3, 186.87, 3.7338e-1, 6.958e-6},     {90e3, 186.87, 1.8359e-1, 3.416e-6},
    {95e3, 188.42, 7.5966e-2, 1.393e-6},     {100e3, 195.08, 3.2011e-2, 5.604e-7},
    {105e3, 208.84, 1.4481e-2, 2.325e-7},    {110e3, 240.00, 7.1042e-3, 9.708e-8},
    {115e3, 300.00, 4.0096e-3, 4.289e-8},    {120e3, 360.00, 2.5382e-3, 2.222e-8},
    {130e3, 469.27, 1.2505e-3, 8.152e-9},    {140e3, 559.63, 7.2028e-4, 3.831e-9},
    {150e3, 634.39, 4.5422e-4, 2.076e-9},    {160e3, 696.29, 3.0395e-4, 1.233e-9},
    {170e3, 747.57, 2.1210e-4, 7.815e-10},   {180e3, 790.07, 1.5271e-4, 5.194e-10},
    {190e3, 825.31, 1.1266e-4, 3.581e-10},   {200e3, 854.56, 8.4736e-5, 2.541e-10},
    {250e3, 941.33, 2.4767e-5, 6.073e-11},   {300e3, 976.01, 8.7704e-6, 1.916e-11},
    {350e3, 990.06, 3.4498e-6, 7.014e-12},   {400e3, 995.83, 1.4518e-6, 2.803e-12},
    {450e3, 998.22, 6.4468e-7, 1.184e-12},   {500e3, 999.24, 3.0236e-7, 5.215e-13},
    {600e3, 999.85, 8.2130e-8, 1.137e-13},   {700e3, 999.97, 3.1908e-8, 3.070e-14},
    {800e3, 999.99, 1.7036e-8, 1.136e-14},   {900e3, 1000.00, 1.0873e-8, 5.759e-15},
    {1000e3, 1000.00, 7.5138e-9, 3.561e-15},
}};

double speedOfSound(double temperature_K) {
    return std::sqrt(kGamma * kAirGasConstant * temperature_K);
}

AtmosphereSample layerAtmosphere(double altitude_m) {
    const double h = kEarthRadius_m * altitude_m / (kEarthRadius_m + altitude_m); // geopotential
    std::size_t i = kLayers.size() - 1;
    while (i > 0 && h < kLayers[i].base_m)
        --i;
    const Layer& layer = kLayers[i];
    const double dh = h - layer.base_m;
    AtmosphereSample air;
    if (layer.lapse_Kpm == 0.0) {
        air.temperature_K = layer.baseTemp_K;
        air.pressure_Pa = layer.basePressure *
                          std::exp(-kG0 * kMolarMass * dh / (kGasConstant * layer.baseTemp_K));
    } else {
        air.temperature_K = layer.baseTemp_K + layer.lapse_Kpm * dh;
        air.pressure_Pa =
            layer.basePressure * std::pow(layer.baseTemp_K / air.temperature_K,
                                          kG0 * kMolarMass / (kGasConstant * layer.lapse_Kpm));
    }
    air.density_kgpm3 = air.pressure_Pa / (kAirGasConstant * air.temperature_K);
    air.speedOfSound_mps = speedOfSound(air.temperature_K);
    return air;
}

// Density and pressure fall exponentially between rows, so interpolate their logarithms
// (kept precomputed: one exp per quantity instead of a pow, in the engine's hot path).
struct LogRow {
    double logPressure;
    double logDensity;
};

const std::array<LogRow, kUpper.size()>& logRows() {
    static const auto rows = [] {
        std::array<LogRow, kUpper.size()> r{};
        for (std::size_t i = 0; i < kUpper.size(); ++i)
            r[i] = {std::log(kUpper[i].pressure_Pa), std::log(kUpper[i].density_kgpm3)};
        return r;
    }();
    return rows;
}

AtmosphereSample tableAtmosphere(double altitude_m) {
    // The row at or below the altitude (the last interval for the top of the table).
    const auto above =
        std::upper_bound(kUpper.begin() + 1, kUpper.end() - 1, altitude_m,
                         [](double h, const TableRow& row) { return h < row.altitude_m; });
    const std::size_t i = static_cast<std::size_t>(above - kUpper.begin()) - 1;
    const TableRow& a = kUpper[i];
    const TableRow& b = kUpper[i + 1];
    const LogRow& la = logRows()[i];
    const LogRow& lb = logRows()[i + 1];
    const double u = (altitude_m - a.altitude_m) / (b.altitude_m - a.altitude_m);
    AtmosphereSample air;
    air.temperature_K = a.temperature_K + u * (b.temperature_K - a.temperature_K);
    air.pressure_Pa = std::exp(la.logPressure + u * (lb.logPressure - la.logPressure));
    air.density_kgpm3 = std::exp(la.logDensity + u * (lb.logDensity - la.logDensity));
    air.speedOfSound_mps = speedOfSound(air.temperature_K);
    return air;
}

} // namespace

AtmosphereSample ussa76(double altitude_m) {
    if (altitude_m < 0.0) altitude_m = 0.0;
    if (altitude_m < kLayersTop_m) return layerAtmosphere(altitude_m);
    if (altitude_m <= kAtmosphereTop_m) return tableAtmosphere(altitude_m);
    AtmosphereSample vacuum;
    vacuum.temperature_K = kUpper.back().temperature_K;
    vacuum.speedOfSound_mps = speedOfSound(vacuum.temperature_K);
    return vacuum;
}

} // namespace ofs
