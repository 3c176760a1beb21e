// What the renderers of `phugoid response` (io/render_response.cpp, which defines these) and
// `phugoid step` (io/render_step.cpp) share: each state's output forms, the history tables, their
// JSON series and the integrator's report. The CG model and the full model go through the same
// code: a history is a vector of 3- or 5-state vectors, read through the same forms.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/four_state.hpp"
#include "core/full_nonlinear.hpp"
#include "core/full_simulate.hpp"
#include "core/simulate.hpp"
#include "core/time_grid.hpp"
#include "io/number_format.hpp"

namespace phugoid::io::history {

// The tables' significant digits: 6, or --precision's (io::table_digits(), read where a number is
// formatted, so `digits` follows a TableDigitsScope as the int it stands for would not).
struct TableDigits {
    operator int() const { return table_digits(); }  // implicit: used as the int it replaced
};
inline constexpr TableDigits digits{};

// One output form of a state variable: dV_hat, dV_mps, dH_m, gamma_rad, gamma_deg (and for the
// full model dalpha_rad, dalpha_deg, q_rad_s, q_deg_s).
struct Form {
    const char* name;
    Eigen::Index var;
    double factor;
    const char* label;  // for the human table
    bool read;          // a form a person reads (m/s, m and degrees): in the sampled history
    bool summary;       // in the step's tables
};
std::vector<Form> forms(double speed_mps);
std::vector<Form> full_forms(double speed_mps);  // the CG ones, then dalpha and q

// A 4-state form's states (four_state.hpp) as its outputs name them: the one place where the forms
// differ in the histories and steps they share.
struct FourStateNames {
    const char* model;  // the JSON's "model" (--model)
    const char* title;  // the form in the report's words (a msgid: tr() it)
    const char* speed;  // the speed state's symbol in the report
    const char* reference_speed;  // the symbol of form.speed_mps
    bool throttle;      // the form has a thrust control
    std::vector<Form> forms;
    std::array<const char*, 4> state_keys, rate_keys;  // the JSON's, in state order
};
// Etkin & Reid's (du, dalpha, q, dtheta): du_mps, dV_hat = du/u0, dalpha_*, q_*, dtheta_*.
FourStateNames etkin_names(double u0_mps);
// The dimensional derivatives' (dV, dalpha, q, dtheta): dV_mps, dV_hat = dV/V, dalpha_*, q_*, dtheta_*.
FourStateNames dimensional_names(double V_mps);

// The state keys of the JSON objects, in state order.
inline constexpr std::array<const char*, 3> state_keys{"V_hat", "H_m", "gamma_rad"};
inline constexpr std::array<const char*, 5> full_state_keys{"V_hat", "H_m", "gamma_rad", "dalpha_rad", "q_rad_s"};

// A column of a history table: its name and its cell at sample k.
struct SeriesColumn {
    std::string name;
    std::function<Cell(std::size_t)> at;
};
Table history_table(const std::vector<SeriesColumn>& columns, std::size_t samples);

// Form f of the history x: empty cells where x has no sample k (after an early stop, or no shares).
template <typename State>
SeriesColumn form_column(std::string name, const std::vector<State>& x, const Form& f) {
    return {std::move(name), [&x, f](std::size_t k) { return k < x.size() ? Cell(x[k](f.var) * f.factor) : Cell(); }};
}

// t_s, then each form of the linear history x, then (with `nonlinear`) each form's *_nonlinear.
template <typename State>
std::vector<SeriesColumn> linear_columns(const std::vector<Form>& fs, const std::vector<double>& times,
                                         const std::vector<State>& x) {
    std::vector<SeriesColumn> columns{{"t_s", [&times](std::size_t k) { return Cell(times[k]); }}};
    for (const Form& f : fs) columns.push_back(form_column(f.name, x, f));
    return columns;
}
template <typename State>
void add_nonlinear_columns(std::vector<SeriesColumn>& columns, const std::vector<Form>& fs,
                           const std::vector<State>& states) {
    for (const Form& f : fs) columns.push_back(form_column(std::string(f.name) + "_nonlinear", states, f));
}

// t_s, the forms of the linear history x and, from a nonlinear run, their *_nonlinear forms.
template <typename State, typename Simulation>
Table state_history_table(const std::vector<Form>& fs, const std::vector<double>& times, const std::vector<State>& x,
                          const std::optional<Simulation>& nonlinear) {
    std::vector<SeriesColumn> columns = linear_columns(fs, times, x);
    if (nonlinear) add_nonlinear_columns(columns, fs, nonlinear->states);
    return history_table(columns, times.size());
}

std::string number(double x);  // `digits` significant digits
std::string percent(double share);  // "0.271 %", "1897 %"
nlohmann::json optional_json(const std::optional<double>& x);
// A table's columns as arrays, keyed by the header: the JSON series.
nlohmann::json columns_json(const Table& t);
// {key: x_i}: a state with its JSON keys, in state order.
template <int N>
nlohmann::json keyed_state_json(const Eigen::Matrix<double, N, 1>& x,
                                const std::array<const char*, static_cast<std::size_t>(N)>& keys) {
    nlohmann::json j = nlohmann::json::object();
    for (std::size_t i = 0; i < keys.size(); ++i) j[keys[i]] = x(static_cast<Eigen::Index>(i));
    return j;
}
nlohmann::json state_json(const Eigen::Vector3d& x);
nlohmann::json state_json(const Vector5d& x);
nlohmann::json state_json(const Vector4d& x, const FourStateNames& names);  // a 4-state form's

nlohmann::json grid_json(const HistoryGrid& h);
std::string grid_text(const HistoryGrid& h);
nlohmann::json integrator_json(const Simulation& sim);
std::string integrator_text(const Simulation& sim);
nlohmann::json integrator_json(const FullSimulation& sim, double tolerance);
std::string integrator_text(const FullSimulation& sim, double tolerance);

std::string initial_text(const Eigen::Vector3d& x0, double V);
std::string initial_text(const Vector5d& x0, double V);
std::string initial_text(const Vector4d& x0, const FourStateNames& names);  // a 4-state form's

// The history a person reads (t and the forms marked `read`, about 20 rows) of the full table `all`,
// titled "History (n of the N samples; --format csv for all of them<more>)".
std::string sampled_history_text(const Table& all, const std::vector<Form>& fs, bool nonlinear, const char* more = "");

}  // namespace phugoid::io::history
