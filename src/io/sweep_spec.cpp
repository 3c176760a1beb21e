#include "io/sweep_spec.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "io/case_schema.hpp"
#include "io/input_error.hpp"
#include "io/input_warning.hpp"
#include "io/units.hpp"

namespace phugoid::io {
namespace {

constexpr std::string_view spec_forms =
    "a range start:stop:step with an optional unit after it (\"0:12000:3000\", \"0:40000:1000 ft\") or a comma "
    "list (\"rocket,ramjet\", \"3000,6000 ft\")";

bool is_space(char c) { return c == ' ' || c == '\t'; }

// The text with its surrounding spaces removed, and where it starts in `outer`.
struct Piece {
    std::string_view text;
    std::size_t offset;  // in the whole argument
};

Piece trimmed(std::string_view s, std::size_t offset) {
    while (!s.empty() && is_space(s.front())) {
        s.remove_prefix(1);
        ++offset;
    }
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return {s, offset};
}

Location at(std::size_t offset) { return {"--vary", 1, static_cast<int>(offset) + 1}; }

// Splits at the separator, outside {...}, [...] and quotes (so that an engine given as
// {n_V: 0, n_rho: 1} is one item of a list).
std::vector<Piece> split_top_level(Piece whole, char separator) {
    std::vector<Piece> pieces;
    int depth = 0;
    char quote = 0;
    std::size_t start = 0;
    for (std::size_t i = 0; i < whole.text.size(); ++i) {
        const char c = whole.text[i];
        if (quote != 0) {
            if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '{' || c == '[') {
            ++depth;
        } else if ((c == '}' || c == ']') && depth > 0) {
            --depth;
        } else if (c == separator && depth == 0) {
            pieces.push_back(trimmed(whole.text.substr(start, i - start), whole.offset + start));
            start = i + 1;
        }
    }
    pieces.push_back(trimmed(whole.text.substr(start), whole.offset + start));
    return pieces;
}

// A bare number of the SPEC (no unit), by the quantity grammar, so "1e3", "+5" and the messages
// are those of the case files.
double number(const Piece& p, std::string_view what, const std::string& key) {
    const QuantityResult r = parse_quantity(p.text, Dimension::dimensionless);
    if (!r.quantity) {
        throw InputError(at(p.offset), key,
                         fmt::format("the {} of the range: {}{}", what, r.error,
                                     r.error.find("no unit") != std::string::npos
                                         ? "; the unit goes after the step, as in 0:40000:1000 ft"
                                         : ""));
    }
    return r.quantity->value_si;
}

// The decimal a bare number of the SPEC is, read as number() reads it ("+5", "0.25", ".5", "1.5e3",
// "-6e-6"), trailing zeros dropped ("0.10" is {1, -1}); empty for any other text and for more
// significant digits than 64 bits hold (such a range then sums doubles).
std::optional<Decimal> decimal(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
    const bool negative = !text.empty() && text.front() == '-';
    if (negative) text.remove_prefix(1);
    constexpr std::int64_t max = std::numeric_limits<std::int64_t>::max();
    std::int64_t digits = 0;
    long exponent = 0;
    int zeros = 0;  // zeros read and not yet in `digits`: they count only if a digit follows
    bool any_digit = false, point = false;
    std::size_t i = 0;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '.' && !point) {
            point = true;
            continue;
        }
        if (c < '0' || c > '9') break;
        any_digit = true;
        if (point) --exponent;
        if (c == '0') {
            ++zeros;
            continue;
        }
        for (; zeros > 0; --zeros) {
            if (digits > max / 10) return std::nullopt;
            digits *= 10;
        }
        const int d = c - '0';
        if (digits > (max - d) / 10) return std::nullopt;
        digits = digits * 10 + d;
    }
    if (!any_digit) return std::nullopt;
    exponent += zeros;
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::string_view power = text.substr(i + 1);
        if (power.size() > 1 && power.front() == '+' && power[1] != '-') power.remove_prefix(1);
        int e = 0;
        const auto [end, ec] = std::from_chars(power.data(), power.data() + power.size(), e);
        if (ec != std::errc() || end == power.data() || e > 100000 || e < -100000) return std::nullopt;
        exponent += e;
        i = text.size() - static_cast<std::size_t>(power.data() + power.size() - end);
    }
    if (i != text.size()) return std::nullopt;
    if (digits == 0) return Decimal{0, 0};
    return Decimal{negative ? -digits : digits, static_cast<int>(exponent)};
}

// The digits after the decimal point of a plain decimal ("0.25" -> 2, "1000" -> 0); -1 for an
// exponent form or more than 9 places (no rounding then).
int decimal_places(std::string_view text) {
    if (text.find_first_of("eE") != std::string_view::npos) return -1;
    const std::size_t point = text.find('.');
    if (point == std::string_view::npos) return 0;
    const auto places = static_cast<int>(text.size() - point - 1);
    return places <= 9 ? places : -1;
}

// The values of an axis given as bare numbers that are implausible in SI units (as a case file's
// bare number is checked: case_schema.hpp's implausible_bare_number), found while the axis is
// parsed and warned about once for the whole axis: how many, their extent and the first one's words.
class ImplausibleValues {
public:
    explicit ImplausibleValues(const CaseKey& key)
        : key_(key), check_(key.dimension() && key.plausible() != nullptr
                                ? std::optional<BareNumberCheck>(BareNumberCheck(*key.dimension(), *key.plausible()))
                                : std::nullopt) {}
    bool active() const { return check_.has_value(); }
    // A bare number of the axis (its SI value), its text made only for the first one that is implausible.
    template <class Text>
    void check(double value, const Text& text, const Location& where) {
        if (!check_->implausible(value)) return;
        if (count_ == 0) {
            first_ = low_ = high_ = value;
            first_text_ = text();
            first_where_ = where;
        }
        ++count_;
        low_ = std::min(low_, value);
        high_ = std::max(high_, value);
    }
    // One warning for the axis of `values` values given by --vary `argument`, if any is implausible.
    void warn_once(std::size_t values, std::string_view argument) const {
        if (count_ == 0) return;
        const std::string reason = implausible_bare_number(first_text_, first_, *key_.dimension(), *key_.plausible());
        const std::string which =
            values == 1     ? std::string()
            : count_ == 1   ? fmt::format("1 of the {} values of ", values)
            : low_ == high_ ? fmt::format("{} of the {} values of ", count_, values)
                            : fmt::format("{} of the {} values, {} to {}, of ", count_, values, format_roundtrip(low_),
                                          format_roundtrip(high_));
        warn(InputError(first_where_, key_.path(), fmt::format("{} ({}--vary {})", reason, which, in_quotes(argument))));
    }

private:
    const CaseKey& key_;
    std::optional<BareNumberCheck> check_;
    std::size_t count_ = 0;
    double first_ = 0.0, low_ = 0.0, high_ = 0.0;
    std::string first_text_;
    Location first_where_;
};

void parse_range(SweepAxis& axis, Piece spec, const std::string& key, ImplausibleValues& implausible) {
    const std::vector<Piece> parts = split_top_level(spec, ':');
    if (parts.size() != 3) {
        throw InputError(at(spec.offset), key,
                         fmt::format("expected a range start:stop:step, got {}", in_quotes(spec.text)));
    }
    if (!axis.key.dimension()) {
        throw InputError(at(spec.offset), key,
                         "takes no range start:stop:step (it is not a number); give a comma list such as " +
                             std::string(axis.key.example_list()));
    }
    const Dimension dimension = *axis.key.dimension();
    // The step may carry the unit of the whole range: "1000 ft".
    Piece step_part = parts[2];
    Piece unit_part{{}, spec.offset + spec.text.size()};
    for (std::size_t i = 0; i < step_part.text.size(); ++i) {
        if (is_space(step_part.text[i])) {
            unit_part = trimmed(step_part.text.substr(i), step_part.offset + i);
            step_part = trimmed(step_part.text.substr(0, i), step_part.offset);
            break;
        }
    }
    const double start = number(parts[0], "start", key);
    const double stop = number(parts[1], "stop", key);
    const double step = number(step_part, "step", key);
    if (!unit_part.text.empty()) {
        axis.unit = std::string(unit_part.text);
        const std::string example = fmt::format("{} {}", parts[0].text, axis.unit);
        const QuantityResult unit = parse_quantity(example, dimension);
        if (!unit.quantity) throw InputError(at(unit_part.offset), key, unit.error);
        axis.to_si = parse_quantity("1 " + axis.unit, dimension).quantity->value_si;
    }
    if (!(step > 0.0)) {
        throw InputError(at(step_part.offset), key,
                         fmt::format("the step of the range must be > 0, got {}", in_quotes(step_part.text)));
    }
    // In decimal, as written: 1.7:12.2:0.3 km has its 11 km point at 11 km, not 10.999999999999998
    // km (which the ISA puts in the troposphere), and -0.3:0.3:0.1 has 0, not 5.6e-17. Sums of
    // doubles only where the whole numbers would not be exact.
    const std::optional<Decimal> start_decimal = decimal(parts[0].text), stop_decimal = decimal(parts[1].text),
                                 step_decimal = decimal(step_part.text);
    const std::optional<Range> exact = start_decimal && stop_decimal && step_decimal
                                           ? decimal_range(*start_decimal, *stop_decimal, *step_decimal)
                                           : std::nullopt;
    const double count = exact ? static_cast<double>(exact->count) : range_count(start, stop, step);
    if (stop < start || count < 1.0) {
        throw InputError(at(parts[1].offset), key,
                         fmt::format("empty range: the stop {} is below the start {}", in_quotes(parts[1].text),
                                     in_quotes(parts[0].text)));
    }
    if (!(count <= max_sweep_points)) {
        throw InputError(at(step_part.offset), key,
                         fmt::format("the range has {} points, more than the limit of {:.0f}",
                                     format_significant(count, 6), max_sweep_points));
    }
    // Not `exact ? *exact : Range{...}`: copied through the conditional, GCC 12 at -O1 (the TSan
    // build) takes the optional's Range for possibly uninitialized (-Wmaybe-uninitialized).
    if (exact)
        axis.range = exact;
    else
        axis.range = Range{start, step, static_cast<std::size_t>(count)};
    if (const int a = decimal_places(parts[0].text), b = decimal_places(step_part.text); a >= 0 && b >= 0)
        axis.decimals = std::max(a, b);
    // Every value is checked once by the schema, before the sweep starts.
    for (std::size_t i = 0; i < axis.range->count; ++i) {
        const double value = axis.range->at(i);
        if (axis.key.accepts(value * axis.to_si)) continue;
        const std::string shown = axis.unit.empty() ? format_roundtrip(value)
                                                    : format_roundtrip(value) + " " + axis.unit;
        axis.key.check(value * axis.to_si, shown, at(spec.offset));
    }
    // A range without a unit is bare numbers, as plausible as the case file's: every value checked,
    // at two comparisons each.
    if (axis.unit.empty() && implausible.active()) {
        for (std::size_t i = 0; i < axis.range->count; ++i) {
            const double value = axis.range->at(i);
            implausible.check(value, [&] { return format_roundtrip(value); }, at(spec.offset));
        }
    }
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A number's SPEC with both ':' and ',' (outside braces and quotes) is no range and no list:
// "100:200:0,5" is a range with a decimal comma (which would read as the list of "100:200:0" and
// 5, and fail on the unit ":200:0"), located at its first comma.
[[noreturn]] void reject_range_with_commas(Piece spec, const std::string& key) {
    std::string with_points(spec.text);
    std::optional<std::size_t> first_comma;
    for (std::size_t i = 1; i + 1 < with_points.size(); ++i) {
        if (with_points[i] != ',' || !is_digit(with_points[i - 1]) || !is_digit(with_points[i + 1])) continue;
        with_points[i] = '.';
        if (!first_comma) first_comma = i;
    }
    if (first_comma) {
        throw InputError(at(spec.offset + *first_comma), key,
                         fmt::format("a comma in the range {} (a range takes no list); use '.' for decimals, as "
                                     "in {}",
                                     in_quotes(spec.text), with_points));
    }
    throw InputError(at(spec.offset), key,
                     fmt::format("expected {}, not both: got {}", spec_forms, in_quotes(spec.text)));
}

// "0,4,0,5" read with decimal commas, "0.4,0.5": when every other comma, with no space around it,
// joins a whole number to digits (the last of which may carry the list's unit). Empty otherwise.
std::string with_decimal_points(const std::vector<Piece>& items) {
    if (items.size() % 2 != 0) return {};
    std::vector<std::string> numbers;
    for (std::size_t i = 0; i < items.size(); i += 2) {
        const Piece& whole = items[i];
        const Piece& fraction = items[i + 1];
        if (fraction.offset != whole.offset + whole.text.size() + 1) return {};  // "0, 4" is a list
        std::string_view sign_off = whole.text;
        if (!sign_off.empty() && (sign_off.front() == '-' || sign_off.front() == '+')) sign_off.remove_prefix(1);
        if (sign_off.empty() || !std::all_of(sign_off.begin(), sign_off.end(), is_digit)) return {};
        const std::size_t digits = std::min(fraction.text.find_first_not_of("0123456789"), fraction.text.size());
        if (digits == 0) return {};
        if (digits < fraction.text.size() && (i + 2 != items.size() || !is_space(fraction.text[digits]))) return {};
        numbers.push_back(fmt::format("{}.{}", whole.text, fraction.text));
    }
    return fmt::format("{}", fmt::join(numbers, ","));
}

// Whether two values of a list are the same point: the same number, name or model, or the same
// engine law under the same name (turboprop and piston share their exponents, not their column).
bool same_value(CaseKey::Kind kind, const CaseValue& a, const CaseValue& b) {
    switch (kind) {
        case CaseKey::Kind::quantity: return a.number == b.number;
        case CaseKey::Kind::name: return a.text == b.text;
        case CaseKey::Kind::engine:
            return a.engine.n_V == b.engine.n_V && a.engine.n_rho == b.engine.n_rho &&
                   a.engine.preset == b.engine.preset;
        case CaseKey::Kind::atmosphere: return a.atmosphere == b.atmosphere;
        case CaseKey::Kind::category: return a.category == b.category;
        case CaseKey::Kind::airplane_class: return a.airplane_class == b.airplane_class;
    }
    return false;
}

bool is_bare_number(std::string_view text) {
    const QuantityResult r = parse_quantity(text, Dimension::dimensionless);
    return r.quantity.has_value();
}

void parse_list(SweepAxis& axis, Piece spec, const std::string& key, ImplausibleValues& implausible) {
    std::vector<Piece> items = split_top_level(spec, ',');
    for (const Piece& item : items) {
        if (item.text.empty()) {
            throw InputError(at(item.offset), key,
                             fmt::format("empty item in the list {}; expected {}", in_quotes(spec.text), spec_forms));
        }
    }
    // "3000,6000,9000 ft": a unit after the last item applies to every bare number before it.
    std::string unit;
    const std::optional<Dimension> dimension = axis.key.dimension();
    if (dimension) {
        const QuantityResult last = parse_quantity(items.back().text, *dimension);
        bool all_bare = true;
        for (std::size_t i = 0; i + 1 < items.size(); ++i) all_bare = all_bare && is_bare_number(items[i].text);
        if (last.quantity && !last.quantity->unit.empty() && all_bare) unit = last.quantity->unit;
    }
    axis.unit = unit;
    if (!unit.empty()) axis.to_si = parse_quantity("1 " + unit, *dimension).quantity->value_si;
    // A list of numbers that reads as decimal commas ("aircraft.k=0,4,0,5") gets the hint with
    // whatever error it gives: most often a repeated value.
    const std::string decimal_points = dimension ? with_decimal_points(items) : std::string();
    auto hint = [&](const std::string& message) {
        return decimal_points.empty() ? message
                                      : fmt::format("{}; use '.' for decimals, as in {}", message, decimal_points);
    };
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const std::string text =
            unit.empty() || i + 1 == items.size() ? std::string(items[i].text) : fmt::format("{} {}", items[i].text, unit);
        texts.push_back(text);
        CaseValue value;
        try {
            value = axis.key.parse(text, at(items[i].offset));
        } catch (const InputError& e) {
            throw InputError(e.where(), e.key_path(), hint(e.message()));
        }
        // A value twice is a point computed twice, and most often a typo (a decimal comma).
        for (std::size_t j = 0; j < axis.values.size(); ++j) {
            if (!same_value(axis.key.kind(), axis.values[j], value)) continue;
            const std::string repeats =
                texts[j] == text ? std::string() : fmt::format(", the same as {}", in_quotes(texts[j]));
            throw InputError(at(items[i].offset), key,
                             hint(fmt::format("the value {} is repeated in the list {} (items {} and {}{})",
                                              in_quotes(text), in_quotes(spec.text), j + 1, i + 1, repeats)));
        }
        if (implausible.active() && is_bare_number(text))
            implausible.check(value.number, [&] { return text; }, at(items[i].offset));
        if (!unit.empty()) {
            std::string_view bare = items[i].text;
            if (i + 1 == items.size()) bare = trimmed(bare.substr(0, bare.size() - unit.size()), 0).text;
            const QuantityResult number = parse_quantity(bare, Dimension::dimensionless);
            axis.written.push_back(number.quantity ? number.quantity->value_si : value.number / axis.to_si);
        }
        switch (axis.key.kind()) {
            case CaseKey::Kind::quantity: axis.shown.emplace_back(value.number); break;
            case CaseKey::Kind::name: axis.shown.emplace_back(value.text); break;
            case CaseKey::Kind::engine:  // a preset's name, or the {n_V: ..., n_rho: ...} as written
                axis.shown.emplace_back(value.engine.preset.empty() ? text : value.engine.preset);
                break;
            case CaseKey::Kind::atmosphere:
            case CaseKey::Kind::category:
            case CaseKey::Kind::airplane_class: axis.shown.emplace_back(text); break;
        }
        axis.values.push_back(std::move(value));
    }
}

}  // namespace

double SweepAxis::in_unit(std::size_t i) const {
    if (!range) return written[i];
    const double value = range->at(i);
    if (range->places >= 0 || decimals < 0) return value;  // computed in decimal already, or no decimals known
    const double scale = std::pow(10.0, decimals);
    const double scaled = std::round(value * scale);
    // Beyond 2^53 the scaled value is no longer an exact integer: keep the sum.
    return std::abs(scaled) < 9007199254740992.0 ? scaled / scale : value;
}

SweepAxis parse_vary(const Case& base, std::string_view argument) {
    SweepAxis axis;
    std::optional<ImplausibleValues> implausible;
    try {
        const std::size_t equals = argument.find('=');
        if (equals == std::string_view::npos || equals == 0) {
            throw InputError(at(0), "",
                             fmt::format("expected KEY=SPEC such as \"condition.altitude=0:12000:3000\", got {}",
                                         in_quotes(argument)));
        }
        axis.argument = std::string(argument);
        axis.key = compile_key(base, argument.substr(0, equals), at(0));
        implausible.emplace(axis.key);
        const std::string& key = axis.key.path();
        const Piece spec = trimmed(argument.substr(equals + 1), equals + 1);
        if (spec.text.empty()) {
            throw InputError(at(spec.offset), key, fmt::format("expected {}, got an empty value", spec_forms));
        }
        const char first = spec.text.front();
        const bool structured = first == '{' || first == '[' || first == '"' || first == '\'';
        const bool colons = split_top_level(spec, ':').size() > 1, commas = split_top_level(spec, ',').size() > 1;
        if (!structured && colons && commas && axis.key.dimension()) reject_range_with_commas(spec, key);
        if (!structured && !commas && colons)
            parse_range(axis, spec, key, *implausible);
        else
            parse_list(axis, spec, key, *implausible);
    } catch (const InputError& e) {
        throw InputError(e.where(), e.key_path(), fmt::format("{} (in --vary {})", e.message(), in_quotes(argument)));
    }
    // Outside the try: under --strict the warning is the error, worded as it is.
    implausible->warn_once(axis.size(), argument);
    return axis;
}

std::vector<SweepAxis> parse_axes(const Case& base, const std::vector<std::string>& arguments) {
    std::vector<SweepAxis> axes;
    double points = 1.0;
    for (const std::string& argument : arguments) {
        SweepAxis axis = parse_vary(base, argument);
        for (const SweepAxis& earlier : axes) {
            if (earlier.key.path() == axis.key.path()) {
                throw InputError({"--vary", 0, 0}, axis.key.path(),
                                 fmt::format("varied twice (in --vary {} and --vary {})", in_quotes(earlier.argument),
                                             in_quotes(argument)));
            }
            // Each drops the other at every point: the rows would show values of the earlier one
            // that were never used.
            if (axis.key.is_alternative_to(earlier.key)) {
                throw InputError({"--vary", 0, 0}, axis.key.path(),
                                 fmt::format("varied together with {} (in --vary {} and --vary {}): the two set the "
                                             "same quantity, the trim speed V_e = M a; vary one of them",
                                             earlier.key.path(), in_quotes(earlier.argument), in_quotes(argument)));
            }
        }
        points *= static_cast<double>(axis.size());
        axes.push_back(std::move(axis));
    }
    if (points > max_sweep_points) {
        std::vector<std::string> parts;
        for (const SweepAxis& axis : axes) parts.push_back(fmt::format("{} ({})", in_quotes(axis.argument), axis.size()));
        throw InputError({"--vary", 0, 0}, "",
                         fmt::format("the sweep has {} points, more than the limit of {:.0f}: --vary {}",
                                     format_significant(points, 6), max_sweep_points, fmt::join(parts, " x --vary ")));
    }
    return axes;
}

}  // namespace phugoid::io
