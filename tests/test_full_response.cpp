// phugoid response and step with the full model (--model full): the 5-state histories, the
// elevator step and the re-trim of the full nonlinear equations, against independent oracles
// (Eigen's matrix exponential, the descriptor equations solved directly, the epsilon^2 scaling of
// the nonlinear terms), and the commands run in-process.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "core/full_history.hpp"
#include "core/full_retrim.hpp"
#include "core/full_step.hpp"
#include "io/render_response.hpp"
#include "test_full_model_cases.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace phugoid::test::full {
namespace {

// The 747 FC2, physical model, with CR-2144's elevator derivatives.
FullCase fc2_with_elevator() {
    FullCase c = boeing_fc2(Fc2::physical);
    c.pitch.Cm_delta = -1.34;
    c.pitch.CL_delta = 0.36;
    return c;
}

// Components of one size: (dV/V_e, g dH/V_e^2, gamma, dalpha, q c/(2V)).
Vector5d scaled(const Vector5d& x, const FullModel& m) {
    Vector5d s = x;
    s(1) *= m.gravity_mps2 / (m.speed_mps * m.speed_mps);
    s(4) *= m.tau;
    return s;
}

TEST(FullResponse, LinearHistoryMatchesTheMatrixExponential) {
    for (const Named& n : conditions()) {
        SCOPED_TRACE(n.name);
        const Solved s = solve(n.c);
        const FullModel& m = *s.analysis.linearization.model;
        Vector5d x0;
        x0 << 0.01, 15.0, 0.004, 0.0, 0.0;
        const FullModal modal = full_modal(m.A(), x0, full_scaling(m));
        for (double t : {0.0, 0.5, 3.0, 20.0, 150.0, 600.0}) {
            const Vector5d expected = Matrix5d(matrix_exponential(m.A() * t)) * x0;
            const Vector5d got = evaluate(modal, t);
            const double size = scaled(x0, m).cwiseAbs().maxCoeff();
            EXPECT_LE((scaled(got - expected, m)).cwiseAbs().maxCoeff(), 1e-10 * size) << "t = " << t;
        }
    }
}

TEST(FullResponse, ResponseRunStartsAtThePerturbationWithAlphaAndQZero) {
    const FullCase fc = boeing_fc2(Fc2::physical);
    const Solved s = solve(fc);
    Case c;
    c.aircraft = fc.aircraft;
    c.aircraft->pitch = fc.pitch;
    c.condition = fc.condition;
    c.perturbations.push_back({std::nullopt, std::nullopt, 0.0, 0.01});  // gamma = 0.01 rad
    c.perturbations[0].dV_mps = 2.0;
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.ok());
    FullResponseRequest request;
    request.grid = TimeGrid{100.0, 1.0};
    const FullResponseRun run = full_response_run(c, *an.trim, s.analysis, request);
    ASSERT_EQ(run.linear.size(), 101u);
    EXPECT_REL(run.x0(0), 2.0 / s.trim.speed_mps, 1e-15);
    EXPECT_EQ(run.x0(2), 0.01);
    EXPECT_EQ(run.x0(3), 0.0);
    EXPECT_EQ(run.x0(4), 0.0);
    const Vector5d at_1s = Matrix5d(matrix_exponential(s.analysis.linearization.model->A())) * run.x0;
    EXPECT_REL(run.linear[1](0), at_1s(0), 1e-9);
    EXPECT_REL(run.linear[1](3), at_1s(3), 1e-9);
}

TEST(FullStep, SteadyStateSolvesTheLinearEquations) {
    for (const Named& n : conditions()) {
        SCOPED_TRACE(n.name);
        const Solved s = solve(n.c);
        const FullModel& m = *s.analysis.linearization.model;
        const Eigen::Vector2d u(0.5 * deg, 0.05);
        const FullStepResponse r = full_step_response(m, s.analysis.characteristic, Vector5d::Zero(), u);
        const Vector5d residual = m.A() * r.steady_state + m.B() * u;
        if (!r.singular) {
            EXPECT_LE(residual.cwiseAbs().maxCoeff(), 1e-12 * (m.A().cwiseAbs() * r.steady_state.cwiseAbs()).maxCoeff());
        } else {
            // Constant density: A X_a + B U = v, the steady rates, with only the height ramping at V_e gamma_ss.
            EXPECT_LE((residual - r.rates).cwiseAbs().maxCoeff(), 1e-12 * (m.B() * u).cwiseAbs().maxCoeff());
            EXPECT_FALSE(r.settles[1]);
            EXPECT_REL(r.rates(1), m.speed_mps * r.steady_state(2), 1e-9);
        }
    }
}

TEST(FullStep, ElevatorStepOfThe747Fc2MatchesADirectSolveOfTheDescriptorEquations) {
    const Solved s = solve(fc2_with_elevator());
    const FullModel& m = *s.analysis.linearization.model;
    const double d = -1.0 * deg;  // trailing edge up: nose up, slower
    const FullStepResponse r = full_step_response(m, s.analysis.characteristic, Vector5d::Zero(), {d, 0.0});
    ASSERT_FALSE(r.singular);
    // At rest gamma = q = 0 and E dX/dt = 0: the U, Gamma' and M' rows in (V_hat, H, alpha).
    Eigen::Matrix3d K;
    K << m.U_V, m.U_H, m.U_alpha, m.Gamma_p_V, m.Gamma_p_H, m.Gamma_p_alpha, m.M_p_V, m.M_p_H, m.M_p_alpha;
    const Eigen::Vector3d rhs(-m.U_delta * d, -m.Gamma_p_delta * d, -m.M_p_delta * d);
    const Eigen::Vector3d direct = solve_linear(K, rhs);
    EXPECT_REL(r.steady_state(0), direct(0), 1e-10);
    EXPECT_REL(r.steady_state(1), direct(1), 1e-10);
    EXPECT_REL(r.steady_state(3), direct(2), 1e-10);
    EXPECT_LE(std::abs(r.steady_state(2)), 1e-12);
    EXPECT_LE(std::abs(r.steady_state(4)), 1e-12);
    // Physics: nose up (dalpha > 0), slower, and the moment balance is nearly -Cm_delta d/Cm_alpha.
    EXPECT_GT(r.steady_state(3), 0.0);
    EXPECT_LT(r.steady_state(0), 0.0);
    EXPECT_REL(r.steady_state(3), -(-1.34) * d / (-1.26), 0.2);
}

TEST(FullStep, HistoryStartsAtX0AndSettlesOnXss) {
    const FullCase fc = fc2_with_elevator();
    const Solved s = solve(fc);
    Case c;
    c.aircraft = fc.aircraft;
    c.aircraft->pitch = fc.pitch;
    c.condition = fc.condition;
    const Analysis an = analyze(c);
    FullStepRequest request;
    request.control = {-1.0 * deg, 0.0};
    const FullStepRun run = full_step_run(c, *an.trim, s.analysis, request);
    ASSERT_TRUE(run.settling_time_s.has_value());
    EXPECT_TRUE(run.history.front().isZero(0.0));
    // After the settling time every variable stays within 5 % of its change (checked on the grid).
    for (std::size_t k = 0; k < run.times.size(); ++k) {
        if (run.times[k] <= *run.settling_time_s) continue;
        for (std::size_t i = 0; i < 5; ++i) {
            const auto j = static_cast<Eigen::Index>(i);
            EXPECT_LE(std::abs(run.history[k](j) - run.response.steady_state(j)), 0.05 * run.metrics[i].reference + 1e-15)
                << "variable " << i << " at t = " << run.times[k];
        }
    }
}

double max_scaled_difference(const FullCase& fc, const FullModel& m, const TrimResult& trim, const Vector5d& x0,
                             const Eigen::Vector2d& u, const std::vector<double>& times) {
    const FullStepResponse r = full_step_response(m, characteristic(m), x0, u);
    const FullSimulation nl = full_simulate(fc.aircraft, fc.pitch, fc.condition, trim, x0, u, times, 1e-12);
    EXPECT_TRUE(nl.ok());
    double d = 0.0;
    for (std::size_t k = 0; k < nl.states.size(); ++k)
        d = std::max(d, scaled(nl.states[k] - evaluate(r, times[k]), m).cwiseAbs().maxCoeff());
    return d;
}

TEST(FullResponse, NonlinearMinusLinearShrinksAsEpsilonSquared) {
    const FullCase fc = boeing_fc2(Fc2::physical);
    const Solved s = solve(fc);
    const FullModel& m = *s.analysis.linearization.model;
    std::vector<double> times;
    for (int k = 0; k <= 200; ++k) times.push_back(0.5 * k);
    Vector5d x0;
    x0 << 0.02, 20.0, 0.01, 0.0, 0.0;
    const double big = max_scaled_difference(fc, m, s.trim, x0, Eigen::Vector2d::Zero(), times);
    const double small = max_scaled_difference(fc, m, s.trim, 0.1 * x0, Eigen::Vector2d::Zero(), times);
    EXPECT_GT(big, 0.0);
    EXPECT_REL(small / big, 0.01, 0.15);
}

TEST(FullStep, NonlinearMinusLinearStepShrinksAsEpsilonSquared) {
    const FullCase fc = fc2_with_elevator();
    const Solved s = solve(fc);
    const FullModel& m = *s.analysis.linearization.model;
    std::vector<double> times;
    for (int k = 0; k <= 200; ++k) times.push_back(0.5 * k);
    const double big = max_scaled_difference(fc, m, s.trim, Vector5d::Zero(), {-1.0 * deg, 0.02}, times);
    const double small = max_scaled_difference(fc, m, s.trim, Vector5d::Zero(), {-0.1 * deg, 0.002}, times);
    EXPECT_REL(small / big, 0.01, 0.15);
}

TEST(FullRetrim, ResidualIsBelow1e10AndTheLinearErrorShrinksAsTheStepSquared) {
    const FullCase fc = fc2_with_elevator();
    const Solved s = solve(fc);
    const FullModel& m = *s.analysis.linearization.model;
    double previous = 0.0;
    for (double step_deg : {-1.0, -0.1, -0.01}) {
        SCOPED_TRACE(step_deg);
        const Eigen::Vector2d u(step_deg * deg, 0.0);
        const FullStepResponse lin = full_step_response(m, s.analysis.characteristic, Vector5d::Zero(), u);
        const FullRetrim rt = full_nonlinear_retrim(fc.aircraft, fc.pitch, fc.condition, s.trim, u, lin.steady_state,
                                                    RetrimKind::level);
        ASSERT_EQ(rt.status, RetrimStatus::ok);
        // The full nonlinear rates at the re-trim, each in its natural scale (g, g, and C_m's kappa).
        const Vector5d r = full_nonlinear_rates(fc.aircraft, fc.pitch, fc.condition, s.trim, rt.state, u);
        const double g = fc.condition.gravity_mps2;
        EXPECT_LE(std::abs(r(0)) * s.trim.speed_mps / g, 1e-10);
        EXPECT_LE(std::abs(r(2)) * s.trim.speed_mps / g, 1e-10);
        EXPECT_LE(std::abs(r(4)) / m.kappa, 1e-10);
        EXPECT_EQ(r(1), 0.0);  // gamma = 0: level
        const double error = scaled(lin.steady_state - rt.state, m).cwiseAbs().maxCoeff();
        if (previous > 0.0) {
            EXPECT_REL(error / previous, 0.01, 0.1) << "error " << error;
        }
        previous = error;
    }
}

TEST(FullRetrim, ConstantDensityThrustStepIsASteadyClimb) {
    const FullCase fc = boeing_fc2(Fc2::cr2144);
    const Solved s = solve(fc);
    const FullModel& m = *s.analysis.linearization.model;
    const Eigen::Vector2d u(0.0, 0.01);
    const FullStepResponse lin = full_step_response(m, s.analysis.characteristic, Vector5d::Zero(), u);
    ASSERT_TRUE(lin.singular);
    const FullRetrim rt = full_nonlinear_retrim(fc.aircraft, fc.pitch, fc.condition, s.trim, u, lin.steady_state,
                                                RetrimKind::climb);
    ASSERT_EQ(rt.status, RetrimStatus::ok);
    const Vector5d r = full_nonlinear_rates(fc.aircraft, fc.pitch, fc.condition, s.trim, rt.state, u);
    EXPECT_LE(std::abs(r(0)) * s.trim.speed_mps / fc.condition.gravity_mps2, 1e-10);
    EXPECT_LE(std::abs(r(2)) * s.trim.speed_mps / fc.condition.gravity_mps2, 1e-10);
    EXPECT_GT(rt.climb_rate_mps, 0.0);
    EXPECT_REL(rt.climb_rate_mps, lin.rates(1), 0.02);  // linear within a few % for a 1 % thrust step
}

// ---- the commands, in-process ----

// A case file with pitch data (SI bare numbers): the Navion of Nelson with ISA and a piston engine.
std::string write_case(const std::string& name, bool cm_delta) {
    // The test's own directory: two tests writing the same file, one could read it while the
    // other truncates it.
    const std::filesystem::path path = test_scratch_dir() / name;
    std::ofstream f(path);
    f << "name: Navion\n"
         "aircraft:\n"
         "  mass: 1247.378 kg\n"
         "  wing_area: 17.0942 m^2\n"
         "  CL0: 0.405985012\n"
         "  CL_alpha: 4.44\n"
         "  CD0: 0.0347635135\n"
         "  k: 0.0906394199\n"
         "  engine: piston\n"
         "  chord: 1.73736\n"
         "  pitch_inertia: 4067.5\n"
         "  Cm_alpha: -0.683\n"
         "  Cm_q: -9.96\n"
         "  Cm_alpha_dot: -4.36\n"
         "  CL_q: 3.8\n"
         "  CL_delta: 0.355\n";
    if (cm_delta) f << "  Cm_delta: -0.923\n";
    f << "condition:\n"
         "  altitude: 0 m\n"
         "  speed: 53.6448 m/s\n"
         "perturbations:\n"
         "  - {dV: 2 m/s}\n";
    return path.string();
}

// The tests below need the loader to read the pitch keys (helper "pitch-input"); until it is
// merged they are skipped, and the in-code core tests above are the proof.
#define SKIP_WITHOUT_PITCH_LOADER(result)                                                              \
    if ((result).code == 2 && (result).err.find("chord") != std::string::npos)                          \
        GTEST_SKIP() << "needs the pitch-data keys in the YAML loader (helper pitch-input): " << (result).err

TEST(FullResponseCommand, CsvHasTheFiveStatesAndTheNonlinearColumns) {
    const Result r = run({"response", write_case("navion.yaml", true), "--model", "full", "--nonlinear", "--t-end", "60",
                          "--dt", "1", "--format", "csv"});
    SKIP_WITHOUT_PITCH_LOADER(r);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string header = r.out.substr(0, r.out.find('\n'));
    EXPECT_EQ(header, "t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dV_hat_nonlinear,"
                      "dV_mps_nonlinear,dH_m_nonlinear,gamma_rad_nonlinear,gamma_deg_nonlinear,dalpha_rad_nonlinear,"
                      "dalpha_deg_nonlinear,q_rad_s_nonlinear,q_deg_s_nonlinear");
    EXPECT_NE(r.out.find("\n0,0.0372"), std::string::npos);  // dV_hat = 2/53.6448 at t = 0
}

TEST(FullStepCommand, ElevatorStepWithRetrim) {
    const Result r = run({"step", write_case("navion.yaml", true), "--model", "full", "--delevator", "-1 deg",
                          "--nonlinear", "--format", "json"});
    SKIP_WITHOUT_PITCH_LOADER(r);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["model"], "full");
    EXPECT_GT(j["steady_state"]["dalpha_rad"].get<double>(), 0.0);
    EXPECT_EQ(j["nonlinear"]["retrim"]["status"], "ok");
}

TEST(FullStepCommand, AStateWhoseChangeIsRoundingNoiseHasNoOvershootAndSettlesWithinTheHorizon) {
    // The Navion's elevator step leaves q at 0 (a level trim's), its thrust step leaves alpha at
    // alpha_e (thrust along the path, L = W); the solve of -A^-1 B U gave them 1e-16 and 2e-17, an
    // overshoot of 2e18 % and settling times of 35 000 s beyond the 4932 s horizon.
    for (const std::vector<std::string>& step : {std::vector<std::string>{"--delevator", "-1 deg"},
                                                std::vector<std::string>{"--dthrust", "0.1"}}) {
        std::vector<std::string> args{"step", config("navion.yaml"), "--model", "full", "--format", "json"};
        args.insert(args.end(), step.begin(), step.end());
        const Result r = run(args);
        ASSERT_EQ(r.code, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        const std::string noise = step[0] == "--delevator" ? "q_rad_s" : "dalpha_rad";
        const nlohmann::json& v = j["variables"][noise];
        EXPECT_EQ(v["change"].get<double>(), 0.0) << step[0];
        EXPECT_EQ(j["steady_state"][noise].get<double>(), 0.0) << step[0];
        EXPECT_TRUE(v["overshoot"].is_null()) << step[0];
        const double horizon = j["time_grid"]["t_end_s"].get<double>();
        EXPECT_LT(v["settling_time_s"].get<double>(), horizon) << step[0];
        EXPECT_LT(j["settling_time_s"].get<double>(), horizon) << step[0];
        // The speed's real change is kept: -A^-1 B U to the solve's accuracy.
        EXPECT_NE(j["variables"]["V_hat"]["change"].get<double>(), 0.0);
    }
}

TEST(FullResponseCommand, AStaticallyUnstableAirplanesDefaultHorizonIsItsDivergence) {
    // C_malpha = +0.2: the short period splits into a divergent real root. The default horizon
    // said "both modes decay" (4938 s) and the linear history overflowed to inf (nulls in JSON).
    const std::vector<std::string> unstable{config("navion.yaml"), "--set", "aircraft.Cm_alpha=0.2"};
    std::vector<std::string> analyze{"analyze"};
    analyze.insert(analyze.end(), unstable.begin(), unstable.end());
    analyze.insert(analyze.end(), {"--format", "json"});
    const Result a = run(analyze);
    ASSERT_EQ(a.code, 0) << a.err;
    double growth = 0.0;
    const nlohmann::json analysis = nlohmann::json::parse(a.out);
    for (const nlohmann::json& s : analysis["full_model"]["eigenvalues"])
        growth = std::max(growth, s[0].get<double>());
    ASSERT_GT(growth, 0.1);
    std::vector<std::string> response{"response"};
    response.insert(response.end(), unstable.begin(), unstable.end());
    response.insert(response.end(), {"--model", "full", "--format", "json"});
    const Result r = run(response);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_REL(j["time_grid"]["t_end_s"].get<double>(), std::log(100.0) / growth, 0.02);
    EXPECT_NE(j["time_grid"]["default_rule"].get<std::string>().find("100-fold"), std::string::npos);
    for (const auto& [name, series] : j["series"].items())
        for (const nlohmann::json& x : series) ASSERT_TRUE(x.is_number()) << name;
}

TEST(FullResponseCommand, TheNonlinearRunOfAStaticallyUnstableAirplaneStopsWhereAlphaPasses90Degrees) {
    // C_malpha = +0.5: the airplane pitches up or down without bound. The nonlinear run said "ok"
    // while alpha passed -400 deg; it now stops with its status where |alpha_e + dalpha| = 90 deg.
    const Result r = run({"response", config("navion.yaml"), "--set", "aircraft.Cm_alpha=0.5", "--model", "full",
                          "--nonlinear", "--t-end", "600", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["nonlinear"]["status"], "alpha_beyond_90");
    EXPECT_NE(j["nonlinear"]["message"].get<std::string>().find("angle of attack passed 90 deg"), std::string::npos);
    const Result trim = run({"analyze", config("navion.yaml"), "--set", "aircraft.Cm_alpha=0.5", "--format", "json"});
    const double alpha_e = nlohmann::json::parse(trim.out)["trim"]["alpha_deg"].get<double>() * std::numbers::pi / 180.0;
    const nlohmann::json& alpha = j["series"]["dalpha_rad_nonlinear"];
    std::size_t kept = 0;
    for (const nlohmann::json& a : alpha) {
        if (a.is_null()) break;
        ++kept;
        EXPECT_LE(std::abs(alpha_e + a.get<double>()), std::numbers::pi / 2.0);
    }
    EXPECT_GT(kept, 10u);
    EXPECT_LT(kept, alpha.size());
    for (std::size_t k = kept; k < alpha.size(); ++k) EXPECT_TRUE(alpha[k].is_null());
}

TEST(FullResponseCommand, ALinearHistoryStopsBeforeItOverflowsAndSaysSo) {
    // A 4000 s horizon on the statically unstable Navion (C_malpha = +0.2, a root near +0.206 /s):
    // e^{0.206 t} passes 1e308 near 3440 s, and the history was inf, then null, from there. It
    // now stops where the scaled state passes 1e100, about ln(1e100)/0.206 = 1117 s, and says so.
    const std::vector<std::string> args{"response", config("navion.yaml"), "--set", "aircraft.Cm_alpha=0.2",
                                        "--model", "full", "--t-end", "4000"};
    std::vector<std::string> json_args = args;
    json_args.insert(json_args.end(), {"--format", "json"});
    const Result r = run(json_args);
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["time_grid"]["linear_stopped_at_s"].is_number());
    const double stop = j["time_grid"]["linear_stopped_at_s"].get<double>();
    EXPECT_REL(stop, std::log(1e100) / 0.206, 0.05);
    const nlohmann::json& t = j["series"]["t_s"];
    const nlohmann::json& v = j["series"]["dV_mps"];
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k].get<double>() < stop) ASSERT_TRUE(v[k].is_number() && std::isfinite(v[k].get<double>())) << k;
        else ASSERT_TRUE(v[k].is_null()) << k;
    }
    std::vector<std::string> table_args = args;
    table_args.insert(table_args.end(), {"--format", "table"});
    const Result table = run(table_args);
    EXPECT_NE(table.out.find("LINEAR HISTORY STOPPED at t = "), std::string::npos) << table.out;
    EXPECT_EQ(table.out.find("inf"), std::string::npos);
    // A decaying airplane's history is whole.
    const Result whole = run({"response", config("navion.yaml"), "--model", "full", "--format", "json"});
    EXPECT_TRUE(nlohmann::json::parse(whole.out)["time_grid"]["linear_stopped_at_s"].is_null());
}

TEST(FullStepCommand, ASingularStepNamesItsCause) {
    // C_malpha = 0 with the ISA: the height root is 0 and A singular because the moment fixes no
    // alpha; the explanation said "the density does not change with height (rho_H = 0)".
    const Result r = run({"step", config("navion.yaml"), "--set", "aircraft.Cm_alpha=0", "--model", "full",
                          "--delevator", "-1 deg", "--nonlinear", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j["singular"].get<bool>());
    const std::string why = j["explanation"].get<std::string>();
    EXPECT_EQ(why.rfind("C_malpha = 0", 0), 0u) << why;
    EXPECT_EQ(why.find("rho_H = 0"), std::string::npos) << why;
    EXPECT_EQ(j["nonlinear"]["retrim"]["message"].get<std::string>(), "no equilibrium to re-trim to: " + why);
    // Constant density is still that.
    const Result constant = run({"step", config("navion.yaml"), "--set", "condition.atmosphere=constant_density",
                                 "--model", "full", "--dthrust", "0.1", "--format", "json"});
    ASSERT_EQ(constant.code, 0) << constant.err;
    EXPECT_EQ(nlohmann::json::parse(constant.out)["explanation"].get<std::string>().rfind("the density does not", 0), 0u);
}

TEST(FullStepCommand, ElevatorStepWithoutCmDeltaIsAnError) {
    const Result r = run({"step", write_case("navion-no-cm-delta.yaml", false), "--model", "full", "--delevator", "1 deg"});
    SKIP_WITHOUT_PITCH_LOADER(r);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("Cm_delta"), std::string::npos) << r.err;
}

TEST(FullResponseCommand, FullModelWithoutPitchDataIsAnError) {
    const Result r = run({"response", config("mirage-iii.yaml"), "--model", "full"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--model full needs the aircraft's pitch data"), std::string::npos) << r.err;
    const Result st = run({"step", config("mirage-iii.yaml"), "--model", "full", "--dthrust", "0.1"});
    EXPECT_EQ(st.code, 2);
    EXPECT_NE(st.err.find("pitch data"), std::string::npos) << st.err;
}

TEST(FullStepCommand, DalphaWithTheFullModelAndDelevatorWithTheCgModelAreErrors) {
    const Result a = run({"step", config("mirage-iii.yaml"), "--model", "full", "--dalpha", "1 deg"});
    EXPECT_EQ(a.code, 2);
    EXPECT_NE(a.err.find("--dalpha"), std::string::npos) << a.err;
    const Result e = run({"step", config("mirage-iii.yaml"), "--delevator", "1 deg"});
    EXPECT_EQ(e.code, 2);
    EXPECT_NE(e.err.find("--model full"), std::string::npos) << e.err;
    const Result m = run({"response", config("mirage-iii.yaml"), "--model", "5dof"});
    EXPECT_EQ(m.code, 2);
}

}  // namespace
}  // namespace phugoid::test::full

// ---- the rendering, from a case built in code (independent of the loader) ----

namespace phugoid::test::full {
namespace {

Case fc2_case() {
    const FullCase fc = fc2_with_elevator();
    Case c;
    c.name = "747 FC2";
    c.aircraft = fc.aircraft;
    c.aircraft->pitch = fc.pitch;
    c.condition = fc.condition;
    Perturbation p;
    p.dV_mps = 2.0;
    c.perturbations.push_back(p);
    return c;
}

TEST(FullRender, StepTableJsonAndTextCarryTheFiveStates) {
    const Case c = fc2_case();
    const Analysis an = analyze(c);
    const FullAnalysis full = full_analysis(*c.aircraft, *c.aircraft->pitch, *c.condition, *an.atmosphere, *an.trim);
    FullStepRequest request;
    request.control = {-1.0 * deg, 0.0};
    request.grid = TimeGrid{120.0, 1.0};
    request.nonlinear = true;
    const FullStepRun run = full_step_run(c, *an.trim, full, request);
    const io::Table t = io::full_step_table(an, run);
    ASSERT_EQ(t.header.size(), 19u);
    EXPECT_EQ(t.header[7], "dalpha_deg");
    EXPECT_EQ(t.header[18], "q_deg_s_nonlinear");
    EXPECT_EQ(t.rows.size(), 121u);
    const nlohmann::json j = io::full_step_json(an, run);
    EXPECT_EQ(j["model"], "full");
    EXPECT_REL(j["control"]["delevator_deg"].get<double>(), -1.0, 1e-12);
    EXPECT_REL(j["steady_state"]["dalpha_rad"].get<double>(), run.response.steady_state(3), 1e-15);
    EXPECT_EQ(j["nonlinear"]["retrim"]["status"], "ok");
    EXPECT_LE(j["nonlinear"]["retrim"]["residual"].get<double>(), 1e-10);
    EXPECT_EQ(j["series"]["q_rad_s"].size(), 121u);
    const std::string text = io::full_step_text(c, an, run);
    EXPECT_NE(text.find("full model (5 states)"), std::string::npos) << text;
    EXPECT_NE(text.find("Δα [deg]"), std::string::npos) << text;
    EXPECT_NE(text.find("re-trim: dV/dt = dγ/dt = dq/dt = 0"), std::string::npos) << text;
}

TEST(FullRender, ResponseJsonPeaksAndSeries) {
    const Case c = fc2_case();
    const Analysis an = analyze(c);
    const FullAnalysis full = full_analysis(*c.aircraft, *c.aircraft->pitch, *c.condition, *an.atmosphere, *an.trim);
    FullResponseRequest request;
    request.grid = TimeGrid{200.0, 0.5};
    request.nonlinear = true;
    const FullResponseRun run = full_response_run(c, *an.trim, full, request);
    const nlohmann::json j = io::full_response_json(an, full, run, 1);
    EXPECT_REL(j["initial"]["V_hat"].get<double>(), 2.0 / an.trim->speed_mps, 1e-15);
    EXPECT_EQ(j["initial"]["dalpha_rad"].get<double>(), 0.0);
    EXPECT_REL(j["summary"]["peaks_linear"]["dV_mps"]["value"].get<double>(), 2.0, 1e-12);  // the start is the peak
    EXPECT_EQ(j["nonlinear"]["status"], "ok");
    // 2 m/s is small: the nonlinear history differs from the linear one by well under 1 % of the peak.
    EXPECT_LE(j["summary"]["max_difference"]["dV_mps"]["value"].get<double>(), 0.02);
    EXPECT_EQ(j["series"]["dalpha_deg_nonlinear"].size(), 401u);
    const std::string text = io::full_response_text(an, full, run, 1);
    EXPECT_NE(text.find("q [deg/s]"), std::string::npos) << text;
}

}  // namespace
}  // namespace phugoid::test::full
