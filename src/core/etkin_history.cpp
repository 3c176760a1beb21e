#include "core/etkin_history.hpp"

#include <cmath>

#include "core/full_history.hpp"

namespace phugoid {

std::optional<Vector4d> etkin_perturbation_state(const Perturbation& p, double u0) {
    if (p.dH_m != 0.0) return std::nullopt;
    const double du = p.dV_hat ? *p.dV_hat * u0 : p.dV_mps.value_or(0.0);
    return Vector4d(du, 0.0, 0.0, p.gamma_rad);
}

Vector4d etkin_scaling(const StabilityDerivatives& d) {
    return Vector4d(1.0 / d.speed_mps, 1.0, d.chord_m / (2.0 * d.speed_mps), 1.0);
}

EtkinResponseRun etkin_response_run(const StabilityDerivatives& d, const EtkinAnalysis& an, const Vector4d& x0,
                                    const std::optional<TimeGrid>& grid) {
    EtkinResponseRun run;
    run.roots = full_grid_roots(an.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, grid, an.eigenvalues);
    run.x0 = x0;
    const Vector4d scale = etkin_scaling(d);
    run.response = modal<4>(an.A_alpha, x0, scale);
    run.linear_stopped_s =
        sample_linear<4>(run.times, [&](double t) { return evaluate(run.response, t); }, scale, run.linear);
    if (!run.linear.empty() && run.times.front() == 0.0) run.linear.front() = x0;
    run.linear_peaks = peaks(run.linear, run.times);
    return run;
}

}  // namespace phugoid
