// Etkin & Reid's stability-axis form of the longitudinal model (Etkin & Reid 1996, Table 4.4 and
// eq. 4.9,18; docs/model.md §4): state x = (du [m/s], dw [m/s], q, dtheta), controls
// U = (delta_e, delta_p) (eq. 4.9,18's control vector, with the derivatives of §7.x),
// no altitude state, X_q and X_wdot neglected. Its modes, the reduced phugoids with the slow states
// (du, dgamma), Phillips's approximation with the mu-derivatives, and Lanchester's.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/flying_qualities.hpp"
#include "core/four_state.hpp"
#include "core/full_modes.hpp"
#include "core/pitch.hpp"
#include "core/reduced_phugoid.hpp"

namespace phugoid {

// Dimensional derivatives [SI: N per m/s, N per rad/s, N m per m/s, ...].
struct EtkinDimensional {
    double C_W = 0.0;  // m g/(rho u0^2 S/2)
    double X_u = 0.0, X_w = 0.0;
    double Z_u = 0.0, Z_w = 0.0, Z_q = 0.0, Z_wdot = 0.0;
    double M_u = 0.0, M_w = 0.0, M_q = 0.0, M_wdot = 0.0;
    double mu = 0.0;       // 2m/(rho S c)
    double m_prime = 0.0;  // m - Z_wdot [kg]
};

// The dimensional control derivatives X_delta = C_Xdelta q S, Z_delta = C_Zdelta q S,
// M_delta = C_mdelta q S c (q = rho u0^2/2) [N per rad or per dF/F_e, N m ...]; an absent
// nondimensional derivative counts as 0 here (the step checks that its control's are given).
struct EtkinControlDimensional {
    double X_delta_e = 0.0, Z_delta_e = 0.0, M_delta_e = 0.0;
    double X_delta_p = 0.0, Z_delta_p = 0.0, M_delta_p = 0.0;
};
EtkinControlDimensional etkin_control_dimensional(const StabilityDerivatives& d);
// The derivatives of `control` (Cx, Cz, Cm_delta_e or _delta_p) the case does not give, by their
// keys; empty when B's column of the control is the case's own.
std::vector<std::string_view> etkin_missing_control_derivatives(const StabilityDerivatives& d, FourStateControl control);

// A reduced phugoid in (du [m/s], dgamma [rad]).
struct EtkinReduced {
    Eigen::Matrix2d A = Eigen::Matrix2d::Zero();
    std::array<double, 2> characteristic{};  // s^2 + c[0] s + c[1]
    Mode phugoid;
};

// The phugoid of a 4-state form (Etkin & Reid's, the dimensional derivatives') against its reductions:
// each row's relative errors against `full`, the form's own phugoid. Phillips's row exists only
// where the form carries the data it needs (Etkin's), else it stays empty.
struct FourStateComparison {
    ComparisonRow full, quasi_static, quasi_static_1, lanchester, phillips;
};
FourStateComparison four_state_comparison(const Mode& phugoid, const std::optional<EtkinReduced>& quasi_static,
                                          const std::optional<EtkinReduced>& quasi_static_1, const Lanchester& lanchester,
                                          const std::optional<Phillips>& phillips);

enum class EtkinStatus {
    ok,
    singular_descriptor,  // m' = 0: Cz_alpha_dot = 2mu
};

struct EtkinAnalysis {
    EtkinStatus status = EtkinStatus::ok;
    double Cz_alpha_dot = 0.0;  // the coefficient that equals 2mu when singular_descriptor
    double speed_mps = 0.0;      // u0, as given
    double density_kg_m3 = 0.0;  // rho, as given
    EtkinDimensional dimensional;
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();        // x = (du, dw, q, dtheta)
    Eigen::Matrix4d A_alpha = Eigen::Matrix4d::Zero();  // x = (du, dalpha, q, dtheta)
    EtkinControlDimensional control;
    Eigen::Matrix<double, 4, 2> B = Eigen::Matrix<double, 4, 2>::Zero();        // x = (du, dw, q, dtheta)
    Eigen::Matrix<double, 4, 2> B_alpha = Eigen::Matrix<double, 4, 2>::Zero();  // x = (du, dalpha, q, dtheta)
    std::array<double, 4> characteristic{};             // s^4 + c[0] s^3 + ... + c[3]
    std::array<Complex, 4> eigenvalues{};
    FullModes modes;  // no height mode
    std::optional<EtkinReduced> quasi_static, quasi_static_1;
    Phillips phillips;
    Lanchester lanchester;  // omega_n and period only
    FourStateComparison comparison;
    PhugoidFlyingQualities flying_qualities;

    bool ok() const { return status == EtkinStatus::ok; }
};

// The matrix A alone (the first part of etkin_analysis), and the whole analysis.
EtkinDimensional etkin_dimensional(const StabilityDerivatives& d);
// The one check of the form's descriptor, for the analysis and the case schema alike: m' = m - Z_wdot
// = 0 (Cz_alpha_dot = 2mu) leaves w_dot undetermined.
bool etkin_singular(const EtkinDimensional& e, double mass_kg);
EtkinAnalysis etkin_analysis(const StabilityDerivatives& d);
// The form as the 4-state histories and steps take it (four_state.hpp): A = A_alpha, B = B_alpha,
// scales (1/u0, 1, c/(2 u0), 1). Precondition: analysis.ok().
FourStateForm etkin_form(const StabilityDerivatives& d, const EtkinAnalysis& analysis);

// The slow-fast reduction of the Etkin A: y = (du, dgamma, dw, q), dtheta = dgamma + dw/u0, slow
// (du, dgamma); `order` 0: the quasi-static A_ss - A_sf A_ff^-1 A_fs, 1: one slow-manifold step.
std::optional<EtkinReduced> etkin_reduced(const Eigen::Matrix4d& A, double speed_mps, int order);
// The same of any 4-state A already in variables y whose first two are the slow ones.
std::optional<EtkinReduced> slow_fast_reduced(const Eigen::Matrix4d& Ay, int order);

}  // namespace phugoid
