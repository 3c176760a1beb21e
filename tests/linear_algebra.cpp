#include "linear_algebra.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

namespace phugoid::test {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M) { return M.exp(); }

EigenPairs eigen_pairs(const Eigen::MatrixXd& A) {
    const Eigen::EigenSolver<Eigen::MatrixXd> solver(A);
    EigenPairs p;
    p.ok = solver.info() == Eigen::Success;
    if (p.ok) {
        p.values = solver.eigenvalues();
        p.vectors = solver.eigenvectors();
    }
    return p;
}

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A) { return A.eigenvalues(); }

Eigen::MatrixXd solve_linear(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) { return A.partialPivLu().solve(B); }

Eigen::VectorXcd solve_complex(const Eigen::MatrixXcd& A, const Eigen::VectorXcd& b) { return A.partialPivLu().solve(b); }

double determinant(const Eigen::MatrixXd& A) { return A.determinant(); }

std::complex<double> determinant_complex(const Eigen::MatrixXcd& A) { return A.partialPivLu().determinant(); }

}  // namespace phugoid::test
