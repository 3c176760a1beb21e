// Renders analyses as text tables, CSV and JSON with the names of the README ("Output"). Pure: returns
// text or JSON; the command layer decides where it goes.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/case.hpp"
#include "io/columns.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {

// A column's value as a table cell (empty where the quantity does not exist).
Cell column_cell(const Column& column, const Analysis& analysis);
// One row per analysis, with the columns of columns.hpp, or those `chosen` (analyze --columns).
Table summary_table(const std::vector<const Analysis*>& analyses);
Table summary_table(const std::vector<const Analysis*>& analyses, const std::vector<const Column*>& chosen);
// phugoid columns: name, unit, meaning, one row per column (unit empty for text), the full-model
// columns (written for a case with pitch data) last.
Table columns_table();
// name,perturbation,variable,A,B,C,K,psi_deg,psi_cos_deg: one row per perturbation and variable.
Table responses_table(const Analysis& analysis);

nlohmann::json analysis_json(const Analysis& analysis);

// The human report: every section of the analysis as aligned tables with units.
std::string analysis_text(const Case& c, const Analysis& analysis);

// ISA table from `from_m` to `to_m` by `step_m` (stop included).
Table atmosphere_table(double from_m, double to_m, double step_m, double isa_offset_K);
// The same on a grid given in another length unit (feet): the points are from + i*step in that
// unit, and a last column altitude_<unit_column> holds them as they are.
struct AltitudeGrid {
    double from = 0.0, to = 0.0, step = 0.0;  // in the unit
    double unit_m = 1.0;                      // metres per unit
    std::string unit_column;                  // "ft"; empty: metres, no extra column
};
Table atmosphere_table(const AltitudeGrid& grid, double isa_offset_K);

}  // namespace phugoid::io
