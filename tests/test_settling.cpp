// The step metrics (core/settling): the settling time, peak and overshoot against a brute-force
// scan of the step history.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/settling.hpp"
#include "core/step.hpp"
#include "step_support.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

class SettlingOf : public testing::TestWithParam<StepCase> {};

TEST_P(SettlingOf, MetricsAgreeWithABruteForceScan) {
    const Prepared p = prepare(GetParam());
    const std::array<phugoid::StepMetrics, 3> m = phugoid::step_metrics(p.step);
    for (std::size_t i = 0; i < 3; ++i) {
        SCOPED_TRACE(testing::Message() << "variable " << i);
        const auto k = static_cast<Eigen::Index>(i);
        if (!p.step.settles[i]) {
            EXPECT_FALSE(m[i].settling_time_s || m[i].overshoot || m[i].peak_value);
            continue;
        }
        // Brute force on a 0.05 s grid over 4 h.
        const double xss = p.step.steady_state(k);
        const double change = xss - GetParam().x0(k);
        double best = -1e300, last_outside = 0.0, largest = 0.0;
        std::vector<double> e;
        for (double t = 0.0; t <= 14400.0; t += 0.05) {
            const double d = phugoid::evaluate(p.step, t)(k) - xss;
            e.push_back(d);
            largest = std::max(largest, std::abs(d));
            best = std::max(best, change > 0.0 ? d : change < 0.0 ? -d : std::abs(d));
        }
        const double reference = change != 0.0 ? std::abs(change) : largest;
        EXPECT_REL(m[i].reference, reference, 1e-5);  // the scan misses a peak by (b 0.025 s)^2/2
        for (std::size_t n = 0; n < e.size(); ++n)
            if (std::abs(e[n]) > 0.05 * reference) last_outside = 0.05 * static_cast<double>(n);
        if (change != 0.0) {
            ASSERT_TRUE(m[i].overshoot.has_value());
            EXPECT_NEAR(*m[i].overshoot, std::max(0.0, best) / reference, 1e-5 * (1.0 + *m[i].overshoot));
        } else {
            EXPECT_FALSE(m[i].overshoot.has_value());
        }
        if (p.analysis.roots.a == 0.0) {  // undamped phugoid: never within 5 %
            EXPECT_FALSE(m[i].settling_time_s.has_value());
            continue;
        }
        ASSERT_TRUE(m[i].settling_time_s.has_value());
        EXPECT_NEAR(*m[i].settling_time_s, last_outside, 0.06);
        EXPECT_TRUE(std::isfinite(*m[i].settling_time_s));
    }
}

TEST(Settling, TimeIsTheLatestOfTheVariablesThatSettle) {
    // Constant density: dH ramps and is left out; the undamped ramjet (a = 0) never settles.
    const Prepared p = prepare({"Constant", mirage(), constant_density(), {0.0, 0.1}, Eigen::Vector3d::Zero()});
    const std::array<phugoid::StepMetrics, 3> m = phugoid::step_metrics(p.step);
    ASSERT_TRUE(m[0].settling_time_s && m[2].settling_time_s);
    EXPECT_FALSE(m[1].settling_time_s.has_value());
    EXPECT_EQ(phugoid::settling_time(p.step.transient, m, p.step.settles),
              std::max(*m[0].settling_time_s, *m[2].settling_time_s));
    const Prepared ramjet = prepare({"Ramjet", with_engine(2.0, 1.0), level_flight(9000.0, 200.0), {0.3 * deg, 0.0},
                                     Eigen::Vector3d::Zero()});
    ASSERT_EQ(ramjet.analysis.roots.a, 0.0);
    EXPECT_FALSE(phugoid::settling_time(ramjet.step.transient, phugoid::step_metrics(ramjet.step), ramjet.step.settles));
}

INSTANTIATE_TEST_SUITE_P(Cases, SettlingOf, testing::ValuesIn(step_cases()), step_case_name);

}  // namespace
