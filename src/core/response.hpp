// Free response to an initial perturbation (notes §10.3):
// x(t) = A e^{s1 t} + e^{at} (B cos bt + C sin bt) = A e^{s1 t} + K e^{at} sin(bt + psi)
// for each x of X = (dV/V_e, dH [m], gamma [rad]).
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/modes.hpp"

namespace phugoid {

struct VariableResponse {
    double A = 0.0;  // aperiodic amplitude (coefficient of e^{s1 t})
    // Oscillatory roots: the phugoid's B, C, K and phases.
    std::optional<double> B, C, K;
    std::optional<double> psi_rad;      // sine form: K sin(psi) = B, K cos(psi) = C
    std::optional<double> psi_cos_rad;  // cosine form K e^{at} cos(bt - psi_cos), the notes' table
    // Three real roots: x = A e^{s1 t} + A2 e^{s2 t} + A3 e^{s3 t}.
    std::optional<double> A2, A3;
};

struct FreeResponse {
    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();     // initial state
    Eigen::Vector3d x0_dot = Eigen::Vector3d::Zero();  // A x0
    Eigen::Vector3d x0_ddot = Eigen::Vector3d::Zero(); // A^2 x0
    Roots roots;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    // Absent when the roots are repeated (the exponential sum is then not a basis).
    std::optional<std::array<VariableResponse, 3>> variables;  // V_hat, H, gamma
    // The smallest distance between two roots relative to the largest root. Below
    // near_coincident_separation the modal coefficients are ill-conditioned (they are large and
    // cancel, and inherit the roots' own error, which grows like eps^(1/3) near a triple root):
    // they are still given, flagged, and evaluate() then uses the matrix exponential instead.
    double root_separation = 0.0;
    bool ill_conditioned = false;
};

inline constexpr double near_coincident_separation = 1e-3;

// Coefficients from x0, x0' = (A x0), x0'' = (A^2 x0) by the notes' closed forms (the 3x3
// system of §10.3 solved explicitly, misprint #3 corrected), or for three real roots the
// Vandermonde system of the three exponentials.
FreeResponse free_response(const Eigen::Matrix3d& A, const Roots& roots, const Eigen::Vector3d& x0);

// The state at time t: from the coefficients, or e^{At} x0 when they are ill-conditioned or absent.
Eigen::Vector3d evaluate(const FreeResponse& response, double t_s);

}  // namespace phugoid
