// The step of Etkin & Reid's form (phugoid step --model etkin): U = (delta_e [rad], delta_p = dF/F_e)
// held from t = 0 on dx/dt = A x + B U, x = (du [m/s], dalpha [rad], q [rad/s], dtheta [rad]), moves
// the airplane to x_ss = -A^-1 B U (linear_step.hpp), with B from the control derivatives
// (etkin.hpp). The form has no altitude state: its new equilibrium is a steady climb or descent at
// the flight-path angle dgamma = dtheta - dalpha, and q_ss = 0.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/etkin.hpp"
#include "core/etkin_history.hpp"
#include "core/linear_step.hpp"
#include "core/linear_system.hpp"
#include "core/settling.hpp"
#include "core/time_grid.hpp"

namespace phugoid {

using EtkinStepResponse = LinearStep<4, 2>;

// A = A_alpha, B = B_alpha, scale etkin_scaling: the form as the one linear-system core takes it.
LinearSystem<4, 2> etkin_system(const StabilityDerivatives& d, const EtkinAnalysis& analysis);

// Singular when |c4| <= 1e-10 |c3|^{4/3} (c4 = det A): a root is 0 to rounding, and the state drifts
// along a line of equilibria. Precondition: analysis.ok().
EtkinStepResponse etkin_step_response(const StabilityDerivatives& d, const EtkinAnalysis& analysis,
                                      const Vector4d& x0, const Eigen::Vector2d& control);

struct EtkinStepRequest {
    Eigen::Vector2d control = Eigen::Vector2d::Zero();  // (delta_e [rad], dF/F_e)
    Vector4d x0 = Vector4d::Zero();                     // etkin_perturbation_state, or trim
    std::optional<TimeGrid> grid;                       // the default from every root when absent
};

struct EtkinStepRun : HistoryGrid {
    Roots roots;  // full_grid_roots of the form's modes
    LinearSystem<4, 2> system;
    EtkinStepResponse response;
    std::array<StepMetrics, 4> metrics{};
    std::optional<double> settling_time_s;  // every variable that settles
    std::vector<Vector4d> history;
};

// Precondition: analysis.ok().
EtkinStepRun etkin_step_run(const StabilityDerivatives& d, const EtkinAnalysis& analysis,
                            const EtkinStepRequest& request);

}  // namespace phugoid
