// e^M, the tests' oracle for the linear histories: Eigen's MatrixFunctions (scaling and squaring of
// a Padé approximant) on a dynamic-size matrix, compiled once for every test file
// (matrix_exponential.cpp) rather than instantiated for each fixed size in each file: about 35 s
// of CPU less to compile at -O1 (test_linear_system.cpp 144 -> 115 s, test_history.cpp 27 -> 21 s).
#pragma once

#include <Eigen/Core>

namespace phugoid::test {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& M);

}  // namespace phugoid::test
