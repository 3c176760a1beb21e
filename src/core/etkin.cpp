#include "core/etkin.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

namespace phugoid {

EtkinDimensional etkin_dimensional(const StabilityDerivatives& d) {
    const double rho = d.density_kg_m3, u0 = d.speed_mps, S = d.wing_area_m2, c = d.chord_m, m = d.mass_kg;
    const double st = std::sin(d.theta0_rad), ct = std::cos(d.theta0_rad);
    EtkinDimensional e;
    e.C_W = m * d.gravity_mps2 / (0.5 * rho * u0 * u0 * S);
    const double h = 0.5 * rho * u0 * S;
    e.X_u = rho * u0 * S * e.C_W * st + h * d.Cx_u;
    e.X_w = h * d.Cx_alpha;
    e.Z_u = -rho * u0 * S * e.C_W * ct + h * d.Cz_u;
    e.Z_w = h * d.Cz_alpha;
    e.Z_q = 0.25 * rho * u0 * c * S * d.Cz_q;
    e.Z_wdot = 0.25 * rho * c * S * d.Cz_alpha_dot;
    e.M_u = h * c * d.Cm_u;
    e.M_w = h * c * d.Cm_alpha;
    e.M_q = 0.25 * rho * u0 * c * c * S * d.Cm_q;
    e.M_wdot = 0.25 * rho * c * c * S * d.Cm_alpha_dot;
    e.mu = 2.0 * m / (rho * S * c);
    e.m_prime = m - e.Z_wdot;
    return e;
}

EtkinControlDimensional etkin_control_dimensional(const StabilityDerivatives& d) {
    const double qS = 0.5 * d.density_kg_m3 * d.speed_mps * d.speed_mps * d.wing_area_m2, qSc = qS * d.chord_m;
    EtkinControlDimensional u;
    u.X_delta_e = qS * d.Cx_delta_e.value_or(0.0);
    u.Z_delta_e = qS * d.Cz_delta_e.value_or(0.0);
    u.M_delta_e = qSc * d.Cm_delta_e.value_or(0.0);
    u.X_delta_p = qS * d.Cx_delta_p.value_or(0.0);
    u.Z_delta_p = qS * d.Cz_delta_p.value_or(0.0);
    u.M_delta_p = qSc * d.Cm_delta_p.value_or(0.0);
    return u;
}

std::vector<std::string_view> etkin_missing_control_derivatives(const StabilityDerivatives& d, FourStateControl control) {
    using Member = std::optional<double> StabilityDerivatives::*;
    struct Key {
        std::string_view name;
        Member member;
    };
    static constexpr std::array<Key, 3> elevator{{{"Cx_delta_e", &StabilityDerivatives::Cx_delta_e},
                                                  {"Cz_delta_e", &StabilityDerivatives::Cz_delta_e},
                                                  {"Cm_delta_e", &StabilityDerivatives::Cm_delta_e}}};
    static constexpr std::array<Key, 3> throttle{{{"Cx_delta_p", &StabilityDerivatives::Cx_delta_p},
                                                  {"Cz_delta_p", &StabilityDerivatives::Cz_delta_p},
                                                  {"Cm_delta_p", &StabilityDerivatives::Cm_delta_p}}};
    std::vector<std::string_view> missing;
    for (const Key& k : control == u4_elevator ? elevator : throttle)
        if (!(d.*k.member)) missing.push_back(k.name);
    return missing;
}

std::optional<EtkinReduced> etkin_reduced(const Eigen::Matrix4d& A, double u0, int order) {
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();  // x = P y
    P(0, 0) = 1.0;
    P(1, 2) = 1.0;
    P(2, 3) = 1.0;
    P(3, 1) = 1.0;
    P(3, 2) = 1.0 / u0;
    return slow_fast_reduced(P.inverse() * A * P, order);
}

std::optional<EtkinReduced> slow_fast_reduced(const Eigen::Matrix4d& Ay, int order) {
    const Eigen::Matrix2d ss = Ay.topLeftCorner<2, 2>(), sf = Ay.topRightCorner<2, 2>();
    const Eigen::Matrix2d fs = Ay.bottomLeftCorner<2, 2>(), ff = Ay.bottomRightCorner<2, 2>();
    if (ff.determinant() == 0.0) return std::nullopt;
    const Eigen::Matrix2d ff_inv = ff.inverse();
    const Eigen::Matrix2d L0 = -ff_inv * fs;
    EtkinReduced r;
    r.A = ss + sf * L0;
    if (order >= 1) r.A = ss + sf * (ff_inv * (L0 * r.A - fs));
    r.characteristic = {-r.A.trace(), r.A.determinant()};
    const double p = r.characteristic[0], q = r.characteristic[1];
    const double disc = p * p - 4.0 * q;
    if (disc < 0.0) {
        const Complex s(-0.5 * p, 0.5 * std::sqrt(-disc));
        r.phugoid = make_mode(s, std::conj(s));
    } else {
        const double t = -0.5 * (p + std::copysign(std::sqrt(disc), p));
        r.phugoid = make_mode(t, t != 0.0 ? q / t : 0.0);
    }
    return r;
}

bool etkin_singular(const EtkinDimensional& e, double mass_kg) { return !(std::abs(e.m_prime) >= 1e-12 * mass_kg); }

EtkinAnalysis etkin_analysis(const StabilityDerivatives& d) {
    EtkinAnalysis out;
    out.speed_mps = d.speed_mps;
    out.density_kg_m3 = d.density_kg_m3;
    const EtkinDimensional e = etkin_dimensional(d);
    out.dimensional = e;
    out.Cz_alpha_dot = d.Cz_alpha_dot;
    if (etkin_singular(e, d.mass_kg)) {
        out.status = EtkinStatus::singular_descriptor;
        return out;
    }
    const double m = d.mass_kg, mp = e.m_prime, Iy = d.pitch_inertia_kg_m2, u0 = d.speed_mps, g = d.gravity_mps2;
    const double st = std::sin(d.theta0_rad), ct = std::cos(d.theta0_rad);
    const double Zq_mu = e.Z_q + m * u0;
    Eigen::Matrix4d& A = out.A;
    A << e.X_u / m, e.X_w / m, 0.0, -g * ct,
         e.Z_u / mp, e.Z_w / mp, Zq_mu / mp, -m * g * st / mp,
         (e.M_u + e.M_wdot * e.Z_u / mp) / Iy, (e.M_w + e.M_wdot * e.Z_w / mp) / Iy,
         (e.M_q + e.M_wdot * Zq_mu / mp) / Iy, -e.M_wdot * m * g * st / (Iy * mp),
         0.0, 0.0, 1.0, 0.0;
    const Eigen::Vector4d T(1.0, 1.0 / u0, 1.0, 1.0);
    out.A_alpha = T.asDiagonal() * A * T.cwiseInverse().asDiagonal();
    // The control column (dX_c/m, dZ_c/m', dM_c/I_y + M_wdot dZ_c/(I_y m'), 0) of eq. 4.9,18: the
    // w_dot that Z_c drives also moves the moment through M_wdot.
    const EtkinControlDimensional& u = out.control = etkin_control_dimensional(d);
    out.B << u.X_delta_e / m, u.X_delta_p / m,
             u.Z_delta_e / mp, u.Z_delta_p / mp,
             (u.M_delta_e + e.M_wdot * u.Z_delta_e / mp) / Iy, (u.M_delta_p + e.M_wdot * u.Z_delta_p / mp) / Iy,
             0.0, 0.0;
    out.B_alpha = T.asDiagonal() * out.B;

    // Faddeev-LeVerrier on A_alpha (entries of the size of rates).
    Eigen::Matrix4d Mk = Eigen::Matrix4d::Identity();
    double ck = 1.0;
    for (int k = 1; k <= 4; ++k) {
        if (k > 1) Mk = out.A_alpha * Mk + ck * Eigen::Matrix4d::Identity();
        ck = -(out.A_alpha * Mk).trace() / k;
        out.characteristic[static_cast<std::size_t>(k - 1)] = ck;
    }
    out.eigenvalues = quartic_roots(out.characteristic);
    out.modes = classify_modes(out.eigenvalues);
    out.quasi_static = etkin_reduced(A, u0, 0);
    out.quasi_static_1 = etkin_reduced(A, u0, 1);

    const double rho = d.density_kg_m3, S = d.wing_area_m2, c = d.chord_m;
    const double r0 = rho * S * c / (4.0 * m);
    const double R_xmu = r0 * (d.Cx_u + 2.0 * e.C_W * st), R_zmu = r0 * (d.Cz_u - 2.0 * e.C_W * ct);
    const double R_xa = r0 * d.Cx_alpha, R_za = r0 * d.Cz_alpha;
    const double R_gx = g * c / (2.0 * u0 * u0);
    const double inertia = rho * S * c * c * c / (8.0 * Iy);
    const double R_ma = inertia * d.Cm_alpha, R_mq = inertia * d.Cm_q;
    const double Delta = R_ma - R_za * R_mq;
    const double R_s = R_ma / Delta, R_D = R_xa * R_mq / Delta, R_P = R_gx * R_s * (R_za + R_mq) / Delta;
    const double kappa_P = -(u0 / c) * R_zmu, r = R_xmu / R_zmu;
    out.phillips = phillips_from(R_s, R_D, R_P, kappa_P, -(r + R_D - R_P),
                                 -4.0 * R_gx * R_s / R_zmu - (r + R_D) * (r + R_D));
    out.lanchester = lanchester(u0, g, std::nullopt, std::nullopt);

    out.comparison = four_state_comparison(out.modes.phugoid, out.quasi_static, out.quasi_static_1, out.lanchester,
                                           out.phillips);
    out.flying_qualities = phugoid_flying_qualities(out.modes.phugoid);
    return out;
}

FourStateForm etkin_form(const StabilityDerivatives& d, const EtkinAnalysis& an) {
    FourStateForm f;
    f.system.A = an.A_alpha;
    f.system.B = an.B_alpha;
    f.system.scale = Vector4d(1.0 / d.speed_mps, 1.0, d.chord_m / (2.0 * d.speed_mps), 1.0);
    for (const FourStateControl u : {u4_elevator, u4_throttle})
        f.control_given[static_cast<std::size_t>(u)] = etkin_missing_control_derivatives(d, u).empty();
    f.eigenvalues = an.eigenvalues;
    f.characteristic = an.characteristic;
    f.modes = an.modes;
    f.speed_mps = d.speed_mps;
    return f;
}

FourStateComparison four_state_comparison(const Mode& phugoid, const std::optional<EtkinReduced>& quasi_static,
                                          const std::optional<EtkinReduced>& quasi_static_1, const Lanchester& lanchester,
                                          const std::optional<Phillips>& phillips) {
    FourStateComparison cmp;
    cmp.full = comparison_row(phugoid, std::nullopt);
    if (quasi_static) cmp.quasi_static = comparison_row(quasi_static->phugoid, std::nullopt);
    if (quasi_static_1) cmp.quasi_static_1 = comparison_row(quasi_static_1->phugoid, std::nullopt);
    cmp.lanchester = comparison_row(lanchester);
    if (phillips) cmp.phillips = comparison_row(*phillips);
    for (ComparisonRow* row : {&cmp.quasi_static, &cmp.quasi_static_1, &cmp.lanchester, &cmp.phillips})
        compare_with(*row, cmp.full);
    return cmp;
}

}  // namespace phugoid
