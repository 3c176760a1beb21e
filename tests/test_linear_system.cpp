// The linear-system core (core/linear_system.hpp), on systems whose answers are known exactly: the
// stability rule's tolerance, the modal free response against the matrix exponential for every size
// the models use, and the step's new equilibrium, regular and singular, with its rounding-noise rule.

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/full_modes.hpp"
#include "core/linear_system.hpp"
#include "core/modes.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

TEST(LinearSystem, NeutralToleranceIs64UlpOfTheSpectralRadius) {
    const std::array<Complex, 3> roots{Complex(-0.5, 0.0), Complex(-0.1, 2.0), Complex(-0.1, -2.0)};
    const double radius = std::sqrt(0.01 + 4.0);
    EXPECT_EQ(neutral_tolerance(roots), 64.0 * std::numeric_limits<double>::epsilon() * radius);
}

template <int N>
void expect_modal_matches_exponential(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, 1>& x0) {
    const Modal<N> m = modal<N>(A, x0, Eigen::Matrix<double, N, 1>::Ones());
    ASSERT_FALSE(m.ill_conditioned);
    for (const double t : {0.0, 0.7, 3.0, 25.0}) {
        const Eigen::Matrix<double, N, 1> exact = Eigen::Matrix<double, N, N>(matrix_exponential(A * t)) * x0;
        const Eigen::Matrix<double, N, 1> got = evaluate(m, t);
        for (int i = 0; i < N; ++i) EXPECT_NEAR(got(i), exact(i), 1e-12 * (1.0 + exact.cwiseAbs().maxCoeff())) << t;
    }
}

TEST(LinearSystem, ModalFreeResponseIsTheMatrixExponentialForThreeFourAndFiveStates) {
    Eigen::Matrix3d A3;
    A3 << -0.02, 0.0, -0.05, 0.0, 0.0, 200.0, 0.1, -5e-6, 0.0;  // the notes' Mirage, rounded
    expect_modal_matches_exponential<3>(A3, Eigen::Vector3d(0.01, 0.0, 0.0));
    Eigen::Matrix4d A4;
    A4 << -0.007, 0.014, 0.0, -9.8, -0.09, -0.32, 236.0, 0.0, 0.0004, -0.001, -0.43, 0.0, 0.0, 0.0, 1.0, 0.0;
    expect_modal_matches_exponential<4>(A4, Eigen::Vector4d(1.0, 0.5, 0.0, 0.0));
    Eigen::Matrix<double, 5, 5> A5 = Eigen::Matrix<double, 5, 5>::Zero();
    A5.diagonal() << -0.1, -0.2, -0.3, -1.0, -2.0;
    A5(0, 1) = 0.5;
    A5(3, 4) = 3.0;
    A5(4, 3) = -3.0;
    expect_modal_matches_exponential<5>(A5, Eigen::Matrix<double, 5, 1>::Ones());
}

TEST(LinearSystem, RegularStepGoesToMinusAInverseBU) {
    LinearSystem<3, 1> s;
    s.A = -Eigen::Matrix3d::Identity();
    s.B << 1.0, 2.0, -4.0;
    const Equilibrium<3> e = step_equilibrium(s, Eigen::Matrix<double, 1, 1>(0.5), Eigen::Vector3d(0.0, 0.0, 0.0), false);
    EXPECT_FALSE(e.singular);
    EXPECT_EQ(e.steady_state, Eigen::Vector3d(0.5, 1.0, -2.0));
    EXPECT_EQ(e.rates, Eigen::Vector3d::Zero());
}

TEST(LinearSystem, AChangeBelowTheNoiseShareOfTheLargestScaledChangeIsNone) {
    // x_ss = B u exactly; the second change is 1e-12 of the first once scaled (rounding noise by the
    // rule), the third 1e-6 (a real change, kept).
    LinearSystem<3, 1> s;
    s.A = -Eigen::Matrix3d::Identity();
    s.scale << 1.0, 1e-3, 10.0;
    s.B << 1.0, 1e-9, 1e-7;
    const Eigen::Vector3d x0(0.0, 0.0, 0.0);
    const Equilibrium<3> e = step_equilibrium(s, Eigen::Matrix<double, 1, 1>(1.0), x0, false);
    EXPECT_EQ(e.steady_state(0), 1.0);
    EXPECT_EQ(e.steady_state(1), 0.0);  // X0's: 1e-9 scaled by 1e-3 is 1e-12 of the first change
    EXPECT_EQ(e.steady_state(2), 1e-7);
}

template <int N>
void expect_singular_step() {
    // A has the zero root along state 1 (a height that nothing depends on): that state ramps at the
    // rate (B U)_1, the others settle where A X = -B U with state 1 left at X0's value.
    using State = Eigen::Matrix<double, N, 1>;
    LinearSystem<N, 1> s;
    s.A = Eigen::Matrix<double, N, N>::Zero();
    for (int i = 0; i < N; ++i) s.A(i, i) = i == 1 ? 0.0 : -(1.0 + i);
    s.B = State::Ones();
    State x0 = State::Zero();
    x0(1) = 3.0;
    const Equilibrium<N> e = step_equilibrium(s, Eigen::Matrix<double, 1, 1>(2.0), x0, true);
    EXPECT_TRUE(e.singular);
    for (int i = 0; i < N; ++i) {
        EXPECT_EQ(e.settles[static_cast<std::size_t>(i)], i != 1) << i;
        if (i == 1) {
            EXPECT_NEAR(e.rates(i), 2.0, 1e-14);
            EXPECT_NEAR(e.steady_state(i), 3.0, 1e-14);
        } else {
            EXPECT_EQ(e.rates(i), 0.0);
            EXPECT_NEAR(e.steady_state(i), 2.0 / (1.0 + i), 1e-14) << i;
        }
    }
}

TEST(LinearSystem, SingularStepRampsAlongTheNullVectorForThreeAndFiveStates) {
    expect_singular_step<3>();  // the cross-product null vector
    expect_singular_step<5>();  // the SVD's
}

}  // namespace
}  // namespace phugoid::test

namespace phugoid::test {
namespace {

// A real part of rounding size beside roots of size 1 is neutral everywhere: the damp table, a
// mode, the height root and the CG model's characteristics say the same. The full model's modes
// and the damp table compared with zero exactly and gave a time to double of 1e17 s.
TEST(StabilityRule, ARootOfRoundingSizeIsNeutralInEveryTableAlike) {
    const double noise = 1e-17;  // below 64 eps of the spectral radius 2 (2.8e-14)
    const std::vector<RootDamping> d = root_damping(std::vector<Complex>{{noise, 0.0}, {-1.0, 2.0}, {-1.0, -2.0}});
    EXPECT_FALSE(d[0].time_to_double_s);
    EXPECT_FALSE(d[0].time_to_half_s);
    EXPECT_FALSE(d[0].time_constant_s);
    EXPECT_TRUE(d[1].time_to_half_s);

    const std::vector<Complex> roots{{-2.0, 0.0}, {noise, 0.3}, {noise, -0.3}, {-noise, 0.0}, {-3.0, 0.0}};
    const FullModes m = classify_modes(roots);
    ASSERT_TRUE(m.height);
    EXPECT_TRUE(m.height->neutral);
    EXPECT_FALSE(m.height->time_to_half_s);
    EXPECT_EQ(m.phugoid.kind, ModeKind::oscillatory);
    EXPECT_FALSE(m.phugoid.time_to_double_s);
    EXPECT_FALSE(m.phugoid.time_to_half_s);
    // A real growth is kept: 1e-6 is far above the tolerance.
    const Mode growing = make_mode(Complex(1e-6, 0.3), Complex(1e-6, -0.3), neutral_tolerance(roots));
    EXPECT_REL(growing.time_to_double_s, std::log(2.0) / 1e-6, 1e-15);

    // The CG model's rule: the same tolerance, 64 ulp of the spectral radius.
    Roots cg;
    cg.s1 = -noise;
    cg.a = noise;
    cg.b = 0.3;
    EXPECT_EQ(characterize(cg).stability, Stability::neutral);
    EXPECT_EQ(neutral_tolerance(cg), neutral_tolerance(cg.eigenvalues()));
}

}  // namespace
}  // namespace phugoid::test
