// The columns of `phugoid analyze` and `phugoid sweep`, name and SI unit, in order, as README.md
// ("Output") and the interface fix them: written out here once, independently of the registry
// (io/columns.hpp) the tests check against it, for every test that needs them.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace phugoid::test {

// The summary columns of every case: the contract's 28 (name .. status), then the table of `damp`.
inline const std::vector<std::pair<std::string, std::string>> summary_columns{
    {"name", ""},           {"altitude_m", "m"},      {"speed_mps", "m/s"},     {"mach", "1"},
    {"density_kg_m3", "kg/m^3"}, {"rho_H_per_m", "1/m"}, {"alpha_deg", "deg"},   {"CL", "1"},
    {"CD", "1"},            {"thrust_N", "N"},        {"E_prime", "1"},         {"n_V", "1"},
    {"n_rho", "1"},         {"A1", "1/s"},            {"A2", "1/s^2"},          {"A3", "1/s^3"},
    {"s1", "1/s"},          {"a", "1/s"},             {"b", "rad/s"},           {"period_s", "s"},
    {"damping_ratio", "1"}, {"time_to_half_s", "s"},  {"s1_approx", "1/s"},     {"a_approx", "1/s"},
    {"b_approx", "rad/s"},  {"period_approx_s", "s"}, {"period_lanchester_s", "s"}, {"status", ""},
    // After status (the contract's columns keep their positions): the table of `damp`.
    {"natural_frequency_rad_s", "rad/s"}, {"time_to_double_s", "s"}, {"cycles_to_half", "1"},
    {"time_to_half_s1_s", "s"}, {"time_to_double_s1_s", "s"}, {"stability", ""}, {"rel_error_s1", "1"},
    {"rel_error_a", "1"}, {"rel_error_b", "1"}, {"rel_error_period", "1"}, {"rel_error_period_lanchester", "1"}};

// The contract's columns, name to status: status is the last of them.
inline constexpr std::size_t contract_column_count = 28;
inline constexpr std::size_t status_column = contract_column_count - 1;

// The full model's columns, written after the summary columns for a case with pitch data
// (docs/model.md §4).
inline const std::vector<std::pair<std::string, std::string>> full_model_columns{
    {"delta_e_deg", "deg"}, {"static_margin", "1"}, {"s1_full", "1/s"}, {"a_full", "1/s"}, {"b_full", "rad/s"},
    {"natural_frequency_full_rad_s", "rad/s"}, {"damping_ratio_full", "1"}, {"period_full_s", "s"},
    {"sp_natural_frequency_rad_s", "rad/s"}, {"sp_damping_ratio", "1"}, {"period_qs_s", "s"},
    {"damping_ratio_qs", "1"}, {"period_error_cg", "1"}, {"damping_ratio_error_cg", "1"}, {"phugoid_level", ""},
    {"phugoid_level_cg", ""},
    // MIL-F-8785C's longitudinal criteria (docs/flying-qualities.md).
    {"fq_category", ""}, {"fq_class", ""}, {"n_alpha_g_per_rad", "g/rad"}, {"cap_per_g_s2", "1/(s^2 g)"},
    {"cap_response_per_g_s2", "1/(s^2 g)"}, {"elevator_per_g_deg", "deg/g"},
    {"flight_path_slope_deg_per_kt", "deg/kt"}, {"sp_damping_level", ""}, {"sp_frequency_level", ""},
    {"sp_level", ""}, {"speed_stability_level", ""}, {"tuck_time_to_double_s", "s"}, {"flight_path_level", ""},
    {"fq_level", ""}};

// The names of `columns`, in order.
inline std::vector<std::string> column_names(const std::vector<std::pair<std::string, std::string>>& columns) {
    std::vector<std::string> out;
    for (const auto& [name, unit] : columns) out.push_back(name);
    return out;
}

// The CSV header of a case without pitch data: the summary columns' names, comma-separated.
inline std::string summary_header() {
    std::string out;
    for (const auto& [name, unit] : summary_columns) {
        if (!out.empty()) out += ',';
        out += name;
    }
    return out;
}

}  // namespace phugoid::test
