// The classic closed-form approximations of notes §10.4, each beside the exact value.
#pragma once

#include <optional>

#include "core/linear_model.hpp"
#include "core/relative_error.hpp"
#include "core/modes.hpp"

namespace phugoid {

// An approximation and its signed relative error (approx - exact)/exact; absent where the
// approximation or the exact value does not exist, or the exact value is zero.
struct Estimate {
    std::optional<double> approx;
    std::optional<double> exact;
    // Computed when asked: a sweep that prints no error column does not pay its division.
    std::optional<double> rel_error() const { return relative_error(approx, exact); }
};

// What the physical-parameter forms need: a model that came from a trim.
struct PhysicalParameters {
    double speed_mps = 0.0;
    double gravity_mps2 = 0.0;
    double rho_H_per_m = 0.0;
    double E_prime = 0.0;
    double n_V = 0.0, n_rho = 0.0;
};

struct Approximations {
    Estimate s1;                   // -A3/A2
    Estimate a;                    // (A3/A2 - A1)/2
    Estimate b;                    // sqrt(A2 + 2 a A3/A2 - a^2)
    Estimate b_sqrtA2;             // sqrt(A2)
    Estimate s1_physical;          // g rho_H (2n_rho - n_V) / (V E' (2g/V^2 - rho_H))
    Estimate a_physical;           // (g/(2 V E')) (-(2n_rho - n_V) rho_H/(2g/V^2 - rho_H) + n_V - 2)
    Estimate period_s;             // 2 pi / sqrt(g (2g/V^2 - rho_H))
    Estimate period_lanchester_s;  // pi sqrt(2) V / g (~0.45 V)
    Estimate damping_ratio;        // 1 / (sqrt(2) E')
};

// Fills `out` in place (a sweep does this once per point, where building and copying the 400-byte
// result cost more than the arithmetic).
void approximate(const LinearModel& model, const Characteristic& c, const Roots& roots, const ModeCharacteristics& modes,
                 const std::optional<PhysicalParameters>& physical, Approximations& out);

}  // namespace phugoid
