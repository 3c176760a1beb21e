// Quantities with units, the grammar of the README, "Case files": a bare number is SI, or "<number> <unit>".
#pragma once

#include <optional>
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
    moment_of_inertia,  // kg m^2, slug ft^2
    density,            // kg/m^3, slug/ft^3
    dimensionless,
};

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
