#include "io/import/import_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

namespace phugoid::io::import {

SourceLines split_lines(std::string file, std::string_view text) {
    constexpr std::size_t max_bytes = std::size_t{64} << 20;
    if (text.size() > max_bytes || text.find('\0') != std::string_view::npos)
        throw InputError({file, 0, 0}, "", "not a text file (a NUL byte or more than 64 MiB)");
    SourceLines out;
    out.file = std::move(file);
    std::string line;
    out.complete_last = true;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n' || c == '\r') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            out.lines.push_back(std::move(line));
            line.clear();
            continue;
        }
        line += c == '\t' ? ' ' : c;
    }
    if (!line.empty()) {
        out.lines.push_back(std::move(line));
        out.complete_last = false;
    }
    return out;
}

std::string base_name(std::string_view path) {
    const std::size_t slash = path.find_last_of('/');
    return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

std::optional<double> parse_number(std::string_view token) {
    if (token.starts_with('+')) token.remove_prefix(1);
    if (token.empty() || token.size() > 64) return std::nullopt;
    std::string t(token);
    for (char& c : t)
        if (c == 'D' || c == 'd') c = 'E';
    // from_chars takes "inf" and "nan": the sources' failed values are not numbers here.
    for (const char c : t)
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'E' || c == 'e' || c == '-' ||
              c == '+'))
            return std::nullopt;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

bool is_overflow(std::string_view token) {
    return token.find('*') != std::string_view::npos;
}

bool is_not_a_number(std::string_view token) {
    const std::string t = lowercase(token.starts_with('+') || token.starts_with('-') ? token.substr(1) : token);
    return t == "nan" || t == "inf" || t == "infinity" || t.starts_with("nan(");
}

std::vector<Token> tokens(std::string_view line) {
    std::vector<Token> out;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && line[i] == ' ') ++i;
        if (i == line.size()) break;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ') ++i;
        out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
    }
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::string lowercase(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

void fail_at(const std::string& file, int line, int column, std::string_view name, const std::string& message) {
    std::string where = file;
    if (line > 0) where += fmt::format(":{}", line);
    if (line > 0 && column > 0) where += fmt::format(":{}", column);
    throw InputError({where, 0, 0}, std::string(name), message);
}

Sourced read_value(const std::string& file, int line, int column, std::string_view name, std::string_view token,
                   std::string_view producer) {
    if (is_overflow(token))
        fail_at(file, line, column, name,
                fmt::format("the value overflowed its field ({}: {} could not print it); rerun {} or write the "
                            "MRF (DERMATS) output",
                            in_quotes(token), producer, producer));
    if (is_not_a_number(token)) fail_at(file, line, column, name, fmt::format("not a number ({})", in_quotes(token)));
    const std::optional<double> v = parse_number(token);
    if (!v) fail_at(file, line, column, name, fmt::format("expected a number, got {}", in_quotes(token)));
    return {*v, file, line, column, std::string(name), std::string(token)};
}

namespace {

std::optional<double> named_length(std::string_view n) {
    if (n == "m") return 1.0;
    if (n == "cm") return 0.01;
    if (n == "mm") return 0.001;
    if (n == "km") return 1000.0;
    if (n == "ft") return 0.3048;
    if (n == "in") return 0.0254;
    return std::nullopt;
}

std::optional<double> named_mass(std::string_view n) {
    if (n == "kg") return 1.0;
    if (n == "g") return 0.001;
    if (n == "lb") return 0.45359237;
    if (n == "slug") return 14.59390293720636;
    return std::nullopt;
}

// "0.0254 m", "m", "1.0 kg": a value and a name, or a name alone.
std::optional<double> scaled_unit(std::string_view text, std::optional<double> (*named)(std::string_view)) {
    const std::vector<Token> t = tokens(text);
    if (t.size() == 1) return named(t[0].text);
    if (t.size() != 2) return std::nullopt;
    const std::optional<double> v = parse_number(t[0].text);
    const std::optional<double> n = named(t[1].text);
    if (!v || !n || !(*v > 0.0)) return std::nullopt;
    return *v * *n;
}

}  // namespace

std::optional<double> length_unit(std::string_view text) {
    return scaled_unit(text, named_length);
}
std::optional<double> mass_unit(std::string_view text) {
    return scaled_unit(text, named_mass);
}

UnitFactor unit_factor(std::string_view unit, std::optional<double> lunit, std::optional<double> munit) {
    UnitFactor out;
    double factor = 1.0;
    bool divide = false;
    std::size_t i = 0;
    while (i <= unit.size()) {
        std::size_t j = i;
        while (j < unit.size() && unit[j] != '-' && unit[j] != '/') ++j;
        std::string_view part = unit.substr(i, j - i);
        int power = 1;
        if (const std::size_t caret = part.find('^'); caret != std::string_view::npos) {
            const std::string_view p = part.substr(caret + 1);
            const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), power);
            if (ec != std::errc() || end != p.data() + p.size() || power < 1 || power > 4) {
                out.unknown = std::string(unit);
                return out;
            }
            part = part.substr(0, caret);
        }
        std::optional<double> f;
        if (part == "Lunit") {
            if (!lunit) {
                out.needs = "Lunit";
                return out;
            }
            f = lunit;
        } else if (part == "Munit") {
            if (!munit) {
                out.needs = "Munit";
                return out;
            }
            f = munit;
        } else if (part == "s" || part == "Tunit" || part == "sec" || part == "rad") {
            f = 1.0;
        } else if (part == "deg") {
            f = std::numbers::pi / 180.0;
        } else if (auto l = named_length(part)) {
            f = l;
        } else if (auto m = named_mass(part)) {
            f = m;
        }
        if (!f) {
            out.unknown = std::string(part.empty() ? unit : part);
            return out;
        }
        const double p = std::pow(*f, power);
        factor = divide ? factor / p : factor * p;
        if (j >= unit.size()) break;
        divide = unit[j] == '/' ? true : divide;  // "kg/m^3": every factor after '/' divides
        i = j + 1;
    }
    out.factor = factor;
    return out;
}

}  // namespace phugoid::io::import
