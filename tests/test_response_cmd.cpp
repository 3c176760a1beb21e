// The phugoid response command: its CSV columns, JSON, table and bad grid options.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
