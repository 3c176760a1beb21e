// The equation error of identify (core/identify.hpp): the CG model's A fitted to the record's
// derivatives in integral form, with its coloured intervals; and gamma from the altitude.
#include "core/identify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include <Eigen/Dense>

namespace phugoid::identify {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd flight_path_from_altitude(const std::vector<double>& t, const VectorXd& dH, double V) {
    const Index N = dH.size();
    const int m = smoothing_half_width(median_spacing(t));
    VectorXd gamma(N);
    for (Index i = 0; i < N; ++i) {
        const Index lo = std::max<Index>(0, i - m), hi = std::min<Index>(N - 1, i + m);
        // The slope of the least-squares line through the samples lo..hi (closed form of a 2-parameter fit).
        double st = 0.0, sh = 0.0;
        const double cnt = static_cast<double>(hi - lo + 1);
        for (Index k = lo; k <= hi; ++k) {
            st += t[static_cast<std::size_t>(k)];
            sh += dH(k);
        }
        const double tm = st / cnt, hm = sh / cnt;
        double num = 0.0, den = 0.0;
        for (Index k = lo; k <= hi; ++k) {
            const double dtk = t[static_cast<std::size_t>(k)] - tm;
            num += dtk * (dH(k) - hm);
            den += dtk * dtk;
        }
        gamma(i) = num / den / V;
    }
    return gamma;
}

namespace {

VectorXd cumulative_integral(const std::vector<double>& t, const VectorXd& x) {
    VectorXd I(x.size());
    I(0) = 0.0;
    for (Index i = 1; i < x.size(); ++i)
        I(i) = I(i - 1) + 0.5 * (x(i) + x(i - 1)) * (t[static_cast<std::size_t>(i)] - t[static_cast<std::size_t>(i - 1)]);
    return I;
}

// Gradients of omega_n and zeta of the root s with respect to (A1, A2, A3).
void root_gradients(std::complex<double> s, double A1, double A2, Eigen::Vector3d& g_wn, Eigen::Vector3d& g_zeta) {
    const std::complex<double> dP = 3.0 * s * s + 2.0 * A1 * s + A2;
    const std::array<std::complex<double>, 3> ds{-s * s / dP, -s / dP, -1.0 / dP};
    const double r = std::abs(s);
    for (std::size_t k = 0; k < 3; ++k) {
        const double dr = (std::conj(s) * ds[k]).real() / r;
        g_wn(static_cast<Index>(k)) = dr;
        g_zeta(static_cast<Index>(k)) = -ds[k].real() / r + s.real() * dr / (r * r);
    }
}

}  // namespace

EquationError equation_error(const EquationErrorInput& in) {
    const std::vector<double>& t = in.times_s;
    const auto N = static_cast<Index>(t.size());
    const double g = in.gravity_mps2, V0 = in.speed_mps;
    const VectorXd IV = cumulative_integral(t, in.V_hat);
    const VectorXd IH = cumulative_integral(t, in.dH_m);
    const VectorXd Ig = cumulative_integral(t, in.gamma_rad);
    VectorXd tau(N);
    for (Index i = 0; i < N; ++i) tau(i) = t[static_cast<std::size_t>(i)] - t[0];
    // V row: V_hat + (g/V0) I(gamma) = U_V I(V_hat) + b tau + c.
    const VectorXd yV = in.V_hat + (g / V0) * Ig;
    MatrixXd XV(N, 3);
    XV << IV, tau, VectorXd::Ones(N);
    const VectorXd bV = XV.colPivHouseholderQr().solve(yV);
    // gamma row: gamma = Gamma_V I(V_hat) + Gamma_H I(dH) + b tau + c.
    MatrixXd Xg(N, 4);
    Xg << IV, IH, tau, VectorXd::Ones(N);
    const VectorXd bg = Xg.colPivHouseholderQr().solve(in.gamma_rad);
    EquationError e;
    e.U_V = bV(0);
    e.Gamma_V = bg(0);
    e.Gamma_H = bg(1);
    e.A << e.U_V, 0.0, -g / V0, 0.0, 0.0, V0, e.Gamma_V, e.Gamma_H, 0.0;
    e.A1 = -e.U_V;
    e.A2 = -V0 * e.Gamma_H + (g / V0) * e.Gamma_V;
    e.A3 = V0 * e.U_V * e.Gamma_H;
    e.roots = solve_characteristic({e.A1, e.A2, e.A3});
    const VectorXd rV = yV - XV * bV, rg = in.gamma_rad - Xg * bg;
    auto r2 = [](const VectorXd& y, const VectorXd& r) {
        const double ss = (y.array() - y.mean()).square().sum();
        return ss > 0.0 ? 1.0 - r.squaredNorm() / ss : 1.0;
    };
    e.r_squared_speed = r2(yV, rV);
    e.r_squared_gamma = r2(in.gamma_rad, rg);
    std::complex<double> s{};
    if (e.roots.kind == RootsKind::oscillatory) {
        s = {e.roots.a, e.roots.b};
        const double wn = std::abs(s);
        e.natural_frequency = wn;
        e.damping_ratio = -e.roots.a / wn;
        e.period_s = 2.0 * std::numbers::pi / e.roots.b;
    }
    // Sandwich covariance of (U_V, Gamma_V, Gamma_H): each row's regressors with [tau, 1] projected out.
    auto project_trend = [&](const VectorXd& x) {
        MatrixXd T(N, 2);
        T << tau, VectorXd::Ones(N);
        return VectorXd(x - T * T.colPivHouseholderQr().solve(x));
    };
    MatrixXd GV = MatrixXd::Zero(N, 3), Gg = MatrixXd::Zero(N, 3);
    GV.col(0) = project_trend(IV);
    Gg.col(1) = project_trend(IV);
    Gg.col(2) = project_trend(IH);
    const double rmsV = rV.norm() / std::sqrt(static_cast<double>(N));
    const double rmsg = rg.norm() / std::sqrt(static_cast<double>(N));
    if (rmsV > 0.0 && rmsg > 0.0) {
        const double wV = 1.0 / rmsV, wg = 1.0 / rmsg;
        const MatrixXd M = wV * wV * GV.transpose() * GV + wg * wg * Gg.transpose() * Gg;
        const std::array<MatrixXd, 2> G{wV * GV, wg * Gg};
        const std::array<VectorXd, 2> r{wV * rV, wg * rg};
        MatrixXd S = MatrixXd::Zero(3, 3);
        for (std::size_t a = 0; a < 2; ++a)
            for (std::size_t b = 0; b < 2; ++b) S += lag_sum(G[a], r[a], G[b], r[b], in.lags);
        const MatrixXd Minv = M.inverse();
        e.cov_coloured = Minv * S * Minv;
        e.critical = critical_value(static_cast<double>(in.lags) / static_cast<double>(N));
        // Jacobian of (A1, A2, A3) with respect to (U_V, Gamma_V, Gamma_H).
        Eigen::Matrix3d JA;
        JA << -1.0, 0.0, 0.0, 0.0, g / V0, -V0, V0 * e.Gamma_H, 0.0, V0 * e.U_V;
        const Eigen::Matrix3d CA = JA * e.cov_coloured * JA.transpose();
        for (Index k = 0; k < 3; ++k) e.sd_A[static_cast<std::size_t>(k)] = std::sqrt(std::max(0.0, CA(k, k)));
        if (e.natural_frequency) {
            Eigen::Vector3d gw, gz;
            root_gradients(s, e.A1, e.A2, gw, gz);
            e.sd_natural_frequency = std::sqrt(std::max(0.0, gw.dot(CA * gw)));
            e.sd_damping_ratio = std::sqrt(std::max(0.0, gz.dot(CA * gz)));
        }
    }
    return e;
}

}  // namespace phugoid::identify
