// The one integrator of every model's nonlinear equations (the CG model's 3 states, the full
// model's 5): Boost.Odeint's controlled Dormand-Prince 5(4) (runge_kutta_dopri5) with dense
// output, so that the output grid does not constrain the steps, on a scaled state whose components
// are of one size (x = unit .* z: dV/V_e, g dH/V_e^2, angles, q c/(2V)), with an absolute tolerance
// relative to the size of the motion: tolerances mean the same for a 2 m/s or a 2 mm/s perturbation.
// ISA layer boundaries are events (layer_crossing.hpp). The history stops, with a status and fewer
// states, where the equations stop meaning anything: the altitude leaves the ISA's range, the speed
// falls below 5 % of V_e, alpha passes +-90 deg, a state is no longer finite, or too many steps.
//
// Accuracy (tests/test_simulate.cpp): with the default tolerance 1e-10 the error at every output
// time, against a run at 1e-13, is below 1e-8 of the motion's size in each scaled component.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <numbers>
#include <vector>

#include <Eigen/Core>
#include <boost/numeric/odeint.hpp>

#include "core/case.hpp"
#include "core/layer_crossing.hpp"

namespace phugoid {

struct IntegratorOptions {
    // Relative tolerance of each step; the absolute tolerance is tolerance * motion_scale.
    double tolerance = 1e-10;
    // The size of the motion in the scaled state; 0: the initial state's, or when that is 0 too, 1e-6.
    double motion_scale = 0.0;
    std::size_t max_steps = 1'000'000;
};

// The accuracy the default options deliver, relative to the motion's size (tested).
inline constexpr double integrator_accuracy = 1e-8;

enum class SimulationStatus {
    ok,
    left_atmosphere,  // the pressure altitude left the ISA's range (-5 km .. 84 852 m)
    speed_collapsed,  // V fell below 5 % of V_e: the model is meaningless there
    alpha_beyond_90,  // |alpha| passed 90 deg: the polar is meaningless there
    not_finite,       // a NaN or infinity appeared in the state
    too_many_steps,
};

template <int N>
struct SimulationOf {
    using State = Eigen::Matrix<double, N, 1>;
    SimulationStatus status = SimulationStatus::ok;
    double stopped_at_s = 0.0;  // where it stopped, when status != ok (io words why)
    std::vector<State> states;  // at times[k], k < states.size()
    std::size_t steps = 0;        // accepted Dormand-Prince steps
    std::size_t evaluations = 0;  // right-hand side evaluations (including rejected steps)
    double relative_tolerance = 0.0;
    double absolute_tolerance = 0.0;  // in the scaled state

    bool ok() const { return status == SimulationStatus::ok; }
};

// Where a model's equations hold. States are laid out as every model's: 0 is dV/V_e, 1 is dH [m].
struct ModelDomain {
    bool speed = true;          // check that V stays above 5 % of V_e
    int alpha_index = -1;       // the state dalpha, if the model has one: alpha = alpha_e + x(alpha_index)
    double alpha_e_rad = 0.0;
    double dz_min_m = -1e300;   // the real heights above the trim of the ISA's range
    double dz_max_m = 1e300;
};
// The domain of the equations at `condition`: the ISA's range of heights (none for a constant density).
ModelDomain model_domain(const Condition& condition, int alpha_index = -1, double alpha_e_rad = 0.0);

// Integrates dx/dt = rates(x) from x0 at times[0] and samples x at each of `times` (increasing).
// A trial stage may reach a little beyond the ISA's range: rates() then sees the height held at the
// range's limit (a continuous extension); accepted states are checked against `domain`.
template <int N>
SimulationOf<N> integrate(const std::function<Eigen::Matrix<double, N, 1>(const Eigen::Matrix<double, N, 1>&)>& rates,
                          const Eigen::Matrix<double, N, 1>& unit, const Eigen::Matrix<double, N, 1>& x0,
                          const std::vector<double>& times, const IntegratorOptions& o, const ModelDomain& domain,
                          std::vector<double> boundaries, double initial_step_s) {
    namespace odeint = boost::numeric::odeint;
    using Vector = Eigen::Matrix<double, N, 1>;
    using State = std::array<double, static_cast<std::size_t>(N)>;
    constexpr std::size_t n = static_cast<std::size_t>(N);
    struct Stop {
        SimulationStatus status;
        double t_s;
    };
    SimulationOf<N> sim;
    if (times.empty()) return sim;
    State z{};
    for (std::size_t i = 0; i < n; ++i) z[i] = x0(static_cast<Eigen::Index>(i)) / unit(static_cast<Eigen::Index>(i));
    double scale = o.motion_scale;
    if (!(scale > 0.0))
        for (double zi : z) scale = std::max(scale, std::abs(zi));
    if (!(scale > 0.0)) scale = 1e-6;
    sim.relative_tolerance = o.tolerance;
    sim.absolute_tolerance = o.tolerance * scale;

    const auto unscaled = [&](const State& s) {
        Vector x;
        for (std::size_t i = 0; i < n; ++i) x(static_cast<Eigen::Index>(i)) = s[i] * unit(static_cast<Eigen::Index>(i));
        return x;
    };
    const auto rhs = [&](const State& s, State& dsdt, double t) {
        ++sim.evaluations;
        for (double si : s)
            if (!std::isfinite(si)) throw Stop{SimulationStatus::not_finite, t};
        if (domain.speed && s[0] <= -0.99) throw Stop{SimulationStatus::speed_collapsed, t};
        Vector x = unscaled(s);
        x(1) = std::clamp(x(1), domain.dz_min_m, domain.dz_max_m);
        const Vector r = rates(x);
        for (std::size_t i = 0; i < n; ++i) dsdt[i] = r(static_cast<Eigen::Index>(i)) / unit(static_cast<Eigen::Index>(i));
    };
    // Why an accepted state ends the history, or ok.
    const auto invalid = [&](const State& s) -> SimulationStatus {
        const double dz = s[1] * unit(1);
        if (dz < domain.dz_min_m || dz > domain.dz_max_m) return SimulationStatus::left_atmosphere;
        if (domain.speed && s[0] <= -0.95) return SimulationStatus::speed_collapsed;
        if (domain.alpha_index >= 0) {
            const auto k = static_cast<std::size_t>(domain.alpha_index);
            if (std::abs(domain.alpha_e_rad + s[k] * unit(domain.alpha_index)) > 0.5 * std::numbers::pi)
                return SimulationStatus::alpha_beyond_90;
        }
        return SimulationStatus::ok;
    };
    // Layer boundaries in the scaled height; a step ending within 100 absolute tolerances of one ends on it.
    for (double& b : boundaries) b /= unit(1);
    const auto scaled_height = [](const State& s) { return s[1]; };
    auto stepper =
        odeint::make_dense_output(sim.absolute_tolerance, sim.relative_tolerance, odeint::runge_kutta_dopri5<State>());
    stepper.initialize(z, times.front(), initial_step_s);
    sim.states.reserve(times.size());
    sim.states.push_back(x0);
    std::size_t k = 1;
    try {
        while (k < times.size()) {
            const SimulationStatus why = invalid(stepper.current_state());
            while (k < times.size() && times[k] <= stepper.current_time()) {
                stepper.calc_state(times[k], z);
                if (why != SimulationStatus::ok && invalid(z) != SimulationStatus::ok) break;
                sim.states.push_back(unscaled(z));
                ++k;
            }
            if (why != SimulationStatus::ok) {
                sim.status = why;
                sim.stopped_at_s = stepper.current_time();
                break;
            }
            if (k == times.size()) break;
            if (sim.steps >= o.max_steps) {
                sim.status = SimulationStatus::too_many_steps;
                sim.stopped_at_s = stepper.current_time();
                break;
            }
            step_without_crossing(stepper, rhs, boundaries, 100.0 * sim.absolute_tolerance, scaled_height);
            ++sim.steps;
        }
    } catch (const Stop& stop) {
        sim.status = stop.status;
        sim.stopped_at_s = stop.t_s;
    }
    return sim;
}

}  // namespace phugoid
