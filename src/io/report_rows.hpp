// The pieces of the terminal report's tables (analyze's CG and full-model sections): a quantity's row,
// a number and a section, all at the report's digits (6 significant, or --precision's).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/number_format.hpp"

namespace phugoid::io::report {

using Row = std::vector<Cell>;

// label, value, unit, remark
inline Row quantity(std::string label, const std::optional<double>& x, std::string unit, std::string remark = {}) {
    return {std::move(label), cell(x), std::move(unit), std::move(remark)};
}
inline std::string number(double x) { return format_significant(x, table_digits()); }
inline std::string section(const Table& t) { return to_text(t, table_digits()) + '\n'; }

}  // namespace phugoid::io::report
