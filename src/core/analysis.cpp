#include "core/analysis.hpp"

#include <cmath>
#include <memory>
#include <new>
#include <optional>
#include <type_traits>

namespace phugoid {
namespace {

// `target = f()` builds f's result in a temporary and then copies it, reading back 16 bytes at a
// time what f has just stored 8 at a time: a store-forwarding stall at each copy. rebuild() builds
// the result in the target itself instead (copy elision: a trivially destructible T is simply
// replaced; an optional through emplace(), whose conversion from Result GCC and Clang elide).
// rebuild(): 1.05x on bench-sweep's 10^6-point CG sweep, --threads 1 (tests/benchmarks/README.md).
template <class T, class F>
void rebuild(T& target, F&& f) {
    static_assert(std::is_trivially_destructible_v<T>);
    ::new (static_cast<void*>(std::addressof(target))) T(f());
}
template <class T, class F>
void rebuild(std::optional<T>& target, F&& f) {
    struct Result {
        F& make;
        operator T() const { return make(); }
    };
    target.emplace(Result{f});
}

// The characteristic, roots, mode characteristics and approximations of an.model.
void summarize_model(Analysis& an, const std::optional<PhysicalParameters>& physical) {
    const LinearModel& model = *an.model;
    rebuild(an.characteristic, [&] { return characteristic(model); });
    rebuild(an.roots, [&] { return solve_characteristic(an.characteristic); });
    rebuild(an.modes, [&] { return characterize(an.roots); });
    approximate(model, an.characteristic, an.roots, an.modes, physical, an.approximations);
}

}  // namespace

void analyze_summary(const Case& c, Analysis& an) { analyze_summary(c, an, nullptr); }

void analyze_summary(const Case& c, Analysis& an, const AtmosphereState* atmosphere, FullParts full_parts) {
    // Every member is assigned or reset, once (a sweep calls this a million times).
    an.name = c.name;
    an.status = AnalysisStatus::ok;
    if (an.shapes.phugoid || an.shapes.aperiodic.H_over_V || an.shapes.aperiodic.H_over_gamma ||
        an.shapes.aperiodic.V_over_gamma)
        an.shapes = {};
    an.responses.clear();
    an.full_model_case = c.stability_derivatives.has_value() || c.dimensional_derivatives.has_value() ||
                         (c.aircraft && c.aircraft->pitch);
    an.flying_qualities.reset();
    if (!c.stability_derivatives) an.etkin.reset();
    if (!c.dimensional_derivatives) an.dimensional.reset();
    if (c.linear_model || c.stability_derivatives || c.dimensional_derivatives) an.full.reset();
    // The derivative forms have no trim and no CG model: none of the CG chain's parts.
    const auto clear_cg_chain = [&an] {
        an.atmosphere.reset();
        an.trim.reset();
        an.engine.reset();
        an.model.reset();
        an.characteristic = {};
        an.roots = {};
        an.modes = {};
        an.approximations = {};
    };
    if (c.dimensional_derivatives) {
        clear_cg_chain();
        an.dimensional = dimensional_analysis(*c.dimensional_derivatives);
        if (an.dimensional->ok() && (full_parts & full_part_longitudinal_fq))
            an.flying_qualities = longitudinal_flying_qualities(
                dimensional_quantities(*an.dimensional, *c.dimensional_derivatives), c.flying_qualities);
        return;
    }
    if (c.stability_derivatives) {
        clear_cg_chain();
        an.etkin = etkin_analysis(*c.stability_derivatives);
        if (an.etkin->ok() && (full_parts & full_part_longitudinal_fq))
            an.flying_qualities = longitudinal_flying_qualities(
                etkin_quantities(*an.etkin, c.stability_derivatives->gravity_mps2), c.flying_qualities);
        return;
    }
    if (c.linear_model) {
        an.atmosphere.reset();
        an.trim.reset();
        an.engine.reset();
        an.model = linear_model_from_input(*c.linear_model);
        summarize_model(an, std::nullopt);
        return;
    }
    const Aircraft& ac = *c.aircraft;
    const Condition& cond = *c.condition;
    an.engine = ac.engine;
    an.atmosphere = atmosphere != nullptr ? *atmosphere : atmosphere_at(cond);
    rebuild(an.trim, [&] { return trim(ac, *an.atmosphere, condition_speed(cond, *an.atmosphere), cond.gravity_mps2); });
    if (an.trim->status != TrimStatus::ok) {
        an.status = AnalysisStatus::no_trim;
        an.model.reset();
        an.characteristic = {};
        an.roots = {};
        an.modes = {};
        an.approximations = {};
        an.full.reset();
        return;
    }
    rebuild(an.model, [&] { return linearize(ac, *an.atmosphere, *an.trim, cond.gravity_mps2); });
    const PhysicalParameters physical{an.trim->speed_mps, cond.gravity_mps2, an.atmosphere->rho_H_per_m,
                                      an.trim->E_prime, ac.engine.n_V, ac.engine.n_rho};
    summarize_model(an, physical);
    // An absurd but finite input (a mass of 1e-300 kg) can overflow the cubic's coefficients: report
    // it as no trim rather than print NaN roots.
    const Roots& r = an.roots;
    if (!(std::isfinite(an.characteristic.A1) && std::isfinite(an.characteristic.A2) &&
          std::isfinite(an.characteristic.A3) && std::isfinite(r.s1) && std::isfinite(r.a) && std::isfinite(r.b) &&
          std::isfinite(r.s2) && std::isfinite(r.s3))) {
        an.model.reset();
        an.status = AnalysisStatus::overflow;
        an.full.reset();
        return;
    }
    if (!ac.pitch) {
        an.full.reset();
        return;
    }
    if (!an.full) an.full.emplace();
    full_analysis(ac, *ac.pitch, cond, *an.atmosphere, *an.trim, *an.full, full_parts);
    const FullAnalysis& f = *an.full;
    if (f.ok() && (full_parts & full_part_longitudinal_fq)) {
        const std::optional<Mode> qs = f.quasi_static ? std::optional<Mode>(f.quasi_static->model.phugoid) : std::nullopt;
        an.flying_qualities = longitudinal_flying_qualities(
            full_model_quantities(*f.linearization.model, f.modes, qs, ac.pitch->Cm_delta.has_value()),
            c.flying_qualities, cond.altitude_m);
    }
}

Analysis analyze(const Case& c) {
    Analysis an;
    analyze_summary(c, an);
    if (c.aircraft && c.condition && an.atmosphere)
        an.trim_limits = trim_limits(*c.aircraft, *an.atmosphere, c.condition->gravity_mps2);
    if (!an.ok()) return an;
    const Eigen::Matrix3d A = an.model->A();
    an.shapes = mode_shapes(A, an.roots);
    for (const Perturbation& p : c.perturbations)
        an.responses.push_back(free_response(A, an.roots, perturbation_state(p, an.model->speed_mps)));
    return an;
}

}  // namespace phugoid
