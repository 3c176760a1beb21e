// The tool's one relative error: (value - reference)/reference, signed; absent where either is absent
// or the reference is zero. Every table of approximations, reductions and measurements uses it.
#pragma once

#include <optional>

namespace phugoid {

inline std::optional<double> relative_error(const std::optional<double>& value, const std::optional<double>& reference) {
    if (!value || !reference || *reference == 0.0) return std::nullopt;
    return (*value - *reference) / *reference;
}

}  // namespace phugoid
