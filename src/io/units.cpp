#include "io/units.hpp"

#include <array>
#include <charconv>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "io/input_error.hpp"

namespace phugoid::io {
namespace {

namespace c = phugoid::constants;

using Unit = UnitSpelling;

constexpr double ft2_m2 = c::ft_m * c::ft_m;
// The slug is the mass a pound-force accelerates at 1 ft/s^2: lbf s^2/ft = 14.59390293720636 kg.
constexpr double slug_kg = c::lbf_N / c::ft_m;

// Exact factors (constants.hpp); a per-angle unit converts to per rad, so /deg multiplies by 180/pi.
// Unlisted rows are the other spellings people write, JSBSim's upper-case ones among them. The
// column names are the usual ASCII abbreviations (mps as in speed_mps, kmh, fps; m2; deg for °),
// "per_" for a reciprocal (/deg: per_deg) and '_' between the parts of a compound (kg/m^3: kg_m3,
// as in density_kg_m3).
constexpr std::array units{
    Unit{"m", "m", Dimension::length, 1.0, true},
    Unit{"km", "km", Dimension::length, 1000.0, true},
    Unit{"ft", "ft", Dimension::length, c::ft_m, true},
    Unit{"M", "m", Dimension::length, 1.0, false},
    Unit{"FT", "ft", Dimension::length, c::ft_m, false},
    Unit{"m/s", "mps", Dimension::speed, 1.0, true},
    Unit{"km/h", "kmh", Dimension::speed, 1000.0 / 3600.0, true},
    Unit{"kt", "kt", Dimension::speed, c::kt_mps, true},
    Unit{"mph", "mph", Dimension::speed, c::mile_m / 3600.0, true},
    Unit{"ft/s", "fps", Dimension::speed, c::ft_m, true},
    Unit{"kts", "kt", Dimension::speed, c::kt_mps, false},
    Unit{"knots", "kt", Dimension::speed, c::kt_mps, false},
    Unit{"KTS", "kt", Dimension::speed, c::kt_mps, false},
    Unit{"M/SEC", "mps", Dimension::speed, 1.0, false},
    Unit{"FT/SEC", "fps", Dimension::speed, c::ft_m, false},
    Unit{"kg", "kg", Dimension::mass, 1.0, true},
    Unit{"t", "t", Dimension::mass, 1000.0, true},
    Unit{"lb", "lb", Dimension::mass, c::lb_kg, true},
    Unit{"lbs", "lb", Dimension::mass, c::lb_kg, false},
    Unit{"KG", "kg", Dimension::mass, 1.0, false},
    Unit{"LBS", "lb", Dimension::mass, c::lb_kg, false},
    Unit{"m^2", "m2", Dimension::area, 1.0, true},
    Unit{"ft^2", "ft2", Dimension::area, ft2_m2, true},
    Unit{"m²", "m2", Dimension::area, 1.0, false},
    Unit{"ft²", "ft2", Dimension::area, ft2_m2, false},
    Unit{"m2", "m2", Dimension::area, 1.0, false},
    Unit{"ft2", "ft2", Dimension::area, ft2_m2, false},
    Unit{"M2", "m2", Dimension::area, 1.0, false},
    Unit{"FT2", "ft2", Dimension::area, ft2_m2, false},
    Unit{"N", "N", Dimension::force, 1.0, true},
    Unit{"kN", "kN", Dimension::force, 1000.0, true},
    Unit{"lbf", "lbf", Dimension::force, c::lbf_N, true},
    Unit{"LBF", "lbf", Dimension::force, c::lbf_N, false},
    Unit{"deg", "deg", Dimension::angle, c::deg_rad, true},
    Unit{"rad", "rad", Dimension::angle, 1.0, true},
    Unit{"°", "deg", Dimension::angle, c::deg_rad, false},
    Unit{"DEG", "deg", Dimension::angle, c::deg_rad, false},
    Unit{"RAD", "rad", Dimension::angle, 1.0, false},
    Unit{"K", "K", Dimension::temperature, 1.0, true},
    Unit{"/deg", "per_deg", Dimension::per_angle, 1.0 / c::deg_rad, true},
    Unit{"/rad", "per_rad", Dimension::per_angle, 1.0, true},
    Unit{"1/deg", "per_deg", Dimension::per_angle, 1.0 / c::deg_rad, false},
    Unit{"1/rad", "per_rad", Dimension::per_angle, 1.0, false},
    Unit{"deg^-1", "per_deg", Dimension::per_angle, 1.0 / c::deg_rad, false},
    Unit{"rad^-1", "per_rad", Dimension::per_angle, 1.0, false},
    Unit{"/°", "per_deg", Dimension::per_angle, 1.0 / c::deg_rad, false},
    Unit{"1/°", "per_deg", Dimension::per_angle, 1.0 / c::deg_rad, false},
    Unit{"m/s^2", "mps2", Dimension::acceleration, 1.0, true},
    Unit{"m/s²", "mps2", Dimension::acceleration, 1.0, false},
    Unit{"s", "s", Dimension::time, 1.0, true},
    Unit{"min", "min", Dimension::time, 60.0, true},
    Unit{"h", "h", Dimension::time, 3600.0, true},
    Unit{"SEC", "s", Dimension::time, 1.0, false},
    Unit{"1/s", "per_s", Dimension::per_time, 1.0, true},
    Unit{"/s", "per_s", Dimension::per_time, 1.0, false},
    Unit{"s^-1", "per_s", Dimension::per_time, 1.0, false},
    Unit{"1/(m s)", "per_m_s", Dimension::per_length_time, 1.0, true},
    Unit{"/(m s)", "per_m_s", Dimension::per_length_time, 1.0, false},
    Unit{"1/(m*s)", "per_m_s", Dimension::per_length_time, 1.0, false},
    Unit{"m^-1 s^-1", "per_m_s", Dimension::per_length_time, 1.0, false},
    // The full model's units (pitch data, stability derivatives); slug is unlisted so that the mass
    // list of messages stays "kg, t or lb".
    Unit{"slug", "slug", Dimension::mass, slug_kg, false},
    Unit{"ft/s^2", "fps2", Dimension::acceleration, c::ft_m, true},
    Unit{"kg m^2", "kg_m2", Dimension::moment_of_inertia, 1.0, true},
    Unit{"slug ft^2", "slug_ft2", Dimension::moment_of_inertia, slug_kg * ft2_m2, true},
    Unit{"kg/m^3", "kg_m3", Dimension::density, 1.0, true},
    Unit{"slug/ft^3", "slug_ft3", Dimension::density, slug_kg / (ft2_m2 * c::ft_m), true},
    // Dimensional derivatives (CR-2144's units): per foot of w, per rad of q and of elevator.
    Unit{"1/(ft s)", "per_ft_s", Dimension::per_length_time, 1.0 / c::ft_m, true},
    Unit{"/(ft s)", "per_ft_s", Dimension::per_length_time, 1.0 / c::ft_m, false},
    Unit{"1/(ft*s)", "per_ft_s", Dimension::per_length_time, 1.0 / c::ft_m, false},
    Unit{"1/m", "per_m", Dimension::per_length, 1.0, true},
    Unit{"1/ft", "per_ft", Dimension::per_length, 1.0 / c::ft_m, true},
    Unit{"/m", "per_m", Dimension::per_length, 1.0, false},
    Unit{"/ft", "per_ft", Dimension::per_length, 1.0 / c::ft_m, false},
    // A length or an acceleration unit alone is per radian here (find_unit: per_radian_of).
    Unit{"m/rad", "m_per_rad", Dimension::length_per_angle, 1.0, true},
    Unit{"ft/rad", "ft_per_rad", Dimension::length_per_angle, c::ft_m, true},
    Unit{"m/s^2/rad", "mps2_per_rad", Dimension::acceleration_per_angle, 1.0, true},
    Unit{"ft/s^2/rad", "fps2_per_rad", Dimension::acceleration_per_angle, c::ft_m, true},
    Unit{"m/s^2/deg", "mps2_per_deg", Dimension::acceleration_per_angle, 1.0 / c::deg_rad, true},
    Unit{"ft/s^2/deg", "fps2_per_deg", Dimension::acceleration_per_angle, c::ft_m / c::deg_rad, true},
    Unit{"1/s^2", "per_s2_per_rad", Dimension::per_time2_per_angle, 1.0, true},
    Unit{"1/s^2/rad", "per_s2_per_rad", Dimension::per_time2_per_angle, 1.0, false},
    Unit{"1/s^2/deg", "per_s2_per_deg", Dimension::per_time2_per_angle, 1.0 / c::deg_rad, true},
};

const Unit* find_unit(std::string_view symbol) {
    for (const Unit& u : units) {
        if (u.symbol == symbol) return &u;
    }
    return nullptr;
}
// The dimension whose units a per-radian dimension takes as per radian: CR-2144 writes Z_q in ft
// and X_de in ft/s^2, per radian of q and of elevator.
std::optional<Dimension> per_radian_of(Dimension d) {
    if (d == Dimension::length_per_angle) return Dimension::length;
    if (d == Dimension::acceleration_per_angle) return Dimension::acceleration;
    return std::nullopt;
}

// The names of a dimension in messages: "m/s is a speed unit", "expected a speed such as ...".
struct DimensionText {
    Dimension dimension;
    std::string_view noun;
    std::string_view si;
    std::string_view expected;
};
constexpr std::array dimension_texts{
    DimensionText{Dimension::length, "length", "m", "a length such as \"12000 m\""},
    DimensionText{Dimension::speed, "speed", "m/s", "a speed such as \"200 m/s\""},
    DimensionText{Dimension::mass, "mass", "kg", "a mass such as \"7400 kg\""},
    DimensionText{Dimension::area, "area", "m^2", "an area such as \"36 m^2\""},
    DimensionText{Dimension::force, "force", "N", "a force such as \"30 kN\""},
    DimensionText{Dimension::angle, "angle", "rad", "an angle such as \"2 deg\""},
    DimensionText{Dimension::temperature, "temperature", "K", "a temperature difference such as \"15 K\""},
    DimensionText{Dimension::per_angle, "per-angle", "/rad",
                  "a lift-curve slope such as \"0.0384615 /deg\" or \"2.20368 /rad\""},
    DimensionText{Dimension::acceleration, "acceleration", "m/s^2", "an acceleration such as \"9.80665 m/s^2\""},
    DimensionText{Dimension::time, "time", "s", "a time such as \"20 min\""},
    // A linear model's entries are usually written bare (SI), as the notes print them.
    DimensionText{Dimension::per_time, "per-time", "1/s", "a number"},
    DimensionText{Dimension::per_length_time, "per-length-time", "1/(m s)", "a number"},
    DimensionText{Dimension::moment_of_inertia, "moment-of-inertia", "kg m^2",
                  "a moment of inertia such as \"9.72e6 kg m^2\" or \"3000 slug ft^2\""},
    DimensionText{Dimension::density, "density", "kg/m^3", "a density such as \"1.225 kg/m^3\""},
    DimensionText{Dimension::per_length, "per-length", "1/m", "a number such as \"-0.00016 1/ft\""},
    DimensionText{Dimension::length_per_angle, "length-per-angle", "m/rad", "a number such as \"-6.71 ft/rad\""},
    DimensionText{Dimension::acceleration_per_angle, "acceleration-per-angle", "m/s^2/rad",
                  "an acceleration per radian of elevator such as \"-18.6 ft/s^2\""},
    DimensionText{Dimension::per_time2_per_angle, "per-time-squared-per-angle", "1/s^2/rad",
                  "a pitch acceleration per radian of elevator such as \"-1.22 1/s^2\""},
    DimensionText{Dimension::dimensionless, "number", "", "a number"},
};

constexpr std::array all_dimensions{
    Dimension::length, Dimension::speed,   Dimension::mass,     Dimension::area,
    Dimension::force,  Dimension::angle,   Dimension::temperature, Dimension::per_angle,
    Dimension::acceleration, Dimension::time, Dimension::per_time, Dimension::per_length_time,
    Dimension::moment_of_inertia, Dimension::density, Dimension::per_length, Dimension::length_per_angle,
    Dimension::acceleration_per_angle, Dimension::per_time2_per_angle, Dimension::dimensionless,
};

const DimensionText& text_of(Dimension d) {
    for (const DimensionText& t : dimension_texts) {
        if (t.dimension == d) return t;
    }
    return dimension_texts.back();
}

std::string with_article(std::string_view word) {
    const bool vowel = !word.empty() && std::string_view("aeiou").find(word.front()) != std::string_view::npos;
    return std::string(vowel ? "an " : "a ") + std::string(word);
}

// "m, km or ft"
std::string accepted_units(Dimension d) {
    std::vector<std::string_view> symbols;
    for (const Unit& u : units) {
        if (u.dimension == d && u.listed) symbols.push_back(u.symbol);
    }
    std::string out;
    for (std::size_t i = 0; i < symbols.size(); ++i) {
        if (i > 0) out += i + 1 == symbols.size() ? " or " : ", ";
        out += symbols[i];
    }
    return out;
}

bool is_space(char ch) {
    return ch == ' ' || ch == '\t';
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

// YAML's spellings of NaN and infinity (".nan", "-.Inf"...), which from_chars does not read.
bool is_yaml_non_finite(std::string_view s) {
    if (!s.empty() && (s.front() == '-' || s.front() == '+')) s.remove_prefix(1);
    return s.size() > 1 && s.front() == '.' && std::string_view("nNiI").find(s[1]) != std::string_view::npos;
}

// "0,015" or "7,4 t": a digit, a comma and a digit where the number stops.
bool is_decimal_comma(std::string_view number, const char* end) {
    const char* last = number.data() + number.size();
    return end != number.data() && end + 1 < last && *end == ',' && std::isdigit(static_cast<unsigned char>(end[-1])) &&
           std::isdigit(static_cast<unsigned char>(end[1]));
}

bool is_mach(std::string_view symbol) {
    return symbol == "mach" || symbol == "Mach" || symbol == "MACH" || symbol == "Ma";
}

QuantityResult failure(std::string_view text, Dimension d, std::string_view reason = {}) {
    std::string message = "expected " + describe(d) + ", got ";
    message += trim(text).empty() ? std::string("an empty value") : in_quotes(text);
    if (!reason.empty()) message += " (" + std::string(reason) + ")";
    return {std::nullopt, std::move(message)};
}

}  // namespace

std::string describe(Dimension d) {
    return std::string(text_of(d).expected);
}

std::span<const Dimension> dimensions() {
    return all_dimensions;
}
std::string_view dimension_name(Dimension d) {
    return text_of(d).noun;
}
std::string_view si_unit(Dimension d) {
    return text_of(d).si;
}
std::span<const UnitSpelling> unit_spellings() {
    return units;
}
std::string_view unit_column_name(std::string_view symbol) {
    const Unit* unit = find_unit(symbol);
    return unit != nullptr ? unit->column : symbol;
}

QuantityResult parse_quantity(std::string_view text, Dimension d) {
    std::string_view rest = trim(text);
    if (rest.empty()) return failure(text, d);

    // from_chars is locale-independent but takes no '+'; accept one before a digit or a point.
    if (rest.size() > 1 && rest.front() == '+' && rest[1] != '-' && rest[1] != '+') rest.remove_prefix(1);
    if (is_yaml_non_finite(rest)) return failure(text, d, "not a finite number");
    double value = 0.0;
    const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), value);
    if (ec == std::errc::result_out_of_range) return failure(text, d, "the number is out of range");
    if (ec != std::errc()) return failure(text, d);
    if (!std::isfinite(value)) return failure(text, d, "not a finite number");

    const std::string_view symbol = trim(rest.substr(static_cast<std::size_t>(end - rest.data())));
    if (symbol.empty()) return {ParsedQuantity{value, {}}, {}};
    if (is_decimal_comma(rest, end)) return failure(text, d, "use '.' as the decimal separator");
    if (d == Dimension::speed && is_mach(symbol)) {
        return failure(text, d, "a Mach number is not a speed: give it as condition.mach, e.g. \"mach: 0.6\"");
    }

    const Unit* unit = find_unit(symbol);
    if (unit == nullptr) {
        if (d == Dimension::dimensionless) return failure(text, d, "a number takes no unit");
        return failure(text, d, "unknown unit " + in_quotes(symbol) + "; use " + accepted_units(d));
    }
    if (unit->dimension != d && unit->dimension != per_radian_of(d)) {
        const std::string reason = std::string(symbol) + " is " + with_article(text_of(unit->dimension).noun) + " unit";
        return failure(text, d, d == Dimension::dimensionless ? reason + "; a number takes no unit" : reason);
    }
    const double value_si = value * unit->to_si;
    if (!std::isfinite(value_si)) return failure(text, d, "the number is out of range");
    return {ParsedQuantity{value_si, std::string(symbol)}, {}};
}

}  // namespace phugoid::io
