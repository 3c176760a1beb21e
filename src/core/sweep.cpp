#include "core/sweep.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <utility>

namespace phugoid {
namespace {

// The powers of ten that a double holds exactly.
constexpr double exact_powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                          1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr int max_exact_power = 22;
constexpr std::int64_t max_exact_integer = std::int64_t{1} << 53;  // every integer up to it is a double
// The bound on a range's units: the difference of two of them stays within 64 bits.
constexpr std::int64_t max_units = std::int64_t{1} << 62;

// x * 10^n (n >= 0) when it stays within max_units.
std::optional<std::int64_t> scaled_up(std::int64_t x, int n) {
    for (; n > 0; --n) {
        if (x > max_units / 10 || x < -max_units / 10) return std::nullopt;
        x *= 10;
    }
    if (x > max_units || x < -max_units) return std::nullopt;
    return x;
}

// floor(x / 10^n), n >= 0: floor(floor(x/10)/10) is floor(x/100), so one digit at a time (0 and
// -1 stay what they are).
std::int64_t floor_scaled_down(std::int64_t x, int n) {
    for (; n > 0 && x != 0 && x != -1; --n) x = x / 10 - (x % 10 < 0 ? 1 : 0);
    return x;
}

}  // namespace

double Range::decimal_to_double(std::int64_t units, int places) {
    // Both operands exact: IEEE division rounds the true quotient correctly (Clinger's fast path).
    if (places <= max_exact_power && units <= max_exact_integer && units >= -max_exact_integer)
        return static_cast<double>(units) / exact_powers_of_ten[places];
    // Otherwise through the text "<units>e-<places>", which from_chars rounds correctly too.
    char text[48];  // a sign and 19 digits in the first 24, "e-", and an int's 11 at most
    char* end = std::to_chars(text, text + 24, units).ptr;
    end[0] = 'e';
    end[1] = '-';
    end = std::to_chars(end + 2, text + sizeof text, places).ptr;
    double value = 0.0;
    std::from_chars(text, end, value);
    return value;
}

std::optional<Range> decimal_range(Decimal start, Decimal stop, Decimal step) {
    // Units of the finest of start and step: the stop does not refine the grid, it only ends it.
    const int places = std::max({0, -start.exponent, -step.exponent});
    const std::optional<std::int64_t> start_units = scaled_up(start.digits, start.exponent + places);
    const std::optional<std::int64_t> step_units = scaled_up(step.digits, step.exponent + places);
    if (!start_units || !step_units || *step_units <= 0) return std::nullopt;
    // The stop in those units, rounded down: the last point is the last start + i step <= stop.
    std::int64_t stop_units = 0;
    if (stop.exponent + places >= 0) {
        const std::optional<std::int64_t> s = scaled_up(stop.digits, stop.exponent + places);
        if (!s) return std::nullopt;
        stop_units = *s;
    } else {
        stop_units = floor_scaled_down(stop.digits, -(stop.exponent + places));
        if (stop_units > max_units || stop_units < -max_units) return std::nullopt;
    }
    Range r;
    r.start_units = *start_units;
    r.step_units = *step_units;
    r.places = places;
    r.start = Range::decimal_to_double(r.start_units, places);
    r.step = Range::decimal_to_double(r.step_units, places);
    r.count =
        stop_units < r.start_units ? 0 : static_cast<std::size_t>((stop_units - r.start_units) / r.step_units) + 1;
    return r;
}

double range_count(double start, double stop, double step) {
    if (stop < start) return 0.0;
    // The decimal inputs and the division are off by a few units in the last place of the quotient
    // (1e-13 for 1000 steps); the tolerance is far above that and far below a step, so a stop that
    // truly falls short of the grid point by more than a billionth of a step is not included.
    const double steps = (stop - start) / step;
    return std::floor(steps + 1e-9 + 1e-13 * steps) + 1.0;
}

Grid::Grid(std::vector<std::size_t> sizes) : sizes_(std::move(sizes)) {
    for (const std::size_t n : sizes_) size_ *= n;
}

void Grid::indices(std::size_t point, std::vector<std::size_t>& indices) const {
    indices.resize(sizes_.size());
    for (std::size_t k = sizes_.size(); k-- > 0;) {
        indices[k] = point % sizes_[k];
        point /= sizes_[k];
    }
}

bool Grid::next(std::vector<std::size_t>& indices) const {
    for (std::size_t k = sizes_.size(); k-- > 0;) {
        if (++indices[k] < sizes_[k]) return true;
        indices[k] = 0;
    }
    return false;
}

}  // namespace phugoid
