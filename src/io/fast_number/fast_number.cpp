#include "io/fast_number/fast_number.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <utility>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define PHUGOID_AVX2_BATCH 1
#include <immintrin.h>
#endif

namespace phugoid::io {
namespace {

__extension__ typedef unsigned __int128 uint128;  // GCC and Clang; __extension__ for -Wpedantic

constexpr int max_pow5 = 27;  // 5^27 < 2^63: m * 5^q fits in 53 + 63 bits

constexpr std::array<std::uint64_t, max_pow5 + 1> powers_of_5 = [] {
    std::array<std::uint64_t, max_pow5 + 1> p{};
    p[0] = 1;
    for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 5;
    return p;
}();

constexpr std::array<std::uint64_t, 19> powers_of_10 = [] {
    std::array<std::uint64_t, 19> p{};
    p[0] = 1;
    for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 10;
    return p;
}();

constexpr std::array<char, 200> digit_pairs = [] {
    std::array<char, 200> t{};
    for (std::size_t i = 0; i < 100; ++i) {
        t[2 * i] = static_cast<char>('0' + i / 10);
        t[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
    return t;
}();

char* with_mark(char* first, char* last, char decimal_mark) {
    if (decimal_mark != '.') std::replace(first, last, '.', decimal_mark);
    return last;
}

char* fallback(char* out, double x, int digits, char decimal_mark) {
    const auto result = std::to_chars(out, out + max_number_chars, x, std::chars_format::general, digits);
    return with_mark(out, result.ptr, decimal_mark);
}

// floor(e2 log10(2)) for |e2| <= 1100 (78913 / 2^18 is log10(2) to 6e-7 relative); >> of a
// negative int is an arithmetic shift in C++20.
constexpr int floor_log10_pow2(int e2) { return (e2 * 78913) >> 18; }

// 5^q shifted left until its top bit is set, and the shift: y = m 2^e2 10^q is then the 128-bit
// product of (m << 11) and this, times a power of two, exactly.
constexpr std::array<std::uint64_t, max_pow5 + 1> normalized_powers_of_5 = [] {
    std::array<std::uint64_t, max_pow5 + 1> p{};
    for (std::size_t q = 0; q < p.size(); ++q) p[q] = powers_of_5[q] << std::countl_zero(powers_of_5[q]);
    return p;
}();
constexpr std::array<int, max_pow5 + 1> power_of_5_shifts = [] {
    std::array<int, max_pow5 + 1> s{};
    for (std::size_t q = 0; q < s.size(); ++q) s[q] = std::countl_zero(powers_of_5[q]);
    return s;
}();

// The binades 2^e2 <= |x| < 2^(e2+1) in which the exact path below runs: those whose decimal
// exponent k gives 0 <= digits - 1 - k <= max_pow5 for some digit count 1..17.
constexpr int lowest_e2 = -91, highest_e2 = 57;
static_assert(lowest_e2 > 0 - 1023 && highest_e2 < 0x7FF - 1023, "zero, subnormals, inf and NaN take the fallback");

// The decimal exponent of |x| in binade e2 is floor_log10_pow2(e2), or one more from the first
// significand (2^52 <= m < 2^53) at which m 2^(e2-52) >= 10^(that + 1): this table holds that
// significand, ceil(10^k 2^(52-e2)) with k = floor_log10_pow2(e2) + 1, or 2^53 when 10^k is past
// the binade. Computed exactly with 128-bit integers: 10^k 2^(52-e2) = 5^k 2^(k+52-e2).
constexpr auto decade_thresholds = [] {
    std::array<std::uint64_t, highest_e2 - lowest_e2 + 1> t{};
    for (int e2 = lowest_e2; e2 <= highest_e2; ++e2) {
        const int k = floor_log10_pow2(e2) + 1;
        const int twos = k + 52 - e2;  // >= 0 over the table's binades
        uint128 numerator = uint128{1} << twos, denominator = 1;
        if (k >= 0)
            numerator *= powers_of_5[static_cast<std::size_t>(k)];
        else
            denominator = powers_of_5[static_cast<std::size_t>(-k)];
        const uint128 threshold = (numerator + denominator - 1) / denominator;
        t[static_cast<std::size_t>(e2 - lowest_e2)] = static_cast<std::uint64_t>(std::min(threshold, uint128{1} << 53));
    }
    return t;
}();

// For a digit count and binade e2, at index 2 (e2 - lowest_e2) + up for the binade's two decimal
// exponents floor_log10_pow2(e2) + up (up = 0, 1): the power of 5 and the shift with which
// scaled_and_rounded() finds y = |x| 10^q, q = digits - 1 - exponent. A shift of 0 marks a q
// outside 0..max_pow5 (a valid shift is 1..63). Indexed by the binade itself, so that both loads
// and both products start as soon as e2 is known, beside the decade threshold's load (indexing
// by q waited for floor_log10_pow2's multiplication first).
struct Scales {
    static constexpr std::size_t size = 2 * static_cast<std::size_t>(highest_e2 - lowest_e2 + 1);
    std::array<std::uint64_t, size> pow5{};
    std::array<std::uint8_t, size> shift{};
};

template <int digits>
constexpr Scales scales = [] {
    Scales t;
    for (int e2 = lowest_e2; e2 <= highest_e2; ++e2) {
        for (int up = 0; up < 2; ++up) {
            const int q = digits - 1 - (floor_log10_pow2(e2) + up);
            if (q < 0 || q > max_pow5) continue;
            const auto i = static_cast<std::size_t>(2 * (e2 - lowest_e2) + up);
            const auto index = static_cast<std::size_t>(q);
            // y = p / 2^(64 + shift): with p in [2^126, 2^128) and 1 <= y < 10^17, shift is in 1..63
            // wherever the binade holds numbers of that exponent. Where it holds none (up, when
            // the next power of ten lies past the binade: its threshold is 2^53), it is left 0.
            const int shift = power_of_5_shifts[index] - e2 - q - 1;
            if (shift < 1 || shift > 63) {
                const bool unreachable = up == 1 && decade_thresholds[static_cast<std::size_t>(e2 - lowest_e2)] ==
                                                        std::uint64_t{1} << 53;
                if (!unreachable) throw "a shift outside 1..63";  // not a constant expression: fails the build
                continue;
            }
            t.pow5[i] = normalized_powers_of_5[index];
            t.shift[i] = static_cast<std::uint8_t>(shift);
        }
    }
    return t;
}();

// |x| = m 2^e2 / 2^52 (2^52 <= m < 2^53) as n 10^(exponent - digits + 1), n correctly rounded
// (ties to even) with 10^(digits-1) <= n <= 10^digits, exactly: the decimal exponent from the
// threshold table, then y = |x| 10^q (q = digits - 1 - exponent) as the 128-bit product p =
// (m << 11) * (5^q << s), whose integer part is p's top bits and whose fraction is the rest. Both
// candidate products are made, and the one for the exponent kept (a choice made after the
// multiplications is off their path). False outside the table's binades and 0 <= q <= max_pow5.
template <int digits>
bool scaled_and_rounded(std::uint64_t m, int e2, int& exponent, std::uint64_t& n) {
    if (e2 < lowest_e2 || e2 > highest_e2) return false;
    const auto binade = static_cast<std::size_t>(e2 - lowest_e2);
    const Scales& table = scales<digits>;
    const uint128 p_low = static_cast<uint128>(m << 11) * table.pow5[2 * binade];
    const uint128 p_high = static_cast<uint128>(m << 11) * table.pow5[2 * binade + 1];
    const bool up = m >= decade_thresholds[binade];
    const int shift = table.shift[2 * binade + (up ? 1 : 0)];
    if (shift == 0) return false;
    exponent = floor_log10_pow2(e2) + (up ? 1 : 0);
    const uint128 p = up ? p_high : p_low;
    const auto high = static_cast<std::uint64_t>(p >> 64), low = static_cast<std::uint64_t>(p);
    n = high >> shift;
    // The fraction: high's last `shift` bits, left-aligned, then low. Rounded up when above 1/2,
    // or at 1/2 with low bits set or n odd (ties to even): fraction > 1/2 - sticky, one compare
    // (conditions joined with || would compile to branches that go either way at random).
    const std::uint64_t fraction = high << (64 - shift);
    const std::uint64_t sticky = static_cast<std::uint64_t>(low != 0) | (n & 1U);
    constexpr std::uint64_t half = std::uint64_t{1} << 63;
    n += static_cast<std::uint64_t>(fraction > half - sticky);
    return true;
}

void write_pair(char* out, std::uint32_t two_digits) {
    std::memcpy(out, &digit_pairs[2 * static_cast<std::size_t>(two_digits)], 2);
}

// The 8 decimal digits of v < 10^8 at out[0..8), as a tree of independent divisions.
void write_8_digits(char* out, std::uint32_t v) {
    const std::uint32_t high = v / 10000, low = v % 10000;
    write_pair(out, high / 100);
    write_pair(out + 2, high % 100);
    write_pair(out + 4, low / 100);
    write_pair(out + 6, low % 100);
}

// The 9 decimal digits of n < 10^9, with leading zeros: the first one returned, the other 8 as
// characters in `rest`, the first of them in the lowest byte. By fixed-point multiplication
// (J. Anhalt's method): y = n ceil(2^57 / 10^8) holds n / 10^8 in its top 7 bits over a 57-bit
// fraction, and each product of the fraction by 100 brings the next two digits above bit 57
// (checked for every n < 10^9). The products form one short chain, where divisions by 10^8, 10^4
// and 100 would each wait for the one before. Each product is by 25, the point moving down two
// bits instead (y then stands for y 4^k, exactly): two additions where x 100 compiled to three
// (lea, lea, shl) (also checked for every n).
char nine_digits(std::uint32_t n, std::uint64_t& rest) {
    std::uint64_t y = std::uint64_t{n} * 1441151881U;
    const auto head = static_cast<char>('0' + (y >> 57));
    auto pair = [&](int point) {
        y = (y & ((std::uint64_t{1} << (point + 2)) - 1)) * 25;
        std::uint16_t p = 0;
        std::memcpy(&p, &digit_pairs[2 * static_cast<std::size_t>(y >> point)], 2);
        return static_cast<std::uint64_t>(p);
    };
    const std::uint64_t p1 = pair(55), p2 = pair(53), p3 = pair(51), p4 = pair(49);
    rest = p1 | p2 << 16 | p3 << 32 | p4 << 48;
    return head;
}

// The `count` (1..17) decimal digits of n < 10^count, with leading zeros; returns where they
// start in `buffer` (at least 17 characters).
const char* write_digits(char* buffer, std::uint64_t n, int count) {
    if (count <= 8) {
        write_8_digits(buffer, static_cast<std::uint32_t>(n));
        return buffer + 8 - count;
    }
    if (count == 9) {  // the common --precision 9
        buffer[0] = static_cast<char>('0' + n / 100000000);
        write_8_digits(buffer + 1, static_cast<std::uint32_t>(n % 100000000));
        return buffer;
    }
    if (count <= 16) {
        write_8_digits(buffer, static_cast<std::uint32_t>(n / 100000000));
        write_8_digits(buffer + 8, static_cast<std::uint32_t>(n % 100000000));
        return buffer + 16 - count;
    }
    const std::uint64_t rest = n % 10000000000000000;
    buffer[0] = static_cast<char>('0' + n / 10000000000000000);
    write_8_digits(buffer + 1, static_cast<std::uint32_t>(rest / 100000000));
    write_8_digits(buffer + 9, static_cast<std::uint32_t>(rest % 100000000));
    return buffer;
}

// How many of the `count` digits at `first` remain once trailing zeros are dropped (%g does),
// at least 1: eight at a time, as the zero bytes of the digits XOR "00000000".
int without_trailing_zeros(const char* first, int count) {
    while (count > 1) {
        const int block = std::min(count, 8);
        std::uint64_t word = 0;
        std::memcpy(&word, first + count - 8, 8);  // the digits may start less than 8 bytes in
        word ^= 0x3030303030303030U;
        // The last digit is the most significant byte of a little-endian word.
        constexpr bool little = std::endian::native == std::endian::little;
        const int zeros = word == 0 ? 8 : (little ? std::countl_zero(word) : std::countr_zero(word)) / 8;
        if (zeros < block) return std::max(1, count - zeros);
        count -= block;
    }
    return std::max(count, 1);
}

}  // namespace

char* write_shortest(char* out, double x, char decimal_mark) {
    if (x == 0.0) x = 0.0;  // -0 as 0, as format_roundtrip
    const auto result = std::to_chars(out, out + max_number_chars, x);
    return with_mark(out, result.ptr, decimal_mark);
}

namespace {

// The %g text of n (exactly `digits` digits) times 10^(exponent - digits + 1), through a buffer.
char* layout_in_memory(char* out, std::uint64_t n, int digits, int exponent, bool negative, char decimal_mark) {
    // Copies below move a fixed 17 characters (inlined, no call), of which `count` are kept: the
    // buffer and the caller's max_number_chars leave room for the rest.
    char buffer[40];
    const char* first = write_digits(buffer, n, digits);
    const int count = without_trailing_zeros(first, digits);
    if (negative) *out++ = '-';

    if (exponent < -4 || exponent >= digits) {  // %e form: d.ddde+XX
        *out++ = first[0];
        if (count > 1) {
            *out++ = decimal_mark;
            std::memcpy(out, first + 1, 16);
            out += count - 1;
        }
        *out++ = 'e';
        *out++ = exponent < 0 ? '-' : '+';
        const int magnitude = exponent < 0 ? -exponent : exponent;
        if (magnitude >= 100) *out++ = static_cast<char>('0' + magnitude / 100);
        write_pair(out, static_cast<std::uint32_t>(magnitude % 100));
        return out + 2;
    }
    if (exponent >= 0) {  // %f form with the point after exponent + 1 digits
        const int integer_digits = exponent + 1;
        std::memcpy(out, first, 17);
        if (count <= integer_digits) {
            std::memcpy(out + count, "0000000000000000", 16);  // the integer's trailing zeros (< 16)
            return out + integer_digits;
        }
        out += integer_digits;
        *out = decimal_mark;
        std::memcpy(out + 1, first + integer_digits, 16);
        return out + 1 + (count - integer_digits);
    }
    *out++ = '0';  // 0.000ddd
    *out++ = decimal_mark;
    std::memcpy(out, "0000", 4);
    out += -exponent - 1;
    std::memcpy(out, first, 17);
    return out + count;
}

// The same for up to 9 digits without a buffer: the digits are made in 64-bit registers and
// stored straight to `out`, the fraction stored again one place further where the point goes in
// (reading digits back from a buffer at other offsets would stall store-to-load forwarding).
// From the digits of n < 10^9 as nine_digits() gives them: `head` the first, `last_eight` the
// other eight as characters, the first of them in the lowest byte.
template <int digits>
char* layout_digits(char* out, char head, std::uint64_t last_eight, int exponent, bool negative, char decimal_mark) {
    static_assert(digits >= 1 && digits <= 9 && std::endian::native == std::endian::little);
    // head: the first digit when there are 9 (else none); word: the other digits as characters,
    // the first of them in the lowest byte.
    constexpr int in_word = digits == 9 ? 8 : digits;
    const std::uint64_t word = last_eight >> (8 * (8 - in_word));
    // %g drops trailing zeros: they are the zero bytes at the top of word ^ "000...".
    constexpr std::uint64_t zeros = 0x3030303030303030U >> (8 * (8 - in_word));
    const std::uint64_t marks = word ^ zeros;
    const int count = marks == 0 ? digits - in_word : digits - (std::countl_zero(marks) / 8 - (8 - in_word));
    auto store = [](char* at, std::uint64_t v) { std::memcpy(at, &v, 8); };

    if (negative) *out++ = '-';
    const bool scientific = exponent < -4 || exponent >= digits;
    if (!scientific && exponent < 0) {  // 0.000ddd
        const int zeros_after_point = -exponent - 1;
        store(out, 0x0000003030300030U | static_cast<std::uint64_t>(static_cast<unsigned char>(decimal_mark)) << 8);
        char* at = out + 2 + zeros_after_point;
        if constexpr (digits == 9) *at++ = head;
        store(at, word);
        return out + 2 + zeros_after_point + count;
    }
    const int integer_digits = scientific ? 1 : exponent + 1;
    // The digits, then the point and the fraction over them from integer_digits on.
    char* at = out;
    if constexpr (digits == 9) *at++ = head;
    store(at, word);
    int length = integer_digits;
    if (count > integer_digits) {
        const int in_head = digits == 9 ? 1 : 0;  // digits before `word`
        out[integer_digits] = decimal_mark;
        store(out + integer_digits + 1, word >> (8 * (integer_digits - in_head)));
        length = count + 1;
    }
    out += length;
    if (!scientific) return out;
    *out++ = 'e';
    *out++ = exponent < 0 ? '-' : '+';
    const int magnitude = exponent < 0 ? -exponent : exponent;
    if (magnitude >= 100) *out++ = static_cast<char>('0' + magnitude / 100);
    write_pair(out, static_cast<std::uint32_t>(magnitude % 100));
    return out + 2;
}

template <int digits>
char* layout_small(char* out, std::uint64_t n, int exponent, bool negative, char decimal_mark) {
    std::uint64_t last_eight = 0;
    const char head = nine_digits(static_cast<std::uint32_t>(n), last_eight);  // '0' below 9 digits
    return layout_digits<digits>(out, head, last_eight, exponent, negative, decimal_mark);
}

// write_significant for a digit count known at compile time (the divisions by powers of ten and
// the choice of digit blocks are then constants).
template <int digits>
char* significant(char* out, double x, char decimal_mark) {
    // Zero, subnormals, infinities and NaN have the biased exponents 0 and 0x7FF, outside the
    // exact path's binades: they are told apart only on the way to the fallback.
    const auto bits = std::bit_cast<std::uint64_t>(x);
    const int biased = static_cast<int>((bits >> 52) & 0x7FF);
    const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | (std::uint64_t{1} << 52);
    int exponent = 0;
    std::uint64_t n = 0;
    if (!scaled_and_rounded<digits>(m, biased - 1023, exponent, n)) {
        if (x == 0.0) {
            *out = '0';
            return out + 1;
        }
        return fallback(out, x, digits, decimal_mark);
    }
    constexpr auto P = static_cast<std::size_t>(digits);
    if (n == powers_of_10[P]) {  // 9.995 -> 10.0
        n = powers_of_10[P - 1];
        ++exponent;
    }

    if constexpr (digits <= 9 && std::endian::native == std::endian::little)
        return layout_small<digits>(out, n, exponent, (bits >> 63) != 0, decimal_mark);
    else
        return layout_in_memory(out, n, digits, exponent, (bits >> 63) != 0, decimal_mark);
}

template <std::size_t... I>
constexpr std::array<SignificantWriter, sizeof...(I)> make_writers(std::index_sequence<I...>) {
    return {&significant<static_cast<int>(I) + 1>...};
}
constexpr auto writers = make_writers(std::make_index_sequence<17>());

}  // namespace

SignificantWriter significant_writer(int digits) {
    if (digits < 1 || digits > 17) return nullptr;
    return writers[static_cast<std::size_t>(digits - 1)];
}

char* write_significant(char* out, double x, int digits, char decimal_mark) {
    if (digits < 1 || digits > 17) return fallback(out, x, digits, decimal_mark);
    return writers[static_cast<std::size_t>(digits - 1)](out, x, decimal_mark);
}

// ---- SignificantBatch ----
//
// The vectorized path finds the same correctly rounded n and exponent as scaled_and_rounded(), in
// double arithmetic: for q = digits - 1 - exponent in 0..22, 10^q is a double, and y = |x| 10^q
// is exactly hi + lo with hi = fl(|x| 10^q) and |lo| <= u/2, u being hi's ulp (lo itself is never
// needed).
//   - The exponent is k = floor_log10_pow2(e2), or k + 1 when y at q = digits - 1 - k exceeds
//     10^digits: hi > 10^digits proves it (fl is monotone), hi < 10^digits disproves it, and
//     hi = 10^digits rounds to r = 10^digits, which the next point leaves to the scalar path.
//   - n is hi rounded to an integer (ties to even), r, when f = hi - r (exact) is not +-1/2: since
//     y < 10^9 < 2^52, u is at most 1/2, and f and 1/2 are multiples of u, so |f| < 1/2 means
//     |f| <= 1/2 - u and |f + lo| < 1/2. A halfway hi (where lo decides), and an r of 10^digits
//     (9.9999999996 to 9 digits, which carries into the exponent), are left to the scalar path.
// So are numbers whose q falls outside 0..22, zero, subnormals, infinities and NaN: all of them are
// marked unprepared, and write() formats them as write_significant does. Tests compare both paths
// with std::to_chars on millions of numbers and on every edge above.
namespace {

// meta: the first digit (a character) in bits 0..7, the sign in bit 8, ready in bit 9, the
// exponent (signed) from bit 16 on.
constexpr int meta_negative_bit = 8, meta_exponent_shift = 16;
constexpr std::uint64_t meta_ready = std::uint64_t{1} << 9;

constexpr std::array<double, 23> exact_powers_of_10 = [] {
    std::array<double, 23> p{};
    p[0] = 1.0;
    for (std::size_t i = 1; i < p.size(); ++i) p[i] = p[i - 1] * 10.0;  // exact up to 10^22
    return p;
}();

#ifdef PHUGOID_AVX2_BATCH
// Four numbers at `in` into words[0..4) (the last eight digits, as characters) and meta[0..4)
// (laid out as above).
[[gnu::always_inline]] __attribute__((target("avx2"))) inline void prepare_four(const double* in, int digits,
                                                                                    std::uint64_t* words,
                                                                                    std::uint64_t* meta) {
    const __m256d x = _mm256_loadu_pd(in);
    const __m256i bits = _mm256_castpd_si256(x);
    const __m256d magnitude = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7FFFFFFFFFFFFFFF));  // all but the sign
    const __m256d ax = _mm256_and_pd(x, magnitude);
    // The binary exponents e2 (as four 32-bit integers, from the high halves), k and q.
    const __m128i high = _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(bits, _mm256_setr_epi32(1, 3, 5, 7, 1, 3, 5, 7)));
    const __m128i e2 = _mm_sub_epi32(_mm_and_si128(_mm_srli_epi32(high, 20), _mm_set1_epi32(0x7FF)), _mm_set1_epi32(1023));
    const __m128i k = _mm_srai_epi32(_mm_mullo_epi32(e2, _mm_set1_epi32(78913)), 18);  // floor_log10_pow2
    const __m128i q0 = _mm_sub_epi32(_mm_set1_epi32(digits - 1), k);
    // q0 and q0 - 1 both in 0..22 (the biased exponents 0 and 0x7FF give q0 far outside).
    const __m128i ready = _mm_and_si128(_mm_cmpgt_epi32(q0, _mm_setzero_si128()), _mm_cmplt_epi32(q0, _mm_set1_epi32(23)));
    const __m128i q = _mm_blendv_epi8(_mm_set1_epi32(1), q0, ready);
    // 10^q and 10^(q-1): the four numbers are mostly of one column, and of one decade, so the
    // first one's powers are broadcast when all four share its q; else they are gathered (in the
    // masked form: GCC 12 warns that the plain one's undefined start is used).
    const __m256d zero = _mm256_setzero_pd();
    const int q_first = _mm_cvtsi128_si32(q);
    __m256d p0, p1;
    if (_mm_movemask_epi8(_mm_cmpeq_epi32(q, _mm_set1_epi32(q_first))) == 0xFFFF) {
        p0 = _mm256_set1_pd(exact_powers_of_10[static_cast<std::size_t>(q_first)]);
        p1 = _mm256_set1_pd(exact_powers_of_10[static_cast<std::size_t>(q_first - 1)]);
    } else {
        const __m256d all = _mm256_cmp_pd(zero, zero, _CMP_EQ_OQ);
        p0 = _mm256_mask_i32gather_pd(zero, exact_powers_of_10.data(), q, all, 8);
        p1 = _mm256_mask_i32gather_pd(zero, exact_powers_of_10.data(), _mm_sub_epi32(q, _mm_set1_epi32(1)), all, 8);
    }

    const __m256d limit = _mm256_set1_pd(exact_powers_of_10[static_cast<std::size_t>(digits)]);
    const __m256d up = _mm256_cmp_pd(_mm256_mul_pd(ax, p0), limit, _CMP_GT_OQ);
    const __m256d p = _mm256_blendv_pd(p0, p1, up);
    const __m256d hi = _mm256_mul_pd(ax, p);
    const __m256d r = _mm256_round_pd(hi, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
    // Left to the scalar path: a halfway hi (f = +-1/2) and a rounding up to 10^digits.
    const __m256d halfway = _mm256_cmp_pd(_mm256_and_pd(_mm256_sub_pd(hi, r), magnitude), _mm256_set1_pd(0.5), _CMP_EQ_OQ);
    const __m256d unready = _mm256_or_pd(halfway, _mm256_cmp_pd(r, limit, _CMP_EQ_OQ));
    // n as an integer: r + 2^52 holds it in its low 52 bits (r < 2^52).
    const __m256d two52 = _mm256_set1_pd(0x1p52);
    const __m256i n = _mm256_sub_epi64(_mm256_castpd_si256(_mm256_add_pd(r, two52)), _mm256_castpd_si256(two52));
    // k + up (the comparison's mask is -1 where true).
    const __m256i exponent = _mm256_sub_epi64(_mm256_cvtepi32_epi64(k), _mm256_castpd_si256(up));

    // The digits, as nine_digits() gives them: the first (n / 10^8, by the same multiplication),
    // then the other eight split into fours (/ 10^4: ceil(2^40 / 10^4) exact below 10^8), twos
    // (/ 100: 5243 / 2^19 below 43 699) and ones (/ 10: 103 / 2^10 below 179), each quotient in
    // the lower lane so that the first digit lands in the lowest byte. Where x splits into q and
    // x - 100 q, the pair q + 2^16 (x - 100 q) is formed as 2^16 x + q (1 - 100 2^16) (modulo the
    // lane's 2^32, exactly: the pair is below 2^23), one multiplication in place of two.
    const __m256i head = _mm256_srli_epi64(_mm256_mul_epu32(n, _mm256_set1_epi64x(1441151881)), 57);
    const __m256i rest = _mm256_sub_epi64(n, _mm256_mul_epu32(head, _mm256_set1_epi64x(100000000)));
    const __m256i high4 = _mm256_srli_epi64(_mm256_mul_epu32(rest, _mm256_set1_epi64x(109951163)), 40);
    const __m256i low4 = _mm256_sub_epi64(rest, _mm256_mul_epu32(high4, _mm256_set1_epi64x(10000)));
    const __m256i fours = _mm256_or_si256(high4, _mm256_slli_epi64(low4, 32));
    const __m256i high2 = _mm256_srli_epi32(_mm256_mullo_epi32(fours, _mm256_set1_epi32(5243)), 19);
    const __m256i twos = _mm256_add_epi32(_mm256_slli_epi32(fours, 16), _mm256_mullo_epi32(high2, _mm256_set1_epi32(1 - 100 * 65536)));
    const __m256i high1 = _mm256_srli_epi16(_mm256_mullo_epi16(twos, _mm256_set1_epi16(103)), 10);
    const __m256i ones = _mm256_add_epi16(_mm256_slli_epi16(twos, 8), _mm256_mullo_epi16(high1, _mm256_set1_epi16(1 - 10 * 256)));
    const __m256i word = _mm256_or_si256(ones, _mm256_set1_epi8('0'));

    const __m256i ready64 = _mm256_andnot_si256(_mm256_castpd_si256(unready), _mm256_cvtepi32_epi64(ready));
    const __m256i m = _mm256_or_si256(
        _mm256_or_si256(_mm256_slli_epi64(exponent, meta_exponent_shift), _mm256_or_si256(head, _mm256_set1_epi64x('0'))),
        _mm256_or_si256(_mm256_slli_epi64(_mm256_srli_epi64(bits, 63), meta_negative_bit),
                        _mm256_and_si256(ready64, _mm256_set1_epi64x(static_cast<long long>(meta_ready)))));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(words), word);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(meta), m);
}

// All of xs, four at a time (in one function, so that the constants stay in registers); the last
// one to three through a block of four padded with zeros.
__attribute__((target("avx2"))) void prepare_all(std::span<const double> xs, int digits, std::uint64_t* words,
                                                     std::uint64_t* meta) {
    std::size_t i = 0;
    for (; i + 4 <= xs.size(); i += 4) prepare_four(xs.data() + i, digits, words + i, meta + i);
    if (i == xs.size()) return;
    double in[4] = {};
    std::uint64_t last_words[4], last_meta[4];
    std::copy(xs.begin() + static_cast<std::ptrdiff_t>(i), xs.end(), in);
    prepare_four(in, digits, last_words, last_meta);
    std::copy_n(last_words, xs.size() - i, words + i);
    std::copy_n(last_meta, xs.size() - i, meta + i);
}
#endif

}  // namespace

SignificantBatch::SignificantBatch(int digits, bool vectorize)
    : digits_(std::clamp(digits, 1, 9)), vectorized_(vectorize && vectorizes()) {
    static constexpr std::array<Write, 9> writes = {&write_one<1>, &write_one<2>, &write_one<3>,
                                                    &write_one<4>, &write_one<5>, &write_one<6>,
                                                    &write_one<7>, &write_one<8>, &write_one<9>};
    write_ = writes[static_cast<std::size_t>(digits_ - 1)];
}

bool SignificantBatch::vectorizes() {
#ifdef PHUGOID_AVX2_BATCH
    static const bool available = __builtin_cpu_supports("avx2");
    return available;
#else
    return false;
#endif
}

void SignificantBatch::prepare(std::span<const double> xs) {
    xs_ = xs;
    words_.resize(xs.size());
    meta_.resize(xs.size());
    if (!vectorized_) {
        std::fill(meta_.begin(), meta_.end(), 0);  // all unprepared: write_significant's path
        return;
    }
#ifdef PHUGOID_AVX2_BATCH
    prepare_all(xs, digits_, words_.data(), meta_.data());
#endif
}

template <int digits>
char* SignificantBatch::write_one(const SignificantBatch& batch, char* out, std::size_t i, char decimal_mark) {
    if constexpr (std::endian::native == std::endian::little) {  // (the vectorized path is x86's)
        const std::uint64_t meta = batch.meta_[i];
        if ((meta & meta_ready) != 0)
            return layout_digits<digits>(out, static_cast<char>(meta), batch.words_[i],
                                         static_cast<int>(static_cast<std::int64_t>(meta) >> meta_exponent_shift),
                                         ((meta >> meta_negative_bit) & 1U) != 0, decimal_mark);
    }
    return significant<digits>(out, batch.xs_[i], decimal_mark);
}

}  // namespace phugoid::io
