// The per-root damping table (damp() of MATLAB and python-control): the definitions on roots
// chosen by hand, and the table and JSON of a real case.
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "io/render.hpp"
#include "io/render_damp.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

// (s + 2)(s^2 + 2 s + 5): s = -2, -1 +- 2i.
TEST(Damp, StableRootsByDefinition) {
    phugoid::Roots r;
    r.kind = phugoid::RootsKind::oscillatory;
    r.s1 = -2.0, r.a = -1.0, r.b = 2.0;
    const auto d = phugoid::io::damp(r);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_DOUBLE_EQ(d[0].natural_frequency_rad_s, 2.0);
    EXPECT_DOUBLE_EQ(*d[0].damping_ratio, 1.0);
    EXPECT_DOUBLE_EQ(*d[0].time_constant_s, 0.5);
    EXPECT_FALSE(d[0].period_s.has_value());
    EXPECT_DOUBLE_EQ(*d[0].time_to_half_s, std::log(2.0) / 2.0);
    for (int i : {1, 2}) {
        EXPECT_DOUBLE_EQ(d[static_cast<std::size_t>(i)].natural_frequency_rad_s, std::sqrt(5.0));
        EXPECT_DOUBLE_EQ(*d[static_cast<std::size_t>(i)].damping_ratio, 1.0 / std::sqrt(5.0));
        EXPECT_DOUBLE_EQ(*d[static_cast<std::size_t>(i)].time_constant_s, 1.0);
        EXPECT_DOUBLE_EQ(*d[static_cast<std::size_t>(i)].period_s, std::numbers::pi);
        EXPECT_DOUBLE_EQ(*d[static_cast<std::size_t>(i)].time_to_half_s, std::log(2.0));
        EXPECT_FALSE(d[static_cast<std::size_t>(i)].time_to_double_s.has_value());
    }
    EXPECT_EQ(d[1].s.imag(), 2.0);
    EXPECT_EQ(d[2].s.imag(), -2.0);
}

// A growing real root has zeta = -1 (python-control: -sign(s)), a negative time constant and a time
// to double; a root at the origin has neither zeta nor a time constant (no division by zero).
TEST(Damp, UnstableAndZeroRealRoots) {
    phugoid::Roots r;
    r.kind = phugoid::RootsKind::real;
    r.s1 = 0.0, r.s2 = 0.1, r.s3 = -0.5;
    const auto d = phugoid::io::damp(r);
    EXPECT_FALSE(d[0].damping_ratio.has_value());
    EXPECT_FALSE(d[0].time_constant_s.has_value());
    EXPECT_FALSE(d[0].time_to_half_s || d[0].time_to_double_s);
    EXPECT_DOUBLE_EQ(*d[1].damping_ratio, -1.0);
    EXPECT_DOUBLE_EQ(*d[1].time_constant_s, -10.0);
    EXPECT_DOUBLE_EQ(*d[1].time_to_double_s, std::log(2.0) / 0.1);
    EXPECT_DOUBLE_EQ(*d[2].damping_ratio, 1.0);
}

// The JSON's roots are the eigenvalues of A (Eigen's solver, independent of the cubic's Cardano).
TEST(Damp, MirageJsonRootsAreTheEigenvaluesOfA) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["damp"].size(), 3u);
    Eigen::Matrix3d A;
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t k = 0; k < 3; ++k)
            A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = j["linear_model"]["A"][i][k].get<double>();
    const Eigen::Vector3cd ev = eigenvalues(A);
    for (const auto& root : j["damp"]) {
        const std::complex<double> s(root["re"].get<double>(), root["im"].get<double>());
        double nearest = 1e300;
        for (int i = 0; i < 3; ++i) nearest = std::min(nearest, std::abs(ev(i) - s));
        EXPECT_LT(nearest, 1e-9 * std::abs(s));
        EXPECT_NEAR(root["natural_frequency_rad_s"].get<double>(), std::abs(s), 1e-15);
        EXPECT_NEAR(root["damping_ratio"].get<double>(), -s.real() / std::abs(s), 1e-14);
    }
    const Result t = run({"analyze", config("mirage-iii.yaml"), "--format", "table"});
    EXPECT_NE(t.out.find("Roots one by one"), std::string::npos);
    EXPECT_NE(t.out.find("a − ib (phugoid)"), std::string::npos);
}

}  // namespace
