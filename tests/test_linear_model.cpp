// The trim and the linear model: A and B against central finite differences of the nonlinear
// equations (phugoid::nonlinear_rates) at many conditions, the trim identities, A1..A3 against
// det(sI - A) and the physical closed forms of docs/model.md §1, and trim failures.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/atmosphere.hpp"
#include "core/linear_model.hpp"
#include "core/trim.hpp"
#include "io/outcome_text.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

struct FlightCase {
    std::string name;
    phugoid::Aircraft aircraft;
    phugoid::Condition condition;
};

// GoogleTest prints the case by its name, not as bytes.
void PrintTo(const FlightCase& c, std::ostream* os) { *os << c.name; }

std::vector<FlightCase> flight_cases() {
    std::vector<FlightCase> cases;
    cases.push_back({"SeaLevel", mirage(), level_flight(0.0, 200.0)});
    cases.push_back({"Stratosphere12km", mirage(), level_flight(12000.0, 200.0)});
    cases.push_back({"Altitude9000m", mirage(), level_flight(9000.0, 230.0)});
    phugoid::Aircraft up = mirage();
    up.thrust_angle_rad = 3.0 * deg;
    cases.push_back({"ThrustAngle3deg", up, level_flight(5000.0, 180.0)});
    phugoid::Aircraft down = mirage();
    down.thrust_angle_rad = -2.0 * deg;
    cases.push_back({"ThrustAngleMinus2deg", down, level_flight(5000.0, 180.0)});
    phugoid::Aircraft cambered = mirage();
    cambered.CL0 = 0.1;
    cases.push_back({"CL0", cambered, level_flight(3000.0, 150.0)});
    cases.push_back({"Rocket", with_engine(0.0, 0.0), level_flight(9000.0, 200.0)});
    cases.push_back({"Ramjet", with_engine(2.0, 1.0), level_flight(9000.0, 200.0)});
    cases.push_back({"SupersonicJet", with_engine(1.0, 1.0), level_flight(9000.0, 200.0)});
    cases.push_back({"SubsonicJet", with_engine(0.0, 1.0), level_flight(9000.0, 200.0)});
    cases.push_back({"Turbofan", with_engine(-0.5, 1.0), level_flight(9000.0, 200.0)});
    cases.push_back({"Turboprop", with_engine(-1.0, 1.0), level_flight(9000.0, 200.0)});
    phugoid::Condition hot = level_flight(9000.0, 200.0);
    hot.isa_offset_K = 15.0;
    cases.push_back({"IsaPlus15At9000m", with_engine(-0.5, 1.0), hot});
    phugoid::Condition hot_strat = level_flight(12000.0, 200.0);
    hot_strat.isa_offset_K = 15.0;
    cases.push_back({"IsaPlus15At12km", with_engine(1.0, 0.5), hot_strat});
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    cases.push_back({"ConstantDensity", mirage(), constant});
    phugoid::Condition constant_alt = level_flight(9000.0, 200.0);
    constant_alt.atmosphere = phugoid::AtmosphereModel::constant_density;
    cases.push_back({"ConstantDensityTurboprop", with_engine(-1.0, 1.0), constant_alt});
    // Awkward: a high trim alpha (23 deg) with the thrust line tilted up.
    phugoid::Aircraft slow = with_engine(-1.0, 1.0);
    slow.thrust_angle_rad = 4.0 * deg;
    cases.push_back({"HighAlpha", slow, level_flight(12000.0, 110.0)});
    phugoid::Condition mach = level_flight(12000.0, 0.0);
    mach.speed_mps.reset();
    mach.mach = 0.75;
    cases.push_back({"MachInput", with_engine(1.0, 1.0), mach});
    return cases;
}

struct Trimmed {
    phugoid::AtmosphereState atmosphere;
    phugoid::TrimResult trim;
    phugoid::LinearModel model;
};

Trimmed trim_and_linearize(const FlightCase& fc) {
    Trimmed t;
    t.atmosphere = phugoid::atmosphere_at(fc.condition);
    t.trim = phugoid::trim(fc.aircraft, t.atmosphere, phugoid::condition_speed(fc.condition, t.atmosphere), g0);
    t.model = phugoid::linearize(fc.aircraft, t.atmosphere, t.trim, g0);
    return t;
}

struct Jacobians {
    Eigen::Matrix3d A;
    Eigen::Matrix<double, 3, 2> B;
};

// Central differences of the nonlinear equations about the trim, one step per variable.
Jacobians finite_differences(const FlightCase& fc, const phugoid::TrimResult& trim) {
    const double state_step[3] = {1e-6, 1e-2, 1e-6};  // V_hat, H [m], gamma [rad]
    const double control_step[2] = {1e-6, 1e-6};      // alpha [rad], F_hat
    auto rates = [&](const Eigen::Vector3d& x, const Eigen::Vector2d& u) {
        return phugoid::nonlinear_rates(fc.aircraft, fc.condition, trim, x, u);
    };
    Jacobians j;
    for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d dx = Eigen::Vector3d::Zero();
        dx(k) = state_step[k];
        j.A.col(k) = (rates(dx, Eigen::Vector2d::Zero()) - rates(-dx, Eigen::Vector2d::Zero())) / (2.0 * state_step[k]);
    }
    for (int k = 0; k < 2; ++k) {
        Eigen::Vector2d du = Eigen::Vector2d::Zero();
        du(k) = control_step[k];
        j.B.col(k) = (rates(Eigen::Vector3d::Zero(), du) - rates(Eigen::Vector3d::Zero(), -du)) / (2.0 * control_step[k]);
    }
    return j;
}

// Rows 0 and 2 (d V_hat/dt and d gamma/dt, both in 1/s per unit of the column's variable) are
// compared relative to the column's largest such entry; a column whose entries are all zero, absolutely.
template <int Cols>
void expect_columns_match(const Eigen::Matrix<double, 3, Cols>& analytic, const Eigen::Matrix<double, 3, Cols>& fd,
                          double tol, double zero_tol, const char* what) {
    for (int c = 0; c < Cols; ++c) {
        const double scale = std::max({std::abs(analytic(0, c)), std::abs(analytic(2, c))});
        for (int r : {0, 2}) {
            SCOPED_TRACE(testing::Message() << what << "(" << r << ", " << c << "): analytic " << show(analytic(r, c))
                                            << ", finite difference " << show(fd(r, c)) << ", column scale "
                                            << show(scale));
            if (scale > 0.0)
                EXPECT_LE(std::abs(analytic(r, c) - fd(r, c)), tol * scale);
            else
                EXPECT_LE(std::abs(fd(r, c)), zero_tol);
        }
    }
}

class LinearModelAt : public testing::TestWithParam<FlightCase> {};

TEST_P(LinearModelAt, TrimSucceeds) {
    const Trimmed t = trim_and_linearize(GetParam());
    EXPECT_EQ(t.trim.status, phugoid::TrimStatus::ok);
    EXPECT_LT(std::abs(t.trim.residual), 1e-10);
    EXPECT_GT(t.trim.CL, 0.0);
}

TEST_P(LinearModelAt, TrimSatisfiesTheNonlinearEquations) {
    const FlightCase& fc = GetParam();
    const Trimmed t = trim_and_linearize(fc);
    const Eigen::Vector3d rates =
        phugoid::nonlinear_rates(fc.aircraft, fc.condition, t.trim, Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero());
    const double scale = g0 / t.trim.speed_mps;  // 1/s
    EXPECT_LE(std::abs(rates(0)), 1e-12 * scale) << show(rates(0));
    EXPECT_EQ(rates(1), 0.0);
    EXPECT_LE(std::abs(rates(2)), 1e-12 * scale) << show(rates(2));
}

TEST_P(LinearModelAt, TrimIdentities) {
    // docs/model.md §1: F_e cos(alpha_e + alpha_F) = q S C_D = m g/E', q S C_L = m g (1 - tan/E').
    const FlightCase& fc = GetParam();
    const Trimmed t = trim_and_linearize(fc);
    const phugoid::Aircraft& ac = fc.aircraft;
    const double V = t.trim.speed_mps;
    const double q = 0.5 * t.atmosphere.density_kg_m3 * V * V;
    const double theta = t.trim.alpha_rad + ac.thrust_angle_rad;
    const double weight = ac.mass_kg * g0;
    EXPECT_REL(t.trim.dynamic_pressure_Pa, q, 1e-14);
    EXPECT_REL(t.trim.CL, ac.CL0 + ac.CL_alpha_per_rad * t.trim.alpha_rad, 1e-14);
    EXPECT_REL(t.trim.CD, ac.CD0 + ac.k * t.trim.CL * t.trim.CL, 1e-14);
    EXPECT_REL(t.trim.CD_alpha_per_rad, 2.0 * ac.k * t.trim.CL * ac.CL_alpha_per_rad, 1e-14);
    EXPECT_REL(t.trim.E_prime, t.trim.CL / t.trim.CD + std::tan(theta), 1e-14);
    EXPECT_REL(t.trim.thrust_N * std::cos(theta), q * ac.wing_area_m2 * t.trim.CD, 1e-12);
    EXPECT_REL(t.trim.thrust_N * std::cos(theta), weight / t.trim.E_prime, 1e-10);
    EXPECT_REL(q * ac.wing_area_m2 * t.trim.CL, weight * (1.0 - std::tan(theta) / t.trim.E_prime), 1e-10);
    EXPECT_REL(t.trim.mach, V / std::sqrt(1.4 * 287.05287 * t.atmosphere.temperature_K), 1e-14);
}

TEST_P(LinearModelAt, AMatchesFiniteDifferences) {
    const FlightCase& fc = GetParam();
    const Trimmed t = trim_and_linearize(fc);
    const Jacobians fd = finite_differences(fc, t.trim);
    const Eigen::Matrix3d A = t.model.A();
    expect_columns_match<3>(A, fd.A, 1e-8, 1e-13, "A");  // observed <= 1e-9
    // The height row: dH/dt = V sin(gamma).
    EXPECT_EQ(A(1, 0), 0.0);
    EXPECT_EQ(A(1, 1), 0.0);
    EXPECT_EQ(A(1, 2), t.trim.speed_mps);
    EXPECT_EQ(fd.A(1, 0), 0.0);
    EXPECT_EQ(fd.A(1, 1), 0.0);
    EXPECT_REL(fd.A(1, 2), t.trim.speed_mps, 1e-9);
    EXPECT_EQ(A(2, 2), 0.0);
    EXPECT_LE(std::abs(fd.A(2, 2)), 1e-9 * g0 / t.trim.speed_mps);
}

TEST_P(LinearModelAt, BMatchesFiniteDifferences) {
    const FlightCase& fc = GetParam();
    const Trimmed t = trim_and_linearize(fc);
    const Jacobians fd = finite_differences(fc, t.trim);
    const auto B = t.model.B();
    ASSERT_TRUE(B.has_value());
    expect_columns_match<2>(*B, fd.B, 1e-8, 1e-13, "B");
    EXPECT_EQ((*B)(1, 0), 0.0);
    EXPECT_EQ((*B)(1, 1), 0.0);
    EXPECT_EQ(fd.B(1, 0), 0.0);
    EXPECT_EQ(fd.B(1, 1), 0.0);
}

TEST_P(LinearModelAt, CharacteristicIsDetOfSIMinusA) {
    const Trimmed t = trim_and_linearize(GetParam());
    const Eigen::Matrix3d A = t.model.A();
    const phugoid::Characteristic c = phugoid::characteristic(t.model);
    for (double s : {-0.2, -0.03, -0.004, 0.0, 0.002, 0.05, 0.7}) {
        SCOPED_TRACE(testing::Message() << "s = " << s);
        const double det = (s * Eigen::Matrix3d::Identity() - A).determinant();
        const double poly = ((s + c.A1) * s + c.A2) * s + c.A3;
        const double scale = std::abs(s * s * s) + std::abs(c.A1 * s * s) + std::abs(c.A2 * s) + std::abs(c.A3) +
                             std::abs(A(0, 2) * A(1, 2) * A(2, 1)) + std::abs(A(0, 1) * A(1, 2) * A(2, 0));
        EXPECT_LE(std::abs(det - poly), 1e-13 * scale) << "det " << show(det) << ", polynomial " << show(poly);
    }
    // Trace, sum of principal 2x2 minors, determinant.
    const double minors = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0) + A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0) +
                          A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    EXPECT_REL(c.A1, -A.trace(), 1e-14);
    EXPECT_REL(c.A2, minors, 1e-13);
    const double A3_scale = std::abs(A(0, 0) * A(1, 2) * A(2, 1)) + std::abs(A(0, 1) * A(1, 2) * A(2, 0));
    EXPECT_LE(std::abs(c.A3 - -A.determinant()), 1e-13 * A3_scale) << show(c.A3) << " vs " << show(-A.determinant());
}

TEST_P(LinearModelAt, CharacteristicMatchesPhysicalClosedForms) {
    const FlightCase& fc = GetParam();
    const Trimmed t = trim_and_linearize(fc);
    const phugoid::Characteristic c = phugoid::characteristic(t.model);
    const double V = t.trim.speed_mps, E = t.trim.E_prime, rho_H = t.atmosphere.rho_H_per_m;
    const double n_V = fc.aircraft.engine.n_V, n_rho = fc.aircraft.engine.n_rho;
    const double tE = std::tan(t.trim.alpha_rad + fc.aircraft.thrust_angle_rad) / E;
    const double A1 = (2.0 - n_V) * g0 / (V * E);
    const double A2 = g0 * ((2.0 * g0 / (V * V) - rho_H) * (1.0 - tE) + tE * (n_V * g0 / (V * V) - n_rho * rho_H));
    const double A3 = g0 * g0 * rho_H * (n_V - 2.0 * n_rho) / (V * E);
    const double A1_scale = (2.0 + std::abs(n_V)) * g0 / (V * E);
    const double A3_scale = g0 * g0 * std::abs(rho_H) * (std::abs(n_V) + 2.0 * std::abs(n_rho)) / (V * E);
    EXPECT_LE(std::abs(c.A1 - A1), 1e-13 * A1_scale) << show(c.A1) << " vs " << show(A1);
    EXPECT_REL(c.A2, A2, 1e-12);
    EXPECT_LE(std::abs(c.A3 - A3), 1e-12 * A3_scale) << show(c.A3) << " vs " << show(A3);
}

TEST_P(LinearModelAt, EntriesMatchClosedForms) {
    // docs/model.md §1, written out independently.
    const FlightCase& fc = GetParam();
    const Trimmed t = trim_and_linearize(fc);
    const phugoid::Aircraft& ac = fc.aircraft;
    const double V = t.trim.speed_mps, E = t.trim.E_prime, rho_H = t.atmosphere.rho_H_per_m;
    const double n_V = ac.engine.n_V, n_rho = ac.engine.n_rho;
    const double tn = std::tan(t.trim.alpha_rad + ac.thrust_angle_rad);
    const double aero = t.atmosphere.density_kg_m3 * ac.wing_area_m2 * V / (2.0 * ac.mass_kg);
    const phugoid::LinearModel& m = t.model;
    EXPECT_REL(m.U_gamma, -g0 / V, 1e-15);
    EXPECT_REL(m.Gamma_V, 2.0 * g0 / V + (n_V - 2.0) * g0 * tn / (V * E), 1e-13);
    EXPECT_REL(*m.U_F, g0 / (V * E), 1e-14);
    EXPECT_REL(*m.Gamma_F, g0 * tn / (V * E), 1e-13);
    EXPECT_REL(*m.Gamma_alpha, aero * ac.CL_alpha_per_rad + g0 / (V * E), 1e-13);
    EXPECT_REL(*m.U_alpha, -(aero * 2.0 * ac.k * t.trim.CL * ac.CL_alpha_per_rad + g0 * tn / (V * E)), 1e-13);
    EXPECT_REL(m.Gamma_H, rho_H * (g0 / V + (n_rho - 1.0) * g0 * tn / (V * E)), 1e-13);
    EXPECT_EQ(m.speed_mps, V);
    EXPECT_EQ(m.gravity_mps2, g0);
}

INSTANTIATE_TEST_SUITE_P(Conditions, LinearModelAt, testing::ValuesIn(flight_cases()),
                         [](const testing::TestParamInfo<FlightCase>& case_info) { return case_info.param.name; });

TEST(LinearModel, RamjetHasExactZeroEntries) {
    // U_V = 0 exactly for n_V = 2, U_H = 0 exactly for n_rho = 1: the ramjet is neutrally stable.
    const FlightCase ramjet{"Ramjet", with_engine(2.0, 1.0), level_flight(9000.0, 200.0)};
    const Trimmed t = trim_and_linearize(ramjet);
    EXPECT_EQ(t.model.U_V, 0.0);
    EXPECT_EQ(t.model.U_H, 0.0);
    EXPECT_EQ(phugoid::characteristic(t.model).A1, 0.0);
    EXPECT_EQ(phugoid::characteristic(t.model).A3, 0.0);
}

TEST(LinearModel, FromInputCopiesEntries) {
    phugoid::LinearModelInput in = airbus();
    in.U_alpha = -0.1;
    in.U_F = 0.01;
    in.Gamma_alpha = 1.3;
    in.Gamma_F = 4e-4;
    const phugoid::LinearModel m = phugoid::linear_model_from_input(in);
    Eigen::Matrix3d expected;
    expected << -5.88707e-3, 0.0, -4.90333e-2, 0.0, 0.0, 200.0, 9.74698e-2, -5.90646e-6, 0.0;
    EXPECT_EQ(m.A(), expected);
    ASSERT_TRUE(m.B().has_value());
    EXPECT_EQ((*m.B())(0, 0), -0.1);
    EXPECT_EQ((*m.B())(2, 1), 4e-4);
    EXPECT_FALSE(phugoid::linear_model_from_input(airbus()).B().has_value());
}

TEST(LinearModel, PressureAltitudeFollowsRealHeight) {
    phugoid::Condition c = level_flight(12000.0, 200.0);
    EXPECT_EQ(phugoid::pressure_altitude_at(c, 250.0), 12250.0);
    // Isothermal layer at ISA+15: dH = dz T_isa/T exactly.
    c.isa_offset_K = 15.0;
    EXPECT_REL(phugoid::pressure_altitude_at(c, 250.0) - 12000.0, 250.0 * 216.65 / 231.65, 1e-12);
    // Troposphere at ISA+15: dz = dH + (dT/L) ln(T_isa(H_e)/T_isa(H_e + dH)), L = 6.5 K/km.
    c.altitude_m = 9000.0;
    for (double dz : {-50.0, 50.0}) {
        const double dH = phugoid::pressure_altitude_at(c, dz) - 9000.0;
        const double T_e = 288.15 - 0.0065 * 9000.0, T_h = 288.15 - 0.0065 * (9000.0 + dH);
        EXPECT_REL(dH + 15.0 / 0.0065 * std::log(T_e / T_h), dz, 1e-8);
    }
}

TEST(Trim, AboveAlphaMaxIsReportedWithBothAngles) {
    phugoid::Aircraft ac = mirage();
    ac.alpha_max_rad = 5.0 * deg;
    const auto atm = phugoid::isa(12000.0);
    const phugoid::TrimResult t = phugoid::trim(ac, atm, 200.0, g0);
    EXPECT_EQ(t.status, phugoid::TrimStatus::alpha_above_max);
    EXPECT_NEAR(t.alpha_rad / deg, 8.224128, 5e-7);  // the trim itself is still reported
    EXPECT_DOUBLE_EQ(t.alpha_max_rad, 5.0 * deg);
    EXPECT_EQ(phugoid::io::trim_failure_text(t, false), "alpha 8.224 deg > alpha_max 5 deg");
}

TEST(Trim, BelowAlphaMaxIsOk) {
    phugoid::Aircraft ac = mirage();
    ac.alpha_max_rad = 26.0 * deg;
    const phugoid::TrimResult t = phugoid::trim(ac, phugoid::isa(12000.0), 200.0, g0);
    EXPECT_EQ(t.status, phugoid::TrimStatus::ok);
    EXPECT_EQ(phugoid::io::trim_failure_text(t, false), "");
}

TEST(Trim, NoSolutionWhenLiftCannotCarryTheWeight) {
    // Without drag no thrust is needed, so nothing but lift (at most C_Lalpha pi/2 = 3.46) holds the
    // weight; at 20 m/s m g/(q S) = 8.2. (With drag the model's thrust can always hold the weight as
    // alpha_e approaches 90 deg.)
    phugoid::Aircraft ac = mirage();
    ac.CD0 = 0.0;
    ac.k = 0.0;
    const phugoid::TrimResult t = phugoid::trim(ac, phugoid::isa(0.0), 20.0, g0);
    EXPECT_EQ(t.status, phugoid::TrimStatus::no_solution);
    EXPECT_FALSE(t.thrust_exceeds_weight_at_zero_lift);
    EXPECT_NE(phugoid::io::trim_failure_text(t, false).find("even at alpha near 90 deg"), std::string::npos);
}

TEST(Trim, NoSolutionWhenThrustAloneExceedsTheWeight) {
    // Thrust line 80 deg up: at zero lift the thrust balancing C_D0 already carries more than the weight.
    phugoid::Aircraft ac = mirage();
    ac.thrust_angle_rad = 80.0 * deg;
    const phugoid::TrimResult t = phugoid::trim(ac, phugoid::isa(0.0), 200.0, g0);
    EXPECT_EQ(t.status, phugoid::TrimStatus::no_solution);
    EXPECT_TRUE(t.thrust_exceeds_weight_at_zero_lift);
    EXPECT_NE(phugoid::io::trim_failure_text(t, false).find("exceeds the weight at zero lift"), std::string::npos);
}

TEST(Trim, NoSolutionAtAVanishingSpeed) {
    const phugoid::TrimResult t = phugoid::trim(mirage(), phugoid::isa(0.0), 1e-4, g0);
    EXPECT_EQ(t.status, phugoid::TrimStatus::no_solution);
}

TEST(Trim, MachInputUsesTheLocalSpeedOfSound) {
    for (double H : {0.0, 9000.0, 12000.0}) {
        SCOPED_TRACE(testing::Message() << "H = " << H << " m");
        phugoid::Condition c = level_flight(H, 0.0);
        c.speed_mps.reset();
        c.mach = 0.6;
        const auto atm = phugoid::atmosphere_at(c);
        const double expected = 0.6 * std::sqrt(1.4 * 287.05287 * atm.temperature_K);
        EXPECT_REL(phugoid::condition_speed(c, atm), expected, 1e-14);
        const phugoid::TrimResult t = phugoid::trim(mirage(), atm, phugoid::condition_speed(c, atm), g0);
        EXPECT_REL(t.speed_mps, expected, 1e-14);
        EXPECT_REL(t.mach, 0.6, 1e-14);
    }
    phugoid::Condition c = level_flight(12000.0, 0.0);
    c.speed_mps.reset();
    c.mach = 0.6;
    EXPECT_PRINTED(phugoid::condition_speed(c, phugoid::atmosphere_at(c)), 177.0417);  // 0.6 x 295.0695
}

TEST(Trim, SpeedInputIsUsedAsIs) {
    const phugoid::Condition c = level_flight(12000.0, 123.0);
    EXPECT_EQ(phugoid::condition_speed(c, phugoid::atmosphere_at(c)), 123.0);
}

}  // namespace
