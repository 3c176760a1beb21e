#include "core/identify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include <Eigen/Dense>
#include <unsupported/Eigen/LevenbergMarquardt>

#include "core/full_modes.hpp"

namespace phugoid::identify {

// projection(), with the Jacobian only when asked (the iteration's function values need none).
Projection project(const std::vector<double>& t, const std::vector<Eigen::VectorXd>& channels,
                   const std::vector<double>& weights, Drift drift, double sigma, double omega_d, bool with_jacobian);

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double ln2 = std::numbers::ln2;
constexpr double two_pi = 2.0 * std::numbers::pi;

Index size_of(const std::vector<double>& v) { return static_cast<Index>(v.size()); }

// The thin QR of the basis and everything a projection needs of it.
struct Solved {
    MatrixXd Q;  // N x m
    MatrixXd R;  // m x m, upper triangular
    std::vector<VectorXd> c, r;
};

Solved solve(const MatrixXd& Phi, const std::vector<VectorXd>& channels) {
    const Eigen::HouseholderQR<MatrixXd> qr(Phi);
    Solved s;
    const Index m = Phi.cols();
    s.Q = qr.householderQ() * MatrixXd::Identity(Phi.rows(), m);
    s.R = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    for (const VectorXd& y : channels) {
        const VectorXd qty = s.Q.transpose() * y;
        s.c.push_back(s.R.triangularView<Eigen::Upper>().solve(qty));
        s.r.push_back(y - s.Q * qty);
    }
    return s;
}

// dPhi/dsigma and dPhi/domega_d: nonzero only in the last two columns.
std::array<MatrixXd, 2> basis_derivatives(const std::vector<double>& t, const MatrixXd& Phi) {
    const Index n = Phi.rows(), m = Phi.cols();
    std::array<MatrixXd, 2> d{MatrixXd::Zero(n, m), MatrixXd::Zero(n, m)};
    for (Index i = 0; i < n; ++i) {
        const double tau = t[static_cast<std::size_t>(i)] - t[0];
        const double ec = Phi(i, m - 2), es = Phi(i, m - 1);
        d[0](i, m - 2) = -tau * ec;
        d[0](i, m - 1) = -tau * es;
        d[1](i, m - 2) = -tau * es;
        d[1](i, m - 1) = tau * ec;
    }
    return d;
}

// P_perp x = x - Q Q^T x.
VectorXd project_out(const MatrixXd& Q, const VectorXd& x) { return x - Q * (Q.transpose() * x); }

// The basis at one (sigma, omega_d) and its projection of every channel.
struct Evaluated {
    MatrixXd Phi;
    Solved s;
};
Evaluated evaluate_at(const std::vector<double>& t, const std::vector<VectorXd>& channels, Drift drift, double sigma,
                      double omega_d) {
    Evaluated e;
    e.Phi = basis(t, drift, sigma, omega_d);
    e.s = solve(e.Phi, channels);
    return e;
}

// The stacked weighted Jacobian of the projected residuals (Golub & Pereyra's full form),
// dr/dtheta_k = -P_perp Phi_k c - (Phi^+)^T Phi_k^T r with (Phi^+)^T = Q R^{-T}. Only the last two
// columns of Phi_k are nonzero (-tau e^{-sigma tau} cos, sin and their rotation), so Phi_k c and Phi_k^T r
// are formed from them directly.
void fill_jacobian(const std::vector<double>& t, const Evaluated& e, const std::vector<double>& weights, MatrixXd& J) {
    const Index N = e.Phi.rows(), m = e.Phi.cols(), d = m - 2;
    VectorXd tau(N);
    for (Index i = 0; i < N; ++i) tau(i) = t[static_cast<std::size_t>(i)] - t[0];
    const VectorXd tec = tau.cwiseProduct(e.Phi.col(d)), tes = tau.cwiseProduct(e.Phi.col(d + 1));
    const auto n = e.s.c.size();
    J.resize(N * static_cast<Index>(n), 2);
    const auto Rt = e.s.R.transpose().triangularView<Eigen::Lower>();
    for (std::size_t j = 0; j < n; ++j) {
        const VectorXd& c = e.s.c[j];
        const VectorXd& r = e.s.r[j];
        const double a = c(d), b = c(d + 1);
        const std::array<VectorXd, 2> Phik_c{-(a * tec + b * tes), -a * tes + b * tec};
        const double rc = tec.dot(r), rs = tes.dot(r);
        std::array<VectorXd, 2> Phik_r{VectorXd::Zero(m), VectorXd::Zero(m)};
        Phik_r[0](d) = -rc;
        Phik_r[0](d + 1) = -rs;
        Phik_r[1](d) = -rs;
        Phik_r[1](d + 1) = rc;
        for (std::size_t k = 0; k < 2; ++k) {
            const VectorXd first = project_out(e.s.Q, Phik_c[k]);
            const VectorXd second = e.s.Q * Rt.solve(Phik_r[k]);
            J.block(static_cast<Index>(j) * N, static_cast<Index>(k), N, 1) = -weights[j] * (first + second);
        }
    }
}

struct VarproFunctor : Eigen::DenseFunctor<double> {
    const std::vector<double>* t;
    const std::vector<VectorXd>* y;
    const std::vector<double>* w;
    Drift drift;
    // Jacobian evaluations: one per Levenberg-Marquardt iteration (Eigen's own count, m_iter, is left
    // unset when the minimisation stops before its first iteration).
    mutable int jacobians = 0;
    VarproFunctor(const std::vector<double>& times, const std::vector<VectorXd>& channels,
                  const std::vector<double>& weights, Drift d)
        : Eigen::DenseFunctor<double>(2, static_cast<int>(channels.size() * times.size())), t(&times),
          y(&channels), w(&weights), drift(d) {}
    // The last point's basis and projection: Levenberg-Marquardt asks for the Jacobian at the point
    // whose residual it has just evaluated, and that half of the work is then done once.
    mutable std::optional<std::array<double, 2>> cached_x;
    mutable Evaluated cached;
    const Evaluated& at(const VectorXd& x) const {
        if (!cached_x || (*cached_x)[0] != x(0) || (*cached_x)[1] != x(1)) {
            cached = evaluate_at(*t, *y, drift, x(0), x(1));
            cached_x = std::array<double, 2>{x(0), x(1)};
        }
        return cached;
    }
    int operator()(const VectorXd& x, VectorXd& f) const {
        const Evaluated& e = at(x);
        const Index N = e.Phi.rows();
        f.resize(N * static_cast<Index>(y->size()));
        for (std::size_t j = 0; j < y->size(); ++j) f.segment(static_cast<Index>(j) * N, N) = (*w)[j] * e.s.r[j];
        return 0;
    }
    int df(const VectorXd& x, MatrixXd& J) const {
        ++jacobians;
        fill_jacobian(*t, at(x), *w, J);
        return 0;
    }
};

bool converged(Eigen::LevenbergMarquardtSpace::Status s) {
    using namespace Eigen::LevenbergMarquardtSpace;
    switch (s) {
        case RelativeReductionTooSmall:
        case RelativeErrorTooSmall:
        case RelativeErrorAndReductionTooSmall:
        case CosinusTooSmall:
        case FtolTooSmall:
        case XtolTooSmall:
        case GtolTooSmall: return true;
        default: return false;
    }
}

double cost_of(const VectorXd& r) { return 0.5 * r.squaredNorm(); }

double lag1(const VectorXd& r) {
    const double den = r.squaredNorm();
    if (!(den > 0.0)) return 0.0;
    const Index n = r.size();
    return r.tail(n - 1).dot(r.head(n - 1)) / den;
}

// Fills a fit's terms, covariances and derived quantities at its (sigma, omega_d).
void finish(Fit& f, const Record& rec, const std::vector<double>& weights, bool coloured = true) {
    const std::vector<double>& t = rec.times_s;
    const Index N = size_of(t);
    const double Tw = t.back() - t.front();
    const int d = drift_terms(f.drift);
    const MatrixXd Phi = basis(t, f.drift, f.sigma, f.omega_d);
    const Solved s = solve(Phi, rec.channels);
    const auto dPhi = basis_derivatives(t, Phi);
    const std::size_t n = rec.channels.size();
    f.channels.assign(n, {});
    f.information.setZero();
    double rss = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
        ChannelTerms& ct = f.channels[j];
        ct.weight = weights[j];
        ct.coefficients = s.c[j];
        ct.residual = s.r[j];
        ct.fitted = rec.channels[j] - s.r[j];
        ct.baseline = Phi.leftCols(d) * s.c[j].head(d);
        ct.offset = s.c[j](0);
        ct.drift_per_s = d > 1 ? s.c[j](1) / Tw : 0.0;
        ct.drift_per_s2 = d > 2 ? s.c[j](2) / (Tw * Tw) : 0.0;
        ct.baseline_mean = ct.baseline.mean();
        ct.baseline_change = ct.baseline(N - 1) - ct.baseline(0);
        const double a = s.c[j](d), b = s.c[j](d + 1);
        ct.amplitude = std::hypot(a, b);
        ct.phase_deg = std::atan2(-b, a) * 180.0 / std::numbers::pi;
        ct.rms_residual = s.r[j].norm() / std::sqrt(static_cast<double>(N));
        ct.lag1_autocorrelation = lag1(s.r[j]);
        ct.G.resize(N, 2);
        ct.G.col(0) = project_out(s.Q, dPhi[0] * s.c[j]);
        ct.G.col(1) = project_out(s.Q, dPhi[1] * s.c[j]);
        const MatrixXd Gw = weights[j] * ct.G;
        f.information += Gw.transpose() * Gw;
        rss += weights[j] * weights[j] * s.r[j].squaredNorm();
    }
    f.cost = 0.5 * rss;
    const double p = 2.0 + static_cast<double>(n) * static_cast<double>(d + 2);
    const double s2 = rss / (static_cast<double>(n) * static_cast<double>(N) - p);
    const Eigen::Matrix2d Minv = f.information.inverse();
    f.cov_white = s2 * Minv;
    const double dt = median_spacing(t);
    f.lags = static_cast<int>(std::lround(two_pi / f.omega_d / (2.0 * dt)));
    f.lags = std::clamp(f.lags, 0, static_cast<int>(N) - 1);
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for (std::size_t j = 0; j < n && coloured; ++j)
        for (std::size_t k = 0; k < n; ++k)
            S += lag_sum(weights[j] * f.channels[j].G, weights[j] * f.channels[j].residual,
                         weights[k] * f.channels[k].G, weights[k] * f.channels[k].residual, f.lags);
    f.cov_coloured = Minv * S * Minv;
    f.bandwidth_ratio = static_cast<double>(f.lags) / static_cast<double>(N);
    f.critical = critical_value(f.bandwidth_ratio);
    f.estimate = characteristics(f.sigma, f.omega_d);
    f.sd_white = standard_deviations(f.sigma, f.omega_d, f.cov_white);
    f.sd_coloured = standard_deviations(f.sigma, f.omega_d, f.cov_coloured);
    f.cycles_in_window = Tw * f.omega_d / two_pi;
    if (f.cycles_in_window < 1.5) f.status = FitStatus::too_few_cycles;
    else if (two_pi / f.omega_d < 8.0 * dt) f.status = FitStatus::too_few_samples;
}

struct Minimum {
    bool ok = false;
    double sigma = 0.0, omega_d = 0.0, cost = std::numeric_limits<double>::infinity();
    int iterations = 0;
};

Minimum iterate(const Record& rec, const std::vector<double>& weights, Drift drift, double sigma, double omega_d) {
    VarproFunctor functor(rec.times_s, rec.channels, weights, drift);
    Eigen::LevenbergMarquardt<VarproFunctor> lm(functor);
    lm.setXtol(1e-12);
    lm.setFtol(1e-14);
    lm.setMaxfev(200);
    VectorXd x(2);
    x << sigma, omega_d;
    const auto status = lm.minimize(x);
    Minimum m;
    m.iterations = functor.jacobians;
    if (!converged(status) || !std::isfinite(x(0)) || !(x(1) > 0.0)) return m;
    m.ok = true;
    m.sigma = x(0);
    m.omega_d = x(1);
    m.cost = cost_of(project(rec.times_s, rec.channels, weights, drift, x(0), x(1), false).residual);
    return m;
}

}  // namespace

std::optional<double> Characteristics::time_to_half_s() const {
    return values[q_sigma] > 0.0 ? std::optional(ln2 / values[q_sigma]) : std::nullopt;
}
std::optional<double> Characteristics::time_to_double_s() const {
    return values[q_sigma] < 0.0 ? std::optional(ln2 / -values[q_sigma]) : std::nullopt;
}

Characteristics characteristics(double sigma, double omega_d) {
    Characteristics c;
    const double wn = std::hypot(sigma, omega_d);
    c.values = {sigma, omega_d, wn, sigma / wn, two_pi / omega_d, sigma > 0.0 ? ln2 / sigma : nan};
    return c;
}

std::array<double, quantity_count> standard_deviations(double sigma, double omega_d, const Eigen::Matrix2d& cov) {
    const double wn = std::hypot(sigma, omega_d);
    const double wn3 = wn * wn * wn;
    const std::array<Eigen::Vector2d, quantity_count> grad{
        Eigen::Vector2d(1.0, 0.0),
        Eigen::Vector2d(0.0, 1.0),
        Eigen::Vector2d(sigma / wn, omega_d / wn),
        Eigen::Vector2d(omega_d * omega_d / wn3, -sigma * omega_d / wn3),
        Eigen::Vector2d(0.0, -two_pi / (omega_d * omega_d)),
        Eigen::Vector2d(-ln2 / (sigma * sigma), 0.0),
    };
    std::array<double, quantity_count> sd{};
    for (std::size_t q = 0; q < quantity_count; ++q)
        sd[q] = std::sqrt(std::max(0.0, grad[q].dot(cov * grad[q])));
    if (!(sigma > 0.0)) sd[q_time_to_half] = nan;
    return sd;
}

std::array<double, 2> Fit::ci_white(Quantity q) const {
    return {estimate.values[q] - 1.96 * sd_white[q], estimate.values[q] + 1.96 * sd_white[q]};
}
std::array<double, 2> Fit::ci_coloured(Quantity q) const {
    return {estimate.values[q] - critical * sd_coloured[q], estimate.values[q] + critical * sd_coloured[q]};
}

double critical_value(double b) { return 1.96 + 2.9694 * b + 0.4160 * b * b - 0.5324 * b * b * b; }

MatrixXd lag_sum(const MatrixXd& Ga, const VectorXd& ra, const MatrixXd& Gb, const VectorXd& rb, int lags) {
    const Index N = ra.size();
    const Index L = std::min<Index>(lags, N - 1);
    const double invN = 1.0 / static_cast<double>(N);
    // k(l) = kappa(l) R_ab(l) for l = -L..L (R_ab(-l) = R_ba(l)), then S = G_a^T K G_b with K the banded
    // Toeplitz matrix K[i][i'] = k(i - i'): U = K G_b costs O(N L p), where lag by lag each Gamma_ab(l)
    // would cost O(N p^2).
    std::vector<double> k(static_cast<std::size_t>(2 * L + 1));
    for (Index l = 0; l <= L; ++l) {
        const double kappa = 1.0 - static_cast<double>(l) / static_cast<double>(lags + 1);
        const Index len = N - l;
        k[static_cast<std::size_t>(L + l)] = kappa * ra.tail(len).dot(rb.head(len)) * invN;
        k[static_cast<std::size_t>(L - l)] = kappa * ra.head(len).dot(rb.tail(len)) * invN;
    }
    MatrixXd U = MatrixXd::Zero(N, Gb.cols());
    for (Index c = 0; c < Gb.cols(); ++c)
        for (Index l = -L; l <= L; ++l) {
            // U[i] += k(l) G_b[i - l] for the i where i - l is inside 0..N-1.
            const Index len = N - std::abs(l);
            const double kl = k[static_cast<std::size_t>(L + l)];
            if (l >= 0) U.col(c).segment(l, len) += kl * Gb.col(c).head(len);
            else U.col(c).head(len) += kl * Gb.col(c).segment(-l, len);
        }
    return Ga.transpose() * U;
}

double median_spacing(const std::vector<double>& t) {
    std::vector<double> d(t.size() > 1 ? t.size() - 1 : 0);
    for (std::size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
    if (d.empty()) return nan;
    const auto mid = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
    std::nth_element(d.begin(), mid, d.end());
    if (d.size() % 2 == 1) return *mid;
    const double upper = *mid;
    const double lower = *std::max_element(d.begin(), mid);
    return 0.5 * (lower + upper);
}

MatrixXd basis(const std::vector<double>& t, Drift drift, double sigma, double omega_d) {
    const Index N = size_of(t);
    const int d = drift_terms(drift);
    const double Tw = t.back() - t.front();
    MatrixXd Phi(N, d + 2);
    // e^{(-sigma + i omega_d) tau}: exactly (exp, cos, sin) every 32 samples and wherever the spacing
    // changes by more than 1e-12 of itself, else by one complex multiplication by the step's factor
    // (the transcendental functions were a quarter of a fit's time; the recurrence's rounding, 32
    // multiplications at most, is ~1e-14 relative, far below any record's noise).
    const std::complex<double> s(-sigma, omega_d);
    std::complex<double> z, step;
    double step_dt = 0.0;
    for (Index i = 0; i < N; ++i) {
        const double tau = t[static_cast<std::size_t>(i)] - t[0];
        const double u = tau / Tw;
        double p = 1.0;
        for (int k = 0; k < d; ++k, p *= u) Phi(i, k) = p;
        const double dt = i > 0 ? tau - (t[static_cast<std::size_t>(i - 1)] - t[0]) : 0.0;
        if (i % 32 == 0 || !(std::abs(dt - step_dt) <= 1e-12 * step_dt)) {
            const double e = std::exp(-sigma * tau);
            z = {e * std::cos(omega_d * tau), e * std::sin(omega_d * tau)};
            if (i > 0 && !(std::abs(dt - step_dt) <= 1e-12 * step_dt)) {
                step_dt = dt;
                step = std::exp(s * dt);
            }
        } else {
            z *= step;
        }
        Phi(i, d) = z.real();
        Phi(i, d + 1) = z.imag();
    }
    return Phi;
}

Projection projection(const std::vector<double>& t, const std::vector<VectorXd>& channels,
                      const std::vector<double>& weights, Drift drift, double sigma, double omega_d) {
    return project(t, channels, weights, drift, sigma, omega_d, true);
}

Projection project(const std::vector<double>& t, const std::vector<VectorXd>& channels,
                   const std::vector<double>& weights, Drift drift, double sigma, double omega_d, bool with_jacobian) {
    const Evaluated e = evaluate_at(t, channels, drift, sigma, omega_d);
    const Index N = e.Phi.rows();
    Projection p;
    p.residual.resize(N * static_cast<Index>(channels.size()));
    for (std::size_t j = 0; j < channels.size(); ++j)
        p.residual.segment(static_cast<Index>(j) * N, N) = weights[j] * e.s.r[j];
    if (with_jacobian) fill_jacobian(t, e, weights, p.jacobian);
    return p;
}

int smoothing_half_width(double dt_s) { return static_cast<int>(std::lround(1.0 / dt_s)); }

VectorXd moving_average(const VectorXd& y, int m) {
    const Index N = y.size();
    const Index len = N - 2 * m;
    if (len <= 0) return {};
    VectorXd s(len);
    // Each window summed afresh: a running sum would accumulate rounding over thousands of samples.
    for (Index i = 0; i < len; ++i) s(i) = y.segment(i, 2 * m + 1).mean();
    return s;
}

std::optional<double> crossing_frequency(const std::vector<double>& t, const VectorXd& y) {
    const Index N = y.size();
    // Remove the least-squares straight line.
    MatrixXd X(N, 2);
    for (Index i = 0; i < N; ++i) X.row(i) << 1.0, t[static_cast<std::size_t>(i)] - t[0];
    const VectorXd detrended = y - X * X.colPivHouseholderQr().solve(y);
    const int m = smoothing_half_width(median_spacing(t));
    const VectorXd s = moving_average(detrended, m);
    std::vector<double> crossings;
    for (Index i = 1; i < s.size(); ++i) {
        const double a = s(i - 1), b = s(i);
        if ((a < 0.0 && b >= 0.0) || (a > 0.0 && b <= 0.0)) {
            if (b == 0.0) continue;  // counted at the next sample's sign
            const double ta = t[static_cast<std::size_t>(i - 1 + m)], tb = t[static_cast<std::size_t>(i + m)];
            crossings.push_back(ta + (tb - ta) * a / (a - b));
        }
    }
    if (crossings.size() < 3) return std::nullopt;
    const double spacing = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
    return std::numbers::pi / spacing;
}

Fit fit(const Record& rec, Drift drift, const std::vector<double>& weights, std::optional<std::array<double, 2>> start,
        bool coloured) {
    Fit f;
    f.drift = drift;
    std::vector<Minimum> candidates;
    if (start) {
        candidates.push_back(iterate(rec, weights, drift, (*start)[0], (*start)[1]));
    } else {
        const std::optional<double> w_hat = crossing_frequency(rec.times_s, rec.channels.front());
        if (!w_hat) {
            f.status = FitStatus::no_oscillation;
            return f;
        }
        struct Start {
            double sigma, omega_d, cost;
        };
        std::vector<Start> starts;
        for (double fw : {0.8, 1.0, 1.25})
            for (double fs : {0.0, 0.03, 0.1}) {
                const double wd = fw * *w_hat, sg = fs * wd;
                starts.push_back({sg, wd, cost_of(project(rec.times_s, rec.channels, weights, drift, sg, wd, false).residual)});
            }
        std::stable_sort(starts.begin(), starts.end(), [](const Start& a, const Start& b) { return a.cost < b.cost; });
        for (std::size_t i = 0; i < 3; ++i)
            candidates.push_back(iterate(rec, weights, drift, starts[i].sigma, starts[i].omega_d));
    }
    const Minimum* best = nullptr;
    for (const Minimum& m : candidates) {
        if (!m.ok) continue;
        if (!best || m.cost < best->cost * (1.0 - 1e-12)) best = &m;
    }
    if (!best) {
        f.status = FitStatus::no_convergence;
        return f;
    }
    f.sigma = best->sigma;
    f.omega_d = best->omega_d;
    f.iterations = best->iterations;
    finish(f, rec, weights, coloured);
    return f;
}

Fit fit_joint(const Record& rec, Drift drift, const std::vector<Fit>* single) {
    std::vector<Fit> own;
    if (!single) {
        for (const VectorXd& y : rec.channels) own.push_back(fit({rec.times_s, {y}}, drift, {1.0}));
        single = &own;
    }
    std::vector<double> w(rec.channels.size(), 1.0);
    for (std::size_t j = 0; j < rec.channels.size(); ++j) {
        const Fit& s = (*single)[j];
        if (s.status == FitStatus::no_oscillation || s.status == FitStatus::no_convergence || s.channels.empty()) {
            // A channel without its own fit: weight 1/its rms about a straight line... (its scale).
            const double sd = std::sqrt((rec.channels[j].array() - rec.channels[j].mean()).square().mean());
            w[j] = sd > 0.0 ? 1.0 / sd : 1.0;
        } else {
            const double rms = s.channels[0].rms_residual;
            w[j] = rms > 0.0 ? 1.0 / rms : 1.0;
        }
    }
    if (rec.channels.size() == 1) w[0] = 1.0;
    // Exact (noise-free) channels have rms ~ 1e-15: weights of 1/rms would be arbitrary; keep them finite.
    // Pass 1 starts from the first channel's own fit (the speed channel's when it is in the fit): the
    // nine starts of §5.4 all reach that minimum on every record tried, and one run costs a third.
    std::optional<std::array<double, 2>> start;
    if (single->front().ok()) start = std::array<double, 2>{single->front().sigma, single->front().omega_d};
    Fit pass1 = fit(rec, drift, w, start, false);
    if (pass1.channels.empty()) return pass1;
    for (std::size_t j = 0; j < w.size(); ++j) {
        const double rms = pass1.channels[j].rms_residual;
        if (rms > 0.0 && rec.channels.size() > 1) w[j] = 1.0 / rms;
    }
    Fit pass2 = fit(rec, drift, w, std::array<double, 2>{pass1.sigma, pass1.omega_d});
    if (pass2.channels.empty()) return pass1;
    pass2.iterations += pass1.iterations;
    return pass2;
}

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
    p.period_s = two_pi / p.omega_d;
    return p;
}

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
    const Index N = size_of(t);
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
        e.period_s = two_pi / e.roots.b;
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
                const double z = var > 0.0 ? std::abs(diff) / std::sqrt(var) : nan;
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
