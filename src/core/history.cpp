#include "core/history.hpp"

#include <algorithm>
#include <cmath>

#include "core/linear_system.hpp"

namespace phugoid {

Eigen::Vector3d evaluate_aperiodic(const FreeResponse& fr, double t) {
    Eigen::Vector3d x;
    const double e = std::exp(fr.roots.s1 * t);
    for (int i = 0; i < 3; ++i) x(i) = (*fr.variables)[static_cast<std::size_t>(i)].A * e;
    return x;
}

Eigen::Vector3d evaluate_oscillatory(const FreeResponse& fr, double t) {
    Eigen::Vector3d x;
    const Roots& r = fr.roots;
    for (int i = 0; i < 3; ++i) {
        const VariableResponse& v = (*fr.variables)[static_cast<std::size_t>(i)];
        if (r.kind == RootsKind::oscillatory)
            x(i) = std::exp(r.a * t) * (*v.B * std::cos(r.b * t) + *v.C * std::sin(r.b * t));
        else
            x(i) = *v.A2 * std::exp(r.s2 * t) + *v.A3 * std::exp(r.s3 * t);
    }
    return x;
}

LinearHistory linear_history(const FreeResponse& fr, const std::vector<double>& times, const Eigen::Vector3d& scale) {
    LinearHistory h;
    // The total by evaluate() (the matrix exponential where the modal coefficients are absent or
    // ill-conditioned); the shares only from well-conditioned coefficients, as far as the total goes.
    h.stopped_s = sample_linear<3>(times, [&](double t) { return evaluate(fr, t); }, scale, h.total);
    if (!fr.variables || fr.ill_conditioned) return h;
    h.aperiodic.reserve(h.total.size());
    h.oscillatory.reserve(h.total.size());
    for (std::size_t k = 0; k < h.total.size(); ++k) {
        h.aperiodic.push_back(evaluate_aperiodic(fr, times[k]));
        h.oscillatory.push_back(evaluate_oscillatory(fr, times[k]));
    }
    return h;
}

DecayTables decay_tables(const Roots& r) {
    DecayTables d;
    for (double minutes : {1.0, 2.0, 3.0, 4.0, 10.0, 20.0})
        d.aperiodic.push_back({60.0 * minutes, 0.0, std::exp(r.s1 * 60.0 * minutes)});
    if (r.kind == RootsKind::oscillatory && r.b > 0.0) {
        const double T = reference_time(r);
        for (double n : {1.0, 2.0, 3.0, 5.0}) d.phugoid.push_back({n * T, n, std::exp(r.a * n * T)});
    }
    return d;
}

Simulation nonlinear_history(const Case& c, const CgLinear& cg, const Eigen::Vector3d& x0, const Eigen::Vector2d& control,
                             const std::vector<double>& times, const std::vector<Eigen::Vector3d>& linear,
                             IntegratorOptions options) {
    const LinearModel& model = cg.model;
    if (!(options.motion_scale > 0.0)) {
        double scale = 0.0;
        for (const Eigen::Vector3d& x : linear) scale = std::max(scale, scaled_size(x, model.speed_mps, model.gravity_mps2));
        options.motion_scale = scale;
    }
    return simulate(*c.aircraft, *c.condition, *cg.trim, x0, control, times, options);
}

ResponseRun response_run(const Case& c, const CgLinear& cg, const ResponseRequest& req) {
    ResponseRun run;
    static_cast<HistoryGrid&>(run) = history_grid(cg.roots, req.grid);
    const LinearModel& model = cg.model;
    run.x0 = perturbation_state(c.perturbations[req.perturbation], model.speed_mps);
    run.response = free_response(model.A(), cg.roots, run.x0);
    run.linear = linear_history(run.response, run.times, cg_scaling(model));
    run.linear_stopped_s = run.linear.stopped_s;
    run.linear_peaks = peaks(run.linear.total, run.times);
    run.decay = decay_tables(cg.roots);
    if (!req.nonlinear) return run;

    run.nonlinear = nonlinear_history(c, cg, run.x0, Eigen::Vector2d::Zero(), run.times, run.linear.total, req.integrator);
    const std::vector<Eigen::Vector3d>& nl = run.nonlinear->states;
    run.nonlinear_peaks = peaks(nl, run.times);
    std::vector<Eigen::Vector3d> difference(std::min(nl.size(), run.linear.total.size()));
    for (std::size_t k = 0; k < difference.size(); ++k) difference[k] = nl[k] - run.linear.total[k];
    run.max_difference = peaks(difference, run.times);
    return run;
}

}  // namespace phugoid
