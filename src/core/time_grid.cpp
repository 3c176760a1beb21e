#include "core/time_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/sweep.hpp"

namespace phugoid {
namespace {

constexpr double ln100 = 4.605170185988091;  // ln(100): an amplitude down to 1 %

}  // namespace

double reference_time(const Roots& r) {
    if (r.kind == RootsKind::oscillatory && r.b > 0.0) return 2.0 * std::numbers::pi / r.b;
    const double fastest = std::max({std::abs(r.s1), std::abs(r.s2), std::abs(r.s3)});
    return fastest > 0.0 ? 2.0 * std::numbers::pi / fastest : 100.0;
}

double nice_step_below(double x) {
    const double decade = std::pow(10.0, std::floor(std::log10(x)));
    double best = decade;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * decade <= x * (1.0 + 1e-12)) best = m * decade;
    return best;
}

DefaultTimeGrid default_time_grid(const Roots& r, std::span<const Complex> eigenvalues) {
    DefaultTimeGrid d;
    d.reference_time_s = reference_time(r);
    const std::array<Complex, 3> own = r.eigenvalues();
    if (eigenvalues.empty()) eigenvalues = own;
    double slowest = -std::numeric_limits<double>::infinity();  // the largest real part
    for (const Complex& s : eigenvalues) slowest = std::max(slowest, s.real());
    const double tolerance = neutral_tolerance(eigenvalues);

    double t_end = 0.0;
    if (slowest < -tolerance) {
        t_end = ln100 / -slowest;
        d.unrounded_horizon_s = t_end;
        if (t_end < default_horizon_floor_periods * d.reference_time_s) {
            t_end = default_horizon_floor_periods * d.reference_time_s;
            d.rule = HorizonRule::floor_5_periods;
        } else {
            d.rule = HorizonRule::decay_to_1_percent;
        }
    } else {
        t_end = default_horizon_neutral_periods * d.reference_time_s;
        d.rule = slowest > tolerance ? HorizonRule::unstable_10_periods : HorizonRule::neutral_10_periods;
        if (slowest > tolerance && ln100 / slowest < t_end) {
            t_end = ln100 / slowest;
            d.rule = HorizonRule::grows_100_fold;
        }
        d.unrounded_horizon_s = t_end;
    }
    if (t_end > default_horizon_cap_s) {
        t_end = default_horizon_cap_s;
        d.rule = HorizonRule::cap_2_hours;
    }
    d.grid.dt_s = nice_step_below(d.reference_time_s / default_steps_per_period);
    if (d.rule == HorizonRule::grows_100_fold)
        d.grid.dt_s = std::min(d.grid.dt_s, nice_step_below(t_end / min_steps_per_horizon));
    d.grid.t_end_s = std::ceil(t_end / d.grid.dt_s - 1e-9) * d.grid.dt_s;
    return d;
}

double grid_point_count(const TimeGrid& g) {
    const double on_grid = range_count(0.0, g.t_end_s, g.dt_s);
    // Within a billionth of a step of the last grid point, t_end is that point.
    return g.t_end_s - (on_grid - 1.0) * g.dt_s > 1e-9 * g.dt_s ? on_grid + 1.0 : on_grid;
}

std::vector<double> grid_times(const TimeGrid& g) {
    const auto n = static_cast<std::size_t>(grid_point_count(g));
    std::vector<double> t(n);
    for (std::size_t k = 0; k + 1 < n; ++k) t[k] = static_cast<double>(k) * g.dt_s;
    t[n - 1] = g.t_end_s;
    return t;
}

RequestedGrid requested_time_grid(const Roots& roots, std::optional<double> t_end_s, std::optional<double> dt_s) {
    RequestedGrid r;
    r.grid = default_time_grid(roots).grid;
    if (t_end_s) r.grid.t_end_s = *t_end_s;
    if (dt_s)
        r.grid.dt_s = *dt_s;
    else
        r.grid.dt_s = std::min(r.grid.dt_s, nice_step_below(r.grid.t_end_s / min_steps_per_horizon));
    if (r.grid.dt_s > r.grid.t_end_s) {
        r.problem = GridProblem::step_above_horizon;
        return r;
    }
    r.points = grid_point_count(r.grid);
    if (r.points > static_cast<double>(max_grid_points)) r.problem = GridProblem::too_many_points;
    return r;
}

HistoryGrid history_grid(const Roots& roots, const std::optional<TimeGrid>& requested,
                         std::span<const Complex> eigenvalues) {
    HistoryGrid h;
    h.default_grid = default_time_grid(roots, eigenvalues);
    h.default_used = !requested.has_value();
    h.grid = requested.value_or(h.default_grid.grid);
    h.times = grid_times(h.grid);
    return h;
}

}  // namespace phugoid
