#include "core/settling.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <tuple>
#include <utility>
#include <vector>

#include "core/time_grid.hpp"

namespace phugoid {
namespace {

using Term = EnvelopeTerm;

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

StepMetrics variable_metrics(const std::function<double(double)>& e, std::vector<EnvelopeTerm> terms, double steady_state,
                             double x0, double tau) {
    StepMetrics m;
    const double change = steady_state - x0;
    m.change = change;
    const double size = std::max(std::abs(change), envelope(terms, 0.0));
    if (!(size > 0.0)) {
        m.reference = 0.0;
        m.settling_time_s = 0.0;
        if (change == 0.0) {
            m.peak_value = steady_state;
            m.peak_time_s = 0.0;
        }
        return m;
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
            m.peak_value = steady_state + sign * best;
            m.peak_time_s = best_t;
        }
    } else {
        m.reference = best;
        m.peak_value = steady_state + e(best_t);
        m.peak_time_s = best_t;
    }
    if (!decays) return m;
    const double band = settling_band * m.reference;
    const double t_env = envelope_time(terms, band);
    // Walk back from where the envelope guarantees the band to the last sample outside it.
    double t = t_env;
    while (t > 0.0 && std::abs(e(t)) <= band) t = std::max(0.0, t - h);
    if (std::abs(e(t)) <= band) {
        m.settling_time_s = 0.0;
        return m;
    }
    double lo = t, hi = std::min(t + h, t_env);
    for (int it = 0; it < 100 && hi - lo > 1e-9 * (1.0 + hi); ++it) {
        const double mid = 0.5 * (lo + hi);
        (std::abs(e(mid)) > band ? lo : hi) = mid;
    }
    m.settling_time_s = hi;
    return m;
}

std::array<StepMetrics, 3> step_metrics(const FreeResponse& transient, const Eigen::Vector3d& steady_state,
                                        const Eigen::Vector3d& x0, const std::array<bool, 3>& settles) {
    std::array<StepMetrics, 3> out{};
    if (!transient.variables) return out;
    const double tau = reference_time(transient.roots);
    for (std::size_t i = 0; i < 3; ++i) {
        if (!settles[i]) continue;
        const auto k = static_cast<Eigen::Index>(i);
        out[i] = variable_metrics([&](double t) { return evaluate(transient, t)(k); }, envelope_terms(transient, i),
                                  steady_state(k), x0(k), tau);
    }
    return out;
}

std::optional<double> settling_time(const FreeResponse& transient, const std::array<StepMetrics, 3>& metrics,
                                    const std::array<bool, 3>& settles) {
    bool all_settle = true;
    double settling = 0.0;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!settles[i]) continue;
        if (!metrics[i].settling_time_s) all_settle = false;
        else settling = std::max(settling, *metrics[i].settling_time_s);
    }
    if (all_settle && transient.variables) return settling;
    return std::nullopt;
}

}  // namespace phugoid
