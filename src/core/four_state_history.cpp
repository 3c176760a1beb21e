#include "core/four_state_history.hpp"

#include "core/full_history.hpp"

namespace phugoid {

std::optional<Vector4d> four_state_perturbation(const Perturbation& p, double speed_mps) {
    if (p.dH_m != 0.0) return std::nullopt;
    const double dV = p.dV_hat ? *p.dV_hat * speed_mps : p.dV_mps.value_or(0.0);
    return Vector4d(dV, 0.0, 0.0, p.gamma_rad);
}

FourStateResponseRun four_state_response_run(const FourStateForm& form, const Vector4d& x0,
                                             const std::optional<TimeGrid>& grid) {
    FourStateResponseRun run;
    run.roots = full_grid_roots(form.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, grid, form.eigenvalues);
    run.x0 = x0;
    const Vector4d& scale = form.system.scale;
    run.response = modal<4>(form.system.A, x0, scale);
    run.linear_stopped_s =
        sample_linear<4>(run.times, [&](double t) { return evaluate(run.response, t); }, scale, run.linear);
    if (!run.linear.empty() && run.times.front() == 0.0) run.linear.front() = x0;
    run.linear_peaks = peaks(run.linear, run.times);
    return run;
}

}  // namespace phugoid
