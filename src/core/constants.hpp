// Exact physical constants and the ISA layer table. Every other constant is derived from these.
#pragma once

#include <array>
#include <numbers>

namespace phugoid::constants {

// Standard gravity, exact by definition (CGPM 1901; ISO 2533).
inline constexpr double g0_mps2 = 9.80665;
// Specific gas constant of dry air used by ISO 2533 / ICAO Doc 7488 (R* / M0).
inline constexpr double R_air_J_kgK = 287.05287;
// Ratio of specific heats of air (ISO 2533).
inline constexpr double gamma_air = 1.4;

// Sea-level ISA values (ISO 2533).
inline constexpr double p0_Pa = 101325.0;

// ISA layers: base geopotential altitude [m], base temperature [K] and lapse rate dT/dH [K/m]
// (ISO 2533 / U.S. Standard Atmosphere 1976, to 84 852 m geopotential = 86 km geometric). The base
// temperatures are the standard's defined values, so that no rounding accumulates across layers.
struct IsaLayer {
    double base_altitude_m;
    double base_temperature_K;
    double lapse_K_per_m;
};
inline constexpr std::array<IsaLayer, 7> isa_layers{{
    {0.0, 288.15, -0.0065},
    {11000.0, 216.65, 0.0},
    {20000.0, 216.65, 0.0010},
    {32000.0, 228.65, 0.0028},
    {47000.0, 270.65, 0.0},
    {51000.0, 270.65, -0.0028},
    {71000.0, 214.65, -0.0020},
}};
inline constexpr double isa_top_m = 84852.0;
// Below sea level the first layer is extended down to -5 km (ICAO Doc 7488 tabulates to -5 km).
inline constexpr double isa_bottom_m = -5000.0;
// The largest temperature deviation from the ISA accepted (|isa_offset|), far beyond any real day.
inline constexpr double isa_offset_max_K = 150.0;

// Exact unit factors (international yard and pound agreement, 1959; nautical mile 1852 m).
inline constexpr double ft_m = 0.3048;
inline constexpr double kt_mps = 1852.0 / 3600.0;
inline constexpr double lb_kg = 0.45359237;
inline constexpr double lbf_N = lb_kg * g0_mps2;  // 4.4482216152605 N
inline constexpr double mile_m = 1609.344;
inline constexpr double deg_rad = std::numbers::pi / 180.0;
// One radian in degrees: the factor every degree output uses (written as 180/pi, not 1/deg_rad,
// so that outputs stay bit-identical).
inline constexpr double rad_deg = 180.0 / std::numbers::pi;

}  // namespace phugoid::constants
