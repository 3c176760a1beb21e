#include "core/simulate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/layer_crossing.hpp"
#include "core/linear_model.hpp"

namespace phugoid {

double scaled_size(const Eigen::Vector3d& x, double speed_mps, double gravity_mps2) {
    return std::max({std::abs(x(0)), std::abs(x(1)) * gravity_mps2 / (speed_mps * speed_mps), std::abs(x(2))});
}

Simulation simulate(const Aircraft& ac, const Condition& cond, const TrimResult& tr, const Eigen::Vector3d& x0,
                    const Eigen::Vector2d& control, const std::vector<double>& times, const IntegratorOptions& o) {
    const double V = tr.speed_mps;
    const double g = cond.gravity_mps2;
    // The height V_e^2/g trades for the whole kinetic energy: the scaled state (dV/V_e, g dH/V_e^2,
    // gamma) has components of one size in a phugoid.
    const Eigen::Vector3d unit(1.0, V * V / g, 1.0);
    IntegratorOptions options = o;
    if (!(options.motion_scale > 0.0)) options.motion_scale = scaled_size(x0, V, g);
    const auto rates = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
        return nonlinear_rates(ac, cond, tr, x, control);
    };
    // First trial step: a small fraction of the phugoid's time scale V/g; the controller adapts it.
    return integrate<3>(rates, unit, x0, times, options, model_domain(cond), layer_boundary_heights(cond),
                        1e-3 * V / g);
}

}  // namespace phugoid
