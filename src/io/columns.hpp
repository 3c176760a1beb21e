// The one registry of the summary columns (analyze --format csv, sweep, phugoid columns): each
// column's name, unit, meaning and reader. Adding a column is one entry in columns.cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/analysis.hpp"

namespace phugoid::io {

// A number column's reader over consecutive analyses, into values[k] and present[k] (1 where the
// quantity exists): made from the reader's type, so that a sweep's batch of rows costs one call
// per column rather than one per value.
// Batch readers: 1.05x on bench-sweep's 10^6-point CG sweep, --threads 1 (tests/benchmarks/README.md).
using NumbersReader = void (*)(std::span<const Analysis> analyses, double* values, unsigned char* present);
template <class Read>
void read_numbers(std::span<const Analysis> analyses, double* values, unsigned char* present) {
    for (std::size_t k = 0; k < analyses.size(); ++k) present[k] = Read{}(analyses[k], values[k]) ? 1 : 0;
}

struct Column {
    std::string_view name;
    std::string_view unit;     // SI, "1" for a pure number, empty for text
    std::string_view meaning;  // one line
    // Exactly one reader is set. A number is written to `value`, and false returned where the
    // quantity does not exist (no trim, no complex pair): no std::optional crosses the call, which
    // the sweep makes for every column of every point.
    bool (*number)(const Analysis&, double& value) = nullptr;
    // Text: a view of the analysis, of a literal or of `scratch` (reused, so a row allocates nothing).
    std::string_view (*text)(const Analysis&, std::string& scratch) = nullptr;
    // Written only for a case with pitch data or stability derivatives (Analysis::full_model_case),
    // after the columns of every case: a CG-only case keeps its columns.
    bool full_model = false;
    // A full-model column: the parts of the full analysis its reader needs beyond the modes (a
    // sweep computes only those of its columns).
    FullParts full_parts = full_part_none;
    // `number` over consecutive analyses (null for a text column).
    NumbersReader numbers = nullptr;
    // A text column whose value is a number or a word (a flying-qualities level: 1, 2, 3 or "below
    // level 3"): JSON writes the number as a number, as analyze's JSON does, and the word as a string.
    bool json_number_when_numeric = false;

    // A number column; `read` is a lambda without captures, as are all of the registry's.
    template <class Read>
        requires std::is_invocable_r_v<bool, Read, const Analysis&, double&>
    constexpr Column(std::string_view name_, std::string_view unit_, std::string_view meaning_, Read,
                     std::nullptr_t = nullptr, bool full_model_ = false, FullParts full_parts_ = full_part_none)
        : name(name_), unit(unit_), meaning(meaning_), number(+Read{}), full_model(full_model_),
          full_parts(full_parts_), numbers(&read_numbers<Read>) {}
    // A text column.
    template <class Text>
        requires std::is_invocable_r_v<std::string_view, Text, const Analysis&, std::string&>
    constexpr Column(std::string_view name_, std::string_view unit_, std::string_view meaning_, std::nullptr_t, Text,
                     bool full_model_ = false, FullParts full_parts_ = full_part_none,
                     bool json_number_when_numeric_ = false)
        : name(name_), unit(unit_), meaning(meaning_), text(+Text{}), full_model(full_model_), full_parts(full_parts_),
          json_number_when_numeric(json_number_when_numeric_) {}

    std::optional<double> value(const Analysis& analysis) const {
        double x = 0.0;
        return number != nullptr && number(analysis, x) ? std::optional(x) : std::nullopt;
    }
};

// The columns of every case, in output order: name to status (the contract's), then the damping
// columns of `damp` (natural_frequency_rad_s to rel_error_period_lanchester).
std::span<const Column> columns();
// The columns of one case: those of every case, and the full-model columns when `full_model`.
std::span<const Column> columns(bool full_model);
const Column* find_column(std::string_view name);

// "ok", or a short reason such as "no_trim: alpha 31.2 deg > alpha_max 26 deg": from the outcome's
// enums and stored numbers only, never from a message.
std::string_view status_text(const Analysis& analysis, std::string& scratch);
std::string status_text(const Analysis& analysis);

// "stable", "neutral" or "unstable": the CSV column and the JSON roots.stability.
std::string_view stability_text(Stability stability);

}  // namespace phugoid::io
