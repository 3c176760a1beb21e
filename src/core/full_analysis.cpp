#include "core/full_analysis.hpp"

#include <algorithm>
#include <cmath>


namespace phugoid {

void full_analysis(const Aircraft& ac, const PitchData& p, const Condition& cond, const AtmosphereState& atm,
                   const TrimResult& tr, FullAnalysis& out, FullParts parts) {
    out.trim = full_trim(ac, p, cond, atm, tr);
    out.linearization = full_linearize(ac, p, cond, atm, tr);
    if (!out.ok()) return;
    const FullModel& f = *out.linearization.model;
    out.characteristic = characteristic(f);
    bool finite = std::all_of(out.characteristic.c.begin(), out.characteristic.c.end(),
                              [](double x) { return std::isfinite(x); });
    if (finite) out.eigenvalues = quintic_roots(out.characteristic);
    for (const Complex& r : out.eigenvalues) finite = finite && std::isfinite(r.real()) && std::isfinite(r.imag());
    if (!finite) {
        out.linearization.status = FullModelStatus::not_finite;
        return;
    }
    out.modes = classify_modes(out.eigenvalues);
    if (parts & full_part_comparison) parts |= full_part_all;
    if (parts & full_part_cg_flying_qualities) parts |= full_part_cg;
    const auto asked = [parts](FullPart part) { return (parts & part) != 0; };
    // Empties what an earlier call set and this one does not (once: a sweep asks the same each time).
    const auto stale = [&out, parts](FullPart part) { return (out.parts & part) != 0 && (parts & part) == 0; };
    if (stale(full_part_cg)) {
        out.cg_linear = {};
        out.cg = {};
    }
    if (stale(full_part_lanchester)) out.lanchester = {};
    if (stale(full_part_phillips)) out.phillips = {};
    if (stale(full_part_comparison)) out.comparison = {};
    if (stale(full_part_flying_qualities)) out.flying_qualities = {};
    if (stale(full_part_cg_flying_qualities)) out.cg_flying_qualities = {};
    out.parts = parts;

    out.quasi_static = asked(full_part_quasi_static) ? quasi_static(f, p) : std::nullopt;
    out.quasi_static_1 = asked(full_part_quasi_static_1) ? quasi_static_1(f) : std::nullopt;
    if (asked(full_part_cg)) {
        out.cg_linear = linearize(ac, atm, tr, cond.gravity_mps2);
        out.cg = cubic_phugoid(out.cg_linear);
    }
    if (asked(full_part_lanchester)) out.lanchester = lanchester(tr.speed_mps, cond.gravity_mps2, tr.CL, tr.CD);
    if (asked(full_part_phillips)) out.phillips = phillips(ac, p, atm, tr, cond.gravity_mps2);
    if (asked(full_part_comparison)) {
        FullComparison& cmp = out.comparison;
        const std::optional<double> s_h =
            out.modes.height ? std::optional(out.modes.height->eigenvalue) : std::nullopt;
        cmp.full = comparison_row(out.modes.phugoid, s_h);
        const CubicPhugoid* qs = out.quasi_static ? &out.quasi_static->model : nullptr;
        cmp.quasi_static = qs != nullptr ? comparison_row(qs->phugoid, qs->height.eigenvalue) : ComparisonRow{};
        cmp.quasi_static_1 = out.quasi_static_1
                                 ? comparison_row(out.quasi_static_1->phugoid, out.quasi_static_1->height.eigenvalue)
                                 : ComparisonRow{};
        cmp.cg = comparison_row(out.cg.phugoid, out.cg.height.eigenvalue);
        cmp.lanchester = comparison_row(out.lanchester);
        cmp.phillips = comparison_row(out.phillips);
        for (ComparisonRow* row : {&cmp.quasi_static, &cmp.quasi_static_1, &cmp.cg, &cmp.lanchester, &cmp.phillips})
            compare_with(*row, cmp.full);
    }
    if (asked(full_part_flying_qualities)) out.flying_qualities = phugoid_flying_qualities(out.modes.phugoid);
    if (asked(full_part_cg_flying_qualities)) out.cg_flying_qualities = phugoid_flying_qualities(out.cg.phugoid);
}

FullAnalysis full_analysis(const Aircraft& ac, const PitchData& p, const Condition& cond, const AtmosphereState& atm,
                           const TrimResult& tr) {
    FullAnalysis out;
    full_analysis(ac, p, cond, atm, tr, out);
    return out;
}

}  // namespace phugoid
