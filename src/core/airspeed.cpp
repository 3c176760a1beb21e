#include "core/airspeed.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace phugoid {

TrueAirspeed true_airspeed(double Vc, double p, double T) {
    constexpr double g = constants::gamma_air;
    constexpr double R = constants::R_air_J_kgK;
    const double T0 = constants::isa_layers[0].base_temperature_K;
    const double a0 = std::sqrt(g * R * T0);
    const double qc = constants::p0_Pa * (std::pow(1.0 + 0.5 * (g - 1.0) * (Vc / a0) * (Vc / a0), g / (g - 1.0)) - 1.0);
    const double M = std::sqrt(2.0 / (g - 1.0) * (std::pow(qc / p + 1.0, (g - 1.0) / g) - 1.0));
    return {M * std::sqrt(g * R * T), M};
}

}  // namespace phugoid
