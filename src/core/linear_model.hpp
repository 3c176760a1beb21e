// The linearized point-mass equations dX/dt = A X + B U, X = (dV/V_e, dH [m], gamma [rad]),
// U = (dalpha [rad], dF/F_e) (notes §10.1, corrected in docs/model.md §1).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/trim.hpp"

namespace phugoid {

struct LinearModel {
    double speed_mps = 0.0;
    double gravity_mps2 = 0.0;
    // A's entries [1/s, 1/(m s), 1/s, 1/s, 1/(m s)]; the rest of A is (0 0 V_e) and a zero.
    double U_V = 0.0, U_H = 0.0, U_gamma = 0.0, Gamma_V = 0.0, Gamma_H = 0.0;
    // B's entries [1/s]; absent for a model given as a matrix without them.
    std::optional<double> U_alpha, U_F, Gamma_alpha, Gamma_F;
    // A3 of a trimmed aircraft by its factored form g^2 rho_H (n_V - 2 n_rho) / (V_e E') [1/s^3]
    // (docs/model.md §1.5): exactly 0 when n_V = 2 n_rho (rocket, ramjet), where the difference
    // V (U_V Gamma_H - U_H Gamma_V) leaves rounding noise. Absent for a model given as a matrix.
    std::optional<double> A3_trimmed;

    Eigen::Matrix3d A() const;
    std::optional<Eigen::Matrix<double, 3, 2>> B() const;
};

// Characteristic polynomial det(sI - A) = s^3 + A1 s^2 + A2 s + A3.
struct Characteristic {
    double A1 = 0.0, A2 = 0.0, A3 = 0.0;
};

// A and B at a trimmed level-flight condition, by the closed forms of docs/model.md §1.
LinearModel linearize(const Aircraft& aircraft, const AtmosphereState& atmosphere, const TrimResult& trim,
                      double gravity_mps2);

LinearModel linear_model_from_input(const LinearModelInput& input);

// A1..A3 from A's entries (for the structure of A: A1 = -U_V, A2 = -V Gamma_H - U_gamma Gamma_V,
// A3 = V (U_V Gamma_H - U_H Gamma_V)), A3 by the factored form when the model has it.
Characteristic characteristic(const LinearModel& model);

// (1, g/V_e^2, 1): scales (dV/V_e, dH, gamma) to components of one size (V_e^2/g is the height that
// trades for the whole kinetic energy); the CG model's LinearSystem scale, as full_scaling() the full model's.
inline Eigen::Vector3d cg_scaling(const LinearModel& model) {
    return {1.0, model.gravity_mps2 / (model.speed_mps * model.speed_mps), 1.0};
}

// The pressure altitude (the ISA argument) at a real height dz_m above the trim altitude.
double pressure_altitude_at(const Condition& condition, double dz_m);

// The right-hand side of the nonlinear point-mass equations (notes eq. 1) in the state
// (V_hat, H, gamma) about a trim, H a real height, with alpha = alpha_e + dalpha and thrust scaled by (1 + dF_hat),
// F = F_e (1 + dF_hat) (V/V_e)^n_V (rho/rho_e)^n_rho. Returns d/dt of (dV/V_e, dH, gamma).
// Used to check A and B by finite differences and by the nonlinear integrations.
Eigen::Vector3d nonlinear_rates(const Aircraft& aircraft, const Condition& condition, const TrimResult& trim,
                                const Eigen::Vector3d& state, const Eigen::Vector2d& control);

// The state vector (dV/V_e, dH, gamma) of a perturbation at the trim speed.
Eigen::Vector3d perturbation_state(const Perturbation& p, double speed_mps);

}  // namespace phugoid
