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

}  // namespace phugoid::identify
