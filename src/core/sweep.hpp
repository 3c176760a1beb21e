// The grid of a parameter sweep (notes §10.4): ranges start:stop:step with the stop included, and
// the cartesian product of several varied keys, the first one outermost.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace phugoid {

// A sweep may have at most this many points (10^8): far more than a study needs, few enough that
// an index never overflows and a mistyped step fails at once instead of running for days.
inline constexpr double max_sweep_points = 1e8;

// start + i*step for i = 0..count-1: each point computed from i, so no rounding accumulates.
// A range made by decimal_range() computes it in decimal: start and step are whole numbers of
// units of 10^-places, so point i is the decimal start + i step rounded once to the nearest double
// (0:1:0.1 gives exactly the double of 0.3, not 0.30000000000000004). Otherwise (places < 0) it is
// the sum of doubles.
struct Range {
    double start = 0.0;
    double step = 1.0;
    std::size_t count = 0;
    std::int64_t start_units = 0;
    std::int64_t step_units = 0;
    int places = -1;

    double at(std::size_t i) const {
        if (places < 0) return start + static_cast<double>(i) * step;
        return decimal_to_double(start_units + static_cast<std::int64_t>(i) * step_units, places);
    }

    // units x 10^-places correctly rounded to a double (places >= 0).
    static double decimal_to_double(std::int64_t units, int places);
};

// A number as written in decimal: digits x 10^exponent ("0.15" is {15, -2}, "1.5e3" {15, 2}).
struct Decimal {
    std::int64_t digits = 0;
    int exponent = 0;
};

// The range start:stop:step in decimal, in units of 10^-places for the finest of start and step:
// the stop is included when it is start + n step exactly, the count floor((stop - start)/step) + 1
// in whole numbers (no tolerance needed: 0:0.3:0.1 has 4 points, 0:0.99999:0.1 has 10), 0 when
// stop < start. Empty when a number of units would pass 2^62 (about 4.6e18, so that differences
// stay exact in 64 bits): the caller then keeps range_count and the sum of doubles. Precondition:
// step > 0.
std::optional<Range> decimal_range(Decimal start, Decimal stop, Decimal step);

// How many points start:stop:step has in doubles (where decimal_range cannot count them, and for
// the time grid), the stop included: floor((stop - start)/step) + 1, where a quotient within 1e-9
// below an integer (plus a few units in its last place) counts as that integer (so 150:299.85:0.15
// has 1000 points although 149.85/0.15 is 998.99999999999989 in binary). 0 when stop < start. A
// double, so that an absurd range can be compared with max_sweep_points before it is used.
// Precondition: step > 0, all finite.
double range_count(double start, double stop, double step);

// The cartesian product of axes of the given sizes, the first axis outermost: point p has the
// indices of p written in the mixed radix of the sizes, the last axis varying fastest.
class Grid {
public:
    explicit Grid(std::vector<std::size_t> sizes);

    // Precondition: the product of the sizes is at most max_sweep_points (it is then exact).
    std::size_t size() const { return size_; }
    std::size_t axes() const { return sizes_.size(); }
    std::size_t axis_size(std::size_t axis) const { return sizes_[axis]; }

    // The axis indices of point `point` (< size()), into `indices` (resized to axes()).
    void indices(std::size_t point, std::vector<std::size_t>& indices) const;
    // Moves `indices` to the next point (the last axis fastest); false after the last point.
    bool next(std::vector<std::size_t>& indices) const;

private:
    std::vector<std::size_t> sizes_;
    std::size_t size_ = 1;
};

}  // namespace phugoid
