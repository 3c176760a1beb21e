// Numerical integration of the full model from a perturbed trim: the nonlinear equations
// (full_nonlinear_rates) and, for comparison, the linear dX/dt = A X + B U, both by Boost.Odeint's
// controlled Dormand-Prince 5(4) with dense output. The state is integrated scaled as
// (dV/V_e, g dH/V_e^2, gamma, dalpha, q tau) with tau = c/(2V), components of one size in a motion.
#pragma once

#include <vector>

#include "core/full_model.hpp"
#include "core/full_nonlinear.hpp"

namespace phugoid {

struct FullSimulation {
    std::vector<Vector5d> states;  // at each requested time; fewer when the integration failed
    bool ok = true;
};

// Relative tolerance `tolerance`, absolute tolerance tolerance * the scaled size of x0.
FullSimulation full_simulate(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                             const TrimResult& trim, const Vector5d& x0, const Eigen::Vector2d& control,
                             const std::vector<double>& times, double tolerance = 1e-10);
FullSimulation full_simulate_linear(const FullModel& model, const Vector5d& x0, const Eigen::Vector2d& control,
                                    const std::vector<double>& times, double tolerance = 1e-10);

}  // namespace phugoid
