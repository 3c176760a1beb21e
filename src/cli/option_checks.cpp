#include "cli/option_checks.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "io/input_error.hpp"

namespace phugoid::cli {
namespace {

std::string expected(const std::string& what, const std::string& meaning, const std::string& value) {
    return fmt::format("expected {}{}, got {}", what, meaning.empty() ? "" : " (" + meaning + ")", io::in_quotes(value));
}

std::string lowercase(std::string text) {
    for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return text;
}

// The text as a whole number in decimal: an optional sign, digits and nothing else.
std::optional<long long> whole(std::string_view text) {
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

CLI::Validator whole_number_in(long long min, long long max, std::string what, std::string description,
                               std::string meaning) {
    return CLI::Validator(
        [=](std::string& value) {
            const std::optional<long long> n = whole(value);
            if (!n || *n < min || *n > max) return expected(what, meaning, value);
            value = std::to_string(*n);
            return std::string();
        },
        std::move(description));
}

}  // namespace

CLI::Validator whole_number(long long min, long long max, const std::string& meaning) {
    return whole_number_in(min, max, fmt::format("a whole number from {} to {}", min, max),
                           fmt::format("{} to {}", min, max), meaning);
}

CLI::Validator whole_number_from(long long min, const std::string& meaning) {
    return whole_number_in(min, std::numeric_limits<long long>::max(), fmt::format("a whole number >= {}", min), "",
                           meaning);
}

CLI::Validator number_between(double min, double max, const std::string& meaning) {
    return CLI::Validator(
        [=](std::string& value) {
            double x = 0.0;
            const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), x);
            if (value.empty() || ec != std::errc() || end != value.data() + value.size() || !std::isfinite(x) ||
                x < min || x > max)
                return expected(fmt::format("a number from {} to {}", min, max), meaning, value);
            return std::string();
        },
        fmt::format("{} to {}", min, max));
}

CLI::Validator one_of(std::vector<std::string> names) {
    std::string listed;
    for (std::size_t i = 0; i < names.size(); ++i)
        listed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
    const std::string description = fmt::format("{{{}}}", fmt::join(names, ","));
    return CLI::Validator(
        [names = std::move(names), listed](std::string& value) {
            for (const std::string& name : names) {
                if (lowercase(value) == lowercase(name)) {
                    value = name;
                    return std::string();
                }
            }
            const std::vector<std::string_view> views(names.begin(), names.end());
            return fmt::format("expected {}, got {}{}", listed, io::in_quotes(value), io::did_you_mean(value, views));
        },
        description);
}

}  // namespace phugoid::cli
