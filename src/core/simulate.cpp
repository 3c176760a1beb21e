#include "core/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <boost/numeric/odeint.hpp>

#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/layer_crossing.hpp"
#include "core/linear_model.hpp"

namespace phugoid {
namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 3>;

// Thrown by the right-hand side to end the integration; caught in simulate().
struct Stop {
    SimulationStatus status;
    std::string message;
};

std::string at_time(const char* what, double t) {
    char text[160];
    std::snprintf(text, sizeof text, "%s at t = %.4g s; the nonlinear history stops there", what, t);
    return text;
}

// The real-height limit of the ISA's range (-5 km .. 84 852 m of pressure altitude) about the trim.
double height_limit(const Condition& cond, double pressure_altitude_m) {
    return height_between(cond.altitude_m, pressure_altitude_m, cond.isa_offset_K);
}

struct Rates {
    const Aircraft& aircraft;
    const Condition& condition;
    const TrimResult& trim;
    Eigen::Vector2d control;
    double height_scale_m;  // V_e^2/g
    double dz_min, dz_max;  // real-height range of the ISA
    std::size_t* evaluations;

    void operator()(const State& z, State& dzdt, double t) const {
        ++*evaluations;
        if (!std::isfinite(z[0]) || !std::isfinite(z[1]) || !std::isfinite(z[2]))
            throw Stop{SimulationStatus::not_finite, at_time("the state is no longer finite", t)};
        if (z[0] <= -0.99) throw Stop{SimulationStatus::speed_collapsed, at_time("the speed fell below 5 % of V_e", t)};
        // A trial stage may reach a little beyond the ISA's range: the atmosphere is held at its
        // limit there (a continuous extension); accepted states are checked in simulate().
        const double dz = std::clamp(z[1] * height_scale_m, dz_min, dz_max);
        const Eigen::Vector3d r = nonlinear_rates(aircraft, condition, trim, {z[0], dz, z[2]}, control);
        dzdt = {r(0), r(1) / height_scale_m, r(2)};
    }
};

}  // namespace

double scaled_size(const Eigen::Vector3d& x, double speed_mps, double gravity_mps2) {
    return std::max({std::abs(x(0)), std::abs(x(1)) * gravity_mps2 / (speed_mps * speed_mps), std::abs(x(2))});
}

Simulation simulate(const Aircraft& ac, const Condition& cond, const TrimResult& tr, const Eigen::Vector3d& x0,
                    const Eigen::Vector2d& control, const std::vector<double>& times, const IntegratorOptions& o) {
    Simulation sim;
    if (times.empty()) return sim;
    const double V = tr.speed_mps;
    const double g = cond.gravity_mps2;
    const double L = V * V / g;
    double scale = o.motion_scale > 0.0 ? o.motion_scale : scaled_size(x0, V, g);
    if (!(scale > 0.0)) scale = 1e-6;
    sim.relative_tolerance = o.tolerance;
    sim.absolute_tolerance = o.tolerance * scale;

    const bool bounded = cond.atmosphere == AtmosphereModel::isa;
    const double dz_min = bounded ? height_limit(cond, constants::isa_bottom_m) : -1e300;
    const double dz_max = bounded ? height_limit(cond, constants::isa_top_m) : 1e300;
    const Rates rates{ac, cond, tr, control, L, dz_min, dz_max, &sim.evaluations};
    // Why an accepted state ends the history, or nullptr.
    auto invalid = [&](const State& s) -> const char* {
        if (s[1] * L < dz_min || s[1] * L > dz_max) return "the altitude left the ISA's range (-5000 m to 84852 m)";
        if (s[0] <= -0.95) return "the speed fell below 5 % of V_e";
        return nullptr;
    };
    // Layer boundaries in the scaled height; a step ending within 100 absolute tolerances of one ends on it.
    std::vector<double> boundaries = layer_boundary_heights(cond);
    for (double& b : boundaries) b /= L;
    const auto scaled_height = [](const State& s) { return s[1]; };
    auto stepper = odeint::make_dense_output(sim.absolute_tolerance, sim.relative_tolerance,
                                             odeint::runge_kutta_dopri5<State>());
    State z{x0(0), x0(1) / L, x0(2)};
    // First trial step: a small fraction of the phugoid's time scale V/g; the controller adapts it.
    stepper.initialize(z, times.front(), 1e-3 * V / g);
    sim.states.reserve(times.size());
    sim.states.push_back(x0);
    std::size_t k = 1;
    try {
        while (k < times.size()) {
            const char* why = invalid(stepper.current_state());
            while (k < times.size() && times[k] <= stepper.current_time()) {
                stepper.calc_state(times[k], z);
                if (why && invalid(z)) break;
                sim.states.emplace_back(z[0], z[1] * L, z[2]);
                ++k;
            }
            if (why) {
                sim.status = z[0] <= -0.95 || stepper.current_state()[0] <= -0.95 ? SimulationStatus::speed_collapsed
                                                                                  : SimulationStatus::left_atmosphere;
                sim.message = at_time(why, stepper.current_time());
                break;
            }
            if (k == times.size()) break;
            if (sim.steps >= o.max_steps) {
                sim.status = SimulationStatus::too_many_steps;
                sim.message = at_time("the integrator took too many steps", stepper.current_time());
                break;
            }
            step_without_crossing(stepper, rates, boundaries, 100.0 * sim.absolute_tolerance, scaled_height);
            ++sim.steps;
        }
    } catch (const Stop& stop) {
        sim.status = stop.status;
        sim.message = stop.message;
    }
    return sim;
}

}  // namespace phugoid
