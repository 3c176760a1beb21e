// Numerical integration of the nonlinear point-mass equations (notes eq. 1) from a perturbed trim,
// with alpha = alpha_e + dalpha and thrust F_e (1 + dF_hat) (V/V_e)^n_V (rho/rho_e)^n_rho held
// (nonlinear_rates in linear_model.hpp), ISA density along the path.
//
// Integrator: Boost.Odeint's controlled Dormand-Prince 5(4) (runge_kutta_dopri5) with its dense
// output, so the output grid does not constrain the steps. The state is integrated scaled as
// z = (dV/V_e, g dH/V_e^2, gamma), whose components are of one size in a phugoid (V_e^2/g is the
// height that trades for the whole kinetic energy), and the absolute tolerance is relative to the
// size of the motion: tolerances mean the same for a 2 m/s or a 2 mm/s perturbation.
// Accuracy (tests/test_simulate.cpp): with the default tolerance 1e-10 the error at every output
// time, against a run at 1e-13, is below 1e-8 of the motion's size in each scaled component.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/trim.hpp"

namespace phugoid {

struct IntegratorOptions {
    // Relative tolerance of each step; the absolute tolerance is tolerance * motion_scale.
    double tolerance = 1e-10;
    // The size of the motion in the scaled state (see scaled_size); 0: the initial state's, or
    // when that is 0 too, 1e-6.
    double motion_scale = 0.0;
    std::size_t max_steps = 1'000'000;
};

// The accuracy the default options deliver, relative to the motion's size (tested).
inline constexpr double integrator_accuracy = 1e-8;

enum class SimulationStatus {
    ok,
    left_atmosphere,  // the pressure altitude left the ISA's range (-5 km .. 84 852 m)
    speed_collapsed,  // V fell below 5 % of V_e: the point-mass model is meaningless there
    not_finite,       // a NaN or infinity appeared in the state
    too_many_steps,
};

struct Simulation {
    SimulationStatus status = SimulationStatus::ok;
    std::string message;                  // why it stopped early, when status != ok
    std::vector<Eigen::Vector3d> states;  // (dV/V_e, dH [m], gamma [rad]) at times[k], k < states.size()
    std::size_t steps = 0;                // accepted Dormand-Prince steps
    std::size_t evaluations = 0;          // right-hand side evaluations (including rejected steps)
    double relative_tolerance = 0.0;
    double absolute_tolerance = 0.0;      // in the scaled state
};

// max(|dV/V_e|, g |dH|/V_e^2, |gamma|): the size of a state in the integrator's scaling.
double scaled_size(const Eigen::Vector3d& x, double speed_mps, double gravity_mps2);

// Integrates from x0 at times[0] and samples the state at each of `times` (increasing). Stops early
// (status, message, fewer states) rather than produce meaningless numbers.
Simulation simulate(const Aircraft& aircraft, const Condition& condition, const TrimResult& trim,
                    const Eigen::Vector3d& x0, const Eigen::Vector2d& control, const std::vector<double>& times,
                    const IntegratorOptions& options = {});

}  // namespace phugoid
