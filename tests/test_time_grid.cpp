// The time grid of a history (core/time_grid): the default horizon's rules, nice steps, the
// samples and their count.
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/time_grid.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

phugoid::Analysis analysis_of(const phugoid::Case& c) { return phugoid::analyze(c); }

TEST(TimeGrid, NiceStepsRoundDown) {
    EXPECT_EQ(phugoid::nice_step_below(2.104), 2.0);
    EXPECT_EQ(phugoid::nice_step_below(2.3), 2.0);
    EXPECT_EQ(phugoid::nice_step_below(0.3), 0.25);
    EXPECT_EQ(phugoid::nice_step_below(7.0), 5.0);
    EXPECT_EQ(phugoid::nice_step_below(1.0), 1.0);
    EXPECT_EQ(phugoid::nice_step_below(10.0), 10.0);
    EXPECT_DOUBLE_EQ(phugoid::nice_step_below(0.0999), 0.05);
}

TEST(TimeGrid, DefaultMirageSeaLevelDecaysToOnePercent) {
    // ln(100)/3.50827e-3 = 1312.67 s, rounded up to a multiple of T/40 = 2.104 -> 2 s.
    const phugoid::Analysis an = analysis_of(aircraft_case(mirage(), level_flight(0.0, 200.0)));
    const phugoid::DefaultTimeGrid d = phugoid::default_time_grid(an.roots);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::decay_to_1_percent);
    EXPECT_REL(d.unrounded_horizon_s, 1312.67, 1e-5);
    EXPECT_EQ(d.grid.dt_s, 2.0);
    EXPECT_EQ(d.grid.t_end_s, 1314.0);
}

TEST(TimeGrid, DefaultConstantDensityIsTenPeriods) {
    // s1 = 0: T = 92.04774 s (docs/model.md §3.2), 10 T = 920.48 s, dt = 2 s.
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    const phugoid::DefaultTimeGrid d = phugoid::default_time_grid(analysis_of(aircraft_case(mirage(), constant)).roots);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::neutral_10_periods);
    EXPECT_REL(d.unrounded_horizon_s, 920.4774, 1e-6);
    EXPECT_EQ(d.grid.dt_s, 2.0);
    EXPECT_EQ(d.grid.t_end_s, 922.0);
}

TEST(TimeGrid, FloorCapAndUnstableRules) {
    phugoid::Roots fast;  // decays within 2 periods: floored at 5 T = 5 * 2 pi/0.07
    fast.s1 = -0.1;
    fast.a = -0.05;
    fast.b = 0.07;
    phugoid::DefaultTimeGrid d = phugoid::default_time_grid(fast);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::floor_5_periods);
    EXPECT_REL(d.unrounded_horizon_s, std::log(100.0) / 0.05, 1e-12);
    EXPECT_GE(d.grid.t_end_s, 5.0 * 2.0 * pi / 0.07);
    EXPECT_LT(d.grid.t_end_s, 5.0 * 2.0 * pi / 0.07 + d.grid.dt_s);

    phugoid::Roots slow = fast;  // s1 = -1e-4: 46 052 s, capped at 2 h
    slow.s1 = -1e-4;
    d = phugoid::default_time_grid(slow);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::cap_2_hours);
    EXPECT_EQ(d.grid.t_end_s, 7200.0);

    phugoid::Roots growing = fast;  // a > 0: 10 periods
    growing.a = 0.003;
    d = phugoid::default_time_grid(growing);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::unstable_10_periods);
    EXPECT_REL(d.unrounded_horizon_s, 10.0 * 2.0 * pi / 0.07, 1e-12);
}

TEST(TimeGrid, AFastDivergenceAmongTheModelsRootsSetsTheHorizon) {
    // The phugoid and height roots decay (the grid's reference roots), but the model has a root
    // +0.2 /s (a statically unstable airplane's short period): the horizon is its 100-fold growth,
    // ln(100)/0.2 = 23.03 s, not "both modes decay" over 4900 s.
    phugoid::Roots roots;
    roots.s1 = -9e-4;
    roots.a = -0.03;
    roots.b = 0.21;
    const std::array<phugoid::Complex, 5> all{phugoid::Complex(-9e-4, 0.0), phugoid::Complex(-0.03, 0.21),
                                              phugoid::Complex(-0.03, -0.21), phugoid::Complex(0.2, 0.0),
                                              phugoid::Complex(-4.0, 0.0)};
    const phugoid::DefaultTimeGrid d = phugoid::default_time_grid(roots, all);
    EXPECT_EQ(d.rule, phugoid::HorizonRule::grows_100_fold);
    EXPECT_REL(d.unrounded_horizon_s, std::log(100.0) / 0.2, 1e-15);
    EXPECT_LE(d.grid.dt_s, d.unrounded_horizon_s / 50.0);
    EXPECT_GE(d.grid.t_end_s, d.unrounded_horizon_s);
    EXPECT_LT(d.grid.t_end_s, d.unrounded_horizon_s + d.grid.dt_s);
    // The reference roots alone: every mode decays.
    EXPECT_EQ(phugoid::default_time_grid(roots).rule, phugoid::HorizonRule::decay_to_1_percent);
    // A root within the neutral tolerance (64 ulp of the spectral radius 4) of zero is neutral.
    std::array<phugoid::Complex, 5> neutral = all;
    neutral[3] = phugoid::Complex(1e-15, 0.0);
    EXPECT_EQ(phugoid::default_time_grid(roots, neutral).rule, phugoid::HorizonRule::neutral_10_periods);
}

TEST(TimeGrid, TimesEndExactlyAtTheHorizon) {
    const std::vector<double> t = phugoid::grid_times({10.0, 3.0});
    EXPECT_EQ(t, (std::vector<double>{0.0, 3.0, 6.0, 9.0, 10.0}));
    const std::vector<double> u = phugoid::grid_times({1200.0, 0.5});
    ASSERT_EQ(u.size(), 2401u);
    EXPECT_EQ(u[1001], 500.5);  // k dt by multiplication: no accumulated rounding
    EXPECT_EQ(u.back(), 1200.0);
}

TEST(TimeGrid, PointCountIsTheNumberOfTimes) {
    // Counted by hand: t_end on the grid, between two points, and quotients a rounding off an integer.
    EXPECT_EQ(phugoid::grid_point_count({10.0, 3.0}), 5.0);  // 0 3 6 9 10
    EXPECT_EQ(phugoid::grid_point_count({9.0, 3.0}), 4.0);   // 0 3 6 9
    EXPECT_EQ(phugoid::grid_point_count({0.3, 0.1}), 4.0);   // 0 0.1 0.2 0.3
    EXPECT_EQ(phugoid::grid_point_count({1200.0, 0.5}), 2401.0);
    EXPECT_EQ(phugoid::grid_point_count({1.0, 3.0}), 2.0);   // 0 and t_end
    EXPECT_EQ(phugoid::grid_point_count({7.0, 0.7}), 11.0);     // 7/0.7 = 10.000000000000002: 0 .. 7
    EXPECT_EQ(phugoid::grid_point_count({100.0, 0.3}), 335.0);  // 0 .. 99.9 (334 points) and 100
}

TEST(TimeGrid, ReferenceTimeIsThePeriodOrTheFastestRoot) {
    phugoid::Roots pair;  // T = 2 pi/b
    pair.s1 = -0.01;
    pair.a = -0.02;
    pair.b = 0.07;
    EXPECT_REL(phugoid::reference_time(pair), 2.0 * pi / 0.07, 1e-15);
    phugoid::Roots real;  // three real roots: 2 pi over the largest |root|
    real.kind = phugoid::RootsKind::real;
    real.s1 = -0.01;
    real.s2 = -0.2;
    real.s3 = -0.05;
    EXPECT_REL(phugoid::reference_time(real), 2.0 * pi / 0.2, 1e-15);
    real.s1 = real.s2 = real.s3 = 0.0;
    EXPECT_EQ(phugoid::reference_time(real), 100.0);
}

TEST(TimeGrid, HistoryGridIsTheRequestOrTheDefault) {
    const phugoid::Analysis an = analysis_of(aircraft_case(mirage(), level_flight(0.0, 200.0)));
    const phugoid::HistoryGrid d = phugoid::history_grid(an.roots, std::nullopt);
    EXPECT_TRUE(d.default_used);
    EXPECT_EQ(d.grid.t_end_s, 1314.0);  // as DefaultMirageSeaLevelDecaysToOnePercent
    EXPECT_EQ(d.grid.dt_s, 2.0);
    EXPECT_EQ(d.times.size(), 658u);
    const phugoid::HistoryGrid r = phugoid::history_grid(an.roots, phugoid::TimeGrid{10.0, 3.0});
    EXPECT_FALSE(r.default_used);
    EXPECT_EQ(r.default_grid.grid.t_end_s, 1314.0);
    EXPECT_EQ(r.times, (std::vector<double>{0.0, 3.0, 6.0, 9.0, 10.0}));
}

// The grid of --t-end and --dt (core/time_grid requested_time_grid): the default's for what is not
// given, a step not given at most t_end/50 rounded down, and the grids refused. A period of 100 s
// gives the default step T/40 = 2.5 s.
TEST(TimeGrid, ARequestedHorizonWithoutAStepHasAtLeastFiftySteps) {
    phugoid::Roots r;
    r.s1 = -0.01;
    r.a = -0.005;
    r.b = 2.0 * pi / 100.0;
    ASSERT_EQ(phugoid::default_time_grid(r).grid.dt_s, 2.5);

    phugoid::RequestedGrid g = phugoid::requested_time_grid(r, 60.0, std::nullopt);  // 60/50 = 1.2 -> 1 s
    EXPECT_EQ(g.problem, phugoid::GridProblem::none);
    EXPECT_EQ(g.grid.t_end_s, 60.0);
    EXPECT_EQ(g.grid.dt_s, 1.0);
    EXPECT_EQ(g.points, 61.0);
    g = phugoid::requested_time_grid(r, 125.0, std::nullopt);  // 125/50 = 2.5: the default step itself
    EXPECT_EQ(g.grid.dt_s, 2.5);
    g = phugoid::requested_time_grid(r, 1000.0, std::nullopt);  // 1000/50 = 20 > 2.5
    EXPECT_EQ(g.grid.dt_s, 2.5);
    EXPECT_EQ(g.points, 401.0);

    // A step given is kept, with the default horizon: ln(100)/0.005 = 921.03 s, up to a multiple of 2.5 s.
    g = phugoid::requested_time_grid(r, std::nullopt, 0.5);
    EXPECT_EQ(g.problem, phugoid::GridProblem::none);
    EXPECT_EQ(g.grid.dt_s, 0.5);
    EXPECT_EQ(g.grid.t_end_s, 922.5);
    g = phugoid::requested_time_grid(r, 3.0, 2.0);  // 0, 2 and t_end = 3 itself
    EXPECT_EQ(g.points, 3.0);

    g = phugoid::requested_time_grid(r, 10.0, 20.0);
    EXPECT_EQ(g.problem, phugoid::GridProblem::step_above_horizon);
    g = phugoid::requested_time_grid(r, 1e6, 0.5);  // 2e6 + 1 samples
    EXPECT_EQ(g.problem, phugoid::GridProblem::too_many_points);
    EXPECT_EQ(g.points, 2e6 + 1.0);
    g = phugoid::requested_time_grid(r, 1e6, std::nullopt);  // 2.5 s: 400001 samples
    EXPECT_EQ(g.problem, phugoid::GridProblem::none);
    EXPECT_EQ(g.points, 400001.0);
}

}  // namespace
