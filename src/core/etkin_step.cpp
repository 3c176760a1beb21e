#include "core/etkin_step.hpp"

#include <cmath>

#include "core/full_history.hpp"
#include "core/full_step.hpp"

namespace phugoid {

LinearSystem<4, 2> etkin_system(const StabilityDerivatives& d, const EtkinAnalysis& an) {
    return {an.A_alpha, an.B_alpha, etkin_scaling(d)};
}

EtkinStepResponse etkin_step_response(const StabilityDerivatives& d, const EtkinAnalysis& an, const Vector4d& x0,
                                      const Eigen::Vector2d& control) {
    const bool singular =
        std::abs(an.characteristic[3]) <= 1e-10 * std::pow(std::abs(an.characteristic[2]), 4.0 / 3.0);
    EtkinStepResponse s = linear_step(etkin_system(d, an), control, x0, singular);
    if (s.singular) s.why_singular = NoEquilibrium::singular_to_rounding;
    return s;
}

EtkinStepRun etkin_step_run(const StabilityDerivatives& d, const EtkinAnalysis& an, const EtkinStepRequest& req) {
    EtkinStepRun run;
    run.roots = full_grid_roots(an.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, req.grid, an.eigenvalues);
    run.system = etkin_system(d, an);
    run.response = etkin_step_response(d, an, req.x0, req.control);
    run.metrics = linear_step_metrics(run.response, step_scan_time(an.modes, run.roots));
    run.settling_time_s = overall_settling_time(run.response.settles, run.metrics);
    run.linear_stopped_s = sample_linear<4>(run.times, [&](double t) { return evaluate(run.response, t); },
                                            run.system.scale, run.history);
    if (!run.history.empty() && run.times.front() == 0.0) run.history.front() = req.x0;
    return run;
}

}  // namespace phugoid
