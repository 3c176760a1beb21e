#include "core/retrim.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "core/atmosphere.hpp"
#include "core/damped_newton.hpp"
#include "core/linear_model.hpp"

namespace phugoid {
namespace {

struct RetrimProblem {
    const Aircraft& ac;
    const Condition& cond;
    const TrimResult& tr;
    Eigen::Vector2d u;
    bool climb;       // unknowns (V_hat, gamma) instead of (V_hat, dH)
    double L;         // V_e^2/g: the height scale

    Eigen::Vector3d state(const Eigen::Vector2d& y) const {
        return climb ? Eigen::Vector3d(y(0), 0.0, y(1)) : Eigen::Vector3d(y(0), y(1) * L, 0.0);
    }
    bool feasible(const Eigen::Vector2d& y) const {
        if (!std::isfinite(y(0)) || !std::isfinite(y(1)) || y(0) <= -0.95) return false;
        if (climb) return std::abs(y(1)) < 1.5;
        return cond.atmosphere != AtmosphereModel::isa || isa_altitude_in_range(pressure_altitude_at(cond, y(1) * L));
    }
    // (dV/dt, V dgamma/dt)/g at the state: zero at an equilibrium.
    Eigen::Vector2d residual(const Eigen::Vector2d& y) const {
        const Eigen::Vector3d r = nonlinear_rates(ac, cond, tr, state(y), u);
        const double k = tr.speed_mps / cond.gravity_mps2;
        return {r(0) * k, r(2) * k};
    }
};

}  // namespace

Retrim nonlinear_retrim(const Aircraft& ac, const Condition& cond, const TrimResult& tr, const Eigen::Vector2d& u,
                        const Eigen::Vector3d& guess, RetrimKind kind) {
    Retrim out;
    const bool climb = kind == RetrimKind::climb;
    const RetrimProblem p{ac, cond, tr, u, climb, tr.speed_mps * tr.speed_mps / cond.gravity_mps2};
    out.climb = climb;
    Eigen::Vector2d y = climb ? Eigen::Vector2d(guess(0), guess(2)) : Eigen::Vector2d(guess(0), guess(1) / p.L);
    if (!p.feasible(y)) y.setZero();
    Eigen::Vector2d F = p.residual(y);
    out.iterations = damped_newton<2>(p, y, F, 1e-13, 60);
    out.residual = F.cwiseAbs().maxCoeff();
    out.state = p.state(y);
    if (climb) out.climb_rate_mps = tr.speed_mps * (1.0 + y(0)) * std::sin(y(1));
    out.status = retrim_status(out.residual);
    return out;
}

RetrimStatus retrim_status(double residual) {
    return residual <= 1e-11 ? RetrimStatus::ok : RetrimStatus::not_converged;
}

}  // namespace phugoid
