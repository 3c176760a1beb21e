#include "core/linear_system.hpp"

#include <algorithm>
#include <limits>
#include <numbers>

namespace phugoid {

double neutral_tolerance(std::span<const Complex> eigenvalues) {
    double radius = 0.0;
    for (const Complex& s : eigenvalues) radius = std::max(radius, std::abs(s));
    return 64.0 * std::numeric_limits<double>::epsilon() * radius;
}

RootDamping root_damping(Complex s, double tolerance) {
    RootDamping d;
    d.s = s;
    d.natural_frequency_rad_s = std::abs(s);
    if (d.natural_frequency_rad_s > 0.0) d.damping_ratio = -s.real() / d.natural_frequency_rad_s;
    if (s.imag() != 0.0) d.period_s = 2.0 * std::numbers::pi / std::abs(s.imag());
    if (std::abs(s.real()) > tolerance) d.time_constant_s = -1.0 / s.real();
    if (s.real() < -tolerance) d.time_to_half_s = std::numbers::ln2 / -s.real();
    if (s.real() > tolerance) d.time_to_double_s = std::numbers::ln2 / s.real();
    return d;
}

std::vector<RootDamping> root_damping(std::span<const Complex> eigenvalues) {
    const double tolerance = neutral_tolerance(eigenvalues);
    std::vector<RootDamping> out;
    out.reserve(eigenvalues.size());
    for (const Complex& s : eigenvalues) out.push_back(root_damping(s, tolerance));
    return out;
}

}  // namespace phugoid
