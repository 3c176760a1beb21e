// Level-flight trim (notes §10.1, eq. 2): the angle of attack and thrust that hold H and V.
#pragma once

#include "core/atmosphere.hpp"
#include "core/case.hpp"

namespace phugoid {

// Above this trim angle of attack, with no alpha_max given, linear lift and a parabolic drag are far
// outside their range (stall is typically at 12 to 20 deg): such a trim is flagged (TrimCaveats).
inline constexpr double suspicious_trim_alpha_rad = 30.0 * constants::deg_rad;
// The flight Mach number up to which the polar as given (C_L and C_D functions of alpha alone, the
// same at every speed) holds without Mach derivatives: the Prandtl-Glauert factor 1/sqrt(1 - M^2)
// that compressibility puts on the lift slope is 1.15 at M = 0.5 and already 1.40 at M = 0.7,
// where the drag rise of usual (not supercritical) sections begins; beyond it the speed derivatives
// of the phugoid miss the dC/dM terms (docs/model.md, "Where the models hold").
inline constexpr double incompressible_mach_max = 0.7;
// With Mach derivatives (CL_M, CD_M, Cm_M: linear corrections about the trim Mach), the flight is
// still taken as subsonic: the polar, the derivatives' linearity and the thrust laws are subsonic.
inline constexpr double subsonic_mach_max = 1.0;

// Where a trim lies outside what the models hold: computed all the same, and flagged for the
// caller to warn about (io words it; under --strict it is an error).
struct TrimCaveats {
    bool high_alpha = false;  // a trim that solves at alpha_e > suspicious_trim_alpha_rad, no alpha_max given
    bool high_mach = false;   // the flight condition's M beyond the polar (mach_beyond_polar), whatever the trim
    bool any() const { return high_alpha || high_mach; }
};

// Whether the aircraft's polar has Mach derivatives (a nonzero CL_M, CD_M or Cm_M of its pitch data).
bool has_mach_derivatives(const Aircraft& aircraft);
// The flight Mach number up to which the aircraft's polar holds: incompressible_mach_max, or
// subsonic_mach_max with Mach derivatives.
double polar_mach_limit(const Aircraft& aircraft);
// Whether a trim at alpha_rad needs the polar beyond its range: above 30 deg with no alpha_max.
bool alpha_beyond_polar(const Aircraft& aircraft, double alpha_rad);
// Whether flight at Mach number `mach` is beyond polar_mach_limit().
bool mach_beyond_polar(const Aircraft& aircraft, double mach);

enum class TrimStatus {
    ok,
    alpha_above_max,  // the trim exists but alpha_e > alpha_max
    no_solution,      // no positive-lift level flight at this speed and altitude
    degenerate,       // a trim whose E' is not a usable positive number (absurd weight or speed)
    not_converged,
};

struct TrimResult {
    TrimStatus status = TrimStatus::not_converged;
    double speed_mps = 0.0;
    double mach = 0.0;
    double dynamic_pressure_Pa = 0.0;
    double alpha_rad = 0.0;
    double CL = 0.0;
    double CD = 0.0;
    double CD_alpha_per_rad = 0.0;  // 2 k C_L C_L_alpha
    double thrust_N = 0.0;
    double E_prime = 0.0;             // C_L/C_D + tan(alpha_e + alpha_F)
    double theta_rad = 0.0;           // alpha_e + alpha_F, and its tangent, for linearize() to reuse
    double tan_theta = 0.0;
    double residual = 0.0;            // (q S [C_L + C_D tan] - m g) / (m g) at the solution
    int iterations = 0;
    double alpha_max_rad = 0.0;       // the limit alpha_rad exceeds, when status is alpha_above_max
    // With no_solution: true when the thrust that balances drag exceeds the weight at zero lift,
    // false when no alpha up to 90 deg carries the weight (io words both).
    bool thrust_exceeds_weight_at_zero_lift = false;
    TrimCaveats caveats;              // high_mach whatever the status; high_alpha when ok
};

// The airspeed a condition asks for (speed, or mach times the speed of sound).
double condition_speed(const Condition& condition, const AtmosphereState& atmosphere);
// The flight Mach number V/a, as trim() and the caveats compute it.
inline double mach_number(double speed_mps, const AtmosphereState& atmosphere) {
    return speed_mps / atmosphere.speed_of_sound_mps;
}

// Solves m g = q S [C_L(alpha) + C_D(alpha) tan(alpha + alpha_F)] for the smallest alpha with
// C_L > 0 and alpha + alpha_F in (-pi/2, pi/2). The root is bracketed before it is polished, so the
// solver cannot converge to a spurious one.
TrimResult trim(const Aircraft& aircraft, const AtmosphereState& atmosphere, double speed_mps,
                double gravity_mps2);

}  // namespace phugoid
