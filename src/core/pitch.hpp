// The inputs of the full longitudinal model (docs/model.md §4): the pitch
// data an aircraft may carry, and Etkin & Reid's nondimensional stability-axis derivatives.
#pragma once

#include <optional>

#include "core/constants.hpp"

namespace phugoid {

// Pitch data of an aircraft, in SI; angles and derivatives per radian. q_hat = q c/(2V) and
// alpha_dot_hat = alpha_dot c/(2V) are the nondimensional rates; the Mach derivatives are per unit
// Mach about the trim Mach number. The lift curve CL0 + CL_alpha alpha of the Aircraft is that of
// the aircraft with its elevator at the trim setting: lift sees only the elevator's increment.
struct PitchData {
    double chord_m = 0.0;              // mean aerodynamic chord, reference of q_hat, alpha_dot_hat, C_m
    double pitch_inertia_kg_m2 = 0.0;  // I_y about the CG
    double Cm_alpha = 0.0;             // dC_m/dalpha [1/rad]
    double Cm_q = 0.0;                 // dC_m/dq_hat
    double Cm0 = 0.0;                  // C_m at alpha = 0, delta = 0 (only with Cm_delta)
    double Cm_alpha_dot = 0.0;         // dC_m/dalpha_dot_hat
    double CL_q = 0.0;                 // dC_L/dq_hat
    double CL_alpha_dot = 0.0;         // dC_L/dalpha_dot_hat
    double CL_delta = 0.0;             // dC_L/ddelta_e [1/rad]
    std::optional<double> Cm_delta;    // dC_m/ddelta_e [1/rad]; absent: the moment is taken as trimmed
    double CL_M = 0.0, CD_M = 0.0, Cm_M = 0.0;  // d/dM at the trim Mach number
};

// Etkin & Reid's (1996, Table 4.4) nondimensional stability-axis derivatives with the reference
// flight condition, SI. `_u` per u_hat = du/u0; `_q`, `_alpha_dot` per rad of q_hat, alpha_dot_hat
// (reference c/(2 u0)); `_alpha` per rad; `_delta_e` per rad of elevator, `_delta_p` per dF/F_e.
struct StabilityDerivatives {
    double mass_kg = 0.0;
    double wing_area_m2 = 0.0;
    double chord_m = 0.0;
    double pitch_inertia_kg_m2 = 0.0;
    double speed_mps = 0.0;  // u0
    double density_kg_m3 = 0.0;
    double theta0_rad = 0.0;
    double gravity_mps2 = constants::g0_mps2;
    double Cx_u = 0.0, Cx_alpha = 0.0;
    double Cz_u = 0.0, Cz_alpha = 0.0, Cz_q = 0.0, Cz_alpha_dot = 0.0;
    double Cm_u = 0.0, Cm_alpha = 0.0, Cm_q = 0.0, Cm_alpha_dot = 0.0;
    // The control derivatives (Etkin & Reid 1996 §7.x): the elevator's per rad of delta_e (trailing
    // edge down > 0), the throttle's per unit of delta_p = dF/F_e (the step's --dthrust). Absent when
    // the case does not give them; a step of a control needs its three.
    std::optional<double> Cx_delta_e, Cz_delta_e, Cm_delta_e;
    std::optional<double> Cx_delta_p, Cz_delta_p, Cm_delta_p;
};

// Dimensional derivatives per unit mass and per unit pitch inertia as handling-qualities data
// publish them (NASA CR-2144, Nelson, Roskam): X = dF_x/m, M = dM_y/I_y, in body axes (x along the
// fuselage reference line, W0 = V sin alpha0) or stability axes (x along the trim velocity, W0 = 0).
// SI: 1/s, 1/(m s), m/rad, 1/m, m/s^2 and 1/s^2 per rad of elevator (trailing edge down > 0).
struct DimensionalDerivatives {
    bool body_axes = true;
    double U0_mps = 0.0, W0_mps = 0.0;  // the trim velocity's components in the axes
    double theta0_rad = 0.0;            // the trim pitch attitude of the x axis
    double gravity_mps2 = constants::g0_mps2;
    double X_u = 0.0, X_w = 0.0, Z_u = 0.0, Z_w = 0.0;  // 1/s
    double M_u = 0.0, M_w = 0.0;                          // 1/(m s)
    double M_q = 0.0;                                     // 1/s
    double X_wdot = 0.0, Z_wdot = 0.0;                    // dimensionless
    double M_wdot = 0.0;                                  // 1/m
    double X_q = 0.0, Z_q = 0.0;                          // m/s per rad/s
    // The elevator column: absent without M_de (X_de, Z_de only with it).
    std::optional<double> X_de, Z_de, M_de;
};

}  // namespace phugoid
