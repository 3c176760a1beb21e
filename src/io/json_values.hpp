// JSON pieces shared by the renderers (render_analysis.cpp, render_full_report.cpp): an optional
// number as a number or null, and a matrix as an array of rows (with -0 written as 0).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace phugoid::io {

inline nlohmann::json value(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); }

nlohmann::json matrix_json(const auto& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j) == 0.0 ? 0.0 : m(i, j));
        rows.push_back(row);
    }
    return rows;
}

}  // namespace phugoid::io
