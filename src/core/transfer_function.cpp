#include "core/transfer_function.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "core/linear_system.hpp"

namespace phugoid {

std::complex<double> polynomial_value(std::span<const double> coefficients, std::complex<double> s) {
    std::complex<double> p = 0.0;
    for (double a : coefficients) p = p * s + a;
    return p;
}

std::vector<std::complex<double>> polynomial_roots(std::span<const double> coefficients) {
    std::vector<std::complex<double>> roots;
    std::size_t n = coefficients.size();
    while (n > 1 && coefficients[n - 1] == 0.0) {  // a factor s: a root exactly at the origin
        roots.emplace_back(0.0, 0.0);
        --n;
    }
    if (n > 1) {
        const auto m = static_cast<Eigen::Index>(n - 1);
        Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(m, m);
        for (Eigen::Index j = 0; j < m; ++j)
            companion(0, j) = -coefficients[static_cast<std::size_t>(j) + 1] / coefficients[0];
        for (Eigen::Index i = 1; i < m; ++i) companion(i, i - 1) = 1.0;
        const Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
        if (solver.info() == Eigen::Success)
            for (Eigen::Index i = 0; i < m; ++i) roots.push_back(solver.eigenvalues()(i));
    }
    // A pair stays together (its members have the same modulus exactly), +Im first as analyze's poles.
    std::stable_sort(roots.begin(), roots.end(), [](const std::complex<double>& x, const std::complex<double>& y) {
        const double ax = std::abs(x), ay = std::abs(y);
        if (ax != ay) return ax < ay;
        return x.imag() > y.imag();
    });
    return roots;
}

TransferFunction transfer_function(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::RowVectorXd& c,
                                   double d, std::span<const double> characteristic,
                                   std::span<const std::complex<double>> poles) {
    TransferFunction tf;
    const Eigen::Index n = A.rows();
    tf.den.reserve(characteristic.size() + 1);
    tf.den.push_back(1.0);
    tf.den.insert(tf.den.end(), characteristic.begin(), characteristic.end());
    tf.poles.assign(poles.begin(), poles.end());

    // adj(sI - A) = sum_k N_k s^(n-1-k), N_0 = I, N_k = A N_(k-1) + c_k I: the coefficient of
    // s^(n-1-k) of c adj(sI - A) b is c N_k b.
    std::vector<double> num(static_cast<std::size_t>(n) + 1, 0.0);
    Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n);
    const double cb_norm = c.norm() * b.norm();
    for (Eigen::Index k = 0; k < n; ++k) {
        if (k > 0) N = A * N + characteristic[static_cast<std::size_t>(k) - 1] * Eigen::MatrixXd::Identity(n, n);
        const double x = c.dot(N * b);
        const bool noise = std::abs(x) <= transfer_numerator_noise * cb_norm * N.norm();
        num[static_cast<std::size_t>(k) + 1] = noise ? 0.0 : x;
    }
    for (std::size_t i = 0; i < num.size(); ++i) num[i] += d * tf.den[i];
    const auto first = std::find_if(num.begin(), num.end(), [](double x) { return x != 0.0; });
    tf.num = first == num.end() ? std::vector<double>{0.0} : std::vector<double>(first, num.end());
    tf.gain = tf.num.front();
    if (tf.gain != 0.0) tf.zeros = polynomial_roots(tf.num);

    // A zero root (neutral and real by the one stability rule) makes A singular: no DC gain.
    for (const RootDamping& r : root_damping(poles))
        if (!r.time_constant_s && !r.period_s) return tf;
    if (tf.num.back() == 0.0) {
        tf.dc_gain = 0.0;  // a zero at the origin (or G = 0): G(0) = 0 exactly, not the solve's rounding
    } else {
        const Eigen::VectorXd x = A.partialPivLu().solve(b);
        tf.dc_gain = -c.dot(x) + d;
    }
    return tf;
}

}  // namespace phugoid
