// The edges of level flight at one altitude (notes §10.1, eq. 2): the least speed that trims at
// alpha_max, and the speed of least thrust, where E' cos(alpha + alpha_F) is largest (F = m g/(E' cos);
// ~ the speed of best E' = C_L/C_D + tan(alpha + alpha_F) while alpha + alpha_F is small).
#pragma once

#include <optional>

#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/trim.hpp"  // suspicious_trim_alpha_rad

namespace phugoid {

struct TrimLimits {
    std::optional<double> alpha_max_rad;           // the aircraft's, when given
    std::optional<double> min_speed_mps;           // trim at alpha_max; none without alpha_max or lift there
    std::optional<double> best_E_prime_speed_mps;  // least thrust, over alpha up to alpha_max (or 30 deg)
    std::optional<double> best_E_prime_alpha_rad;
};

// The level-flight speed at which alpha trims: sqrt(2 m g / (rho S (C_L + C_D tan(alpha + alpha_F)))),
// or none where the bracket is not positive.
std::optional<double> level_flight_speed(const Aircraft& aircraft, const AtmosphereState& atmosphere, double alpha_rad,
                                         double gravity_mps2);

TrimLimits trim_limits(const Aircraft& aircraft, const AtmosphereState& atmosphere, double gravity_mps2);

}  // namespace phugoid
