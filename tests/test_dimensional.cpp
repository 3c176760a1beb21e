// The 4-state model of dimensional derivatives (docs/flying-qualities.md §5-7): NASA CR-2144's 747 FC10
// in body axes and Etkin & Reid's printed 747 A in stability axes against their published roots and
// the reference values of the spec; the same airplane given as Etkin derivatives, and as the full
// model's pitch data at constant density, gives the same A, roots, n/alpha and dgamma/dV; the tuck
// exactly where det A changes sign; the input's units, defaults and every refusal.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "case_text.hpp"
#include "core/analysis.hpp"
#include "core/dimensional.hpp"
#include "core/flying_qualities_model.hpp"
#include "io/case_loader.hpp"
#include "io/render_flying_qualities.hpp"
#include "same_airplane.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using L = FlyingQualitiesLevel;
using case_text::ErrorOf;
using case_text::Load;

constexpr double ft = 0.3048;

// CR-2144 747 FC10 (the shipped config's derivatives).
const std::string kFc10 = R"(name: FC10
dimensional_derivatives:
  axes: body
  speed: 871 ft/s
  alpha0: 2.4 deg
  X_u: -0.0200 1/s
  X_w: 0.0159 1/s
  Z_u: -0.0424 1/s
  Z_w: -0.401 1/s
  Z_wdot: 0.00614
  Z_q: -6.71 ft/rad
  M_u: -0.623e-4 1/(ft s)
  M_w: -0.00190 1/(ft s)
  M_wdot: -0.000160 1/ft
  M_q: -0.401 1/s
  X_de: 0.781 ft/s^2
  Z_de: -18.6 ft/s^2
  M_de: -1.22 1/s^2
condition:
  gravity: 32.174 ft/s^2
)";

// Etkin & Reid's printed 747 A (40 000 ft), stability axes, no elevator.
const std::string kEtkinA = R"(name: Etkin 747
dimensional_derivatives:
  axes: stability
  speed: 774 ft/s
  X_u: -0.006868 1/s
  X_w: 0.01395 1/s
  Z_u: -0.09055 1/s
  Z_w: -0.3151 1/s
  Z_q: -0.02 ft/rad
  M_u: 0.0001187 1/(ft s)
  M_w: -0.001026 1/(ft s)
  M_q: -0.4285 1/s
condition:
  gravity: 32.2 ft/s^2
)";

Analysis analyze_text(const std::string& text) { return analyze(Load(text)); }

// The spec's reference values are printed to 6 or 7 significant digits: a value agrees when it
// rounds to them (EXPECT_PRINTED).
double v(const std::optional<double>& x) { return x.value_or(std::nan("")); }
double v(double x) { return x; }

TEST(DimensionalModel, Cr2144Fc10ReferenceValues) {
    const Analysis an = analyze_text(kFc10);
    ASSERT_TRUE(an.dimensional && an.dimensional->ok());
    const DimensionalAnalysis& d = *an.dimensional;
    const double A[4][4] = {{-0.0200, 0.0159, -11.11718, -9.798033},
                            {-0.04266194, -0.4034774, 264.8288, -0.4131963},
                            {-1.820016e-4, -6.021797e-3, -0.5400177, 2.169009e-4},
                            {0, 0, 1, 0}};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (A[i][j] != 0.0) {
                EXPECT_REL(d.A(i, j), A[i][j], 1e-6) << i << "," << j;
            }
    const double B[4] = {0.238049, -5.704304, -1.217006, 0.0};
    for (int i = 0; i < 3; ++i) EXPECT_REL(d.B[i], B[i], 1e-6) << i;
    EXPECT_EQ(d.B[3], 0.0);
    EXPECT_PRINTED(v(d.characteristic[0]), 0.9634951);
    EXPECT_PRINTED(v(d.characteristic[1]), 1.829938);
    EXPECT_PRINTED(v(d.characteristic[2]), 0.03506163);
    EXPECT_PRINTED(v(d.characteristic[3]), 0.001744769);
    const Mode& ph = d.modes.phugoid;
    EXPECT_PRINTED(v(ph.eigenvalues[0].real()), -0.00942809);
    EXPECT_PRINTED(v(std::abs(ph.eigenvalues[0].imag())), 0.0295712);
    EXPECT_PRINTED(v(ph.natural_frequency_rad_s), 0.0310378);
    EXPECT_PRINTED(v(ph.damping_ratio), 0.303762);
    EXPECT_PRINTED(v(ph.period_s), 212.477);
    const Mode& sp = d.modes.short_period;
    EXPECT_PRINTED(v(sp.eigenvalues[0].real()), -0.472319);
    EXPECT_PRINTED(v(std::abs(sp.eigenvalues[0].imag())), 1.260189);
    EXPECT_PRINTED(v(sp.natural_frequency_rad_s), 1.34579);
    EXPECT_PRINTED(v(sp.damping_ratio), 0.350960);
    // Published (CR-2144 Table IX-5): 0.0311, 0.304; 1.35, 0.351.
    EXPECT_REL(ph.natural_frequency_rad_s, 0.0311, 3e-3);  // the report's own rounding: 0.2 % off
    EXPECT_PRINTED(*ph.damping_ratio, 0.304);
    EXPECT_PRINTED(*sp.natural_frequency_rad_s, 1.35);
    EXPECT_PRINTED(*sp.damping_ratio, 0.351);
    ASSERT_TRUE(d.quasi_static && d.quasi_static_1);
    EXPECT_PRINTED(v(d.quasi_static->phugoid.natural_frequency_rad_s), 0.0310526);
    EXPECT_PRINTED(v(d.quasi_static->phugoid.damping_ratio), 0.301653);
    EXPECT_PRINTED(v(d.quasi_static_1->phugoid.natural_frequency_rad_s), 0.0310466);
    EXPECT_PRINTED(v(d.quasi_static_1->phugoid.damping_ratio), 0.303867);
    EXPECT_PRINTED(v(d.lanchester.natural_frequency_rad_s), 0.0522398);
    EXPECT_PRINTED(v(d.lanchester.period_s), 120.276);

    ASSERT_TRUE(an.flying_qualities);
    const LongitudinalFlyingQualities& fq = *an.flying_qualities;
    EXPECT_PRINTED(v(fq.quantities.n_alpha_g_per_rad), 10.0696);
    EXPECT_PRINTED(v(fq.cap_per_g_s2), 0.179865);
    EXPECT_PRINTED(v(fq.quantities.cap_response_per_g_s2), 0.178589);
    EXPECT_PRINTED(v(*fq.quantities.elevator_per_g_rad * 180.0 / std::numbers::pi), -8.40783);
    EXPECT_PRINTED(v(fq.flight_path_slope_deg_per_kt), -0.0486264);
    EXPECT_PRINTED(*fq.flight_path_slope_deg_per_kt, -0.0486);  // CR-2144 Table IX-7's D(G)/D(U)
    EXPECT_EQ(fq.quantities.n_alpha_axes, NAlphaAxes::body);
    EXPECT_TRUE(fq.quantities.n_alpha_elevator_lift);
    EXPECT_EQ(fq.speed_stability.quasi_static_predicts_tuck, false);
    // -U0 Z_w/g, the formula without the elevator and pitch-rate lift, is 7.7 % higher.
    EXPECT_PRINTED(v(-d.U0_mps * (-0.401) / (32.174 * ft)), 10.8462);
    EXPECT_EQ(fq.level, L::level_1);  // category B by default: 1, 1, 1, 1

    Case a = Load(kFc10 + "flying_qualities:\n  category: A\n");
    const LongitudinalFlyingQualities fa = *analyze(a).flying_qualities;
    EXPECT_EQ(fa.sp_damping->level, L::level_1);  // 0.35096 >= 0.35, just
    EXPECT_EQ(fa.sp_frequency->level, L::level_2);
    EXPECT_EQ(io::sp_frequency_reason(fa, false), "CAP 0.18 < 0.28 (Level 1 minimum)");
    EXPECT_EQ(fa.level, L::level_2);
    for (const char* k : {"IV", "III"}) {
        const LongitudinalFlyingQualities fc =
            *analyze(Load(kFc10 + "flying_qualities:\n  category: C\n  class: " + k + "\n")).flying_qualities;
        EXPECT_EQ(fc.sp_damping->level, L::level_1) << k;
        EXPECT_EQ(fc.sp_frequency->level, L::level_1) << k;
        EXPECT_EQ(fc.flight_path->level, L::level_1) << k;
        EXPECT_EQ(fc.level, L::level_1) << k;
    }
}

TEST(DimensionalModel, EtkinPrinted747StabilityAxes) {
    const Analysis an = analyze_text(kEtkinA);
    const DimensionalAnalysis& d = *an.dimensional;
    EXPECT_PRINTED(v(d.characteristic[0]), 0.750468);
    EXPECT_PRINTED(v(d.characteristic[1]), 0.935494);
    EXPECT_REL(d.characteristic[2], 0.009463, 1e-4);
    EXPECT_REL(d.characteristic[3], 0.004196, 1e-4);
    // Etkin prints l^4 + 0.750468 l^3 + 0.935494 l^2 + 0.0094630 l + 0.0041959.
    EXPECT_PRINTED(d.characteristic[2], 0.0094630);
    EXPECT_PRINTED(d.characteristic[3], 0.0041959);
    const Mode& sp = d.modes.short_period;
    const Mode& ph = d.modes.phugoid;
    EXPECT_PRINTED(v(sp.eigenvalues[0].real()), -0.371945);
    EXPECT_PRINTED(v(std::abs(sp.eigenvalues[0].imag())), 0.887540);
    EXPECT_PRINTED(v(sp.natural_frequency_rad_s), 0.962325);
    EXPECT_PRINTED(v(sp.damping_ratio), 0.386506);
        EXPECT_PRINTED(ph.eigenvalues[0].real(), -0.003289);  // Etkin: -0.003289 +- 0.06723i
    EXPECT_PRINTED(std::abs(ph.eigenvalues[0].imag()), 0.06723);
    EXPECT_PRINTED(sp.eigenvalues[0].real(), -0.3719);
    EXPECT_PRINTED(std::abs(sp.eigenvalues[0].imag()), 0.8875);
    EXPECT_PRINTED(v(ph.natural_frequency_rad_s), 0.0673115);
    EXPECT_PRINTED(v(ph.damping_ratio), 0.0488695);
    EXPECT_PRINTED(v(d.quasi_static->phugoid.natural_frequency_rad_s), 0.0672008);
    EXPECT_PRINTED(v(d.quasi_static->phugoid.damping_ratio), 0.0628524);
    EXPECT_PRINTED(v(d.quasi_static_1->phugoid.natural_frequency_rad_s), 0.0673337);
    EXPECT_PRINTED(v(d.quasi_static_1->phugoid.damping_ratio), 0.0490402);
    const LongitudinalFlyingQualities& fq = *an.flying_qualities;
    EXPECT_PRINTED(v(fq.quantities.n_alpha_g_per_rad), 7.57434);
    EXPECT_FALSE(fq.quantities.n_alpha_elevator_lift);
    EXPECT_FALSE(fq.quantities.cap_response_per_g_s2);
    EXPECT_PRINTED(v(fq.cap_per_g_s2), 0.122264);
    EXPECT_PRINTED(v(fq.flight_path_slope_deg_per_kt), 0.00323854);
    EXPECT_EQ(fq.sp_damping->level, L::level_1);
    EXPECT_EQ(fq.sp_frequency->level, L::level_1);
    EXPECT_EQ(fq.phugoid.level, L::level_1);
    EXPECT_EQ(fq.speed_stability.verdict.level, L::level_1);
    EXPECT_FALSE(fq.flight_path);
    EXPECT_EQ(fq.level, L::level_1);
}

double max_abs(const Eigen::Matrix4d& m) { return m.cwiseAbs().maxCoeff(); }

TEST(DimensionalModel, SameAirplaneAsEtkinDerivatives) {
    // Etkin & Reid's 747 as nondimensional derivatives; its dimensional ones per unit mass and
    // inertia are this form's in stability axes (W0 = 0, X_wdot = X_q = 0).
    const Case ce = io::load_case({io::CaseSource{test::config("boeing-747-etkin.yaml")}}, {});
    const StabilityDerivatives& s = *ce.stability_derivatives;
    const EtkinAnalysis e = etkin_analysis(s);
    const EtkinDimensional& k = e.dimensional;
    const double m = s.mass_kg;
    const DimensionalDerivatives d = test::dimensional_of_etkin(s, e, false);
    const DimensionalAnalysis a = dimensional_analysis(d);
    ASSERT_TRUE(a.ok());
    EXPECT_LE(max_abs(a.A - e.A), 1e-12 * max_abs(e.A));
    for (int i = 0; i < 4; ++i) EXPECT_LE(std::abs(a.eigenvalues[static_cast<std::size_t>(i)] - e.eigenvalues[static_cast<std::size_t>(i)]),
                                          1e-12 * std::abs(e.eigenvalues[static_cast<std::size_t>(i)])) << i;
    const LongitudinalQuantities qe = etkin_quantities(e, s.gravity_mps2);
    const LongitudinalQuantities qd = dimensional_quantities(a, d);
    EXPECT_REL(qd.n_alpha_g_per_rad, *qe.n_alpha_g_per_rad, 1e-12);
    EXPECT_REL(qd.flight_path_slope_rad_per_mps, *qe.flight_path_slope_rad_per_mps, 1e-12);
    // (u0^2/g)(-Z_w)/(m u0 + Z_q) of Etkin's dimensional derivatives.
    EXPECT_REL(qe.n_alpha_g_per_rad, s.speed_mps * s.speed_mps / s.gravity_mps2 * (-k.Z_w) / (m * s.speed_mps + k.Z_q),
               1e-12);
}

TEST(DimensionalModel, SameAirplaneAsPitchDataAtConstantDensity) {
    // The shipped 747 in approach at constant density (the height column vanishes, the height root
    // is 0): its 4 other states (V_hat, gamma, alpha, q) mapped to stability axes, du = V dV_hat,
    // dw = V dalpha, dtheta = gamma + dalpha, are a dimensional-derivative model.
    Case c = io::load_case({io::CaseSource{test::config("boeing-747-approach.yaml")}}, {});
    c.condition->atmosphere = AtmosphereModel::constant_density;
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.full && an.full->ok());
    const FullModel& f = *an.full->linearization.model;
    const Matrix5d A5 = f.A();
    const Matrix52d B5 = f.B();
    constexpr int keep[4] = {fs_V, fs_gamma, fs_alpha, fs_q};
    Eigen::Matrix4d A4;
    Eigen::Vector4d B4;
    for (int i = 0; i < 4; ++i) {
        B4[i] = B5(keep[i], fc_delta);
        for (int j = 0; j < 4; ++j) A4(i, j) = A5(keep[i], keep[j]);
    }
    const double V = f.speed_mps, g = f.gravity_mps2;
    Eigen::Matrix4d T = Eigen::Matrix4d::Zero();
    T(0, 0) = V;
    T(1, 2) = V;
    T(2, 3) = 1.0;
    T(3, 1) = 1.0;
    T(3, 2) = 1.0;
    const Eigen::Matrix4d Ad = T * A4 * T.inverse();
    const Eigen::Vector4d Bd = T * B4;
    EXPECT_NEAR(Ad(0, 3), -g, 1e-12 * g);  // the structure of spec §6.1 at theta0 = 0
    EXPECT_NEAR(Ad(1, 3), 0.0, 1e-12);
    EXPECT_NEAR(Ad(2, 3), 0.0, 1e-12);
    DimensionalDerivatives d;
    d.body_axes = false;
    d.U0_mps = V;
    d.gravity_mps2 = g;
    d.X_u = Ad(0, 0);
    d.X_w = Ad(0, 1);
    d.X_q = Ad(0, 2);
    d.Z_u = Ad(1, 0);
    d.Z_w = Ad(1, 1);
    d.Z_q = Ad(1, 2) - V;
    d.M_u = Ad(2, 0);
    d.M_w = Ad(2, 1);
    d.M_q = Ad(2, 2);
    d.X_de = Bd[0];
    d.Z_de = Bd[1];
    d.M_de = Bd[2];
    const DimensionalAnalysis a = dimensional_analysis(d);
    ASSERT_TRUE(a.ok());
    const FullModes& fm = an.full->modes;
    EXPECT_EQ(fm.height->eigenvalue, 0.0);
    for (int k = 0; k < 2; ++k) {
        const std::size_t i = static_cast<std::size_t>(k);
        EXPECT_LE(std::abs(a.modes.short_period.eigenvalues[i] - fm.short_period.eigenvalues[i]),
                  1e-12 * std::abs(fm.short_period.eigenvalues[i]));
        EXPECT_LE(std::abs(a.modes.phugoid.eigenvalues[i] - fm.phugoid.eigenvalues[i]),
                  1e-10 * std::abs(fm.phugoid.eigenvalues[i]));
    }
    // n/alpha, the response CAP, the elevator per g and dgamma/dV: the same steady states.
    const LongitudinalQuantities qd = dimensional_quantities(a, d);
    const LongitudinalQuantities& qf = an.flying_qualities->quantities;
    EXPECT_REL(qd.n_alpha_g_per_rad, *qf.n_alpha_g_per_rad, 1e-12);
    EXPECT_REL(qd.cap_response_per_g_s2, *qf.cap_response_per_g_s2, 1e-12);
    EXPECT_REL(qd.elevator_per_g_rad, *qf.elevator_per_g_rad, 1e-12);
    EXPECT_REL(qd.flight_path_slope_rad_per_mps, *qf.flight_path_slope_rad_per_mps, 1e-10);
}

DimensionalDerivatives etkin_a_with_M_u(double M_u_per_ft_s) {
    Case c = Load(kEtkinA);
    c.dimensional_derivatives->M_u = M_u_per_ft_s / ft;
    return *c.dimensional_derivatives;
}

TEST(DimensionalModel, TuckExactlyWhereDetATurnsNegative) {
    // det A = c4 is affine in M_u: its zero M_u* from two values; just beyond it (a nose-down
    // moment with speed), a real root crosses 0 and the phugoid pair has become a tuck.
    const double m0 = 0.0001187, m1 = -0.01;
    const double c0 = dimensional_analysis(etkin_a_with_M_u(m0)).A.determinant();
    const double c1 = dimensional_analysis(etkin_a_with_M_u(m1)).A.determinant();
    const double star = m0 - c0 * (m1 - m0) / (c1 - c0);
    // The classical test Z_u M_w < Z_w M_u at M_q = Z_q = 0 brackets it from the stiffer side.
    EXPECT_LT(star, 0.0);
    const auto judged = [](double M_u) {
        const DimensionalDerivatives d = etkin_a_with_M_u(M_u);
        const DimensionalAnalysis a = dimensional_analysis(d);
        return longitudinal_flying_qualities(dimensional_quantities(a, d), {});
    };
    const LongitudinalFlyingQualities before = judged(star * (1.0 - 1e-3));
    EXPECT_FALSE(before.speed_stability.divergent);
    EXPECT_EQ(before.speed_stability.verdict.level, L::level_1);
    EXPECT_EQ(before.speed_stability.quasi_static_predicts_tuck, false);
    const LongitudinalFlyingQualities after = judged(star * (1.0 + 1e-3));
    ASSERT_TRUE(after.speed_stability.divergent);
    EXPECT_GT(*after.speed_stability.root_per_s, 0.0);
    EXPECT_LT(*after.speed_stability.root_per_s, 1e-2);  // just across: a slow divergence
    EXPECT_EQ(after.speed_stability.verdict.level, L::level_3);  // T2 >= 6 s
    EXPECT_EQ(after.speed_stability.quasi_static_predicts_tuck, true);
    EXPECT_EQ(after.phugoid_time_to_double_s, after.speed_stability.time_to_double_s);
    EXPECT_NE(io::speed_stability_reason(after, false).find("aperiodic speed divergence (tuck)"), std::string::npos);
    // Far beyond: T2 < 6 s is below Level 3.
    const LongitudinalFlyingQualities fast = judged(-0.05);
    ASSERT_TRUE(fast.speed_stability.divergent);
    EXPECT_LT(*fast.speed_stability.time_to_double_s, 6.0);
    EXPECT_EQ(fast.speed_stability.verdict.level, L::below_level_3);
}

TEST(DimensionalInput, UnitsAndDefaults) {
    // The same FC10 in SI: ft/s -> m/s, 1/(ft s) -> 1/(m s), ft/rad -> m/rad, 1/ft -> 1/m.
    std::string si = kFc10;
    const auto swap = [&](const std::string& from, const std::string& to) { si = case_text::Replace(si, from, to); };
    swap("871 ft/s", "265.4808 m/s");
    swap("-6.71 ft/rad", "-2.045208 m/rad");
    swap("-0.623e-4 1/(ft s)", "-2.0439632545931758e-4 1/(m s)");
    swap("-0.000160 1/ft", "-5.249343832020997e-4 1/m");
    const DimensionalDerivatives us = *Load(kFc10).dimensional_derivatives;
    const DimensionalDerivatives s = *Load(si).dimensional_derivatives;
    EXPECT_REL(s.U0_mps, us.U0_mps, 1e-15);
    EXPECT_REL(s.Z_q, us.Z_q, 1e-15);
    EXPECT_REL(s.M_u, us.M_u, 1e-15);
    EXPECT_REL(s.M_wdot, us.M_wdot, 1e-15);
    EXPECT_REL(us.U0_mps, 871.0 * ft * std::cos(2.4 * std::numbers::pi / 180.0), 1e-15);
    EXPECT_REL(us.W0_mps, 871.0 * ft * std::sin(2.4 * std::numbers::pi / 180.0), 1e-15);
    EXPECT_REL(us.theta0_rad, 2.4 * std::numbers::pi / 180.0, 1e-15);  // theta0 defaults to alpha0
    EXPECT_REL(us.Z_de, -18.6 * ft, 1e-15);
    EXPECT_REL(us.gravity_mps2, 32.174 * ft, 1e-15);
    const DimensionalDerivatives deg = *Load(case_text::Replace(kFc10, "-1.22 1/s^2", "-0.0212930 1/s^2/deg"))
                                            .dimensional_derivatives;
    EXPECT_REL(deg.M_de, -0.0212930 * 180.0 / std::numbers::pi, 1e-15);
    // U0, W0 instead of speed, alpha0.
    const DimensionalDerivatives uw = *Load(case_text::Replace(case_text::Replace(kFc10, "speed: 871 ft/s", "U0: 870 ft/s"),
                                                               "alpha0: 2.4 deg", "W0: 36 ft/s"))
                                           .dimensional_derivatives;
    EXPECT_REL(uw.U0_mps, 870.0 * ft, 1e-15);
    EXPECT_REL(uw.W0_mps, 36.0 * ft, 1e-15);
    EXPECT_REL(uw.theta0_rad, std::atan2(36.0, 870.0), 1e-15);
    const DimensionalDerivatives st = *Load(kEtkinA).dimensional_derivatives;
    EXPECT_FALSE(st.body_axes);
    EXPECT_EQ(st.W0_mps, 0.0);
    EXPECT_EQ(st.theta0_rad, 0.0);
    EXPECT_FALSE(st.M_de);
}

TEST(DimensionalInput, Errors) {
    const auto error = [](const std::string& text) { return ErrorOf(text); };
    EXPECT_EQ(error(case_text::Replace(kFc10, "  axes: body\n", "")),
              "mirage.yaml:3:3: dimensional_derivatives: missing required key \"axes\" (body or stability)");
    EXPECT_EQ(error(case_text::Replace(kFc10, "axes: body", "axes: wind")),
              "mirage.yaml:3:9: dimensional_derivatives.axes: expected the axes, body or stability, got \"wind\"");
    EXPECT_NE(error(case_text::Replace(kFc10, "  alpha0: 2.4 deg\n", "  alpha0: 2.4 deg\n  U0: 870 ft/s\n"))
                  .find("give either \"speed\" or \"U0\", not both"),
              std::string::npos);
    EXPECT_NE(error(case_text::Replace(kFc10, "speed: 871 ft/s", "U0: 870 ft/s")).find("give either \"alpha0\" or \"U0\", not both"),
              std::string::npos);
    EXPECT_NE(error(case_text::Replace(kFc10, "  X_u", "  W0: 3 ft/s\n  X_u")).find("give either \"alpha0\" or \"W0\", not both"),
              std::string::npos);
    EXPECT_EQ(error(case_text::Replace(kEtkinA, "  X_u", "  alpha0: 2 deg\n  X_u")),
              "mirage.yaml:5:11: dimensional_derivatives.alpha0: must be 0 in stability axes (x along the trim "
              "velocity); use axes: body for a nonzero alpha0");
    EXPECT_NE(error(case_text::Replace(kFc10, "speed: 871 ft/s", "speed: 0 ft/s")).find("must be > 0"), std::string::npos);
    // Values that would overflow the quartic are refused, located.
    EXPECT_EQ(error(case_text::Replace(kFc10, "M_q: -0.401 1/s", "M_q: -1e300")),
              "mirage.yaml:15:8: dimensional_derivatives.M_q: expected a number, got \"-1e300\" (must be within +-1e6 "
              "(SI units))");
    EXPECT_EQ(error(case_text::Replace(kFc10, "  M_de: -1.22 1/s^2\n", "")),
              "mirage.yaml:16:3: dimensional_derivatives.X_de: needs \"M_de\": without it the model has no elevator "
              "column");
    EXPECT_NE(error(case_text::Replace(kFc10, "M_de: -1.22 1/s^2", "M_de: 0")).find("must be nonzero"), std::string::npos);
    EXPECT_EQ(error(case_text::Replace(kFc10, "Z_wdot: 0.00614", "Z_wdot: 1")),
              "mirage.yaml:10:11: dimensional_derivatives.Z_wdot: Z_wdot = 1: 1 - Z_wdot = 0 makes the descriptor "
              "matrix E singular (the equations do not determine w_dot)");
    EXPECT_NE(error(case_text::Replace(kFc10, "-0.00190 1/(ft s)", "-0.00190 1/s")).find("1/s is a per-time unit"),
              std::string::npos);
    EXPECT_NE(error(case_text::Replace(kFc10, "  X_u:", "  X_uu: 1\n  X_u:")).find("unknown key; did you mean \"X_u\"?"),
              std::string::npos);
    EXPECT_NE(error(case_text::Replace(kFc10, "  speed: 871 ft/s\n", "")).find("missing required key \"speed\" or \"U0\""),
              std::string::npos);
    EXPECT_NE(error(kFc10 + case_text::Replace(case_text::kMirage, "name: Mirage III\n", "")).find("give either `dimensional_derivatives` or `aircraft`, not both"),
              std::string::npos);
    EXPECT_NE(error(case_text::Replace(kFc10, "  gravity: 32.174 ft/s^2", "  altitude: 0 m"))
                  .find("condition.altitude: not with dimensional_derivatives, which give the reference condition; "
                        "only condition.gravity may be given"),
              std::string::npos);
}

}  // namespace
