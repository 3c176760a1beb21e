// MIL-F-8785C's longitudinal criteria (docs/flying-qualities.md): every limit of Table IV and
// Figures 1-3 just inside, exactly on and just outside, per category and class; the flight-path
// and tuck limits; n/alpha, CAP and dgamma/dV of the pitch-data form against their closed forms and
// the reference values of the shipped 747 in approach; the tuck exactly where the phugoid pair
// turns real and positive; the flying_qualities: input on every route.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "case_text.hpp"
#include "core/analysis.hpp"
#include "core/flying_qualities.hpp"
#include "core/flying_qualities_model.hpp"
#include "io/case_key.hpp"
#include "io/case_loader.hpp"
#include "io/render_flying_qualities.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using L = FlyingQualitiesLevel;
using C = FlightPhaseCategory;

constexpr double eps = 1e-9;

L damping(double zeta, C c) { return short_period_damping_verdict(zeta, c).level; }
L frequency(double omega, double n_alpha, C c, std::optional<AirplaneClass> k = std::nullopt) {
    return short_period_frequency_verdict(omega, n_alpha, c, k).level;
}
// n/alpha that puts CAP exactly on `cap` at omega.
double n_alpha_for(double omega, double cap) { return omega * omega / cap; }

TEST(FlyingQualitiesDamping, TableIVCategoriesAAndC) {
    for (const C c : {C::A, C::C}) {
        EXPECT_EQ(damping(0.35, c), L::level_1);
        EXPECT_EQ(damping(0.35 - eps, c), L::level_2);
        EXPECT_EQ(damping(0.35 + eps, c), L::level_1);
        EXPECT_EQ(damping(1.30, c), L::level_1);
        EXPECT_EQ(damping(1.3000001, c), L::level_2);
        EXPECT_EQ(damping(1.30 - eps, c), L::level_1);
        EXPECT_EQ(damping(0.25, c), L::level_2);
        EXPECT_EQ(damping(0.25 - eps, c), L::level_3);
        EXPECT_EQ(damping(2.00, c), L::level_2);
        EXPECT_EQ(damping(2.00 + eps, c), L::level_3);  // zeta > 2 of two real roots: Level 3
        EXPECT_EQ(damping(0.15, c), L::level_3);
        EXPECT_EQ(damping(0.15 - eps, c), L::below_level_3);
        EXPECT_EQ(damping(0.15 + eps, c), L::level_3);
    }
}

TEST(FlyingQualitiesDamping, TableIVCategoryB) {
    EXPECT_EQ(damping(0.30, C::B), L::level_1);
    EXPECT_EQ(damping(0.30 - eps, C::B), L::level_2);
    EXPECT_EQ(damping(2.00, C::B), L::level_1);
    EXPECT_EQ(damping(2.00 + eps, C::B), L::level_3);
    EXPECT_EQ(damping(1.5, C::B), L::level_1);  // above A's and C's 1.30
    EXPECT_EQ(damping(0.20, C::B), L::level_2);
    EXPECT_EQ(damping(0.20 - eps, C::B), L::level_3);
    EXPECT_EQ(damping(0.15, C::B), L::level_3);  // Table IV's 0.15, not the 0.10 of public code
    EXPECT_EQ(damping(0.15 - eps, C::B), L::below_level_3);
}

TEST(FlyingQualitiesDamping, MissesOfTheNextBetterLevel) {
    const FqVerdict v = short_period_damping_verdict(0.28, C::A);
    EXPECT_EQ(v.level, L::level_2);
    EXPECT_EQ(v.missed_level, 1);
    ASSERT_EQ(v.missed_count, 1u);
    EXPECT_EQ(v.missed[0].quantity, FqQuantity::zeta_sp);
    EXPECT_EQ(v.missed[0].limit, 0.35);
    EXPECT_FALSE(v.missed[0].maximum);
    const FqVerdict high = short_period_damping_verdict(1.5, C::C);
    ASSERT_EQ(high.missed_count, 1u);
    EXPECT_EQ(high.missed[0].limit, 1.30);
    EXPECT_TRUE(high.missed[0].maximum);
}

TEST(FlyingQualitiesFrequency, Figure1CategoryA) {
    const double w = 2.0;  // above both floors
    EXPECT_EQ(frequency(w, n_alpha_for(w, 3.6), C::A), L::level_1);  // CAP exactly 3.6
    EXPECT_EQ(frequency(w, n_alpha_for(w, 3.6 * (1 + eps)), C::A), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.28), C::A), L::level_1);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.28 * (1 - eps)), C::A), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 10.0), C::A), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 10.0 * (1 + eps)), C::A), L::level_3);  // no Level 3 maximum
    EXPECT_EQ(frequency(w, n_alpha_for(w, 100.0), C::A), L::level_3);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.16), C::A), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.16 * (1 - eps)), C::A), L::below_level_3);
    // The floors: omega 1.0 (Level 1) and 0.6 (Level 2), CAP 1 inside every band.
    EXPECT_EQ(frequency(1.0, 1.0, C::A), L::level_1);
    EXPECT_EQ(frequency(1.0 - eps, 1.0, C::A), L::level_2);
    EXPECT_EQ(frequency(0.6, 0.36, C::A), L::level_2);
    EXPECT_EQ(frequency(0.6 - eps, 0.36, C::A), L::level_3);
    // Spec §10.4: omega 0.9, n/alpha 1.62 (CAP 0.5): Level 2, "omega_sp 0.9 < 1.0".
    const FqVerdict v = short_period_frequency_verdict(0.9, 1.62, C::A, std::nullopt);
    EXPECT_EQ(v.level, L::level_2);
    ASSERT_EQ(v.missed_count, 1u);
    EXPECT_EQ(v.missed[0].quantity, FqQuantity::omega_sp);
    EXPECT_EQ(v.missed[0].limit, 1.0);
}

TEST(FlyingQualitiesFrequency, Figure2CategoryB) {
    const double w = 0.3;  // Category B has no floors: a low omega is judged by CAP alone
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.085), C::B), L::level_1);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.085 * (1 - eps)), C::B), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 3.6), C::B), L::level_1);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 3.6 * (1 + eps)), C::B), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.038), C::B), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 0.038 * (1 - eps)), C::B), L::below_level_3);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 10.0), C::B), L::level_2);
    EXPECT_EQ(frequency(w, n_alpha_for(w, 10.0 * (1 + eps)), C::B), L::level_3);
}

TEST(FlyingQualitiesFrequency, Figure3StricterRow) {
    for (const std::optional<AirplaneClass> k :
         {std::optional<AirplaneClass>(), std::optional(AirplaneClass::I), std::optional(AirplaneClass::II_C),
          std::optional(AirplaneClass::IV)}) {
        // CAP 1, n/alpha well above its floors: omega = sqrt(n/alpha).
        EXPECT_EQ(frequency(2.0, 4.0, C::C, k), L::level_1);
        EXPECT_EQ(frequency(0.86, 2.7, C::C, k), frequency(0.86, 2.7, C::C, k));
        EXPECT_EQ(frequency(0.86, 2.7, C::C, k), L::level_1);  // CAP 0.274, both floors exactly on
        EXPECT_EQ(frequency(0.86 - eps, 2.7, C::C, k), L::level_2);
        EXPECT_EQ(frequency(0.86, 2.7 - eps, C::C, k), L::level_2);
        EXPECT_EQ(frequency(0.6, 1.7, C::C, k), L::level_2);  // CAP 0.212
        EXPECT_EQ(frequency(0.6 - eps, 1.7, C::C, k), L::below_level_3);  // Level 3 needs omega > 0.6
        EXPECT_EQ(frequency(0.6, 1.7 - eps, C::C, k), L::below_level_3);  // and 0.6 is not > 0.6
        EXPECT_EQ(frequency(0.61, 1.7 - eps, C::C, k), L::level_3);
        EXPECT_EQ(frequency(2.0, n_alpha_for(2.0, 0.16), C::C, k), L::level_1);
        EXPECT_EQ(frequency(2.0, n_alpha_for(2.0, 0.16 * (1 - eps)), C::C, k), L::level_2);
        EXPECT_EQ(frequency(2.0, n_alpha_for(2.0, 0.096), C::C, k), L::level_2);  // 0.096, not 0.05 or 0.036
        EXPECT_EQ(frequency(2.0, n_alpha_for(2.0, 0.096 * (1 - eps)), C::C, k), L::below_level_3);
        EXPECT_EQ(frequency(5.0, n_alpha_for(5.0, 3.6), C::C, k), L::level_1);
        EXPECT_EQ(frequency(5.0, n_alpha_for(5.0, 3.6 * (1 + eps)), C::C, k), L::level_2);
    }
    // Spec §10.4, class IV, omega exactly 0.6.
    EXPECT_EQ(frequency(0.6, 5.0, C::C, AirplaneClass::IV), L::below_level_3);  // CAP 0.072 < 0.096
    const FqVerdict two = short_period_frequency_verdict(0.6, 2.0, C::C, AirplaneClass::IV);  // CAP 0.18
    EXPECT_EQ(two.level, L::level_2);
    ASSERT_EQ(two.missed_count, 2u);
    EXPECT_EQ(two.missed[0].quantity, FqQuantity::omega_sp);
    EXPECT_EQ(two.missed[0].limit, 0.86);
    EXPECT_EQ(two.missed[1].quantity, FqQuantity::n_alpha);
    EXPECT_EQ(two.missed[1].limit, 2.7);
    const FqVerdict twelve = short_period_frequency_verdict(0.6, 0.03, C::C, AirplaneClass::IV);  // CAP 12
    EXPECT_EQ(twelve.level, L::below_level_3);
    ASSERT_EQ(twelve.missed_count, 1u);
    EXPECT_EQ(twelve.missed[0].quantity, FqQuantity::omega_sp);  // Level 3's omega > 0.6
    EXPECT_TRUE(twelve.missed[0].strict);
}

TEST(FlyingQualitiesFrequency, Figure3LenientRow) {
    for (const AirplaneClass k : {AirplaneClass::II_L, AirplaneClass::III}) {
        EXPECT_EQ(frequency(0.70, 2.0, C::C, k), L::level_1);  // CAP 0.245
        EXPECT_EQ(frequency(0.70 - eps, 2.0, C::C, k), L::level_2);
        EXPECT_EQ(frequency(0.70, 2.0 - eps, C::C, k), L::level_2);
        EXPECT_EQ(frequency(0.4, 1.0, C::C, k), L::level_2);  // CAP 0.16
        EXPECT_EQ(frequency(0.4 - eps, 1.0, C::C, k), L::level_3);  // no omega floor at Level 3
        EXPECT_EQ(frequency(0.4, 1.0 - eps, C::C, k), L::level_3);
        EXPECT_EQ(frequency(0.35, n_alpha_for(0.35, 0.096), C::C, k), L::level_3);
        EXPECT_EQ(frequency(0.35, n_alpha_for(0.35, 0.096 * (1 - eps)), C::C, k), L::below_level_3);
    }
}

TEST(FlyingQualitiesFlightPath, StrictLimits) {
    EXPECT_EQ(flight_path_verdict(-0.05).level, L::level_1);
    EXPECT_EQ(flight_path_verdict(0.06 - eps).level, L::level_1);
    EXPECT_EQ(flight_path_verdict(0.06).level, L::level_2);  // "less positive than": 0.06 is outside
    EXPECT_EQ(flight_path_verdict(0.15 - eps).level, L::level_2);
    EXPECT_EQ(flight_path_verdict(0.15).level, L::level_3);
    EXPECT_EQ(flight_path_verdict(0.2399).level, L::level_3);
    EXPECT_EQ(flight_path_verdict(0.24).level, L::below_level_3);
}

TEST(FlyingQualitiesTuckAndPhugoid, DoublingTimes) {
    EXPECT_EQ(tuck_verdict(6.0).level, L::level_3);
    EXPECT_EQ(tuck_verdict(6.0 - eps).level, L::below_level_3);
    EXPECT_EQ(tuck_verdict(6.0 + eps).level, L::level_3);
    // Phugoid T2 exactly 55 s: a pair with Re s = ln2/55.
    const double a = std::numbers::ln2 / 55.0;
    EXPECT_EQ(phugoid_verdict(make_mode({a, 0.05}, {a, -0.05})).level, L::level_3);
    const double a_out = std::numbers::ln2 / (55.0 - 1e-6);
    EXPECT_EQ(phugoid_verdict(make_mode({a_out, 0.05}, {a_out, -0.05})).level, L::below_level_3);
    // zeta exactly 0.04: sigma = 0.04 omega.
    const double w = 0.1, sigma = 0.04 * w, b = w * std::sqrt(1.0 - 0.04 * 0.04);
    EXPECT_EQ(phugoid_verdict(make_mode({-sigma, b}, {-sigma, -b})).level, L::level_1);
    EXPECT_EQ(phugoid_verdict(make_mode({-sigma * (1 - 1e-6), b}, {-sigma * (1 - 1e-6), -b})).level, L::level_2);
}

// The summary of a model given by its modes alone.
LongitudinalFlyingQualities judge(const Mode& sp, const Mode& ph, std::optional<double> n_alpha, C c,
                                  std::optional<double> slope_rad_per_mps = std::nullopt) {
    LongitudinalQuantities q;
    q.short_period = sp;
    q.phugoid = ph;
    q.n_alpha_g_per_rad = n_alpha;
    q.flight_path_slope_rad_per_mps = slope_rad_per_mps;
    FlyingQualitiesInput in;
    in.category = c;
    in.category_given = true;
    return longitudinal_flying_qualities(q, in);
}

Mode pair(double omega, double zeta) {
    const double a = -zeta * omega, b = omega * std::sqrt(1.0 - zeta * zeta);
    return make_mode({a, b}, {a, -b});
}

TEST(FlyingQualitiesTuck, DetectedExactlyWhereThePairTurnsRealAndPositive) {
    const Mode sp = pair(1.346, 0.351);
    // An oscillatory divergence is the phugoid's (3.2.1.2), not a tuck.
    const LongitudinalFlyingQualities osc = judge(sp, make_mode({0.001, 0.03}, {0.001, -0.03}), 10.0, C::B);
    EXPECT_FALSE(osc.speed_stability.divergent);
    EXPECT_EQ(osc.speed_stability.verdict.level, L::level_1);
    // Two real roots, the larger -1e-12: no divergence; +1e-12: a tuck, T2 = ln2/s.
    const LongitudinalFlyingQualities stable = judge(sp, make_mode(-0.05, -1e-12), 10.0, C::B);
    EXPECT_FALSE(stable.speed_stability.divergent);
    const LongitudinalFlyingQualities zero = judge(sp, make_mode(-0.05, 0.0), 10.0, C::B);
    EXPECT_FALSE(zero.speed_stability.divergent);
    const LongitudinalFlyingQualities tuck = judge(sp, make_mode(-0.05, 1e-12), 10.0, C::B);
    EXPECT_TRUE(tuck.speed_stability.divergent);
    EXPECT_EQ(*tuck.speed_stability.root_per_s, 1e-12);
    EXPECT_REL(tuck.speed_stability.time_to_double_s, std::numbers::ln2 / 1e-12, 1e-15);
    EXPECT_EQ(tuck.speed_stability.verdict.level, L::level_3);
    const LongitudinalFlyingQualities fast = judge(sp, make_mode(-0.05, std::numbers::ln2 / 5.0), 10.0, C::B);
    EXPECT_EQ(fast.speed_stability.verdict.level, L::below_level_3);
    EXPECT_EQ(fast.level, L::below_level_3);
    EXPECT_TRUE(fast.deciding & fq_speed_stability);
    EXPECT_TRUE(fast.deciding & fq_phugoid);  // T2 5 s < 55 s too
    EXPECT_REL(fast.phugoid_time_to_double_s, 5.0, 1e-12);
}

TEST(FlyingQualitiesSummary, WorstLevelAndDecidingParagraphs) {
    // CR-2144 747 FC10's modes (spec §10.2) with its n/alpha: category A makes the frequency Level 2.
    const Mode sp = make_mode({-0.472319, 1.260189}, {-0.472319, -1.260189});
    const Mode ph = make_mode({-0.00942809, 0.0295712}, {-0.00942809, -0.0295712});
    const LongitudinalFlyingQualities b = judge(sp, ph, 10.0696, C::B);
    EXPECT_EQ(b.level, L::level_1);
    EXPECT_REL(b.cap_per_g_s2, 0.179865, 1e-5);
    EXPECT_EQ(b.sp_damping->level, L::level_1);
    EXPECT_EQ(b.sp_frequency->level, L::level_1);
    EXPECT_FALSE(b.flight_path_applies);
    const LongitudinalFlyingQualities a = judge(sp, ph, 10.0696, C::A);
    EXPECT_EQ(a.sp_damping->level, L::level_1);  // 0.35096 >= 0.35, just
    EXPECT_EQ(a.sp_frequency->level, L::level_2);  // CAP 0.18 < 0.28
    EXPECT_EQ(a.level, L::level_2);
    EXPECT_EQ(a.deciding, unsigned{fq_sp_frequency});
    EXPECT_EQ(a.sp_level(), L::level_2);
    EXPECT_EQ(io::sp_frequency_reason(a, false), "CAP 0.18 < 0.28 (Level 1 minimum)");
    // Category C, class not given, with the FC10 slope -0.0486264 deg/kt.
    const double slope = -0.0486264 / (180.0 / std::numbers::pi * 1852.0 / 3600.0);
    const LongitudinalFlyingQualities c = judge(sp, ph, 10.0696, C::C, slope);
    EXPECT_TRUE(c.flight_path_applies);
    EXPECT_REL(c.flight_path_slope_deg_per_kt, -0.0486264, 1e-12);
    EXPECT_EQ(c.flight_path->level, L::level_1);
    EXPECT_EQ(c.level, L::level_1);
    EXPECT_EQ(io::sp_frequency_reason(c, false), "meets Level 1; class not given: classes I, II-C, IV limits used");
    EXPECT_EQ(io::flight_path_reason(c, false),
              "dgamma/dV -0.0486 deg/kt < 0.06 at the trim speed (the standard asks for V_omin)");
}

TEST(FlyingQualitiesSummary, DivergentShortPeriodIsBelowLevel3) {
    const LongitudinalFlyingQualities d = judge(make_mode(-2.0, 0.3), pair(0.1, 0.1), 5.0, C::B);
    EXPECT_EQ(d.sp_damping->level, L::below_level_3);
    EXPECT_EQ(d.sp_frequency->level, L::below_level_3);
    EXPECT_FALSE(d.cap_per_g_s2);
    EXPECT_EQ(io::sp_damping_reason(d, false), "short period divergent (s = +0.3 1/s)");
    // n/alpha <= 0: CAP undefined.
    const LongitudinalFlyingQualities n = judge(pair(2.0, 0.5), pair(0.1, 0.1), -1.0, C::B);
    EXPECT_FALSE(n.cap_per_g_s2);
    EXPECT_EQ(n.sp_frequency->level, L::below_level_3);
}

// The shipped 747 in approach, as spec §10.3 takes it: no Cm_delta, C_Ldelta = 0.
Case approach_without_elevator() {
    Case c = io::load_case({io::CaseSource{test::config("boeing-747-approach.yaml")}}, {});
    c.aircraft->pitch->Cm_delta.reset();
    c.aircraft->pitch->CL_delta = 0.0;
    return c;
}

TEST(FlyingQualitiesPitchData, Boeing747ApproachReferenceValues) {
    Case c = approach_without_elevator();
    c.flying_qualities.airplane_class = AirplaneClass::III;
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.flying_qualities);
    const LongitudinalFlyingQualities& fq = *an.flying_qualities;
    EXPECT_REL(fq.quantities.short_period->natural_frequency_rad_s, 0.909418, 1e-6);
    EXPECT_REL(fq.quantities.short_period->damping_ratio, 0.629786, 1e-6);
    EXPECT_REL(fq.quantities.n_alpha_g_per_rad, 5.36215, 1e-6);
    EXPECT_REL(fq.cap_per_g_s2, 0.154237, 1e-5);
    EXPECT_REL(fq.flight_path_slope_deg_per_kt, 0.00825843, 1e-5);
    EXPECT_FALSE(fq.quantities.n_alpha_elevator_lift);
    EXPECT_FALSE(fq.quantities.cap_response_per_g_s2);
    EXPECT_FALSE(fq.quantities.elevator_per_g_rad);
    EXPECT_EQ(fq.phugoid.level, L::level_2);
    EXPECT_EQ(fq.level, L::level_2);  // category B by default: the phugoid decides
    EXPECT_EQ(fq.deciding, unsigned{fq_phugoid});
    const auto with = [&](C cat) {
        Case k = c;
        k.flying_qualities.category = cat;
        k.flying_qualities.category_given = true;
        return *analyze(k).flying_qualities;
    };
    const LongitudinalFlyingQualities a = with(C::A);
    EXPECT_EQ(a.sp_damping->level, L::level_1);
    EXPECT_EQ(a.sp_frequency->level, L::below_level_3);
    EXPECT_EQ(io::sp_frequency_reason(a, false), "CAP 0.154 < 0.16 (Level 3 minimum)");
    EXPECT_EQ(a.level, L::below_level_3);
    const LongitudinalFlyingQualities b = with(C::B);
    EXPECT_EQ(b.sp_damping->level, L::level_1);
    EXPECT_EQ(b.sp_frequency->level, L::level_1);
    EXPECT_EQ(b.level, L::level_2);
    const LongitudinalFlyingQualities cc = with(C::C);
    EXPECT_EQ(cc.sp_damping->level, L::level_1);
    EXPECT_EQ(cc.sp_frequency->level, L::level_2);
    EXPECT_EQ(io::sp_frequency_reason(cc, false), "CAP 0.154 < 0.16 (Level 1 minimum)");
    EXPECT_EQ(cc.flight_path->level, L::level_1);
    EXPECT_EQ(cc.level, L::level_2);
}

TEST(FlyingQualitiesPitchData, NAlphaCapAndSlopeAgainstTheirClosedForms) {
    // With the elevator (the shipped file): spec §4.2's closed form from the descriptor entries.
    const Case c = io::load_case({io::CaseSource{test::config("boeing-747-approach.yaml")}}, {});
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.full && an.full->ok() && an.flying_qualities);
    const FullModel& f = *an.full->linearization.model;
    const double V = f.speed_mps, g = f.gravity_mps2;
    const double n_alpha = (V / g) * (f.Gamma_p_alpha - f.Gamma_p_delta * f.M_p_alpha / f.M_p_delta) /
                           (1.0 - f.Gamma_p_q + f.Gamma_p_delta * f.M_p_q / f.M_p_delta);
    const LongitudinalFlyingQualities& fq = *an.flying_qualities;
    EXPECT_REL(fq.quantities.n_alpha_g_per_rad, n_alpha, 1e-12);
    EXPECT_TRUE(fq.quantities.n_alpha_elevator_lift);
    const double omega = *an.full->modes.short_period.natural_frequency_rad_s;
    EXPECT_REL(fq.cap_per_g_s2, omega * omega / n_alpha, 1e-12);
    // The steady pull-up per rad of elevator: q from the two short-period rows by Cramer's rule.
    const double det = f.Gamma_p_alpha * f.M_p_q + (1.0 - f.Gamma_p_q) * f.M_p_alpha;
    const double q = (-f.Gamma_p_alpha * f.M_p_delta + f.M_p_alpha * f.Gamma_p_delta) / det;
    const double dn = V * q / g;
    EXPECT_REL(fq.quantities.cap_response_per_g_s2, f.M_delta / dn, 1e-12);
    EXPECT_REL(fq.quantities.elevator_per_g_rad, 1.0 / dn, 1e-12);
    EXPECT_LT(*fq.quantities.elevator_per_g_rad, 0.0);  // trailing edge up per g
    // Without the elevator's lift (C_Ldelta = 0) the 4-state steady state with the elevator column
    // gives (U_V - U_alpha Gamma'_V/Gamma'_alpha)/g, the form without Cm_delta.
    Case no_lift = c;
    no_lift.aircraft->pitch->CL_delta = 0.0;
    const Analysis a2 = analyze(no_lift);
    const FullModel& f2 = *a2.full->linearization.model;
    EXPECT_REL(a2.flying_qualities->quantities.flight_path_slope_rad_per_mps,
               (f2.U_V - f2.U_alpha * f2.Gamma_p_V / f2.Gamma_p_alpha) / f2.gravity_mps2, 1e-10);
    EXPECT_REL(a2.flying_qualities->quantities.n_alpha_g_per_rad, (V / g) * f2.Gamma_p_alpha / (1.0 - f2.Gamma_p_q),
               1e-12);
}

TEST(FlyingQualitiesPitchData, DampingFootnoteAboveTwentyThousandFeet) {
    // A short period below Table IV's 0.15 (Cm_q and Cm_alpha_dot tiny) at 30 000 ft and at 10 000 ft.
    Case c = approach_without_elevator();
    c.aircraft->pitch->Cm_q = -0.2;
    c.aircraft->pitch->Cm_alpha_dot = 0.0;
    c.aircraft->pitch->CL_alpha_dot = 0.0;
    c.aircraft->pitch->CL_q = 0.0;
    c.aircraft->pitch->Cm_alpha = -10.0;  // zeta_sp 0.097 at 30 000 ft
    c.condition->altitude_m = 30000.0 * 0.3048;
    const LongitudinalFlyingQualities high = *analyze(c).flying_qualities;
    ASSERT_EQ(high.sp_damping->level, L::below_level_3);
    EXPECT_TRUE(high.damping_note_above_20000_ft);
    EXPECT_NE(io::sp_damping_reason(high, false).find("above 20 000 ft"), std::string::npos);
    c.condition->altitude_m = 10000.0 * 0.3048;
    const LongitudinalFlyingQualities low = *analyze(c).flying_qualities;
    ASSERT_EQ(low.sp_damping->level, L::below_level_3);
    EXPECT_FALSE(low.damping_note_above_20000_ft);
}

// The flying_qualities: input through the case files, --set and --vary.
using case_text::ErrorOf;
using case_text::Load;

const std::string kPitchCase = case_text::kMirage + "  chord: 5 m\n  pitch_inertia: 50000 kg m^2\n  Cm_alpha: -0.5\n"
                                                    "  Cm_q: -10\n" + case_text::kCondition;

TEST(FlyingQualitiesInput, DefaultsAndValues) {
    const Case d = Load(kPitchCase);
    EXPECT_EQ(d.flying_qualities.category, C::B);
    EXPECT_FALSE(d.flying_qualities.category_given);
    EXPECT_FALSE(d.flying_qualities.airplane_class);
    const Case c = Load(kPitchCase + "flying_qualities:\n  category: C\n  class: II-L\n");
    EXPECT_EQ(c.flying_qualities.category, C::C);
    EXPECT_TRUE(c.flying_qualities.category_given);
    EXPECT_EQ(c.flying_qualities.airplane_class, AirplaneClass::II_L);
    const Case s = Load(kPitchCase, {{"flying_qualities.category=A"}, {"flying_qualities.class=II"}});
    EXPECT_EQ(s.flying_qualities.category, C::A);
    EXPECT_EQ(s.flying_qualities.airplane_class, AirplaneClass::II);
}

TEST(FlyingQualitiesInput, Errors) {
    EXPECT_EQ(ErrorOf(kPitchCase + "flying_qualities:\n  category: D\n"),
              "mirage.yaml:18:13: flying_qualities.category: expected a MIL-F-8785C Flight Phase Category (A, B, C), "
              "got \"D\"");
    EXPECT_EQ(ErrorOf(kPitchCase + "flying_qualities:\n  class: V\n"),
              "mirage.yaml:18:10: flying_qualities.class: expected a MIL-F-8785C airplane Class (I, II, II-L, II-C, "
              "III, IV), got \"V\"");
    EXPECT_EQ(ErrorOf(kPitchCase + "flying_qualities:\n  category: C\n  class: II\n"),
              "mirage.yaml:19:10: flying_qualities.class: class II in Category C: give II-L (land-based) or II-C "
              "(carrier-based), which Figure 3 of MIL-F-8785C treats differently");
    EXPECT_NE(ErrorOf(kPitchCase + "flying_qualities:\n  categry: C\n").find("unknown key; did you mean \"category\"?"),
              std::string::npos);
    EXPECT_NE(ErrorOf(kPitchCase, {{"flying_qualities.category=C"}, {"flying_qualities.class=II"}})
                  .find("class II in Category C"),
              std::string::npos);
}

TEST(FlyingQualitiesInput, VaryTheCategory) {
    const Case base = Load(kPitchCase);
    const io::CaseKey key = io::compile_key(base, "flying_qualities.category", {"--vary", 1, 1});
    EXPECT_EQ(key.kind(), io::CaseKey::Kind::category);
    Case c = base;
    key.set(c, key.parse("C", {"--vary", 1, 27}));
    EXPECT_EQ(c.flying_qualities.category, C::C);
    EXPECT_TRUE(c.flying_qualities.category_given);
    try {
        (void)key.parse("E", {"--vary", 1, 27});
        ADD_FAILURE() << "no InputError";
    } catch (const io::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected a MIL-F-8785C Flight Phase Category (A, B, C)"),
                  std::string::npos);
    }
    // A base case of class II cannot vary into Category C.
    const Case ii = Load(kPitchCase + "flying_qualities:\n  class: II\n");
    const io::CaseKey k2 = io::compile_key(ii, "flying_qualities.category", {"--vary", 1, 1});
    EXPECT_THROW((void)k2.parse("C", {"--vary", 1, 27}), io::InputError);
    const io::CaseKey k3 = io::compile_key(base, "flying_qualities.class", {"--vary", 1, 1});
    Case k3c = base;
    k3.set(k3c, k3.parse("IV", {"--vary", 1, 24}));
    EXPECT_EQ(k3c.flying_qualities.airplane_class, AirplaneClass::IV);
}

}  // namespace
