#include "io/trim_warnings.hpp"

#include <algorithm>
#include <string>
#include <variant>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/input_warning.hpp"
#include "io/number_format.hpp"
#include "io/sweep_spec.hpp"

namespace phugoid::io {
namespace {

std::string number(double x) {
    return format_significant(x, 6);
}

std::string degrees(double rad) {
    return number(rad * constants::rad_deg);
}

// The messages, from how the offending quantity "is": "is 71.2 deg, above 30 deg" for one trim,
// "is above 30 deg at 3 of the 10 points (...)" for a sweep.
std::string high_alpha_message(std::string_view is) {
    return fmt::format("not given, and the trim angle of attack {}: linear lift and parabolic drag do not hold there",
                       is);
}

std::string high_mach_message(const Aircraft& aircraft, std::string_view is) {
    if (has_mach_derivatives(aircraft))
        return fmt::format("the flight Mach number {}: the flow is supersonic and the models are subsonic (a "
                           "parabolic polar; CL_M, CD_M and Cm_M are linear corrections about the trim Mach, for the "
                           "full model)",
                           is);
    return fmt::format("the flight Mach number {}, and the aircraft has no Mach derivatives (CL_M, CD_M, Cm_M): "
                       "its polar, C_L and C_D of alpha alone, is incompressible, which holds up to about M = {}",
                       is, number(incompressible_mach_max));
}

// The key that sets the flight Mach number: condition.mach or condition.speed.
std::string mach_key(const Condition& condition) {
    return condition.mach ? "condition.mach" : "condition.speed";
}

// "is above 30 deg at 3 of the 10 points (31.2 to 71.2 deg; the first: ...)".
std::string sweep_extent(std::string_view limit, const CaveatTally& t, std::size_t points, std::string_view low,
                         std::string_view high, std::string_view unit, std::string_view first) {
    const std::string extent = t.count == 1 || low == high ? fmt::format("{}{}", low, unit)
                                                           : fmt::format("{} to {}{}", low, high, unit);
    return fmt::format("is above {} at {} of the {} points ({}; {}: {})", limit, t.count, points, extent,
                       t.count == 1 ? "at" : "the first", first);
}

// The varied keys' values at point `point`: "aircraft.CL_alpha=0.03, condition.speed=100 m/s".
std::string point_text(std::span<const SweepAxis> axes, const Grid& grid, std::size_t point) {
    std::vector<std::size_t> indices;
    grid.indices(point, indices);
    std::string text;
    for (std::size_t a = 0; a < axes.size(); ++a) {
        const SweepAxis& axis = axes[a];
        const std::size_t i = indices[a];
        std::string value;
        if (axis.has_unit_column()) {
            value = fmt::format("{} {}", format_roundtrip(axis.in_unit(i)), axis.unit);
        } else {
            const Cell cell = axis.column(i);
            if (const double* x = std::get_if<double>(&cell)) value = format_roundtrip(*x);
            else if (const std::string* s = std::get_if<std::string>(&cell)) value = *s;
        }
        text += fmt::format("{}{}={}", a == 0 ? "" : ", ", axis.key.path(), value);
    }
    return text;
}

}  // namespace

std::vector<InputError> trim_warnings(const Case& c, const TrimResult& trim, const Location& where) {
    std::vector<InputError> out;
    if (!c.aircraft || !c.condition) return out;
    const Aircraft& aircraft = *c.aircraft;
    if (trim.caveats.high_alpha) {
        out.emplace_back(where, "aircraft.alpha_max",
                         high_alpha_message(fmt::format("is {} deg, above {} deg", degrees(trim.alpha_rad),
                                                        degrees(suspicious_trim_alpha_rad))));
    }
    if (trim.caveats.high_mach) {
        const std::string is =
            c.condition->mach
                ? fmt::format("is {}, above {}", number(trim.mach), number(polar_mach_limit(aircraft)))
                : fmt::format("is {} (V/a, a = {} m/s), above {}", number(trim.mach),
                              number(trim.speed_mps / trim.mach), number(polar_mach_limit(aircraft)));
        out.emplace_back(where, mach_key(*c.condition), high_mach_message(aircraft, is));
    }
    return out;
}

void warn_of_trim(const Case& c, const TrimResult& trim, const Location& where) {
    for (const InputError& w : trim_warnings(c, trim, where)) warn(w);
}

void CaveatTally::add(double value, std::size_t point) {
    ++count;
    low = std::min(low, value);
    high = std::max(high, value);
    first = std::min(first, point);
}

void CaveatTally::merge(const CaveatTally& other) {
    count += other.count;
    low = std::min(low, other.low);
    high = std::max(high, other.high);
    first = std::min(first, other.first);
}

void TrimCaveatTally::merge(const TrimCaveatTally& other) {
    high_alpha.merge(other.high_alpha);
    high_mach.merge(other.high_mach);
}

std::vector<InputError> sweep_trim_warnings(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                                            const TrimCaveatTally& tally, std::size_t points) {
    std::vector<InputError> out;
    if (!base.aircraft || !base.condition) return out;
    const Location where{"--vary", 0, 0};
    if (const CaveatTally& t = tally.high_alpha; t.count > 0) {
        const std::string limit = fmt::format("{} deg", degrees(suspicious_trim_alpha_rad));
        out.emplace_back(where, "aircraft.alpha_max",
                         high_alpha_message(sweep_extent(limit, t, points, degrees(t.low), degrees(t.high), " deg",
                                                         point_text(axes, grid, t.first))));
    }
    if (const CaveatTally& t = tally.high_mach; t.count > 0) {
        // The key that sets the Mach number: the varied one of condition.speed and condition.mach, else the case's.
        std::string key = mach_key(*base.condition);
        for (const SweepAxis& axis : axes)
            if (axis.key.path() == "condition.mach" || axis.key.path() == "condition.speed") key = axis.key.path();
        // The aircraft at the first such point: its Mach derivatives may be varied.
        Case first = base;
        std::vector<std::size_t> indices;
        grid.indices(t.first, indices);
        for (std::size_t a = 0; a < axes.size(); ++a) axes[a].set(first, indices[a]);
        out.emplace_back(where, key,
                         high_mach_message(*first.aircraft,
                                           sweep_extent(number(polar_mach_limit(*first.aircraft)), t, points,
                                                        number(t.low), number(t.high), "",
                                                        point_text(axes, grid, t.first))));
    }
    return out;
}

}  // namespace phugoid::io
