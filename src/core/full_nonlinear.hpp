// The nonlinear rigid-body longitudinal equations of the full model (docs/model.md
// §4.2): flat earth, still air, wind axes, quasi-steady aerodynamics, thrust through the CG.
//     m dV/dt     = F cos(alpha + alpha_F) - D - m g sin(gamma)
//     m V dgamma/dt = F sin(alpha + alpha_F) + L - m g cos(gamma)
//     dalpha/dt   = q - dgamma/dt
//     I_y dq/dt   = q_dyn S c C_m,           dH/dt = V sin(gamma)
// with the static lift C_Ls = CL0 + CL_alpha alpha + CL_delta ddelta_e in the polar and the rate and
// Mach terms in C_L only. Used to check A, B by finite differences and by integration.
#pragma once

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/pitch.hpp"
#include "core/trim.hpp"

namespace phugoid {

using Vector5d = Eigen::Matrix<double, 5, 1>;

// d/dt of X = (dV/V_e, dH [m, real height], gamma, dalpha, q) about the trim, controls
// U = (ddelta_e [rad], dF/F_e). The alpha_dot term of the lift is solved for exactly (the nonlinear
// counterpart of the descriptor's E). The trim must have succeeded.
Vector5d full_nonlinear_rates(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                              const TrimResult& trim, const Vector5d& state, const Eigen::Vector2d& control);

}  // namespace phugoid
