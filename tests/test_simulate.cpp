// The nonlinear integration (core/simulate): a trimmed start stays at trim, the result converges
// as the tolerance is tightened (the accuracy claimed in simulate.hpp), and the nonlinear history
// tends to the linear one like the square of the perturbation.
#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/history.hpp"
#include "core/simulate.hpp"
#include "core/time_grid.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

struct FlightCase {
    std::string name;
    phugoid::Aircraft aircraft;
    phugoid::Condition condition;
    Eigen::Vector3d x0;  // a perturbation of the usual size
};
void PrintTo(const FlightCase& c, std::ostream* os) { *os << c.name; }

phugoid::Condition hot(double altitude_m, double speed_mps) {
    phugoid::Condition c = level_flight(altitude_m, speed_mps);
    c.isa_offset_K = 15.0;
    return c;
}

std::vector<FlightCase> flight_cases() {
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    phugoid::Aircraft tilted = with_engine(-1.0, 1.0);
    tilted.thrust_angle_rad = 4.0 * deg;
    return {
        {"MirageSeaLevel", mirage(), level_flight(0.0, 200.0), {0.01, 0.0, 0.0}},
        {"Mirage12km", mirage(), level_flight(12000.0, 200.0), {0.05, 30.0, 0.0}},
        {"MirageIsaPlus15At9km", mirage(), hot(9000.0, 220.0), {0.0, 40.0, 0.004}},
        {"ConstantDensity", mirage(), constant, {0.01, 0.0, 0.002}},
        {"TurbopropThrustAngle", tilted, level_flight(3000.0, 120.0), {-0.01, 20.0, 0.003}},
    };
}

struct Prepared {
    phugoid::Case c;
    phugoid::Analysis analysis;
};

Prepared prepare(const FlightCase& fc, const Eigen::Vector3d& x0) {
    Prepared p{aircraft_case(fc.aircraft, fc.condition, {perturbation(x0(0), x0(1), x0(2))}), {}};
    p.analysis = phugoid::analyze(p.c);
    return p;
}

// max over the samples of the scaled size of (a - b), over the scaled size of the motion `ref`.
double relative_difference(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b,
                           const std::vector<Eigen::Vector3d>& ref, double V) {
    double d = 0.0, size = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        d = std::max(d, phugoid::scaled_size(a[k] - b[k], V, g0));
        size = std::max(size, phugoid::scaled_size(ref[k], V, g0));
    }
    return d / size;
}

class NonlinearAt : public testing::TestWithParam<FlightCase> {};

TEST_P(NonlinearAt, TrimIsFeasible) {
    const Prepared p = prepare(GetParam(), GetParam().x0);
    ASSERT_TRUE(p.analysis.ok());
    EXPECT_EQ(p.analysis.roots.kind, phugoid::RootsKind::oscillatory);
}

TEST_P(NonlinearAt, TrimmedStartStaysAtTrim) {
    const Prepared p = prepare(GetParam(), Eigen::Vector3d::Zero());
    ASSERT_TRUE(p.analysis.ok());
    const std::vector<double> times = phugoid::grid_times({1200.0, 0.5});
    const phugoid::Simulation sim = phugoid::simulate(*p.c.aircraft, *p.c.condition, *p.analysis.trim,
                                                      Eigen::Vector3d::Zero(), Eigen::Vector2d::Zero(), times);
    ASSERT_EQ(sim.status, phugoid::SimulationStatus::ok) << sim.stopped_at_s;
    ASSERT_EQ(sim.states.size(), times.size());
    for (std::size_t k = 0; k < times.size(); ++k) {
        EXPECT_LT(std::abs(sim.states[k](0)), 1e-9) << "dV/V_e at t = " << times[k];
        EXPECT_LT(std::abs(sim.states[k](1)), 1e-9) << "dH [m] at t = " << times[k];
        EXPECT_LT(std::abs(sim.states[k](2)), 1e-9) << "gamma at t = " << times[k];
        if (HasFailure()) break;
    }
}

TEST_P(NonlinearAt, TighterToleranceChangesLessThanTheClaimedAccuracy) {
    const Prepared p = prepare(GetParam(), GetParam().x0);
    ASSERT_TRUE(p.analysis.ok());
    const double V = p.analysis.model->speed_mps;
    auto run = [&](double tolerance) {
        phugoid::ResponseRequest rq;
        rq.grid = phugoid::TimeGrid{1200.0, 0.5};
        rq.nonlinear = true;
        rq.integrator.tolerance = tolerance;
        return phugoid::response_run(p.c, p.analysis.cg(), rq);
    };
    const phugoid::ResponseRun standard = run(1e-10), halved = run(5e-11), reference = run(1e-13), loose = run(1e-6);
    for (const auto* r : {&standard, &halved, &reference, &loose})
        ASSERT_EQ(r->nonlinear->states.size(), r->times.size()) << r->nonlinear->stopped_at_s;
    const auto& lin = standard.linear.total;
    const double halving = relative_difference(standard.nonlinear->states, halved.nonlinear->states, lin, V);
    const double error = relative_difference(standard.nonlinear->states, reference.nonlinear->states, lin, V);
    EXPECT_LT(halving, phugoid::integrator_accuracy);
    EXPECT_LT(error, phugoid::integrator_accuracy);
    // The comparison has teeth: a loose tolerance is visibly worse than the claim.
    EXPECT_GT(relative_difference(loose.nonlinear->states, reference.nonlinear->states, lin, V), phugoid::integrator_accuracy);
    RecordProperty("error_at_default_tolerance", std::to_string(error));
}

TEST_P(NonlinearAt, DifferenceFromLinearShrinksLikeEpsilonSquared) {
    // x_nonlinear - x_linear = O(eps^2) when the perturbation is eps x0: the ratio of the differences
    // over a decade of eps is 100, over two decades checked here.
    const double V = prepare(GetParam(), GetParam().x0).analysis.model->speed_mps;
    std::vector<double> difference;
    for (double eps : {1.0, 0.1, 0.01}) {
        const Prepared p = prepare(GetParam(), eps * GetParam().x0);
        phugoid::ResponseRequest rq;
        rq.grid = phugoid::TimeGrid{1200.0, 1.0};
        rq.nonlinear = true;
        const phugoid::ResponseRun r = phugoid::response_run(p.c, p.analysis.cg(), rq);
        ASSERT_EQ(r.nonlinear->states.size(), r.times.size());
        double d = 0.0;
        for (std::size_t k = 0; k < r.times.size(); ++k)
            d = std::max(d, phugoid::scaled_size(r.nonlinear->states[k] - r.linear.total[k], V, g0));
        difference.push_back(d);
    }
    EXPECT_NEAR(difference[1] / difference[0], 0.01, 0.002) << show(difference[0]) << " " << show(difference[1]);
    EXPECT_NEAR(difference[2] / difference[1], 0.01, 0.001) << show(difference[1]) << " " << show(difference[2]);
}

TEST_P(NonlinearAt, VanishingPerturbationMatchesLinear) {
    // The relative difference falls like eps (it is O(eps^2) over a motion O(eps)): below 1e-5 at
    // eps = 1e-4 for perturbations whose nonlinear effect at eps = 1 is below 10 %. (Much smaller
    // eps meets the rounding floor of the nonlinear equations at trim, ~1e-15 absolute.)
    const Prepared p = prepare(GetParam(), 1e-4 * GetParam().x0);
    phugoid::ResponseRequest rq;
    rq.nonlinear = true;
    const phugoid::ResponseRun r = phugoid::response_run(p.c, p.analysis.cg(), rq);
    ASSERT_EQ(r.nonlinear->states.size(), r.times.size());
    EXPECT_LT(relative_difference(r.nonlinear->states, r.linear.total, r.linear.total, p.analysis.model->speed_mps), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Conditions, NonlinearAt, testing::ValuesIn(flight_cases()),
                         [](const testing::TestParamInfo<FlightCase>& param_info) { return param_info.param.name; });

TEST(Simulate, LeavingTheAtmosphereStopsWithAStatus) {
    // Guards against integrating past the ISA's top (84 852 m), where the model has no density.
    const Prepared p = prepare({"High", mirage(), level_flight(12000.0, 200.0), {}}, {0.0, 72500.0, 1.2});
    ASSERT_TRUE(p.analysis.ok());
    const std::vector<double> times = phugoid::grid_times({600.0, 1.0});
    const phugoid::Simulation sim = phugoid::simulate(*p.c.aircraft, *p.c.condition, *p.analysis.trim,
                                                      {0.0, 72500.0, 1.2}, Eigen::Vector2d::Zero(), times);
    EXPECT_EQ(sim.status, phugoid::SimulationStatus::left_atmosphere);
    EXPECT_GT(sim.stopped_at_s, 1.0);  // between the samples at 1 s and 2 s: 352 m at 186 m/s
    EXPECT_LT(sim.stopped_at_s, 3.0);  // the end of the step that left the range
    EXPECT_EQ(sim.states.size(), 2u);  // 352 m at 186 m/s climb: about 1.9 s, so t = 0 and 1 s only
    for (const Eigen::Vector3d& x : sim.states) EXPECT_TRUE(x.allFinite());
}

TEST(Simulate, SpeedCollapseStopsWithAStatus) {
    // A near-vertical climb at a fifth of the trim speed: the speed falls towards zero.
    const Prepared p = prepare({"Slow", mirage(), level_flight(0.0, 200.0), {}}, Eigen::Vector3d::Zero());
    const std::vector<double> times = phugoid::grid_times({120.0, 0.5});
    const phugoid::Simulation sim = phugoid::simulate(*p.c.aircraft, *p.c.condition, *p.analysis.trim,
                                                      {-0.8, 0.0, 1.5}, Eigen::Vector2d::Zero(), times);
    EXPECT_EQ(sim.status, phugoid::SimulationStatus::speed_collapsed) << sim.stopped_at_s;
    EXPECT_LT(sim.states.size(), times.size());
    for (const Eigen::Vector3d& x : sim.states) EXPECT_TRUE(x.allFinite());
}

TEST(Simulate, ControlsChangeTheRatesAsB) {
    // A thrust step from trim: the initial rates of the nonlinear run are B U (first sample after
    // 0.01 s, by the difference quotient) - an independent check that control reaches the equations.
    const Prepared p = prepare({"Sea", mirage(), level_flight(0.0, 200.0), {}}, Eigen::Vector3d::Zero());
    const Eigen::Vector2d u(0.0, 1e-3);
    const phugoid::Simulation sim = phugoid::simulate(*p.c.aircraft, *p.c.condition, *p.analysis.trim,
                                                      Eigen::Vector3d::Zero(), u, {0.0, 0.01});
    ASSERT_EQ(sim.states.size(), 2u);
    // U_F = g/(V E') = 0.01052736 (docs/model.md §3.1).
    EXPECT_REL(sim.states[1](0) / 0.01, 0.01052736e-3, 1e-3);
}

}  // namespace
