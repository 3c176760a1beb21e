#include "core/full_model.hpp"

#include <cmath>

#include <Eigen/LU>

#include "core/constants.hpp"
#include "core/polar.hpp"

namespace phugoid {

double speed_of_sound_gradient_per_m(const Condition& cond, const AtmosphereState& atm) {
    if (cond.atmosphere == AtmosphereModel::constant_density) return 0.0;
    const double tau_H = -atm.rho_H_per_m - constants::g0_mps2 / (constants::R_air_J_kgK * atm.temperature_K);
    return 0.5 * tau_H;  // a = sqrt(1.4 R T)
}

FullTrim full_trim(const Aircraft& ac, const PitchData& p, const Condition& cond, const AtmosphereState& atm,
                   const TrimResult& tr) {
    FullTrim t;
    t.speed_of_sound_mps = atm.speed_of_sound_mps;
    t.mach = tr.speed_mps / atm.speed_of_sound_mps;
    t.a_H_per_m = speed_of_sound_gradient_per_m(cond, atm);
    if (p.Cm_delta) t.delta_e_rad = -(p.Cm0 + p.Cm_alpha * tr.alpha_rad) / *p.Cm_delta;
    t.static_margin = -p.Cm_alpha / ac.CL_alpha_per_rad;
    return t;
}

double two_mu(const Aircraft& ac, const PitchData& p, double rho) {
    return 4.0 * ac.mass_kg / (rho * ac.wing_area_m2 * p.chord_m);
}

DescriptorCheck descriptor_check(const Aircraft& ac, const PitchData& p, double rho) {
    DescriptorCheck d;
    d.two_mu = two_mu(ac, p, rho);
    d.D = 1.0 + p.CL_alpha_dot / d.two_mu;
    d.singular = !(std::abs(d.D) >= singular_descriptor_tolerance);
    return d;
}

FullLinearization full_linearize(const Aircraft& ac, const PitchData& p, const Condition& cond,
                                 const AtmosphereState& atm, const TrimResult& tr) {
    FullLinearization out;
    const double rho = atm.density_kg_m3;
    const DescriptorCheck descriptor = descriptor_check(ac, p, rho);
    out.two_mu = descriptor.two_mu;
    out.D = descriptor.D;
    out.CL_alpha_dot = p.CL_alpha_dot;
    if (descriptor.singular) {
        out.status = FullModelStatus::singular_descriptor;
        return out;
    }

    const double V = tr.speed_mps, g = cond.gravity_mps2;
    const double S = ac.wing_area_m2, m = ac.mass_kg, c = p.chord_m;
    const double theta = tr.alpha_rad + ac.thrust_angle_rad;
    const double t = theta == tr.theta_rad ? tr.tan_theta : std::tan(theta);  // the trim's, as linearize() uses
    const double n_V = ac.engine.n_V, n_rho = ac.engine.n_rho;
    const double rho_H = atm.rho_H_per_m;
    FullModel f;
    f.speed_mps = V;
    f.gravity_mps2 = g;
    f.mach = V / atm.speed_of_sound_mps;
    f.a_H_per_m = speed_of_sound_gradient_per_m(cond, atm);
    f.rho_H_per_m = rho_H;
    f.sigma = rho * S * V / (2.0 * m);
    f.two_mu = out.two_mu;
    f.kappa = rho * V * V * S * c / (2.0 * p.pitch_inertia_kg_m2);
    f.tau = c / (2.0 * V);
    f.G = g / (V * tr.E_prime);
    f.D = out.D;
    f.CD_alpha = drag_slope_per_rad(ac, tr.CL);
    f.CD_delta = 2.0 * ac.k * tr.CL * p.CL_delta;
    const double M = f.mach, a_H = f.a_H_per_m, sigma = f.sigma, G = f.G, kappa = f.kappa;

    f.U_V = (n_V - 2.0) * G - sigma * M * p.CD_M;
    f.U_H = (n_rho - 1.0) * rho_H * G + sigma * M * a_H * p.CD_M;
    f.U_gamma = -g / V;
    f.U_alpha = -(sigma * f.CD_alpha + G * t);
    f.U_q = 0.0;
    f.U_delta = -sigma * f.CD_delta;
    f.U_F = G;
    f.Gamma_p_V = 2.0 * g / V + (n_V - 2.0) * G * t + sigma * M * p.CL_M;
    f.Gamma_p_H = rho_H * (g / V + (n_rho - 1.0) * G * t) - sigma * M * a_H * p.CL_M;
    f.Gamma_p_alpha = sigma * ac.CL_alpha_per_rad + G;
    f.Gamma_p_q = p.CL_q / f.two_mu;
    f.Gamma_p_alpha_dot = p.CL_alpha_dot / f.two_mu;
    f.Gamma_p_delta = sigma * p.CL_delta;
    f.Gamma_p_F = G * t;
    f.M_p_V = kappa * M * p.Cm_M;
    f.M_p_H = -kappa * M * a_H * p.Cm_M;
    f.M_p_alpha = kappa * p.Cm_alpha;
    f.M_p_q = kappa * f.tau * p.Cm_q;
    f.M_p_alpha_dot = kappa * f.tau * p.Cm_alpha_dot;
    f.M_p_delta = p.Cm_delta ? kappa * *p.Cm_delta : 0.0;

    const double D = f.D;
    f.Gamma_V = f.Gamma_p_V / D;
    f.Gamma_H = f.Gamma_p_H / D;
    f.Gamma_alpha = f.Gamma_p_alpha / D;
    f.Gamma_delta = f.Gamma_p_delta / D;
    f.Gamma_F = f.Gamma_p_F / D;
    f.Gamma_q = (p.CL_q + p.CL_alpha_dot) / (f.two_mu + p.CL_alpha_dot);
    f.Alpha_V = -f.Gamma_V;
    f.Alpha_H = -f.Gamma_H;
    f.Alpha_alpha = -f.Gamma_alpha;
    f.Alpha_delta = -f.Gamma_delta;
    f.Alpha_F = -f.Gamma_F;
    f.Alpha_q = (f.two_mu - p.CL_q) / (f.two_mu + p.CL_alpha_dot);
    f.M_V = f.M_p_V - f.M_p_alpha_dot * f.Gamma_V;
    f.M_H = f.M_p_H - f.M_p_alpha_dot * f.Gamma_H;
    f.M_alpha = f.M_p_alpha - f.M_p_alpha_dot * f.Gamma_alpha;
    f.M_delta = f.M_p_delta - f.M_p_alpha_dot * f.Gamma_delta;
    f.M_F = -f.M_p_alpha_dot * f.Gamma_F;
    f.M_q = f.M_p_q + f.M_p_alpha_dot * f.Alpha_q;
    out.model = f;
    return out;
}

Matrix5d FullModel::E() const {
    Matrix5d e = Matrix5d::Identity();
    e(fs_gamma, fs_alpha) = -Gamma_p_alpha_dot;
    e(fs_alpha, fs_gamma) = 1.0;
    e(fs_q, fs_alpha) = -M_p_alpha_dot;
    return e;
}

Matrix5d FullModel::A_prime() const {
    Matrix5d a;
    a << U_V, U_H, U_gamma, U_alpha, U_q,
         0.0, 0.0, speed_mps, 0.0, 0.0,
         Gamma_p_V, Gamma_p_H, 0.0, Gamma_p_alpha, Gamma_p_q,
         0.0, 0.0, 0.0, 0.0, 1.0,
         M_p_V, M_p_H, 0.0, M_p_alpha, M_p_q;
    return a;
}

Matrix52d FullModel::B_prime() const {
    Matrix52d b;
    b << U_delta, U_F,
         0.0, 0.0,
         Gamma_p_delta, Gamma_p_F,
         0.0, 0.0,
         M_p_delta, 0.0;
    return b;
}

Matrix5d FullModel::A() const {
    Matrix5d a;
    a << U_V, U_H, U_gamma, U_alpha, U_q,
         0.0, 0.0, speed_mps, 0.0, 0.0,
         Gamma_V, Gamma_H, 0.0, Gamma_alpha, Gamma_q,
         Alpha_V, Alpha_H, 0.0, Alpha_alpha, Alpha_q,
         M_V, M_H, 0.0, M_alpha, M_q;
    return a;
}

Matrix52d FullModel::B() const {
    Matrix52d b;
    b << U_delta, U_F,
         0.0, 0.0,
         Gamma_delta, Gamma_F,
         Alpha_delta, Alpha_F,
         M_delta, M_F;
    return b;
}

Quintic characteristic(const FullModel& f) {
    // Similarity with h = (g/V^2) dH: every entry of the scaled A is of the size of a rate.
    const double h = f.gravity_mps2 / (f.speed_mps * f.speed_mps);
    Matrix5d A = f.A();
    A.row(fs_H) *= h;
    A.col(fs_H) /= h;
    // Faddeev-LeVerrier: M_1 = I, M_k = A M_{k-1} + c_{k-1} I, c_k = -tr(A M_k)/k; each A M_k is
    // formed once and reused for M_{k+1} (three 5x5 products).
    Quintic q;
    const Matrix5d I = Matrix5d::Identity();
    q.c[0] = -A.trace();
    Matrix5d AM = A * (A + q.c[0] * I);
    q.c[1] = -AM.trace() / 2.0;
    AM = A * (AM + q.c[1] * I);
    q.c[2] = -AM.trace() / 3.0;
    AM = A * (AM + q.c[2] * I);
    q.c[3] = -AM.trace() / 4.0;
    const bool H_column_vanishes = f.U_H == 0.0 && f.Gamma_H == 0.0 && f.Alpha_H == 0.0 && f.M_H == 0.0;
    if (H_column_vanishes) {
        q.c[4] = 0.0;
    } else {
        const Eigen::Matrix3d P{{f.U_V, f.U_H, f.U_alpha},
                                {f.Gamma_p_V, f.Gamma_p_H, f.Gamma_p_alpha},
                                {f.M_p_V, f.M_p_H, f.M_p_alpha}};
        q.c[4] = -(f.speed_mps / f.D) * P.determinant();
    }
    return q;
}

NeutralHeight neutral_height(const FullModel& f, const Quintic& q) {
    if (q.c[4] != 0.0) return NeutralHeight::none;
    if (f.U_H == 0.0 && f.Gamma_H == 0.0 && f.Alpha_H == 0.0 && f.M_H == 0.0) return NeutralHeight::constant_density;
    if (f.M_p_V == 0.0 && f.M_p_H == 0.0 && f.M_p_alpha == 0.0) return NeutralHeight::no_pitch_stiffness;
    return NeutralHeight::force_balance;
}

}  // namespace phugoid
