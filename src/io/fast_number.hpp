// Number formatting for streaming output (phugoid sweep): the same text as number_format.hpp's
// format_roundtrip and format_significant (std::to_chars), written into a caller's buffer without
// allocating, with a choice of decimal mark, and a faster exact path for significant digits.
#pragma once

#include <cstddef>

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

}  // namespace phugoid::io
