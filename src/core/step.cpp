#include "core/step.hpp"

#include <cmath>
#include <cstddef>

#include <Eigen/Dense>

namespace phugoid {

bool is_singular(const Characteristic& c) {
    return std::abs(c.A3) <= 1e-10 * (std::pow(std::abs(c.A2), 1.5) + std::pow(std::abs(c.A1), 3.0));
}

StepResponse step_response(const LinearModel& model, const Roots& roots, const Eigen::Vector3d& x0,
                           const Eigen::Vector2d& u) {
    StepResponse s;
    s.x0 = x0;
    s.control = u;
    const Eigen::Matrix3d A = model.A();
    const Eigen::Vector3d BU = *model.B() * u;
    s.singular = is_singular(characteristic(model));
    if (!s.singular) {
        s.steady_state = A.fullPivLu().solve(-BU);
    } else {
        // Right and left null vectors of A (A n = 0, w^T A = 0): the mode of the root s1 = 0.
        const Eigen::Vector3d n = eigenvector(A, 0.0).real();
        const Eigen::Vector3d w = eigenvector(A.transpose(), 0.0).real();
        const double wn = w.dot(n);
        // Scale (dV/V_e, g dH/V^2, gamma) to compare components of different units.
        const Eigen::Vector3d unit(1.0, model.gravity_mps2 / (model.speed_mps * model.speed_mps), 1.0);
        const Eigen::Vector3d n_scaled = n.cwiseProduct(unit);
        for (int i = 0; i < 3; ++i)
            s.settles[static_cast<std::size_t>(i)] = std::abs(n_scaled(i)) <= 1e-9 * n_scaled.cwiseAbs().maxCoeff();
        s.rates = (wn != 0.0) ? Eigen::Vector3d(w.dot(BU) / wn * n) : Eigen::Vector3d::Zero();
        for (int i = 0; i < 3; ++i)
            if (s.settles[static_cast<std::size_t>(i)]) s.rates(i) = 0.0;
        // A X_p = v - B U is consistent (w^T (v - B U) = 0); then remove the zero mode of X0 - X_p.
        const Eigen::Vector3d Xp = A.completeOrthogonalDecomposition().solve(s.rates - BU);
        s.steady_state = (wn != 0.0) ? Eigen::Vector3d(Xp + w.dot(x0 - Xp) / wn * n) : Xp;
        const bool constant_density = model.Gamma_H == 0.0 && model.U_H == 0.0;
        s.explanation =
            constant_density
                ? "the density does not change with height (rho_H = 0), so no new height restores the balance "
                  "of forces: the airplane settles at a new speed on a steady climb or descent, dH/dt = V_e gamma"
                : "A3 = 0 (n_V = 2 n_rho, as for a rocket or a ramjet): thrust and drag change alike along the "
                  "level-flight equilibria, so none of them is picked out and the state drifts along them at "
                  "constant rates";
        for (int i = 0; i < 3; ++i)
            if (!std::isfinite(s.steady_state(i)) || !std::isfinite(s.rates(i))) {
                s.steady_state.setZero();
                s.rates.setZero();
            }
    }
    s.transient = free_response(A, roots, x0 - s.steady_state);
    return s;
}

Eigen::Vector3d evaluate(const StepResponse& s, double t) {
    return s.steady_state + s.rates * t + evaluate(s.transient, t);
}

std::array<StepMetrics, 3> step_metrics(const StepResponse& s) {
    return step_metrics(s.transient, s.steady_state, s.x0, s.settles);
}

Retrim nonlinear_retrim(const Aircraft& ac, const Condition& cond, const TrimResult& tr, const Eigen::Vector2d& u,
                        const StepResponse& linear) {
    const bool climb = linear.singular && linear.settles[0] && linear.settles[2] && !linear.settles[1];
    if (linear.singular && !climb) {
        Retrim none;
        none.message = "no equilibrium to re-trim to: " + linear.explanation;
        return none;
    }
    return nonlinear_retrim(ac, cond, tr, u, linear.steady_state, climb ? RetrimKind::climb : RetrimKind::level);
}

StepRun step_run(const Case& c, const Analysis& an, const StepRequest& req) {
    StepRun run;
    static_cast<HistoryGrid&>(run) = history_grid(an.roots, req.grid);
    const LinearModel& model = *an.model;
    const Eigen::Vector3d x0 = req.perturbation ? perturbation_state(c.perturbations[*req.perturbation], model.speed_mps)
                                                : Eigen::Vector3d::Zero();
    run.response = step_response(model, an.roots, x0, req.control);
    run.metrics = step_metrics(run.response);
    run.settling_time_s = settling_time(run.response.transient, run.metrics, run.response.settles);
    run.history.reserve(run.times.size());
    for (double t : run.times) run.history.push_back(evaluate(run.response, t));
    // X(0) = X0 by construction; the sum X_ss + transient(0) would differ from it by rounding.
    if (!run.times.empty() && run.times.front() == 0.0) run.history.front() = x0;
    if (!req.nonlinear) return run;
    run.nonlinear = nonlinear_history(c, an, x0, req.control, run.times, run.history, req.integrator);
    run.retrim = nonlinear_retrim(*c.aircraft, *c.condition, *an.trim, req.control, run.response);
    return run;
}

}  // namespace phugoid
