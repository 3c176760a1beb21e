#include "io/input_error.hpp"

#include <fmt/format.h>

#include <cstddef>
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
