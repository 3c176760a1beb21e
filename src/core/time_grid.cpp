#include "core/time_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

DefaultTimeGrid default_time_grid(const Roots& r) {
    DefaultTimeGrid d;
    d.reference_time_s = reference_time(r);
    std::vector<double> real_parts{r.s1};
    if (r.kind == RootsKind::oscillatory) real_parts.push_back(r.a);
    else real_parts.insert(real_parts.end(), {r.s2, r.s3});
    const double slowest = *std::max_element(real_parts.begin(), real_parts.end());  // the largest real part

    double t_end = 0.0;
    if (slowest < 0.0) {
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
        d.unrounded_horizon_s = t_end;
        d.rule = slowest > 0.0 ? HorizonRule::unstable_10_periods : HorizonRule::neutral_10_periods;
    }
    if (t_end > default_horizon_cap_s) {
        t_end = default_horizon_cap_s;
        d.rule = HorizonRule::cap_2_hours;
    }
    d.grid.dt_s = nice_step_below(d.reference_time_s / default_steps_per_period);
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

HistoryGrid history_grid(const Roots& roots, const std::optional<TimeGrid>& requested) {
    HistoryGrid h;
    h.default_grid = default_time_grid(roots);
    h.default_used = !requested.has_value();
    h.grid = requested.value_or(h.default_grid.grid);
    h.times = grid_times(h.grid);
    return h;
}

std::string describe(const DefaultTimeGrid& d) {
    char text[200];
    switch (d.rule) {
        case HorizonRule::decay_to_1_percent:
            std::snprintf(text, sizeof text, "both modes decay to 1 %%: ln(100)/|slowest root| = %.4g s",
                          d.unrounded_horizon_s);
            break;
        case HorizonRule::floor_5_periods:
            std::snprintf(text, sizeof text, "5 periods (the modes decay to 1 %% sooner, by %.4g s)",
                          d.unrounded_horizon_s);
            break;
        case HorizonRule::cap_2_hours:
            std::snprintf(text, sizeof text, "capped at 2 h (decay to 1 %% or 10 periods would take %.4g s)",
                          d.unrounded_horizon_s);
            break;
        case HorizonRule::neutral_10_periods:
            std::snprintf(text, sizeof text, "10 periods: a mode is neutral (a root with zero real part) and never decays");
            break;
        case HorizonRule::unstable_10_periods:
            std::snprintf(text, sizeof text, "10 periods: a mode grows (unstable)");
            break;
    }
    return text;
}

}  // namespace phugoid
