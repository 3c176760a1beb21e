// The analytic free response (notes §10.3) against the matrix exponential, the initial
// conditions rebuilt from the coefficients, the amplitude-phase forms, and the mode shapes'
// independence of the initial condition.
#include <algorithm>
#include <array>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/response.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

constexpr double rad_to_deg = 180.0 / pi;

struct ResponseCase {
    std::string name;
    phugoid::LinearModel model;
    Eigen::Vector3d x0;
};

// GoogleTest prints the case by its name, not as bytes.
void PrintTo(const ResponseCase& c, std::ostream* os) { *os << c.name; }

phugoid::LinearModel trimmed_model(const phugoid::Aircraft& ac, const phugoid::Condition& cond) {
    // Evaluated at test registration: a failed trim gives a zero model, which ModelIsAFlightModel rejects.
    return phugoid::analyze(aircraft_case(ac, cond)).model.value_or(phugoid::LinearModel{});
}

std::vector<ResponseCase> response_cases() {
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    const phugoid::LinearModel sea = trimmed_model(mirage(), level_flight(0.0, 200.0));
    const phugoid::LinearModel strat = trimmed_model(mirage(), level_flight(12000.0, 200.0));
    const phugoid::LinearModel bus = phugoid::linear_model_from_input(airbus());
    return {
        {"MirageSeaLevelSpeed", sea, {0.01, 0.0, 0.0}},
        {"MirageSeaLevelMixed", sea, {-0.004, 25.0, 0.003}},
        {"Mirage12km", strat, {0.05, 30.0, 0.0}},
        {"AirbusCaseA", bus, {0.01, 0.0, 0.0}},
        {"AirbusCaseB", bus, {0.0, 100.0, 0.0}},
        {"AirbusCaseC", bus, {0.01, 10.0, 0.01745}},
        {"ConstantDensity", trimmed_model(mirage(), constant), {0.01, 10.0, 0.0}},
        {"Ramjet", trimmed_model(with_engine(2.0, 1.0), level_flight(9000.0, 200.0)), {0.01, 10.0, 0.0}},
        {"Turboprop", trimmed_model(with_engine(-1.0, 1.0), level_flight(3000.0, 120.0)), {0.0, 50.0, 0.01}},
        {"SyntheticUnstablePair", model_with_characteristic(cubic_with_pair(-0.01, 0.003, 0.05)), {0.01, 5.0, 0.0}},
        {"SyntheticThreeRealRoots", model_with_characteristic(cubic_with_real_roots(-0.01, -0.02, -0.05)),
         {0.01, 10.0, 0.001}},
        {"DraggyThreeRealRoots", trimmed_model(draggy_mirage(), level_flight(0.0, 80.0)), {0.02, -15.0, 0.002}},
    };
}

phugoid::FreeResponse response_of(const ResponseCase& rc) {
    const phugoid::Roots roots = phugoid::solve_characteristic(phugoid::characteristic(rc.model));
    return phugoid::free_response(rc.model.A(), roots, rc.x0);
}

bool oscillatory(const phugoid::FreeResponse& fr) { return fr.roots.kind == phugoid::RootsKind::oscillatory; }

class FreeResponseOf : public testing::TestWithParam<ResponseCase> {};

TEST_P(FreeResponseOf, ModelIsAFlightModel) {
    EXPECT_GT(GetParam().model.speed_mps, 0.0);
    EXPECT_GT(phugoid::characteristic(GetParam().model).A2, 0.0);
    EXPECT_TRUE(response_of(GetParam()).variables.has_value());
}

TEST_P(FreeResponseOf, MatchesMatrixExponential) {
    const ResponseCase& rc = GetParam();
    const phugoid::FreeResponse fr = response_of(rc);
    ASSERT_TRUE(fr.variables.has_value());
    const Eigen::Matrix3d A = rc.model.A();
    // Amplitude of each variable: max |x| over its history (exact, by the matrix exponential).
    Eigen::Vector3d amplitude = rc.x0.cwiseAbs();
    const Eigen::Matrix3d step = matrix_exponential(A * 2.0);
    Eigen::Vector3d x = rc.x0;
    for (int i = 0; i < 600; ++i) {
        x = step * x;
        amplitude = amplitude.cwiseMax(x.cwiseAbs());
    }
    for (double t : {0.0, 10.0, 60.0, 300.0, 1200.0}) {
        const Eigen::Vector3d exact = matrix_exponential(A * t) * rc.x0;
        const Eigen::Vector3d analytic = phugoid::evaluate(fr, t);
        for (int k = 0; k < 3; ++k)
            EXPECT_LE(std::abs(analytic(k) - exact(k)), 1e-9 * amplitude(k))
                << "t = " << t << " s, variable " << k << ": analytic " << show(analytic(k)) << ", expm "
                << show(exact(k)) << ", amplitude " << show(amplitude(k));
    }
}

TEST_P(FreeResponseOf, StoresInitialStateAndItsDerivatives) {
    const ResponseCase& rc = GetParam();
    const phugoid::FreeResponse fr = response_of(rc);
    const Eigen::Matrix3d A = rc.model.A();
    EXPECT_EQ(fr.x0, rc.x0);
    const Eigen::Vector3d x1 = A * rc.x0;
    const Eigen::Vector3d x2 = A * (A * rc.x0);
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(fr.x0_dot(k), x1(k), 1e-15 * (std::abs(x1(k)) + 1e-300)) << k;
        EXPECT_NEAR(fr.x0_ddot(k), x2(k), 1e-14 * std::abs(x2(k)) + 1e-300) << k;
    }
}

TEST_P(FreeResponseOf, CoefficientsRebuildTheInitialConditions) {
    // x0 = A + B, x0' = A s1 + a B + b C, x0'' = A s1^2 + (a^2 - b^2) B + 2ab C (misprint #3 corrected),
    // or with three real roots the sums of A_i s_i^n.
    const ResponseCase& rc = GetParam();
    const phugoid::FreeResponse fr = response_of(rc);
    ASSERT_TRUE(fr.variables.has_value());
    const phugoid::Roots& r = fr.roots;
    const Eigen::Matrix3d A = rc.model.A();
    const Eigen::Vector3d x1 = A * rc.x0;
    const Eigen::Vector3d x2 = A * x1;
    for (std::size_t k = 0; k < 3; ++k) {
        SCOPED_TRACE(testing::Message() << "variable " << k);
        const phugoid::VariableResponse& v = (*fr.variables)[k];
        const int i = static_cast<int>(k);
        std::array<double, 3> rebuilt{}, scale{};
        if (oscillatory(fr)) {
            ASSERT_TRUE(v.B && v.C);
            const double B = *v.B, C = *v.C, s1 = r.s1, a = r.a, b = r.b;
            rebuilt = {v.A + B, v.A * s1 + a * B + b * C, v.A * s1 * s1 + (a * a - b * b) * B + 2.0 * a * b * C};
            scale = {std::abs(v.A) + std::abs(B), std::abs(v.A * s1) + std::abs(a * B) + std::abs(b * C),
                     std::abs(v.A * s1 * s1) + std::abs((a * a - b * b) * B) + std::abs(2.0 * a * b * C)};
        } else {
            ASSERT_TRUE(v.A2 && v.A3);
            const double c1 = v.A, c2 = *v.A2, c3 = *v.A3;
            rebuilt = {c1 + c2 + c3, c1 * r.s1 + c2 * r.s2 + c3 * r.s3,
                       c1 * r.s1 * r.s1 + c2 * r.s2 * r.s2 + c3 * r.s3 * r.s3};
            scale = {std::abs(c1) + std::abs(c2) + std::abs(c3),
                     std::abs(c1 * r.s1) + std::abs(c2 * r.s2) + std::abs(c3 * r.s3),
                     std::abs(c1 * r.s1 * r.s1) + std::abs(c2 * r.s2 * r.s2) + std::abs(c3 * r.s3 * r.s3)};
        }
        const std::array<double, 3> expected{rc.x0(i), x1(i), x2(i)};
        for (std::size_t n = 0; n < 3; ++n)
            EXPECT_LE(std::abs(rebuilt[n] - expected[n]), 1e-11 * scale[n] + 1e-300)
                << "derivative " << n << ": rebuilt " << show(rebuilt[n]) << ", A^n x0 " << show(expected[n]);
    }
}

TEST_P(FreeResponseOf, AmplitudeAndPhaseForms) {
    const ResponseCase& rc = GetParam();
    const phugoid::FreeResponse fr = response_of(rc);
    ASSERT_TRUE(fr.variables.has_value());
    if (!oscillatory(fr)) {
        for (const phugoid::VariableResponse& v : *fr.variables) {
            EXPECT_FALSE(v.B || v.C || v.K || v.psi_rad || v.psi_cos_rad);
            EXPECT_TRUE(v.A2 && v.A3);
        }
        return;
    }
    const phugoid::Roots& r = fr.roots;
    for (std::size_t k = 0; k < 3; ++k) {
        SCOPED_TRACE(testing::Message() << "variable " << k);
        const phugoid::VariableResponse& v = (*fr.variables)[k];
        ASSERT_TRUE(v.B && v.C && v.K && v.psi_rad && v.psi_cos_rad);
        EXPECT_FALSE(v.A2 || v.A3);
        const double K = *v.K;
        EXPECT_REL(K, std::hypot(*v.B, *v.C), 1e-15);
        EXPECT_NEAR(K * std::sin(*v.psi_rad), *v.B, 1e-14 * K);
        EXPECT_NEAR(K * std::cos(*v.psi_rad), *v.C, 1e-14 * K);
        // psi_cos = 90 deg - psi (mod 360), and both lie in (-pi, pi].
        double d = std::fmod((*v.psi_cos_rad - (pi / 2.0 - *v.psi_rad)) * rad_to_deg, 360.0);
        if (d > 180.0) d -= 360.0;
        if (d <= -180.0) d += 360.0;
        EXPECT_NEAR(d, 0.0, 1e-12);
        EXPECT_GT(*v.psi_rad, -pi);
        EXPECT_LE(*v.psi_rad, pi);
        EXPECT_GT(*v.psi_cos_rad, -pi);
        EXPECT_LE(*v.psi_cos_rad, pi);
        // The sine and cosine forms describe the same history as evaluate().
        for (double t : {0.0, 37.0, 250.0}) {
            const double x = phugoid::evaluate(fr, t)(static_cast<int>(k));
            const double aperiodic = v.A * std::exp(r.s1 * t);
            const double sine = aperiodic + K * std::exp(r.a * t) * std::sin(r.b * t + *v.psi_rad);
            const double cosine = aperiodic + K * std::exp(r.a * t) * std::cos(r.b * t - *v.psi_cos_rad);
            const double scale = std::abs(v.A) + K;
            EXPECT_NEAR(sine, x, 1e-13 * scale) << "t = " << t;
            EXPECT_NEAR(cosine, x, 1e-13 * scale) << "t = " << t;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, FreeResponseOf, testing::ValuesIn(response_cases()),
                         [](const testing::TestParamInfo<ResponseCase>& case_info) { return case_info.param.name; });

TEST(FreeResponse, GuardsMisprint3SecondDerivativeLine) {
    // The notes print x0'' = A s1^2 + (a^2 + b^2) + 2ab C: it misses B and its sign, and does not
    // reproduce A^2 x0 (for Airbus case (a), variable V_hat, by more than 30 %).
    const phugoid::LinearModel m = phugoid::linear_model_from_input(airbus());
    const Eigen::Vector3d x0(0.01, 0.0, 0.0);
    const phugoid::Roots r = phugoid::solve_characteristic(phugoid::characteristic(m));
    const phugoid::FreeResponse fr = phugoid::free_response(m.A(), r, x0);
    const phugoid::VariableResponse& v = (*fr.variables)[0];
    const double x2 = (m.A() * m.A() * x0)(0);
    const double corrected = v.A * r.s1 * r.s1 + (r.a * r.a - r.b * r.b) * *v.B + 2.0 * r.a * r.b * *v.C;
    const double misprinted = v.A * r.s1 * r.s1 + (r.a * r.a + r.b * r.b) + 2.0 * r.a * r.b * *v.C;
    EXPECT_REL(corrected, x2, 1e-10);
    EXPECT_GT(std::abs(misprinted - x2), 0.3 * std::abs(x2));
}

TEST(FreeResponse, EvaluateAtZeroIsTheInitialState) {
    for (const ResponseCase& rc : response_cases()) {
        SCOPED_TRACE(rc.name);
        const phugoid::FreeResponse fr = response_of(rc);
        const Eigen::Vector3d x = phugoid::evaluate(fr, 0.0);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(x(k), rc.x0(k), 1e-12 * std::max(1.0, std::abs(rc.x0(k))));
    }
}

TEST(FreeResponse, RepeatedRealRootsHaveNoCoefficients) {
    // The three exponentials are not a basis then: absent, never a division by zero.
    phugoid::Roots r;
    r.kind = phugoid::RootsKind::real;
    r.s1 = -0.01;
    r.s2 = -0.02;
    r.s3 = -0.02;
    const phugoid::LinearModel m = model_with_characteristic(cubic_with_real_roots(-0.01, -0.02, -0.02));
    EXPECT_FALSE(phugoid::free_response(m.A(), r, {0.01, 0.0, 0.0}).variables.has_value());
    r.s2 = -0.01;
    r.s3 = -0.05;
    EXPECT_FALSE(phugoid::free_response(m.A(), r, {0.01, 0.0, 0.0}).variables.has_value());
}

TEST(FreeResponse, ModeShapesDoNotDependOnTheInitialCondition) {
    // Airbus cases (a), (b), (c) and two more: every amplitude ratio and phase difference agrees.
    const phugoid::Analysis an = phugoid::analyze(linear_case(
        airbus(), {perturbation(0.01, 0.0, 0.0), perturbation(0.0, 100.0, 0.0), perturbation(0.01, 10.0, 0.01745),
                   perturbation(-0.02, 3.0, -0.004), perturbation(0.0, 0.0, 0.01)}));
    ASSERT_EQ(an.responses.size(), 5u);
    auto wrapped = [](double rad) {
        double d = std::fmod(rad * rad_to_deg, 360.0);
        if (d > 180.0) d -= 360.0;
        if (d <= -180.0) d += 360.0;
        return d;
    };
    const auto& ref = *an.responses[0].variables;
    for (std::size_t p = 1; p < an.responses.size(); ++p) {
        SCOPED_TRACE(testing::Message() << "perturbation " << p);
        const auto& x = *an.responses[p].variables;
        for (std::size_t i = 0; i < 3; ++i) {
            for (std::size_t j = 0; j < 3; ++j) {
                if (i == j) continue;
                SCOPED_TRACE(testing::Message() << "variables " << i << " over " << j);
                EXPECT_REL(x[i].A / x[j].A, ref[i].A / ref[j].A, 1e-9);
                EXPECT_REL(*x[i].K / *x[j].K, *ref[i].K / *ref[j].K, 1e-9);
                EXPECT_NEAR(wrapped(*x[i].psi_rad - *x[j].psi_rad), wrapped(*ref[i].psi_rad - *ref[j].psi_rad), 1e-7);
                EXPECT_NEAR(wrapped(*x[i].psi_cos_rad - *x[j].psi_cos_rad),
                            wrapped(*ref[i].psi_cos_rad - *ref[j].psi_cos_rad), 1e-7);
            }
        }
    }
}

TEST(FreeResponse, ThreeRealRootsVandermondeOnKnownExponentials) {
    // x(t) = 1 e^{-0.01 t} + 2 e^{-0.02 t} - 0.5 e^{-0.05 t} for V_hat: the state built from A's
    // eigenvectors with these weights must give back the weights.
    const phugoid::LinearModel m = model_with_characteristic(cubic_with_real_roots(-0.01, -0.02, -0.05));
    const Eigen::Matrix3d A = m.A();
    const phugoid::Roots r = phugoid::solve_characteristic(phugoid::characteristic(m));
    ASSERT_EQ(r.kind, phugoid::RootsKind::real);
    const Eigen::Vector3d v1 = phugoid::eigenvector(A, r.s1).real();
    const Eigen::Vector3d v2 = phugoid::eigenvector(A, r.s2).real();
    const Eigen::Vector3d v3 = phugoid::eigenvector(A, r.s3).real();
    const Eigen::Vector3d x0 = 1.0 * v1 / v1(0) + 2.0 * v2 / v2(0) - 0.5 * v3 / v3(0);
    const phugoid::FreeResponse fr = phugoid::free_response(A, r, x0);
    ASSERT_TRUE(fr.variables.has_value());
    const phugoid::VariableResponse& v = (*fr.variables)[0];
    EXPECT_REL(v.A, 1.0, 1e-9);
    EXPECT_REL(v.A2, 2.0, 1e-9);
    EXPECT_REL(v.A3, -0.5, 1e-9);
}

TEST(FreeResponse, ZeroComponentHasNoPhase) {
    // K = 0: K sin(bt + psi) is zero for every psi, so there is no phase to report (atan2(0, 0)
    // would give psi = 0 or -0 and psi_cos = 90 or 180 deg, breaking psi_cos = 90 deg - psi).
    const phugoid::LinearModel sea = trimmed_model(mirage(), level_flight(0.0, 200.0));
    const phugoid::Roots r = phugoid::solve_characteristic(phugoid::characteristic(sea));
    ASSERT_EQ(r.kind, phugoid::RootsKind::oscillatory);
    const phugoid::FreeResponse fr = phugoid::free_response(sea.A(), r, Eigen::Vector3d::Zero());
    ASSERT_TRUE(fr.variables.has_value());
    for (const phugoid::VariableResponse& v : *fr.variables) {
        ASSERT_TRUE(v.K.has_value());
        EXPECT_EQ(*v.K, 0.0);
        EXPECT_FALSE(v.psi_rad.has_value());
        EXPECT_FALSE(v.psi_cos_rad.has_value());
    }
}

}  // namespace
