// The cross-checks of identify's fit (core/identify.hpp): the log decrement of the lab sheet, the
// channels' spread test, and the MIL-F-8785C level with its interval.
#include "core/identify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include <Eigen/Dense>

#include "core/flying_qualities.hpp"
#include "core/full_modes.hpp"

namespace phugoid::identify {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

Peaks log_decrement(const std::vector<double>& t, const VectorXd& x, double period_s) {
    Peaks p;
    const double dt = median_spacing(t);
    const int m = smoothing_half_width(dt);
    const VectorXd s = moving_average(x, m);
    const Index n = s.size();
    const Index D = std::max<Index>(1, static_cast<Index>(std::lround(0.3 * period_s / dt)));
    std::vector<Extremum> ext;
    for (Index i = 1; i + 1 < n; ++i) {
        const double v = s(i);
        const Index lo = std::max<Index>(0, i - D), hi = std::min<Index>(n - 1, i + D);
        const auto window = s.segment(lo, hi - lo + 1);
        const double ti = t[static_cast<std::size_t>(i + m)];
        if (v > 0.0 && v >= s(i - 1) && v > s(i + 1) && v >= window.maxCoeff()) ext.push_back({ti, v});
        else if (v < 0.0 && v <= s(i - 1) && v < s(i + 1) && v <= window.minCoeff()) ext.push_back({ti, v});
    }
    std::vector<Extremum> merged;
    for (const Extremum& e : ext) {
        if (!merged.empty() && (merged.back().deviation > 0.0) == (e.deviation > 0.0)) {
            if (std::abs(e.deviation) > std::abs(merged.back().deviation)) merged.back() = e;
        } else {
            merged.push_back(e);
        }
    }
    p.extrema = merged;
    if (merged.size() < 3) {
        p.status = PeaksStatus::too_few_extrema;
        return p;
    }
    double sum_log = 0.0;
    for (std::size_t i = 0; i + 1 < merged.size(); ++i)
        sum_log += std::log(std::abs(merged[i].deviation / merged[i + 1].deviation));
    const double pairs = static_cast<double>(merged.size() - 1);
    p.log_decrement_half = sum_log / pairs;
    const double pi = std::numbers::pi;
    p.damping_ratio = p.log_decrement_half / std::sqrt(pi * pi + p.log_decrement_half * p.log_decrement_half);
    p.omega_d = pi / ((merged.back().t_s - merged.front().t_s) / pairs);
    p.natural_frequency = p.omega_d / std::sqrt(1.0 - p.damping_ratio * p.damping_ratio);
    p.period_s = 2.0 * std::numbers::pi / p.omega_d;
    return p;
}

double chi_square_even_survival(double w, int dof) {
    double term = 1.0, sum = 1.0;
    for (int i = 1; i < dof / 2; ++i) {
        term *= (w / 2.0) / static_cast<double>(i);
        sum += term;
    }
    return std::exp(-w / 2.0) * sum;
}

std::optional<ChannelSpread> channel_spread(const std::vector<const Fit*>& fits, int lags) {
    const std::size_t n = fits.size();
    if (n < 2) return std::nullopt;
    for (const Fit* f : fits) {
        if (!f->ok() || f->channels.empty()) return std::nullopt;
        if (!(f->channels[0].rms_residual > 1e-9 * f->channels[0].amplitude)) return std::nullopt;
    }
    // The block covariance of all (sigma_j, omega_j): C_jk = M_j^-1 S_jk M_k^-1.
    const Index dim = static_cast<Index>(2 * n);
    MatrixXd C(dim, dim);
    std::vector<Eigen::Matrix2d> Minv(n);
    for (std::size_t j = 0; j < n; ++j) Minv[j] = fits[j]->information.inverse();
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k) {
            const MatrixXd S = lag_sum(fits[j]->channels[0].G, fits[j]->channels[0].residual, fits[k]->channels[0].G,
                                       fits[k]->channels[0].residual, lags);
            C.block(static_cast<Index>(2 * j), static_cast<Index>(2 * k), 2, 2) = Minv[j] * S * Minv[k];
        }
    VectorXd theta(dim);
    for (std::size_t j = 0; j < n; ++j) theta.segment(static_cast<Index>(2 * j), 2) << fits[j]->sigma, fits[j]->omega_d;
    const Index rows = static_cast<Index>(2 * (n - 1));
    MatrixXd D = MatrixXd::Zero(rows, dim);
    for (Index i = 0; i < rows; i += 2) {
        D(i, 0) = 1.0;
        D(i + 1, 1) = 1.0;
        D(i, i + 2) = -1.0;
        D(i + 1, i + 3) = -1.0;
    }
    const VectorXd d = D * theta;
    const MatrixXd DCD = D * C * D.transpose();
    ChannelSpread out;
    out.wald = d.dot(DCD.ldlt().solve(d));
    out.dof = static_cast<int>(rows);
    out.p_value = chi_square_even_survival(out.wald, out.dof);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = a + 1; b < n; ++b) {
            const Fit& fa = *fits[a];
            const Fit& fb = *fits[b];
            auto grads = [](const Fit& f) {
                const double s = f.sigma, w = f.omega_d, wn = std::hypot(s, w), wn3 = wn * wn * wn;
                return std::array<Eigen::Vector2d, 2>{Eigen::Vector2d(s / wn, w / wn),
                                                      Eigen::Vector2d(w * w / wn3, -s * w / wn3)};
            };
            const auto ga = grads(fa), gb = grads(fb);
            const auto blk = [&](std::size_t j, std::size_t k) {
                return Eigen::Matrix2d(C.block(static_cast<Index>(2 * j), static_cast<Index>(2 * k), 2, 2));
            };
            PairDifference pd;
            pd.a = a;
            pd.b = b;
            pd.natural_frequency_difference = fa.estimate.values[q_natural_frequency] - fb.estimate.values[q_natural_frequency];
            pd.damping_ratio_difference = fa.estimate.values[q_damping_ratio] - fb.estimate.values[q_damping_ratio];
            for (std::size_t q = 0; q < 2; ++q) {
                const double var = ga[q].dot(blk(a, a) * ga[q]) + gb[q].dot(blk(b, b) * gb[q]) -
                                   2.0 * ga[q].dot(blk(a, b) * gb[q]);
                const double diff = q == 0 ? pd.natural_frequency_difference : pd.damping_ratio_difference;
                const double z = var > 0.0 ? std::abs(diff) / std::sqrt(var) : std::numeric_limits<double>::quiet_NaN();
                (q == 0 ? pd.z_natural_frequency : pd.z_damping_ratio) = z;
            }
            out.pairs.push_back(pd);
        }
    return out;
}

PhugoidFlyingQualities level_of(double damping_ratio, double sigma, double omega_d) {
    // The tool's one rule (flying_qualities.cpp), given this estimate's zeta and sigma directly.
    Mode m;
    m.kind = ModeKind::oscillatory;
    m.eigenvalues = {Complex(-sigma, omega_d), Complex(-sigma, -omega_d)};
    m.damping_ratio = damping_ratio;
    return phugoid_flying_qualities(m);
}

LevelEstimate level_with_interval(const Fit& f) {
    LevelEstimate L;
    L.estimate = level_of(f.estimate.values[q_damping_ratio], f.sigma, f.omega_d);
    const auto z = f.ci_coloured(q_damping_ratio);
    const auto s = f.ci_coloured(q_sigma);
    L.damping_ratio_ci = z;
    L.ends[0] = level_of(z[1], s[1], f.omega_d);
    L.ends[1] = level_of(z[0], s[0], f.omega_d);
    return L;
}

}  // namespace phugoid::identify
