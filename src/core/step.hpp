// Response to a step U = (dalpha [rad], dF_hat = dF/F_e) held from t = 0 (notes §10.5):
// dX/dt = A X + B U moves the airplane to X_ss = -A^-1 B U, and
// X(t) = X_ss + e^{At} (X0 - X_ss), the transient being the free response of X0 - X_ss.
//
// When A is singular (A3 = det(-A) = 0: constant density, rocket n_V = 2 n_rho = 0, ramjet
// n_V = 2 n_rho = 2) there is no new equilibrium: some components ramp at constant rates. Then
// X(t) = X_a + v t + e^{At} (X0 - X_a), with A v = 0 and A X_a = v - B U (so the mode of the root
// s1 = 0 carries the ramp), and X_a chosen so that X(t) - (X_a + v t) -> 0: the asymptote.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/analysis.hpp"
#include "core/case.hpp"
#include "core/linear_model.hpp"
#include "core/modes.hpp"
#include "core/response.hpp"
#include "core/simulate.hpp"
#include "core/time_grid.hpp"
#include "core/trim.hpp"

namespace phugoid {

struct StepResponse {
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    Eigen::Vector2d control = Eigen::Vector2d::Zero();
    bool singular = false;
    // Regular A: X_ss. Singular A: the asymptote's offset X_a (X -> X_a + v t).
    Eigen::Vector3d steady_state = Eigen::Vector3d::Zero();
    // Singular A: the constant rates v (d(dV/V_e)/dt [1/s], dH/dt [m/s], dgamma/dt [rad/s]); zero otherwise.
    Eigen::Vector3d rates = Eigen::Vector3d::Zero();
    // Which components settle to a constant (all three unless A is singular).
    std::array<bool, 3> settles{true, true, true};
    FreeResponse transient;  // the free response of X0 - steady_state
    std::string explanation; // why there is no new equilibrium, when singular
};

// True when A is singular to rounding: |A3| <= 1e-10 (|A2|^{3/2} + |A1|^3).
bool is_singular(const Characteristic& characteristic);

// Precondition: model.B() is set.
StepResponse step_response(const LinearModel& model, const Roots& roots, const Eigen::Vector3d& x0,
                           const Eigen::Vector2d& control);

// X(t) = steady_state + rates t + transient(t).
Eigen::Vector3d evaluate(const StepResponse& response, double t_s);

// Per variable: how it gets to its new value. The reference size of a variable is its change
// |x_ss - x0| or, when that is 0 (gamma from a level trim), its largest excursion |x - x_ss|.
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
std::array<StepMetrics, 3> step_metrics(const StepResponse& response);

// The nonlinear equilibrium at the new settings (alpha_e + dalpha, thrust x (1 + dF_hat)):
// dV/dt = 0 and dgamma/dt = 0 at gamma = 0 solved for the speed and the height (2-D Newton from
// the linear X_ss, damped by backtracking, kept within V > 5 % V_e and the ISA's range). With
// constant density (no equilibrium height) it solves for the steady climb (speed and gamma) instead.
enum class RetrimStatus { ok, not_converged, no_equilibrium };
struct Retrim {
    RetrimStatus status = RetrimStatus::no_equilibrium;
    std::string message;
    Eigen::Vector3d state = Eigen::Vector3d::Zero();  // (dV/V_e, dH [m], gamma) at the new equilibrium
    bool climb = false;       // constant density: a steady climb (state(1) is 0, rates below)
    double climb_rate_mps = 0.0;
    int iterations = 0;
    double residual = 0.0;    // max(|dV/dt|, V |dgamma/dt|)/g at the solution
};
Retrim nonlinear_retrim(const Aircraft& aircraft, const Condition& condition, const TrimResult& trim,
                        const Eigen::Vector2d& control, const StepResponse& linear);

struct StepRequest {
    Eigen::Vector2d control = Eigen::Vector2d::Zero();  // (dalpha [rad], dF/F_e)
    std::optional<std::size_t> perturbation;            // 0-based; absent: start at trim
    std::optional<TimeGrid> grid;                       // default_time_grid when absent
    bool nonlinear = false;
    IntegratorOptions integrator;  // motion_scale is set from the linear history when 0
};

struct StepRun {
    StepResponse response;
    std::array<StepMetrics, 3> metrics{};
    // The largest settling time of the components that settle; absent if one of them never does.
    std::optional<double> settling_time_s;
    DefaultTimeGrid default_grid;
    TimeGrid grid;
    bool default_used = true;
    std::vector<double> times;
    std::vector<Eigen::Vector3d> history;  // linear X(t)
    std::optional<Simulation> nonlinear;
    std::optional<Retrim> retrim;
};

// Precondition: analysis.ok(), analysis.model->B() set; with request.nonlinear, c.aircraft and
// c.condition set; request.perturbation < c.perturbations.size() when given.
StepRun step_run(const Case& c, const Analysis& analysis, const StepRequest& request);

}  // namespace phugoid
