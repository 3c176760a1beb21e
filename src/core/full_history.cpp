#include "core/full_history.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

namespace phugoid {

Vector5d full_scaling(const FullModel& model) {
    Vector5d s;
    s << 1.0, model.gravity_mps2 / (model.speed_mps * model.speed_mps), 1.0, 1.0, model.tau;
    return s;
}

FullModal full_modal(const Matrix5d& A, const Vector5d& x0, const Vector5d& scale) { return modal<5>(A, x0, scale); }

Roots full_grid_roots(const FullModes& modes) {
    Roots r;
    r.s1 = modes.height ? modes.height->eigenvalue : 0.0;
    const Mode& ph = modes.phugoid;
    if (ph.kind == ModeKind::oscillatory) {
        r.kind = RootsKind::oscillatory;
        r.a = ph.eigenvalues[0].real();
        r.b = std::abs(ph.eigenvalues[0].imag());
    } else {
        r.kind = RootsKind::real;
        r.s2 = std::max(ph.eigenvalues[0].real(), ph.eigenvalues[1].real());
        r.s3 = std::min(ph.eigenvalues[0].real(), ph.eigenvalues[1].real());
    }
    return r;
}

Vector5d full_perturbation_state(const Perturbation& p, double speed_mps) {
    const Eigen::Vector3d x = perturbation_state(p, speed_mps);
    Vector5d out;
    out << x(0), x(1), x(2), 0.0, 0.0;
    return out;
}

FullResponseRun full_response_run(const Case& c, const TrimResult& trim, const FullAnalysis& full,
                                  const FullResponseRequest& req) {
    FullResponseRun run;
    run.roots = full_grid_roots(full.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, req.grid, full.eigenvalues);
    const FullModel& model = *full.linearization.model;
    run.x0 = full_perturbation_state(c.perturbations[req.perturbation], model.speed_mps);
    run.response = full_modal(model.A(), run.x0, full_scaling(model));
    run.linear_stopped_s = sample_linear<5>(run.times, [&](double t) { return evaluate(run.response, t); },
                                            full_scaling(model), run.linear);
    if (!run.linear.empty() && run.times.front() == 0.0) run.linear.front() = run.x0;
    run.linear_peaks = peaks(run.linear, run.times);
    run.decay = decay_tables(run.roots);
    run.tolerance = req.tolerance;
    if (!req.nonlinear) return run;

    run.nonlinear = full_simulate(*c.aircraft, *c.aircraft->pitch, *c.condition, trim, run.x0,
                                  Eigen::Vector2d::Zero(), run.times, req.tolerance);
    const std::vector<Vector5d>& nl = run.nonlinear->states;
    run.nonlinear_peaks = peaks(nl, run.times);
    std::vector<Vector5d> difference(std::min(nl.size(), run.linear.size()));
    for (std::size_t k = 0; k < difference.size(); ++k) difference[k] = nl[k] - run.linear[k];
    run.max_difference = peaks(difference, run.times);
    return run;
}

}  // namespace phugoid
