#include "io/input_error.hpp"

#include <fmt/format.h>

#include <locale.h>
#include <string.h>

#include <cstddef>
#include <vector>
#include <cctype>
#include <algorithm>
#include <optional>
#include <utility>

namespace phugoid::io {
namespace {

// Length of the well-formed UTF-8 sequence starting at s[i], or 0 when it is not well formed
// (Unicode 15, table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence_length(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
    const unsigned char lead = byte(0);
    std::size_t n = 0;
    unsigned char second_lo = 0x80, second_hi = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        n = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        n = 3;
        if (lead == 0xE0) second_lo = 0xA0;
        if (lead == 0xED) second_hi = 0x9F;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        n = 4;
        if (lead == 0xF0) second_lo = 0x90;
        if (lead == 0xF4) second_hi = 0x8F;
    } else {
        return 0;
    }
    if (i + n > s.size()) return 0;
    if (byte(1) < second_lo || byte(1) > second_hi) return 0;
    for (std::size_t k = 2; k < n; ++k) {
        if ((byte(k) & 0xC0) != 0x80) return 0;
    }
    return n;
}

// Control characters and invalid UTF-8 as \xNN (tab and newline as \t, \n), at most 80 characters.
std::string escaped(std::string_view text, bool escape_quotes) {
    constexpr std::size_t max_shown = 80;
    std::string out;
    std::size_t shown = 0;
    for (std::size_t i = 0; i < text.size(); ++shown) {
        if (shown == max_shown) {
            out += "...";
            break;
        }
        const char c = text[i];
        const auto byte = static_cast<unsigned char>(c);
        if (escape_quotes && (c == '"' || c == '\\')) {
            out += '\\';
            out += c;
            ++i;
        } else if (byte >= 0x20 && byte < 0x7F) {
            out += c;
            ++i;
        } else if (const std::size_t n = byte >= 0x80 ? utf8_sequence_length(text, i) : 0; n > 0) {
            out += text.substr(i, n);
            i += n;
        } else if (c == '\t') {
            out += "\\t";
            ++i;
        } else if (c == '\n') {
            out += "\\n";
            ++i;
        } else {
            out += fmt::format("\\x{:02X}", byte);
            ++i;
        }
    }
    return out;
}

std::string format_error(const Location& where, const std::string& key_path, const std::string& message) {
    std::string out;
    if (!where.file.empty()) {
        out += where.file;
        if (where.line > 0) out += fmt::format(":{}:{}", where.line, where.column);
        out += ": ";
    }
    if (!key_path.empty()) out += escaped(key_path, false) + ": ";
    out += message;
    return out;
}

}  // namespace

namespace {

std::string lowercase(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](char ch) { return static_cast<char>(std::tolower(static_cast<unsigned char>(ch))); });
    return out;
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j < row.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
        }
    }
    return row[b.size()];
}

// The length of the longest common subsequence: how many of the letters of `a` appear in `b`, in order.
std::size_t common_letters(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1, 0);
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = 0;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t above = row[j];
            row[j] = a[i - 1] == b[j - 1] ? diagonal + 1 : std::max(row[j], row[j - 1]);
            diagonal = above;
        }
    }
    return row[b.size()];
}

// The name closest to `word` (Levenshtein, ignoring case), when close enough to be a likely typo.
// Of names as close, the one that keeps more of the letters typed, in order: "swep" is one edit
// from both "step" and "sweep", but all four of its letters are in "sweep" (a letter left out),
// three in "step" (a letter changed).
std::optional<std::string_view> nearest(std::string_view word, const std::vector<std::string_view>& names) {
    const std::string lowered = lowercase(word);
    std::optional<std::string_view> best;
    std::size_t best_distance = 0, best_common = 0;
    for (const std::string_view name : names) {
        const std::string candidate = lowercase(name);
        const std::size_t d = edit_distance(lowered, candidate);
        const std::size_t common = common_letters(lowered, candidate);
        if (!best || d < best_distance || (d == best_distance && common > best_common)) {
            best = name;
            best_distance = d;
            best_common = common;
        }
    }
    const std::size_t limit = std::max<std::size_t>(2, word.size() / 3);
    if (!best || best_distance > limit || best_distance >= std::max(word.size(), best->size())) return std::nullopt;
    return best;
}

}  // namespace

std::string did_you_mean(std::string_view word, const std::vector<std::string_view>& names) {
    const auto suggestion = nearest(word, names);
    return suggestion ? fmt::format("; did you mean \"{}\"?", *suggestion) : std::string();
}


std::optional<std::size_t> first_invalid_utf8(std::string_view text) {
    for (std::size_t i = 0; i < text.size();) {
        if (static_cast<unsigned char>(text[i]) < 0x80) {
            ++i;
            continue;
        }
        const std::size_t n = utf8_sequence_length(text, i);
        if (n == 0) return i;
        i += n;
    }
    return std::nullopt;
}

std::string system_error_text(int error) {
    // strerror_l in the C locale: gettext ignores LANGUAGE when LC_MESSAGES is "C", so the text is
    // the C library's untranslated English.
    static const locale_t c_locale = ::newlocale(LC_ALL_MASK, "C", locale_t{});
    if (c_locale == locale_t{}) return fmt::format("error {}", error);
    return ::strerror_l(error, c_locale);
}

InputError::InputError(Location where, std::string key_path, std::string message)
    : std::runtime_error(format_error(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

std::string printable(std::string_view text) {
    return escaped(text, false);
}

std::string in_quotes(std::string_view text) {
    std::string out(1, '"');  // appended piecewise: `"\"" + s` trips GCC 12's -Wrestrict false positive
    out += escaped(text, true);
    out += '"';
    return out;
}

}  // namespace phugoid::io
