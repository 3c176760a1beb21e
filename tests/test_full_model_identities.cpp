// Identities of the full longitudinal model at many conditions (ISA and constant density, Mach
// input, ISA offsets, the stratosphere, Mach derivatives on and off, elevator data): the frozen-alpha
// rows are the CG model's A, B; A and B are the central differences of the nonlinear equations;
// E^-1 A' = A; the quasi-static A is the Schur complement; c5 = -det A; the quintic is det(sI - A);
// the Etkin form equals the physical one.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/etkin.hpp"
#include "core/full_analysis.hpp"
#include "core/full_nonlinear.hpp"
#include "linear_algebra.hpp"
#include "test_full_model_cases.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;
using namespace phugoid::test::full;

// |X(i,j) - Y(i,j)| x_j <= tol max_k |Y(i,k)| x_k: each entry against its row's scale.
void expect_rows_near(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y, const Eigen::VectorXd& x, double tol,
                      const std::string& what) {
    for (Eigen::Index i = 0; i < Y.rows(); ++i) {
        double row = 0.0;
        for (Eigen::Index k = 0; k < Y.cols(); ++k) row = std::max(row, std::abs(Y(i, k)) * x(k));
        for (Eigen::Index j = 0; j < Y.cols(); ++j)
            EXPECT_LE(std::abs(X(i, j) - Y(i, j)) * x(j), tol * row)
                << what << "(" << i << "," << j << "): " << show(X(i, j)) << " vs " << show(Y(i, j));
    }
}

class FullModelAt : public testing::TestWithParam<Named> {};

TEST_P(FullModelAt, FrozenAlphaRowsAreTheCgModel) {
    // Without the Mach lift and drag, rows and columns (V_hat, H, gamma) of (E, A') are I and A_CG,
    // [A'(1:3, alpha) | B'(1:3, F)] = B_CG, exactly.
    FullCase c = GetParam().c;
    c.pitch.CL_M = c.pitch.CD_M = 0.0;
    const Solved s = solve(c);
    const FullModel& f = *s.analysis.linearization.model;
    const Eigen::Matrix3d A_cg = s.analysis.cg_linear.A();
    const Eigen::Matrix<double, 3, 2> B_cg = *s.analysis.cg_linear.B();
    const Matrix5d Ap = f.A_prime(), E = f.E();
    const Matrix52d Bp = f.B_prime();
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            EXPECT_EQ(Ap(i, j), A_cg(i, j)) << i << "," << j;
            EXPECT_EQ(E(i, j), i == j ? 1.0 : 0.0) << i << "," << j;
        }
        EXPECT_EQ(Ap(i, fs_alpha), B_cg(i, 0)) << i;
        EXPECT_EQ(Bp(i, fc_F), B_cg(i, 1)) << i;
    }
    if (c.pitch.CL_alpha_dot == 0.0) {  // then the explicit A too
        const Matrix5d A = f.A();
        const Matrix52d B = f.B();
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) EXPECT_EQ(A(i, j), A_cg(i, j)) << i << "," << j;
            EXPECT_EQ(A(i, fs_alpha), B_cg(i, 0)) << i;
            EXPECT_EQ(B(i, fc_F), B_cg(i, 1)) << i;
        }
    }
}

TEST_P(FullModelAt, ExplicitFormSolvesTheDescriptorForm) {
    const Solved s = solve(GetParam().c);
    const FullModel& f = *s.analysis.linearization.model;
    const Eigen::Matrix<double, 7, 1> x = scales(f);
    expect_rows_near(solve_linear(f.E(), f.A_prime()), f.A(), x.head<5>(), 1e-14, "E^-1 A'");
    expect_rows_near(solve_linear(f.E(), f.B_prime()), f.B(), x.tail<2>(), 1e-14, "E^-1 B'");
    EXPECT_REL(determinant(f.E()), f.D, 1e-15);
}

TEST_P(FullModelAt, JacobianIsTheCentralDifferenceOfTheNonlinearEquations) {
    const FullCase& c = GetParam().c;
    const Solved s = solve(c);
    const FullModel& f = *s.analysis.linearization.model;
    const Eigen::Matrix<double, 7, 1> x = scales(f);
    Eigen::Matrix<double, 5, 7> fd;
    for (int j = 0; j < 7; ++j) {
        const double h = 1e-5 * x(j);
        Vector5d xp = Vector5d::Zero(), xm = Vector5d::Zero();
        Eigen::Vector2d up = Eigen::Vector2d::Zero(), um = Eigen::Vector2d::Zero();
        if (j < 5) {
            xp(j) = h;
            xm(j) = -h;
        } else {
            up(j - 5) = h;
            um(j - 5) = -h;
        }
        fd.col(j) = (full_nonlinear_rates(c.aircraft, c.pitch, c.condition, s.trim, xp, up) -
                     full_nonlinear_rates(c.aircraft, c.pitch, c.condition, s.trim, xm, um)) / (2.0 * h);
    }
    Eigen::Matrix<double, 5, 7> AB;
    AB << f.A(), f.B();
    expect_rows_near(fd, AB, x, 1e-7, "finite difference");
    // The trim is an equilibrium of the nonlinear equations.
    const Vector5d r0 = full_nonlinear_rates(c.aircraft, c.pitch, c.condition, s.trim, Vector5d::Zero(),
                                             Eigen::Vector2d::Zero());
    EXPECT_LE(r0.cwiseAbs().maxCoeff(), 1e-12);
}

TEST_P(FullModelAt, QuasiStaticIsTheSchurComplement) {
    const Solved s = solve(GetParam().c);
    const FullModel& f = *s.analysis.linearization.model;
    ASSERT_TRUE(s.analysis.quasi_static);
    const Eigen::Matrix3d schur = schur_complement(slow_fast_blocks(f.A()));
    expect_rows_near(s.analysis.quasi_static->model.A, schur, scales(f).head<3>(), 1e-12, "A_qs");
}

TEST_P(FullModelAt, QuinticIsTheCharacteristicPolynomialOfA) {
    const Solved s = solve(GetParam().c);
    const FullModel& f = *s.analysis.linearization.model;
    const Quintic& q = s.analysis.characteristic;
    const Matrix5d A = f.A();
    EXPECT_REL(q.c[0], -(f.U_V + f.Alpha_alpha + f.M_q), 1e-13);
    // det(sI - A) at points around the roots' scale, by LU in complex arithmetic.
    for (const Complex z : {Complex(0.3, 0.1), Complex(-1.0, 2.0), Complex(0.05, -0.02), Complex(3.0, 0.0)}) {
        const Eigen::Matrix<Complex, 5, 5> M = z * Eigen::Matrix<Complex, 5, 5>::Identity() - A.cast<Complex>();
        const Complex det = determinant_complex(M);
        Complex p = 1.0;
        double size = 1.0;
        for (double ci : q.c) {
            p = p * z + ci;
            size = size * std::abs(z) + std::abs(ci);
        }
        EXPECT_LE(std::abs(p - det), 1e-12 * size) << z;
    }
    const bool constant_density = GetParam().c.condition.atmosphere == AtmosphereModel::constant_density;
    if (constant_density) {
        EXPECT_EQ(q.c[4], 0.0);
        ASSERT_TRUE(s.analysis.modes.height);
        EXPECT_EQ(s.analysis.modes.height->eigenvalue, 0.0);
    } else {
        EXPECT_REL(q.c[4], -determinant(A), 1e-9);
        if (GetParam().c.pitch.CL_M == 0.0 && GetParam().c.pitch.CD_M == 0.0 && GetParam().c.pitch.Cm_M == 0.0) {
            EXPECT_REL(q.c[4], -(f.kappa * GetParam().c.pitch.Cm_alpha / f.D) * s.analysis.cg.characteristic.A3, 1e-12);
        }
    }
}

TEST_P(FullModelAt, RootsAreTheEigenvaluesOfA) {
    const Solved s = solve(GetParam().c);
    // On A with the height scaled by g/V^2 (a similarity), where every entry is of the size of a rate.
    const FullModel& f = *s.analysis.linearization.model;
    Matrix5d A = f.A();
    const double h = f.gravity_mps2 / (f.speed_mps * f.speed_mps);
    A.row(fs_H) *= h;
    A.col(fs_H) /= h;
    const Eigen::VectorXcd ev = eigenvalues(A);
    const auto& ours = s.analysis.eigenvalues;
    const double largest = ev.cwiseAbs().maxCoeff();
    for (int i = 0; i < 5; ++i) {
        const Complex e = ev(i);
        double nearest = 1e300;
        for (const Complex& r : ours) nearest = std::min(nearest, std::abs(r - e));
        EXPECT_LE(nearest, 1e-9 * std::max(std::abs(e), 1e-3 * largest)) << e;
    }
    // Deflation and the companion matrix agree.
    const auto companion = quintic_roots_companion(s.analysis.characteristic);
    for (const Complex& r : ours) {
        double nearest = 1e300;
        for (const Complex& e : companion) nearest = std::min(nearest, std::abs(r - e));
        EXPECT_LE(nearest, 1e-9 * std::max(std::abs(r), 1e-3 * largest)) << r;
    }
}

TEST_P(FullModelAt, FirstOrderQuasiStaticIsOneSlowManifoldStep) {
    // L1 satisfies L1 = A_ff^-1 (L0 (A_ss + A_sf L0) - A_fs); iterating it converges to the full
    // model's phugoid and height roots.
    const Solved s = solve(GetParam().c);
    const SlowFastBlocks b = slow_fast_blocks(s.analysis.linearization.model->A());
    const Eigen::Matrix2d ff_inv = b.ff.inverse();
    Eigen::Matrix<double, 2, 3> L = -ff_inv * b.fs;
    L = ff_inv * (L * (b.ss + b.sf * L) - b.fs);
    ASSERT_TRUE(s.analysis.quasi_static_1);
    expect_rows_near(s.analysis.quasi_static_1->A, b.ss + b.sf * L, scales(*s.analysis.linearization.model).head<3>(),
                     1e-13, "A_qs1");
    for (int k = 0; k < 200; ++k) L = ff_inv * (L * (b.ss + b.sf * L) - b.fs);
    const CubicPhugoid converged = cubic_phugoid(Eigen::Matrix3d(b.ss + b.sf * L));
    const FullModes& m = s.analysis.modes;
    EXPECT_REL(converged.phugoid.natural_frequency_rad_s, *m.phugoid.natural_frequency_rad_s, 1e-9);
    EXPECT_REL(converged.phugoid.damping_ratio, *m.phugoid.damping_ratio, 1e-7);
    EXPECT_NEAR(converged.height.eigenvalue, m.height->eigenvalue, 1e-9 * std::abs(m.height->eigenvalue) + 1e-15);
}

TEST_P(FullModelAt, ReducedCubicRootsAreCardanos) {
    // The fixed-point split of the reduced cubics gives the roots of solve_characteristic.
    const Solved s = solve(GetParam().c);
    ASSERT_TRUE(s.analysis.quasi_static && s.analysis.quasi_static_1);
    for (const CubicPhugoid* p : {&s.analysis.quasi_static->model, &*s.analysis.quasi_static_1}) {
        const Roots cardano = solve_characteristic(p->characteristic);
        ASSERT_EQ(p->roots.kind, cardano.kind);
        EXPECT_NEAR(p->roots.s1, cardano.s1, 1e-12 * std::abs(cardano.s1) + 1e-300);
        EXPECT_REL(p->roots.a, cardano.a, 1e-11);
        EXPECT_REL(p->roots.b, cardano.b, 1e-12);
    }
}

TEST_P(FullModelAt, QuasiStaticIsTheCgModelWithoutPitchDampingAndMachTerms) {
    FullCase c = GetParam().c;
    c.pitch.Cm_M = c.pitch.Cm_q = c.pitch.CL_q = c.pitch.CL_M = c.pitch.CD_M = 0.0;
    const Solved s = solve(c);
    ASSERT_TRUE(s.analysis.quasi_static);
    EXPECT_EQ(s.analysis.quasi_static->D_qs, 1.0);
    const Eigen::Matrix3d A_cg = s.analysis.cg_linear.A();
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_EQ(s.analysis.quasi_static->model.A(i, j), A_cg(i, j)) << i << "," << j;
}

INSTANTIATE_TEST_SUITE_P(Conditions, FullModelAt, testing::ValuesIn(conditions()),
                         [](const testing::TestParamInfo<Named>& param) { return param.param.name; });

// Awkward spectra: modes that are not well separated (Cm_alpha near 0), a statically unstable
// aircraft (a real short period with one root > 0), a heavily damped pitch (two real roots): the
// roots are still A's eigenvalues, classified by the written rules.
class FullModelHardCase : public testing::TestWithParam<Named> {};

TEST_P(FullModelHardCase, RootsAreTheEigenvaluesOfA) {
    const Solved s = solve(GetParam().c);
    const FullModel& f = *s.analysis.linearization.model;
    Matrix5d A = f.A();
    const double h = f.gravity_mps2 / (f.speed_mps * f.speed_mps);
    A.row(fs_H) *= h;
    A.col(fs_H) /= h;
    const Eigen::VectorXcd ev = eigenvalues(A);
    const double largest = ev.cwiseAbs().maxCoeff();
    for (int i = 0; i < 5; ++i) {
        const Complex e = ev(i);
        double nearest = 1e300;
        for (const Complex& r : s.analysis.eigenvalues) nearest = std::min(nearest, std::abs(r - e));
        EXPECT_LE(nearest, 1e-8 * std::max(std::abs(e), 1e-3 * largest)) << e;
    }
    const FullModes& m = s.analysis.modes;
    ASSERT_TRUE(m.height);
    EXPECT_GE(m.short_period.characteristic_frequency_rad_s, m.phugoid.characteristic_frequency_rad_s);
    EXPECT_FALSE(m.conventional && m.mode_separation < 3.0);
}

std::vector<Named> hard_cases() {
    FullCase neutral = navion(Navion::physical);
    neutral.pitch.Cm_alpha = -0.002;
    neutral.pitch.Cm_q = -0.3;
    neutral.pitch.Cm_alpha_dot = 0.0;
    FullCase unstable = navion(Navion::physical);
    unstable.pitch.Cm_alpha = 0.05;
    FullCase damped = boeing_fc2(Fc2::physical);
    damped.pitch.Cm_q = -400.0;
    return {{"NearlyNeutralStaticStability", neutral}, {"StaticallyUnstable", unstable}, {"OverdampedPitch", damped}};
}
INSTANTIATE_TEST_SUITE_P(Cases, FullModelHardCase, testing::ValuesIn(hard_cases()),
                         [](const testing::TestParamInfo<Named>& param) { return param.param.name; });

TEST(FullModelRoots, QuarticWithoutSeparatedFactorsFallsBackToFerrari) {
    // (s^2 + s + 1)(s^2 + 0.9 s + 1.1): two pairs of nearly equal modulus, which the split cannot
    // separate; and (s - 1)(s + 1)(s - 2)(s + 2) with equal moduli.
    const std::array<double, 4> c{1.9, 1.0 + 1.1 + 0.9, 1.1 + 0.9, 1.1};
    const std::array<Complex, 4> r = quartic_roots(c);
    const std::array<Complex, 4> expected{Complex(-0.5, std::sqrt(0.75)), Complex(-0.5, -std::sqrt(0.75)),
                                          Complex(-0.45, std::sqrt(1.1 - 0.2025)), Complex(-0.45, -std::sqrt(1.1 - 0.2025))};
    for (const Complex& e : expected) {
        double nearest = 1e300;
        for (const Complex& x : r) nearest = std::min(nearest, std::abs(x - e));
        EXPECT_LE(nearest, 1e-12) << e;
    }
    const std::array<Complex, 4> reals = quartic_roots({0.0, -5.0, 0.0, 4.0});
    for (const double e : {-2.0, -1.0, 1.0, 2.0}) {
        double nearest = 1e300;
        for (const Complex& x : reals) nearest = std::min(nearest, std::abs(x - e));
        EXPECT_LE(nearest, 1e-13) << e;
    }
    for (const Complex& x : reals) EXPECT_EQ(x.imag(), 0.0);
}

// The physical form with thrust along V, L = W, constant density and n_V = 0, and the Etkin inputs
// Cx_u = -2C_D - M CD_M, Cx_alpha = C_L - C_Dalpha, Cz_u = -M CL_M, Cz_alpha = -(CL_alpha + C_D),
// Cz_q = -CL_q, Cz_alpha_dot = -CL_alpha_dot, Cm_u = M Cm_M: the same four roots, quasi_static,
// quasi_static_1 and (without Mach terms) Phillips.
FullCase thrust_along_velocity(FullCase c, double alpha_rad) {
    const double V = *c.condition.speed_mps;
    const double rho = atmosphere_at(c.condition).density_kg_m3;
    const double weight_coefficient = c.aircraft.mass_kg * g0 / (0.5 * rho * V * V * c.aircraft.wing_area_m2);
    c.aircraft.CL0 = weight_coefficient - c.aircraft.CL_alpha_per_rad * alpha_rad;
    c.aircraft.thrust_angle_rad = -alpha_rad;
    c.aircraft.engine = Engine{0.0, 0.0, "rocket"};
    c.condition.atmosphere = AtmosphereModel::constant_density;
    return c;
}

StabilityDerivatives etkin_inputs(const FullCase& c, const Solved& s) {
    const TrimResult& t = s.trim;
    const double M = s.analysis.trim.mach;
    StabilityDerivatives d;
    d.mass_kg = c.aircraft.mass_kg;
    d.wing_area_m2 = c.aircraft.wing_area_m2;
    d.chord_m = c.pitch.chord_m;
    d.pitch_inertia_kg_m2 = c.pitch.pitch_inertia_kg_m2;
    d.speed_mps = t.speed_mps;
    d.density_kg_m3 = s.atmosphere.density_kg_m3;
    d.gravity_mps2 = g0;
    d.Cx_u = -2.0 * t.CD - M * c.pitch.CD_M;
    d.Cx_alpha = t.CL - t.CD_alpha_per_rad;
    d.Cz_u = -M * c.pitch.CL_M;
    d.Cz_alpha = -(c.aircraft.CL_alpha_per_rad + t.CD);
    d.Cz_q = -c.pitch.CL_q;
    d.Cz_alpha_dot = -c.pitch.CL_alpha_dot;
    d.Cm_u = M * c.pitch.Cm_M;
    d.Cm_alpha = c.pitch.Cm_alpha;
    d.Cm_q = c.pitch.Cm_q;
    d.Cm_alpha_dot = c.pitch.Cm_alpha_dot;
    return d;
}

void expect_same_mode(const Mode& a, const Mode& b, double tol) {
    EXPECT_REL(a.natural_frequency_rad_s, *b.natural_frequency_rad_s, tol);
    EXPECT_REL(a.damping_ratio, *b.damping_ratio, tol);
}

class EtkinEquivalence : public testing::TestWithParam<Named> {};

TEST_P(EtkinEquivalence, SameRootsAndReducedModelsAsThePhysicalForm) {
    const FullCase& c = GetParam().c;
    const Solved s = solve(c);
    EXPECT_NEAR(std::tan(s.trim.alpha_rad + c.aircraft.thrust_angle_rad), 0.0, 1e-12);
    const EtkinAnalysis e = etkin_analysis(etkin_inputs(c, s));
    ASSERT_TRUE(e.ok());
    const double tol = 1e-9;
    expect_same_mode(e.modes.phugoid, s.analysis.modes.phugoid, tol);
    expect_same_mode(e.modes.short_period, s.analysis.modes.short_period, tol);
    ASSERT_TRUE(e.quasi_static && s.analysis.quasi_static);
    expect_same_mode(e.quasi_static->phugoid, s.analysis.quasi_static->model.phugoid, tol);
    EXPECT_EQ(s.analysis.quasi_static->model.height.eigenvalue, 0.0);
    ASSERT_TRUE(e.quasi_static_1 && s.analysis.quasi_static_1);
    expect_same_mode(e.quasi_static_1->phugoid, s.analysis.quasi_static_1->phugoid, tol);
    if (c.pitch.CL_M == 0.0 && c.pitch.CD_M == 0.0 && c.pitch.Cm_M == 0.0) {
        EXPECT_REL(e.phillips.natural_frequency_rad_s, *s.analysis.phillips.natural_frequency_rad_s, tol);
        EXPECT_REL(e.phillips.damping_ratio, *s.analysis.phillips.damping_ratio, tol);
    }
}

std::vector<Named> equivalence_cases() {
    FullCase navion_c = navion(Navion::consistent_trim);
    navion_c.pitch.CL_q = 3.8;
    navion_c.pitch.CL_alpha_dot = 1.2;
    FullCase fc2 = boeing_fc2(Fc2::cr2144);
    FullCase fc2_static = fc2;
    fc2_static.pitch.CL_M = fc2_static.pitch.CD_M = fc2_static.pitch.Cm_M = 0.0;
    return {{"NavionConsistentTrim", thrust_along_velocity(navion(Navion::consistent_trim), 0.0)},
            {"NavionWithRateLift", thrust_along_velocity(navion_c, 1.0 * deg)},
            {"Fc2WithMachTerms", thrust_along_velocity(fc2, 5.7 * deg)},
            {"Fc2WithoutMachTerms", thrust_along_velocity(fc2_static, 5.7 * deg)}};
}
INSTANTIATE_TEST_SUITE_P(Cases, EtkinEquivalence, testing::ValuesIn(equivalence_cases()),
                         [](const testing::TestParamInfo<Named>& param) { return param.param.name; });

}  // namespace
