#include "core/full_simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "core/layer_crossing.hpp"

namespace phugoid {
namespace {

// x = unit .* z: (dV/V_e, dH g/V^2, gamma, dalpha, q c/(2V)) of one size.
Vector5d unit(double V, double g, double chord_m) {
    Vector5d u;
    u << 1.0, V * V / g, 1.0, 1.0, 2.0 * V / chord_m;
    return u;
}

}  // namespace

FullSimulation full_simulate(const Aircraft& ac, const PitchData& p, const Condition& cond, const TrimResult& tr,
                             const Vector5d& x0, const Eigen::Vector2d& u, const std::vector<double>& times,
                             double tolerance) {
    const auto rates = [&](const Vector5d& x) -> Vector5d { return full_nonlinear_rates(ac, p, cond, tr, x, u); };
    IntegratorOptions options;
    options.tolerance = tolerance;
    return integrate<5>(rates, unit(tr.speed_mps, cond.gravity_mps2, p.chord_m), x0, times, options,
                        model_domain(cond, fs_alpha, tr.alpha_rad), layer_boundary_heights(cond), 1e-3);
}

FullSimulation full_simulate_linear(const FullModel& f, const Vector5d& x0, const Eigen::Vector2d& u,
                                    const std::vector<double>& times, double tolerance) {
    const Matrix5d A = f.A();
    const Vector5d Bu = f.B() * u;
    const auto rates = [&](const Vector5d& x) -> Vector5d { return A * x + Bu; };
    IntegratorOptions options;
    options.tolerance = tolerance;
    ModelDomain unbounded;
    unbounded.speed = false;  // the linear equations hold everywhere
    const double chord = 2.0 * f.speed_mps * f.tau;
    return integrate<5>(rates, unit(f.speed_mps, f.gravity_mps2, chord), x0, times, options, unbounded, {}, 1e-3);
}

}  // namespace phugoid
