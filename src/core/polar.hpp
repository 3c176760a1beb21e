// The one aircraft model of every computation (trim, trim limits, both linearizations, both sets
// of nonlinear equations): the polar C_L = C_L0 + C_Lalpha alpha, C_D = C_D0 + k C_L^2, its slope
// C_Dalpha = 2 k C_L C_Lalpha, and the thrust law F = F_e (1 + dF_hat) (V/V_e)^n_V (rho/rho_e)^n_rho.
// A model adds its own terms (elevator, rates, Mach) to these; it never writes them again.
#pragma once

#include <cmath>

#include "core/case.hpp"

namespace phugoid {

inline double lift_coefficient(const Aircraft& ac, double alpha_rad) { return ac.CL0 + ac.CL_alpha_per_rad * alpha_rad; }
inline double drag_coefficient(const Aircraft& ac, double CL) { return ac.CD0 + ac.k * CL * CL; }
// dC_D/d(alpha) at the lift coefficient CL: 2 k C_L C_Lalpha.
inline double drag_slope_per_rad(const Aircraft& ac, double CL) { return 2.0 * ac.k * CL * ac.CL_alpha_per_rad; }

// The thrust at throttle (1 + dF_hat) times the trim's, at speed V_e (1 + dV_hat) and density ratio
// rho/rho_e, the engine's law of the case.
inline double thrust_N(const Aircraft& ac, double trim_thrust_N, double dF_hat, double speed_ratio,
                       double density_ratio) {
    return trim_thrust_N * (1.0 + dF_hat) * std::pow(speed_ratio, ac.engine.n_V) *
           std::pow(density_ratio, ac.engine.n_rho);
}

}  // namespace phugoid
