// The --vary KEY=SPEC arguments of phugoid sweep: SPEC is a range start:stop:step (the stop
// included, an optional unit after it) or a comma list, each value validated by the case loader's
// schema (case_key.hpp's CaseKey) before the sweep starts.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/case.hpp"
#include "core/sweep.hpp"
#include "io/case_key.hpp"
#include "io/case_loader.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {

// One varied key and its values.
struct SweepAxis {
    std::string argument;  // KEY=SPEC as given
    CaseKey key;
    // A range: value i is range->at(i) in the SPEC's unit (start + i step computed in decimal, as
    // written), range->at(i) * to_si in SI (the product parse_quantity forms for "<value> <unit>",
    // so a point equals --set KEY="<value> <unit>").
    std::optional<Range> range;
    double to_si = 1.0;
    std::string unit;  // as written after the range or the list's last item, or empty
    // A range: the decimal places of its start and step as written; -1: unknown. Only a range beyond
    // decimal_range's whole numbers (range->places < 0, a sum of doubles) is rounded to them.
    int decimals = -1;
    // A list: the validated values, and what the key's column shows for each (an SI number, or
    // the text of an engine preset, an atmosphere model or a name).
    std::vector<CaseValue> values;
    std::vector<Cell> shown;
    std::vector<double> written;  // a list with a unit: each value in that unit, as written

    std::size_t size() const { return range ? range->count : values.size(); }
    void set(Case& c, std::size_t i) const {
        if (range)
            key.set(c, range->at(i) * to_si);
        else
            key.set(c, values[i]);
    }
    // The key's column at value i: a number in SI units, or text.
    Cell column(std::size_t i) const { return range ? Cell(range->at(i) * to_si) : shown[i]; }
    // With a unit given: the column "<key>_<unit>" beside the key's, the value in that unit, the
    // unit named as in a column (units.hpp: condition.speed_kmh for km/h, whatever its spelling).
    bool has_unit_column() const { return !unit.empty(); }
    std::string unit_column_name() const { return key.path() + "_" + std::string(io::unit_column_name(unit)); }
    // Value i in the unit: start + i step in decimal (so 0:1:0.1 shows 0.3, not
    // 0.30000000000000004), or the list's number as written.
    double in_unit(std::size_t i) const;
};

// Parses and validates one --vary argument for `base` (the loaded case). Throws InputError naming
// the argument: an unknown key (with the nearest valid one), a malformed SPEC (a range with a
// comma: "use '.' for decimals"), a zero or negative step, an empty range, more than
// max_sweep_points values, a value the key does not accept, or a value repeated in a list (with
// the same hint when the list reads as decimal commas, 0,4,0,5).
SweepAxis parse_vary(const Case& base, std::string_view argument);

// parse_vary() of each --vary argument, in order. Throws InputError for a key varied twice, for
// condition.speed varied with condition.mach (each drops the other), or for more than
// max_sweep_points points in all.
std::vector<SweepAxis> parse_axes(const Case& base, const std::vector<std::string>& arguments);

}  // namespace phugoid::io
