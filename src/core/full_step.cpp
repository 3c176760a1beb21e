#include "core/full_step.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/linear_system.hpp"

namespace phugoid {
FullStepResponse full_step_response(const FullModel& model, const Quintic& q, const Vector5d& x0,
                                    const Eigen::Vector2d& u) {
    const LinearSystem<5, 2> system{model.A(), model.B(), full_scaling(model)};
    FullStepResponse s =
        linear_step(system, u, x0, std::abs(q.c[4]) <= 1e-10 * std::pow(std::abs(q.c[3]), 1.25));
    if (s.singular) {
        switch (neutral_height(model, q)) {
            case NeutralHeight::constant_density: s.why_singular = NoEquilibrium::constant_density; break;
            case NeutralHeight::no_pitch_stiffness: s.why_singular = NoEquilibrium::no_pitch_stiffness; break;
            case NeutralHeight::force_balance: s.why_singular = NoEquilibrium::drift_along_equilibria; break;
            case NeutralHeight::none: s.why_singular = NoEquilibrium::singular_to_rounding; break;
        }
    }
    return s;
}

std::array<StepMetrics, 5> full_step_metrics(const FullStepResponse& s, double tau) { return linear_step_metrics(s, tau); }

double step_scan_time(const FullModes& modes, const Roots& roots) {
    double tau = reference_time(roots);
    for (const Mode* mode : {&modes.short_period, &modes.phugoid})
        if (mode->period_s) tau = std::min(tau, *mode->period_s);
    return tau;
}

FullStepRun full_step_run(const Case& c, const TrimResult& trim, const FullAnalysis& full, const FullStepRequest& req) {
    FullStepRun run;
    run.roots = full_grid_roots(full.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, req.grid, full.eigenvalues);
    const FullModel& model = *full.linearization.model;
    const Vector5d x0 = req.perturbation ? full_perturbation_state(c.perturbations[*req.perturbation], model.speed_mps)
                                         : Vector5d::Zero();
    run.response = full_step_response(model, full.characteristic, x0, req.control);
    run.metrics = full_step_metrics(run.response, step_scan_time(full.modes, run.roots));
    run.settling_time_s = overall_settling_time(run.response.settles, run.metrics);
    run.linear_stopped_s = sample_linear<5>(run.times, [&](double t) { return evaluate(run.response, t); },
                                            full_scaling(model), run.history);
    if (!run.history.empty() && run.times.front() == 0.0) run.history.front() = x0;
    run.tolerance = req.tolerance;
    if (!req.nonlinear) return run;
    run.nonlinear = full_simulate(*c.aircraft, *c.aircraft->pitch, *c.condition, trim, x0, req.control, run.times,
                                  req.tolerance);
    const FullStepResponse& s = run.response;
    const bool climb = s.singular && !s.settles[1] && s.settles[0] && s.settles[2] && s.settles[3];
    if (s.singular && !climb) {
        run.retrim = FullRetrim{};  // no_equilibrium: s.why_singular says why
    } else {
        run.retrim = full_nonlinear_retrim(*c.aircraft, *c.aircraft->pitch, *c.condition, trim, req.control,
                                           s.steady_state, climb ? RetrimKind::climb : RetrimKind::level);
    }
    return run;
}

}  // namespace phugoid
