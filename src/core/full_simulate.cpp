#include "core/full_simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include <boost/numeric/odeint.hpp>

#include "core/layer_crossing.hpp"

namespace phugoid {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 5>;

struct Scaling {
    Vector5d factor;  // scaled = factor .* X
    State to_scaled(const Vector5d& x) const {
        return {x(0) * factor(0), x(1) * factor(1), x(2) * factor(2), x(3) * factor(3), x(4) * factor(4)};
    }
    Vector5d from_scaled(const State& z) const {
        Vector5d x;
        for (int i = 0; i < 5; ++i) x(i) = z[static_cast<std::size_t>(i)] / factor(i);
        return x;
    }
};

Scaling scaling(double V, double g, double chord_m) {
    Scaling s;
    s.factor << 1.0, g / (V * V), 1.0, 1.0, chord_m / (2.0 * V);
    return s;
}

FullSimulation integrate(const std::function<Vector5d(const Vector5d&)>& rates, const Scaling& sc, const Vector5d& x0,
                         const std::vector<double>& times, double tolerance, std::vector<double> boundaries) {
    FullSimulation sim;
    if (times.empty()) return sim;
    State z = sc.to_scaled(x0);
    double size = 0.0;
    for (double zi : z) size = std::max(size, std::abs(zi));
    if (!(size > 0.0)) size = 1e-6;
    auto rhs = [&](const State& s, State& dsdt, double) {
        const Vector5d r = rates(sc.from_scaled(s));
        dsdt = sc.to_scaled(r);
    };
    // Layer boundaries in the scaled height; a step ending within 100 absolute tolerances of one ends on it.
    for (double& b : boundaries) b *= sc.factor(1);
    const auto scaled_height = [](const State& s) { return s[1]; };
    auto stepper = odeint::make_dense_output(tolerance * size, tolerance, odeint::runge_kutta_dopri5<State>());
    stepper.initialize(z, times.front(), 1e-3);
    sim.states.push_back(x0);
    std::size_t k = 1, steps = 0;
    while (k < times.size()) {
        while (k < times.size() && times[k] <= stepper.current_time()) {
            stepper.calc_state(times[k], z);
            sim.states.push_back(sc.from_scaled(z));
            ++k;
        }
        if (k == times.size()) break;
        if (++steps > 10'000'000) {
            sim.ok = false;
            break;
        }
        step_without_crossing(stepper, rhs, boundaries, 100.0 * tolerance * size, scaled_height);
        const State& s = stepper.current_state();
        if (!std::all_of(s.begin(), s.end(), [](double v) { return std::isfinite(v); })) {
            sim.ok = false;
            break;
        }
    }
    return sim;
}

}  // namespace

FullSimulation full_simulate(const Aircraft& ac, const PitchData& p, const Condition& cond, const TrimResult& tr,
                             const Vector5d& x0, const Eigen::Vector2d& u, const std::vector<double>& times,
                             double tolerance) {
    const auto rates = [&](const Vector5d& x) { return full_nonlinear_rates(ac, p, cond, tr, x, u); };
    return integrate(rates, scaling(tr.speed_mps, cond.gravity_mps2, p.chord_m), x0, times, tolerance,
                     layer_boundary_heights(cond));
}

FullSimulation full_simulate_linear(const FullModel& f, const Vector5d& x0, const Eigen::Vector2d& u,
                                    const std::vector<double>& times, double tolerance) {
    const Matrix5d A = f.A();
    const Vector5d Bu = f.B() * u;
    const auto rates = [&](const Vector5d& x) -> Vector5d { return A * x + Bu; };
    const double chord = 2.0 * f.speed_mps * f.tau;
    return integrate(rates, scaling(f.speed_mps, f.gravity_mps2, chord), x0, times, tolerance, {});
}

}  // namespace phugoid
