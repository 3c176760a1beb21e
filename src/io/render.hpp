// Renders analyses as text tables, CSV and JSON with the names of the README, "Output". Pure: returns
// text or JSON; the command layer decides where it goes.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/case.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {

// "ok", or a short reason such as "no_trim: alpha 31.2 deg > alpha_max 26 deg".
std::string status_text(const Analysis& analysis);

// One column of the summary CSV (analyze and sweep): its README ("Output") name and its value.
struct SummaryColumn {
    std::string_view name;
    std::function<Cell(const Analysis&)> value;
};
// The columns of the README ("Output"), in order, from name to status.
const std::vector<SummaryColumn>& summary_columns();
const SummaryColumn* find_summary_column(std::string_view name);

// One row per analysis, with the summary columns.
Table summary_table(const std::vector<const Analysis*>& analyses);
// name,perturbation,variable,A,B,C,K,psi_deg,psi_cos_deg: one row per perturbation and variable.
Table responses_table(const Analysis& analysis);

nlohmann::json analysis_json(const Analysis& analysis);

// The human report: every section of the analysis as aligned tables with units.
std::string analysis_text(const Case& c, const Analysis& analysis);

// ISA table from `from_m` to `to_m` by `step_m` (stop included).
Table atmosphere_table(double from_m, double to_m, double step_m, double isa_offset_K);

}  // namespace phugoid::io
