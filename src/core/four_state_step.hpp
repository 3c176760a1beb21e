// The step of a 4-state form (four_state.hpp: phugoid step --model etkin or dimensional): U =
// (delta_e [rad], delta_p = dF/F_e) held from t = 0 on dx/dt = A x + B U moves the airplane to x_ss =
// -A^-1 B U (linear_step.hpp). The forms have no altitude state: the new equilibrium is a steady
// climb or descent at the flight-path angle dgamma = dtheta - dalpha, and q_ss = 0.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/four_state.hpp"
#include "core/linear_step.hpp"
#include "core/settling.hpp"
#include "core/time_grid.hpp"

namespace phugoid {

using FourStateStep = LinearStep<4, 2>;

// Singular when |c4| <= 1e-10 |c3|^{4/3} (c4 = det A): a root is 0 to rounding, and the state drifts
// along a line of equilibria.
FourStateStep four_state_step(const FourStateForm& form, const Vector4d& x0, const Eigen::Vector2d& control);

struct FourStateStepRequest {
    Eigen::Vector2d control = Eigen::Vector2d::Zero();  // (delta_e [rad], dF/F_e)
    Vector4d x0 = Vector4d::Zero();                     // four_state_perturbation, or trim
    std::optional<TimeGrid> grid;                       // the default from every root when absent
};

struct FourStateStepRun : HistoryGrid {
    Roots roots;  // full_grid_roots of the form's modes
    FourStateStep response;
    std::array<StepMetrics, 4> metrics{};
    std::optional<double> settling_time_s;  // every variable that settles
    std::vector<Vector4d> history;
};

FourStateStepRun four_state_step_run(const FourStateForm& form, const FourStateStepRequest& request);

}  // namespace phugoid
