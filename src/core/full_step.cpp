#include "core/full_step.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace phugoid {
namespace {

// A unit null vector of M (M n = 0), from the smallest singular value.
Vector5d null_vector(const Matrix5d& M) {
    const Eigen::JacobiSVD<Matrix5d> svd(M, Eigen::ComputeFullV);
    return svd.matrixV().col(4);
}

}  // namespace

FullStepResponse full_step_response(const FullModel& model, const Quintic& q, const Vector5d& x0,
                                    const Eigen::Vector2d& u) {
    FullStepResponse s;
    s.x0 = x0;
    s.control = u;
    const Matrix5d A = model.A();
    const Vector5d BU = model.B() * u;
    s.singular = std::abs(q.c[4]) <= 1e-10 * std::pow(std::abs(q.c[3]), 1.25);
    if (!s.singular) {
        s.steady_state = A.fullPivLu().solve(-BU);
    } else {
        const Vector5d n = null_vector(A);
        const Vector5d w = null_vector(A.transpose());
        const double wn = w.dot(n);
        const double V = model.speed_mps;
        Vector5d unit;  // (dV/V_e, g dH/V^2, gamma, dalpha, q tau): components of one size
        unit << 1.0, model.gravity_mps2 / (V * V), 1.0, 1.0, model.tau;
        const Vector5d n_scaled = n.cwiseProduct(unit);
        for (int i = 0; i < 5; ++i)
            s.settles[static_cast<std::size_t>(i)] = std::abs(n_scaled(i)) <= 1e-9 * n_scaled.cwiseAbs().maxCoeff();
        s.rates = wn != 0.0 ? Vector5d(w.dot(BU) / wn * n) : Vector5d::Zero();
        for (int i = 0; i < 5; ++i)
            if (s.settles[static_cast<std::size_t>(i)]) s.rates(i) = 0.0;
        const Vector5d Xp = A.completeOrthogonalDecomposition().solve(s.rates - BU);
        s.steady_state = wn != 0.0 ? Vector5d(Xp + w.dot(x0 - Xp) / wn * n) : Xp;
        s.explanation = "the density does not change with height (rho_H = 0), so no new height restores the balance of "
                        "forces: the airplane settles at a new speed and angle of attack on a steady climb or descent, "
                        "dH/dt = V_e gamma";
        if (!s.steady_state.allFinite() || !s.rates.allFinite()) {
            s.steady_state.setZero();
            s.rates.setZero();
        }
    }
    s.transient = full_modal(A, x0 - s.steady_state, full_scaling(model));
    return s;
}

Vector5d evaluate(const FullStepResponse& s, double t) { return s.steady_state + s.rates * t + evaluate(s.transient, t); }

std::array<StepMetrics, 5> full_step_metrics(const FullStepResponse& s, double tau) {
    std::array<StepMetrics, 5> out{};
    const FullModal& m = s.transient;
    if (m.ill_conditioned) return out;  // no modal terms to bound the transient: no metrics, as in step.hpp
    for (std::size_t i = 0; i < 5; ++i) {
        if (!s.settles[i]) continue;
        const auto k = static_cast<Eigen::Index>(i);
        std::vector<EnvelopeTerm> terms;
        for (int j = 0; j < 5; ++j) terms.push_back({std::abs(m.shares(k, j)), m.eigenvalues(j).real()});
        out[i] = variable_metrics([&](double t) { return evaluate(m, t)(k); }, std::move(terms), s.steady_state(k),
                                  s.x0(k), tau);
    }
    return out;
}

FullStepRun full_step_run(const Case& c, const Analysis& an, const FullAnalysis& full, const FullStepRequest& req) {
    FullStepRun run;
    run.roots = full_grid_roots(full.modes);
    static_cast<HistoryGrid&>(run) = history_grid(run.roots, req.grid);
    const FullModel& model = *full.linearization.model;
    const Vector5d x0 = req.perturbation ? full_perturbation_state(c.perturbations[*req.perturbation], model.speed_mps)
                                         : Vector5d::Zero();
    run.response = full_step_response(model, full.characteristic, x0, req.control);
    // Scan step: the shortest oscillation period (the short period's), else the grid's reference time.
    double tau = reference_time(run.roots);
    for (const Mode* mode : {&full.modes.short_period, &full.modes.phugoid})
        if (mode->period_s) tau = std::min(tau, *mode->period_s);
    run.metrics = full_step_metrics(run.response, tau);
    bool all = true;
    double settling = 0.0;
    for (std::size_t i = 0; i < 5; ++i) {
        if (!run.response.settles[i]) continue;
        if (!run.metrics[i].settling_time_s) all = false;
        else settling = std::max(settling, *run.metrics[i].settling_time_s);
    }
    if (all) run.settling_time_s = settling;
    run.history.reserve(run.times.size());
    for (double t : run.times) run.history.push_back(evaluate(run.response, t));
    if (!run.times.empty() && run.times.front() == 0.0) run.history.front() = x0;
    run.tolerance = req.tolerance;
    if (!req.nonlinear) return run;
    run.nonlinear = full_simulate(*c.aircraft, *c.aircraft->pitch, *c.condition, *an.trim, x0, req.control, run.times,
                                  req.tolerance);
    const FullStepResponse& s = run.response;
    const bool climb = s.singular && !s.settles[1] && s.settles[0] && s.settles[2] && s.settles[3];
    if (s.singular && !climb) {
        run.retrim = FullRetrim{};
        run.retrim->message = "no equilibrium to re-trim to: " + s.explanation;
    } else {
        run.retrim = full_nonlinear_retrim(*c.aircraft, *c.aircraft->pitch, *c.condition, *an.trim, req.control,
                                           s.steady_state, climb ? RetrimKind::climb : RetrimKind::level);
    }
    return run;
}

}  // namespace phugoid
