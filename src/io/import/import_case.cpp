// The mapping of a source to the case keys: what the three formats share (docs/import.md).
#include "io/import/import_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "io/import/import_mapping.hpp"

namespace phugoid::io::import {

std::string shortest(double v) {
    if (v == 0.0) return "0";  // never "-0"
    return fmt::format("{}", v);
}

const std::vector<std::string_view>& layout_keys(std::string_view section) {
    static const std::vector<std::string_view> aircraft{
        "mass",   "wing_area", "chord",    "pitch_inertia", "thrust_angle", "CL0",          "CL_alpha",
        "CD0",    "k",         "engine",   "Cm0",           "Cm_alpha",     "Cm_q",         "Cm_alpha_dot",
        "CL_q",   "CL_alpha_dot", "CL_delta", "Cm_delta",   "CL_M",         "CD_M",         "Cm_M"};
    static const std::vector<std::string_view> condition{"altitude", "atmosphere", "speed", "gravity"};
    return section == "aircraft" ? aircraft : condition;
}

std::optional<double> isa_altitude_of_density(double rho) {
    if (!(rho > 0.0) || !std::isfinite(rho)) return std::nullopt;
    double lo = constants::isa_bottom_m, hi = constants::isa_top_m;
    const double rho_lo = isa(lo).density_kg_m3, rho_hi = isa(hi).density_kg_m3;
    if (rho > rho_lo * (1.0 + 1e-12) || rho < rho_hi * (1.0 - 1e-12)) return std::nullopt;
    // The density decreases with altitude: bisection to adjacent doubles, and the lower one (the
    // highest altitude whose density exceeds rho), so that the result is a function of rho alone.
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (isa(mid).density_kg_m3 > rho ? lo : hi) = mid;
    }
    return lo;
}

double scaled_length(double v, double unit_m, int power) {
    // The decimal units as integers over a power of ten, so the product is the correctly rounded decimal one.
    double num = 0.0, den = 0.0;
    if (unit_m == 0.3048) num = 3048.0, den = 10000.0;
    if (unit_m == 0.0254) num = 254.0, den = 10000.0;
    if (den == 0.0) return power == 2 ? v * unit_m * unit_m : v * unit_m;
    return power == 2 ? v * num * num / (den * den) : v * num / den;
}

}  // namespace phugoid::io::import
