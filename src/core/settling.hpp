// How each variable of a step response gets to its new value: change, peak, overshoot and the
// time to within 5 %, from x(t) = x_ss + transient(t), found by scanning and refining the analytic
// transient (bounded by its exponential envelope).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/response.hpp"

namespace phugoid {

// Per variable. The reference size of a variable is its change |x_ss - x0| or, when that is 0
// (gamma from a level trim), its largest excursion |x - x_ss|.
struct StepMetrics {
    double change = 0.0;           // x_ss - x0 (0 for a ramping component)
    double reference = 0.0;        // |change|, or the largest excursion when the change is 0
    // The extreme value in the direction of the change (of |x - x_ss| when the change is 0) and
    // when; absent for a ramp, and when x approaches x_ss without passing it (the peak is x_ss at
    // t -> infinity).
    std::optional<double> peak_value, peak_time_s;
    // (peak - x_ss)/change when the peak passes x_ss, else 0; absent when the change is 0.
    std::optional<double> overshoot;
    // The last time |x - x_ss| exceeds 5 % of the reference: after it the variable stays within 5 %.
    // Absent when it does not settle (a ramp, an unstable or neutral transient mode).
    std::optional<double> settling_time_s;
};
inline constexpr double settling_band = 0.05;

// One exponential of a transient variable, for the envelope sum |c_j| e^{r_j t} >= |x(t) - x_ss|.
struct EnvelopeTerm {
    double coefficient;
    double rate;  // the real part of the root [1/s]
};

// The metrics of one variable x(t) = steady_state + transient(t), x(0) = x0, bounded by the
// envelope `terms`; `reference_time_s` sets the scan step (a mode's period or time scale).
StepMetrics variable_metrics(const std::function<double(double)>& transient, std::vector<EnvelopeTerm> terms,
                             double steady_state, double x0, double reference_time_s);

// x(t) = steady_state + transient(t) from x0 = steady_state + transient.x0, for the variables with
// settles[i] (the others, ramps, get empty metrics). All empty without the modal coefficients.
std::array<StepMetrics, 3> step_metrics(const FreeResponse& transient, const Eigen::Vector3d& steady_state,
                                        const Eigen::Vector3d& x0, const std::array<bool, 3>& settles);

// The largest settling time of the variables that settle; absent if one of them never does, or
// without the modal coefficients.
std::optional<double> settling_time(const FreeResponse& transient, const std::array<StepMetrics, 3>& metrics,
                                    const std::array<bool, 3>& settles);

}  // namespace phugoid
