#include "core/linear_model.hpp"
#include "core/polar.hpp"

#include <cmath>

namespace phugoid {

Eigen::Matrix3d LinearModel::A() const {
    Eigen::Matrix3d a;
    a << U_V, U_H, U_gamma,
         0.0, 0.0, speed_mps,
         Gamma_V, Gamma_H, 0.0;
    return a;
}

std::optional<Eigen::Matrix<double, 3, 2>> LinearModel::B() const {
    if (!U_alpha || !U_F || !Gamma_alpha || !Gamma_F) return std::nullopt;
    Eigen::Matrix<double, 3, 2> b;
    b << *U_alpha, *U_F,
         0.0, 0.0,
         *Gamma_alpha, *Gamma_F;
    return b;
}

LinearModel linearize(const Aircraft& ac, const AtmosphereState& atm, const TrimResult& tr, double g) {
    const double V = tr.speed_mps;
    const double E = tr.E_prime;
    const double theta = tr.alpha_rad + ac.thrust_angle_rad;
    const double t = theta == tr.theta_rad ? tr.tan_theta : std::tan(theta);  // the trim's, when it is the same angle
    const double n_V = ac.engine.n_V;
    const double n_rho = ac.engine.n_rho;
    const double rho_H = atm.rho_H_per_m;
    const double gVE = g / (V * E);  // g/(V_e E'), the recurring factor [1/s]
    // rho S V / (2 m): the corrected coefficient of C_Dalpha and C_Lalpha (errata #2) [1/s].
    const double aero = atm.density_kg_m3 * ac.wing_area_m2 * V / (2.0 * ac.mass_kg);

    LinearModel m;
    m.speed_mps = V;
    m.gravity_mps2 = g;
    m.U_V = (n_V - 2.0) * gVE;
    m.U_H = (n_rho - 1.0) * rho_H * gVE;
    m.U_gamma = -g / V;
    m.Gamma_V = 2.0 * g / V + (n_V - 2.0) * gVE * t;
    m.Gamma_H = rho_H * (g / V + (n_rho - 1.0) * gVE * t);
    m.U_alpha = -(aero * tr.CD_alpha_per_rad + gVE * t);
    m.U_F = gVE;
    m.Gamma_alpha = aero * ac.CL_alpha_per_rad + gVE;
    m.Gamma_F = gVE * t;
    const double A3 = g * gVE * rho_H * (n_V - 2.0 * n_rho);
    m.A3_trimmed = A3 == 0.0 ? 0.0 : A3;  // +0 where a factor vanishes, whatever rho_H's sign
    return m;
}

LinearModel linear_model_from_input(const LinearModelInput& in) {
    LinearModel m;
    m.speed_mps = in.speed_mps;
    m.gravity_mps2 = in.gravity_mps2;
    m.U_V = in.U_V;
    m.U_H = in.U_H;
    m.U_gamma = in.U_gamma;
    m.Gamma_V = in.Gamma_V;
    m.Gamma_H = in.Gamma_H;
    m.U_alpha = in.U_alpha;
    m.U_F = in.U_F;
    m.Gamma_alpha = in.Gamma_alpha;
    m.Gamma_F = in.Gamma_F;
    return m;
}

double pressure_altitude_at(const Condition& cond, double dz_m) {
    return pressure_altitude_above(cond.altitude_m, dz_m, cond.isa_offset_K);
}

Characteristic characteristic(const LinearModel& m) {
    const double V = m.speed_mps;
    const double A3 = m.A3_trimmed ? *m.A3_trimmed : V * (m.U_V * m.Gamma_H - m.U_H * m.Gamma_V);
    return {-m.U_V, -V * m.Gamma_H - m.U_gamma * m.Gamma_V, A3};
}

Eigen::Vector3d nonlinear_rates(const Aircraft& ac, const Condition& cond, const TrimResult& tr,
                                const Eigen::Vector3d& x, const Eigen::Vector2d& u) {
    const double g = cond.gravity_mps2;
    const double V_e = tr.speed_mps;
    const double V = V_e * (1.0 + x(0));
    const double H = pressure_altitude_at(cond, x(1));
    const double gamma = x(2);
    const double alpha = tr.alpha_rad + u(0);

    const AtmosphereState here = [&] {
        if (cond.atmosphere == AtmosphereModel::constant_density) return atmosphere_at(cond);
        return isa(H, cond.isa_offset_K);
    }();
    const double rho_e = isa(cond.altitude_m, cond.isa_offset_K).density_kg_m3;

    const double F = thrust_N(ac, tr.thrust_N, u(1), V / V_e, here.density_kg_m3 / rho_e);
    const double CL = lift_coefficient(ac, alpha);
    const double CD = drag_coefficient(ac, CL);
    const double qS = 0.5 * here.density_kg_m3 * V * V * ac.wing_area_m2;
    const double m = ac.mass_kg;
    const double theta = alpha + ac.thrust_angle_rad;

    const double V_dot = (F * std::cos(theta) - m * g * std::sin(gamma) - qS * CD) / m;
    const double H_dot = V * std::sin(gamma);
    const double gamma_dot = (F * std::sin(theta) - m * g * std::cos(gamma) + qS * CL) / (m * V);
    return {V_dot / V_e, H_dot, gamma_dot};
}

Eigen::Vector3d perturbation_state(const Perturbation& p, double speed_mps) {
    const double V_hat = p.dV_hat ? *p.dV_hat : p.dV_mps.value_or(0.0) / speed_mps;
    return {V_hat, p.dH_m, p.gamma_rad};
}

}  // namespace phugoid
