// The nonlinear equilibrium of the full model at a new elevator and thrust (ddelta_e [rad],
// dF/F_e): dV/dt = 0, dgamma/dt = 0 and dq/dt = 0 at gamma = 0, q = 0 solved for the speed, the
// height and the angle of attack (3-D Newton from the linear X_ss, damped by backtracking, kept
// within V > 5 % V_e, |dalpha| < 0.5 rad and the ISA's range). With constant density (no
// equilibrium height) it solves for the steady climb (speed, gamma, alpha at the trim height).
#pragma once

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/full_nonlinear.hpp"
#include "core/pitch.hpp"
#include "core/retrim.hpp"
#include "core/trim.hpp"

namespace phugoid {

struct FullRetrim {
    RetrimStatus status = RetrimStatus::no_equilibrium;
    Vector5d state = Vector5d::Zero();  // (dV/V_e, dH [m], gamma, dalpha, q = 0) at the new equilibrium
    bool climb = false;                 // constant density: a steady climb (state(1) is 0)
    double climb_rate_mps = 0.0;
    int iterations = 0;
    // max(|dV/dt|/g, V |dgamma/dt|/g, |dq/dt|/kappa) at the solution, kappa = rho V^2 S c/(2 I_y):
    // the last is the pitching-moment coefficient left.
    double residual = 0.0;
};

// Newton from `guess` (its dV/V_e, dH or gamma, dalpha); an infeasible guess starts from the trim.
FullRetrim full_nonlinear_retrim(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                                 const TrimResult& trim, const Eigen::Vector2d& control, const Vector5d& guess,
                                 RetrimKind kind);

}  // namespace phugoid
