// The transfer functions of a linear model G(s) = c (sI - A)^-1 b + d, one output by one input
// (docs/export.md): the denominator is the model's own characteristic polynomial (never reduced:
// no pole-zero cancellation), the numerator by the Faddeev-LeVerrier adjugate, the zeros from the
// numerator's companion matrix, the gain and the DC gain.
#pragma once

#include <complex>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace phugoid {

struct TransferFunction {
    std::vector<double> num;  // descending powers of s, no leading zero ({0} when G = 0)
    std::vector<double> den;  // [1, c1, ..., cn]: det(sI - A)
    std::vector<std::complex<double>> zeros;  // by |z|, then Im (a pair's +Im first); zeros at 0 exactly 0
    std::vector<std::complex<double>> poles;  // the model's roots, in its order
    double gain = 0.0;                        // K = num[0]: G = K prod(s - z_i)/prod(s - p_j)
    std::optional<double> dc_gain;            // G(0) = -c A^-1 b + d; absent when A has a zero root
};

// A coefficient c N_k b of the adjugate within this share of |c| |N_k|_F |b| is rounding noise and
// set to exactly 0, so a zero at the origin is exactly 0.
inline constexpr double transfer_numerator_noise = 1e-12;

// `characteristic` = (c1, ..., cn) of det(sI - A) = s^n + c1 s^(n-1) + ... + cn and `poles` = its
// roots, as the model's analysis computed them (their classification decides a zero root: the
// stability rule of linear_system.hpp).
TransferFunction transfer_function(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::RowVectorXd& c,
                                   double d, std::span<const double> characteristic,
                                   std::span<const std::complex<double>> poles);

// Roots of a polynomial in descending powers (leading coefficient nonzero): trailing zero
// coefficients give exact zeros at the origin, the rest the eigenvalues of the companion matrix,
// sorted as TransferFunction::zeros.
std::vector<std::complex<double>> polynomial_roots(std::span<const double> coefficients);

// p(s) for coefficients in descending powers (Horner).
std::complex<double> polynomial_value(std::span<const double> coefficients, std::complex<double> s);

}  // namespace phugoid
