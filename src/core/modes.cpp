#include "core/modes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace phugoid {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double rad_to_deg = 180.0 / pi;

template <typename T>
T cubic(const Characteristic& c, T s) {
    return ((s + c.A1) * s + c.A2) * s + c.A3;
}
template <typename T>
T cubic_derivative(const Characteristic& c, T s) {
    return (3.0 * s + 2.0 * c.A1) * s + c.A2;
}

// Newton's method on the cubic from a close start (Cardano's or deflation's root), keeping the
// iterate with the smallest residual: a few steps bring the root to full precision.
template <typename T>
T polish(const Characteristic& c, T s) {
    T best = s;
    double best_residual = std::abs(cubic(c, s));
    for (int i = 0; i < 8 && best_residual > 0.0; ++i) {
        const T d = cubic_derivative(c, s);
        if (d == T(0.0)) break;
        s -= cubic(c, s) / d;
        const double residual = std::abs(cubic(c, s));
        if (!(residual < best_residual)) break;
        best = s;
        best_residual = residual;
    }
    return best;
}

// One real root of the cubic by Cardano's formula (any one, when there are three).
double cardano_real_root(const Characteristic& c) {
    if (c.A3 == 0.0) return 0.0;
    const double shift = c.A1 / 3.0;
    const double p = c.A2 - c.A1 * c.A1 / 3.0;
    const double q = 2.0 * c.A1 * c.A1 * c.A1 / 27.0 - c.A1 * c.A2 / 3.0 + c.A3;
    const double discriminant = 0.25 * q * q + p * p * p / 27.0;
    double y = 0.0;
    if (discriminant > 0.0) {
        // u^3 = -q/2 - sign(q) sqrt(disc) adds magnitudes, avoiding cancellation.
        const double u = std::cbrt(-0.5 * q - std::copysign(std::sqrt(discriminant), q));
        y = (u != 0.0) ? u - p / (3.0 * u) : 0.0;
    } else if (p < 0.0) {
        const double m = 2.0 * std::sqrt(-p / 3.0);
        const double arg = std::clamp(3.0 * q / (p * m), -1.0, 1.0);
        y = m * std::cos(std::acos(arg) / 3.0);
    }
    return y - shift;
}

}  // namespace

std::array<std::complex<double>, 3> Roots::eigenvalues() const {
    if (kind == RootsKind::oscillatory) return {{{s1, 0.0}, {a, b}, {a, -b}}};
    return {{{s1, 0.0}, {s2, 0.0}, {s3, 0.0}}};
}

Roots solve_characteristic(const Characteristic& c) {
    const double r = polish(c, cardano_real_root(c));
    // Deflate: s^3 + A1 s^2 + A2 s + A3 = (s - r)(s^2 + P s + Q).
    const double P = c.A1 + r;
    const double Q = c.A2 + r * P;
    const double disc = P * P - 4.0 * Q;

    Roots roots;
    if (disc < 0.0) {
        const std::complex<double> z = polish(c, std::complex<double>(-0.5 * P, 0.5 * std::sqrt(-disc)));
        roots.kind = RootsKind::oscillatory;
        roots.s1 = r;
        roots.a = z.real();
        roots.b = std::abs(z.imag());
        return roots;
    }
    // Three real roots; the stable form of the quadratic's roots.
    const double t = -0.5 * (P + std::copysign(std::sqrt(disc), P));
    std::array<double, 3> s{r, polish(c, t), polish(c, t != 0.0 ? Q / t : 0.0)};
    const double aperiodic_estimate = c.A2 != 0.0 ? -c.A3 / c.A2 : 0.0;
    const auto nearest = std::min_element(s.begin(), s.end(), [&](double x, double y) {
        return std::abs(x - aperiodic_estimate) < std::abs(y - aperiodic_estimate);
    });
    std::iter_swap(s.begin(), nearest);
    roots.kind = RootsKind::real;
    roots.s1 = s[0];
    roots.s2 = std::max(s[1], s[2]);
    roots.s3 = std::min(s[1], s[2]);
    return roots;
}

ModeCharacteristics characterize(const Roots& roots) {
    ModeCharacteristics m;
    const double ln2 = std::numbers::ln2;
    double max_real = roots.s1;
    if (roots.kind == RootsKind::oscillatory) {
        max_real = std::max(max_real, roots.a);
        m.period_s = 2.0 * pi / roots.b;
        m.natural_frequency_rad_s = std::hypot(roots.a, roots.b);
        m.damping_ratio = -roots.a / *m.natural_frequency_rad_s;
        if (roots.a < 0.0) {
            m.time_to_half_s = ln2 / -roots.a;
            m.cycles_to_half = *m.time_to_half_s / *m.period_s;
        } else if (roots.a > 0.0) {
            m.time_to_double_s = ln2 / roots.a;
        }
    } else {
        max_real = std::max({max_real, roots.s2, roots.s3});
    }
    if (roots.s1 < 0.0) m.time_to_half_aperiodic_s = ln2 / -roots.s1;
    else if (roots.s1 > 0.0) m.time_to_double_aperiodic_s = ln2 / roots.s1;
    m.stability = max_real < 0.0 ? Stability::stable : max_real == 0.0 ? Stability::neutral : Stability::unstable;
    return m;
}

Eigen::Vector3cd eigenvector(const Eigen::Matrix3d& A, std::complex<double> lambda) {
    const Eigen::Matrix3cd M = A.cast<std::complex<double>>() - lambda * Eigen::Matrix3cd::Identity();
    // The null vector is orthogonal (bilinearly, without conjugation) to every row of M: the cross
    // product of two rows. Written out because Eigen's cross() conjugates complex results. The
    // largest of the three products is the best conditioned.
    auto cross = [](const Eigen::Vector3cd& u, const Eigen::Vector3cd& v) {
        return Eigen::Vector3cd(u(1) * v(2) - u(2) * v(1), u(2) * v(0) - u(0) * v(2), u(0) * v(1) - u(1) * v(0));
    };
    Eigen::Vector3cd best = Eigen::Vector3cd::Zero();
    const int pairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (const auto& pr : pairs) {
        const Eigen::Vector3cd v = cross(M.row(pr[0]).transpose(), M.row(pr[1]).transpose());
        if (v.norm() > best.norm()) best = v;
    }
    return best;
}

namespace {

std::optional<double> real_ratio(double num, double den) {
    if (den == 0.0) return std::nullopt;
    const double r = num / den;
    if (!std::isfinite(r)) return std::nullopt;
    return r;
}

std::optional<double> modulus_ratio(std::complex<double> num, std::complex<double> den) {
    return real_ratio(std::abs(num), std::abs(den));
}

std::optional<double> phase_difference_deg(std::complex<double> num, std::complex<double> den) {
    if (std::abs(num) == 0.0 || std::abs(den) == 0.0) return std::nullopt;
    return std::arg(num / den) * rad_to_deg;
}

}  // namespace

ModeShapes mode_shapes(const Eigen::Matrix3d& A, const Roots& roots) {
    enum { V = 0, H = 1, G = 2 };
    ModeShapes shapes;
    const Eigen::Vector3d v = eigenvector(A, roots.s1).real();
    shapes.aperiodic = {real_ratio(v(H), v(V)), real_ratio(v(H), v(G)), real_ratio(v(V), v(G))};
    if (roots.kind == RootsKind::oscillatory) {
        const Eigen::Vector3cd w = eigenvector(A, {roots.a, roots.b});
        shapes.phugoid = PhugoidShape{modulus_ratio(w(H), w(V)),         modulus_ratio(w(H), w(G)),
                                      modulus_ratio(w(V), w(G)),         phase_difference_deg(w(H), w(V)),
                                      phase_difference_deg(w(H), w(G)), phase_difference_deg(w(G), w(V))};
    }
    return shapes;
}

}  // namespace phugoid
