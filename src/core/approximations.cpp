#include "core/approximations.hpp"

#include <cmath>
#include <numbers>

namespace phugoid {
namespace {

Estimate estimate(std::optional<double> approx, std::optional<double> exact) {
    Estimate e{approx, exact, std::nullopt};
    if (approx && exact && *exact != 0.0) e.rel_error = (*approx - *exact) / *exact;
    return e;
}

std::optional<double> sqrt_if_positive(double x) {
    if (x > 0.0) return std::sqrt(x);
    return std::nullopt;
}

}  // namespace

Approximations approximate(const LinearModel& model, const Characteristic& c, const Roots& roots,
                           const ModeCharacteristics& modes, const std::optional<PhysicalParameters>& phys) {
    const bool oscillatory = roots.kind == RootsKind::oscillatory;
    const std::optional<double> exact_a = oscillatory ? std::optional(roots.a) : std::nullopt;
    const std::optional<double> exact_b = oscillatory ? std::optional(roots.b) : std::nullopt;
    constexpr double pi = std::numbers::pi;

    Approximations ap;
    if (c.A2 != 0.0) {
        const double ratio = c.A3 / c.A2;
        const double a = 0.5 * (ratio - c.A1);
        ap.s1 = estimate(-ratio, roots.s1);
        ap.a = estimate(a, exact_a);
        ap.b = estimate(sqrt_if_positive(c.A2 + 2.0 * a * ratio - a * a), exact_b);
    }
    ap.b_sqrtA2 = estimate(sqrt_if_positive(c.A2), exact_b);
    ap.period_lanchester_s = estimate(pi * std::sqrt(2.0) * model.speed_mps / model.gravity_mps2, modes.period_s);
    if (phys) {
        const double g = phys->gravity_mps2, V = phys->speed_mps, rho_H = phys->rho_H_per_m;
        const double stiffness = 2.0 * g / (V * V) - rho_H;  // 2g/V^2 - rho_H [1/m]
        const double engine = 2.0 * phys->n_rho - phys->n_V;
        const double gVE = g / (V * phys->E_prime);
        ap.s1_physical = estimate(gVE * rho_H * engine / stiffness, roots.s1);
        ap.a_physical = estimate(0.5 * gVE * (-engine * rho_H / stiffness + phys->n_V - 2.0), exact_a);
        const std::optional<double> omega = sqrt_if_positive(g * stiffness);
        ap.period_s = estimate(omega ? std::optional(2.0 * pi / *omega) : std::nullopt, modes.period_s);
        ap.damping_ratio = estimate(1.0 / (std::sqrt(2.0) * phys->E_prime), modes.damping_ratio);
    }
    return ap;
}

}  // namespace phugoid
