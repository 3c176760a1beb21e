#include "core/full_modes.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include <Eigen/Eigenvalues>

#include "core/linear_system.hpp"
#include "core/modes.hpp"

namespace phugoid {
namespace {

constexpr double pi = std::numbers::pi;

// A monic polynomial s^n + c[0] s^(n-1) + ... + c[n-1] and its derivative, by Horner's rule.
template <typename T, std::size_t N>
void evaluate(const std::array<double, N>& c, T s, T& p, T& dp) {
    p = T(1.0);
    dp = T(0.0);
    for (double ci : c) {
        dp = dp * s + p;
        p = p * s + ci;
    }
}

// Newton's method from a close start, keeping the iterate of smallest residual.
template <typename T, std::size_t N>
T polish(const std::array<double, N>& c, T s) {
    T p, dp;
    evaluate(c, s, p, dp);
    T best = s;
    double best_residual = std::abs(p);
    for (int i = 0; i < 12 && best_residual > 0.0; ++i) {
        if (dp == T(0.0)) break;
        s -= p / dp;
        evaluate(c, s, p, dp);
        const double residual = std::abs(p);
        if (!(residual < best_residual)) break;
        best = s;
        best_residual = residual;
    }
    return best;
}

// Roots with |Im| <= 1e-12 max|s| made real (and polished as reals), the others replaced by exact
// conjugate pairs of their upper-half members. False when the upper and lower halves do not match.
template <std::size_t N, std::size_t M>
bool finalize(const std::array<double, N>& c, std::array<Complex, M>& roots) {
    double largest = 0.0;
    for (const Complex& r : roots) largest = std::max(largest, modulus(r.real(), r.imag()));
    const double tol = 1e-12 * largest;
    std::array<Complex, M> out{};
    std::size_t n = 0, upper = 0, lower = 0;
    for (const Complex& r : roots) {
        if (std::abs(r.imag()) <= tol) out[n++] = polish(c, r.real());
        else if (r.imag() > 0.0) ++upper;
        else ++lower;
    }
    if (upper != lower) return false;
    for (const Complex& r : roots) {
        if (r.imag() > tol) {
            out[n++] = r;
            out[n++] = std::conj(r);
        }
    }
    roots = out;
    return std::all_of(roots.begin(), roots.end(), [](Complex r) { return std::isfinite(r.real()) && std::isfinite(r.imag()); });
}

// The three roots of m^3 + a m^2 + b m + c in complex arithmetic (Cardano).
std::array<Complex, 3> cubic_roots(Complex a, Complex b, Complex c) {
    const Complex P = b - a * a / 3.0;
    const Complex Q = 2.0 * a * a * a / 27.0 - a * b / 3.0 + c;
    const Complex sq = std::sqrt(Q * Q / 4.0 + P * P * P / 27.0);
    const Complex u3a = -Q / 2.0 + sq, u3b = -Q / 2.0 - sq;
    const Complex u = std::pow(std::abs(u3a) >= std::abs(u3b) ? u3a : u3b, 1.0 / 3.0);
    const Complex omega(-0.5, 0.5 * std::sqrt(3.0));
    std::array<Complex, 3> t{};
    Complex uk = u;
    for (Complex& tk : t) {
        tk = uk == Complex(0.0) ? Complex(0.0) : uk - P / (3.0 * uk);
        tk -= a / 3.0;
        uk *= omega;
    }
    return t;
}

// Ferrari's solution of the depressed quartic y^4 + p y^2 + q y + r, shifted back by -a/4.
std::array<Complex, 4> ferrari(const std::array<double, 4>& c) {
    const double a = c[0], b = c[1], cc = c[2], d = c[3];
    const double p = b - 3.0 * a * a / 8.0;
    const double q = cc - a * b / 2.0 + a * a * a / 8.0;
    const double r = d - a * cc / 4.0 + a * a * b / 16.0 - 3.0 * a * a * a * a / 256.0;
    const double shift = -a / 4.0;
    std::array<Complex, 4> y{};
    if (q == 0.0) {  // biquadratic: z = y^2, z^2 + p z + r = 0
        const Complex s = std::sqrt(Complex(p * p - 4.0 * r));
        const Complex z1 = (-p + s) / 2.0, z2 = (-p - s) / 2.0;
        y = {std::sqrt(z1), -std::sqrt(z1), std::sqrt(z2), -std::sqrt(z2)};
    } else {
        // Resolvent 8m^3 + 8p m^2 + (2p^2 - 8r) m - q^2 = 0; its largest root is nonzero since q != 0.
        const std::array<Complex, 3> m3 = cubic_roots(p, p * p / 4.0 - r, -q * q / 8.0);
        const Complex m = *std::max_element(m3.begin(), m3.end(),
                                            [](Complex x, Complex z) { return std::abs(x) < std::abs(z); });
        const Complex w = std::sqrt(2.0 * m);
        const Complex plus = std::sqrt(-(2.0 * p + 2.0 * m + 2.0 * q / w));
        const Complex minus = std::sqrt(-(2.0 * p + 2.0 * m - 2.0 * q / w));
        y = {(w + plus) / 2.0, (w - plus) / 2.0, (-w + minus) / 2.0, (-w - minus) / 2.0};
    }
    for (Complex& yi : y) yi += shift;
    return y;
}

template <int N>
std::array<Complex, static_cast<std::size_t>(N)> companion_roots(const std::array<double, static_cast<std::size_t>(N)>& c) {
    Eigen::Matrix<double, N, N> C = Eigen::Matrix<double, N, N>::Zero();
    for (int j = 0; j < N; ++j) C(0, j) = -c[static_cast<std::size_t>(j)];
    for (int i = 1; i < N; ++i) C(i, i - 1) = 1.0;
    const Eigen::EigenSolver<Eigen::Matrix<double, N, N>> es(C, false);
    std::array<Complex, static_cast<std::size_t>(N)> r{};
    for (int i = 0; i < N; ++i) r[static_cast<std::size_t>(i)] = es.eigenvalues()(i);
    return r;
}

// The roots of s^2 + p s + q: an exact conjugate pair, or two reals by the stable formula.
void quadratic_roots(double p, double q, Complex* out) {
    const double disc = p * p - 4.0 * q;
    if (disc < 0.0) {
        const double re = -0.5 * p, im = 0.5 * std::sqrt(-disc);
        out[0] = {re, im};
        out[1] = {re, -im};
        return;
    }
    const double t = -0.5 * (p + std::copysign(std::sqrt(disc), p));
    out[0] = t;
    out[1] = t != 0.0 ? q / t : 0.0;
}

// The quartic s^4 + b1 s^3 + b2 s^2 + b3 s + b4 as (s^2 + p1 s + q1)(s^2 + p2 s + q2), the first
// factor the larger roots, by the fixed point p1 = b1 - p2, q1 = b2 - q2 - p1 p2, q2 = b4/q1,
// p2 = (b3 - p1 q2)/q1: it converges like (omega_small/omega_large)^2 per step, fast for separated
// modes (short period and phugoid). False when it does not converge in 60 steps.
bool split_quartic(const std::array<double, 4>& b, std::array<Complex, 4>& roots) {
    double p1 = b[0], q1 = b[1], p2 = 0.0, q2 = 0.0;
    for (int i = 0; i < 60; ++i) {
        const double p1_new = b[0] - p2;
        const double q1_new = b[1] - q2 - p1_new * p2;
        if (q1_new == 0.0 || !std::isfinite(q1_new)) return false;
        const double q2_new = b[3] / q1_new;
        const double p2_new = (b[2] - p1_new * q2_new) / q1_new;
        const bool converged = std::abs(p1_new - p1) <= 1e-15 * std::abs(p1_new) + 1e-300 &&
                               std::abs(q1_new - q1) <= 1e-15 * std::abs(q1_new) &&
                               std::abs(q2_new - q2) <= 1e-15 * std::abs(q2_new) + 1e-300 &&
                               std::abs(p2_new - p2) <= 1e-15 * (std::abs(p2_new) + std::sqrt(std::abs(q2_new))) + 1e-300;
        p1 = p1_new;
        q1 = q1_new;
        p2 = p2_new;
        q2 = q2_new;
        if (converged) {
            quadratic_roots(p1, q1, &roots[0]);
            quadratic_roots(p2, q2, &roots[2]);
            return true;
        }
    }
    return false;
}

// A pair with |Im| <= 1e-12 max|s| (over all the roots) becomes a double real root.
template <std::size_t M>
void snap_pairs(std::array<Complex, M>& roots) {
    double largest = 0.0;
    for (const Complex& r : roots) largest = std::max(largest, modulus(r.real(), r.imag()));
    for (Complex& r : roots)
        if (std::abs(r.imag()) <= 1e-12 * largest) r = r.real();
}

// Ferrari's roots polished on the quartic, else the companion matrix's.
std::array<Complex, 4> quartic_roots_unsplit(const std::array<double, 4>& c) {
    std::array<Complex, 4> r = ferrari(c);
    for (Complex& ri : r) ri = polish(c, ri);
    if (finalize(c, r)) return r;
    r = companion_roots<4>(c);
    finalize(c, r);
    return r;
}

}  // namespace

std::array<Complex, 4> quartic_roots(const std::array<double, 4>& c) {
    std::array<Complex, 4> r{};
    if (!split_quartic(c, r)) return quartic_roots_unsplit(c);
    snap_pairs(r);
    return r;
}

std::array<Complex, 5> quintic_roots_companion(const Quintic& q) {
    std::array<Complex, 5> r{};
    if (q.c[4] == 0.0) {
        const std::array<Complex, 4> r4 = companion_roots<4>({q.c[0], q.c[1], q.c[2], q.c[3]});
        std::copy(r4.begin(), r4.end(), r.begin() + 1);
    } else {
        r = companion_roots<5>(q.c);
    }
    finalize(q.c, r);
    return r;
}

std::array<Complex, 5> quintic_roots(const Quintic& q) {
    const auto& c = q.c;
    double height = 0.0;
    if (c[4] != 0.0) {
        if (c[3] == 0.0) return quintic_roots_companion(q);
        height = polish(c, -c[4] / c[3]);
        double p, dp;
        evaluate(c, height, p, dp);
        double scale = 1.0;  // |s|^5 + sum of |c_i| |s|^(4-i): the size of the terms of p(s)
        for (double ci : c) scale = scale * std::abs(height) + std::abs(ci);
        if (!(std::abs(p) <= 1e-10 * scale)) return quintic_roots_companion(q);
    }
    // Deflate (s - height)(s^4 + b1 s^3 + b2 s^2 + b3 s + b4): forward, stable for the smallest root.
    std::array<double, 4> b{};
    b[0] = c[0] + height;
    for (std::size_t i = 1; i < 4; ++i) b[i] = c[i] + height * b[i - 1];
    std::array<Complex, 5> r{Complex(height)};
    std::array<Complex, 4> r4{};
    if (split_quartic(b, r4)) {
        std::copy(r4.begin(), r4.end(), r.begin() + 1);
        snap_pairs(r);
        return r;
    }
    r4 = quartic_roots_unsplit(b);
    for (std::size_t i = 0; i < 4; ++i) r[i + 1] = c[4] == 0.0 ? r4[i] : polish(c, r4[i]);
    if (c[4] == 0.0) return r;  // s = 0 exactly, the others are the quartic's
    if (!finalize(c, r)) return quintic_roots_companion(q);
    return r;
}

Mode make_mode(Complex r1, Complex r2, double tolerance) {
    if (tolerance < 0.0) tolerance = neutral_tolerance(std::array<Complex, 2>{r1, r2});
    Mode m;
    if (r1.imag() != 0.0 || r2.imag() != 0.0) {
        const double a = r1.real(), b = std::abs(r1.imag());
        m.kind = ModeKind::oscillatory;
        m.eigenvalues = {Complex(a, b), Complex(a, -b)};
        const RootDamping d = root_damping(m.eigenvalues[0], tolerance);
        m.natural_frequency_rad_s = modulus(a, b);
        m.characteristic_frequency_rad_s = *m.natural_frequency_rad_s;
        m.damping_ratio = -a / *m.natural_frequency_rad_s;
        m.period_s = 2.0 * pi / b;
        m.time_to_half_s = d.time_to_half_s;
        m.time_to_double_s = d.time_to_double_s;
        if (m.time_to_half_s) m.cycles_to_half = *m.time_to_half_s / *m.period_s;
        return m;
    }
    const double s1 = std::min(r1.real(), r2.real()), s2 = std::max(r1.real(), r2.real());
    m.kind = ModeKind::real;
    m.eigenvalues = {Complex(s1), Complex(s2)};
    m.characteristic_frequency_rad_s = std::sqrt(std::abs(s1 * s2));
    if (s1 * s2 > 0.0) {
        m.natural_frequency_rad_s = std::sqrt(s1 * s2);
        m.damping_ratio = -(s1 + s2) / (2.0 * *m.natural_frequency_rad_s);
    }
    for (std::size_t i = 0; i < 2; ++i) {
        const RootDamping d = root_damping(m.eigenvalues[i], tolerance);
        m.root_time_to_half_s[i] = d.time_to_half_s;
        m.root_time_to_double_s[i] = d.time_to_double_s;
    }
    // The mode's own times are those of s2, the larger root: it grows the fastest or decays the slowest.
    m.time_to_half_s = m.root_time_to_half_s[1];
    m.time_to_double_s = m.root_time_to_double_s[1];
    return m;
}

HeightMode make_height_mode(double s, double tolerance) {
    if (tolerance < 0.0) tolerance = 0.0;
    HeightMode h;
    h.eigenvalue = s;
    const RootDamping d = root_damping(Complex(s), tolerance);
    h.neutral = !d.time_to_half_s && !d.time_to_double_s;
    h.time_to_half_s = d.time_to_half_s;
    h.time_to_double_s = d.time_to_double_s;
    return h;
}

FullModes classify_modes(std::span<const Complex> roots) {
    const double tolerance = neutral_tolerance(roots);
    std::array<double, 5> reals{};
    std::array<Complex, 2> upper{};
    std::size_t n_reals = 0, n_upper = 0;
    for (const Complex& r : roots) {
        if (r.imag() == 0.0) {
            if (n_reals < reals.size()) reals[n_reals++] = r.real();
        } else if (r.imag() > 0.0 && n_upper < upper.size()) {
            upper[n_upper++] = r;
        }
    }
    for (std::size_t i = 1; i < n_reals; ++i)  // insertion sort by modulus (at most five)
        for (std::size_t j = i; j > 0 && std::abs(reals[j]) < std::abs(reals[j - 1]); --j) std::swap(reals[j], reals[j - 1]);
    FullModes modes;
    std::size_t first = 0;
    if (roots.size() % 2 == 1 && n_reals > 0) {
        modes.height = make_height_mode(reals[0], tolerance);
        first = 1;
    }
    std::array<Mode, 2> units{};
    std::size_t n_units = 0;
    for (std::size_t i = 0; i < n_upper && n_units < 2; ++i) units[n_units++] = make_mode(upper[i], std::conj(upper[i]), tolerance);
    for (std::size_t i = first; i + 1 < n_reals && n_units < 2; i += 2) units[n_units++] = make_mode(reals[i], reals[i + 1], tolerance);
    if (n_units == 2 && units[1].characteristic_frequency_rad_s > units[0].characteristic_frequency_rad_s)
        std::swap(units[0], units[1]);
    modes.short_period = units[0];
    modes.phugoid = units[1];
    const double w_sp = modes.short_period.characteristic_frequency_rad_s;
    const double w_ph = modes.phugoid.characteristic_frequency_rad_s;
    modes.mode_separation = w_ph > 0.0 ? w_sp / w_ph : 0.0;
    const double s_h = modes.height ? std::abs(modes.height->eigenvalue) : 0.0;
    modes.conventional = n_units == 2 && (!modes.height || s_h < w_ph) && w_ph < w_sp / 3.0;
    return modes;
}

}  // namespace phugoid
