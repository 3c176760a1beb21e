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

#include "core/case.hpp"
#include "core/history.hpp"
#include "core/linear_model.hpp"
#include "core/modes.hpp"
#include "core/response.hpp"
#include "core/retrim.hpp"
#include "core/settling.hpp"
#include "core/simulate.hpp"
#include "core/time_grid.hpp"
#include "core/trim.hpp"

namespace phugoid {

// Why a step has no new equilibrium (A singular), as a value; io words it. Shared by every model.
enum class NoEquilibrium {
    none,                    // A is regular
    constant_density,        // rho_H = 0: no new height restores the balance of forces (a steady climb)
    drift_along_equilibria,  // A3 = 0, n_V = 2 n_rho (rocket, ramjet): thrust and drag change alike
    no_pitch_stiffness,      // C_malpha = 0 and no moment of speed or height: the moment fixes no alpha
    singular_to_rounding,    // A singular within rounding, none of the above exactly
};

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
    NoEquilibrium why_singular = NoEquilibrium::none;
};

// True when A is singular to rounding: |A3| <= 1e-10 (|A2|^{3/2} + |A1|^3).
bool is_singular(const Characteristic& characteristic);

// Precondition: model.B() is set.
StepResponse step_response(const LinearModel& model, const Roots& roots, const Eigen::Vector3d& x0,
                           const Eigen::Vector2d& control);

// X(t) = steady_state + rates t + transient(t).
Eigen::Vector3d evaluate(const StepResponse& response, double t_s);

// The metrics (settling.hpp) of the step response's variables that settle.
std::array<StepMetrics, 3> step_metrics(const StepResponse& response);

// The nonlinear re-trim (retrim.hpp) from the linear steady state: a level re-trim when A is
// regular, a steady climb when only the height ramps (constant density), else no equilibrium.
Retrim nonlinear_retrim(const Aircraft& aircraft, const Condition& condition, const TrimResult& trim,
                        const Eigen::Vector2d& control, const StepResponse& linear);

struct StepRequest : HistoryOptions {
    Eigen::Vector2d control = Eigen::Vector2d::Zero();  // (dalpha [rad], dF/F_e)
    std::optional<std::size_t> perturbation;            // 0-based; absent: start at trim
};

// The grid's fields (default_grid, grid, default_used, times) come from HistoryGrid.
struct StepRun : HistoryGrid {
    StepResponse response;
    std::array<StepMetrics, 3> metrics{};
    std::optional<double> settling_time_s;  // settling_time(): every variable that settles
    std::vector<Eigen::Vector3d> history;  // linear X(t)
    std::optional<Simulation> nonlinear;
    std::optional<Retrim> retrim;
};

// Precondition: cg.model.B() set; with request.nonlinear, c.aircraft, c.condition and cg.trim set;
// request.perturbation < c.perturbations.size() when given.
StepRun step_run(const Case& c, const CgLinear& cg, const StepRequest& request);

}  // namespace phugoid
