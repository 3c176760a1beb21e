#include "core/full_nonlinear.hpp"

#include <cmath>

#include "core/atmosphere.hpp"
#include "core/linear_model.hpp"
#include "core/polar.hpp"

namespace phugoid {

Vector5d full_nonlinear_rates(const Aircraft& ac, const PitchData& p, const Condition& cond, const TrimResult& tr,
                              const Vector5d& x, const Eigen::Vector2d& u) {
    const double g = cond.gravity_mps2;
    const double V_e = tr.speed_mps;
    const double V = V_e * (1.0 + x(0));
    const double gamma = x(2);
    const double alpha = tr.alpha_rad + x(3);
    const double q = x(4);
    const double d_delta = u(0);

    const AtmosphereState trim_atm = isa(cond.altitude_m, cond.isa_offset_K);
    const AtmosphereState here = cond.atmosphere == AtmosphereModel::constant_density
                                     ? atmosphere_at(cond)
                                     : isa(pressure_altitude_at(cond, x(1)), cond.isa_offset_K);
    const double rho = here.density_kg_m3;
    const double dM = V / here.speed_of_sound_mps - V_e / trim_atm.speed_of_sound_mps;

    const double F = thrust_N(ac, tr.thrust_N, u(1), V / V_e, rho / trim_atm.density_kg_m3);
    const double m = ac.mass_kg, S = ac.wing_area_m2, c = p.chord_m;
    const double qS = 0.5 * rho * V * V * S;
    const double rate_scale = c / (2.0 * V);  // q_hat = q c/(2V)
    const double CL_static = lift_coefficient(ac, alpha) + p.CL_delta * d_delta;
    const double CD = drag_coefficient(ac, CL_static) + p.CD_M * dM;
    const double theta = alpha + ac.thrust_angle_rad;

    // m V gamma_dot = F sin + qS [C_L' + CL_alpha_dot (q - gamma_dot) c/(2V)] - m g cos gamma, solved for gamma_dot.
    const double CL_known = CL_static + p.CL_q * q * rate_scale + p.CL_M * dM;
    const double lift_alpha_dot = qS * p.CL_alpha_dot * rate_scale;  // lift per rad/s of alpha_dot
    const double gamma_dot = (F * std::sin(theta) + qS * CL_known + lift_alpha_dot * q - m * g * std::cos(gamma)) /
                             (m * V + lift_alpha_dot);
    const double alpha_dot = q - gamma_dot;

    // Moment: trimmed at alpha_e (by delta_e when Cm_delta is given, by assumption otherwise).
    const double Cm_static = p.Cm_delta ? p.Cm0 + p.Cm_alpha * alpha +
                                              *p.Cm_delta * (-(p.Cm0 + p.Cm_alpha * tr.alpha_rad) / *p.Cm_delta + d_delta)
                                        : p.Cm_alpha * x(3);
    const double Cm = Cm_static + p.Cm_q * q * rate_scale + p.Cm_alpha_dot * alpha_dot * rate_scale + p.Cm_M * dM;

    Vector5d r;
    r(0) = (F * std::cos(theta) - qS * CD - m * g * std::sin(gamma)) / (m * V_e);
    r(1) = V * std::sin(gamma);
    r(2) = gamma_dot;
    r(3) = alpha_dot;
    r(4) = qS * c * Cm / p.pitch_inertia_kg_m2;
    return r;
}

}  // namespace phugoid
