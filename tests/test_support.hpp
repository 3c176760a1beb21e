// Helpers shared by the tests: the notes' aircraft and cases, relative comparisons that print both
// values on failure, and the in-process command runner.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli/app.hpp"
#include "core/case.hpp"
#include "core/linear_model.hpp"

namespace phugoid::test {

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg = pi / 180.0;
inline constexpr double g0 = 9.80665;  // m/s^2, written here: tests never import core/constants.hpp

// The notes' Mirage III (App. 1): C_L = alpha/26 with alpha in degrees, subsonic jet.
inline Aircraft mirage() {
    Aircraft ac;
    ac.mass_kg = 7400.0;
    ac.wing_area_m2 = 36.0;
    ac.CL_alpha_per_rad = (180.0 / 26.0) / pi;
    ac.CD0 = 0.015;
    ac.k = 0.4;
    ac.engine = Engine{0.0, 1.0, "subsonic_jet"};
    return ac;
}

inline Condition level_flight(double altitude_m, double speed_mps) {
    Condition c;
    c.altitude_m = altitude_m;
    c.speed_mps = speed_mps;
    c.gravity_mps2 = g0;
    return c;
}

inline Perturbation perturbation(double dV_hat, double dH_m, double gamma_rad) {
    Perturbation p;
    p.dV_hat = dV_hat;
    p.dH_m = dH_m;
    p.gamma_rad = gamma_rad;
    return p;
}

inline Case aircraft_case(const Aircraft& ac, const Condition& c, std::vector<Perturbation> perturbations = {}) {
    Case k;
    k.name = "test";
    k.aircraft = ac;
    k.condition = c;
    k.perturbations = std::move(perturbations);
    return k;
}

// The notes' Airbus, given as a matrix (docs/model.md §3.3).
inline constexpr double airbus_Gamma_H = -5.90646e-6;          // the value the printed roots need
inline constexpr double airbus_Gamma_H_printed = -5.190645e-6;  // the notes' misprint #10
inline LinearModelInput airbus(double Gamma_H = airbus_Gamma_H) {
    LinearModelInput m;
    m.speed_mps = 200.0;
    m.U_V = -5.88707e-3;
    m.U_H = 0.0;
    m.U_gamma = -4.90333e-2;
    m.Gamma_V = 9.74698e-2;
    m.Gamma_H = Gamma_H;
    m.gravity_mps2 = g0;
    return m;
}

inline Aircraft with_engine(double n_V, double n_rho) {
    Aircraft ac = mirage();
    ac.engine = Engine{n_V, n_rho, ""};
    return ac;
}

// A very draggy Mirage: at sea level and 80 m/s E' = 0.78 and the phugoid pair has split into
// two real roots.
inline Aircraft draggy_mirage() {
    Aircraft ac = mirage();
    ac.CD0 = 0.6;
    return ac;
}

// The cubic (s - r1)(s - r2)(s - r3).
inline Characteristic cubic_with_real_roots(double r1, double r2, double r3) {
    return {-(r1 + r2 + r3), r1 * r2 + r1 * r3 + r2 * r3, -r1 * r2 * r3};
}
// The cubic (s - s1)((s - a)^2 + b^2).
inline Characteristic cubic_with_pair(double s1, double a, double b) {
    const double w2 = a * a + b * b;
    return {-(s1 + 2.0 * a), w2 + 2.0 * a * s1, -s1 * w2};
}

// A linear model at 200 m/s whose cubic is c: U_gamma = -g/V and Gamma_V = 2g/V as in flight,
// U_V, Gamma_H and U_H solved from A1 = -U_V, A2 = -V Gamma_H - U_gamma Gamma_V,
// A3 = V (U_V Gamma_H - U_H Gamma_V).
inline LinearModel model_with_characteristic(const Characteristic& c) {
    LinearModel m;
    m.speed_mps = 200.0;
    m.gravity_mps2 = g0;
    m.U_V = -c.A1;
    m.U_gamma = -g0 / 200.0;
    m.Gamma_V = 2.0 * g0 / 200.0;
    m.Gamma_H = (-m.U_gamma * m.Gamma_V - c.A2) / 200.0;
    m.U_H = (m.U_V * m.Gamma_H - c.A3 / 200.0) / m.Gamma_V;
    return m;
}

inline Case linear_case(const LinearModelInput& m, std::vector<Perturbation> perturbations = {}) {
    Case k;
    k.name = "test";
    k.linear_model = m;
    k.perturbations = std::move(perturbations);
    return k;
}

inline std::string show(double x) {
    std::ostringstream out;
    out << std::setprecision(17) << x;
    return out.str();
}

// Passes when |actual - expected| <= tol |expected| (so an expected 0 needs an exact 0).
struct RelNear {
    ::testing::AssertionResult operator()(const char* actual_expr, const char* expected_expr, const char*,
                                          double actual, double expected, double tol) const {
        const double err = std::abs(actual - expected);
        if (err <= tol * std::abs(expected)) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << actual_expr << " = " << show(actual) << "\n  expected " << expected_expr << " = "
               << show(expected) << "\n  relative error " << show(err / std::abs(expected))
               << " > tolerance " << show(tol);
    }
    ::testing::AssertionResult operator()(const char* actual_expr, const char* expected_expr, const char* tol_expr,
                                          const std::optional<double>& actual, double expected, double tol) const {
        if (!actual)
            return ::testing::AssertionFailure()
                   << actual_expr << " is absent\n  expected " << expected_expr << " = " << show(expected);
        return (*this)(actual_expr, expected_expr, tol_expr, *actual, expected, tol);
    }
};

// Half a unit in the last digit of a printed decimal such as "-3.50827e-3" or "15591.2".
inline double half_unit_in_last_digit(std::string_view text) {
    const std::size_t e = text.find_first_of("eE");
    const std::string_view mantissa = text.substr(0, e);
    const int exponent = e == std::string_view::npos ? 0 : std::stoi(std::string(text.substr(e + 1)));
    const std::size_t dot = mantissa.find('.');
    const int decimals = dot == std::string_view::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

// Passes when actual rounds to the printed value: |actual - printed| <= half a unit in its last
// digit (plus 1e-12 relative for the binary representation of the literal).
struct PrintedNear {
    const char* printed_text;
    ::testing::AssertionResult operator()(const char* actual_expr, const char*, double actual,
                                          double printed) const {
        const double half_unit = half_unit_in_last_digit(printed_text);
        const double err = std::abs(actual - printed);
        if (err <= half_unit + 1e-12 * std::abs(printed)) return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure()
               << actual_expr << " = " << show(actual) << "\n  does not round to the printed " << printed_text
               << " (|difference| " << show(err) << " > half a unit in the last digit " << show(half_unit)
               << "; relative " << show(err / std::abs(printed)) << ")";
    }
    ::testing::AssertionResult operator()(const char* actual_expr, const char* printed_expr,
                                          const std::optional<double>& actual, double printed) const {
        if (!actual)
            return ::testing::AssertionFailure() << actual_expr << " is absent\n  expected the printed " << printed_text;
        return (*this)(actual_expr, printed_expr, *actual, printed);
    }
};

// `phugoid ARGS...` run in-process: its exit code and what it wrote to stdout and stderr.
struct Result {
    int code;
    std::string out, err;
};
inline Result run(std::vector<std::string> args, bool terminal = false) {
    args.insert(args.begin(), "phugoid");
    std::ostringstream out, err;
    const int code = phugoid::cli::run(args, {out, err, terminal});
    return {code, out.str(), err.str()};
}

// A scratch directory of the running test's own, created if need be: phugoid-test-<suite>.<test>
// in the temporary directory. CTest runs each test in a process of its own, in parallel, so a
// directory that several tests share can be removed or rewritten under one of them.
inline std::filesystem::path test_scratch_dir() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      (std::string("phugoid-test-") + test->test_suite_name() + "." + test->name());
    std::filesystem::create_directories(dir);
    return dir;
}
// test_scratch_dir(), emptied of what an earlier run of the test left there.
inline std::filesystem::path empty_test_scratch_dir() {
    const std::filesystem::path dir = test_scratch_dir();
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// The path of a shipped config.
// Appended in place: GCC 12 at -O1 takes `std::string(DIR) + "/configs/" + name` for a copy past
// the end of a temporary (-Warray-bounds), depending on the length of the repository's path.
inline std::string config(const std::string& name) {
    std::string path = PHUGOID_SOURCE_DIR;
    path += "/configs/";
    path += name;
    return path;
}

}  // namespace phugoid::test

// EXPECT_REL(actual, expected, tol): |actual - expected| <= tol |expected|; actual may be an optional.
#define EXPECT_REL(actual, expected, tol) EXPECT_PRED_FORMAT3(::phugoid::test::RelNear{}, actual, expected, tol)
#define ASSERT_REL(actual, expected, tol) ASSERT_PRED_FORMAT3(::phugoid::test::RelNear{}, actual, expected, tol)
// EXPECT_PRINTED(actual, 2.12221): actual agrees with a value printed to that many digits.
#define EXPECT_PRINTED(actual, printed) \
    EXPECT_PRED_FORMAT2(::phugoid::test::PrintedNear{#printed}, actual, printed)
