// The exact number formatter of phugoid sweep (src/io/fast_number/): write_significant and
// SignificantBatch write what std::to_chars(general, P) writes, on millions of doubles and on
// every edge of the algorithm (its README.md says why).
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/fast_number/fast_number.hpp"
#include "io/number_format.hpp"

namespace {

using namespace phugoid;

// ---- Number formatting: write_significant must equal std::to_chars(general, P) ----

std::string to_chars_text(double x, int digits) {
    if (x == 0.0) x = 0.0;
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, digits);
    return std::string(buffer, r.ptr);
}

std::string fast_text(double x, int digits, char mark = '.') {
    char buffer[io::max_number_chars];
    return std::string(buffer, io::write_significant(buffer, x, digits, mark));
}

// Compares the two on `count` doubles from `next`, digits 1..17 in turn; reports the first misses.
template <class Next>
void expect_same_as_to_chars(std::size_t count, Next next) {
    std::size_t misses = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const double x = next();
        const int digits = 1 + static_cast<int>(i % 17);
        const std::string expected = to_chars_text(x, digits), actual = fast_text(x, digits);
        if (actual == expected) continue;
        if (++misses <= 10) {
            ADD_FAILURE() << "x = " << to_chars_text(x, 17) << " (bits " << std::bit_cast<std::uint64_t>(x)
                          << "), " << digits << " digits: " << actual << ", std::to_chars " << expected;
        }
    }
    EXPECT_EQ(misses, 0u) << "of " << count;
}

// SignificantBatch (1..9 digits) must write what std::to_chars does too: the same numbers, 19 at a
// time (a row of the sweep: four blocks of four and a tail of three), the digit count
// turning with each batch, on the vectorized path (where the processor has AVX2) and on
// the scalar one.
template <class Next>
void expect_batches_same_as_to_chars(std::size_t count, Next next) {
    std::size_t misses = 0, batches = 0;
    std::vector<double> xs(19);
    char buffer[io::max_number_chars];
    for (; batches * xs.size() < count; ++batches) {
        for (double& x : xs) x = next();
        const int digits = 1 + static_cast<int>(batches % 9);
        for (const bool vectorize : {true, false}) {
            io::SignificantBatch batch(digits, vectorize);
            batch.prepare(xs);
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const std::string actual(buffer, batch.write(buffer, i, '.')), expected = to_chars_text(xs[i], digits);
                if (actual == expected) continue;
                if (++misses <= 10) {
                    ADD_FAILURE() << "x = " << to_chars_text(xs[i], 17) << " (bits " << std::bit_cast<std::uint64_t>(xs[i])
                                  << "), " << digits << " digits, " << (batch.vectorized() ? "vectorized" : "scalar")
                                  << ": " << actual << ", std::to_chars " << expected;
                }
            }
        }
    }
    EXPECT_EQ(misses, 0u) << "of " << batches * xs.size() << " numbers";
    if (!io::SignificantBatch::vectorizes()) std::cout << "(no AVX2 here: the scalar path only)\n";
}

#ifdef NDEBUG
constexpr std::size_t random_doubles = 4'000'000;  // per distribution: 12 million in all
#else
constexpr std::size_t random_doubles = 300'000;  // debug and sanitizer builds are ~20x slower
#endif

// The distributions, each a fresh generator of doubles.
auto random_bit_patterns() {
    return [rng = std::mt19937_64(20240601)]() mutable {
        for (;;) {
            const double x = std::bit_cast<double>(rng());
            if (std::isfinite(x)) return x;
        }
    };
}

// 1e-25..1e12 covers the integer path (about 1e-19..1e9 for 9 digits) and its edges.
auto log_uniform_values() {
    return [rng = std::mt19937_64(7), exponent = std::uniform_real_distribution<double>(-25.0, 12.0)]() mutable {
        const double x = std::pow(10.0, exponent(rng));
        return (rng() & 1U) != 0 ? -x : x;
    };
}

// Decimals of few digits (the grid values: 150.45, 3000, 0.15) and dyadic rationals, many of
// them exactly halfway between two roundings (0.125 to 2 digits: ties to even, 0.12).
auto short_decimals_and_ties() {
    return [rng = std::mt19937_64(11)]() mutable {
        const auto mantissa = static_cast<double>(rng() % 100'000'000);
        if ((rng() & 1U) != 0) return mantissa / static_cast<double>(std::uint64_t{1} << (rng() % 48));
        return mantissa * std::pow(10.0, static_cast<double>(static_cast<int>(rng() % 30) - 20));
    };
}

// The values of a list, in turn.
auto in_turn(std::vector<double> xs) {
    return [xs = std::move(xs), i = std::size_t{0}]() mutable { return xs[(i++) % xs.size()]; };
}

std::vector<double> next_to_powers_of_ten_and_rounding_edges() {
    std::vector<double> xs;
    for (int e = -30; e <= 25; ++e) {
        double x = std::pow(10.0, e);
        for (int k = 0; k < 4; ++k) x = std::nextafter(x, 0.0);
        for (int k = 0; k < 9; ++k, x = std::nextafter(x, 1e300)) xs.push_back(x);
        for (double m : {9.5, 9.95, 9.995, 9.9995, 0.95, 5.0, 2.5, 1.5, 0.5})
            xs.push_back(m * std::pow(10.0, e));
    }
    for (double x : {std::numeric_limits<double>::min(), std::numeric_limits<double>::denorm_min(),
                     std::numeric_limits<double>::max(), 1e-320, 4.9406564584124654e-324, 0.1, 0.2, 0.3,
                     1.0 / 3.0, 2.0 / 3.0, 123456789.0, 999999999.5, 99999999.95})
        xs.push_back(x);
    return xs;
}

// The decimal exponent comes from a table indexed by the binary exponent (one threshold per
// binade): the first and last doubles of each binade, and their neighbours.
std::vector<double> edges_of_every_binade() {
    std::vector<double> xs;
    for (int e2 = -110; e2 <= 70; ++e2) {
        const double first = std::ldexp(1.0, e2), last = std::nextafter(std::ldexp(1.0, e2 + 1), 0.0);
        for (double x : {first, std::nextafter(first, 1e300), std::nextafter(first, 0.0), last,
                         std::nextafter(last, 0.0), std::ldexp(1.5, e2)})
            xs.push_back(x);
    }
    return xs;
}

TEST(FastNumber, EqualsToCharsOnRandomBitPatterns) { expect_same_as_to_chars(random_doubles, random_bit_patterns()); }

TEST(FastNumber, EqualsToCharsOnLogUniformValuesInTheExactRange) {
    expect_same_as_to_chars(random_doubles, log_uniform_values());
}

TEST(FastNumber, EqualsToCharsOnShortDecimalsAndTies) {
    expect_same_as_to_chars(random_doubles, short_decimals_and_ties());
}

TEST(FastNumber, EqualsToCharsNextToPowersOfTenAndRoundingEdges) {
    const std::vector<double> xs = next_to_powers_of_ten_and_rounding_edges();
    std::size_t i = 0;
    expect_same_as_to_chars(xs.size() * 17, [&] { return xs[(i++) / 17]; });
}

TEST(FastNumber, EqualsToCharsAtTheEdgesOfEveryBinade) {
    const std::vector<double> xs = edges_of_every_binade();
    std::size_t i = 0;
    expect_same_as_to_chars(xs.size() * 17, [&] { return xs[(i++) / 17]; });
}

TEST(SignificantBatch, EqualsToCharsOnRandomBitPatterns) {
    expect_batches_same_as_to_chars(random_doubles / 4, random_bit_patterns());
}

TEST(SignificantBatch, EqualsToCharsOnLogUniformValuesInTheExactRange) {
    expect_batches_same_as_to_chars(random_doubles, log_uniform_values());
}

TEST(SignificantBatch, EqualsToCharsOnShortDecimalsAndTies) {
    expect_batches_same_as_to_chars(random_doubles, short_decimals_and_ties());
}

// A column of a sweep: 19 numbers of one decade (or just across one), their mantissas uniform, so
// that the four of a block mostly share their scale (broadcast rather than gathered).
TEST(SignificantBatch, EqualsToCharsOnColumnsOfOneDecade) {
    std::mt19937_64 rng(19);
    std::uniform_real_distribution<double> mantissa(1.0, 10.0);
    double scale = 1.0;
    std::size_t i = 0;
    expect_batches_same_as_to_chars(random_doubles, [&] {
        if (i++ % 19 == 0) scale = std::pow(10.0, static_cast<double>(static_cast<int>(rng() % 40) - 25));
        return ((rng() & 7U) == 0 ? -1.0 : 1.0) * mantissa(rng) * scale;
    });
}

TEST(SignificantBatch, EqualsToCharsNextToPowersOfTenAndRoundingEdges) {
    const std::vector<double> xs = next_to_powers_of_ten_and_rounding_edges();
    // Every edge in each of the 19 places of a batch, and so with each digit count.
    expect_batches_same_as_to_chars(xs.size() * 19 * 9, in_turn(xs));
}

TEST(SignificantBatch, EqualsToCharsAtTheEdgesOfEveryBinade) {
    const std::vector<double> xs = edges_of_every_binade();
    expect_batches_same_as_to_chars(xs.size() * 19 * 9, in_turn(xs));
}

TEST(SignificantBatch, ZeroNonFiniteTheDecimalMarkAndShortBatches) {
    const std::vector<double> xs = {0.0, -0.0, std::numeric_limits<double>::infinity(),
                                    -std::numeric_limits<double>::quiet_NaN(), -9.600284151538574e-05, 299.85,
                                    1e21, 15591.18, 9.9999999996};
    char buffer[io::max_number_chars];
    for (const bool vectorize : {true, false}) {
        io::SignificantBatch batch(9, vectorize);
        batch.prepare(xs);
        std::vector<std::string> texts;
        for (std::size_t i = 0; i < xs.size(); ++i) texts.emplace_back(buffer, batch.write(buffer, i, ','));
        EXPECT_EQ(texts, (std::vector<std::string>{"0", "0", "inf", "-nan", "-9,60028415e-05", "299,85", "1e+21",
                                                   "15591,18", "10"}));
        for (std::size_t n = 1; n <= 3; ++n) {  // a tail alone
            batch.prepare(std::span<const double>(xs).subspan(4, n));
            EXPECT_EQ(std::string(buffer, batch.write(buffer, n - 1, '.')), fast_text(xs[4 + n - 1], 9));
        }
    }
}

TEST(FastNumber, ZeroNonFiniteAndDecimalMark) {
    EXPECT_EQ(fast_text(0.0, 9), "0");
    EXPECT_EQ(fast_text(-0.0, 9), "0");  // as format_significant: -0 reads as a sign error
    EXPECT_EQ(fast_text(std::numeric_limits<double>::infinity(), 9), "inf");
    EXPECT_EQ(fast_text(-std::numeric_limits<double>::infinity(), 9), "-inf");
    EXPECT_EQ(fast_text(-9.600284151538574e-05, 9, ','), "-9,60028415e-05");
    EXPECT_EQ(fast_text(299.85, 9, ','), "299,85");
    EXPECT_EQ(fast_text(1e21, 9, ','), "1e+21");
    char buffer[io::max_number_chars];
    EXPECT_EQ(std::string(buffer, io::write_shortest(buffer, -0.0)), "0");
    EXPECT_EQ(std::string(buffer, io::write_shortest(buffer, 0.1 + 0.2, ',')), "0,30000000000000004");
    EXPECT_EQ(std::string(buffer, io::write_shortest(buffer, 2.5e-7)), io::format_roundtrip(2.5e-7));
}

}  // namespace
