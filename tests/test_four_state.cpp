// The free response and the step of the dimensional-derivative model (phugoid response and step
// --model dimensional; core/four_state_history.cpp, four_state_step.cpp, dimensional_form), against
// independent oracles: the matrix exponential and the static equations of the body-axis model that
// the test writes from the explicit form of docs/flying-qualities.md §6.2 with NASA CR-2144's FC10
// numbers; and the same airplane given as Etkin & Reid's stability derivatives, whose response and
// step the 4-state core computes from that form's own A and B.
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/dimensional.hpp"
#include "core/etkin.hpp"
#include "core/four_state_history.hpp"
#include "core/four_state_step.hpp"
#include "io/case_loader.hpp"
#include "linear_algebra.hpp"
#include "same_airplane.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

using nlohmann::json;

constexpr double ft = 0.3048;
constexpr double deg = std::numbers::pi / 180.0;

// CR-2144's 747 FC10 (configs/boeing-747-fc10-dimensional.yaml) in SI units, body axes.
struct Fc10 {
    double V = 871.0 * ft, alpha0 = 2.4 * deg, g = 32.174 * ft;
    double X_u = -0.0200, X_w = 0.0159, Z_u = -0.0424, Z_w = -0.401, Z_wdot = 0.00614, Z_q = -6.71 * ft;
    double M_u = -0.623e-4 / ft, M_w = -0.00190 / ft, M_wdot = -0.000160 / ft, M_q = -0.401;
    double X_de = 0.781 * ft, Z_de = -18.6 * ft, M_de = -1.22;
    double U0() const { return V * std::cos(alpha0); }
    double W0() const { return V * std::sin(alpha0); }

    // The explicit A = E^-1 A' of §6.2 (X_wdot = X_q = 0), x = (du, dw, q, dtheta), theta0 = alpha0.
    Eigen::Matrix4d A() const {
        const double d = 1.0 - Z_wdot, st = std::sin(alpha0), ct = std::cos(alpha0);
        Eigen::Matrix4d a;
        a << X_u, X_w, -W0(), -g * ct,
             Z_u / d, Z_w / d, (U0() + Z_q) / d, -g * st / d,
             M_u + M_wdot * Z_u / d, M_w + M_wdot * Z_w / d, M_q + M_wdot * (U0() + Z_q) / d, -M_wdot * g * st / d,
             0.0, 0.0, 1.0, 0.0;
        return a;
    }
    Eigen::Vector4d B() const {
        const double d = 1.0 - Z_wdot;
        return {X_de, Z_de / d, M_de + M_wdot * Z_de / d, 0.0};
    }
    // (du, dw) of (dV, dalpha): du = (U0/V) dV - W0 dalpha, dw = (W0/V) dV + U0 dalpha.
    Eigen::Vector4d body(double dV, double dalpha, double q, double dtheta) const {
        return {U0() / V * dV - W0() * dalpha, W0() / V * dV + U0() * dalpha, q, dtheta};
    }
    // (dV, dalpha, q, dtheta) of a body-axis state.
    Eigen::Vector4d wind(const Eigen::Vector4d& x) const {
        return {(U0() * x(0) + W0() * x(1)) / V, (U0() * x(1) - W0() * x(0)) / (V * V), x(2), x(3)};
    }
};

Result fc10(const std::string& command, std::vector<std::string> extra) {
    std::vector<std::string> args{command, config("boeing-747-fc10-dimensional.yaml"), "--model", "dimensional"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
}

// The largest |series - oracle| of each state against the largest |oracle|, over every tenth sample.
struct Worst {
    std::array<double, 4> error{}, size{};
    void add(const Eigen::Vector4d& got, const Eigen::Vector4d& want) {
        for (std::size_t i = 0; i < 4; ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            error[i] = std::max(error[i], std::abs(got(k) - want(k)));
            size[i] = std::max(size[i], std::abs(want(k)));
        }
    }
};

Eigen::Vector4d sample(const json& s, std::size_t k) {
    return {s["dV_mps"][k].get<double>(), s["dalpha_rad"][k].get<double>(), s["q_rad_s"][k].get<double>(),
            s["dtheta_rad"][k].get<double>()};
}

TEST(DimensionalResponse, HistoryIsTheExponentialOfTheBodyAxisModel) {
    const Result r = fc10("response", {"--set", "perturbations=[{dV: 10 m/s, gamma: 1 deg}]", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["model"], "dimensional");
    EXPECT_EQ(j["initial"], json({{"V_mps", 10.0}, {"dalpha_rad", 0.0}, {"q_rad_s", 0.0}, {"dtheta_rad", 1.0 * deg}}));
    const Fc10 f;
    const Eigen::Matrix4d A = f.A();
    const Eigen::Vector4d x0 = f.body(10.0, 0.0, 0.0, 1.0 * deg);
    const json& s = j["series"];
    const json& t = s["t_s"];
    ASSERT_GT(t.size(), 100u);
    Worst w;
    for (std::size_t k = 0; k < t.size(); k += 10)
        w.add(sample(s, k), f.wind(Eigen::Matrix4d(matrix_exponential(A * t[k].get<double>())) * x0));
    for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(w.error[i], 1e-9 * w.size[i]) << i;
    // The grid and roots are the model's: its phugoid, -0.00942809 +- 0.0295712i, T 212.477 s
    // (docs/flying-qualities.md's reference values of FC10), to their printed digits.
    const json& ph = j["roots"]["phugoid"];
    EXPECT_NEAR(ph["eigenvalues"][0]["re"].get<double>(), -0.00942809, 5e-9);
    EXPECT_NEAR(std::abs(ph["eigenvalues"][0]["im"].get<double>()), 0.0295712, 5e-8);
    EXPECT_NEAR(ph["period_s"].get<double>(), 212.477, 5e-4);
    EXPECT_TRUE(j["roots"]["height"].is_null());
    EXPECT_TRUE(j["nonlinear"].is_null());
}

TEST(DimensionalResponse, CsvAndTableNameTheModelsStates) {
    const Result csv = fc10("response", {"--set", "perturbations=[{dV_hat: 0.02}]", "--format", "csv", "--t-end", "10",
                                         "--dt", "5"});
    ASSERT_EQ(csv.code, 0) << csv.err;
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
              "t_s,dV_mps,dV_hat,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,dtheta_deg");
    // dV = 0.02 V = 0.02 x 871 ft/s = 5.309616 m/s.
    EXPECT_NE(csv.out.find("\n0,5.309616,0.02,0,0,0,0,0,0\n"), std::string::npos) << csv.out;
    const Result table = fc10("response", {"--set", "perturbations=[{dV: 2 m/s}]", "--format", "table"});
    ASSERT_EQ(table.code, 0) << table.err;
    EXPECT_NE(table.out.find("the dimensional-derivative model (4 states), perturbation 1: ΔV = 2 m/s, Δθ = 0 deg"),
              std::string::npos)
        << table.out;
    const Result pt = fc10("response", {"--set", "perturbations=[{dV: 2 m/s}]", "--format", "table", "--lang", "pt"});
    ASSERT_EQ(pt.code, 0) << pt.err;
    EXPECT_NE(pt.out.find("modelo de derivadas dimensionais (4 estados), perturbação 1"), std::string::npos) << pt.out;
}

TEST(DimensionalStep, SteadyStateSolvesTheBodyAxisStaticEquations) {
    const Result r = fc10("step", {"--delevator", "-1 deg", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const json j = json::parse(r.out);
    EXPECT_EQ(j["model"], "dimensional");
    EXPECT_EQ(j["state_space"]["controls"], json({"delevator_rad"}));
    const Fc10 f;
    const double de = -1.0 * deg;
    const json& ss = j["steady_state"];
    EXPECT_EQ(ss["q_rad_s"].get<double>(), 0.0);
    const Eigen::Vector4d x = f.body(ss["V_mps"].get<double>(), ss["dalpha_rad"].get<double>(), 0.0,
                                     ss["dtheta_rad"].get<double>());
    // At q = 0 and every rate 0 (CR-2144's equations, spec §6.1): the u, w and q rows of A' x + B' de.
    const double st = std::sin(f.alpha0), ct = std::cos(f.alpha0);
    const std::array<std::array<double, 4>, 3> terms{{
        {f.X_u * x(0), f.X_w * x(1), -f.g * ct * x(3), f.X_de * de},
        {f.Z_u * x(0), f.Z_w * x(1), -f.g * st * x(3), f.Z_de * de},
        {f.M_u * x(0), f.M_w * x(1), 0.0, f.M_de * de},
    }};
    for (const auto& row : terms) {
        double sum = 0.0, size = 0.0;
        for (double term : row) {
            sum += term;
            size += std::abs(term);
        }
        EXPECT_LT(std::abs(sum), 1e-12 * size);
    }
    // No altitude: a steady climb at dgamma = dtheta - dalpha, dH/dt = V dgamma.
    const double gamma = ss["dtheta_rad"].get<double>() - ss["dalpha_rad"].get<double>();
    EXPECT_REL(j["steady_state_gamma_deg"].get<double>(), gamma / deg, 1e-12);
    EXPECT_REL(j["steady_climb_rate_mps"].get<double>(), f.V * gamma, 1e-12);
    EXPECT_GT(gamma, 0.0);  // trailing edge up: a climb

    // The history: X_ss + e^{At} (X0 - X_ss), X0 = 0, of the body-axis oracle.
    const Eigen::Vector4d x_ss = solve_linear(f.A(), -f.B() * de);
    const json& s = j["series"];
    Worst w;
    for (std::size_t k = 0; k < s["t_s"].size(); k += 10) {
        const double t = s["t_s"][k].get<double>();
        w.add(sample(s, k), f.wind(x_ss - Eigen::Matrix4d(matrix_exponential(f.A() * t)) * x_ss));
    }
    for (std::size_t i = 0; i < 4; ++i) EXPECT_LT(w.error[i], 1e-9 * w.size[i]) << i;
    // The stepped system is the body-axis model in (dV, dalpha, q, dtheta).
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.topLeftCorner<2, 2>() << f.U0() / f.V, f.W0() / f.V, -f.W0() / (f.V * f.V), f.U0() / (f.V * f.V);
    const Eigen::Matrix4d Az = T * f.A() * solve_linear(T, Eigen::Matrix4d::Identity());
    const Eigen::Vector4d Bz = T * f.B();
    for (int i = 0; i < 4; ++i) {
        for (int c = 0; c < 4; ++c)
            EXPECT_NEAR(j["state_space"]["A"][static_cast<std::size_t>(i)][static_cast<std::size_t>(c)].get<double>(),
                        Az(i, c), 1e-12 * Az.cwiseAbs().maxCoeff())
                << i << c;
        EXPECT_NEAR(j["state_space"]["B"][static_cast<std::size_t>(i)][0].get<double>(), Bz(i),
                    1e-12 * Bz.cwiseAbs().maxCoeff())
            << i;
    }
}

// Etkin & Reid's 747 (configs/boeing-747-etkin.yaml) with its elevator derivatives, and the same
// airplane as dimensional derivatives per unit mass and inertia in stability axes.
struct SameAirplane {
    StabilityDerivatives s;
    EtkinAnalysis e;
    DimensionalAnalysis d;
};
SameAirplane same_airplane() {
    SameAirplane a;
    a.s = *io::load_case({io::CaseSource{config("boeing-747-etkin.yaml")}}, {}).stability_derivatives;
    a.s.Cx_delta_e = -3.818e-6;
    a.s.Cz_delta_e = -0.3648;
    a.s.Cm_delta_e = -1.444;
    a.e = etkin_analysis(a.s);
    a.d = dimensional_analysis(dimensional_of_etkin(a.s, a.e, true));
    return a;
}

TEST(FourStateForms, SameAirplaneGivesTheSameResponseAndStep) {
    const SameAirplane a = same_airplane();
    ASSERT_TRUE(a.e.ok() && a.d.ok());
    const FourStateForm etkin = etkin_form(a.s, a.e), dimensional = dimensional_form(a.d);
    const Vector4d x0(3.0, 0.0, 0.0, 0.5 * deg);
    const FourStateResponseRun re = four_state_response_run(etkin, x0, std::nullopt);
    const FourStateResponseRun rd = four_state_response_run(dimensional, x0, std::nullopt);
    ASSERT_EQ(re.times, rd.times);
    ASSERT_EQ(re.linear.size(), rd.linear.size());
    double size = 0.0, error = 0.0;
    for (std::size_t k = 0; k < re.linear.size(); ++k) {
        const Vector4d& scale = etkin.system.scale;
        size = std::max(size, re.linear[k].cwiseProduct(scale).cwiseAbs().maxCoeff());
        error = std::max(error, (re.linear[k] - rd.linear[k]).cwiseProduct(scale).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(error, 1e-10 * size);

    const Eigen::Vector2d u(-1.0 * deg, 0.0);
    const FourStateStep se = four_state_step(etkin, Vector4d::Zero(), u);
    const FourStateStep sd = four_state_step(dimensional, Vector4d::Zero(), u);
    const Vector4d& scale = etkin.system.scale;
    EXPECT_LT((sd.steady_state - se.steady_state).cwiseProduct(scale).cwiseAbs().maxCoeff(),
              1e-10 * se.steady_state.cwiseProduct(scale).cwiseAbs().maxCoeff());
    EXPECT_TRUE(dimensional.control_given[u4_elevator]);
    EXPECT_FALSE(dimensional.control_given[u4_throttle]);
}

TEST(DimensionalStepCommand, RefusesWhatTheModelCannotDo) {
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::string fc = config("boeing-747-fc10-dimensional.yaml");
    // FC10 without its elevator's derivatives.
    std::ifstream in(fc);
    std::string text, line;
    while (std::getline(in, line))
        if (line.find("_de:") == std::string::npos) text += line + '\n';
    const std::string no_elevator = (test_scratch_dir() / "fc10-no-elevator.yaml").string();
    std::ofstream(no_elevator) << text;
    const std::vector<Case> cases{
        {{"step", fc, "--model", "dimensional", "--dthrust", "0.1"},
         "dimensional_derivatives: dimensional derivatives carry no thrust control (X_dT, Z_dT, M_dT): a step of "
         "--dthrust is not possible; step the elevator with --delevator"},
        {{"step", fc, "--model", "dimensional"}, "step: a step is needed: --delevator (an angle such as \"-1 deg\")\n"},
        {{"step", fc, "--model", "dimensional", "--delevator", "-1 deg", "--nonlinear"},
         "--nonlinear: the dimensional-derivative model has no nonlinear equations"},
        {{"step", fc, "--model", "dimensional", "--dalpha", "1 deg"},
         "--dalpha: alpha is a state of the dimensional-derivative model, not a control"},
        {{"step", no_elevator, "--model", "dimensional", "--delevator", "-1 deg"},
         "dimensional_derivatives: a step of --delevator needs the elevator's derivative M_de"},
        {{"step", fc, "--model", "dimensional", "--delevator", "-1 deg", "--set", "perturbations=[{dH: 10 m}]",
          "--perturbation", "1"},
         "perturbations[0].dH: the dimensional-derivative model has no altitude state"},
        {{"response", fc, "--model", "dimensional", "--set", "perturbations=[{dV: 1 m/s}]", "--nonlinear"},
         "--nonlinear: the dimensional-derivative model has no nonlinear equations"},
        {{"response", fc, "--model", "etkin", "--set", "perturbations=[{dV: 1 m/s}]"},
         "the case is given by its dimensional derivatives: phugoid response and step take it with --model "
         "dimensional"},
        {{"response", config("boeing-747-etkin.yaml"), "--model", "dimensional", "--set", "perturbations=[{dV: 1 m/s}]"},
         "stability_derivatives: the case is Etkin & Reid's stability-axis form: phugoid response and step take it "
         "with --model etkin"},
        {{"step", config("mirage-iii.yaml"), "--model", "dimensional", "--delevator", "-1 deg"},
         "--model: --model dimensional needs a case given by its dimensional_derivatives, which"},
    };
    for (const Case& c : cases) {
        const Result r = run(c.args);
        EXPECT_EQ(r.code, 2) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

}  // namespace
}  // namespace phugoid::test
