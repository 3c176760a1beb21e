// Reduced phugoid models of the full model and the classical approximations it is compared with
// (docs/model.md §4): the quasi-static (residualized) phugoid, its first
// slow-manifold correction, the CG model of the notes, Lanchester and Phillips (J. Aircraft 37(1),
// 2000, eq. 38), and the comparison rows with signed relative errors against the full model.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "core/full_model.hpp"
#include "core/full_modes.hpp"
#include "core/linear_model.hpp"
#include "core/modes.hpp"

namespace phugoid {

// A cubic model in the CG states (dV/V_e, dH, gamma): its matrix, cubic, roots and modes.
struct CubicPhugoid {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Characteristic characteristic;
    Roots roots;
    Mode phugoid;        // the pair, or the two real roots other than s1
    HeightMode height;   // s1
};
// det(sI - A) of any 3x3 (A1 = -tr A, A2 = the sum of principal minors, A3 = -det A) and its
// roots: the height root and the pair by a fixed-point split of the cubic (a few steps when the
// height root lies well below the phugoid), else Cardano's (solve_characteristic).
CubicPhugoid cubic_phugoid(const Eigen::Matrix3d& A);
// The CG model of the notes: A1..A3 by the notes' closed forms and the roots by
// solve_characteristic, the same numbers as the CG analysis.
CubicPhugoid cubic_phugoid(const LinearModel& model);

// Partition of the full A into slow s = (V_hat, H, gamma) and fast f = (dalpha, q).
struct SlowFastBlocks {
    Eigen::Matrix3d ss;
    Eigen::Matrix<double, 3, 2> sf;
    Eigen::Matrix<double, 2, 3> fs;
    Eigen::Matrix2d ff;
};
SlowFastBlocks slow_fast_blocks(const Matrix5d& A);
// A_ss - A_sf A_ff^-1 A_fs.
Eigen::Matrix3d schur_complement(const SlowFastBlocks& blocks);

// Quasi-static phugoid: alpha_dot = q_dot = 0 (q = gamma_dot), dalpha eliminated with the pitch
// equation: dalpha_qs = k_V dV_hat + k_H dH. Absent when Cm_alpha = 0 or D_qs = 0.
struct QuasiStatic {
    double D_qs = 0.0;        // 1 - CL_q/(2mu) + Gamma'_alpha tau Cm_q/Cm_alpha
    double k_V = 0.0;         // rad per unit V_hat
    double k_H_per_m = 0.0;   // rad per metre
    CubicPhugoid model;
};
std::optional<QuasiStatic> quasi_static(const FullModel& model, const PitchData& pitch);

// One step of the slow-manifold iteration: L0 = -A_ff^-1 A_fs, L1 = A_ff^-1 (L0 A_qs - A_fs),
// A_qs1 = A_ss + A_sf L1. Absent when A_ff is singular.
std::optional<CubicPhugoid> quasi_static_1(const FullModel& model);

// Phillips (2000) eq. 38 from the trim C_L, C_D and C_Dalpha.
struct Phillips {
    double R_s = 0.0, R_D = 0.0, R_P = 0.0;
    std::optional<Complex> eigenvalue;  // the upper root; absent when the square root's argument <= 0
    std::optional<double> natural_frequency_rad_s, damping_ratio, period_s;
};
Phillips phillips(const Aircraft& aircraft, const PitchData& pitch, const AtmosphereState& atmosphere,
                  const TrimResult& trim, double gravity_mps2);
// lambda = scale (re +- i sqrt(im_squared)) with the ratios R_s, R_D, R_P (the Etkin form's too).
Phillips phillips_from(double R_s, double R_D, double R_P, double scale, double re, double im_squared);

// Lanchester: omega_n = sqrt(2) g/V, period pi sqrt(2) V/g, zeta = C_D/(sqrt(2) C_L) (absent
// without C_D, C_L).
struct Lanchester {
    double natural_frequency_rad_s = 0.0;
    double period_s = 0.0;
    std::optional<double> damping_ratio;
};
Lanchester lanchester(double speed_mps, double gravity_mps2, std::optional<double> CL, std::optional<double> CD);

// One row of the comparison: phugoid omega_n, zeta, period and s1, and (x - x_full)/x_full, absent
// where either value is or x_full = 0.
struct ComparisonRow {
    std::optional<double> natural_frequency_rad_s, damping_ratio, period_s, s1;
    std::optional<double> rel_error_natural_frequency, rel_error_damping_ratio, rel_error_period, rel_error_s1;
};
ComparisonRow comparison_row(const Mode& phugoid, std::optional<double> s1);
ComparisonRow comparison_row(const Phillips& p);
ComparisonRow comparison_row(const Lanchester& l);
// Fills the relative errors of `row` against `full`.
void compare_with(ComparisonRow& row, const ComparisonRow& full);

}  // namespace phugoid
