// Time histories of the free response (phugoid response): the analytic linear history on a grid,
// split into the aperiodic and oscillatory modes, beside the nonlinear equations integrated from
// the same initial state; the peak excursions and the notes' decay tables (App. 1).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/response.hpp"
#include "core/simulate.hpp"
#include "core/time_grid.hpp"

namespace phugoid {

// x(t) = aperiodic + oscillatory: A e^{s1 t} and e^{at} (B cos bt + C sin bt); with three real
// roots the oscillatory part is A2 e^{s2 t} + A3 e^{s3 t} (the pair that has split).
struct LinearHistory {
    std::vector<Eigen::Vector3d> total;
    // Empty when the modal coefficients are absent (repeated roots) or ill-conditioned (nearly
    // coincident roots); the total then comes from the matrix exponential (evaluate()).
    std::vector<Eigen::Vector3d> aperiodic, oscillatory;
    std::optional<double> stopped_s;  // sample_linear (linear_system.hpp): where a growing mode stopped it
};

// The aperiodic and oscillatory parts of a free response at t. Precondition: response.variables.
Eigen::Vector3d evaluate_aperiodic(const FreeResponse& response, double t_s);
Eigen::Vector3d evaluate_oscillatory(const FreeResponse& response, double t_s);

// `scale` makes the state's components of one size, for the stop of sample_linear.
LinearHistory linear_history(const FreeResponse& response, const std::vector<double>& times,
                             const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// The largest |x| of one variable over a history, with its sign, and when.
struct Peak {
    double value = 0.0;
    double t_s = 0.0;
};
// The largest |x_i| of a history of any model's states, and when.
template <typename State>
std::array<Peak, static_cast<std::size_t>(State::RowsAtCompileTime)> peaks(const std::vector<State>& history,
                                                                           const std::vector<double>& times) {
    constexpr auto n = static_cast<std::size_t>(State::RowsAtCompileTime);
    std::array<Peak, n> p{};
    for (std::size_t k = 0; k < history.size() && k < times.size(); ++k)
        for (std::size_t i = 0; i < n; ++i) {
            const double x = history[k](static_cast<Eigen::Index>(i));
            if (std::abs(x) > std::abs(p[i].value)) p[i] = {x, times[k]};
        }
    return p;
}

// The notes' decay tables (App. 1): e^{s1 t} at 1, 2, 3, 4, 10 and 20 min, and e^{at} at T, 2T,
// 3T and 5T (the phugoid's envelope, = e^{at} cos bt there).
struct DecayPoint {
    double t_s = 0.0;
    double periods = 0.0;  // t/T for the phugoid table, 0 for the aperiodic one
    double value = 0.0;
};
struct DecayTables {
    std::vector<DecayPoint> aperiodic;
    std::vector<DecayPoint> phugoid;  // empty without a complex pair
};
DecayTables decay_tables(const Roots& roots);

// What a history run (phugoid response, phugoid step) is asked for besides its initial state.
struct HistoryOptions {
    std::optional<TimeGrid> grid;  // default_time_grid when absent
    bool nonlinear = false;
    IntegratorOptions integrator;  // motion_scale is set from the linear history when 0
};

// The nonlinear equations (1) integrated from x0 with the control held, sampled at `times`; a
// motion scale of 0 in the options becomes the largest scaled size of the linear history.
// Precondition: c.aircraft, c.condition and cg.trim are set (not a linear-model case).
Simulation nonlinear_history(const Case& c, const CgLinear& cg, const Eigen::Vector3d& x0,
                             const Eigen::Vector2d& control, const std::vector<double>& times,
                             const std::vector<Eigen::Vector3d>& linear, IntegratorOptions options);

struct ResponseRequest : HistoryOptions {
    std::size_t perturbation = 0;  // 0-based index into the case's perturbations
};

// The grid's fields (default_grid, grid, default_used, times) come from HistoryGrid.
struct ResponseRun : HistoryGrid {
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    FreeResponse response;
    LinearHistory linear;
    std::array<Peak, 3> linear_peaks;
    std::optional<Simulation> nonlinear;  // with request.nonlinear
    std::optional<std::array<Peak, 3>> nonlinear_peaks;
    // max over the common samples of |nonlinear - linear| per variable, and when.
    std::optional<std::array<Peak, 3>> max_difference;
    DecayTables decay;
};

// Precondition: request.perturbation < c.perturbations.size(); with request.nonlinear,
// c.aircraft, c.condition and cg.trim are set (not a linear-model case).
ResponseRun response_run(const Case& c, const CgLinear& cg, const ResponseRequest& request);

}  // namespace phugoid
