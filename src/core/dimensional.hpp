// The 4-state longitudinal model of dimensional derivatives per unit mass and inertia (NASA CR-2144
// Appendix C with X_udot = Z_udot = M_udot = 0; docs/flying-qualities.md): x = (du, dw [m/s], q
// [rad/s], dtheta [rad]) in the axes of the input, the elevator as its one control. The descriptor
// form E x_dot = A' x + B' delta_e, the explicit A = E^-1 A', B = E^-1 B', its quartic, modes, the
// slow-fast reductions in the wind variables (dV, dgamma, dalpha, q) and Lanchester's phugoid. The
// CG model and Phillips's approximation need the polar and the mass data, which this form lacks.
#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "core/etkin.hpp"
#include "core/flying_qualities.hpp"
#include "core/four_state.hpp"
#include "core/full_modes.hpp"
#include "core/linear_system.hpp"
#include "core/pitch.hpp"
#include "core/reduced_phugoid.hpp"

namespace phugoid {

enum class DimensionalStatus {
    ok,
    singular_descriptor,  // 1 - Z_wdot = 0: w_dot undetermined
};

// |1 - Z_wdot| < 1e-12: the one check of the descriptor, for the analysis and the schema alike.
bool dimensional_singular(const DimensionalDerivatives& d);

struct DimensionalAnalysis {
    DimensionalStatus status = DimensionalStatus::ok;
    double U0_mps = 0.0, W0_mps = 0.0, V_mps = 0.0, theta0_rad = 0.0, gravity_mps2 = 0.0;
    bool body_axes = true;
    bool has_elevator = false;
    Eigen::Matrix4d E = Eigen::Matrix4d::Identity(), A_prime = Eigen::Matrix4d::Zero(), A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d B_prime = Eigen::Vector4d::Zero(), B = Eigen::Vector4d::Zero();  // zero without M_de
    Eigen::Matrix4d P = Eigen::Matrix4d::Identity();  // y = (dV, dgamma, dalpha, q) = P x
    std::array<double, 4> characteristic{};           // s^4 + c[0] s^3 + ... + c[3]
    std::array<Complex, 4> eigenvalues{};
    FullModes modes;  // no height mode
    std::optional<EtkinReduced> quasi_static, quasi_static_1;  // in (dV [m/s], dgamma [rad])
    Lanchester lanchester;                                      // omega_n and period only
    FourStateComparison comparison;  // no Phillips row: the form lacks the polar and the mass data
    PhugoidFlyingQualities flying_qualities;

    bool ok() const { return status == DimensionalStatus::ok; }
};

DimensionalAnalysis dimensional_analysis(const DimensionalDerivatives& d);

// The model as the one linear-system core takes it: x = (du, dw, q, dtheta), U = (delta_e), scales
// (1/V, 1/V, 1, 1)... of one size as the Etkin form's. Precondition: analysis.ok().
LinearSystem<4, 1> dimensional_system(const DimensionalAnalysis& analysis);
// The model as the 4-state histories and steps take it (four_state.hpp): x = (dV, dalpha, q,
// dtheta) = T (du, dw, q, dtheta) with T's rows those of P that give dV and dalpha (the wind variables),
// A = T A T^-1, B's elevator column T B (zero without M_de) and no throttle column (the derivatives
// carry no thrust control), scales (1/V, 1, 1, 1). Precondition: analysis.ok().
FourStateForm dimensional_form(const DimensionalAnalysis& analysis);

}  // namespace phugoid
