// The limits of level flight: the least speed that trims at alpha_max and the speed of least thrust,
// checked against the trim solver itself (an independent root finder), and their report.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/trim.hpp"
#include "core/trim_limits.hpp"
#include "io/case_loader.hpp"
#include "io/render.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

TEST(TrimLimits, LeastSpeedIsWhereTheTrimReachesAlphaMax) {
    for (double alpha_F_deg : {0.0, 4.0}) {
        phugoid::Aircraft ac = mirage();
        ac.alpha_max_rad = 5.0 * deg;
        ac.thrust_angle_rad = alpha_F_deg * deg;
        const auto atm = phugoid::isa(12000.0);
        const phugoid::TrimLimits l = phugoid::trim_limits(ac, atm, g0);
        ASSERT_TRUE(l.min_speed_mps.has_value());
        const phugoid::TrimResult at = phugoid::trim(ac, atm, *l.min_speed_mps * (1.0 + 1e-9), g0);
        EXPECT_EQ(at.status, phugoid::TrimStatus::ok);
        EXPECT_NEAR(at.alpha_rad, 5.0 * deg, 1e-7);
        EXPECT_EQ(phugoid::trim(ac, atm, *l.min_speed_mps * (1.0 - 1e-6), g0).status,
                  phugoid::TrimStatus::alpha_above_max);
    }
}

TEST(TrimLimits, NoLeastSpeedWithoutAlphaMax) {
    const phugoid::TrimLimits l = phugoid::trim_limits(mirage(), phugoid::isa(12000.0), g0);
    EXPECT_FALSE(l.min_speed_mps.has_value());
    EXPECT_TRUE(l.best_E_prime_speed_mps.has_value());
}

// Oracle: the trim solver's thrust over a fine scan of speeds has its minimum at the reported speed.
TEST(TrimLimits, BestSpeedHasTheLeastTrimThrust) {
    for (double alpha_F_deg : {0.0, 6.0}) {
        phugoid::Aircraft ac = mirage();
        ac.thrust_angle_rad = alpha_F_deg * deg;
        const auto atm = phugoid::isa(9000.0);
        const phugoid::TrimLimits l = phugoid::trim_limits(ac, atm, g0);
        ASSERT_TRUE(l.best_E_prime_speed_mps.has_value());
        const double V_best = *l.best_E_prime_speed_mps;
        double least = 1e300, V_least = 0.0;
        for (double V = 0.8 * V_best; V <= 1.2 * V_best; V += 1e-4 * V_best) {
            const phugoid::TrimResult t = phugoid::trim(ac, atm, V, g0);
            ASSERT_EQ(t.status, phugoid::TrimStatus::ok);
            if (t.thrust_N < least) least = t.thrust_N, V_least = V;
        }
        EXPECT_NEAR(V_least / V_best, 1.0, 1e-3) << "alpha_F = " << alpha_F_deg;
        // At least thrust, with alpha_F = 0, C_L is near sqrt(CD0/k) (the drag polar's best L/D).
        if (alpha_F_deg == 0.0) {
            const double CL = phugoid::trim(ac, atm, V_best, g0).CL;
            EXPECT_NEAR(CL / std::sqrt(ac.CD0 / ac.k), 1.0, 0.05);
        }
    }
}

// Guards against a 5 m/s case "trimming" at 87.9 deg silently with exit 0.
TEST(TrimLimits, AnalyzeWarnsOfATrimAbove30DegWithoutAlphaMax) {
    // The Mirage without its alpha_max.
    const std::string path = testing::TempDir() + "mirage-no-alpha-max.yaml";
    std::ofstream(path) << "aircraft:\n  mass: 7400 kg\n  wing_area: 36 m^2\n  CL0: 0\n  CL_alpha: 2.2 /rad\n"
                           "  CD0: 0.015\n  k: 0.4\n  engine: subsonic_jet\n"
                           "condition:\n  altitude: 0 m\n  speed: 5 m/s\n";
    const Result r = run({"analyze", path, "--format", "table"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("above 30 deg"), std::string::npos) << r.err;
    const Result fine = run({"analyze", path, "--set", "condition.speed=200 m/s", "--format", "table"});
    EXPECT_EQ(fine.err.find("warning"), std::string::npos) << fine.err;
}

TEST(TrimLimits, AnalyzeReportsBothSpeedsInTableAndJson) {
    const Result t = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.alpha_max=5 deg", "--set",
                          "condition.speed=100 m/s", "--format", "table"});
    EXPECT_NE(t.code, 0);
    EXPECT_NE(t.out.find("least speed (at α_max)"), std::string::npos) << t.out;
    EXPECT_NE(t.err.find("the least speed that trims at alpha_max is"), std::string::npos) << t.err;
    const Result j = run({"analyze", config("mirage-iii.yaml"), "--format", "json"});
    ASSERT_EQ(j.code, 0) << j.err;
    const nlohmann::json doc = nlohmann::json::parse(j.out);
    // alpha_max = 26 deg: C_L = 1, C_D = 0.415, so V = sqrt(2 m g/(rho_0 S (1 + 0.415 tan 26 deg))).
    const double tan26 = std::tan(26.0 * deg);
    EXPECT_REL(doc["trim"]["min_speed_mps"].get<double>(),
               std::sqrt(2.0 * 7400.0 * 9.80665 / (1.225 * 36.0 * (1.0 + 0.415 * tan26))), 1e-6);
    EXPECT_GT(doc["trim"]["best_E_prime_speed_mps"].get<double>(), 50.0);
}

}  // namespace
