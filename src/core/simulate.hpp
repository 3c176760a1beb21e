// Numerical integration of the nonlinear point-mass equations (notes eq. 1) from a perturbed trim,
// with alpha = alpha_e + dalpha and thrust F_e (1 + dF_hat) (V/V_e)^n_V (rho/rho_e)^n_rho held
// (nonlinear_rates in linear_model.hpp), ISA density along the path.
// The integrator, its scaling, tolerances, accuracy and stops: core/integrator.hpp.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/integrator.hpp"
#include "core/trim.hpp"

namespace phugoid {

// The CG model's history: (dV/V_e, dH [m], gamma [rad]) at times[k], k < states.size().
using Simulation = SimulationOf<3>;

// max(|dV/V_e|, g |dH|/V_e^2, |gamma|): the size of a state in the integrator's scaling.
double scaled_size(const Eigen::Vector3d& x, double speed_mps, double gravity_mps2);

// Integrates from x0 at times[0] and samples the state at each of `times` (increasing). Stops early
// (status, message, fewer states) rather than produce meaningless numbers.
Simulation simulate(const Aircraft& aircraft, const Condition& condition, const TrimResult& trim,
                    const Eigen::Vector3d& x0, const Eigen::Vector2d& control, const std::vector<double>& times,
                    const IntegratorOptions& options = {});

}  // namespace phugoid
