// International Standard Atmosphere (ISO 2533 / ICAO Doc 7488), geopotential altitude.
#pragma once

#include <cmath>

#include "core/case.hpp"
#include "core/constants.hpp"

namespace phugoid {

struct AtmosphereState {
    double altitude_m = 0.0;  // geopotential (pressure altitude when isa_offset_K != 0)
    double temperature_K = 0.0;
    double pressure_Pa = 0.0;
    double density_kg_m3 = 0.0;
    // rho_H = (1/rho) d(rho)/dH per metre of real height, notes §10.1; 0 for constant density.
    double rho_H_per_m = 0.0;
    double speed_of_sound_mps = 0.0;
};

// True when the altitude lies in the range the ISA is defined on here (-5 km to 84 852 m).
bool isa_altitude_in_range(double altitude_m);
// True when a temperature deviation from the ISA is within +-constants::isa_offset_max_K (false for NaN).
inline bool isa_offset_in_range(double isa_offset_K) { return std::abs(isa_offset_K) <= constants::isa_offset_max_K; }

// ISA at a geopotential altitude. With isa_offset_K the altitude is a pressure altitude:
// p = p_ISA(H), T = T_ISA(H) + offset, rho = p/(R T) (docs/model.md §1). At a layer
// boundary the layer above is used for rho_H. Precondition: isa_altitude_in_range(altitude_m).
AtmosphereState isa(double altitude_m, double isa_offset_K = 0.0);

// Real height between two pressure altitudes on a day
// isa_offset_K off the ISA: z - z0 = integral of (T_isa(H) + offset)/T_isa(H) dH, in closed form
// in each layer (docs/model.md §1): (H - H0) + offset/L ln(T_isa(H)/T_isa(H0)) for a lapse L != 0,
// (1 + offset/T_b)(H - H0) for an isothermal layer. Outside the ISA's range the end layers extend.
double height_between(double from_altitude_m, double to_altitude_m, double isa_offset_K);

// The pressure altitude a real height dz_m above from_altitude_m reaches: height_between inverted
// (layer by layer, Newton inside a layer). NaN when no real temperature reaches it (T <= 0).
double pressure_altitude_above(double from_altitude_m, double dz_m, double isa_offset_K);

// The atmosphere a condition asks for (ISA, or ISA values with rho_H = 0 for constant density).
AtmosphereState atmosphere_at(const Condition& condition);

}  // namespace phugoid
