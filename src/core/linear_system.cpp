#include "core/linear_system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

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

namespace detail {

ModalParts modal_parts(const Eigen::MatrixXd& A, const Eigen::VectorXd& x0, const Eigen::VectorXd& scale) {
    ModalParts m;
    const Eigen::MatrixXd As = scale.asDiagonal() * A * scale.cwiseInverse().asDiagonal();
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(As);
    if (solver.info() != Eigen::Success) return m;
    m.eigenvalues = solver.eigenvalues();
    const Eigen::MatrixXcd V = solver.eigenvectors();
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(V);
    const Eigen::MatrixXcd Vinv = lu.inverse();
    // Condition number of the eigenvectors (1-norm): beyond 1e8 the modal sum loses too many digits.
    auto norm1 = [](const Eigen::MatrixXcd& matrix) { return matrix.cwiseAbs().colwise().sum().maxCoeff(); };
    const double condition = norm1(V) * norm1(Vinv);
    if (!(condition < 1e8)) return m;
    const Eigen::VectorXd xs = x0.cwiseProduct(scale);
    const Eigen::VectorXcd c = Vinv * xs.cast<Complex>();
    m.shares = scale.cwiseInverse().cast<Complex>().asDiagonal() * V * c.asDiagonal();
    return m;
}

Eigen::VectorXd exponential_times(const Eigen::MatrixXd& M, const Eigen::VectorXd& x) {
    return Eigen::MatrixXd(M.exp()) * x;
}

EquilibriumParts forced_equilibrium(const Eigen::MatrixXd& A, const Eigen::VectorXd& BU, const Eigen::VectorXd& scale,
                                    const Eigen::VectorXd& x0, bool singular) {
    using State = Eigen::VectorXd;
    const Eigen::Index n_states = A.rows();
    EquilibriumParts e;
    e.steady_state = State::Zero(n_states);
    e.rates = State::Zero(n_states);
    e.settles.setConstant(n_states, true);
    if (!singular) {
        e.steady_state = A.fullPivLu().solve(-BU);
    } else {
        const auto null_vector = [n_states](const Eigen::MatrixXd& matrix) -> State {
            if (n_states == 3) {
                // A 3x3 of rank 2: its null vector is orthogonal to every row, the cross product of
                // two of them (the largest of the three is the best conditioned); cheaper than an SVD.
                Eigen::Vector3d best = Eigen::Vector3d::Zero();
                for (const auto& [i, j] : {std::pair{0, 1}, std::pair{0, 2}, std::pair{1, 2}}) {
                    const Eigen::Vector3d v = Eigen::Vector3d(matrix.row(i).transpose())
                                                  .cross(Eigen::Vector3d(matrix.row(j).transpose()));
                    if (v.norm() > best.norm()) best = v;
                }
                return best;
            }
            const Eigen::JacobiSVD<Eigen::MatrixXd> svd(matrix, Eigen::ComputeFullV);
            return svd.matrixV().col(n_states - 1);
        };
        const State n = null_vector(A);
        const State w = null_vector(A.transpose());
        const double wn = w.dot(n);
        const State n_scaled = n.cwiseProduct(scale);
        for (Eigen::Index i = 0; i < n_states; ++i)
            e.settles(i) = std::abs(n_scaled(i)) <= relative_noise * n_scaled.cwiseAbs().maxCoeff();
        e.rates = wn != 0.0 ? State(w.dot(BU) / wn * n) : State(State::Zero(n_states));
        for (Eigen::Index i = 0; i < n_states; ++i)
            if (e.settles(i)) e.rates(i) = 0.0;
        // A X_p = v - B U is consistent (w^T (v - B U) = 0); then remove the zero mode of X0 - X_p.
        const State Xp = A.completeOrthogonalDecomposition().solve(e.rates - BU);
        e.steady_state = wn != 0.0 ? State(Xp + w.dot(x0 - Xp) / wn * n) : Xp;
        if (!e.steady_state.allFinite() || !e.rates.allFinite()) {
            e.steady_state.setZero();
            e.rates.setZero();
        }
    }
    const State change = (e.steady_state - x0).cwiseProduct(scale).cwiseAbs();
    const double largest = change.maxCoeff();
    for (Eigen::Index i = 0; i < n_states; ++i)
        if (change(i) <= relative_noise * largest) e.steady_state(i) = x0(i);
    return e;
}

}  // namespace detail

}  // namespace phugoid
