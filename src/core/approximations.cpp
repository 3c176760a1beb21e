#include "core/approximations.hpp"

#include <cmath>
#include <numbers>

namespace phugoid {
namespace {

// Writes an estimate in place (e starts empty): a sweep calls approximate() once per point, and
// passing std::optional values around cost more than the arithmetic.
void set(Estimate& e, bool has_approx, double approx, bool has_exact, double exact) {
    if (has_approx) e.approx = approx;
    if (has_exact) e.exact = exact;
}

void set(Estimate& e, bool has_approx, double approx, const std::optional<double>& exact) {
    set(e, has_approx, approx, exact.has_value(), exact.value_or(0.0));
}

}  // namespace

void approximate(const LinearModel& model, const Characteristic& c, const Roots& roots, const ModeCharacteristics& modes,
                 const std::optional<PhysicalParameters>& phys, Approximations& ap) {
    const bool oscillatory = roots.kind == RootsKind::oscillatory;
    constexpr double pi = std::numbers::pi;

    ap = {};
    if (c.A2 != 0.0) {
        const double ratio = c.A3 / c.A2;
        const double a = 0.5 * (ratio - c.A1);
        const double b_squared = c.A2 + 2.0 * a * ratio - a * a;
        set(ap.s1, true, 0.0 - ratio, true, roots.s1);  // +0, not -0, when A3 = 0
        set(ap.a, true, a, oscillatory, roots.a);
        set(ap.b, b_squared > 0.0, b_squared > 0.0 ? std::sqrt(b_squared) : 0.0, oscillatory, roots.b);
    }
    set(ap.b_sqrtA2, c.A2 > 0.0, c.A2 > 0.0 ? std::sqrt(c.A2) : 0.0, oscillatory, roots.b);
    set(ap.period_lanchester_s, true, pi * std::sqrt(2.0) * model.speed_mps / model.gravity_mps2, modes.period_s);
    if (phys) {
        const double g = phys->gravity_mps2, V = phys->speed_mps, rho_H = phys->rho_H_per_m;
        const double stiffness = 2.0 * g / (V * V) - rho_H;  // 2g/V^2 - rho_H [1/m]
        const double engine = 2.0 * phys->n_rho - phys->n_V;
        const double gVE = g / (V * phys->E_prime);
        set(ap.s1_physical, true, gVE * rho_H * engine / stiffness, true, roots.s1);
        set(ap.a_physical, true, 0.5 * gVE * (-engine * rho_H / stiffness + phys->n_V - 2.0), oscillatory, roots.a);
        const double omega_squared = g * stiffness;
        set(ap.period_s, omega_squared > 0.0, omega_squared > 0.0 ? 2.0 * pi / std::sqrt(omega_squared) : 0.0,
            modes.period_s);
        set(ap.damping_ratio, true, 1.0 / (std::sqrt(2.0) * phys->E_prime), modes.damping_ratio);
    }
}

}  // namespace phugoid
