// The free response of Etkin & Reid's form (phugoid response --model etkin, core/four_state_history.cpp)
// against an independent oracle: the matrix exponential of the A that Etkin & Reid print for their
// 747 at 40 000 ft (English units, x = (u [ft/s], w [ft/s], q, theta)), which differs from the one
// their Table 6.1 derivatives give by up to 8.1e-4 in one entry.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

constexpr double ft = 0.3048;
constexpr double u0_ft_s = 774.0;

Result etkin_response(std::vector<std::string> extra) {
    std::vector<std::string> args{"response", config("boeing-747-etkin.yaml"), "--model", "etkin", "--set",
                                  "perturbations=[{dV: 10 ft/s}]"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
}

TEST(EtkinResponse, HistoryIsTheExponentialOfEtkinsPrintedMatrix) {
    const Result r = etkin_response({"--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["model"], "etkin");
    EXPECT_REL(j["initial"]["u_mps"].get<double>(), 10.0 * ft, 1e-15);
    Eigen::Matrix4d A;
    A << -0.006868, 0.01395, 0.0, -32.2, -0.09055, -0.3151, 773.98, 0.0, 1.187e-4, -0.001026, -0.4285, 0.0, 0.0, 0.0,
        1.0, 0.0;
    const Eigen::Vector4d x0(10.0, 0.0, 0.0, 0.0);
    const nlohmann::json& s = j["series"];
    const auto& t = s["t_s"];
    double largest_u = 0.0, worst_u = 0.0, largest_theta = 0.0, worst_theta = 0.0;
    for (std::size_t k = 0; k < t.size(); k += 10) {
        const Eigen::Vector4d x = Eigen::Matrix4d(matrix_exponential(A * t[k].get<double>())) * x0;
        largest_u = std::max(largest_u, std::abs(x(0) * ft));
        worst_u = std::max(worst_u, std::abs(s["du_mps"][k].get<double>() - x(0) * ft));
        largest_theta = std::max(largest_theta, std::abs(x(3)));
        worst_theta = std::max(worst_theta, std::abs(s["dtheta_rad"][k].get<double>() - x(3)));
        EXPECT_NEAR(s["dalpha_rad"][k].get<double>(), x(1) / u0_ft_s, 2e-3 * 3.048 / 236.0) << t[k];
    }
    // The printed matrix's rounding moves the lightly damped phugoid's history by well under 1 %.
    EXPECT_LT(worst_u, 5e-3 * largest_u);
    EXPECT_LT(worst_theta, 5e-3 * largest_theta);
    // The grid and roots are the form's: its phugoid, T = 93.452 s (docs/model.md §4.9).
    EXPECT_REL(j["roots"]["phugoid"]["period_s"].get<double>(), 93.452, 1e-5);
    EXPECT_TRUE(j["roots"]["height"].is_null());
    EXPECT_TRUE(j["nonlinear"].is_null());
}

TEST(EtkinResponse, CsvHasTheFourStatesAndTheTableTheirPeaks) {
    const Result csv = etkin_response({"--format", "csv", "--t-end", "10", "--dt", "5"});
    ASSERT_EQ(csv.code, 0) << csv.err;
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
              "t_s,du_mps,dV_hat,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,dtheta_deg");
    EXPECT_NE(csv.out.find("\n0,3.048,0.0129198966408268"), std::string::npos) << csv.out;  // 10/774
    const Result table = etkin_response({"--format", "table"});
    EXPECT_NE(table.out.find("Etkin & Reid's form (4 states)"), std::string::npos);
    EXPECT_NE(table.out.find("Phugoid -0.00329056 ± 0.0672346i 1/s (T = 93.4516 s)"), std::string::npos) << table.out;
}

TEST(EtkinResponse, WhatTheFormCannotDoIsAnInputError) {
    // No altitude state, no nonlinear equations; and the other models need aircraft and condition.
    const Result height = run({"response", config("boeing-747-etkin.yaml"), "--model", "etkin", "--set",
                               "perturbations=[{dH: 10 m}]"});
    EXPECT_EQ(height.code, 2);
    EXPECT_NE(height.err.find("perturbations[0].dH"), std::string::npos) << height.err;
    const Result nonlinear = etkin_response({"--nonlinear"});
    EXPECT_EQ(nonlinear.code, 2);
    EXPECT_NE(nonlinear.err.find("no nonlinear equations"), std::string::npos) << nonlinear.err;
    const Result cg = run({"response", config("boeing-747-etkin.yaml"), "--set", "perturbations=[{dV: 10 ft/s}]"});
    EXPECT_EQ(cg.code, 2);
    EXPECT_NE(cg.err.find("--model etkin"), std::string::npos) << cg.err;
    const Result not_etkin = run({"response", config("mirage-iii.yaml"), "--model", "etkin"});
    EXPECT_EQ(not_etkin.code, 2);
    EXPECT_NE(not_etkin.err.find("stability_derivatives"), std::string::npos) << not_etkin.err;
}

}  // namespace
}  // namespace phugoid::test
