// The time grid of a history (phugoid response, phugoid step): its horizon and step, chosen from
// the roots by default so that a plot shows the whole return to equilibrium.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/linear_system.hpp"
#include "core/modes.hpp"

namespace phugoid {

struct TimeGrid {
    double t_end_s = 0.0;
    double dt_s = 0.0;
};

// How a default horizon was chosen.
enum class HorizonRule {
    decay_to_1_percent,  // ln(100)/min(|s1|, |a|): both modes at 1 % of their amplitude
    floor_5_periods,     // that was shorter than 5 periods
    cap_2_hours,         // that was longer than 2 h
    neutral_10_periods,  // a mode neither decays nor grows (s1 = 0: constant density, rocket, ramjet; a = 0)
    unstable_10_periods, // a mode grows, slowly enough to take 10 periods to grow 100-fold
    grows_100_fold,      // a root grows 100-fold sooner than 10 periods: ln(100)/its growth rate
};

struct DefaultTimeGrid {
    TimeGrid grid;
    HorizonRule rule = HorizonRule::decay_to_1_percent;
    // The reference time of the grid: the period T = 2 pi/b, or with three real roots 2 pi over the
    // largest |root| (the fastest mode's time scale times 2 pi).
    double reference_time_s = 0.0;
    double unrounded_horizon_s = 0.0;  // before the floor, cap and rounding to a multiple of dt
};

inline constexpr double default_horizon_cap_s = 7200.0;
inline constexpr double default_horizon_floor_periods = 5.0;
inline constexpr double default_horizon_neutral_periods = 10.0;
inline constexpr double default_steps_per_period = 40.0;
// The fewest steps a horizon is cut into when the step is chosen for it (the default horizon of a
// growing root, or a horizon asked for without a step): the step is shortened to
// nice_step_below(t_end/50) when it is longer, so that a short horizon still shows a curve.
inline constexpr double min_steps_per_horizon = 50.0;
// The most samples a grid may have (CLI input beyond it is rejected).
inline constexpr std::size_t max_grid_points = 1'000'000;

// The reference time of a set of roots: the period T = 2 pi/b, or with three real roots 2 pi over
// the largest |root|; 100 s when every root is 0.
double reference_time(const Roots& roots);

// The largest 1, 2, 2.5 or 5 x 10^k not above x (x > 0): a step that reads well in a table.
double nice_step_below(double x);

// Default grid for the roots of a case. `roots` (the CG model's, or the full model's height root
// and phugoid) set the reference time; `eigenvalues` are every root of the model (empty: those of
// `roots`), whose largest real part decides, by the stability rule of linear_system.hpp:
//  - every root decays: t_end = ln(100)/|largest real part|, at least 5 periods and at most 2 h;
//  - a neutral root: t_end = 10 periods, at most 2 h;
//  - a growing root: 10 periods, or the time it takes the fastest growing root to grow 100-fold
//    when that is shorter (a statically unstable airplane's divergence);
//  - dt = T/40 rounded down to 1, 2, 2.5 or 5 x 10^k s, and at most t_end/50; t_end rounded up to
//    a whole number of dt.
DefaultTimeGrid default_time_grid(const Roots& roots, std::span<const Complex> eigenvalues = {});

// 0, dt, 2 dt, ... and t_end itself as the last sample (t_k = k dt, computed by multiplication so
// that no rounding accumulates). Precondition: 0 < dt, 0 < t_end, t_end/dt < max_grid_points.
std::vector<double> grid_times(const TimeGrid& grid);

// Number of samples grid_times would return (for validation before allocating): the points of
// 0:dt:t_end (range_count), and t_end itself when it falls between two of them.
double grid_point_count(const TimeGrid& grid);


// Why a grid asked for cannot be used.
enum class GridProblem {
    none,
    step_above_horizon,  // dt > t_end
    too_many_points,     // more than max_grid_points samples
};

struct RequestedGrid {
    TimeGrid grid;
    GridProblem problem = GridProblem::none;
    double points = 0.0;  // grid_point_count(grid)
};

// The grid of a history whose horizon and/or step were asked for (each > 0 and finite; at least
// one given): the one not given is the default's for the roots (default_time_grid, without
// `eigenvalues`), and a step not given is at most nice_step_below(t_end/50)
// (min_steps_per_horizon). `problem` says when the grid cannot be used.
RequestedGrid requested_time_grid(const Roots& roots, std::optional<double> t_end_s, std::optional<double> dt_s);

// The time grid of a history run (phugoid response, phugoid step): the one asked for, or the
// default for the roots.
struct HistoryGrid {
    DefaultTimeGrid default_grid;  // what the default would be (and its rule)
    TimeGrid grid;                 // what was used
    bool default_used = true;
    std::vector<double> times;
    // The time of the first sample the linear history does not reach (linear_history_limit: a
    // growing mode); none when it covers every sample.
    std::optional<double> linear_stopped_s;
};
HistoryGrid history_grid(const Roots& roots, const std::optional<TimeGrid>& requested,
                         std::span<const Complex> eigenvalues = {});

}  // namespace phugoid
