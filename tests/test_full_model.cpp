// The full longitudinal model against the published cases of docs/model.md §4
// docs/model.md: Nelson's Navion (three variants), NASA CR-2144's 747 FC2 (three variants, and the
// comparison table), Etkin & Reid's 747 at 40 000 ft (stability-derivative form); relative tolerance
// 1e-4 unless stated. Also the flying-qualities levels and the singular descriptor.
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/etkin.hpp"
#include "core/flying_qualities.hpp"
#include "core/full_analysis.hpp"
#include "io/outcome_text.hpp"
#include "test_full_model_cases.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;
using namespace phugoid::test::full;

constexpr double tol = 1e-4;

void expect_pair(const Mode& m, double re, double im) {
    ASSERT_EQ(m.kind, ModeKind::oscillatory);
    EXPECT_REL(m.eigenvalues[0].real(), re, tol);
    EXPECT_REL(m.eigenvalues[0].imag(), im, tol);
    EXPECT_EQ(m.eigenvalues[1], std::conj(m.eigenvalues[0]));
}

void expect_frequency_damping(const Mode& m, double wn, double zeta) {
    EXPECT_REL(m.natural_frequency_rad_s, wn, tol);
    EXPECT_REL(m.damping_ratio, zeta, tol);
}

TEST(FullModelCases, PolarsThroughThePublishedPoints) {
    // Navion: C_D 0.05 and C_Dalpha 0.33 at C_L 0.41 with C_Lalpha 4.44; 747 FC2: C_D 0.102 and
    // C_Dalpha 0.66 at C_L 1.11 with C_Lalpha 5.70; W/(qS) = 0.405985012 and 1.112619 at sea level
    // (ISA: rho = p0/(R T0) = 101325/(287.05287 x 288.15), 1.5e-8 above the rounded 1.225).
    EXPECT_REL(0.33 / (2.0 * 0.41 * 4.44), 0.0906394199, 1e-9);
    EXPECT_REL(0.05 - 0.0906394199 * 0.41 * 0.41, 0.0347635135, 1e-9);
    EXPECT_REL(0.66 / (2.0 * 1.11 * 5.70), 0.0521574206, 1e-9);
    EXPECT_REL(0.102 - 0.0521574206 * 1.11 * 1.11, 0.0377368421, 1e-9);
    const double V_navion = 176.0 * ft, V_fc2 = 165.0 * kt, rho0 = 101325.0 / (287.05287 * 288.15);
    EXPECT_PRINTED(2750.0 * lbf / (0.5 * rho0 * V_navion * V_navion * 184.0 * ft * ft), 0.405985012);
    EXPECT_PRINTED(564032.0 * lbf / (0.5 * rho0 * V_fc2 * V_fc2 * 5500.0 * ft * ft), 1.112619);
    EXPECT_REL(slug, 14.59390293720636, 1e-15);
    // CL0 puts alpha_e at 5.7 deg: C_L = CL0 + 5.70 alpha_e = 1.11.
    EXPECT_REL(0.542942526 + 5.70 * 5.7 * deg, 1.11, 1e-9);
}

TEST(FullModelNavion, NelsonSimplificationsGiveNelsonsRoots) {
    const FullCase c = navion(Navion::nelson);
    const Solved s = solve(c);
    EXPECT_NEAR(s.trim.CL, 0.41, 1e-8);
    const FullModes& m = s.analysis.modes;
    expect_pair(m.phugoid, -0.0170999, 0.212881);
    expect_pair(m.short_period, -2.50847, 2.59149);
    // Nelson's printed roots: -0.017 +- 0.213i and -2.51 +- 2.59i.
    EXPECT_NEAR(m.phugoid.eigenvalues[0].real(), -0.017, 0.0005);
    EXPECT_NEAR(m.phugoid.eigenvalues[0].imag(), 0.213, 0.0005);
    EXPECT_NEAR(m.short_period.eigenvalues[0].real(), -2.51, 0.005);
    EXPECT_NEAR(m.short_period.eigenvalues[0].imag(), 2.59, 0.005);
    ASSERT_TRUE(m.height);
    EXPECT_EQ(m.height->eigenvalue, 0.0);  // constant density
    EXPECT_TRUE(m.height->neutral);
}

TEST(FullModelNavion, NelsonDimensionalDerivativesFollowFromTheModel) {
    // Nelson (1998) Table 4.2 with C_Du = C_Lu = 0, per unit mass and inertia; the stability-axis
    // derivatives are those of the model's rows: X_u = U_V, X_w = U_alpha + g/V, Z_u = -Gamma_V,
    // Z_w = -Gamma_alpha, M_w = M'_alpha/V, M_wdot = M'_alphadot/V, M_q = M'_q.
    const FullCase c = navion(Navion::nelson);
    const Solved s = solve(c);
    const FullModel& f = *s.analysis.linearization.model;
    const double V = 176.0 * ft, Q = 0.5 * rho_sea_level * V * V, S = 184.0 * ft * ft, m = 2750.0 * lb;
    const double cbar = 5.7 * ft, Iy = 3000.0 * slug_ft2;
    const double CL = 0.41, CD = 0.05, CD_alpha = 0.33;
    const double rel = 1e-7;  // the thrust angle is given to 7 digits
    EXPECT_REL(f.U_V, -2.0 * CD * Q * S / (m * V), rel);
    EXPECT_REL(f.U_alpha + g0 / V, -(CD_alpha - CL) * Q * S / (m * V), rel);
    EXPECT_REL(-f.Gamma_V, -2.0 * CL * Q * S / (m * V), rel);
    EXPECT_REL(-f.Gamma_alpha, -(4.44 + CD) * Q * S / (m * V), rel);
    EXPECT_REL(f.M_p_alpha / V, -0.683 * Q * S * cbar / (V * Iy), rel);
    EXPECT_REL(f.M_p_alpha_dot / V, -4.36 * cbar / (2.0 * V) * Q * S * cbar / (V * Iy), rel);
    EXPECT_REL(f.M_p_q, -9.96 * cbar / (2.0 * V) * Q * S * cbar / Iy, rel);
}

TEST(FullModelNavion, ConsistentTrim) {
    const Solved s = solve(navion(Navion::consistent_trim));
    expect_frequency_damping(s.analysis.modes.phugoid, 0.212523, 0.0800340);
    expect_frequency_damping(s.analysis.modes.short_period, 3.60663, 0.695487);
}

TEST(FullModelNavion, PhysicalModel) {
    const Solved s = solve(navion(Navion::physical));
    const FullAnalysis& a = s.analysis;
    expect_pair(a.modes.phugoid, -0.0274685, 0.214155);
    expect_frequency_damping(a.modes.phugoid, 0.215909, 0.127222);
    expect_pair(a.modes.short_period, -2.49604, 2.55647);
    ASSERT_TRUE(a.modes.height);
    EXPECT_REL(a.modes.height->eigenvalue, -9.33684e-4, tol);
    ASSERT_TRUE(a.quasi_static);
    expect_frequency_damping(a.quasi_static->model.phugoid, 0.216103, 0.132910);
    EXPECT_REL(a.cg.phugoid.natural_frequency_rad_s, 0.260224, tol);
    EXPECT_REL(a.phillips.natural_frequency_rad_s, 0.212029, tol);
    EXPECT_REL(a.phillips.damping_ratio, 0.0768090, tol);
    EXPECT_TRUE(a.modes.conventional);
}

TEST(FullModelNavion, ElevatorTrimAndStaticMargin) {
    // delta_e = -(Cm0 + Cm_alpha alpha_e)/Cm_delta; static margin -Cm_alpha/CL_alpha.
    FullCase c = navion(Navion::physical);
    c.pitch.Cm0 = 0.05;
    const Solved s = solve(c);
    ASSERT_TRUE(s.analysis.trim.delta_e_rad);
    EXPECT_REL(*s.analysis.trim.delta_e_rad, -(0.05 - 0.683 * s.trim.alpha_rad) / -0.923, 1e-14);
    EXPECT_REL(s.analysis.trim.static_margin, 0.683 / 4.44, 1e-15);
    c.pitch.Cm_delta.reset();
    c.pitch.Cm0 = 0.0;
    EXPECT_FALSE(solve(c).analysis.trim.delta_e_rad);
}

TEST(FullModelBoeingFc2, Cr2144Assumptions) {
    const Solved s = solve(boeing_fc2(Fc2::cr2144));
    EXPECT_REL(s.trim.alpha_rad, 5.7 * deg, 1e-6);
    EXPECT_REL(s.trim.CL, 1.11, 1e-6);
    EXPECT_REL(s.trim.CD, 0.102, 1e-6);
    EXPECT_REL(s.analysis.trim.mach, 0.249441, tol);
    expect_frequency_damping(s.analysis.modes.phugoid, 0.137465, 0.0164906);
    expect_frequency_damping(s.analysis.modes.short_period, 0.909057, 0.629908);
    // An independent stability-axis reproduction of the same table: 0.13746, 0.01649, 0.90906, 0.62991.
    // (0.13746 is 0.137465 cut, not rounded: within 4e-5.)
    EXPECT_REL(s.analysis.modes.phugoid.natural_frequency_rad_s, 0.13746, tol);
    EXPECT_REL(s.analysis.modes.phugoid.damping_ratio, 0.01649, tol);
    EXPECT_REL(s.analysis.modes.short_period.natural_frequency_rad_s, 0.90906, tol);
    EXPECT_REL(s.analysis.modes.short_period.damping_ratio, 0.62991, tol);
}

TEST(FullModelBoeingFc2, TableIx4PitchingMomentOfSpeed) {
    const Solved s = solve(boeing_fc2(Fc2::cr2144_table_ix4));
    expect_frequency_damping(s.analysis.modes.phugoid, 0.126764, 0.0228993);
    expect_frequency_damping(s.analysis.modes.short_period, 0.909815, 0.628684);
    // CR-2144 Table IX-5: 0.127, 0.0228, 0.910, 0.629.
    EXPECT_NEAR(*s.analysis.modes.phugoid.natural_frequency_rad_s, 0.127, 0.0005);
    EXPECT_NEAR(*s.analysis.modes.phugoid.damping_ratio, 0.0228, 0.0001);
    EXPECT_NEAR(*s.analysis.modes.short_period.natural_frequency_rad_s, 0.910, 0.0005);
    EXPECT_NEAR(*s.analysis.modes.short_period.damping_ratio, 0.629, 0.0005);
}

TEST(FullModelBoeingFc2, PhysicalModel) {
    const Solved s = solve(boeing_fc2(Fc2::physical));
    const FullAnalysis& a = s.analysis;
    expect_frequency_damping(a.modes.phugoid, 0.139637, 0.0124211);
    expect_frequency_damping(a.modes.short_period, 0.909418, 0.629786);
    ASSERT_TRUE(a.modes.height);
    EXPECT_REL(a.modes.height->eigenvalue, -8.31785e-4, tol);
    EXPECT_EQ(a.flying_qualities.level, FlyingQualitiesLevel::level_2);
    EXPECT_EQ(a.cg_flying_qualities.level, FlyingQualitiesLevel::level_1);
}

// One printed row of the comparison table: values and signed relative errors in percent.
struct PrintedRow {
    const ComparisonRow& row;
    void values(double wn, double zeta, double T) const {
        EXPECT_NEAR(*row.natural_frequency_rad_s, wn, 0.5e-5);
        EXPECT_NEAR(*row.damping_ratio, zeta, 0.5e-5);
        EXPECT_NEAR(*row.period_s, T, 0.5e-3);
    }
    void errors_percent(double wn, double zeta, double T) const {
        EXPECT_NEAR(100.0 * *row.rel_error_natural_frequency, wn, 0.005);
        EXPECT_NEAR(100.0 * *row.rel_error_damping_ratio, zeta, zeta > 100.0 ? 0.05 : 0.005);
        EXPECT_NEAR(100.0 * *row.rel_error_period, T, 0.005);
    }
};

TEST(FullModelBoeingFc2, ComparisonTable) {
    const Solved s = solve(boeing_fc2(Fc2::physical));
    const FullComparison& c = s.analysis.comparison;
    PrintedRow{c.full}.values(0.13964, 0.01242, 45.000);
    EXPECT_NEAR(*c.full.s1, -8.318e-4, 0.5e-7);
    EXPECT_FALSE(c.full.rel_error_natural_frequency);
    PrintedRow{c.quasi_static}.values(0.14054, 0.05268, 44.769);
    PrintedRow{c.quasi_static}.errors_percent(0.65, 324.1, -0.51);
    EXPECT_NEAR(*c.quasi_static.s1, -8.318e-4, 0.5e-7);
    PrintedRow{c.quasi_static_1}.values(0.14129, 0.01318, 44.475);
    PrintedRow{c.quasi_static_1}.errors_percent(1.18, 6.11, -1.17);
    EXPECT_NEAR(*c.quasi_static_1.s1, -8.318e-4, 0.5e-7);
    PrintedRow{c.cg}.values(0.16601, 0.06162, 37.921);
    PrintedRow{c.cg}.errors_percent(18.89, 396.1, -15.73);
    EXPECT_NEAR(*c.cg.s1, -7.237e-4, 0.5e-7);
    PrintedRow{c.lanchester}.values(0.16339, 0.06498, 38.456);
    PrintedRow{c.lanchester}.errors_percent(17.01, 423.1, -14.54);
    EXPECT_FALSE(c.lanchester.s1);
    EXPECT_FALSE(c.lanchester.rel_error_s1);
    PrintedRow{c.phillips}.values(0.13328, 0.01459, 47.147);
    PrintedRow{c.phillips}.errors_percent(-4.55, 17.42, 4.77);
    EXPECT_FALSE(c.phillips.s1);
    // D_qs = 1/R_s - CL_q/(2mu) exactly; 1.46 for the 747 in approach.
    ASSERT_TRUE(s.analysis.quasi_static);
    EXPECT_NEAR(s.analysis.quasi_static->D_qs, 1.46, 0.005);
    EXPECT_REL(s.analysis.quasi_static->D_qs,
               1.0 / s.analysis.phillips.R_s - 5.4 / s.analysis.linearization.model->two_mu, 1e-12);
}

TEST(FullModelBoeingFc2, ConstantDensityHasNoHeightErrors) {
    // s1 = 0 in the full model: the relative error of s1 is null, not a division by zero.
    const Solved s = solve(boeing_fc2(Fc2::cr2144));
    EXPECT_EQ(*s.analysis.comparison.full.s1, 0.0);
    EXPECT_FALSE(s.analysis.comparison.cg.rel_error_s1);
    EXPECT_FALSE(s.analysis.comparison.quasi_static.rel_error_s1);
}

TEST(FullModelEtkin747, MatrixAndModes) {
    const EtkinAnalysis a = etkin_analysis(etkin_747());
    ASSERT_TRUE(a.ok());
    // A in English units: u, w in ft/s.
    const double printed[4][4] = {{-0.0068703, 0.013951, 0.0, -32.2},
                                  {-0.090546, -0.31507, 773.978, 0.0},
                                  {1.18701e-4, -1.02517e-3, -0.428416, 0.0},
                                  {0.0, 0.0, 1.0, 0.0}};
    const double to_english[4][4] = {{1, 1, 1 / ft, 1 / ft}, {1, 1, 1 / ft, 1 / ft}, {ft, ft, 1, 1}, {ft, ft, 1, 1}};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            if (printed[i][j] == 0.0) EXPECT_EQ(a.A(i, j), 0.0) << i << "," << j;
            else EXPECT_REL(a.A(i, j) * to_english[i][j], printed[i][j], tol) << i << "," << j;
        }
    EXPECT_REL(a.characteristic[0], 0.750352, tol);
    EXPECT_REL(a.characteristic[1], 0.934810, tol);
    EXPECT_REL(a.characteristic[2], 9.46033e-3, tol);
    EXPECT_REL(a.characteristic[3], 4.19322e-3, tol);
    expect_pair(a.modes.phugoid, -0.00329056, 0.0672346);
    expect_frequency_damping(a.modes.phugoid, 0.0673151, 0.0488829);
    EXPECT_REL(a.modes.phugoid.period_s, 93.452, tol);
    expect_pair(a.modes.short_period, -0.371885, 0.887178);
    EXPECT_FALSE(a.modes.height);
}

TEST(FullModelEtkin747, PrintedMatrixDiffersFromTable61By8e4InA32) {
    // Etkin & Reid print A(1,1), A(3,2), A(3,3) = -0.006868, -0.001026, -0.4285 (English units); their
    // Table 6.1 derivatives give -0.0068703, -0.0010252, -0.42842. The largest relative difference
    // is A(3,2)'s, 8.1e-4 (the docs and the config said "up to 3e-4", A(1,1)'s).
    const EtkinAnalysis a = etkin_analysis(etkin_747());
    ASSERT_TRUE(a.ok());
    struct Entry {
        int i, j;
        double printed, to_english;
    };
    const Entry entries[] = {{0, 0, -0.006868, 1.0}, {2, 1, -0.001026, ft}, {2, 2, -0.4285, 1.0}};
    double largest = 0.0;
    int largest_at = -1;
    for (const Entry& e : entries) {
        const double computed = a.A(e.i, e.j) * e.to_english;
        const double difference = std::abs(computed - e.printed) / std::abs(e.printed);
        if (difference > largest) {
            largest = difference;
            largest_at = e.i * 4 + e.j;
        }
    }
    EXPECT_EQ(largest_at, 2 * 4 + 1);  // A(3,2), 1-based
    EXPECT_NEAR(largest, 8.1e-4, 0.05e-4);
}

TEST(FullModelEtkin747, ReducedPhugoidsAndApproximations) {
    const EtkinAnalysis a = etkin_analysis(etkin_747());
    ASSERT_TRUE(a.quasi_static && a.quasi_static_1);
    expect_frequency_damping(a.quasi_static->phugoid, 0.0672043, 0.0628769);
    expect_frequency_damping(a.quasi_static_1->phugoid, 0.0673373, 0.0490539);
    EXPECT_REL(a.phillips.natural_frequency_rad_s, 0.0575059, tol);
    EXPECT_REL(a.phillips.damping_ratio, 0.0434732, tol);
    EXPECT_REL(a.lanchester.period_s, 106.795, tol);
    EXPECT_FALSE(a.lanchester.damping_ratio);  // C_D is not an input of the Etkin form
    EXPECT_FALSE(a.comparison.lanchester.rel_error_damping_ratio);
    EXPECT_REL(a.comparison.phillips.rel_error_natural_frequency, 0.0575059 / 0.0673151 - 1.0, 1e-3);
}

TEST(FullModelEtkin747, EtkinsQuasiStaticFormulaWithoutRateDerivatives) {
    // With M_q = Z_q = 0: omega^2 = -(g/u0)(Z_u - Z_w M_u/M_w) and
    // 2 zeta omega = -X_u + X_w M_u/M_w - g M_u/(u0 M_w), per unit mass and inertia (Etkin & Reid §6.3).
    StabilityDerivatives d = etkin_747();  // the alpha_dot derivatives drop out (w_dot = 0)
    d.Cz_q = 0.0;
    d.Cm_q = 0.0;
    const EtkinAnalysis a = etkin_analysis(d);
    const EtkinDimensional& e = a.dimensional;
    const double g = d.gravity_mps2, u0 = d.speed_mps, m = d.mass_kg;
    const double w2 = -(g / u0) * (e.Z_u - e.Z_w * e.M_u / e.M_w) / m;
    const double two_zw = (-e.X_u + e.X_w * e.M_u / e.M_w) / m - g * e.M_u / (u0 * e.M_w);
    ASSERT_TRUE(a.quasi_static);
    EXPECT_REL(a.quasi_static->characteristic[1], w2, 1e-12);
    EXPECT_REL(a.quasi_static->characteristic[0], two_zw, 1e-12);
}

TEST(FullModelAtmosphere, SpeedOfSoundGradient) {
    // a_H = tau_H/2, tau_H = (1/T) dT/dz: -0.0065/288.15/2 at sea level, 0 in the isothermal layer,
    // and with an ISA offset dT/dz = L T_isa/T per metre of real height.
    Condition c = level_flight(0.0, 100.0);
    EXPECT_REL(speed_of_sound_gradient_per_m(c, atmosphere_at(c)), -1.12788e-5, 1e-5);
    c.altitude_m = 15000.0;
    EXPECT_NEAR(speed_of_sound_gradient_per_m(c, atmosphere_at(c)), 0.0, 1e-18);
    c.altitude_m = 3000.0;
    c.isa_offset_K = 15.0;
    const double T_isa = 288.15 - 0.0065 * 3000.0, T = T_isa + 15.0;
    EXPECT_REL(speed_of_sound_gradient_per_m(c, atmosphere_at(c)), 0.5 * -0.0065 * T_isa / (T * T), 1e-9);
    c.atmosphere = AtmosphereModel::constant_density;
    EXPECT_EQ(speed_of_sound_gradient_per_m(c, atmosphere_at(c)), 0.0);
}

TEST(FullModelSingularDescriptor, CLAlphaDotMinusTwoMuIsReported) {
    FullCase c = navion(Navion::physical);
    const AtmosphereState atm = atmosphere_at(c.condition);
    c.pitch.CL_alpha_dot = -4.0 * c.aircraft.mass_kg / (atm.density_kg_m3 * c.aircraft.wing_area_m2 * c.pitch.chord_m);
    const TrimResult tr = trim(c.aircraft, atm, *c.condition.speed_mps, g0);
    const FullAnalysis a = full_analysis(c.aircraft, c.pitch, c.condition, atm, tr);
    EXPECT_FALSE(a.ok());
    EXPECT_EQ(a.linearization.status, FullModelStatus::singular_descriptor);
    EXPECT_DOUBLE_EQ(a.linearization.CL_alpha_dot, -a.linearization.two_mu);
    const std::string text = io::full_model_failure_text(a.linearization, false);
    EXPECT_NE(text.find("CL_alpha_dot = " + fmt::format("{:.6g}", c.pitch.CL_alpha_dot) + " equals -2mu"),
              std::string::npos) << text;
    c.pitch.CL_alpha_dot *= 1.001;
    EXPECT_TRUE(full_analysis(c.aircraft, c.pitch, c.condition, atm, tr).ok());
}

TEST(FullModelSingularDescriptor, EtkinCzAlphaDotTwoMuIsReported) {
    StabilityDerivatives d = etkin_747();
    d.Cz_alpha_dot = 4.0 * d.mass_kg / (d.density_kg_m3 * d.wing_area_m2 * d.chord_m);
    const EtkinAnalysis a = etkin_analysis(d);
    EXPECT_EQ(a.status, EtkinStatus::singular_descriptor);
    const std::string text = io::etkin_failure_text(a, false);
    EXPECT_NE(text.find("Cz_alpha_dot = " + fmt::format("{:.6g}", d.Cz_alpha_dot) + " equals 2mu"), std::string::npos)
        << text;
}

TEST(FullModelSingularDescriptor, AbsurdPitchInertiaIsANumericalFailureNotNaN) {
    FullCase c = navion(Navion::physical);
    c.pitch.pitch_inertia_kg_m2 = 1e-320;  // kappa overflows
    const AtmosphereState atm = atmosphere_at(c.condition);
    const TrimResult tr = trim(c.aircraft, atm, *c.condition.speed_mps, g0);
    const FullAnalysis a = full_analysis(c.aircraft, c.pitch, c.condition, atm, tr);
    EXPECT_FALSE(a.ok());
    EXPECT_EQ(a.linearization.status, FullModelStatus::not_finite);
}

Mode pair(double re, double im) { return make_mode({re, im}, {re, -im}); }

TEST(FlyingQualities, PhugoidLevelsOfMilF8785c) {
    EXPECT_EQ(phugoid_flying_qualities(pair(-0.04 * 0.2, 0.2 * std::sqrt(1 - 0.0016))).level,
              FlyingQualitiesLevel::level_1);
    EXPECT_EQ(phugoid_flying_qualities(pair(-0.001, 0.2)).level, FlyingQualitiesLevel::level_2);
    EXPECT_EQ(phugoid_flying_qualities(pair(0.0, 0.2)).level, FlyingQualitiesLevel::level_2);
    // Unstable: T2 = ln2/Re(s) >= 55 s is Level 3.
    const PhugoidFlyingQualities slow = phugoid_flying_qualities(pair(std::log(2.0) / 60.0, 0.2));
    EXPECT_EQ(slow.level, FlyingQualitiesLevel::level_3);
    EXPECT_REL(slow.time_to_double_s, 60.0, 1e-14);
    EXPECT_EQ(phugoid_flying_qualities(pair(std::log(2.0) / 50.0, 0.2)).level, FlyingQualitiesLevel::below_level_3);
    // Non-oscillatory phugoids.
    EXPECT_EQ(phugoid_flying_qualities(make_mode(-0.1, -0.01)).level, FlyingQualitiesLevel::level_1);
    EXPECT_EQ(phugoid_flying_qualities(make_mode(-0.1, 0.0)).level, FlyingQualitiesLevel::level_2);
    EXPECT_EQ(phugoid_flying_qualities(make_mode(-0.1, std::log(2.0) / 56.0)).level, FlyingQualitiesLevel::level_3);
    EXPECT_EQ(phugoid_flying_qualities(make_mode(-0.1, std::log(2.0) / 10.0)).level,
              FlyingQualitiesLevel::below_level_3);
}

TEST(FullModes, RealPairCharacteristics) {
    const Mode m = make_mode(-0.5, -2.0);
    EXPECT_EQ(m.kind, ModeKind::real);
    EXPECT_EQ(m.eigenvalues[0].real(), -2.0);
    EXPECT_REL(m.natural_frequency_rad_s, 1.0, 1e-15);
    EXPECT_REL(m.damping_ratio, 1.25, 1e-15);
    EXPECT_FALSE(m.period_s);
    EXPECT_REL(m.root_time_to_half_s[1], std::log(2.0) / 0.5, 1e-15);
    const Mode unstable = make_mode(0.3, -2.0);  // statically unstable: s1 s2 < 0
    EXPECT_FALSE(unstable.natural_frequency_rad_s);
    EXPECT_REL(unstable.root_time_to_double_s[1], std::log(2.0) / 0.3, 1e-15);
}

TEST(FullModes, ClassificationByModulusAndFrequency) {
    // Roots of (s + 0.001)(s^2 + 0.02 s + 0.01)(s + 1)(s + 3): a real short period, an oscillatory
    // phugoid and the height root.
    const std::vector<Complex> roots{{-1.0, 0.0}, {-0.01, std::sqrt(0.0099)}, {-0.001, 0.0},
                                     {-0.01, -std::sqrt(0.0099)}, {-3.0, 0.0}};
    const FullModes m = classify_modes(roots);
    ASSERT_TRUE(m.height);
    EXPECT_EQ(m.height->eigenvalue, -0.001);
    EXPECT_EQ(m.short_period.kind, ModeKind::real);
    EXPECT_EQ(m.short_period.eigenvalues[0].real(), -3.0);
    EXPECT_EQ(m.phugoid.kind, ModeKind::oscillatory);
    EXPECT_REL(m.mode_separation, std::sqrt(3.0) / 0.1, 1e-12);
    EXPECT_TRUE(m.conventional);
}

}  // namespace
