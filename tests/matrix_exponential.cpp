#include "matrix_exponential.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace phugoid::test {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M) { return M.exp(); }

}  // namespace phugoid::test
