#include "core/response.hpp"

#include <cmath>

#include <algorithm>

#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>

namespace phugoid {
namespace {

// Notes §10.3 with d = (s1 - a)^2 + b^2 > 0 whenever b > 0.
VariableResponse oscillatory_coefficients(const Roots& r, double x0, double x1, double x2) {
    const double s1 = r.s1, a = r.a, b = r.b;
    const double d = (s1 - a) * (s1 - a) + b * b;
    VariableResponse v;
    v.A = (x0 * (a * a + b * b) - 2.0 * a * x1 + x2) / d;
    const double B = (x0 * s1 * (s1 - 2.0 * a) + 2.0 * a * x1 - x2) / d;
    const double C = (x0 * s1 * (a * a - b * b - s1 * a) + x1 * (s1 * s1 + b * b - a * a) + x2 * (a - s1)) / (b * d);
    v.B = B;
    v.C = C;
    v.K = std::hypot(B, C);
    if (*v.K > 0.0) {  // a zero component (K = 0) has no phase; atan2(+-0, +-0) would make one up
        v.psi_rad = std::atan2(B, C);
        v.psi_cos_rad = std::atan2(C, B);
    }
    return v;
}

}  // namespace

FreeResponse free_response(const Eigen::Matrix3d& A, const Roots& roots, const Eigen::Vector3d& x0) {
    FreeResponse fr;
    fr.x0 = x0;
    fr.x0_dot = A * x0;
    fr.x0_ddot = A * fr.x0_dot;
    fr.roots = roots;
    fr.A = A;
    const auto eig = roots.eigenvalues();
    double largest = 0.0;
    for (const auto& z : eig) largest = std::max(largest, std::abs(z));
    fr.root_separation = largest > 0.0 ? std::min({std::abs(eig[0] - eig[1]), std::abs(eig[0] - eig[2]),
                                                   std::abs(eig[1] - eig[2])}) / largest
                                       : 0.0;
    fr.ill_conditioned = fr.root_separation < near_coincident_separation;
    std::array<VariableResponse, 3> vars;
    if (roots.kind == RootsKind::oscillatory) {
        for (int i = 0; i < 3; ++i)
            vars[static_cast<std::size_t>(i)] = oscillatory_coefficients(roots, x0(i), fr.x0_dot(i), fr.x0_ddot(i));
        fr.variables = vars;
        return fr;
    }
    if (roots.s1 == roots.s2 || roots.s2 == roots.s3 || roots.s1 == roots.s3) return fr;
    Eigen::Matrix3d vandermonde;
    vandermonde << 1.0, 1.0, 1.0,
                   roots.s1, roots.s2, roots.s3,
                   roots.s1 * roots.s1, roots.s2 * roots.s2, roots.s3 * roots.s3;
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(vandermonde);
    for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d c = lu.solve(Eigen::Vector3d(x0(i), fr.x0_dot(i), fr.x0_ddot(i)));
        VariableResponse& v = vars[static_cast<std::size_t>(i)];
        v.A = c(0);
        v.A2 = c(1);
        v.A3 = c(2);
    }
    fr.variables = vars;
    return fr;
}

Eigen::Vector3d evaluate(const FreeResponse& fr, double t) {
    if (fr.ill_conditioned || !fr.variables) return (fr.A * t).exp() * fr.x0;
    Eigen::Vector3d x;
    const Roots& r = fr.roots;
    for (int i = 0; i < 3; ++i) {
        const VariableResponse& v = (*fr.variables)[static_cast<std::size_t>(i)];
        if (r.kind == RootsKind::oscillatory)
            x(i) = v.A * std::exp(r.s1 * t) + std::exp(r.a * t) * (*v.B * std::cos(r.b * t) + *v.C * std::sin(r.b * t));
        else
            x(i) = v.A * std::exp(r.s1 * t) + *v.A2 * std::exp(r.s2 * t) + *v.A3 * std::exp(r.s3 * t);
    }
    return x;
}

}  // namespace phugoid
