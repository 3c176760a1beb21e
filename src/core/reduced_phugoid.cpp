#include "core/reduced_phugoid.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "core/linear_system.hpp"
#include "core/relative_error.hpp"

namespace phugoid {
namespace {

constexpr double pi = std::numbers::pi;

// s^3 + A1 s^2 + A2 s + A3 = (s - r)(s^2 + P s + Q) with r the small real root, by the fixed point
// P = A1 + r, Q = A2 + r P, r = -A3/Q (it converges like (r/omega)^2 per step: fast when the height
// root is well below the phugoid's frequency); a pair is required. Otherwise Cardano's
// (solve_characteristic).
Roots split_cubic(const Characteristic& c) {
    double r = 0.0, P = c.A1, Q = c.A2;
    for (int i = 0; i < 30 && c.A3 != 0.0; ++i) {
        if (Q == 0.0) return solve_characteristic(c);
        const double r_new = -c.A3 / Q;
        const bool converged = std::abs(r_new - r) <= 1e-15 * std::abs(r_new);
        r = r_new;
        P = c.A1 + r;
        Q = c.A2 + r * P;
        if (converged) break;
        if (i == 29) return solve_characteristic(c);
    }
    const double disc = P * P - 4.0 * Q;
    if (!(disc < 0.0) || !(std::abs(r) < std::sqrt(Q))) return solve_characteristic(c);
    Roots roots;
    roots.kind = RootsKind::oscillatory;
    roots.s1 = r;
    roots.a = -0.5 * P;
    roots.b = 0.5 * std::sqrt(-disc);
    return roots;
}

CubicPhugoid solve_cubic(const Eigen::Matrix3d& A, const Characteristic& c, bool fast) {
    CubicPhugoid p;
    p.A = A;
    p.characteristic = c;
    p.roots = fast ? split_cubic(c) : solve_characteristic(c);
    const Roots& r = p.roots;
    const std::array<Complex, 3> roots = r.eigenvalues();
    const double tolerance = neutral_tolerance(roots);
    p.height = make_height_mode(r.s1, tolerance);
    p.phugoid = r.kind == RootsKind::oscillatory ? make_mode({r.a, r.b}, {r.a, -r.b}, tolerance)
                                                 : make_mode(r.s3, r.s2, tolerance);
    return p;
}

}  // namespace

CubicPhugoid cubic_phugoid(const Eigen::Matrix3d& A) {
    const double minors = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) + A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0) +
                          A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    return solve_cubic(A, {-A.trace(), minors, -A.determinant()}, true);
}

CubicPhugoid cubic_phugoid(const LinearModel& model) { return solve_cubic(model.A(), characteristic(model), false); }

SlowFastBlocks slow_fast_blocks(const Matrix5d& A) {
    return {A.topLeftCorner<3, 3>(), A.topRightCorner<3, 2>(), A.bottomLeftCorner<2, 3>(), A.bottomRightCorner<2, 2>()};
}

Eigen::Matrix3d schur_complement(const SlowFastBlocks& b) { return b.ss - b.sf * b.ff.inverse() * b.fs; }

std::optional<QuasiStatic> quasi_static(const FullModel& f, const PitchData& p) {
    if (p.Cm_alpha == 0.0) return std::nullopt;
    QuasiStatic qs;
    const double M = f.mach, a_H = f.a_H_per_m;
    qs.D_qs = 1.0 - p.CL_q / f.two_mu + f.Gamma_p_alpha * f.tau * p.Cm_q / p.Cm_alpha;
    if (qs.D_qs == 0.0) return std::nullopt;
    const double Gamma_V = (f.Gamma_p_V - f.Gamma_p_alpha * M * p.Cm_M / p.Cm_alpha) / qs.D_qs;
    const double Gamma_H = (f.Gamma_p_H + f.Gamma_p_alpha * M * a_H * p.Cm_M / p.Cm_alpha) / qs.D_qs;
    qs.k_V = -(M * p.Cm_M + f.tau * p.Cm_q * Gamma_V) / p.Cm_alpha;
    qs.k_H_per_m = (M * a_H * p.Cm_M - f.tau * p.Cm_q * Gamma_H) / p.Cm_alpha;
    // The notes' structure (0 0 V in the H row): its cubic by the notes' closed forms, so that
    // A3 = 0 exactly with constant density.
    LinearModel cubic;
    cubic.speed_mps = f.speed_mps;
    cubic.gravity_mps2 = f.gravity_mps2;
    cubic.U_V = f.U_V + f.U_alpha * qs.k_V;
    cubic.U_H = f.U_H + f.U_alpha * qs.k_H_per_m;
    cubic.U_gamma = f.U_gamma;
    cubic.Gamma_V = Gamma_V;
    cubic.Gamma_H = Gamma_H;
    qs.model = solve_cubic(cubic.A(), characteristic(cubic), true);
    return qs;
}

std::optional<CubicPhugoid> quasi_static_1(const FullModel& f) {
    const SlowFastBlocks b = slow_fast_blocks(f.A());
    if (b.ff.determinant() == 0.0) return std::nullopt;
    const Eigen::Matrix2d ff_inv = b.ff.inverse();
    const Eigen::Matrix<double, 2, 3> L0 = -ff_inv * b.fs;
    const Eigen::Matrix3d A_qs = b.ss + b.sf * L0;
    const Eigen::Matrix<double, 2, 3> L1 = ff_inv * (L0 * A_qs - b.fs);
    return cubic_phugoid(b.ss + b.sf * L1);
}

Phillips phillips_from(double R_s, double R_D, double R_P, double scale, double re, double im_squared) {
    Phillips p;
    p.R_s = R_s;
    p.R_D = R_D;
    p.R_P = R_P;
    if (im_squared > 0.0 && std::isfinite(im_squared)) {
        const Complex lambda(scale * re, scale * std::sqrt(im_squared));
        p.eigenvalue = lambda;
        p.natural_frequency_rad_s = std::abs(lambda);
        p.damping_ratio = -lambda.real() / *p.natural_frequency_rad_s;
        p.period_s = 2.0 * pi / lambda.imag();
    }
    return p;
}

Phillips phillips(const Aircraft& ac, const PitchData& pd, const AtmosphereState& atm, const TrimResult& tr, double g) {
    const double V = tr.speed_mps, rho = atm.density_kg_m3, S = ac.wing_area_m2, m = ac.mass_kg, c = pd.chord_m;
    const double CL = tr.CL, CD = tr.CD;
    const double R_gx = g * c / (2.0 * V * V);
    const double r = rho * S * c / (4.0 * m);
    const double R_za = r * (-ac.CL_alpha_per_rad - CD);
    const double R_xa = r * (CL - tr.CD_alpha_per_rad);
    const double inertia = rho * S * c * c * c / (8.0 * pd.pitch_inertia_kg_m2);
    const double R_ma = inertia * pd.Cm_alpha, R_mq = inertia * pd.Cm_q;
    const double Delta = R_ma - R_za * R_mq;
    const double R_s = R_ma / Delta, R_D = R_xa * R_mq / Delta, R_P = R_gx * R_s * (R_za + R_mq) / Delta;
    const double drag = CD / CL + R_D;
    return phillips_from(R_s, R_D, R_P, g / V, -CD / CL - R_D + R_P, 2.0 * R_s - drag * drag);
}

Lanchester lanchester(double V, double g, std::optional<double> CL, std::optional<double> CD) {
    Lanchester l;
    l.natural_frequency_rad_s = std::sqrt(2.0) * g / V;
    l.period_s = pi * std::sqrt(2.0) * V / g;
    if (CL && CD && *CL != 0.0) l.damping_ratio = *CD / (std::sqrt(2.0) * *CL);
    return l;
}

ComparisonRow comparison_row(const Mode& ph, std::optional<double> s1) {
    ComparisonRow row;
    row.natural_frequency_rad_s = ph.natural_frequency_rad_s;
    row.damping_ratio = ph.damping_ratio;
    row.period_s = ph.period_s;
    row.s1 = s1;
    return row;
}

ComparisonRow comparison_row(const Phillips& p) {
    ComparisonRow row;
    row.natural_frequency_rad_s = p.natural_frequency_rad_s;
    row.damping_ratio = p.damping_ratio;
    row.period_s = p.period_s;
    return row;
}

ComparisonRow comparison_row(const Lanchester& l) {
    ComparisonRow row;
    row.natural_frequency_rad_s = l.natural_frequency_rad_s;
    row.damping_ratio = l.damping_ratio;
    row.period_s = l.period_s;
    return row;
}

void compare_with(ComparisonRow& row, const ComparisonRow& full) {
    row.rel_error_natural_frequency = relative_error(row.natural_frequency_rad_s, full.natural_frequency_rad_s);
    row.rel_error_damping_ratio = relative_error(row.damping_ratio, full.damping_ratio);
    row.rel_error_period = relative_error(row.period_s, full.period_s);
    row.rel_error_s1 = relative_error(row.s1, full.s1);
}

}  // namespace phugoid
