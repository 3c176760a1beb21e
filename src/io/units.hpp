// Quantities with units, the grammar of the README, "Case files": a bare number is SI, or "<number> <unit>".
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace phugoid::io {

enum class Dimension {
    length,        // m, km, ft
    speed,         // m/s, km/h, kt, mph, ft/s
    mass,          // kg, t, lb, slug
    area,          // m^2, ft^2
    force,         // N, kN, lbf
    angle,         // deg, rad
    temperature,   // K (a temperature difference for isa_offset)
    per_angle,     // /deg, /rad
    acceleration,  // m/s^2, ft/s^2
    time,          // s, min, h
    per_time,         // 1/s: a linear model's U_V, U_gamma, Gamma_V and control derivatives
    per_length_time,  // 1/(m s): a linear model's U_H and Gamma_H
    moment_of_inertia,  // kg m^2, slug ft^2
    density,            // kg/m^3, slug/ft^3
    // Dimensional derivatives per unit mass and inertia (CR-2144): M_wdot, Z_q and X_q, X_de and
    // Z_de, M_de (the last two per radian of elevator).
    per_length,              // 1/m, 1/ft
    length_per_angle,        // m/rad, ft/rad
    acceleration_per_angle,  // m/s^2 (per rad), ft/s^2, m/s^2/deg ...
    per_time2_per_angle,     // 1/s^2 (per rad), 1/s^2/deg
    dimensionless,
};

// Every dimension, in the order `phugoid units` and `phugoid keys` list them.
std::span<const Dimension> dimensions();
// Its name ("length", "per-angle") and SI unit ("m", "/rad"; empty for a dimensionless number).
std::string_view dimension_name(Dimension d);
std::string_view si_unit(Dimension d);

// One accepted spelling of a unit: value_si = value * to_si.
struct UnitSpelling {
    std::string_view symbol;
    // The unit in a column's name (sweep's KEY_UNIT, condition.speed_kmh): letters, digits and '_'
    // only, so that R, pandas and SQL take the name as it is, and the same for every spelling of
    // the unit (kt, kts, knots and KTS: kt).
    std::string_view column;
    Dimension dimension;
    double to_si;
    bool listed;  // shown in messages' lists of units (false for variants: kts, FT, m², 1/rad...)
};
// The one table of units, grouped by dimension in the order of dimensions().
std::span<const UnitSpelling> unit_spellings();
// The column name of a unit as written ("kmh" for "km/h"; UnitSpelling::column), or `symbol` itself
// when the table does not have it.
std::string_view unit_column_name(std::string_view symbol);

// A short human description of what is expected, e.g. "an area such as \"36 m^2\"".
std::string describe(Dimension d);

struct ParsedQuantity {
    double value_si = 0.0;
    std::string unit;  // the unit as written, empty for a bare number
};

// Parses text such as "36 m^2", "2.20368 /rad", "0.0384615 /deg", "-5", "1e-3 kt". Returns the
// value converted to SI, or an error message (what was expected and what was found) when the text
// is not a finite number, has an unknown unit, or a unit of another dimension.
struct QuantityResult {
    std::optional<ParsedQuantity> quantity;
    std::string error;  // set when quantity is empty
};
QuantityResult parse_quantity(std::string_view text, Dimension d);

}  // namespace phugoid::io
