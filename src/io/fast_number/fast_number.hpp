// Number formatting for streaming output (phugoid sweep): the same text as number_format.hpp's
// format_roundtrip and format_significant (std::to_chars), written into a caller's buffer without
// allocating, with a choice of decimal mark, and a faster exact path for significant digits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace phugoid::io {

// The buffer the functions below need at `out`: the text (a sign, 17 digits, a point, "e-308") is
// shorter, but they copy digits in fixed-size blocks past its end, within this.
inline constexpr std::size_t max_number_chars = 48;

// Shortest text that reads back to x (std::to_chars(first, last, x)); -0 is written as 0.
// Writes at `out` (max_number_chars of room) and returns the end of the text.
char* write_shortest(char* out, double x, char decimal_mark = '.');

// x to `digits` significant digits (1..17), exactly as std::to_chars(..., chars_format::general,
// digits), i.e. printf's %.<digits>g: correctly rounded (ties to even), trailing zeros removed;
// -0 is written as 0. Where the decimal exponent puts x * 10^(digits-1-exponent) within reach of
// 64 x 64-bit integer arithmetic (about 1e-19 <= |x| < 1e9 for 9 digits), the digits are computed
// exactly with integers; elsewhere (and for subnormals, infinities and NaN) std::to_chars is used.
char* write_significant(char* out, double x, int digits, char decimal_mark = '.');

// write_significant for a fixed digit count (1..17; null otherwise), to pick once per column or
// sweep rather than once per number.
using SignificantWriter = char* (*)(char* out, double x, char decimal_mark);
SignificantWriter significant_writer(int digits);

// Numbers to a fixed count of significant digits (1..9), the same text as write_significant, made
// a batch at a time: prepare() works out every number's digits and decimal exponent, four at a
// time with AVX2 where the processor has it, and write() then lays one out. A sweep's CSV writes
// its numbers so, a batch of rows at a time.
// Batch and AVX2: 1.13x on bench-sweep's 10^6-point CG sweep, --threads 1 (tests/benchmarks/README.md).
class SignificantBatch {
public:
    // digits: 1..9 (clamped to it). `vectorize` false keeps to the scalar path (which tests compare
    // against).
    explicit SignificantBatch(int digits, bool vectorize = true);
    // Whether this processor runs the vectorized path.
    static bool vectorizes();
    bool vectorized() const { return vectorized_; }
    // Prepares the numbers xs, which must stay in place for the write() calls that follow.
    void prepare(std::span<const double> xs);
    // xs[i] of the last prepare(), as write_significant(out, xs[i], digits, decimal_mark) writes it.
    char* write(char* out, std::size_t i, char decimal_mark) const { return write_(*this, out, i, decimal_mark); }

private:
    using Write = char* (*)(const SignificantBatch&, char*, std::size_t, char);
    template <int digits>
    static char* write_one(const SignificantBatch& batch, char* out, std::size_t i, char decimal_mark);

    int digits_;
    bool vectorized_;
    Write write_;
    std::span<const double> xs_;
    // For xs[i]: its last eight digits as characters, and its decimal exponent, first digit, sign
    // and whether it is prepared at all (zero, subnormals, infinities, NaN, numbers whose scaling
    // needs a power of ten beyond 10^22 and halfway cases are not: they take write_significant's
    // own path).
    std::vector<std::uint64_t> words_, meta_;
};

}  // namespace phugoid::io
