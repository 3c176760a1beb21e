// Numeric hazards (issue 6): inputs that are legal but extreme must give a defined outcome, never a
// NaN or infinity presented as a result.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/outcome_text.hpp"
#include "io/render.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using phugoid::test::matrix_exponential;

// The notes' Mirage III at sea level and 200 m/s.
Case mirage_case() { return test::aircraft_case(test::mirage(), test::level_flight(0.0, 200.0)); }

// A model with the phugoid's structure whose cubic is (s - s1)((s - a)^2 + b^2), g = 9.80665.
LinearModel model_with_roots(double s1, double a, double b) {
    const double A1 = -(s1 + 2.0 * a), A2 = 2.0 * a * s1 + a * a + b * b, A3 = -s1 * (a * a + b * b);
    const double V = 200.0, g = 9.80665;
    LinearModel m;
    m.speed_mps = V;
    m.gravity_mps2 = g;
    m.U_V = -A1;
    m.U_H = 0.0;
    m.U_gamma = -g / V;
    m.Gamma_H = A3 / (V * m.U_V);
    m.Gamma_V = (A2 + V * m.Gamma_H) / (g / V);
    return m;
}

double max_relative_error(const FreeResponse& fr, const Eigen::Matrix3d& A, bool modal_sum) {
    double worst = 0.0;
    for (double t : {0.0, 10.0, 100.0, 300.0, 1000.0}) {
        const Eigen::Vector3d exact = matrix_exponential(A * t) * fr.x0;
        Eigen::Vector3d got;
        if (modal_sum) {
            const Roots& r = fr.roots;
            for (int i = 0; i < 3; ++i) {
                const VariableResponse& v = (*fr.variables)[static_cast<std::size_t>(i)];
                got(i) = v.A * std::exp(r.s1 * t) + std::exp(r.a * t) * (*v.B * std::cos(r.b * t) + *v.C * std::sin(r.b * t));
            }
        } else {
            got = evaluate(fr, t);
        }
        for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(got(i) - exact(i)) / std::abs(fr.x0(i)));
    }
    return worst;
}

TEST(NearCoincidentRoots, WellSeparatedRootsUseTheCoefficients) {
    const LinearModel m = model_with_roots(-0.01, -0.01, 0.01);
    const Roots r = solve_characteristic(characteristic(m));
    const FreeResponse fr = free_response(m.A(), r, {0.01, 10.0, 0.001});
    EXPECT_FALSE(fr.ill_conditioned);
    EXPECT_NEAR(fr.root_separation, 0.01 / std::hypot(0.01, 0.01), 1e-9);
    EXPECT_LT(max_relative_error(fr, m.A(), true), 1e-10);
}

// Guards the fallback: near a triple root the modal coefficients lose digits (the roots themselves
// are only good to ~eps^(1/3)), so the time history must come from e^{At} x0.
TEST(NearCoincidentRoots, AreDetectedAndTheHistoryStaysExact) {
    const LinearModel m = model_with_roots(-0.01, -0.01, 1e-8);
    const Roots r = solve_characteristic(characteristic(m));
    const FreeResponse fr = free_response(m.A(), r, {0.01, 10.0, 0.001});
    EXPECT_TRUE(fr.ill_conditioned);
    EXPECT_LT(fr.root_separation, 1e-3);
    EXPECT_GT(max_relative_error(fr, m.A(), true), 1e-6);  // the coefficients are not to be trusted here
    EXPECT_LT(max_relative_error(fr, m.A(), false), 1e-12);
    // And the output says so.
    Analysis an;
    an.name = "degenerate";
    an.model = m;
    an.characteristic = characteristic(m);
    an.roots = r;
    an.responses.push_back(fr);
    const nlohmann::json j = io::analysis_json(an);
    EXPECT_EQ(j.at("responses").at(0).at("ill_conditioned"), true);
}

TEST(NearCoincidentRoots, RepeatedRealRootsStillHaveAHistory) {
    // (s + 0.01)^2 (s + 0.05): the exponential sum is not a basis, e^{At} x0 still is.
    LinearModelInput in;
    const double A1 = 0.07, A2 = 0.0011, A3 = 0.000005;
    in.speed_mps = 200.0;
    in.U_V = -A1;
    in.U_gamma = -9.80665 / 200.0;
    in.Gamma_H = A3 / (200.0 * in.U_V);
    in.Gamma_V = (A2 + 200.0 * in.Gamma_H) / (9.80665 / 200.0);
    const LinearModel m = linear_model_from_input(in);
    const Roots r = solve_characteristic(characteristic(m));
    const FreeResponse fr = free_response(m.A(), r, {0.01, 0.0, 0.0});
    EXPECT_TRUE(fr.ill_conditioned);
    const Eigen::Vector3d x = evaluate(fr, 100.0);
    const Eigen::Vector3d exact = matrix_exponential(m.A() * 100.0) * fr.x0;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(i), exact(i), 1e-12 * std::abs(exact(i)) + 1e-15);
}

TEST(ExtremeInputs, TinyMassIsNoTrimNotNaN) {
    for (double mass : {1e-300, 1e-310}) {
        Case c = mirage_case();
        c.aircraft->mass_kg = mass;
        const Analysis an = analyze(c);
        EXPECT_FALSE(an.ok()) << mass;
        EXPECT_NE(io::status_text(an), "ok");
    }
}

TEST(ExtremeInputs, HugeMassIsNoTrim) {
    Case c = mirage_case();
    c.aircraft->mass_kg = 1e308;
    const Analysis an = analyze(c);
    EXPECT_FALSE(an.ok());
    EXPECT_EQ(an.trim->status, TrimStatus::no_solution);
}

TEST(ExtremeInputs, DenormalDragIsNoTrimNotInfinity) {
    Case c = mirage_case();
    c.aircraft->CD0 = 1e-310;
    c.aircraft->k = 0.0;
    const Analysis an = analyze(c);
    EXPECT_FALSE(an.ok());
    EXPECT_EQ(an.trim->status, TrimStatus::degenerate);
    EXPECT_NE(io::trim_failure_text(*an.trim, false).find("degenerate trim"), std::string::npos);
}

TEST(ExtremeInputs, AlphaNearNinetyDegreesStillSatisfiesTheTrim) {
    // Without alpha_max, 10 m/s needs the thrust to carry most of the weight: alpha_e > 80 deg.
    Case c = mirage_case();
    c.condition->speed_mps = 10.0;
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.ok());
    const TrimResult& t = *an.trim;
    EXPECT_GT(t.alpha_rad, 80.0 * std::numbers::pi / 180.0);
    const double q_S = 0.5 * 1.225 * 10.0 * 10.0 * 36.0;
    const double weight = 7400.0 * 9.80665;
    // cos(alpha_e) ~ 0.13 amplifies rounding in F_e = q S C_D / cos: a few 1e-9 of the weight.
    EXPECT_NEAR(t.thrust_N * std::sin(t.alpha_rad) + q_S * t.CL, weight, 1e-8 * weight);
    EXPECT_NEAR(t.thrust_N * std::cos(t.alpha_rad), q_S * t.CD, 1e-8 * weight);
    EXPECT_TRUE(std::isfinite(an.roots.s1));
}

TEST(ExtremeInputs, AlphaMaxBelowTheTrimIsNoTrim) {
    Case c = mirage_case();
    c.aircraft->alpha_max_rad = 2.0 * std::numbers::pi / 180.0;  // trim needs 2.12221 deg
    const Analysis an = analyze(c);
    EXPECT_FALSE(an.ok());
    EXPECT_EQ(io::status_text(an), "no_trim: alpha 2.122 deg > alpha_max 2 deg");
}

TEST(ExtremeInputs, LayerBoundaryUsesTheLayerAbove) {
    // rho_H jumps at 11 km (the lapse rate does): at the boundary the model is the stratosphere's.
    Case c = mirage_case();
    c.condition->altitude_m = 11000.0;
    const Analysis at = analyze(c);
    c.condition->altitude_m = 11000.0 + 1e-6;
    const Analysis above = analyze(c);
    c.condition->altitude_m = 11000.0 - 1e-6;
    const Analysis below = analyze(c);
    ASSERT_TRUE(at.ok() && above.ok() && below.ok());
    // Isothermal layer: rho_H = -g/(R T) with T = 216.65 K; the troposphere's is -(g/R - 0.0065)/T.
    EXPECT_NEAR(at.atmosphere->rho_H_per_m, -9.80665 / (287.05287 * 216.65), 1e-15);
    EXPECT_NEAR(below.atmosphere->rho_H_per_m, -(9.80665 / 287.05287 - 0.0065) / 216.65, 1e-12);
    EXPECT_NEAR(at.atmosphere->density_kg_m3, below.atmosphere->density_kg_m3, 1e-9);
    EXPECT_NEAR(at.roots.b, above.roots.b, 1e-9 * at.roots.b);
    EXPECT_NEAR(at.roots.s1, above.roots.s1, 1e-6 * std::abs(at.roots.s1));
}

TEST(ExtremeInputs, HugeLinearModelEntryIsRejectedByTheLoader) {
    const std::string text =
        "linear_model: {speed: 200 m/s, U_V: -1e300, U_H: 0, U_gamma: -0.049, Gamma_V: 0.097, Gamma_H: -5.9e-6}\n";
    try {
        io::load_case_from_strings({"huge.yaml"}, {text});
        FAIL() << "accepted";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.yaml:1:37: linear_model.U_V: expected a number, got \"-1e300\" (must be within +-1e6"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
