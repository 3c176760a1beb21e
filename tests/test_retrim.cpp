// The nonlinear re-trim (core/retrim): an equilibrium of the nonlinear equations, the linear
// steady state to first order, the steady climb at constant density, and the failures.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "core/linear_model.hpp"
#include "core/retrim.hpp"
#include "core/simulate.hpp"
#include "core/step.hpp"
#include "io/outcome_text.hpp"
#include "step_support.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

TEST(Retrim, MatchesTheLinearSteadyStateToFirstOrder) {
    // X_ss(eps U) - retrim(eps U) = O(eps^2): the ratio over each decade of eps is 100.
    for (const Eigen::Vector2d& base : {Eigen::Vector2d(0.0, 0.1), Eigen::Vector2d(1.0 * deg, 0.0), Eigen::Vector2d(-0.5 * deg, 0.05)}) {
        SCOPED_TRACE(testing::Message() << "U = " << base.transpose());
        std::vector<double> difference;
        for (double eps : {1.0, 0.1, 0.01}) {
            const StepCase sc{"Retrim", mirage(), level_flight(0.0, 200.0), eps * base, Eigen::Vector3d::Zero()};
            const Prepared p = prepare(sc);
            const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
            ASSERT_EQ(r.status, phugoid::RetrimStatus::ok);
            // Scaled: dV/V_e and g dH/V^2.
            difference.push_back(std::max(std::abs(p.step.steady_state(0) - r.state(0)),
                                          std::abs(p.step.steady_state(1) - r.state(1)) * g0 / (200.0 * 200.0)));
        }
        EXPECT_NEAR(difference[1] / difference[0], 0.01, 0.003) << show(difference[0]) << " " << show(difference[1]);
        EXPECT_NEAR(difference[2] / difference[1], 0.01, 0.0005) << show(difference[1]) << " " << show(difference[2]);
    }
}

TEST(Retrim, IsAnEquilibriumOfTheNonlinearEquations) {
    const StepCase sc{"Retrim", mirage(), level_flight(0.0, 200.0), {1.0 * deg, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
    ASSERT_EQ(r.status, phugoid::RetrimStatus::ok);
    const Eigen::Vector3d rates = phugoid::nonlinear_rates(mirage(), sc.condition, *p.analysis.trim, r.state, sc.control);
    EXPECT_LT(std::abs(rates(0)) * 200.0 / g0, 1e-12);
    EXPECT_EQ(rates(1), 0.0);
    EXPECT_LT(std::abs(rates(2)) * 200.0 / g0, 1e-12);
    // And the nonlinear history gets there: at 3 h the state is within 0.1 % of the re-trim.
    const std::vector<double> times{0.0, 10800.0};
    const phugoid::Simulation sim = phugoid::simulate(mirage(), sc.condition, *p.analysis.trim, Eigen::Vector3d::Zero(),
                                                      sc.control, times);
    ASSERT_EQ(sim.states.size(), 2u) << sim.stopped_at_s;
    EXPECT_REL(sim.states[1](0), r.state(0), 1e-3);
    EXPECT_REL(sim.states[1](1), r.state(1), 1e-3);
}

TEST(Retrim, ConstantDensityIsASteadyClimb) {
    const StepCase sc{"Constant", mirage(), constant_density(), {0.0, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
    ASSERT_EQ(r.status, phugoid::RetrimStatus::ok);
    EXPECT_TRUE(r.climb);
    // Steady climb: excess thrust balances m g sin(gamma) (eq. 1a with dV/dt = 0), at the re-trim
    // speed, with thrust 1.1 F_e (n_V = 0, constant density) and C_L at alpha_e; to first order
    // gamma = (dF/F_e)/E' = 0.1/4.65770.
    const double V = 200.0 * (1.0 + r.state(0)), alpha = 2.12221 * deg;
    const double CL = alpha * 180.0 / (26.0 * pi), CD = 0.015 + 0.4 * CL * CL;
    const double sin_gamma = (1.1 * 15591.2 * std::cos(alpha) - 0.5 * 1.225 * V * V * 36.0 * CD) / (7400.0 * g0);
    EXPECT_REL(r.state(2), std::asin(sin_gamma), 2e-5);
    EXPECT_REL(r.state(2), 0.1 / 4.65770, 0.02);
    EXPECT_REL(r.climb_rate_mps, 200.0 * (1.0 + r.state(0)) * std::sin(r.state(2)), 1e-12);
}

TEST(Retrim, FromTheTrimAsGuessIsAnEquilibriumToo) {
    // The Newton solve of retrim.hpp started at the old trim (guess 0) instead of the linear X_ss.
    const StepCase sc{"Retrim", mirage(), level_flight(0.0, 200.0), {1.0 * deg, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control,
                                                        Eigen::Vector3d::Zero(), phugoid::RetrimKind::level);
    ASSERT_EQ(r.status, phugoid::RetrimStatus::ok);
    EXPECT_FALSE(r.climb);
    EXPECT_EQ(r.state(2), 0.0);
    const Eigen::Vector3d rates = phugoid::nonlinear_rates(mirage(), sc.condition, *p.analysis.trim, r.state, sc.control);
    EXPECT_LT(std::abs(rates(0)) * 200.0 / g0, 1e-11);
    EXPECT_LT(std::abs(rates(2)) * 200.0 / g0, 1e-11);
}

TEST(Retrim, RocketHasNoEquilibriumToRetrim) {
    const StepCase sc{"Rocket", with_engine(0.0, 0.0), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(sc.aircraft, sc.condition, *p.analysis.trim, sc.control, p.step);
    EXPECT_EQ(r.status, phugoid::RetrimStatus::no_equilibrium);
    EXPECT_EQ(p.step.why_singular, phugoid::NoEquilibrium::drift_along_equilibria);  // the reason, worded by io
}

TEST(Retrim, ImpossibleRetrimIsReportedNotSilent) {
    // Ten times the thrust at 12 km: the equilibrium would be far above the ISA's top.
    const StepCase sc{"Huge", mirage(), level_flight(12000.0, 200.0), {0.0, 9.0}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
    if (r.status == phugoid::RetrimStatus::ok) {
        const Eigen::Vector3d rates = phugoid::nonlinear_rates(mirage(), sc.condition, *p.analysis.trim, r.state, sc.control);
        EXPECT_LT(rates.cwiseAbs().maxCoeff(), 1e-9);
    } else {
        EXPECT_EQ(r.status, phugoid::RetrimStatus::not_converged);
        const std::string text = phugoid::io::retrim_failure_text(r.status, r.residual, r.iterations, true, false);
        EXPECT_NE(text.find("did not converge"), std::string::npos) << text;
    }
    EXPECT_TRUE(r.state.allFinite());
}

TEST(Retrim, OutcomeIsOkUpTo1e11AndOtherwiseSaysTheResidualInItsUnit) {
    using phugoid::RetrimStatus;
    EXPECT_EQ(phugoid::retrim_status(1e-11), RetrimStatus::ok);
    EXPECT_EQ(phugoid::retrim_status(2.5e-10), RetrimStatus::not_converged);
    EXPECT_EQ(phugoid::io::retrim_failure_text(RetrimStatus::ok, 1e-11, 5, true, false), "");
    const std::string in_g = phugoid::io::retrim_failure_text(RetrimStatus::not_converged, 2.5e-10, 7, true, false);
    EXPECT_NE(in_g.find("(residual 2.5e-10 g after 7 iterations)"), std::string::npos) << in_g;
    const std::string mixed = phugoid::io::retrim_failure_text(RetrimStatus::not_converged, 3e-9, 60, false, false);
    EXPECT_NE(mixed.find("(residual 3e-09 after 60 iterations)"), std::string::npos) << mixed;
}

}  // namespace
