// phugoid step (core/step): X_ss = -A^-1 B U, the history against the augmented system's matrix
// exponential, and the singular cases.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/step.hpp"
#include "step_support.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

// The augmented system d(X, U)/dt = [A B; 0 0] (X, U): its exponential is the exact history.
Eigen::Vector3d augmented(const phugoid::LinearModel& m, const Eigen::Vector3d& x0, const Eigen::Vector2d& u, double t) {
    Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
    M.topLeftCorner<3, 3>() = m.A();
    M.topRightCorner<3, 2>() = *m.B();
    Eigen::Matrix<double, 5, 1> z;
    z << x0, u;
    return (matrix_exponential(M * t) * z).head<3>();
}

class StepOf : public testing::TestWithParam<StepCase> {};

TEST_P(StepOf, HistoryMatchesTheAugmentedExponential) {
    const Prepared p = prepare(GetParam());
    ASSERT_TRUE(p.analysis.ok());
    std::vector<double> times;
    for (double t = 0.0; t <= 3600.0; t += 11.0) times.push_back(t);
    std::vector<Eigen::Vector3d> exact;
    Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
    for (double t : times) {
        exact.push_back(augmented(*p.analysis.model, GetParam().x0, GetParam().control, t));
        amplitude = amplitude.cwiseMax(exact.back().cwiseAbs());
    }
    for (std::size_t k = 0; k < times.size(); ++k) {
        const Eigen::Vector3d x = phugoid::evaluate(p.step, times[k]);
        for (int i = 0; i < 3; ++i)
            ASSERT_LE(std::abs(x(i) - exact[k](i)), 1e-9 * amplitude(i))
                << "t = " << times[k] << ", variable " << i << ": " << show(x(i)) << " vs " << show(exact[k](i));
    }
}

TEST_P(StepOf, HistoryIsSteadyStatePlusTheExponentialOfTheTransient) {
    // X(t) = X_ss + v t + e^{At} (X0 - X_ss): the analytic modal sum against Eigen's e^{At}.
    const Prepared p = prepare(GetParam());
    const Eigen::Matrix3d A = p.analysis.model->A();
    const Eigen::Vector3d d0 = GetParam().x0 - p.step.steady_state;
    for (double t : {0.0, 5.0, 42.0, 300.0, 1200.0, 5000.0}) {
        const Eigen::Vector3d expected = p.step.steady_state + p.step.rates * t + matrix_exponential(A * t) * d0;
        const Eigen::Vector3d x = phugoid::evaluate(p.step, t);
        const Eigen::Vector3d scale = expected.cwiseAbs().cwiseMax(d0.cwiseAbs()) + Eigen::Vector3d::Constant(1e-12);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(i), expected(i), 1e-9 * scale(i)) << "t = " << t << ", variable " << i;
    }
}

TEST_P(StepOf, SteadyStateAndRatesSolveTheLinearSystem) {
    // Regular A: A X_ss + B U = 0. Singular A: A v = 0 and A X_a + B U = v (the asymptote X_a + v t).
    const Prepared p = prepare(GetParam());
    const phugoid::LinearModel& m = *p.analysis.model;
    const Eigen::Vector3d BU = *m.B() * GetParam().control;
    const Eigen::Vector3d residual = m.A() * p.step.steady_state + BU - p.step.rates;
    EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-12 * BU.cwiseAbs().maxCoeff()) << residual.transpose();
    EXPECT_LE((m.A() * p.step.rates).cwiseAbs().maxCoeff(), 1e-12 * (BU.cwiseAbs().maxCoeff() + 1e-300));
    EXPECT_EQ(p.step.singular, phugoid::characteristic(m).A3 == 0.0);
    EXPECT_EQ(p.step.singular, !p.step.rates.isZero());
}

TEST_P(StepOf, HistoryStartsAtX0AndTendsToTheSteadyState) {
    const Prepared p = prepare(GetParam());
    const Eigen::Vector3d x0 = GetParam().x0;
    const Eigen::Vector3d start = phugoid::evaluate(p.step, 0.0);
    const Eigen::Vector3d scale = p.step.steady_state.cwiseAbs().cwiseMax(x0.cwiseAbs()) + Eigen::Vector3d::Constant(1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(start(i), x0(i), 1e-12 * scale(i)) << i;
    if (p.analysis.modes.stability != phugoid::Stability::stable && !p.step.singular) return;
    // Far out (the transient's slowest mode at e^-30) X(t) - (X_ss + v t) is negligible, except
    // for the ramjet's undamped phugoid (a = 0), which never dies out.
    if (p.analysis.roots.a == 0.0) return;
    const double slowest = p.step.singular ? p.analysis.roots.a : std::max(p.analysis.roots.s1, p.analysis.roots.a);
    const double t = 30.0 / -slowest;
    const Eigen::Vector3d late = phugoid::evaluate(p.step, t) - p.step.rates * t;
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(late(i), p.step.steady_state(i), 1e-9 * (p.step.steady_state.cwiseAbs().maxCoeff() + 1e-3)) << i;
}

INSTANTIATE_TEST_SUITE_P(Cases, StepOf, testing::ValuesIn(step_cases()), step_case_name);

TEST(Step, ThrustStepClimbsToANewHeightAtFivePercentSpeed) {
    // n_rho = 1, n_V = 0 at sea level: U_H = 0, so dV/V_e = U_F/(-U_V) dF = dF/2, and the lift
    // equation gives dH = -dF/rho_H = 0.1/9.60028e-5 m (rho_H from ISO 2533, docs/model.md §1).
    const Prepared p = prepare({"Thrust", mirage(), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()});
    ASSERT_FALSE(p.step.singular);
    EXPECT_REL(p.step.steady_state(0), 0.05, 1e-12);
    EXPECT_REL(p.step.steady_state(1), 0.1 / 9.60028e-5, 1e-5);
    EXPECT_NEAR(p.step.steady_state(2), 0.0, 1e-15);
}

TEST(Step, ConstantDensityGivesASteadyClimbRate) {
    // rho_H = 0: V_hat_ss = -Gamma_F dF/Gamma_V from the gamma equation, gamma_ss from the speed
    // equation, and dH/dt = V_e gamma_ss; the height has no steady value.
    const Prepared p = prepare({"Constant", mirage(), constant_density(), {0.0, 0.1}, Eigen::Vector3d::Zero()});
    ASSERT_TRUE(p.step.singular);
    const phugoid::LinearModel& m = *p.analysis.model;
    const double V_hat = -*m.Gamma_F * 0.1 / m.Gamma_V;
    const double gamma = -(*m.U_F * 0.1 + m.U_V * V_hat) / m.U_gamma;
    EXPECT_REL(p.step.steady_state(0), V_hat, 1e-10);
    EXPECT_REL(p.step.steady_state(2), gamma, 1e-10);
    EXPECT_REL(p.step.rates(1), 200.0 * gamma, 1e-10);
    EXPECT_EQ(p.step.rates(0), 0.0);
    EXPECT_EQ(p.step.settles, (std::array<bool, 3>{true, false, true}));
    EXPECT_EQ(p.step.why_singular, phugoid::NoEquilibrium::constant_density);
}

TEST(Step, RocketDriftsAlongConstantDynamicPressure) {
    // n_V = n_rho = 0: A's null vector is (1, -2/rho_H, 0), the level equilibria at rho V^2 = const.
    const Prepared p = prepare({"Rocket", with_engine(0.0, 0.0), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()});
    ASSERT_TRUE(p.step.singular);
    EXPECT_REL(p.step.rates(1) / p.step.rates(0), -2.0 / -9.60028e-5, 1e-5);
    EXPECT_GT(p.step.rates(1), 0.0);  // more thrust: climbs and speeds up
    EXPECT_EQ(p.step.settles, (std::array<bool, 3>{false, false, true}));
    EXPECT_EQ(p.step.why_singular, phugoid::NoEquilibrium::drift_along_equilibria);
}

}  // namespace
