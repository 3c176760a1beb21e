// A 4-state longitudinal form without altitude, trim or nonlinear equations: Etkin & Reid's
// stability-axis form (etkin.hpp) and the dimensional derivatives' model (dimensional.hpp). Each is
// an adapter (etkin_form, dimensional_form) that fills this in the one set of states below, so that
// the free response (four_state_history.hpp) and the step (four_state_step.hpp) are written once for
// both, and a perturbation, the histories' columns and the step's steady climb read alike.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/full_modes.hpp"
#include "core/linear_system.hpp"
#include "core/pitch.hpp"

namespace phugoid {

using Vector4d = Eigen::Matrix<double, 4, 1>;

// The states x = (dV [m/s], dalpha [rad], q [rad/s], dtheta [rad]): Etkin & Reid's (du, dalpha, q,
// dtheta) as they are (in stability axes du is dV), the dimensional model's (du, dw, q, dtheta) of
// its input axes through dV = (U0 du + W0 dw)/V, dalpha = (U0 dw - W0 du)/V^2.
enum FourState { s4_speed = 0, s4_alpha = 1, s4_q = 2, s4_theta = 3 };

// The controls U = (delta_e [rad], delta_p = dF/F_e).
enum FourStateControl { u4_elevator = 0, u4_throttle = 1 };

struct FourStateForm {
    LinearSystem<4, 2> system;  // in x and U above; the scales make S x of one size
    std::array<bool, 2> control_given{};  // B's column of the control is the case's own (else zero)
    std::array<Complex, 4> eigenvalues{};
    std::array<double, 4> characteristic{};  // det(sI - A) = s^4 + c[0] s^3 + ... + c[3]
    FullModes modes;                         // no height mode
    double speed_mps = 0.0;                  // the reference speed (u0, V): dV_hat = dV/speed
};

// x0 of a perturbation: dV, dalpha = 0, q = 0, dtheta = gamma (alpha unchanged). Empty when the
// perturbation has a height change, which the forms cannot hold.
std::optional<Vector4d> four_state_perturbation(const Perturbation& p, double speed_mps);

}  // namespace phugoid
