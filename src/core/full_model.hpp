// The full rigid-body longitudinal model linearized about the CG model's trim (the full-model
// section of docs/model.md; Etkin & Reid 1996 ch. 4): state X = (dV/V_e, dH [m], gamma, dalpha, q),
// control U = (ddelta_e [rad], dF/F_e), descriptor form E dX/dt = A' X + B' U and explicit form
// dX/dt = A X + B U. Deleting the (dalpha, q) rows and columns of (E, A') and moving the dalpha
// column to B gives the CG model's A_CG, B_CG exactly.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/pitch.hpp"
#include "core/trim.hpp"

namespace phugoid {

using Matrix5d = Eigen::Matrix<double, 5, 5>;
using Matrix52d = Eigen::Matrix<double, 5, 2>;

// Indices of the full model's states and controls.
enum FullState { fs_V = 0, fs_H = 1, fs_gamma = 2, fs_alpha = 3, fs_q = 4 };
enum FullControl { fc_delta = 0, fc_F = 1 };

// a_H = (1/a) da/dz per metre of real height: tau_H/2 with tau_H = (1/T) dT/dz = -rho_H - g0/(R T);
// 0 for constant density (which also freezes the speed of sound).
double speed_of_sound_gradient_per_m(const Condition& condition, const AtmosphereState& atmosphere);

// What the full model adds to the CG trim (which it leaves unchanged).
struct FullTrim {
    double mach = 0.0;
    double speed_of_sound_mps = 0.0;
    double a_H_per_m = 0.0;
    std::optional<double> delta_e_rad;  // -(Cm0 + Cm_alpha alpha_e)/Cm_delta; absent without Cm_delta
    double static_margin = 0.0;         // -Cm_alpha/CL_alpha [chords]
};
FullTrim full_trim(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                   const AtmosphereState& atmosphere, const TrimResult& trim);

// 2 mu = 4 m/(rho S c) and det E = D = 1 + CL_alpha_dot/(2 mu); E is singular when |D| < this.
inline constexpr double singular_descriptor_tolerance = 1e-12;
double two_mu(const Aircraft& aircraft, const PitchData& pitch, double density_kg_m3);

// The one check of the descriptor at a density, for the full model and the case schema alike: D and
// 2mu, and whether E is singular (CL_alpha_dot = -2mu: alpha_dot undetermined). The schema locates
// it at aircraft.CL_alpha_dot; the full model reports it as its status.
struct DescriptorCheck {
    double two_mu = 0.0;
    double D = 1.0;
    bool singular = false;
};
DescriptorCheck descriptor_check(const Aircraft& aircraft, const PitchData& pitch, double density_kg_m3);

// Entries of the linear model; names as in docs/model.md §4. `_p` marks a
// descriptor (primed) entry, before the alpha_dot coupling is solved. Units: per unit V_hat, per
// metre, per radian, per rad/s, per unit F_hat; the V_hat row in 1/s, the gamma and alpha rows in
// rad/s, the q row in rad/s^2.
struct FullModel {
    double speed_mps = 0.0, gravity_mps2 = 0.0, mach = 0.0, a_H_per_m = 0.0, rho_H_per_m = 0.0;
    // Groups: sigma = rho S V/(2m) [1/s], 2mu = 4m/(rho S c), kappa = rho V^2 S c/(2 I_y) [1/s^2],
    // tau = c/(2V) [s], G = g/(V E') [1/s], D = det E = 1 + CL_alpha_dot/(2mu).
    double sigma = 0.0, two_mu = 0.0, kappa = 0.0, tau = 0.0, G = 0.0, D = 1.0;
    double CD_alpha = 0.0, CD_delta = 0.0;
    double U_V = 0.0, U_H = 0.0, U_gamma = 0.0, U_alpha = 0.0, U_q = 0.0, U_delta = 0.0, U_F = 0.0;
    double Gamma_p_V = 0.0, Gamma_p_H = 0.0, Gamma_p_alpha = 0.0, Gamma_p_q = 0.0, Gamma_p_alpha_dot = 0.0,
           Gamma_p_delta = 0.0, Gamma_p_F = 0.0;
    double M_p_V = 0.0, M_p_H = 0.0, M_p_alpha = 0.0, M_p_q = 0.0, M_p_alpha_dot = 0.0, M_p_delta = 0.0;
    double Gamma_V = 0.0, Gamma_H = 0.0, Gamma_alpha = 0.0, Gamma_q = 0.0, Gamma_delta = 0.0, Gamma_F = 0.0;
    double Alpha_V = 0.0, Alpha_H = 0.0, Alpha_alpha = 0.0, Alpha_q = 0.0, Alpha_delta = 0.0, Alpha_F = 0.0;
    double M_V = 0.0, M_H = 0.0, M_alpha = 0.0, M_q = 0.0, M_delta = 0.0, M_F = 0.0;

    Matrix5d E() const;
    Matrix5d A_prime() const;
    Matrix52d B_prime() const;
    Matrix5d A() const;
    Matrix52d B() const;
};

enum class FullModelStatus {
    ok,
    singular_descriptor,  // CL_alpha_dot = -2mu: alpha_dot is undetermined (an input error)
    not_finite,           // the characteristic overflowed (inputs far outside any physical range)
};

struct FullLinearization {
    FullModelStatus status = FullModelStatus::ok;
    double two_mu = 0.0;
    double D = 0.0;
    double CL_alpha_dot = 0.0;  // the coefficient that equals -2mu when singular_descriptor
    std::optional<FullModel> model;
};

// The linear model at a trim that succeeded (trim.status == ok).
FullLinearization full_linearize(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                                 const AtmosphereState& atmosphere, const TrimResult& trim);

// det(sI - A) = s^5 + c[0] s^4 + c[1] s^3 + c[2] s^2 + c[3] s + c[4] (c1..c5).
struct Quintic {
    std::array<double, 5> c{};
};
// Faddeev-LeVerrier on A with the height scaled by g/V^2 (a similarity, so exact), and c5 from its
// closed form -(V/D) det[U_V U_H U_alpha; Gamma'_V Gamma'_H Gamma'_alpha; M'_V M'_H M'_alpha], which
// is exactly 0 when the H column of A vanishes (constant density): the height root is then s = 0.
Quintic characteristic(const FullModel& model);

// Why the height root is s = 0 (c5 = 0), as a value for the report to word.
enum class NeutralHeight {
    none,                // c5 != 0: the height root is not 0
    constant_density,    // the H column of A vanishes (rho_H = 0): no force or moment changes with height
    no_pitch_stiffness,  // M'_V = M'_H = M'_alpha = 0 (C_malpha = 0 and no speed or height moment):
                         // the moment fixes no alpha, so no new height is picked out
    force_balance,       // otherwise det[U; Gamma'; M'] of (V, H, alpha) = 0: thrust and drag change alike
                         // along the equilibria (n_V = 2 n_rho, a rocket or a ramjet)
};
NeutralHeight neutral_height(const FullModel& model, const Quintic& characteristic);

}  // namespace phugoid
