// The whole analysis of one case: atmosphere -> trim -> linear model -> roots -> approximations
// -> free responses. A failed trim is a value (status), not an exception.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/approximations.hpp"
#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/dimensional.hpp"
#include "core/etkin.hpp"
#include "core/flying_qualities_model.hpp"
#include "core/full_analysis.hpp"
#include "core/linear_model.hpp"
#include "core/modes.hpp"
#include "core/response.hpp"
#include "core/trim.hpp"
#include "core/trim_limits.hpp"

namespace phugoid {

enum class AnalysisStatus {
    ok,
    no_trim,   // trim->status says why
    overflow,  // trimmed, but the characteristic equation overflows (absurd but finite input)
};

struct Analysis {
    AnalysisStatus status = AnalysisStatus::ok;
    std::string name;
    // Present for a case given as aircraft + condition.
    std::optional<AtmosphereState> atmosphere;
    std::optional<TrimResult> trim;
    std::optional<TrimLimits> trim_limits;  // analyze() only (not a sweep's summary)
    std::optional<Engine> engine;
    // Present when the trim succeeded, or for a case given as a linear model.
    std::optional<LinearModel> model;
    Characteristic characteristic;
    Roots roots;
    ModeCharacteristics modes;
    ModeShapes shapes;
    Approximations approximations;
    std::vector<FreeResponse> responses;  // one per perturbation of the case
    // The full longitudinal model (docs/model.md §4): present when the aircraft
    // has pitch data and the trim succeeded; full->ok() false is its own typed outcome (singular E,
    // overflow) beside a valid CG analysis.
    std::optional<FullAnalysis> full;
    // Etkin & Reid's stability-axis form, for a case given as stability derivatives (no trim, no CG
    // model: `model` is absent).
    std::optional<EtkinAnalysis> etkin;
    // The 4-state model of a case given as dimensional derivatives (no trim, no CG model either).
    std::optional<DimensionalAnalysis> dimensional;
    // MIL-F-8785C's longitudinal criteria of the full model or the Etkin form (absent for CG-only
    // forms, a failed model, or a sweep whose columns do not read them).
    std::optional<LongitudinalFlyingQualities> flying_qualities;
    // The case has pitch data or stability derivatives: the full-model output columns apply to it.
    bool full_model_case = false;

    bool ok() const { return model.has_value(); }
    // The CG model's part, for histories and steps. Precondition: ok().
    CgLinear cg() const { return {*model, roots, trim ? &*trim : nullptr}; }
    // The full model or the Etkin form was computed and succeeded.
    bool full_ok() const {
        return (full && full->ok()) || (etkin && etkin->ok()) || (dimensional && dimensional->ok());
    }
};

Analysis analyze(const Case& c);

// What a sweep needs of analyze(): everything but the mode shapes and the free responses (left
// empty), by the same functions in the same order, so every value is bit-identical to analyze()'s.
// Overwrites `out` in place, so that a sweep reuses one Analysis per thread without allocating.
void analyze_summary(const Case& c, Analysis& out);
// The same with `atmosphere` = atmosphere_at(*c.condition) already computed (a sweep keeps it while
// only the speed or the aircraft varies); null computes it. `full_parts`: what of the full model a
// sweep's columns read (the rest of `out.full` is left empty; the values computed do not change).
void analyze_summary(const Case& c, Analysis& out, const AtmosphereState* atmosphere,
                     FullParts full_parts = full_part_all);

}  // namespace phugoid
