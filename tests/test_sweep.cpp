// The sweep's ranges and grids (core/sweep.hpp): a range's points computed from their index,
// decimal ranges whose points are the doubles of the decimal literals, and the grid's order.
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/sweep.hpp"

namespace {

using namespace phugoid;

TEST(SweepRange, FloatingStepGivesExactlyTheIssuesThousandPoints) {
    const double n = range_count(150.0, 299.85, 0.15);
    ASSERT_EQ(n, 1000.0);  // 149.85/0.15 is 998.99999999999989 in binary
    const Range r{150.0, 0.15, 1000};
    EXPECT_EQ(r.at(0), 150.0);
    EXPECT_NEAR(r.at(999), 299.85, 1e-12);
    EXPECT_EQ(r.at(999), 150.0 + 999 * 0.15);  // computed from i, not accumulated
    EXPECT_EQ(range_count(0.0, 14985.0, 15.0), 1000.0);
}

TEST(SweepRange, StopIncludedOnlyWhenOnTheGrid) {
    EXPECT_EQ(range_count(0.0, 12000.0, 3000.0), 5.0);
    EXPECT_EQ(range_count(0.0, 11999.0, 3000.0), 4.0);
    EXPECT_EQ(range_count(0.0, 0.3, 0.1), 4.0);  // 0.3/0.1 = 2.9999999999999996
    EXPECT_EQ(range_count(0.0, 1.0, 0.1), 11.0);
    EXPECT_EQ(range_count(5.0, 5.0, 1.0), 1.0);
    EXPECT_EQ(range_count(5.0, 4.0, 1.0), 0.0);
    EXPECT_EQ(range_count(0.0, 0.99999, 0.1), 10.0);  // 9.9999 steps: the stop is not a grid point
}

// The issue's grids: each point of a decimal range is the double of the decimal literal, not a
// sum of doubles (0 + 3 x 0.1 is 0.30000000000000004).
TEST(SweepRange, DecimalRangeGivesTheDoublesOfTheDecimalLiterals) {
    const std::optional<Range> r = decimal_range({0, 0}, {1, 0}, {1, -1});  // 0:1:0.1
    ASSERT_TRUE(r);
    ASSERT_EQ(r->count, 11u);
    const double expected[] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
    for (std::size_t i = 0; i < 11; ++i) EXPECT_EQ(r->at(i), expected[i]) << i;
    const std::optional<Range> cm = decimal_range({-4, -1}, {4, -1}, {1, -1});  // -0.4:0.4:0.1
    ASSERT_TRUE(cm);
    ASSERT_EQ(cm->count, 9u);
    const double cm_expected[] = {-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4};
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(cm->at(i), cm_expected[i]) << i;
    EXPECT_FALSE(std::signbit(cm->at(4)));  // 0, not -0
    const std::optional<Range> km = decimal_range({17, -1}, {122, -1}, {3, -1});  // 1.7:12.2:0.3
    ASSERT_TRUE(km);
    ASSERT_EQ(km->count, 36u);
    EXPECT_EQ(km->at(31), 11.0);
    EXPECT_EQ(km->at(31) * 1000.0, 11000.0);
    // Exponent forms: -6e-6:-5e-6:5e-7, and 1.5e2:1.6e2:2.5.
    const std::optional<Range> e = decimal_range({-6, -6}, {-5, -6}, {5, -7});
    ASSERT_TRUE(e);
    ASSERT_EQ(e->count, 3u);
    EXPECT_EQ(e->at(0), -6e-6);
    EXPECT_EQ(e->at(1), -5.5e-6);
    EXPECT_EQ(e->at(2), -5e-6);
    const std::optional<Range> hundreds = decimal_range({15, 1}, {16, 1}, {25, -1});
    ASSERT_TRUE(hundreds);
    ASSERT_EQ(hundreds->count, 5u);
    EXPECT_EQ(hundreds->at(1), 152.5);
    EXPECT_EQ(hundreds->at(4), 160.0);
}

TEST(SweepRange, DecimalCountIncludesTheStopOnlyWhenExactlyOnTheGrid) {
    auto count = [](Decimal start, Decimal stop, Decimal step) { return decimal_range(start, stop, step)->count; };
    EXPECT_EQ(count({0, 0}, {3, -1}, {1, -1}), 4u);          // 0:0.3:0.1
    EXPECT_EQ(count({0, 0}, {29999, -5}, {1, -1}), 3u);      // 0:0.29999:0.1
    EXPECT_EQ(count({0, 0}, {99999, -5}, {1, -1}), 10u);     // 0:0.99999:0.1
    EXPECT_EQ(count({15, 1}, {29985, -2}, {15, -2}), 1000u);  // 150:299.85:0.15
    EXPECT_EQ(decimal_range({15, 1}, {29985, -2}, {15, -2})->at(999), 299.85);
    EXPECT_EQ(count({0, 0}, {12, 3}, {3, 3}), 5u);        // 0:12000:3000
    EXPECT_EQ(count({0, 0}, {11999, 0}, {3, 3}), 4u);     // 0:11999:3000
    EXPECT_EQ(count({-1, 0}, {-25, -2}, {1, -1}), 8u);    // -1:-0.25:0.1: -1 .. -0.3, the stop rounded down
    EXPECT_EQ(count({5, 0}, {5, 0}, {1, 0}), 1u);
    EXPECT_EQ(count({5, 0}, {4, 0}, {1, 0}), 0u);
}

TEST(SweepRange, DecimalRangeRoundsOnceBeyondTheExactDoubles) {
    // Past 2^53 units: 9007199254740993 is halfway, and rounds to even as the literal does.
    const std::optional<Range> big = decimal_range({9007199254740993, 0}, {9007199254740999, 0}, {1, 0});
    ASSERT_TRUE(big);
    ASSERT_EQ(big->count, 7u);
    const double big_expected[] = {9007199254740993.0, 9007199254740994.0, 9007199254740995.0, 9007199254740996.0,
                                   9007199254740997.0, 9007199254740998.0, 9007199254740999.0};
    for (std::size_t i = 0; i < 7; ++i) EXPECT_EQ(big->at(i), big_expected[i]) << i;
    // Past 10^22: 1e-30:5e-30:1e-30.
    const std::optional<Range> tiny = decimal_range({1, -30}, {5, -30}, {1, -30});
    ASSERT_TRUE(tiny);
    ASSERT_EQ(tiny->count, 5u);
    const double tiny_expected[] = {1e-30, 2e-30, 3e-30, 4e-30, 5e-30};
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(tiny->at(i), tiny_expected[i]) << i;
    EXPECT_EQ(Range::decimal_to_double(-123456789012345678, 25), -1.23456789012345678e-8);
}

TEST(SweepRange, DecimalRangeIsEmptyWhereItsWholeNumbersWouldNotBeExact) {
    EXPECT_FALSE(decimal_range({1, 19}, {2, 19}, {1, 0}));                 // 10^19 units
    EXPECT_FALSE(decimal_range({1, -19}, {1, -1}, {5, -1}));               // a step of 5e18 units of 1e-19
    EXPECT_FALSE(decimal_range({0, 0}, {1, 300}, {1, 0}));                 // the stop
    EXPECT_TRUE(decimal_range({0, 0}, {4, 18}, {1, 0}));                   // 4e18 < 2^62
    EXPECT_TRUE(decimal_range({0, 0}, {123456789, -300}, {1, -1}));        // a stop finer than the step
}

TEST(SweepGrid, FirstAxisIsOutermost) {
    const Grid grid({2, 3});
    ASSERT_EQ(grid.size(), 6u);
    std::vector<std::size_t> walked, direct;
    std::vector<std::size_t> i;
    grid.indices(0, i);
    std::size_t count = 0;
    do {
        grid.indices(count, direct);
        EXPECT_EQ(i, direct) << "point " << count;
        walked.push_back(i[0] * 10 + i[1]);
        ++count;
    } while (grid.next(i));
    EXPECT_EQ(walked, (std::vector<std::size_t>{0, 1, 2, 10, 11, 12}));
}

}  // namespace
