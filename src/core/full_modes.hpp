// Roots of the full model's characteristic quintic (and of the Etkin form's quartic) and their
// classification into short period, phugoid and height modes (docs/model.md
// §4.5): real roots have |Im s| <= 1e-12 max|s|; the height root is the real root of
// smallest modulus; the other real roots pair up in order of modulus; of the two units left the one
// of larger characteristic frequency (|s| of a pair, sqrt|s_a s_b| of two reals) is the short period.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <span>

#include "core/full_model.hpp"

namespace phugoid {

using Complex = std::complex<double>;

// Roots of s^4 + c[0] s^3 + c[1] s^2 + c[2] s + c[3]: the quartic split into two real quadratic
// factors by a fixed-point iteration (fast for separated modes); when that does not converge,
// Ferrari's resolvent in complex arithmetic polished by Newton's method, and last the companion
// matrix. Real roots have Im exactly 0 and complex roots come in exact conjugate pairs.
std::array<Complex, 4> quartic_roots(const std::array<double, 4>& c);

// Roots of the quintic: the height root by Newton's method from -c5/c4 (exactly 0 when c5 = 0),
// deflation to a quartic solved by quartic_roots (polished on the quintic when not split); the
// companion matrix when no real root is found near -c5/c4. Chosen for the 2 us budget of a point:
// 7x faster than EigenSolver on the companion matrix (bench_full_model, tests/benchmarks/README.md);
// real roots exactly real, pairs exactly conjugate.
std::array<Complex, 5> quintic_roots(const Quintic& q);
// The same by Eigen's EigenSolver on the companion matrix (the reference method, and the fallback).
std::array<Complex, 5> quintic_roots_companion(const Quintic& q);

enum class ModeKind {
    oscillatory,  // a pair a +- ib, b > 0
    real,         // two real roots s1 <= s2
};

// One second-order mode. Absent where a quantity does not exist (never a division by zero).
struct Mode {
    ModeKind kind = ModeKind::oscillatory;
    std::array<Complex, 2> eigenvalues{};  // (a + ib, a - ib), or (s1, s2) with s1 <= s2
    double characteristic_frequency_rad_s = 0.0;      // |s|, or sqrt|s1 s2|
    std::optional<double> natural_frequency_rad_s;    // oscillatory; real: sqrt(s1 s2) when s1 s2 > 0
    std::optional<double> damping_ratio;              // -a/omega_n; real: -(s1 + s2)/(2 omega_n)
    std::optional<double> period_s;                   // 2 pi/b, oscillatory only
    std::optional<double> time_to_half_s;             // ln 2/(-a) when a < 0; real: of s2 (the slower to decay)
    std::optional<double> time_to_double_s;           // ln 2/a when a > 0; real: of s2 (the faster to grow)
    std::optional<double> cycles_to_half;             // time_to_half/period, oscillatory only
    std::array<std::optional<double>, 2> root_time_to_half_s;    // real: each root's; oscillatory: empty
    std::array<std::optional<double>, 2> root_time_to_double_s;
};
// The mode of a pair of roots (conjugates, or two reals). A real part within `tolerance` of zero
// is neutral (no time to half or double): the one stability rule, neutral_tolerance() of the
// model's roots (linear_system.hpp); negative: that of the two roots alone.
Mode make_mode(Complex r1, Complex r2, double tolerance = -1.0);

// The aperiodic height mode.
struct HeightMode {
    double eigenvalue = 0.0;
    std::optional<double> time_to_half_s, time_to_double_s;
    bool neutral = false;  // s within the tolerance of 0 (constant density, C_malpha = 0, ...)
};
// The tolerance as make_mode's; negative: only s = 0 exactly is neutral.
HeightMode make_height_mode(double s, double tolerance = -1.0);

struct FullModes {
    Mode short_period;
    Mode phugoid;
    std::optional<HeightMode> height;  // absent for the Etkin form's quartic
    double mode_separation = 0.0;      // omega_sp/omega_ph (characteristic frequencies)
    // |s_h| < omega_ph < omega_sp/3 (quartic: omega_ph < omega_sp/3); false: the names are by
    // convention only, the modes are not well separated.
    bool conventional = false;
};

// Classifies 5 roots (a height root and two units) or 4 roots (two units).
FullModes classify_modes(std::span<const Complex> roots);

}  // namespace phugoid
