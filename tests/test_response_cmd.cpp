// phugoid response: the analytic history and its mode shares against the matrix exponential and
// the eigen-decomposition, the default time grid, the notes' decay tables, and the command itself.
#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unsupported/Eigen/MatrixFunctions>

#include "cli/app.hpp"
#include "core/analysis.hpp"
#include "core/history.hpp"
#include "core/time_grid.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<double> fields(const std::string& line) {
    std::vector<double> out;
    std::istringstream in(line);
    for (std::string f; std::getline(in, f, ',');) out.push_back(f.empty() ? std::nan("") : std::stod(f));
    return out;
}

phugoid::Analysis analysis_of(const phugoid::Case& c) { return phugoid::analyze(c); }

struct HistoryCase {
    std::string name;
    phugoid::Case c;
};
void PrintTo(const HistoryCase& h, std::ostream* os) { *os << h.name; }

std::vector<HistoryCase> history_cases() {
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    return {
        {"MirageSeaLevel", aircraft_case(mirage(), level_flight(0.0, 200.0), {perturbation(0.01, 0.0, 0.0)})},
        {"Mirage12km", aircraft_case(mirage(), level_flight(12000.0, 200.0), {perturbation(0.05, 30.0, 0.0)})},
        {"ConstantDensity", aircraft_case(mirage(), constant, {perturbation(0.01, 10.0, 0.001)})},
        {"AirbusCaseC", linear_case(airbus(), {perturbation(0.01, 10.0, 0.01745)})},
        {"DraggyThreeRealRoots", aircraft_case(draggy_mirage(), level_flight(0.0, 80.0), {perturbation(0.02, -15.0, 0.002)})},
    };
}

class HistoryOf : public testing::TestWithParam<HistoryCase> {};

TEST_P(HistoryOf, AnalyticHistoryMatchesMatrixExponential) {
    const phugoid::Analysis an = analysis_of(GetParam().c);
    ASSERT_TRUE(an.ok());
    phugoid::ResponseRequest rq;
    rq.grid = phugoid::TimeGrid{3600.0, 7.0};
    const phugoid::ResponseRun r = phugoid::response_run(GetParam().c, an, rq);
    const Eigen::Matrix3d A = an.model->A();
    std::vector<Eigen::Vector3d> exact;
    Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
    for (double t : r.times) {
        exact.push_back((A * t).exp() * r.x0);
        amplitude = amplitude.cwiseMax(exact.back().cwiseAbs());
    }
    ASSERT_GT(r.times.size(), 500u);
    for (std::size_t k = 0; k < r.times.size(); ++k)
        for (int i = 0; i < 3; ++i)
            ASSERT_LE(std::abs(r.linear.total[k](i) - exact[k](i)), 1e-9 * amplitude(i))
                << "t = " << r.times[k] << ", variable " << i << ": " << show(r.linear.total[k](i)) << " vs expm "
                << show(exact[k](i));
}

TEST_P(HistoryOf, ModeSharesAreTheEigenvectorProjections) {
    // Oracle: x0 = sum c_j v_j by Eigen's eigen-decomposition; the aperiodic share is c_1 v_1 e^{s1 t}
    // (the real eigenvalue nearest s1), the oscillatory share the rest.
    const phugoid::Analysis an = analysis_of(GetParam().c);
    const phugoid::ResponseRun r = phugoid::response_run(GetParam().c, an, {});
    ASSERT_FALSE(r.linear.aperiodic.empty());
    const Eigen::EigenSolver<Eigen::Matrix3d> es(an.model->A());
    const Eigen::Vector3cd lambda = es.eigenvalues();
    const Eigen::Matrix3cd V = es.eigenvectors();
    const Eigen::Vector3cd c = V.partialPivLu().solve(r.x0.cast<std::complex<double>>());
    Eigen::Index j1 = 0;
    for (Eigen::Index j = 0; j < 3; ++j)
        if (std::abs(lambda(j) - an.roots.s1) < std::abs(lambda(j1) - an.roots.s1)) j1 = j;
    Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
    for (const auto& x : r.linear.total) amplitude = amplitude.cwiseMax(x.cwiseAbs());
    for (std::size_t k = 0; k < r.times.size(); k += 13) {
        const double t = r.times[k];
        const Eigen::Vector3d aperiodic = (c(j1) * V.col(j1) * std::exp(lambda(j1) * t)).real();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(r.linear.aperiodic[k](i), aperiodic(i), 1e-9 * amplitude(i)) << "t = " << t << ", variable " << i;
            EXPECT_NEAR(r.linear.aperiodic[k](i) + r.linear.oscillatory[k](i), r.linear.total[k](i), 1e-12 * amplitude(i));
        }
        if (HasFailure()) break;
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, HistoryOf, testing::ValuesIn(history_cases()),
                         [](const testing::TestParamInfo<HistoryCase>& param_info) { return param_info.param.name; });

TEST(DecayTables, ReproduceTheNotesAppendix1WithErrata5And6) {
    // Notes App. 1 (Mirage, sea level): e^{s1 t} 0.810, 0.656, 0.532 at 1-3 min, 0.431 at 4 min
    // (the notes print 0.122, errata #5), 0.122 at 10 min, and at 20 min e^{-3.50827e-3 * 1200}
    // = 0.014848 (the notes print 0.015); e^{aT k}: 0.478, 0.228, 0.109 and 0.0249 at 5T (errata #6).
    const phugoid::Analysis an = analysis_of(aircraft_case(mirage(), level_flight(0.0, 200.0)));
    const phugoid::DecayTables d = phugoid::decay_tables(an.roots);
    ASSERT_EQ(d.aperiodic.size(), 6u);
    ASSERT_EQ(d.phugoid.size(), 4u);
    EXPECT_PRINTED(d.aperiodic[0].value, 0.810);
    EXPECT_PRINTED(d.aperiodic[1].value, 0.656);
    EXPECT_PRINTED(d.aperiodic[2].value, 0.532);
    EXPECT_PRINTED(d.aperiodic[3].value, 0.431);
    EXPECT_PRINTED(d.aperiodic[4].value, 0.122);
    EXPECT_PRINTED(d.aperiodic[5].value, 0.01485);
    EXPECT_EQ(d.aperiodic[5].t_s, 1200.0);
    EXPECT_PRINTED(d.phugoid[0].value, 0.478);
    EXPECT_PRINTED(d.phugoid[1].value, 0.228);
    EXPECT_PRINTED(d.phugoid[2].value, 0.109);
    EXPECT_PRINTED(d.phugoid[3].value, 0.0249);
    EXPECT_PRINTED(d.phugoid[3].t_s, 420.82);  // 5T, T = 84.1642 s
}

TEST(DecayTables, ThreeRealRootsHaveNoPhugoidTable) {
    const phugoid::Analysis an = analysis_of(aircraft_case(draggy_mirage(), level_flight(0.0, 80.0)));
    ASSERT_EQ(an.roots.kind, phugoid::RootsKind::real);
    EXPECT_TRUE(phugoid::decay_tables(an.roots).phugoid.empty());
}

TEST(TimeGrid, NiceStepsRoundDown) {
    EXPECT_EQ(phugoid::nice_step_below(2.104), 2.0);
    EXPECT_EQ(phugoid::nice_step_below(2.3), 2.0);
    EXPECT_EQ(phugoid::nice_step_below(0.3), 0.25);
    EXPECT_EQ(phugoid::nice_step_below(7.0), 5.0);
    EXPECT_EQ(phugoid::nice_step_below(1.0), 1.0);
    EXPECT_EQ(phugoid::nice_step_below(10.0), 10.0);
    EXPECT_DOUBLE_EQ(phugoid::nice_step_below(0.0999), 0.05);
}

TEST(TimeGrid, DefaultMirageSeaLevelDecaysToOnePercent) {
    // ln(100)/3.50827e-3 = 1312.67 s, rounded up to a multiple of T/40 = 2.104 -> 2 s.
    const phugoid::Analysis an = analysis_of(aircraft_case(mirage(), level_flight(0.0, 200.0)));
    const phugoid::DefaultTimeGrid d = phugoid::default_time_grid(an.roots);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::decay_to_1_percent);
    EXPECT_REL(d.unrounded_horizon_s, 1312.67, 1e-5);
    EXPECT_EQ(d.grid.dt_s, 2.0);
    EXPECT_EQ(d.grid.t_end_s, 1314.0);
}

TEST(TimeGrid, DefaultConstantDensityIsTenPeriods) {
    // s1 = 0: T = 92.04774 s (docs/model.md §3.2), 10 T = 920.48 s, dt = 2 s.
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    const phugoid::DefaultTimeGrid d = phugoid::default_time_grid(analysis_of(aircraft_case(mirage(), constant)).roots);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::neutral_10_periods);
    EXPECT_REL(d.unrounded_horizon_s, 920.4774, 1e-6);
    EXPECT_EQ(d.grid.dt_s, 2.0);
    EXPECT_EQ(d.grid.t_end_s, 922.0);
}

TEST(TimeGrid, FloorCapAndUnstableRules) {
    phugoid::Roots fast;  // decays within 2 periods: floored at 5 T = 5 * 2 pi/0.07
    fast.s1 = -0.1;
    fast.a = -0.05;
    fast.b = 0.07;
    phugoid::DefaultTimeGrid d = phugoid::default_time_grid(fast);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::floor_5_periods);
    EXPECT_REL(d.unrounded_horizon_s, std::log(100.0) / 0.05, 1e-12);
    EXPECT_GE(d.grid.t_end_s, 5.0 * 2.0 * pi / 0.07);
    EXPECT_LT(d.grid.t_end_s, 5.0 * 2.0 * pi / 0.07 + d.grid.dt_s);

    phugoid::Roots slow = fast;  // s1 = -1e-4: 46 052 s, capped at 2 h
    slow.s1 = -1e-4;
    d = phugoid::default_time_grid(slow);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::cap_2_hours);
    EXPECT_EQ(d.grid.t_end_s, 7200.0);

    phugoid::Roots growing = fast;  // a > 0: 10 periods
    growing.a = 0.003;
    d = phugoid::default_time_grid(growing);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::unstable_10_periods);
    EXPECT_REL(d.unrounded_horizon_s, 10.0 * 2.0 * pi / 0.07, 1e-12);
}

TEST(TimeGrid, TimesEndExactlyAtTheHorizon) {
    const std::vector<double> t = phugoid::grid_times({10.0, 3.0});
    EXPECT_EQ(t, (std::vector<double>{0.0, 3.0, 6.0, 9.0, 10.0}));
    const std::vector<double> u = phugoid::grid_times({1200.0, 0.5});
    ASSERT_EQ(u.size(), 2401u);
    EXPECT_EQ(u[1001], 500.5);  // k dt by multiplication: no accumulated rounding
    EXPECT_EQ(u.back(), 1200.0);
}

TEST(ResponseCommand, CsvHasTheInterfaceColumnsThenModeShares) {
    const Result r = run({"response", config("mirage-iii.yaml"), "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> l = lines(r.out);
    ASSERT_GT(l.size(), 600u);
    EXPECT_EQ(l[0],
              "t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg,dV_hat_aperiodic,dV_hat_oscillatory,dV_mps_aperiodic,"
              "dV_mps_oscillatory,dH_m_aperiodic,dH_m_oscillatory,gamma_rad_aperiodic,gamma_rad_oscillatory,"
              "gamma_deg_aperiodic,gamma_deg_oscillatory");
    // The first row is the initial state: dV = 2 m/s; the aperiodic part of dV/V_e at t = 0 is
    // A_V = 0.00170289 (README's analyze output, from the notes' closed forms).
    const std::vector<double> first = fields(l[1]);
    EXPECT_EQ(first[0], 0.0);
    EXPECT_DOUBLE_EQ(first[1], 0.01);
    EXPECT_DOUBLE_EQ(first[2], 2.0);
    EXPECT_PRINTED(first[6], 0.00170289);
    EXPECT_EQ(fields(l.back())[0], 1314.0);
}

TEST(ResponseCommand, NonlinearAddsTheNonlinearColumns) {
    const Result r = run({"response", config("mirage-iii-12km.yaml"), "--nonlinear", "--t-end", "20 min", "--dt", "0.5",
                          "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> l = lines(r.out);
    ASSERT_EQ(l.size(), 2402u);  // header + 0..1200 s by 0.5 s
    EXPECT_NE(l[0].find(",dV_hat_nonlinear,dV_mps_nonlinear,dH_m_nonlinear,gamma_rad_nonlinear,gamma_deg_nonlinear"),
              std::string::npos);
    const std::vector<double> first = fields(l[1]), last = fields(l.back());
    ASSERT_EQ(first.size(), 21u);
    EXPECT_DOUBLE_EQ(first[16], 0.05);  // dV/V_e nonlinear starts at 10/200
    EXPECT_DOUBLE_EQ(first[18], 30.0);  // dH
    EXPECT_EQ(last[0], 1200.0);
    // 12 km, ΔV = 10 m/s, ΔH = 30 m: ΔH(t) = 178.1615 e^{s1 t} + e^{at}(-148.1615 cos bt - 2.337944 sin bt)
    // (docs/model.md §3.4), at t = 1200 s.
    const double s1 = -4.16034e-3, a = -6.23982e-3, b = 0.0783973, t = 1200.0;
    const double dH = 178.1615 * std::exp(s1 * t) + std::exp(a * t) * (-148.1615 * std::cos(b * t) - 2.337944 * std::sin(b * t));
    EXPECT_NEAR(last[3], dH, 1e-3);
    EXPECT_NEAR(last[18], last[3], 0.05 * std::abs(dH));  // nonlinear close to linear
}

TEST(ResponseCommand, TableShowsPeaksAndTheNotesDecayTables) {
    const Result r = run({"response", config("mirage-iii.yaml"), "--nonlinear", "--format", "table"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* text : {"Peak excursions", "max |nonlinear − linear|", "0.8102", "0.4309", "0.1219", "0.01485",
                             "0.4779", "0.0249", "Dormand–Prince"})
        EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
}

TEST(ResponseCommand, JsonHasSummaryAndSeries) {
    const Result r = run({"response", config("airbus-linear.yaml"), "--perturbation", "2", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["perturbation"], 2);
    EXPECT_EQ(j["initial"]["H_m"], 100.0);
    // Airbus case (b): A_H + B_H = 100 m, and the largest |ΔH| is the initial 100 m.
    EXPECT_EQ(j["summary"]["peaks_linear"]["dH_m"]["value"], 100.0);
    EXPECT_TRUE(j["nonlinear"].is_null());
    EXPECT_EQ(j["series"]["t_s"].size(), j["series"]["dH_m_aperiodic"].size());
    // Case (b): A_H = 80.2191 (docs/model.md §3.3) is the aperiodic share at t = 0.
    EXPECT_REL(j["series"]["dH_m_aperiodic"][0].get<double>(), 80.2191, 1e-5);
}

TEST(ResponseCommand, BadGridOptionsExitTwo) {
    struct Bad {
        std::vector<std::string> args;
        const char* message;
    };
    const std::vector<Bad> bad = {
        {{"--dt", "0"}, "--dt"},
        {{"--dt", "-1 s"}, "--dt"},
        {{"--t-end", "20 m"}, "--t-end"},
        {{"--t-end", "abc"}, "--t-end"},
        {{"--t-end", "10 s", "--dt", "20 s"}, "longer than the horizon"},
        {{"--t-end", "1e7", "--dt", "1"}, "more than the limit"},
        {{"--perturbation", "2"}, "--perturbation"},
    };
    for (const Bad& b : bad) {
        std::vector<std::string> args{"response", config("mirage-iii.yaml"), "--format", "csv"};
        args.insert(args.end(), b.args.begin(), b.args.end());
        const Result r = run(args);
        EXPECT_EQ(r.code, 2) << b.args[0];
        EXPECT_TRUE(r.out.empty()) << b.args[0];
        EXPECT_NE(r.err.find(b.message), std::string::npos) << r.err;
    }
}

TEST(ResponseCommand, NonlinearNeedsAnAircraft) {
    const Result r = run({"response", config("airbus-linear.yaml"), "--nonlinear"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("linear_model"), std::string::npos) << r.err;
}

TEST(ResponseCommand, NoTrimExitsThree) {
    const Result r = run({"response", config("mirage-iii.yaml"), "--set", "condition.speed=50 m/s"});
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.err.find("alpha_max 26 deg"), std::string::npos) << r.err;
}

TEST(ResponseCommand, ShortHorizonGetsAFinerDefaultStep) {
    const Result r = run({"response", config("mirage-iii.yaml"), "--t-end", "10 s", "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(lines(r.out).size(), 52u);  // 0..10 s by 0.2 s
}

}  // namespace
