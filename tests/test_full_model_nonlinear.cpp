// The nonlinear full model against its linearization: integrated from eps x0, the difference
// shrinks like eps^2 (a ratio of 0.01 per decade of eps), and a trimmed start stays at trim.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/full_analysis.hpp"
#include "core/full_simulate.hpp"
#include "test_full_model_cases.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;
using namespace phugoid::test::full;

// x_nonlinear - x_linear = O(eps^2) for a perturbation eps x0: a ratio of 0.01 per decade of eps.
class FullNonlinearAt : public testing::TestWithParam<Named> {};

TEST_P(FullNonlinearAt, DifferenceFromLinearShrinksLikeEpsilonSquared) {
    const FullCase& c = GetParam().c;
    const Solved s = solve(c);
    const FullModel& f = *s.analysis.linearization.model;
    Vector5d x0;
    x0 << 0.02, 20.0, 0.01, 0.02, 0.01;
    std::vector<double> times;
    for (int k = 0; k <= 150; ++k) times.push_back(0.5 * k);
    const Eigen::Matrix<double, 7, 1> x = scales(f);
    std::vector<double> difference;
    for (double eps : {1.0, 0.1, 0.01}) {
        const Vector5d start = eps * x0;
        const FullSimulation nl = full_simulate(c.aircraft, c.pitch, c.condition, s.trim, start, Eigen::Vector2d::Zero(),
                                                times, 1e-12);
        const FullSimulation lin = full_simulate_linear(f, start, Eigen::Vector2d::Zero(), times, 1e-12);
        ASSERT_TRUE(nl.ok() && lin.ok());
        ASSERT_EQ(nl.states.size(), times.size());
        double d = 0.0;
        for (std::size_t k = 0; k < times.size(); ++k)
            d = std::max(d, (nl.states[k] - lin.states[k]).cwiseQuotient(x.head<5>()).cwiseAbs().maxCoeff());
        difference.push_back(d);
    }
    RecordProperty("ratio_1", std::to_string(difference[1] / difference[0]));
    RecordProperty("ratio_2", std::to_string(difference[2] / difference[1]));
    EXPECT_NEAR(difference[1] / difference[0], 0.01, 0.002) << show(difference[0]) << " " << show(difference[1]);
    EXPECT_NEAR(difference[2] / difference[1], 0.01, 0.001) << show(difference[1]) << " " << show(difference[2]);
}

TEST_P(FullNonlinearAt, TrimmedStartStaysAtTrim) {
    const FullCase& c = GetParam().c;
    const Solved s = solve(c);
    const FullSimulation nl = full_simulate(c.aircraft, c.pitch, c.condition, s.trim, Vector5d::Zero(),
                                            Eigen::Vector2d::Zero(), {0.0, 30.0, 60.0});
    ASSERT_EQ(nl.states.size(), 3u);
    EXPECT_LE(nl.states[2].cwiseAbs().maxCoeff(), 1e-9);
}

std::vector<Named> nonlinear_cases() {
    const std::vector<Named> all = conditions();
    return {all[0], all[2], all[3], all[4], all[5]};
}
INSTANTIATE_TEST_SUITE_P(Conditions, FullNonlinearAt, testing::ValuesIn(nonlinear_cases()),
                         [](const testing::TestParamInfo<Named>& param) { return param.param.name; });
}  // namespace
