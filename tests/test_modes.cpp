// Roots of the characteristic cubic (against Eigen's eigenvalues, the cubic itself and Vieta),
// their identification by kind, mode characteristics, mode shapes and eigenvectors.
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/modes.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;
using cd = std::complex<double>;

constexpr double ln2 = 0.69314718055994530942;
constexpr double rad_to_deg = 180.0 / pi;

struct ModelCase {
    std::string name;
    phugoid::LinearModel model;
};

// GoogleTest prints the case by its name, not as bytes.
void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.name; }

phugoid::LinearModel trimmed_model(const phugoid::Aircraft& ac, const phugoid::Condition& cond) {
    // Evaluated when the tests are registered, outside any test: a failed trim shows up as a
    // zero model, which every test of it rejects.
    return phugoid::analyze(aircraft_case(ac, cond)).model.value_or(phugoid::LinearModel{});
}

std::vector<ModelCase> model_cases() {
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    return {
        {"MirageSeaLevel", trimmed_model(mirage(), level_flight(0.0, 200.0))},
        {"Mirage12km", trimmed_model(mirage(), level_flight(12000.0, 200.0))},
        {"MirageConstantDensity", trimmed_model(mirage(), constant)},
        {"Airbus", phugoid::linear_model_from_input(airbus())},
        {"AirbusPrintedGammaH", phugoid::linear_model_from_input(airbus(airbus_Gamma_H_printed))},
        {"Rocket", trimmed_model(with_engine(0.0, 0.0), level_flight(9000.0, 200.0))},
        {"Ramjet", trimmed_model(with_engine(2.0, 1.0), level_flight(9000.0, 200.0))},
        {"Turboprop", trimmed_model(with_engine(-1.0, 1.0), level_flight(3000.0, 120.0))},
        {"UnstableAperiodic", trimmed_model(with_engine(3.0, 1.0), level_flight(0.0, 200.0))},
        {"DraggyThreeRealRoots", trimmed_model(draggy_mirage(), level_flight(0.0, 80.0))},
        {"SyntheticThreeRealRoots", model_with_characteristic(cubic_with_real_roots(-0.01, -0.02, -0.05))},
        {"SyntheticUnstablePair", model_with_characteristic(cubic_with_pair(-0.01, 0.003, 0.05))},
    };
}

std::array<cd, 3> eigen_eigenvalues(const Eigen::Matrix3d& A) {
    const EigenPairs solver = eigen_pairs(A);
    EXPECT_TRUE(solver.ok);
    const Eigen::Vector3cd ev = solver.values;
    return {ev(0), ev(1), ev(2)};
}

double root_scale(const std::array<cd, 3>& roots) {
    double s = 0.0;
    for (const cd& r : roots) s = std::max(s, std::abs(r));
    return s;
}

class RootsOf : public testing::TestWithParam<ModelCase> {};

TEST_P(RootsOf, ModelIsAFlightModel) {
    // Guards the other tests of this suite against a failed trim (a zero model has zero roots).
    EXPECT_GT(GetParam().model.speed_mps, 0.0);
    EXPECT_GT(phugoid::characteristic(GetParam().model).A2, 0.0);
}

TEST_P(RootsOf, MatchEigenSolverAsSets) {
    const phugoid::LinearModel& m = GetParam().model;
    const phugoid::Roots roots = phugoid::solve_characteristic(phugoid::characteristic(m));
    const std::array<cd, 3> ours = roots.eigenvalues();
    std::array<cd, 3> theirs = eigen_eigenvalues(m.A());
    const double scale = root_scale(theirs);
    // Pair each of our roots with the nearest unused eigenvalue: no order is assumed on either side.
    std::array<bool, 3> used{};
    for (const cd& r : ours) {
        std::size_t best = 3;
        for (std::size_t j = 0; j < 3; ++j)
            if (!used[j] && (best == 3 || std::abs(theirs[j] - r) < std::abs(theirs[best] - r))) best = j;
        ASSERT_LT(best, 3u);
        used[best] = true;
        EXPECT_LE(std::abs(theirs[best] - r), 1e-9 * scale)
            << "root " << show(r.real()) << " + " << show(r.imag()) << " i, eigenvalue " << show(theirs[best].real())
            << " + " << show(theirs[best].imag()) << " i";
    }
}

TEST_P(RootsOf, SatisfyTheCubic) {
    const phugoid::Characteristic c = phugoid::characteristic(GetParam().model);
    const phugoid::Roots roots = phugoid::solve_characteristic(c);
    for (const cd& s : roots.eigenvalues()) {
        const cd p = ((s + c.A1) * s + c.A2) * s + c.A3;
        const double scale = std::pow(std::abs(s), 3) + std::abs(c.A1) * std::norm(s) + std::abs(c.A2 * s) + std::abs(c.A3);
        EXPECT_LE(std::abs(p), 1e-14 * scale) << "s = " << show(s.real()) << " + " << show(s.imag()) << " i";
    }
}

TEST_P(RootsOf, SatisfyVieta) {
    const phugoid::Characteristic c = phugoid::characteristic(GetParam().model);
    const phugoid::Roots r = phugoid::solve_characteristic(c);
    const std::array<cd, 3> s = r.eigenvalues();
    const double scale = root_scale(s);
    const cd sum = s[0] + s[1] + s[2];
    const cd pairs = s[0] * s[1] + s[0] * s[2] + s[1] * s[2];
    const cd product = s[0] * s[1] * s[2];
    EXPECT_LE(std::abs(sum - -c.A1), 1e-13 * scale) << show(sum.real()) << " vs " << show(-c.A1);
    EXPECT_LE(std::abs(pairs - c.A2), 1e-13 * scale * scale) << show(pairs.real()) << " vs " << show(c.A2);
    EXPECT_LE(std::abs(product - -c.A3), 1e-13 * scale * scale * scale) << show(product.real()) << " vs " << show(-c.A3);
    if (r.kind == phugoid::RootsKind::oscillatory) {
        // The notes' forms: s1 + 2a = -A1, 2 a s1 + a^2 + b^2 = A2, s1 (a^2 + b^2) = -A3.
        EXPECT_LE(std::abs(r.s1 + 2.0 * r.a + c.A1), 1e-13 * scale);
        EXPECT_LE(std::abs(2.0 * r.a * r.s1 + r.a * r.a + r.b * r.b - c.A2), 1e-13 * scale * scale);
        EXPECT_LE(std::abs(r.s1 * (r.a * r.a + r.b * r.b) + c.A3), 1e-13 * scale * scale * scale);
    }
}

TEST_P(RootsOf, AreIdentifiedByKind) {
    const phugoid::Characteristic c = phugoid::characteristic(GetParam().model);
    const phugoid::Roots r = phugoid::solve_characteristic(c);
    const std::array<cd, 3> s = r.eigenvalues();
    EXPECT_EQ(s[0], cd(r.s1, 0.0));
    if (r.kind == phugoid::RootsKind::oscillatory) {
        EXPECT_GT(r.b, 0.0);
        EXPECT_EQ(s[1], cd(r.a, r.b));
        EXPECT_EQ(s[2], cd(r.a, -r.b));
        EXPECT_EQ(r.s2, 0.0);
        EXPECT_EQ(r.s3, 0.0);
        // Exactly one eigenvalue of A is real.
        int real_count = 0;
        for (const cd& e : eigen_eigenvalues(GetParam().model.A()))
            if (e.imag() == 0.0) ++real_count;
        EXPECT_EQ(real_count, 1);
    } else {
        EXPECT_EQ(r.a, 0.0);
        EXPECT_EQ(r.b, 0.0);
        EXPECT_GE(r.s2, r.s3);
        EXPECT_EQ(s[1], cd(r.s2, 0.0));
        EXPECT_EQ(s[2], cd(r.s3, 0.0));
        // s1 is the root nearest the aperiodic estimate -A3/A2.
        const double estimate = -c.A3 / c.A2;
        EXPECT_LE(std::abs(r.s1 - estimate), std::abs(r.s2 - estimate));
        EXPECT_LE(std::abs(r.s1 - estimate), std::abs(r.s3 - estimate));
    }
}

TEST_P(RootsOf, EigenvectorsSatisfyAvEqualsLambdaV) {
    const Eigen::Matrix3d A = GetParam().model.A();
    const Eigen::Matrix3cd Ac = A.cast<cd>();
    const phugoid::Roots r = phugoid::solve_characteristic(phugoid::characteristic(GetParam().model));
    for (const cd& lambda : r.eigenvalues()) {
        const Eigen::Vector3cd v = phugoid::eigenvector(A, lambda);
        ASSERT_GT(v.norm(), 0.0);
        const double residual = (Ac * v - lambda * v).norm();
        EXPECT_LE(residual, 1e-12 * A.norm() * v.norm())
            << "lambda = " << show(lambda.real()) << " + " << show(lambda.imag()) << " i, residual " << show(residual);
    }
}

INSTANTIATE_TEST_SUITE_P(Models, RootsOf, testing::ValuesIn(model_cases()),
                         [](const testing::TestParamInfo<ModelCase>& case_info) { return case_info.param.name; });

TEST(Roots, ThreeRealRootsIdentifiedByTheAperiodicEstimate) {
    const phugoid::Characteristic c = cubic_with_real_roots(-0.01, -0.02, -0.05);
    EXPECT_REL(c.A1, 0.08, 1e-15);
    EXPECT_REL(c.A2, 0.0017, 1e-15);
    EXPECT_REL(c.A3, 1e-5, 1e-15);
    const phugoid::Roots r = phugoid::solve_characteristic(c);
    ASSERT_EQ(r.kind, phugoid::RootsKind::real);
    EXPECT_REL(r.s1, -0.01, 1e-12);  // -A3/A2 = -0.00588: nearest -0.01
    EXPECT_REL(r.s2, -0.02, 1e-12);
    EXPECT_REL(r.s3, -0.05, 1e-12);
    const phugoid::ModeCharacteristics m = phugoid::characterize(r);
    EXPECT_EQ(m.stability, phugoid::Stability::stable);
    EXPECT_FALSE(m.period_s.has_value());
    EXPECT_FALSE(m.damping_ratio.has_value());
    EXPECT_FALSE(m.natural_frequency_rad_s.has_value());
    EXPECT_FALSE(m.time_to_half_s.has_value());
    EXPECT_FALSE(m.cycles_to_half.has_value());
    EXPECT_REL(m.time_to_half_aperiodic_s, ln2 / 0.01, 1e-12);
}

TEST(Roots, ThreeRealRootsWithTheAperiodicOneInTheMiddleOrUnstable) {
    // Guards against taking the largest or the smallest real root as s1.
    {
        const phugoid::Roots r = phugoid::solve_characteristic(cubic_with_real_roots(-0.3, -0.001, -0.5));
        ASSERT_EQ(r.kind, phugoid::RootsKind::real);
        EXPECT_REL(r.s1, -0.001, 1e-10);
        EXPECT_REL(r.s2, -0.3, 1e-12);
        EXPECT_REL(r.s3, -0.5, 1e-12);
    }
    {
        const phugoid::Roots r = phugoid::solve_characteristic(cubic_with_real_roots(-0.05, 0.01, -0.02));
        ASSERT_EQ(r.kind, phugoid::RootsKind::real);
        EXPECT_REL(r.s1, 0.01, 1e-12);  // -A3/A2 = 0.033
        EXPECT_REL(r.s2, -0.02, 1e-12);
        EXPECT_REL(r.s3, -0.05, 1e-12);
        const phugoid::ModeCharacteristics m = phugoid::characterize(r);
        EXPECT_EQ(m.stability, phugoid::Stability::unstable);
        EXPECT_REL(m.time_to_double_aperiodic_s, ln2 / 0.01, 1e-12);
        EXPECT_FALSE(m.time_to_half_aperiodic_s.has_value());
    }
}

TEST(Roots, DraggyAircraftHasThreeRealRoots) {
    const phugoid::Analysis an = phugoid::analyze(aircraft_case(draggy_mirage(), level_flight(0.0, 80.0)));
    ASSERT_TRUE(an.ok());
    EXPECT_LT(an.trim->E_prime, 1.0);
    ASSERT_EQ(an.roots.kind, phugoid::RootsKind::real);
    EXPECT_FALSE(an.shapes.phugoid.has_value());
    EXPECT_FALSE(an.modes.period_s.has_value());
    EXPECT_FALSE(an.approximations.a.exact.has_value());
    EXPECT_FALSE(an.approximations.a.rel_error().has_value());
}

TEST(Roots, ZeroA3GivesAnExactZeroRoot) {
    // Constant density: a root at the origin, exactly, and no division by it.
    for (const auto& c : {phugoid::Characteristic{0.0210547, 4.770263e-3, 0.0}, phugoid::Characteristic{0.08, 0.0012, 0.0},
                          phugoid::Characteristic{0.01, 0.0001, 0.0}}) {
        const phugoid::Roots r = phugoid::solve_characteristic(c);
        EXPECT_EQ(r.s1, 0.0);
        const phugoid::ModeCharacteristics m = phugoid::characterize(r);
        EXPECT_FALSE(m.time_to_half_aperiodic_s.has_value());
        EXPECT_FALSE(m.time_to_double_aperiodic_s.has_value());
    }
    // The second is s (s + 0.02)(s + 0.06): three real roots, and s1 is the one at the origin.
    const phugoid::Roots r = phugoid::solve_characteristic({0.08, 0.0012, 0.0});
    EXPECT_EQ(r.kind, phugoid::RootsKind::real);
    EXPECT_EQ(r.s1, 0.0);
    EXPECT_REL(r.s2, -0.02, 1e-12);
    EXPECT_REL(r.s3, -0.06, 1e-12);
}

TEST(Roots, RamjetIsNeutrallyStable) {
    // n_V = 2, n_rho = 1: A1 = A3 = 0, so s1 = 0 and a = 0 exactly.
    const phugoid::Analysis an = phugoid::analyze(aircraft_case(with_engine(2.0, 1.0), level_flight(9000.0, 200.0)));
    ASSERT_TRUE(an.ok());
    EXPECT_EQ(an.roots.kind, phugoid::RootsKind::oscillatory);
    EXPECT_EQ(an.roots.s1, 0.0);
    EXPECT_EQ(an.roots.a, 0.0);
    EXPECT_REL(an.roots.b, std::sqrt(an.characteristic.A2), 1e-14);
    EXPECT_EQ(an.modes.stability, phugoid::Stability::neutral);
    EXPECT_FALSE(an.modes.time_to_half_s.has_value());
    EXPECT_FALSE(an.modes.time_to_double_s.has_value());
    EXPECT_FALSE(an.modes.cycles_to_half.has_value());
    EXPECT_FALSE(an.modes.time_to_half_aperiodic_s.has_value());
    EXPECT_EQ(an.modes.damping_ratio, 0.0);
    EXPECT_REL(an.modes.period_s, 2.0 * pi / an.roots.b, 1e-14);
    // The rel_error of a does not exist when the exact a is 0.
    EXPECT_FALSE(an.approximations.a.rel_error().has_value());
}

TEST(Roots, UnstablePairHasADoublingTime) {
    const phugoid::Roots r = phugoid::solve_characteristic(cubic_with_pair(-0.01, 0.003, 0.05));
    ASSERT_EQ(r.kind, phugoid::RootsKind::oscillatory);
    EXPECT_REL(r.s1, -0.01, 1e-12);
    EXPECT_REL(r.a, 0.003, 1e-11);
    EXPECT_REL(r.b, 0.05, 1e-12);
    const phugoid::ModeCharacteristics m = phugoid::characterize(r);
    EXPECT_EQ(m.stability, phugoid::Stability::unstable);
    EXPECT_REL(m.time_to_double_s, ln2 / 0.003, 1e-11);
    EXPECT_FALSE(m.time_to_half_s.has_value());
    EXPECT_FALSE(m.cycles_to_half.has_value());
    EXPECT_REL(m.damping_ratio, -0.003 / std::hypot(0.003, 0.05), 1e-11);
    EXPECT_REL(m.time_to_half_aperiodic_s, ln2 / 0.01, 1e-12);
}

TEST(Roots, UnstableAperiodicRootWithAStablePair) {
    const phugoid::Roots r = phugoid::solve_characteristic(cubic_with_pair(0.004, -0.01, 0.07));
    ASSERT_EQ(r.kind, phugoid::RootsKind::oscillatory);
    EXPECT_REL(r.s1, 0.004, 1e-12);
    const phugoid::ModeCharacteristics m = phugoid::characterize(r);
    EXPECT_EQ(m.stability, phugoid::Stability::unstable);
    EXPECT_REL(m.time_to_double_aperiodic_s, ln2 / 0.004, 1e-12);
    EXPECT_FALSE(m.time_to_half_aperiodic_s.has_value());
    EXPECT_REL(m.time_to_half_s, ln2 / 0.01, 1e-11);
}

TEST(Characterize, FormulasOfAStablePair) {
    phugoid::Roots r;
    r.kind = phugoid::RootsKind::oscillatory;
    r.s1 = -0.0035;
    r.a = -0.0088;
    r.b = 0.0747;
    const phugoid::ModeCharacteristics m = phugoid::characterize(r);
    const double omega = std::sqrt(0.0088 * 0.0088 + 0.0747 * 0.0747);
    EXPECT_EQ(m.stability, phugoid::Stability::stable);
    EXPECT_REL(m.period_s, 2.0 * pi / 0.0747, 1e-15);
    EXPECT_REL(m.natural_frequency_rad_s, omega, 1e-15);
    EXPECT_REL(m.damping_ratio, 0.0088 / omega, 1e-15);
    EXPECT_REL(m.time_to_half_s, ln2 / 0.0088, 1e-15);
    EXPECT_REL(m.cycles_to_half, ln2 * 0.0747 / (2.0 * pi * 0.0088), 1e-14);
    EXPECT_REL(m.time_to_half_aperiodic_s, ln2 / 0.0035, 1e-15);
    EXPECT_FALSE(m.time_to_double_s.has_value());
    EXPECT_FALSE(m.time_to_double_aperiodic_s.has_value());
}

double wrap_180(double deg) {
    double r = std::fmod(deg, 360.0);
    if (r <= -180.0) r += 360.0;
    if (r > 180.0) r -= 360.0;
    return r;
}

struct ShapeCase {
    std::string name;
    phugoid::Case c;
};

// GoogleTest prints the case by its name, not as bytes.
void PrintTo(const ShapeCase& c, std::ostream* os) { *os << c.name; }

std::vector<ShapeCase> shape_cases() {
    return {
        {"AirbusCaseA", linear_case(airbus(), {perturbation(0.01, 0.0, 0.0)})},
        {"AirbusCaseC", linear_case(airbus(), {perturbation(0.01, 10.0, 0.01745)})},
        {"MirageSeaLevel", aircraft_case(mirage(), level_flight(0.0, 200.0), {perturbation(0.01, 0.0, 0.0)})},
        {"Mirage12km", aircraft_case(mirage(), level_flight(12000.0, 200.0), {perturbation(0.05, 30.0, 0.0)})},
        {"Turboprop", aircraft_case(with_engine(-1.0, 1.0), level_flight(3000.0, 120.0), {perturbation(0.0, 50.0, 0.01)})},
    };
}

class ModeShapesOf : public testing::TestWithParam<ShapeCase> {};

TEST_P(ModeShapesOf, AperiodicRatiosEqualFreeResponseAmplitudes) {
    const phugoid::Analysis an = phugoid::analyze(GetParam().c);
    ASSERT_TRUE(an.ok());
    const auto& x = an.responses.at(0).variables.value();
    const phugoid::AperiodicShape& s = an.shapes.aperiodic;
    EXPECT_REL(s.H_over_V, x[1].A / x[0].A, 1e-9);
    EXPECT_REL(s.H_over_gamma, x[1].A / x[2].A, 1e-9);
    EXPECT_REL(s.V_over_gamma, x[0].A / x[2].A, 1e-9);
}

TEST_P(ModeShapesOf, PhugoidRatiosAndPhasesEqualFreeResponse) {
    const phugoid::Analysis an = phugoid::analyze(GetParam().c);
    ASSERT_TRUE(an.ok());
    ASSERT_TRUE(an.shapes.phugoid.has_value());
    const auto& x = an.responses.at(0).variables.value();
    const phugoid::PhugoidShape& s = *an.shapes.phugoid;
    EXPECT_REL(s.H_over_V, *x[1].K / *x[0].K, 1e-9);
    EXPECT_REL(s.H_over_gamma, *x[1].K / *x[2].K, 1e-9);
    EXPECT_REL(s.V_over_gamma, *x[0].K / *x[2].K, 1e-9);
    auto sine_phase_difference = [&](std::size_t i, std::size_t j) {
        return wrap_180((*x[i].psi_rad - *x[j].psi_rad) * rad_to_deg);
    };
    ASSERT_TRUE(s.phase_H_minus_V_deg && s.phase_H_minus_gamma_deg && s.phase_gamma_minus_V_deg);
    EXPECT_NEAR(*s.phase_H_minus_V_deg, sine_phase_difference(1, 0), 1e-7);
    EXPECT_NEAR(*s.phase_H_minus_gamma_deg, sine_phase_difference(1, 2), 1e-7);
    EXPECT_NEAR(*s.phase_gamma_minus_V_deg, sine_phase_difference(2, 0), 1e-7);
    for (double p : {*s.phase_H_minus_V_deg, *s.phase_H_minus_gamma_deg, *s.phase_gamma_minus_V_deg}) {
        EXPECT_GT(p, -180.0);
        EXPECT_LE(p, 180.0);
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, ModeShapesOf, testing::ValuesIn(shape_cases()),
                         [](const testing::TestParamInfo<ShapeCase>& case_info) { return case_info.param.name; });

TEST(ModeShapes, AirbusPhaseOfHeightOverSpeed) {
    // Sine-form psi_H - psi_V = -90.8852 - 93.4854 = -184.371 deg, wrapped to (-180, 180]: 175.629 deg.
    // (The cosine-form difference mod 360 is 184.371 deg, docs/model.md §3.3.)
    const phugoid::Analysis an = phugoid::analyze(linear_case(airbus()));
    ASSERT_TRUE(an.shapes.phugoid.has_value());
    EXPECT_PRINTED(*an.shapes.phugoid->phase_H_minus_V_deg, 175.629);
    EXPECT_PRINTED(*an.shapes.phugoid->H_over_V, 4081.21);
    EXPECT_PRINTED(*an.shapes.aperiodic.H_over_V, 16483.2);
}

TEST(ModeShapes, PhugoidPhaseMatchesEigenSolverEigenvector) {
    // Independent oracle for the sign: Eigen's eigenvector w of a + ib (b > 0) gives
    // psi_H - psi_V = arg(w_H / w_V), since x_j = Re(c w_j e^{(a+ib)t}) = |c w_j| e^{at} sin(bt + arg(c w_j) + 90 deg).
    // Guards against eigenvector() returning the conjugate (Eigen's cross() conjugates complex results).
    for (const phugoid::LinearModel& m :
         {phugoid::linear_model_from_input(airbus()), phugoid::analyze(aircraft_case(mirage(), level_flight(0.0, 200.0))).model.value()}) {
        const EigenPairs solver = eigen_pairs(m.A());
        Eigen::Index k = 0;
        for (Eigen::Index i = 0; i < 3; ++i)
            if (solver.values(i).imag() > 0.0) k = i;
        const Eigen::Vector3cd w = solver.vectors.col(k);
        const phugoid::Roots r = phugoid::solve_characteristic(phugoid::characteristic(m));
        const phugoid::ModeShapes s = phugoid::mode_shapes(m.A(), r);
        ASSERT_TRUE(s.phugoid.has_value());
        EXPECT_NEAR(*s.phugoid->phase_H_minus_V_deg, std::arg(w(1) / w(0)) * rad_to_deg, 1e-6);
        EXPECT_NEAR(*s.phugoid->phase_H_minus_gamma_deg, std::arg(w(1) / w(2)) * rad_to_deg, 1e-6);
        EXPECT_NEAR(*s.phugoid->phase_gamma_minus_V_deg, std::arg(w(2) / w(0)) * rad_to_deg, 1e-6);
        EXPECT_REL(*s.phugoid->H_over_V, std::abs(w(1) / w(0)), 1e-9);
    }
}

TEST(ModeShapes, AbsentPhugoidForThreeRealRoots) {
    const phugoid::LinearModel m = model_with_characteristic(cubic_with_real_roots(-0.01, -0.02, -0.05));
    const phugoid::Roots r = phugoid::solve_characteristic(phugoid::characteristic(m));
    const phugoid::ModeShapes s = phugoid::mode_shapes(m.A(), r);
    EXPECT_FALSE(s.phugoid.has_value());
    // The aperiodic eigenvector still exists: H/V from A v = s1 v, row 2: V_e gamma = s1 H.
    const Eigen::Vector3cd v = phugoid::eigenvector(m.A(), r.s1);
    ASSERT_TRUE(s.aperiodic.H_over_V.has_value());
    EXPECT_REL(*s.aperiodic.H_over_V, (v(1) / v(0)).real(), 1e-12);
    EXPECT_REL(*s.aperiodic.H_over_gamma, 200.0 / r.s1, 1e-10);
}

}  // namespace

TEST(Roots, CubicScaledFarOutOfRangeGivesTheScaledRoots) {
    // Guards the range checks of the written-out complex quotient and modulus: at these scales the
    // cubic's values in the pair's Newton steps leave their range (|f| ~ s^3 < 2^-300 or > 2^300)
    // and must go to the library's scaled arithmetic, and still be right.
    const double s1 = -0.0021, a = -0.0094, b = 0.0963;
    const double w2 = a * a + b * b;
    for (const double scale : {1.0, 0x1p-150, 0x1p150}) {
        const phugoid::Characteristic c{-(s1 + 2.0 * a) * scale, (2.0 * a * s1 + w2) * scale * scale,
                                        -s1 * w2 * scale * scale * scale};
        const phugoid::Roots r = phugoid::solve_characteristic(c);
        ASSERT_EQ(r.kind, phugoid::RootsKind::oscillatory);
        EXPECT_REL(r.s1, s1 * scale, 1e-12);
        EXPECT_REL(r.a, a * scale, 1e-12);
        EXPECT_REL(r.b, b * scale, 1e-12);
        const phugoid::ModeCharacteristics m = phugoid::characterize(r);
        EXPECT_REL(m.natural_frequency_rad_s, std::sqrt(w2) * scale, 1e-12);
        EXPECT_REL(m.damping_ratio, -a / std::sqrt(w2), 1e-12);
    }
}

namespace {

using namespace phugoid::test;

// Engines whose factor 2 n_rho - n_V vanishes, so A3 = g^2 rho_H (n_V - 2 n_rho)/(V_e E') = 0
// (docs/model.md §1.5): the rocket (0, 0) and the ramjet (2, 1).
struct NeutralEngine {
    const char* name;
    double n_V, n_rho;
};
constexpr NeutralEngine neutral_engines[] = {{"rocket", 0.0, 0.0}, {"ramjet", 2.0, 1.0}};

TEST(Roots, VanishingEngineFactorGivesExactlyZeroA3AndS1) {
    for (const NeutralEngine& e : neutral_engines) {
        for (const double altitude : {0.0, 3000.0, 9000.0}) {
            for (const double speed : {100.0, 150.0, 250.0, 400.0}) {
                SCOPED_TRACE(std::string(e.name) + " at " + std::to_string(altitude) + " m, " + std::to_string(speed) + " m/s");
                const phugoid::Analysis an =
                    phugoid::analyze(aircraft_case(with_engine(e.n_V, e.n_rho), level_flight(altitude, speed)));
                ASSERT_TRUE(an.ok());
                EXPECT_EQ(an.characteristic.A3, 0.0);
                EXPECT_FALSE(std::signbit(an.characteristic.A3));
                EXPECT_EQ(an.roots.s1, 0.0);
                EXPECT_EQ(an.modes.stability, phugoid::Stability::neutral);
                EXPECT_FALSE(an.modes.time_to_double_aperiodic_s.has_value());
                EXPECT_FALSE(an.modes.time_to_half_aperiodic_s.has_value());
                EXPECT_FALSE(an.modes.time_to_double_s.has_value());
            }
        }
    }
}

TEST(Roots, RocketAnalyzeIsNeutralWithoutATimeToDouble) {
    // The case: at 250 m/s the difference V (U_V Gamma_H - U_H Gamma_V) left s1 ~ 8e-19
    // and called the aircraft unstable.
    for (const char* speed : {"100", "250"}) {
        const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.engine=rocket", "--set",
                              std::string("condition.speed=") + speed, "--set", "condition.altitude=3000"},
                             true);
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_NE(r.out.find("neutral"), std::string::npos) << r.out;
        EXPECT_EQ(r.out.find("UNSTABLE"), std::string::npos) << r.out;
        EXPECT_EQ(r.out.find("DOUBLE"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("Roots (neutral)"), std::string::npos) << r.out;
        EXPECT_NE(r.out.find("aperiodic mode                  neutral (s1 = 0)"), std::string::npos) << r.out;
    }
    const Result j = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.engine=rocket", "--set",
                          "condition.speed=250", "--set", "condition.altitude=3000", "--format", "json"});
    ASSERT_EQ(j.code, 0) << j.err;
    EXPECT_NE(j.out.find("\"A3\": 0.0"), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"s1\": 0.0"), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"stability\": \"neutral\""), std::string::npos) << j.out;
    EXPECT_NE(j.out.find("\"time_to_double_aperiodic_s\": null"), std::string::npos) << j.out;
}

TEST(Roots, RocketAndRamjetSweepRowsHaveZeroA3AndS1) {
    const Result r = run({"sweep", config("mirage-iii.yaml"), "--vary", "aircraft.engine=rocket,ramjet", "--vary",
                          "condition.altitude=0:9000:3000", "--vary", "condition.speed=100:250:50", "--format", "csv",
                          "--columns", "A3,s1"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::vector<std::string> rows;
    for (std::size_t at = 0; at < r.out.size();) {
        const std::size_t end = r.out.find('\n', at);
        rows.push_back(r.out.substr(at, end - at));
        at = end == std::string::npos ? r.out.size() : end + 1;
    }
    ASSERT_EQ(rows.size(), 1u + 2u * 4u * 4u) << r.out;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        const std::string& row = rows[i];
        EXPECT_EQ(row, "0,0");
    }
}

TEST(Roots, RocketResponseAndStepSeeAnExactlyNeutralAperiodicMode) {
    const std::vector<std::string> rocket = {"--set", "aircraft.engine=rocket", "--set", "condition.speed=250", "--set",
                                             "condition.altitude=3000"};
    std::vector<std::string> response = {"response", config("mirage-iii.yaml")};
    response.insert(response.end(), rocket.begin(), rocket.end());
    const Result r = run(response, true);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("s1 = 0: the aperiodic mode neither decays nor grows (neutral)"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("unstable"), std::string::npos) << r.out;

    std::vector<std::string> step = {"step", config("mirage-iii.yaml"), "--dthrust", "0.1"};
    step.insert(step.end(), rocket.begin(), rocket.end());
    const Result s = run(step, true);
    ASSERT_EQ(s.code, 0) << s.err;
    EXPECT_NE(s.out.find("No new equilibrium: A is singular (A3 = 0)"), std::string::npos) << s.out;
    EXPECT_EQ(s.out.find("unstable"), std::string::npos) << s.out;
}

TEST(Characterize, ARootWithinRoundingOfZeroIsNeutral) {
    // The roots' scale is |a + ib| = 0.05: 1e-18 is 2e-17 of it, well below one ulp's relative size.
    phugoid::Roots r;
    r.kind = phugoid::RootsKind::oscillatory;
    r.a = -0.01;
    r.b = 0.049;
    for (const double noise : {8.15763e-19, -5.3e-19, 0.0}) {
        r.s1 = noise;
        const phugoid::ModeCharacteristics m = phugoid::characterize(r);
        EXPECT_EQ(m.stability, phugoid::Stability::neutral) << noise;
        EXPECT_FALSE(m.time_to_double_aperiodic_s.has_value()) << noise;
        EXPECT_FALSE(m.time_to_half_aperiodic_s.has_value()) << noise;
        EXPECT_REL(m.time_to_half_s, ln2 / 0.01, 1e-15);
    }
    // A real (non-noise) slow root keeps its sign: 1e-9 is 2e-8 of the scale.
    r.s1 = 1e-9;
    EXPECT_EQ(phugoid::characterize(r).stability, phugoid::Stability::unstable);
    EXPECT_REL(phugoid::characterize(r).time_to_double_aperiodic_s, ln2 / 1e-9, 1e-15);
    r.s1 = -1e-9;
    EXPECT_EQ(phugoid::characterize(r).stability, phugoid::Stability::stable);
    // The pair's real part too: a = 1e-19 is an undamped phugoid, no time to double.
    r.s1 = -0.003;
    r.a = 1e-19;
    const phugoid::ModeCharacteristics m = phugoid::characterize(r);
    EXPECT_EQ(m.stability, phugoid::Stability::neutral);
    EXPECT_FALSE(m.time_to_double_s.has_value());
    EXPECT_FALSE(m.time_to_half_s.has_value());
    // Three real roots: a middle one at 1e-19 is neutral.
    phugoid::Roots real;
    real.kind = phugoid::RootsKind::real;
    real.s1 = -0.02;
    real.s2 = 1e-19;
    real.s3 = -0.06;
    EXPECT_EQ(phugoid::characterize(real).stability, phugoid::Stability::neutral);
    real.s2 = 1e-6;
    EXPECT_EQ(phugoid::characterize(real).stability, phugoid::Stability::unstable);
}

}  // namespace
