// A damped Newton solve of residual(y) = 0 on a feasible region, for the nonlinear re-trims
// (retrim.cpp: V and H or gamma; full_retrim.cpp: V, H or gamma, and alpha). Header-only because
// it is a template over the problem and the dimension.
#pragma once

#include <cmath>

#include <Eigen/Dense>

namespace phugoid {

// From y (feasible) with F = residual(y): Newton steps with a Jacobian by central differences
// (one-sided where a side leaves the feasible region), each step halved until it stays feasible and
// reduces max|F|, until max|F| <= tolerance, the Jacobian is singular, no step is accepted, or
// max_iterations. Leaves the last point in y and F and returns the iterations taken.
template <int N, class Problem>
int damped_newton(const Problem& p, Eigen::Matrix<double, N, 1>& y, Eigen::Matrix<double, N, 1>& F, double tolerance,
                  int max_iterations) {
    using Vector = Eigen::Matrix<double, N, 1>;
    int iterations = 0;
    for (; iterations < max_iterations && F.cwiseAbs().maxCoeff() > tolerance; ++iterations) {
        Eigen::Matrix<double, N, N> J;
        for (int j = 0; j < N; ++j) {
            const double h = 1e-6 * (1.0 + std::abs(y(j)));
            Vector yp = y, ym = y;
            yp(j) += h;
            ym(j) -= h;
            if (p.feasible(yp) && p.feasible(ym)) J.col(j) = (p.residual(yp) - p.residual(ym)) / (2.0 * h);
            else if (p.feasible(yp)) J.col(j) = (p.residual(yp) - F) / h;
            else J.col(j) = (F - p.residual(ym)) / h;
        }
        if (!(std::abs(J.determinant()) > 0.0)) break;
        const Vector delta = J.partialPivLu().solve(-F);
        double lambda = 1.0;
        bool accepted = false;
        for (int k = 0; k < 40; ++k, lambda *= 0.5) {
            const Vector trial = y + lambda * delta;
            if (!p.feasible(trial)) continue;
            const Vector Ft = p.residual(trial);
            if (Ft.cwiseAbs().maxCoeff() < (1.0 - 1e-4 * lambda) * F.cwiseAbs().maxCoeff()) {
                y = trial;
                F = Ft;
                accepted = true;
                break;
            }
        }
        if (!accepted) break;
    }
    return iterations;
}

}  // namespace phugoid
