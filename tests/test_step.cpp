// phugoid step (core/step): X_ss = -A^-1 B U, the history against the augmented system's matrix
// exponential, the settling time and overshoot against a brute-force scan, the singular cases,
// and the nonlinear re-trim against the linear steady state.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "cli/app.hpp"
#include "core/analysis.hpp"
#include "core/step.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

struct StepCase {
    std::string name;
    phugoid::Aircraft aircraft;
    phugoid::Condition condition;
    Eigen::Vector2d control;
    Eigen::Vector3d x0;
};
void PrintTo(const StepCase& c, std::ostream* os) { *os << c.name; }

phugoid::Condition constant_density() {
    phugoid::Condition c = level_flight(0.0, 200.0);
    c.atmosphere = phugoid::AtmosphereModel::constant_density;
    return c;
}

std::vector<StepCase> step_cases() {
    phugoid::Condition hot = level_flight(9000.0, 220.0);
    hot.isa_offset_K = 15.0;
    return {
        {"ThrustSeaLevel", mirage(), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()},
        {"AlphaSeaLevel", mirage(), level_flight(0.0, 200.0), {1.0 * deg, 0.0}, Eigen::Vector3d::Zero()},
        {"BothFromPerturbation", mirage(), level_flight(12000.0, 200.0), {-0.5 * deg, 0.05}, {0.05, 30.0, 0.0}},
        {"TurbofanIsaPlus15", with_engine(-0.5, 1.0), hot, {0.2 * deg, -0.05}, Eigen::Vector3d::Zero()},
        {"ConstantDensityThrust", mirage(), constant_density(), {0.0, 0.1}, Eigen::Vector3d::Zero()},
        {"ConstantDensityAlphaFromPerturbation", mirage(), constant_density(), {0.5 * deg, 0.0}, {0.01, 20.0, 0.0}},
        {"RocketThrust", with_engine(0.0, 0.0), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()},
        {"RamjetAlpha", with_engine(2.0, 1.0), level_flight(9000.0, 200.0), {0.3 * deg, 0.0}, Eigen::Vector3d::Zero()},
    };
}

struct Prepared {
    phugoid::Case c;
    phugoid::Analysis analysis;
    phugoid::StepResponse step;
};

Prepared prepare(const StepCase& sc) {
    Prepared p{aircraft_case(sc.aircraft, sc.condition, {perturbation(sc.x0(0), sc.x0(1), sc.x0(2))}), {}, {}};
    p.analysis = phugoid::analyze(p.c);
    if (p.analysis.ok()) p.step = phugoid::step_response(*p.analysis.model, p.analysis.roots, sc.x0, sc.control);
    return p;
}

// The augmented system d(X, U)/dt = [A B; 0 0] (X, U): its exponential is the exact history.
Eigen::Vector3d augmented(const phugoid::LinearModel& m, const Eigen::Vector3d& x0, const Eigen::Vector2d& u, double t) {
    Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
    M.topLeftCorner<3, 3>() = m.A();
    M.topRightCorner<3, 2>() = *m.B();
    Eigen::Matrix<double, 5, 1> z;
    z << x0, u;
    return ((M * t).exp() * z).head<3>();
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
        const Eigen::Vector3d expected = p.step.steady_state + p.step.rates * t + (A * t).exp() * d0;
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

TEST_P(StepOf, MetricsAgreeWithABruteForceScan) {
    const Prepared p = prepare(GetParam());
    const std::array<phugoid::StepMetrics, 3> m = phugoid::step_metrics(p.step);
    for (std::size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE(testing::Message() << "variable " << i);
        const auto k = static_cast<Eigen::Index>(i);
        if (!p.step.settles[i]) {
            EXPECT_FALSE(m[i].settling_time_s || m[i].overshoot || m[i].peak_value);
            continue;
        }
        // Brute force on a 0.05 s grid over 4 h.
        const double xss = p.step.steady_state(k);
        const double change = xss - GetParam().x0(k);
        double best = -1e300, last_outside = 0.0, largest = 0.0;
        std::vector<double> e;
        for (double t = 0.0; t <= 14400.0; t += 0.05) {
            const double d = phugoid::evaluate(p.step, t)(k) - xss;
            e.push_back(d);
            largest = std::max(largest, std::abs(d));
            best = std::max(best, change > 0.0 ? d : change < 0.0 ? -d : std::abs(d));
        }
        const double reference = change != 0.0 ? std::abs(change) : largest;
        EXPECT_REL(m[i].reference, reference, 1e-5);  // the scan misses a peak by (b 0.025 s)^2/2
        for (std::size_t n = 0; n < e.size(); ++n)
            if (std::abs(e[n]) > 0.05 * reference) last_outside = 0.05 * static_cast<double>(n);
        if (change != 0.0) {
            ASSERT_TRUE(m[i].overshoot.has_value());
            EXPECT_NEAR(*m[i].overshoot, std::max(0.0, best) / reference, 1e-5 * (1.0 + *m[i].overshoot));
        } else {
            EXPECT_FALSE(m[i].overshoot.has_value());
        }
        if (p.analysis.roots.a == 0.0) {  // undamped phugoid: never within 5 %
            EXPECT_FALSE(m[i].settling_time_s.has_value());
            continue;
        }
        ASSERT_TRUE(m[i].settling_time_s.has_value());
        EXPECT_NEAR(*m[i].settling_time_s, last_outside, 0.06);
        EXPECT_TRUE(std::isfinite(*m[i].settling_time_s));
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, StepOf, testing::ValuesIn(step_cases()),
                         [](const testing::TestParamInfo<StepCase>& param_info) { return param_info.param.name; });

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
    EXPECT_NE(p.step.explanation.find("rho_H = 0"), std::string::npos);
}

TEST(Step, RocketDriftsAlongConstantDynamicPressure) {
    // n_V = n_rho = 0: A's null vector is (1, -2/rho_H, 0), the level equilibria at rho V^2 = const.
    const Prepared p = prepare({"Rocket", with_engine(0.0, 0.0), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()});
    ASSERT_TRUE(p.step.singular);
    EXPECT_REL(p.step.rates(1) / p.step.rates(0), -2.0 / -9.60028e-5, 1e-5);
    EXPECT_GT(p.step.rates(1), 0.0);  // more thrust: climbs and speeds up
    EXPECT_EQ(p.step.settles, (std::array<bool, 3>{false, false, true}));
}

TEST(Step, RetrimMatchesTheLinearSteadyStateToFirstOrder) {
    // X_ss(eps U) - retrim(eps U) = O(eps^2): the ratio over each decade of eps is 100.
    for (const Eigen::Vector2d& base : {Eigen::Vector2d(0.0, 0.1), Eigen::Vector2d(1.0 * deg, 0.0), Eigen::Vector2d(-0.5 * deg, 0.05)}) {
        SCOPED_TRACE(testing::Message() << "U = " << base.transpose());
        std::vector<double> difference;
        for (double eps : {1.0, 0.1, 0.01}) {
            const StepCase sc{"Retrim", mirage(), level_flight(0.0, 200.0), eps * base, Eigen::Vector3d::Zero()};
            const Prepared p = prepare(sc);
            const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
            ASSERT_EQ(r.status, phugoid::RetrimStatus::ok) << r.message;
            // Scaled: dV/V_e and g dH/V^2.
            difference.push_back(std::max(std::abs(p.step.steady_state(0) - r.state(0)),
                                          std::abs(p.step.steady_state(1) - r.state(1)) * g0 / (200.0 * 200.0)));
        }
        EXPECT_NEAR(difference[1] / difference[0], 0.01, 0.003) << show(difference[0]) << " " << show(difference[1]);
        EXPECT_NEAR(difference[2] / difference[1], 0.01, 0.0005) << show(difference[1]) << " " << show(difference[2]);
    }
}

TEST(Step, RetrimIsAnEquilibriumOfTheNonlinearEquations) {
    const StepCase sc{"Retrim", mirage(), level_flight(0.0, 200.0), {1.0 * deg, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
    ASSERT_EQ(r.status, phugoid::RetrimStatus::ok) << r.message;
    const Eigen::Vector3d rates = phugoid::nonlinear_rates(mirage(), sc.condition, *p.analysis.trim, r.state, sc.control);
    EXPECT_LT(std::abs(rates(0)) * 200.0 / g0, 1e-12);
    EXPECT_EQ(rates(1), 0.0);
    EXPECT_LT(std::abs(rates(2)) * 200.0 / g0, 1e-12);
    // And the nonlinear history gets there: at 3 h the state is within 0.1 % of the re-trim.
    const std::vector<double> times{0.0, 10800.0};
    const phugoid::Simulation sim = phugoid::simulate(mirage(), sc.condition, *p.analysis.trim, Eigen::Vector3d::Zero(),
                                                      sc.control, times);
    ASSERT_EQ(sim.states.size(), 2u) << sim.message;
    EXPECT_REL(sim.states[1](0), r.state(0), 1e-3);
    EXPECT_REL(sim.states[1](1), r.state(1), 1e-3);
}

TEST(Step, ConstantDensityRetrimIsASteadyClimb) {
    const StepCase sc{"Constant", mirage(), constant_density(), {0.0, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
    ASSERT_EQ(r.status, phugoid::RetrimStatus::ok) << r.message;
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

TEST(Step, RocketHasNoEquilibriumToRetrim) {
    const StepCase sc{"Rocket", with_engine(0.0, 0.0), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(sc.aircraft, sc.condition, *p.analysis.trim, sc.control, p.step);
    EXPECT_EQ(r.status, phugoid::RetrimStatus::no_equilibrium);
    EXPECT_FALSE(r.message.empty());
}

TEST(Step, ImpossibleRetrimIsReportedNotSilent) {
    // Ten times the thrust at 12 km: the equilibrium would be far above the ISA's top.
    const StepCase sc{"Huge", mirage(), level_flight(12000.0, 200.0), {0.0, 9.0}, Eigen::Vector3d::Zero()};
    const Prepared p = prepare(sc);
    const phugoid::Retrim r = phugoid::nonlinear_retrim(mirage(), sc.condition, *p.analysis.trim, sc.control, p.step);
    if (r.status == phugoid::RetrimStatus::ok) {
        const Eigen::Vector3d rates = phugoid::nonlinear_rates(mirage(), sc.condition, *p.analysis.trim, r.state, sc.control);
        EXPECT_LT(rates.cwiseAbs().maxCoeff(), 1e-9);
    } else {
        EXPECT_EQ(r.status, phugoid::RetrimStatus::not_converged);
        EXPECT_NE(r.message.find("did not converge"), std::string::npos);
    }
    EXPECT_TRUE(r.state.allFinite());
}

// ---- the command ----

void expect_all_finite(const nlohmann::json& j, const std::string& path = "") {
    if (j.is_number()) {
        EXPECT_TRUE(std::isfinite(j.get<double>())) << path;
    }
    if (j.is_object())
        for (auto it = j.begin(); it != j.end(); ++it) expect_all_finite(it.value(), path + "." + it.key());
    if (j.is_array())
        for (std::size_t i = 0; i < j.size(); ++i) expect_all_finite(j[i], path + "[" + std::to_string(i) + "]");
}

TEST(StepCommand, JsonHasTheSteadyState) {
    const Result r = run({"step", config("mirage-iii.yaml"), "--dthrust", "0.1", "--nonlinear", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_REL(j["steady_state"]["V_hat"].get<double>(), 0.05, 1e-12);
    EXPECT_REL(j["steady_state"]["H_m"].get<double>(), 0.1 / 9.60028e-5, 1e-5);
    EXPECT_NEAR(j["steady_state"]["gamma_rad"].get<double>(), 0.0, 1e-15);
    EXPECT_EQ(j["nonlinear"]["retrim"]["status"], "ok");
    EXPECT_GT(j["settling_time_s"].get<double>(), 0.0);
    expect_all_finite(j);
}

TEST(StepCommand, SingularCasesHaveRatesAndNoNanOrInfinity) {
    for (const std::vector<std::string>& extra :
         {std::vector<std::string>{"--set", "condition.atmosphere=constant_density"},
          std::vector<std::string>{"--set", "aircraft.engine=rocket"}, std::vector<std::string>{"--set", "aircraft.engine=ramjet"}}) {
        for (const char* format : {"json", "csv", "table"}) {
            std::vector<std::string> args{"step", config("mirage-iii.yaml"), "--dthrust", "0.1", "--dalpha", "0.2 deg",
                                          "--nonlinear", "--format", format};
            args.insert(args.end(), extra.begin(), extra.end());
            const Result r = run(args);
            ASSERT_EQ(r.code, 0) << extra[1] << ": " << r.err;
            for (const char* bad : {"nan", "inf", "NaN", "Inf"})
                EXPECT_EQ(r.out.find(bad), std::string::npos) << extra[1] << " " << format << " contains " << bad;
            if (std::string(format) == "json") {
                const nlohmann::json j = nlohmann::json::parse(r.out);
                EXPECT_TRUE(j["singular"].get<bool>());
                EXPECT_TRUE(j["steady_state"]["H_m"].is_null());
                EXPECT_GT(std::abs(j["steady_rates"]["H_mps"].get<double>()), 0.1);
                expect_all_finite(j);
            }
            if (std::string(format) == "table") {
                EXPECT_NE(r.out.find("No new equilibrium"), std::string::npos);
            }
        }
    }
}

TEST(StepCommand, CsvHasTheInterfaceColumns) {
    const Result r = run({"step", config("mirage-iii.yaml"), "--dalpha", "0.5 deg", "--nonlinear", "--format", "csv",
                          "--t-end", "10 min", "--dt", "1"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.rfind("t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg,dV_hat_nonlinear,dV_mps_nonlinear,dH_m_nonlinear,"
                          "gamma_rad_nonlinear,gamma_deg_nonlinear\n0,0,0,0,0,0,0,0,0,0,0\n",
                          0),
              0u)
        << r.out.substr(0, 300);
}

TEST(StepCommand, BadStepsExitTwo) {
    for (const std::vector<std::string>& bad : {std::vector<std::string>{"--dalpha", "40 deg"},
                                               std::vector<std::string>{"--dalpha", "1 m"},
                                               std::vector<std::string>{"--dthrust", "-1.5"},
                                               std::vector<std::string>{"--perturbation", "3"}}) {
        std::vector<std::string> args{"step", config("mirage-iii.yaml")};
        args.insert(args.end(), bad.begin(), bad.end());
        const Result r = run(args);
        EXPECT_EQ(r.code, 2) << bad[0] << " " << bad[1];
        EXPECT_NE(r.err.find(bad[0]), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty());
    }
    const Result r = run({"step", config("airbus-linear.yaml"), "--dthrust", "0.1"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("U_alpha"), std::string::npos) << r.err;
}

}  // namespace
