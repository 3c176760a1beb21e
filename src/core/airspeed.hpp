// Calibrated to true airspeed (subsonic pitot-static, isentropic flow): the impact pressure of the
// calibrated airspeed at sea-level ISA, and the Mach number it gives at the actual static pressure.
#pragma once

namespace phugoid {

struct TrueAirspeed {
    double speed_mps = 0.0;
    double mach = 0.0;  // >= 1: outside the subsonic formula (the Rayleigh pitot formula is not implemented)
};

// q_c = p0 [(1 + (gamma-1)/2 (V_c/a0)^2)^(gamma/(gamma-1)) - 1],
// M = sqrt(2/(gamma-1) [(q_c/p + 1)^((gamma-1)/gamma) - 1]), V = M sqrt(gamma R T)
// (gamma 1.4, p0 101325 Pa, a0 = sqrt(gamma R 288.15 K)).
TrueAirspeed true_airspeed(double calibrated_mps, double static_pressure_Pa, double static_temperature_K);

}  // namespace phugoid
