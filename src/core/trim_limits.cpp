#include "core/trim_limits.hpp"
#include "core/polar.hpp"

#include <cmath>

namespace phugoid {
namespace {

double CL(const Aircraft& ac, double alpha) { return lift_coefficient(ac, alpha); }
double CD(const Aircraft& ac, double alpha) { return drag_coefficient(ac, CL(ac, alpha)); }

// E' cos(theta) = (C_L/C_D) cos(theta) + sin(theta) = m g/F: largest at least thrust.
double thrust_figure(const Aircraft& ac, double alpha) {
    const double theta = alpha + ac.thrust_angle_rad;
    return CL(ac, alpha) / CD(ac, alpha) * std::cos(theta) + std::sin(theta);
}

}  // namespace

std::optional<double> level_flight_speed(const Aircraft& ac, const AtmosphereState& atm, double alpha, double g) {
    const double force = CL(ac, alpha) + CD(ac, alpha) * std::tan(alpha + ac.thrust_angle_rad);
    if (!(force > 0.0) || !(atm.density_kg_m3 > 0.0)) return std::nullopt;
    const double V = std::sqrt(2.0 * ac.mass_kg * g / (atm.density_kg_m3 * ac.wing_area_m2 * force));
    return std::isfinite(V) ? std::optional<double>(V) : std::nullopt;
}

TrimLimits trim_limits(const Aircraft& ac, const AtmosphereState& atm, double g) {
    TrimLimits out;
    out.alpha_max_rad = ac.alpha_max_rad;
    if (ac.alpha_max_rad) out.min_speed_mps = level_flight_speed(ac, atm, *ac.alpha_max_rad, g);
    // Least thrust: the positive-lift alpha range, scanned then refined by golden section.
    if (!(ac.CL_alpha_per_rad > 0.0) || !(ac.CD0 > 0.0)) return out;
    const double lo = -ac.CL0 / ac.CL_alpha_per_rad;
    const double hi = ac.alpha_max_rad ? *ac.alpha_max_rad : suspicious_trim_alpha_rad;
    if (!(hi > lo)) return out;
    constexpr int n = 400;
    int best = 1;
    for (int i = 1; i <= n; ++i)
        if (thrust_figure(ac, lo + (hi - lo) * i / n) > thrust_figure(ac, lo + (hi - lo) * best / n)) best = i;
    double a = lo + (hi - lo) * (best - 1) / n, b = lo + (hi - lo) * std::min(best + 1, n) / n;
    const double r = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int k = 0; k < 200 && b - a > 1e-13; ++k) {
        const double c = b - r * (b - a), d = a + r * (b - a);
        if (thrust_figure(ac, c) >= thrust_figure(ac, d)) b = d; else a = c;
    }
    const double alpha = 0.5 * (a + b);
    out.best_E_prime_alpha_rad = alpha;
    out.best_E_prime_speed_mps = level_flight_speed(ac, atm, alpha, g);
    return out;
}

}  // namespace phugoid
