// Numerical integration of the full model from a perturbed trim: the nonlinear equations
// (full_nonlinear_rates) and, for comparison, the linear dX/dt = A X + B U, both by the one
// integrator (integrator.hpp), scaled as (dV/V_e, g dH/V_e^2, gamma, dalpha, q tau) with
// tau = c/(2V), components of one size in a motion.
#pragma once

#include <vector>

#include "core/full_model.hpp"
#include "core/full_nonlinear.hpp"
#include "core/integrator.hpp"

namespace phugoid {

// At each requested time; fewer, with the status, when the history stopped (integrator.hpp).
using FullSimulation = SimulationOf<5>;

// Relative tolerance `tolerance`, absolute tolerance tolerance * the scaled size of x0. The history
// stops where the model does (the ISA's range, 5 % of V_e, |alpha| = 90 deg).
FullSimulation full_simulate(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                             const TrimResult& trim, const Vector5d& x0, const Eigen::Vector2d& control,
                             const std::vector<double>& times, double tolerance = 1e-10);
FullSimulation full_simulate_linear(const FullModel& model, const Vector5d& x0, const Eigen::Vector2d& control,
                                    const std::vector<double>& times, double tolerance = 1e-10);

}  // namespace phugoid
