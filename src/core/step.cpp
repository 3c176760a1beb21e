#include "core/step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "core/atmosphere.hpp"

namespace phugoid {
namespace {

// The terms of a transient variable: coefficient and real rate of each exponential, for the
// envelope sum |c_j| e^{r_j t} >= |x(t)|.
struct Term {
    double coefficient;
    double rate;
};

std::vector<Term> envelope_terms(const FreeResponse& fr, std::size_t i) {
    const VariableResponse& v = (*fr.variables)[i];
    const Roots& r = fr.roots;
    if (r.kind == RootsKind::oscillatory) return {{std::abs(v.A), r.s1}, {v.K.value_or(0.0), r.a}};
    return {{std::abs(v.A), r.s1}, {std::abs(v.A2.value_or(0.0)), r.s2}, {std::abs(v.A3.value_or(0.0)), r.s3}};
}

double envelope(const std::vector<Term>& terms, double t) {
    double e = 0.0;
    for (const Term& term : terms) e += term.coefficient * std::exp(term.rate * t);
    return e;
}

// The first t >= 0 where the decreasing envelope is at most `level` (bisection; every term decays).
double envelope_time(const std::vector<Term>& terms, double level) {
    if (envelope(terms, 0.0) <= level) return 0.0;
    double hi = 1.0;
    while (envelope(terms, hi) > level && hi < 1e12) hi *= 2.0;
    double lo = 0.0;
    for (int i = 0; i < 200 && hi - lo > 1e-9 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (envelope(terms, mid) > level ? lo : hi) = mid;
    }
    return hi;
}

double time_scale(const Roots& r) {
    if (r.kind == RootsKind::oscillatory && r.b > 0.0) return 2.0 * std::numbers::pi / r.b;
    const double fastest = std::max({std::abs(r.s1), std::abs(r.s2), std::abs(r.s3)});
    return fastest > 0.0 ? 2.0 * std::numbers::pi / fastest : 100.0;
}

// The maximum of f on [lo, hi] around an interior sample, by golden-section search.
template <typename F>
std::pair<double, double> refine_max(F f, double lo, double hi) {
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int i = 0; i < 80 && hi - lo > 1e-9 * (1.0 + hi); ++i) {
        if (f1 < f2) {
            lo = x1; x1 = x2; f1 = f2; x2 = lo + phi * (hi - lo); f2 = f(x2);
        } else {
            hi = x2; x2 = x1; f2 = f1; x1 = hi - phi * (hi - lo); f1 = f(x1);
        }
    }
    return f1 > f2 ? std::pair{x1, f1} : std::pair{x2, f2};
}

}  // namespace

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
    std::array<StepMetrics, 3> out{};
    if (!s.transient.variables) return out;
    const double tau = time_scale(s.transient.roots);
    for (std::size_t i = 0; i < 3; ++i) {
        StepMetrics& m = out[i];
        if (!s.settles[i]) continue;
        const auto k = static_cast<Eigen::Index>(i);
        auto e = [&](double t) { return evaluate(s.transient, t)(k); };
        const double change = s.steady_state(k) - s.x0(k);
        m.change = change;
        std::vector<Term> terms = envelope_terms(s.transient, i);
        const double size = std::max(std::abs(change), envelope(terms, 0.0));
        if (!(size > 0.0)) {
            m.reference = 0.0;
            m.settling_time_s = 0.0;
            if (change == 0.0) {
                m.peak_value = s.steady_state(k);
                m.peak_time_s = 0.0;
            }
            continue;
        }
        // A mode that does not decay and is present in this variable: it never settles.
        bool decays = true;
        std::erase_if(terms, [&](const Term& term) { return term.coefficient <= 1e-12 * size; });
        for (const Term& term : terms)
            if (!(term.rate < 0.0)) decays = false;

        const double scan_end = decays ? envelope_time(terms, 1e-6 * size) : 20.0 * tau;
        const double h = std::max(tau / 400.0, scan_end / 200000.0);
        const double sign = change > 0.0 ? 1.0 : change < 0.0 ? -1.0 : 0.0;
        // Objective: excursion beyond x_ss in the direction of the change, or |x - x_ss| for no change.
        auto objective = [&](double t) { return sign != 0.0 ? sign * e(t) : std::abs(e(t)); };
        double best_t = 0.0, best = objective(0.0);
        for (double t = h; t <= scan_end + 0.5 * h; t += h) {
            const double f = objective(t);
            if (f > best) {
                best = f;
                best_t = t;
            }
        }
        if (best_t > 0.0) std::tie(best_t, best) = refine_max(objective, best_t - h, best_t + h);
        if (sign != 0.0) {
            m.reference = std::abs(change);
            m.overshoot = std::max(0.0, best) / m.reference;
            if (best > 0.0) {
                m.peak_value = s.steady_state(k) + sign * best;
                m.peak_time_s = best_t;
            }
        } else {
            m.reference = best;
            m.peak_value = s.steady_state(k) + e(best_t);
            m.peak_time_s = best_t;
        }
        if (!decays) continue;
        const double band = settling_band * m.reference;
        const double t_env = envelope_time(terms, band);
        // Walk back from where the envelope guarantees the band to the last sample outside it.
        double t = t_env;
        while (t > 0.0 && std::abs(e(t)) <= band) t = std::max(0.0, t - h);
        if (std::abs(e(t)) <= band) {
            m.settling_time_s = 0.0;
            continue;
        }
        double lo = t, hi = std::min(t + h, t_env);
        for (int it = 0; it < 100 && hi - lo > 1e-9 * (1.0 + hi); ++it) {
            const double mid = 0.5 * (lo + hi);
            (std::abs(e(mid)) > band ? lo : hi) = mid;
        }
        m.settling_time_s = hi;
    }
    return out;
}

namespace {

struct RetrimProblem {
    const Aircraft& ac;
    const Condition& cond;
    const TrimResult& tr;
    Eigen::Vector2d u;
    bool climb;       // unknowns (V_hat, gamma) instead of (V_hat, dH)
    double L;         // V_e^2/g: the height scale

    Eigen::Vector3d state(const Eigen::Vector2d& y) const {
        return climb ? Eigen::Vector3d(y(0), 0.0, y(1)) : Eigen::Vector3d(y(0), y(1) * L, 0.0);
    }
    bool feasible(const Eigen::Vector2d& y) const {
        if (!std::isfinite(y(0)) || !std::isfinite(y(1)) || y(0) <= -0.95) return false;
        if (climb) return std::abs(y(1)) < 1.5;
        return cond.atmosphere != AtmosphereModel::isa || isa_altitude_in_range(pressure_altitude_at(cond, y(1) * L));
    }
    // (dV/dt, V dgamma/dt)/g at the state: zero at an equilibrium.
    Eigen::Vector2d residual(const Eigen::Vector2d& y) const {
        const Eigen::Vector3d r = nonlinear_rates(ac, cond, tr, state(y), u);
        const double k = tr.speed_mps / cond.gravity_mps2;
        return {r(0) * k, r(2) * k};
    }
};

}  // namespace

Retrim nonlinear_retrim(const Aircraft& ac, const Condition& cond, const TrimResult& tr, const Eigen::Vector2d& u,
                        const StepResponse& linear) {
    Retrim out;
    const bool climb = linear.singular && linear.settles[0] && linear.settles[2] && !linear.settles[1];
    if (linear.singular && !climb) {
        out.message = "no equilibrium to re-trim to: " + linear.explanation;
        return out;
    }
    const RetrimProblem p{ac, cond, tr, u, climb, tr.speed_mps * tr.speed_mps / cond.gravity_mps2};
    out.climb = climb;
    Eigen::Vector2d y = climb ? Eigen::Vector2d(linear.steady_state(0), linear.steady_state(2))
                              : Eigen::Vector2d(linear.steady_state(0), linear.steady_state(1) / p.L);
    if (!p.feasible(y)) y.setZero();
    Eigen::Vector2d F = p.residual(y);
    constexpr double tolerance = 1e-13;
    constexpr int max_iterations = 60;
    for (out.iterations = 0; out.iterations < max_iterations && F.cwiseAbs().maxCoeff() > tolerance; ++out.iterations) {
        Eigen::Matrix2d J;
        for (int j = 0; j < 2; ++j) {
            const double h = 1e-6 * (1.0 + std::abs(y(j)));
            Eigen::Vector2d yp = y, ym = y;
            yp(j) += h;
            ym(j) -= h;
            // Central differences; one-sided where a side leaves the feasible region.
            if (p.feasible(yp) && p.feasible(ym)) J.col(j) = (p.residual(yp) - p.residual(ym)) / (2.0 * h);
            else if (p.feasible(yp)) J.col(j) = (p.residual(yp) - F) / h;
            else J.col(j) = (F - p.residual(ym)) / h;
        }
        if (!(std::abs(J.determinant()) > 0.0)) break;
        const Eigen::Vector2d delta = J.partialPivLu().solve(-F);
        // Backtracking: halve the step until it stays feasible and reduces the residual.
        double lambda = 1.0;
        bool accepted = false;
        for (int k = 0; k < 40; ++k, lambda *= 0.5) {
            const Eigen::Vector2d trial = y + lambda * delta;
            if (!p.feasible(trial)) continue;
            const Eigen::Vector2d Ft = p.residual(trial);
            if (Ft.cwiseAbs().maxCoeff() < (1.0 - 1e-4 * lambda) * F.cwiseAbs().maxCoeff()) {
                y = trial;
                F = Ft;
                accepted = true;
                break;
            }
        }
        if (!accepted) break;
    }
    out.residual = F.cwiseAbs().maxCoeff();
    out.state = p.state(y);
    if (climb) out.climb_rate_mps = tr.speed_mps * (1.0 + y(0)) * std::sin(y(1));
    // Rounding can stall the last digits: 1e-11 of g is still an equilibrium to any use.
    if (out.residual <= 1e-11) {
        out.status = RetrimStatus::ok;
    } else {
        out.status = RetrimStatus::not_converged;
        char text[200];
        std::snprintf(text, sizeof text,
                      "the nonlinear re-trim did not converge (residual %.3g g after %d iterations): the step may "
                      "be too large for a nearby equilibrium to exist",
                      out.residual, out.iterations);
        out.message = text;
    }
    return out;
}

StepRun step_run(const Case& c, const Analysis& an, const StepRequest& req) {
    StepRun run;
    const LinearModel& model = *an.model;
    const Eigen::Vector3d x0 = req.perturbation ? perturbation_state(c.perturbations[*req.perturbation], model.speed_mps)
                                                : Eigen::Vector3d::Zero();
    run.response = step_response(model, an.roots, x0, req.control);
    run.metrics = step_metrics(run.response);
    bool all_settle = true;
    double settling = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!run.response.settles[i]) continue;
        if (!run.metrics[i].settling_time_s) all_settle = false;
        else settling = std::max(settling, *run.metrics[i].settling_time_s);
    }
    if (all_settle && run.response.transient.variables) run.settling_time_s = settling;
    run.default_grid = default_time_grid(an.roots);
    run.default_used = !req.grid.has_value();
    run.grid = req.grid.value_or(run.default_grid.grid);
    run.times = grid_times(run.grid);
    run.history.reserve(run.times.size());
    for (double t : run.times) run.history.push_back(evaluate(run.response, t));
    // X(0) = X0 by construction; the sum X_ss + transient(0) would differ from it by rounding.
    if (!run.times.empty() && run.times.front() == 0.0) run.history.front() = x0;
    if (!req.nonlinear) return run;
    IntegratorOptions integrator = req.integrator;
    if (!(integrator.motion_scale > 0.0)) {
        double scale = 0.0;
        for (const Eigen::Vector3d& x : run.history)
            scale = std::max(scale, scaled_size(x, model.speed_mps, model.gravity_mps2));
        integrator.motion_scale = scale;
    }
    run.nonlinear = simulate(*c.aircraft, *c.condition, *an.trim, x0, req.control, run.times, integrator);
    run.retrim = nonlinear_retrim(*c.aircraft, *c.condition, *an.trim, req.control, run.response);
    return run;
}

}  // namespace phugoid
