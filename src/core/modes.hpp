// Roots of the characteristic cubic and what they mean: the aperiodic root s1 and the phugoid
// pair a +- ib (notes §10.2), their characteristics and the mode shapes.
#pragma once

#include <array>
#include <complex>
#include <optional>

#include <Eigen/Core>

#include "core/linear_model.hpp"

namespace phugoid {

enum class RootsKind {
    oscillatory,  // one real root s1 and a complex pair a +- ib, b > 0
    real,         // three real roots (the pair has split, very low E')
};

struct Roots {
    RootsKind kind = RootsKind::oscillatory;
    double s1 = 0.0;
    double a = 0.0, b = 0.0;    // oscillatory: the pair a +- ib (b > 0); real: both 0
    double s2 = 0.0, s3 = 0.0;  // real: the other two roots, s2 >= s3; oscillatory: both 0
    // s1 first, then the pair (a + ib, a - ib) or s2, s3.
    std::array<std::complex<double>, 3> eigenvalues() const;
};

// The CG model as a history or a step takes it: the linear model, its roots, and the trim it was
// linearized at (null for a case given as a linear model). The analysis's parts, by reference.
struct CgLinear {
    const LinearModel& model;
    const Roots& roots;
    const TrimResult* trim = nullptr;
};

// Roots of s^3 + A1 s^2 + A2 s + A3, identified by their nature and never by a solver's order.
// The real root by Newton's method from -A3/A2 (Cardano's solution as the start where that does
// not settle), then the pair from the deflated quadratic, deflated forward or backward as is
// stable (by the smaller root first); A3 = 0 gives s1 = 0 exactly. With three real roots, s1 is the one nearest -A3/A2 (the aperiodic estimate,
// notes §10.4 A), and s2 >= s3 are the other two.
Roots solve_characteristic(const Characteristic& c);

// sqrt(x^2 + y^2): the plain formula (within an ulp) where the squares can neither overflow nor
// underflow, std::hypot's scaling elsewhere; std::hypot itself (and std::abs of a complex, which
// calls it) costs several times more, which a sweep pays at every point.
double modulus(double x, double y);

enum class Stability { stable, neutral, unstable };

// A real part within this of zero is rounding noise, neither decay nor growth: 64 ulp of the
// largest |root| (the spectral radius, independent of the state's units).
double neutral_tolerance(const Roots& roots);

// Mode characteristics, defined for every kind of root: absent (null in the output) where a
// quantity does not exist, never a division by zero.
struct ModeCharacteristics {
    Stability stability = Stability::stable;  // neutral when a real part is within neutral_tolerance of 0
    std::optional<double> period_s;                 // 2 pi / b
    std::optional<double> natural_frequency_rad_s;  // sqrt(a^2 + b^2)
    std::optional<double> damping_ratio;            // -a / omega_n
    std::optional<double> time_to_half_s;           // ln 2 / -a, when a < 0
    std::optional<double> time_to_double_s;         // ln 2 / a, when a > 0
    std::optional<double> cycles_to_half;           // time_to_half / period
    std::optional<double> time_to_half_aperiodic_s; // ln 2 / -s1, when s1 < 0
    std::optional<double> time_to_double_aperiodic_s;
};
ModeCharacteristics characterize(const Roots& roots);

// Ratios of one mode's eigenvector components: they do not depend on the initial condition.
// V is dV/V_e, H in metres, gamma in radians. Absent when the denominator component is zero.
struct AperiodicShape {
    std::optional<double> H_over_V, H_over_gamma, V_over_gamma;
};
// Phugoid: amplitude ratios (= K_H/K_V ...) and phase leads in degrees, in (-180, 180], of the
// sine-form phases psi (x = K e^{at} sin(bt + psi)): phase_H_minus_V_deg = psi_H - psi_V.
struct PhugoidShape {
    std::optional<double> H_over_V, H_over_gamma, V_over_gamma;
    std::optional<double> phase_H_minus_V_deg, phase_H_minus_gamma_deg, phase_gamma_minus_V_deg;
};
struct ModeShapes {
    AperiodicShape aperiodic;
    std::optional<PhugoidShape> phugoid;  // absent without a complex pair
};
ModeShapes mode_shapes(const Eigen::Matrix3d& A, const Roots& roots);

// A null vector of (A - lambda I): an eigenvector of A for the eigenvalue lambda.
Eigen::Vector3cd eigenvector(const Eigen::Matrix3d& A, std::complex<double> lambda);

}  // namespace phugoid
