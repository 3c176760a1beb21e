// The phugoid step command: its JSON, CSV and table outputs, the singular cases, bad steps.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace {

using namespace phugoid::test;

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

TEST(StepCommand, NoStepIsAnError) {
    // Without a step nothing moves: a history of zeros would answer a question nobody asked.
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"step", config("mirage-iii.yaml")},
          std::vector<std::string>{"step", config("mirage-iii.yaml"), "--dalpha", "0 deg", "--dthrust", "0"}}) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 2);
        EXPECT_EQ(r.err.rfind("phugoid: error: step: a step is needed: --dalpha", 0), 0u) << r.err;
        EXPECT_NE(r.err.find("--dthrust"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty());
    }
}

}  // namespace
