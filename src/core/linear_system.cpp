#include "core/linear_system.hpp"

#include <algorithm>
#include <limits>

namespace phugoid {

double neutral_tolerance(std::span<const Complex> eigenvalues) {
    double radius = 0.0;
    for (const Complex& s : eigenvalues) radius = std::max(radius, std::abs(s));
    return 64.0 * std::numeric_limits<double>::epsilon() * radius;
}

}  // namespace phugoid
