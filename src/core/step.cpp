#include "core/step.hpp"

#include <cmath>
#include <cstddef>

#include <Eigen/Dense>

#include "core/linear_system.hpp"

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
    const LinearSystem<3, 2> system{A, *model.B(), cg_scaling(model)};
    const Equilibrium<3> e = step_equilibrium(system, u, x0, is_singular(characteristic(model)));
    s.singular = e.singular;
    s.steady_state = e.steady_state;
    s.rates = e.rates;
    s.settles = e.settles;
    if (s.singular)
        s.why_singular = model.Gamma_H == 0.0 && model.U_H == 0.0 ? NoEquilibrium::constant_density
                                                                  : NoEquilibrium::drift_along_equilibria;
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
        return Retrim{};  // no_equilibrium: linear.why_singular says why
    }
    return nonlinear_retrim(ac, cond, tr, u, linear.steady_state, climb ? RetrimKind::climb : RetrimKind::level);
}

StepRun step_run(const Case& c, const CgLinear& cg, const StepRequest& req) {
    StepRun run;
    static_cast<HistoryGrid&>(run) = history_grid(cg.roots, req.grid);
    const LinearModel& model = cg.model;
    const Eigen::Vector3d x0 = req.perturbation ? perturbation_state(c.perturbations[*req.perturbation], model.speed_mps)
                                                : Eigen::Vector3d::Zero();
    run.response = step_response(model, cg.roots, x0, req.control);
    run.metrics = step_metrics(run.response);
    run.settling_time_s = settling_time(run.response.transient, run.metrics, run.response.settles);
    run.linear_stopped_s = sample_linear<3>(run.times, [&](double t) { return evaluate(run.response, t); },
                                            cg_scaling(model), run.history);
    // X(0) = X0 by construction; the sum X_ss + transient(0) would differ from it by rounding.
    if (!run.history.empty() && run.times.front() == 0.0) run.history.front() = x0;
    if (!req.nonlinear) return run;
    run.nonlinear = nonlinear_history(c, cg, x0, req.control, run.times, run.history, req.integrator);
    run.retrim = nonlinear_retrim(*c.aircraft, *c.condition, *cg.trim, req.control, run.response);
    return run;
}

}  // namespace phugoid
