// The shipped configs of the full model load through io::load_case and give the values their
// comments quote, which are the reference results of docs/model.md §4
// (30-digit oracle; relative tolerance 1e-4). The published numbers are Nelson's, Etkin & Reid's
// and NASA CR-2144's.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/atmosphere.hpp"
#include "core/etkin.hpp"
#include "core/full_analysis.hpp"
#include "core/trim.hpp"
#include "io/case_loader.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using phugoid::test::config;

constexpr double tol = 1e-4;

Case load(const std::string& name, const std::vector<std::string>& sets = {}) {
    std::vector<io::Override> overrides;
    for (const std::string& s : sets) overrides.push_back({s});
    return io::load_case({io::CaseSource{config(name)}}, overrides);
}

FullAnalysis analyze_full(const Case& c) {
    EXPECT_TRUE(c.aircraft && c.condition && c.aircraft->pitch);
    const AtmosphereState atm = atmosphere_at(*c.condition);
    const TrimResult tr = trim(*c.aircraft, atm, condition_speed(*c.condition, atm), c.condition->gravity_mps2);
    EXPECT_EQ(tr.status, TrimStatus::ok);
    FullAnalysis fa = full_analysis(*c.aircraft, *c.aircraft->pitch, *c.condition, atm, tr);
    EXPECT_TRUE(fa.ok());
    return fa;
}

void expect_pair(const Mode& mode, double re, double im) {
    EXPECT_REL(mode.eigenvalues[0].real(), re, tol);
    EXPECT_REL(std::abs(mode.eigenvalues[0].imag()), im, tol);
}

void expect_mode(const Mode& mode, double natural_frequency, double damping_ratio) {
    EXPECT_REL(mode.natural_frequency_rad_s, natural_frequency, tol);
    EXPECT_REL(mode.damping_ratio, damping_ratio, tol);
}

TEST(PublishedConfigs, NavionWithNelsonsSimplificationsHasHisRoots) {
    const FullAnalysis fa = analyze_full(load("navion-nelson.yaml"));
    expect_pair(fa.modes.phugoid, -0.0170999, 0.212881);
    expect_pair(fa.modes.short_period, -2.50847, 2.59149);
}

TEST(PublishedConfigs, NavionNelsonWithTheConsistentTrim) {
    // Thrust along V and CL0 = W/(qS): lift equals weight.
    const FullAnalysis fa = analyze_full(
        load("navion-nelson.yaml", {"aircraft.thrust_angle=0 deg", "aircraft.CL0=0.405985012"}));
    expect_mode(fa.modes.phugoid, 0.212523, 0.0800340);
    expect_mode(fa.modes.short_period, 3.60663, 0.695487);
}

TEST(PublishedConfigs, NavionAsItFlies) {
    const FullAnalysis fa = analyze_full(load("navion.yaml"));
    expect_pair(fa.modes.phugoid, -0.0274685, 0.214155);
    expect_mode(fa.modes.phugoid, 0.215909, 0.127222);
    expect_pair(fa.modes.short_period, -2.49604, 2.55647);
    ASSERT_TRUE(fa.modes.height);
    EXPECT_REL(fa.modes.height->eigenvalue, -9.33684e-4, tol);
    EXPECT_REL(fa.comparison.quasi_static.natural_frequency_rad_s, 0.216103, tol);
    EXPECT_REL(fa.comparison.quasi_static.damping_ratio, 0.132910, tol);
    EXPECT_REL(fa.comparison.cg.natural_frequency_rad_s, 0.260224, tol);
    EXPECT_REL(fa.comparison.phillips.natural_frequency_rad_s, 0.212029, tol);
    EXPECT_REL(fa.comparison.phillips.damping_ratio, 0.0768090, tol);
}

TEST(PublishedConfigs, Boeing747ApproachAsItFlies) {
    const FullAnalysis fa = analyze_full(load("boeing-747-approach.yaml"));
    EXPECT_REL(fa.trim.mach, 0.249441, tol);
    expect_mode(fa.modes.phugoid, 0.139637, 0.0124211);
    expect_mode(fa.modes.short_period, 0.909418, 0.629786);
    ASSERT_TRUE(fa.modes.height);
    EXPECT_REL(fa.modes.height->eigenvalue, -8.31785e-4, tol);
    EXPECT_EQ(fa.flying_qualities.level, FlyingQualitiesLevel::level_2);
    EXPECT_EQ(fa.cg_flying_qualities.level, FlyingQualitiesLevel::level_1);
}

TEST(PublishedConfigs, Boeing747ApproachWithCr2144sAssumptions) {
    const std::vector<std::string> cr2144{"condition.atmosphere=constant_density", "aircraft.engine=rocket"};
    const FullAnalysis fa = analyze_full(load("boeing-747-approach.yaml", cr2144));
    expect_mode(fa.modes.phugoid, 0.137465, 0.0164906);
    expect_mode(fa.modes.short_period, 0.909057, 0.629908);

    std::vector<std::string> table_ix4 = cr2144;
    table_ix4.push_back("aircraft.Cm_M=-0.0304");
    const FullAnalysis ix4 = analyze_full(load("boeing-747-approach.yaml", table_ix4));
    expect_mode(ix4.modes.phugoid, 0.126764, 0.0228993);
    expect_mode(ix4.modes.short_period, 0.909815, 0.628684);
}

TEST(PublishedConfigs, Boeing747EtkinFromItsStabilityDerivatives) {
    const Case c = load("boeing-747-etkin.yaml");
    ASSERT_TRUE(c.stability_derivatives);
    EXPECT_FALSE(c.aircraft || c.condition || c.linear_model);
    const EtkinAnalysis e = etkin_analysis(*c.stability_derivatives);
    ASSERT_TRUE(e.ok());
    // Etkin's A in English units (ft, s): the rows of u and w in ft/s are the same in m/s.
    EXPECT_REL(e.A(0, 0), -0.0068703, tol);
    EXPECT_REL(e.A(0, 1), 0.013951, tol);
    EXPECT_REL(e.A(0, 3), -32.2 * 0.3048, tol);
    EXPECT_REL(e.A(1, 0), -0.090546, tol);
    EXPECT_REL(e.A(1, 1), -0.31507, tol);
    EXPECT_REL(e.A(1, 2), 773.978 * 0.3048, tol);
    EXPECT_REL(e.A(2, 0), 1.18701e-4 / 0.3048, tol);
    EXPECT_REL(e.A(2, 1), -1.02517e-3 / 0.3048, tol);
    EXPECT_REL(e.A(2, 2), -0.428416, tol);
    EXPECT_REL(e.characteristic[0], 0.750352, tol);
    EXPECT_REL(e.characteristic[1], 0.934810, tol);
    EXPECT_REL(e.characteristic[2], 9.46033e-3, tol);
    EXPECT_REL(e.characteristic[3], 4.19322e-3, tol);
    expect_pair(e.modes.phugoid, -0.00329056, 0.0672346);
    expect_mode(e.modes.phugoid, 0.0673151, 0.0488829);
    EXPECT_REL(e.modes.phugoid.period_s, 93.452, tol);
    expect_pair(e.modes.short_period, -0.371885, 0.887178);
    EXPECT_REL(e.comparison.quasi_static.natural_frequency_rad_s, 0.0672043, tol);
    EXPECT_REL(e.comparison.quasi_static.damping_ratio, 0.0628769, tol);
    EXPECT_REL(e.comparison.quasi_static_1.natural_frequency_rad_s, 0.0673373, tol);
    EXPECT_REL(e.comparison.quasi_static_1.damping_ratio, 0.0490539, tol);
    EXPECT_REL(e.comparison.phillips.natural_frequency_rad_s, 0.0575059, tol);
    EXPECT_REL(e.comparison.phillips.damping_ratio, 0.0434732, tol);
    EXPECT_REL(e.lanchester.period_s, 106.795, tol);
}

TEST(PublishedConfigs, AirbusWithPitchDataLoadsAndTrims) {
    // No published roots: the notes give its A matrix only (configs/airbus-linear.yaml), which is not
    // that of this polar. The notes' pitch data, as given:
    const Case c = load("airbus.yaml");
    ASSERT_TRUE(c.aircraft && c.aircraft->pitch);
    const PitchData& p = *c.aircraft->pitch;
    EXPECT_DOUBLE_EQ(p.chord_m, 6.61);
    EXPECT_DOUBLE_EQ(p.pitch_inertia_kg_m2, 9.72e6);
    EXPECT_DOUBLE_EQ(p.Cm0, -0.025);
    ASSERT_TRUE(p.Cm_delta);
    EXPECT_DOUBLE_EQ(*p.Cm_delta, -1.46);
    EXPECT_DOUBLE_EQ(p.CL_alpha_dot, -3.0);
    EXPECT_REL(c.aircraft->CL_alpha_per_rad, 4.982, 1e-4);  // the notes' rounding of alpha/11.5 deg
    const FullAnalysis fa = analyze_full(c);
    EXPECT_TRUE(fa.trim.delta_e_rad.has_value());
    EXPECT_EQ(fa.modes.phugoid.kind, ModeKind::oscillatory);
}

TEST(PublishedConfigs, AnalyzeOfEachExitsZero) {
    for (const char* name : {"navion.yaml", "navion-nelson.yaml", "boeing-747-approach.yaml", "boeing-747-etkin.yaml",
                             "airbus.yaml"}) {
        const phugoid::test::Result r = phugoid::test::run({"analyze", config(name)});
        EXPECT_EQ(r.code, 0) << name << ": " << r.err;
    }
}

}  // namespace
