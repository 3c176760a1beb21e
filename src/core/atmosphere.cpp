#include "core/atmosphere.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/constants.hpp"

namespace phugoid {
namespace {

using constants::g0_mps2;
using constants::R_air_J_kgK;

// Layer index for an altitude: the layer above at a boundary.
std::size_t layer_index(double altitude_m) {
    std::size_t i = 0;
    while (i + 1 < constants::isa_layers.size() && altitude_m >= constants::isa_layers[i + 1].base_altitude_m)
        ++i;
    return i;
}

struct LayerBase {
    double temperature_K;
    double pressure_Pa;
};

// Pressure at the base of each layer, integrated once from sea level.
struct LayerBases {
    std::array<LayerBase, constants::isa_layers.size()> at;
};

// Hydrostatic integration over a layer of constant lapse rate (ISO 2533 eqs. for p(H)).
double pressure_in_layer(const LayerBase& base, double lapse_K_per_m, double dH_m) {
    if (lapse_K_per_m == 0.0)
        return base.pressure_Pa * std::exp(-g0_mps2 * dH_m / (R_air_J_kgK * base.temperature_K));
    const double T = base.temperature_K + lapse_K_per_m * dH_m;
    return base.pressure_Pa * std::pow(T / base.temperature_K, -g0_mps2 / (R_air_J_kgK * lapse_K_per_m));
}

LayerBases compute_layer_bases() {
    LayerBases bases{};
    bases.at[0] = {constants::isa_layers[0].base_temperature_K, constants::p0_Pa};
    for (std::size_t i = 1; i < constants::isa_layers.size(); ++i) {
        const auto& below = constants::isa_layers[i - 1];
        const double dH = constants::isa_layers[i].base_altitude_m - below.base_altitude_m;
        bases.at[i] = {constants::isa_layers[i].base_temperature_K,
                       pressure_in_layer(bases.at[i - 1], below.lapse_K_per_m, dH)};
    }
    return bases;
}

const LayerBases& layer_bases() {
    static const LayerBases bases = compute_layer_bases();
    return bases;
}

// T_isa at H in layer i (extended beyond the layer's ends).
double isa_temperature_in(std::size_t i, double altitude_m) {
    const auto& layer = constants::isa_layers[i];
    return layer.base_temperature_K + layer.lapse_K_per_m * (altitude_m - layer.base_altitude_m);
}

// Real height from H0 to H, both in layer i: the closed form of height_between.
double height_in_layer(std::size_t i, double H0, double H, double offset_K) {
    const double L = constants::isa_layers[i].lapse_K_per_m;
    if (L == 0.0) return (1.0 + offset_K / constants::isa_layers[i].base_temperature_K) * (H - H0);
    return (H - H0) + offset_K / L * std::log(isa_temperature_in(i, H) / isa_temperature_in(i, H0));
}

// H in layer i with height_in_layer(i, H0, H) = dz: Newton on a function whose slope
// T/T_isa = 1 + offset/T_isa is positive while the real temperature is; from the isothermal guess.
double altitude_in_layer(std::size_t i, double H0, double dz_m, double offset_K) {
    const double slope0 = 1.0 + offset_K / isa_temperature_in(i, H0);
    if (constants::isa_layers[i].lapse_K_per_m == 0.0) return H0 + dz_m / slope0;
    double H = H0 + dz_m / slope0;
    for (int k = 0; k < 50; ++k) {
        const double T_isa = isa_temperature_in(i, H);
        const double slope = 1.0 + offset_K / T_isa;
        if (!(T_isa > 0.0) || !(slope > 0.0)) return std::nan("");
        const double step = (height_in_layer(i, H0, H, offset_K) - dz_m) / slope;
        H -= step;
        if (std::abs(step) <= 1e-13 * (1.0 + std::abs(H))) break;
    }
    return H;
}

double layer_top(std::size_t i) {
    return i + 1 < constants::isa_layers.size() ? constants::isa_layers[i + 1].base_altitude_m : HUGE_VAL;
}
double layer_bottom(std::size_t i) { return i == 0 ? -HUGE_VAL : constants::isa_layers[i].base_altitude_m; }

}  // namespace

double height_between(double from_altitude_m, double to_altitude_m, double isa_offset_K) {
    if (isa_offset_K == 0.0) return to_altitude_m - from_altitude_m;
    const double sign = to_altitude_m >= from_altitude_m ? 1.0 : -1.0;
    const double lo = std::min(from_altitude_m, to_altitude_m), hi = std::max(from_altitude_m, to_altitude_m);
    double dz = 0.0;
    for (std::size_t i = layer_index(lo); i < constants::isa_layers.size() && layer_bottom(i) < hi; ++i)
        dz += height_in_layer(i, std::max(lo, layer_bottom(i)), std::min(hi, layer_top(i)), isa_offset_K);
    return sign * dz;
}

double pressure_altitude_above(double from_altitude_m, double dz_m, double isa_offset_K) {
    if (isa_offset_K == 0.0 || dz_m == 0.0) return from_altitude_m + dz_m;
    double H = from_altitude_m, left = dz_m;
    std::size_t i = layer_index(H);
    if (dz_m < 0.0 && i > 0 && H == layer_bottom(i)) --i;  // going down from a boundary: the layer below
    for (;;) {
        const double end = dz_m >= 0.0 ? layer_top(i) : layer_bottom(i);
        const double to_end = std::isfinite(end) ? height_in_layer(i, H, end, isa_offset_K) : end;
        if (std::abs(left) <= std::abs(to_end)) return altitude_in_layer(i, H, left, isa_offset_K);
        left -= to_end;
        H = end;
        if (dz_m >= 0.0) ++i; else --i;
    }
}

bool isa_altitude_in_range(double altitude_m) {
    return altitude_m >= constants::isa_bottom_m && altitude_m <= constants::isa_top_m;
}

AtmosphereState isa(double altitude_m, double isa_offset_K) {
    const std::size_t i = layer_index(altitude_m);
    const auto& layer = constants::isa_layers[i];
    const LayerBase& base = layer_bases().at[i];
    const double dH = altitude_m - layer.base_altitude_m;

    const double T_isa = base.temperature_K + layer.lapse_K_per_m * dH;
    const double T = T_isa + isa_offset_K;
    AtmosphereState s;
    s.altitude_m = altitude_m;
    s.temperature_K = T;
    s.pressure_Pa = pressure_in_layer(base, layer.lapse_K_per_m, dH);
    s.density_kg_m3 = s.pressure_Pa / (R_air_J_kgK * T);
    // rho = p/(R T): (1/rho) d(rho)/dz = (1/p) dp/dz - (1/T) dT/dz, with dp/dz = -rho g and a real
    // height dz = (T/T_isa) dH, so dT/dz = L T_isa/T (docs/model.md §1).
    s.rho_H_per_m = -(g0_mps2 / R_air_J_kgK + layer.lapse_K_per_m * T_isa / T) / T;
    s.speed_of_sound_mps = std::sqrt(constants::gamma_air * R_air_J_kgK * T);
    return s;
}

AtmosphereState atmosphere_at(const Condition& condition) {
    AtmosphereState s = isa(condition.altitude_m, condition.isa_offset_K);
    if (condition.atmosphere == AtmosphereModel::constant_density) s.rho_H_per_m = 0.0;
    return s;
}

}  // namespace phugoid
