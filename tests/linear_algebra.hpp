// The tests' dense linear algebra: e^M, eigenvalues and eigenvectors, solves and determinants, the
// oracles of the models' roots, mode shapes, histories and steady states. Eigen's decompositions on
// dynamic-size matrices, compiled once for every test file (linear_algebra.cpp) rather than
// instantiated for each fixed size in each file that used them: at -O0 under the sanitizers those
// instantiations made the five slowest test files to compile (28-42 s of CPU each).
#pragma once

#include <complex>

#include <Eigen/Core>

namespace phugoid::test {

// e^M by Eigen's MatrixFunctions (scaling and squaring of a Padé approximant).
Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M);

// Eigen's EigenSolver: the eigenvalues and, in their order, the eigenvectors (columns).
struct EigenPairs {
    bool ok = false;  // the solver converged
    Eigen::VectorXcd values;
    Eigen::MatrixXcd vectors;
};
EigenPairs eigen_pairs(const Eigen::MatrixXd& A);
Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& A);

// X with A X = B, by LU with partial pivoting (A square and regular).
Eigen::MatrixXd solve_linear(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);
Eigen::VectorXcd solve_complex(const Eigen::MatrixXcd& A, const Eigen::VectorXcd& b);

double determinant(const Eigen::MatrixXd& A);
std::complex<double> determinant_complex(const Eigen::MatrixXcd& A);

}  // namespace phugoid::test
