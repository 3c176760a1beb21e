#include "core/four_state_step.hpp"

#include <cmath>

#include "core/full_history.hpp"
#include "core/full_step.hpp"

namespace phugoid {

FourStateStep four_state_step(const FourStateForm& form, const Vector4d& x0, const Eigen::Vector2d& control) {
    const std::array<double, 4>& c = form.characteristic;
    const bool singular = std::abs(c[3]) <= 1e-10 * std::pow(std::abs(c[2]), 4.0 / 3.0);
    FourStateStep s = linear_step(form.system, control, x0, singular);
    if (s.singular) s.why_singular = NoEquilibrium::singular_to_rounding;
    return s;
}

FourStateStepRun four_state_step_run(const FourStateForm& form, const FourStateStepRequest& req) {
    FourStateStepRun run;
    run.roots = full_grid_roots(form.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, req.grid, form.eigenvalues);
    run.response = four_state_step(form, req.x0, req.control);
    run.metrics = linear_step_metrics(run.response, step_scan_time(form.modes, run.roots));
    run.settling_time_s = overall_settling_time(run.response.settles, run.metrics);
    run.linear_stopped_s = sample_linear<4>(run.times, [&](double t) { return evaluate(run.response, t); },
                                            form.system.scale, run.history);
    if (!run.history.empty() && run.times.front() == 0.0) run.history.front() = req.x0;
    return run;
}

}  // namespace phugoid
