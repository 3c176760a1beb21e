// The nonlinear equilibrium at new settings (alpha_e + dalpha, thrust x (1 + dF_hat)), beside the
// level-flight trim: dV/dt = 0 and dgamma/dt = 0 at gamma = 0 solved for the speed and the height
// (2-D Newton from a linear guess, damped by backtracking, kept within V > 5 % V_e and the ISA's
// range). With constant density (no equilibrium height) it solves for the steady climb (speed and
// gamma) instead.
#pragma once


#include <Eigen/Core>

#include "core/case.hpp"
#include "core/trim.hpp"

namespace phugoid {

enum class RetrimStatus { ok, not_converged, no_equilibrium };
struct Retrim {
    RetrimStatus status = RetrimStatus::no_equilibrium;
    Eigen::Vector3d state = Eigen::Vector3d::Zero();  // (dV/V_e, dH [m], gamma) at the new equilibrium
    bool climb = false;       // constant density: a steady climb (state(1) is 0, rates below)
    double climb_rate_mps = 0.0;
    int iterations = 0;
    double residual = 0.0;    // max(|dV/dt|, V |dgamma/dt|)/g at the solution
};

// Which equilibrium to solve for: level flight at a new height, or a steady climb at constant density.
enum class RetrimKind { level, climb };

// Newton from `guess` (dV/V_e, dH [m], gamma): its (dV/V_e, dH) for a level re-trim, its
// (dV/V_e, gamma) for a climb; an infeasible guess starts from the trim instead.
Retrim nonlinear_retrim(const Aircraft& aircraft, const Condition& condition, const TrimResult& trim,
                        const Eigen::Vector2d& control, const Eigen::Vector3d& guess, RetrimKind kind);

// A re-trim's status from its Newton solve's final residual: ok at 1e-11 or below (rounding can
// stall the last digits; that is still an equilibrium to any use), not_converged above.
RetrimStatus retrim_status(double residual);

}  // namespace phugoid
