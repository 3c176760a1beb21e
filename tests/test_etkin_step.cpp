// The step of Etkin & Reid's form (phugoid step --model etkin): its B against the full model's in the
// cases both can express and against the published 747 numbers, the new equilibrium against an
// independent solve of -A^-1 B U and against the form's nondimensional static equations, and the
// command's outputs, refusals and key checks.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/etkin.hpp"
#include "core/four_state_step.hpp"
#include "core/full_step.hpp"
#include "linear_algebra.hpp"
#include "test_full_model_cases.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;
using namespace phugoid::test::full;

using Matrix42d = Eigen::Matrix<double, 4, 2>;

// The physical form with thrust along V, L = W, constant density and a rocket (thrust independent
// of speed and height), as in the Etkin equivalence of test_full_model_identities.cpp, with elevator
// data: the two models describe the same airplane.
FullCase same_airplane(FullCase c, double alpha_rad) {
    const double V = *c.condition.speed_mps;
    const double rho = atmosphere_at(c.condition).density_kg_m3;
    const double weight_coefficient = c.aircraft.mass_kg * g0 / (0.5 * rho * V * V * c.aircraft.wing_area_m2);
    c.aircraft.CL0 = weight_coefficient - c.aircraft.CL_alpha_per_rad * alpha_rad;
    c.aircraft.thrust_angle_rad = -alpha_rad;
    c.aircraft.engine = Engine{0.0, 0.0, "rocket"};
    c.condition.atmosphere = AtmosphereModel::constant_density;
    c.pitch.CL_M = c.pitch.CD_M = c.pitch.Cm_M = 0.0;
    return c;
}

// Its stability derivatives in Etkin & Reid's stability axes (x along the trim velocity): C_X = -C_D,
// C_Z = -C_L at alpha_0 = 0, so Cx_delta_e = -dC_D/ddelta_e = -2 k C_L CL_delta, Cz_delta_e =
// -CL_delta; the thrust lies along x, so Cx_delta_p = T_e/(q S) = C_D (T_e = D_e), and no Z or M.
StabilityDerivatives etkin_of(const FullCase& c, const Solved& s) {
    const TrimResult& t = s.trim;
    StabilityDerivatives d;
    d.mass_kg = c.aircraft.mass_kg;
    d.wing_area_m2 = c.aircraft.wing_area_m2;
    d.chord_m = c.pitch.chord_m;
    d.pitch_inertia_kg_m2 = c.pitch.pitch_inertia_kg_m2;
    d.speed_mps = t.speed_mps;
    d.density_kg_m3 = s.atmosphere.density_kg_m3;
    d.gravity_mps2 = g0;
    d.Cx_u = -2.0 * t.CD;
    d.Cx_alpha = t.CL - t.CD_alpha_per_rad;
    d.Cz_u = 0.0;
    d.Cz_alpha = -(c.aircraft.CL_alpha_per_rad + t.CD);
    d.Cz_q = -c.pitch.CL_q;
    d.Cz_alpha_dot = -c.pitch.CL_alpha_dot;
    d.Cm_u = 0.0;
    d.Cm_alpha = c.pitch.Cm_alpha;
    d.Cm_q = c.pitch.Cm_q;
    d.Cm_alpha_dot = c.pitch.Cm_alpha_dot;
    d.Cx_delta_e = -2.0 * c.aircraft.k * t.CL * c.pitch.CL_delta;
    d.Cz_delta_e = -c.pitch.CL_delta;
    d.Cm_delta_e = *c.pitch.Cm_delta;
    d.Cx_delta_p = t.CD;
    d.Cz_delta_p = 0.0;
    d.Cm_delta_p = 0.0;
    return d;
}

std::vector<Named> same_airplanes() {
    FullCase navion_rate = navion(Navion::consistent_trim);
    navion_rate.pitch.CL_q = 3.8;
    navion_rate.pitch.CL_alpha_dot = 1.2;  // w_dot couples the elevator's Z into M (M_wdot Z_delta/m')
    FullCase fc2 = boeing_fc2(Fc2::cr2144);
    fc2.pitch.CL_delta = 0.36;
    fc2.pitch.Cm_delta = -1.40;
    return {{"Navion", same_airplane(navion(Navion::consistent_trim), 0.0)},
            {"NavionWithRateLift", same_airplane(navion_rate, 1.0 * deg)},
            {"Boeing747PowerApproach", same_airplane(fc2, 5.7 * deg)}};
}

class EtkinControlMatrix : public testing::TestWithParam<Named> {};

TEST_P(EtkinControlMatrix, IsTheFullModelsBInTheFormsStates) {
    // x_etkin = (du, dalpha, q, dtheta) = (u0 V_hat, alpha, q, gamma + alpha): B_etkin = T B_full with
    // rows u0 (V_hat), (alpha), (q) and (gamma) + (alpha) = 0.
    const FullCase& c = GetParam().c;
    const Solved s = solve(c);
    ASSERT_NEAR(std::tan(s.trim.alpha_rad + c.aircraft.thrust_angle_rad), 0.0, 1e-12);
    const EtkinAnalysis e = etkin_analysis(etkin_of(c, s));
    ASSERT_TRUE(e.ok());
    const Matrix52d Bf = s.analysis.linearization.model->B();
    const double u0 = s.trim.speed_mps;
    Matrix42d expected;
    for (int j = 0; j < 2; ++j) {
        expected(0, j) = u0 * Bf(fs_V, j);
        expected(1, j) = Bf(fs_alpha, j);
        expected(2, j) = Bf(fs_q, j);
        expected(3, j) = Bf(fs_gamma, j) + Bf(fs_alpha, j);
    }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 2; ++j) {
            const double size = expected.col(j).cwiseAbs().maxCoeff();
            EXPECT_NEAR(e.B_alpha(i, j), expected(i, j), 1e-12 * size) << i << "," << j;
        }
    EXPECT_NE(e.B_alpha(s4_q, u4_elevator), 0.0);
    EXPECT_NE(e.B_alpha(s4_speed, u4_throttle), 0.0);
}

TEST_P(EtkinControlMatrix, StepSettlesWhereTheFullModelsDoes) {
    // At constant density the full model's height ramps (a steady climb) while V, gamma, alpha and q
    // settle: the Etkin form, which has no height, settles at the same values.
    const FullCase& c = GetParam().c;
    const Solved s = solve(c);
    const StabilityDerivatives d = etkin_of(c, s);
    const EtkinAnalysis e = etkin_analysis(d);
    const Eigen::Vector2d u(-1.0 * deg, 0.1);
    const FullStepResponse f = full_step_response(*s.analysis.linearization.model, s.analysis.characteristic,
                                                  Vector5d::Zero(), u);
    ASSERT_TRUE(f.singular);
    ASSERT_FALSE(f.settles[fs_H]);
    const FourStateStep k = four_state_step(etkin_form(d, e), Vector4d::Zero(), u);
    ASSERT_FALSE(k.singular);
    const double u0 = s.trim.speed_mps;
    EXPECT_REL(k.steady_state(s4_speed), u0 * f.steady_state(fs_V), 1e-9);
    EXPECT_REL(k.steady_state(s4_alpha), f.steady_state(fs_alpha), 1e-9);
    EXPECT_REL(k.steady_state(s4_theta) - k.steady_state(s4_alpha), f.steady_state(fs_gamma), 1e-9);
    EXPECT_EQ(k.steady_state(s4_q), 0.0);
    EXPECT_REL(u0 * (k.steady_state(s4_theta) - k.steady_state(s4_alpha)), f.rates(fs_H), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Cases, EtkinControlMatrix, testing::ValuesIn(same_airplanes()),
                         [](const testing::TestParamInfo<Named>& param) { return param.param.name; });

StabilityDerivatives etkin_747_with_controls() {
    StabilityDerivatives d = etkin_747();
    d.Cx_delta_e = -3.818e-6;
    d.Cz_delta_e = -0.3648;
    d.Cm_delta_e = -1.444;
    d.Cx_delta_p = 0.043;
    d.Cz_delta_p = 0.0;
    d.Cm_delta_p = 0.0;
    return d;
}

TEST(EtkinControlMatrix, Boeing747ElevatorColumnAsPublished) {
    // The published linear 747 at 40 000 ft, 774 ft/s (states u, w in ft/s, q, theta in crad)
    // prints the elevator column per crad as (0.01, -0.18, -1.16, 0): Z and M to their printed digits.
    const EtkinAnalysis e = etkin_analysis(etkin_747_with_controls());
    ASSERT_TRUE(e.ok());
    const double crad = 0.01;
    EXPECT_NEAR(e.B(1, u4_elevator) / ft * crad, -0.18, 0.005);  // ft/s^2 per crad
    EXPECT_NEAR(e.B(2, u4_elevator), -1.16, 0.005);              // crad/s^2 per crad = rad/s^2 per rad
    EXPECT_EQ(e.B(3, u4_elevator), 0.0);
    // And exactly Z_delta_e/m' = C_Zdelta_e q S/(m - rho S c Cz_alpha_dot/4), in Etkin's units.
    const double qS = 0.5 * 0.0005909 * 774.0 * 774.0 * 5500.0;  // lbf
    const double m = 636636.0 / 32.2, m_prime = m - 0.25 * 0.0005909 * 27.31 * 5500.0 * 5.896;  // slug
    EXPECT_REL(e.B(1, u4_elevator) / ft, -0.3648 * qS / m_prime, 1e-12);
    EXPECT_REL(e.B(0, u4_throttle) / ft, 0.043 * qS / m, 1e-12);
}

TEST(EtkinStep, SteadyStateIsMinusAInverseBU) {
    const StabilityDerivatives d = etkin_747_with_controls();
    const EtkinAnalysis e = etkin_analysis(d);
    const Eigen::Vector2d u(-1.0 * deg, 0.05);
    const FourStateStep s = four_state_step(etkin_form(d, e), Vector4d::Zero(), u);
    const Vector4d x = solve_linear(e.A_alpha, -e.B_alpha * u);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.steady_state(i), x(i), 1e-12 * x.cwiseAbs().maxCoeff()) << i;
}

// The steady state from the form's nondimensional equations at q = alpha_dot = u_dot = 0 (Etkin &
// Reid eq. 4.9,18 divided by q S, q S c), written from the C's alone:
//   X: (Cx_u + 2 C_W sin th0) u_hat + Cx_alpha dalpha - C_W cos th0 dtheta + Cx_delta U = 0
//   Z: (Cz_u - 2 C_W cos th0) u_hat + Cz_alpha dalpha - C_W sin th0 dtheta + Cz_delta U = 0
//   M:  Cm_u u_hat + Cm_alpha dalpha + Cm_delta U = 0
// so that (u_hat, dalpha, dtheta) solve a 3x3, and q = 0. dtheta != dalpha in general: the new
// equilibrium is a steady climb or descent at dgamma = dtheta - dalpha.
Eigen::Vector3d static_solution(const StabilityDerivatives& d, const Eigen::Vector2d& u) {
    const double C_W =
        d.mass_kg * d.gravity_mps2 / (0.5 * d.density_kg_m3 * d.speed_mps * d.speed_mps * d.wing_area_m2);
    const double st = std::sin(d.theta0_rad), ct = std::cos(d.theta0_rad);
    Eigen::Matrix3d M;
    M << d.Cx_u + 2.0 * C_W * st, d.Cx_alpha, -C_W * ct,
         d.Cz_u - 2.0 * C_W * ct, d.Cz_alpha, -C_W * st,
         d.Cm_u, d.Cm_alpha, 0.0;
    const Eigen::Vector3d rhs(-(*d.Cx_delta_e * u(0) + *d.Cx_delta_p * u(1)),
                              -(*d.Cz_delta_e * u(0) + *d.Cz_delta_p * u(1)),
                              -(*d.Cm_delta_e * u(0) + *d.Cm_delta_p * u(1)));
    return solve_linear(M, rhs);
}

TEST(EtkinStep, SteadyStateSolvesTheNondimensionalStaticEquations) {
    StabilityDerivatives climbing = etkin_747_with_controls();
    climbing.theta0_rad = 3.0 * deg;
    climbing.Cz_delta_p = -0.01;
    climbing.Cm_delta_p = 0.02;
    for (const StabilityDerivatives& d : {etkin_747_with_controls(), climbing}) {
        const EtkinAnalysis e = etkin_analysis(d);
        for (const Eigen::Vector2d& u : {Eigen::Vector2d(-1.0 * deg, 0.0), Eigen::Vector2d(0.0, 0.1),
                                         Eigen::Vector2d(0.5 * deg, -0.2)}) {
            const FourStateStep s = four_state_step(etkin_form(d, e), Vector4d::Zero(), u);
            const Eigen::Vector3d x = static_solution(d, u);
            EXPECT_REL(s.steady_state(s4_speed) / d.speed_mps, x(0), 1e-10) << u.transpose();
            EXPECT_REL(s.steady_state(s4_alpha), x(1), 1e-10) << u.transpose();
            EXPECT_REL(s.steady_state(s4_theta), x(2), 1e-10) << u.transpose();
            EXPECT_EQ(s.steady_state(s4_q), 0.0);
            // Not level: the new flight-path angle is a tenth of a degree or more for these steps.
            EXPECT_GT(std::abs(s.steady_state(s4_theta) - s.steady_state(s4_alpha)), 1e-3 * deg) << u.transpose();
        }
    }
}

TEST(EtkinStep, Boeing747ElevatorStep) {
    // -1 deg of elevator (trailing edge up) on the 747: the moment balance Cm_alpha dalpha =
    // -Cm_delta_e ddelta_e - Cm_u u_hat gives the new angle of attack; the speed and attitude follow.
    const StabilityDerivatives d = etkin_747_with_controls();
    const EtkinAnalysis e = etkin_analysis(d);
    FourStateStepRequest request;
    request.control = {-1.0 * deg, 0.0};
    const FourStateStepRun run = four_state_step_run(etkin_form(d, e), request);
    const Vector4d& x = run.response.steady_state;
    EXPECT_GT(x(s4_alpha), 0.0);  // Cm_delta_e < 0: trailing edge up raises the nose
    EXPECT_NEAR(x(s4_alpha) * d.Cm_alpha + x(s4_speed) / d.speed_mps * d.Cm_u, -1.444 * 1.0 * deg, 1e-15);
    ASSERT_TRUE(run.settling_time_s);
    EXPECT_GT(*run.settling_time_s, 100.0);  // the phugoid's, at zeta 0.049 and T 93 s
    ASSERT_EQ(run.history.size(), run.times.size());
    EXPECT_EQ(run.history.front(), Vector4d::Zero());
    // The default horizon lets every mode decay to 1 %: the history ends within 5 % of each change.
    for (std::size_t i = 0; i < 4; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        EXPECT_LE(std::abs(run.history.back()(k) - x(k)), 0.05 * run.metrics[i].reference) << i;
    }
}

// The command.

std::string write_case(const std::string& name, const std::string& text) {
    const std::filesystem::path path = test_scratch_dir() / name;
    std::ofstream(path) << text;
    return path.string();
}

const char* const k747NoControls =
    "name: 747\n"
    "stability_derivatives:\n"
    "  mass: 288778\n  wing_area: 510.967\n  chord: 8.324\n  pitch_inertia: 4.4876e7\n"
    "  speed: 235.915\n  density: 0.304542\n"
    "  Cx_u: -0.1080\n  Cx_alpha: 0.2193\n  Cz_u: -0.1060\n  Cz_alpha: -4.920\n  Cz_q: -5.921\n"
    "  Cz_alpha_dot: 5.896\n  Cm_u: 0.1043\n  Cm_alpha: -1.023\n  Cm_q: -23.92\n  Cm_alpha_dot: -6.314\n";

TEST(EtkinStepCommand, JsonSteadyStateIsMinusAInverseBUOfItsOwnMatrices) {
    const Result r = run({"step", config("boeing-747-etkin.yaml"), "--model", "etkin", "--delevator", "-1 deg",
                          "--dthrust", "0.05", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["model"], "etkin");
    EXPECT_EQ(j["state_space"]["states"], nlohmann::json({"u_mps", "dalpha_rad", "q_rad_s", "dtheta_rad"}));
    Eigen::Matrix4d A;
    Matrix42d B;
    for (std::size_t i = 0; i < 4; ++i) {
        const auto row = static_cast<Eigen::Index>(i);
        for (std::size_t k = 0; k < 4; ++k)
            A(row, static_cast<Eigen::Index>(k)) = j["state_space"]["A"][i][k].get<double>();
        for (std::size_t k = 0; k < 2; ++k)
            B(row, static_cast<Eigen::Index>(k)) = j["state_space"]["B"][i][k].get<double>();
    }
    const Eigen::Vector2d u(j["control"]["delevator_rad"].get<double>(), j["control"]["dthrust"].get<double>());
    EXPECT_REL(u(0), -1.0 * deg, 1e-15);
    const Vector4d x = solve_linear(A, -B * u);
    const char* keys[4] = {"u_mps", "dalpha_rad", "q_rad_s", "dtheta_rad"};
    for (int i = 0; i < 4; ++i)
        EXPECT_NEAR(j["steady_state"][keys[i]].get<double>(), x(i), 1e-12 * x.cwiseAbs().maxCoeff()) << keys[i];
    // The throttle column too: the config gives its derivatives.
    EXPECT_GT(B(0, 1), 0.0);
    EXPECT_EQ(j["steady_state"]["q_rad_s"].get<double>(), 0.0);
    const double gamma = x(3) - x(1);
    EXPECT_REL(j["steady_state_gamma_deg"].get<double>(), gamma * 180.0 / pi, 1e-10);
    EXPECT_REL(j["steady_climb_rate_mps"].get<double>(), 774.0 * ft * gamma, 1e-10);
    EXPECT_FALSE(j["singular"].get<bool>());
    EXPECT_TRUE(j["nonlinear"].is_null());
    EXPECT_EQ(j["variables"].size(), 4u);
    EXPECT_EQ(j["series"]["dtheta_deg"].size(), j["series"]["t_s"].size());
}

TEST(EtkinStepCommand, CsvAndTableHaveTheDocumentedColumns) {
    const Result csv = run({"step", config("boeing-747-etkin.yaml"), "--model", "etkin", "--delevator", "-1 deg",
                            "--format", "csv"});
    ASSERT_EQ(csv.code, 0) << csv.err;
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
              "t_s,du_mps,dV_hat,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,dtheta_deg");
    const Result table = run({"step", config("boeing-747-etkin.yaml"), "--model", "etkin", "--delevator", "-1 deg",
                              "--format", "table"});
    ASSERT_EQ(table.code, 0) << table.err;
    for (const char* text : {"Etkin & Reid's form (4 states): Δδ_e = -1 deg, ΔF/F_e = +0, from trim",
                             "New equilibrium X_ss = −A⁻¹ B U", "Δu [m/s]", "Δθ [deg]", "Δγ = Δθ − Δα ="})
        EXPECT_NE(table.out.find(text), std::string::npos) << text << "\n" << table.out;
}

TEST(EtkinStepCommand, StartsFromAPerturbation) {
    const Result r = run({"step", config("boeing-747-etkin.yaml"), "--model", "etkin", "--dthrust", "0.1",
                          "--set", "perturbations=[{dV: 2 m/s}]", "--perturbation", "1", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["initial"]["u_mps"].get<double>(), 2.0);
    EXPECT_EQ(j["series"]["du_mps"][0].get<double>(), 2.0);
}

TEST(EtkinStepCommand, WithoutControlDerivativesTheStepNamesTheMissingKeys) {
    const std::string file = write_case("747.yaml", k747NoControls);
    const Result r = run({"step", file, "--model", "etkin", "--delevator", "-1 deg"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("stability_derivatives: a step of --delevator needs the elevator's control derivatives "
                         "Cx_delta_e, Cz_delta_e and Cm_delta_e (B), which the case does not give: missing Cx_delta_e, "
                         "Cz_delta_e, Cm_delta_e"),
              std::string::npos)
        << r.err;
    // Given the elevator's only in part, and no throttle derivatives for --dthrust.
    const Result partial = run({"step", file, "--model", "etkin", "--delevator", "-1 deg", "--set",
                                "stability_derivatives.Cm_delta_e=-1.444", "--set", "stability_derivatives.Cx_delta_e=0"});
    EXPECT_EQ(partial.code, 2);
    EXPECT_NE(partial.err.find("missing Cz_delta_e"), std::string::npos) << partial.err;
    const Result thrust = run({"step", config("boeing-747-etkin.yaml"), "--model", "etkin", "--dthrust", "0.1"});
    EXPECT_EQ(thrust.code, 0) << thrust.err;
    const Result no_thrust = run({"step", file, "--model", "etkin", "--dthrust", "0.1"});
    EXPECT_EQ(no_thrust.code, 2);
    EXPECT_NE(no_thrust.err.find("missing Cx_delta_p, Cz_delta_p, Cm_delta_p"), std::string::npos) << no_thrust.err;
}

TEST(EtkinStepCommand, RefusesWhatTheFormCannotDo) {
    const std::string cfg = config("boeing-747-etkin.yaml");
    const Result nonlinear = run({"step", cfg, "--model", "etkin", "--delevator", "-1 deg", "--nonlinear"});
    EXPECT_EQ(nonlinear.code, 2);
    EXPECT_NE(nonlinear.err.find("--nonlinear: Etkin & Reid's form has no nonlinear equations"), std::string::npos)
        << nonlinear.err;
    const Result alpha = run({"step", cfg, "--model", "etkin", "--dalpha", "1 deg"});
    EXPECT_EQ(alpha.code, 2);
    EXPECT_NE(alpha.err.find("alpha is a state of Etkin & Reid's form, not a control"), std::string::npos) << alpha.err;
    const Result nothing = run({"step", cfg, "--model", "etkin"});
    EXPECT_EQ(nothing.code, 2);
    EXPECT_NE(nothing.err.find("a step is needed: --delevator"), std::string::npos) << nothing.err;
    const Result cg = run({"step", cfg, "--delevator", "-1 deg"});
    EXPECT_EQ(cg.code, 2);
    EXPECT_NE(cg.err.find("add --model full (or etkin"), std::string::npos) << cg.err;
    const Result cg_case = run({"step", config("mirage-iii.yaml"), "--model", "etkin", "--delevator", "-1 deg"});
    EXPECT_EQ(cg_case.code, 2);
    EXPECT_NE(cg_case.err.find("--model etkin needs a case given by its stability_derivatives"), std::string::npos)
        << cg_case.err;
    const Result height = run({"step", cfg, "--model", "etkin", "--delevator", "-1 deg", "--set",
                               "perturbations=[{dH: 10 m}]", "--perturbation", "1"});
    EXPECT_EQ(height.code, 2);
    EXPECT_NE(height.err.find("no altitude state"), std::string::npos) << height.err;
}

TEST(EtkinStepCommand, ControlDerivativeChecksAreTheSameOnEveryRoute) {
    std::string text = k747NoControls;
    text += "  Cm_delta_e: 5000\n";
    const Result file = run({"analyze", write_case("big.yaml", text)});
    const Result set = run({"analyze", write_case("747.yaml", k747NoControls), "--set",
                            "stability_derivatives.Cm_delta_e=5000"});
    const Result vary = run({"sweep", write_case("747.yaml", k747NoControls), "--vary",
                             "stability_derivatives.Cm_delta_e=-1,5000"});
    for (const Result* r : {&file, &set, &vary}) {
        EXPECT_EQ(r->code, 2);
        EXPECT_NE(r->err.find("stability_derivatives.Cm_delta_e: "), std::string::npos) << r->err;
        EXPECT_NE(r->err.find("must be within +-1000 (per rad, or per unit of dF/F_e)"), std::string::npos) << r->err;
    }
    // Per degree, as every angle derivative.
    const Result deg_unit = run({"step", config("boeing-747-etkin.yaml"), "--model", "etkin", "--delevator", "-1 deg",
                                 "--set", "stability_derivatives.Cm_delta_e=-0.0252 /deg", "--format", "json"});
    ASSERT_EQ(deg_unit.code, 0) << deg_unit.err;
}

}  // namespace
