// The whole full-model analysis of a trimmed case (docs/model.md §4): the
// trim extras, the linear model, the quintic, its modes, the reduced phugoids, the classical
// approximations, the comparison against the full model and the flying-qualities levels.
#pragma once

#include <optional>

#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/flying_qualities.hpp"
#include "core/full_model.hpp"
#include "core/full_modes.hpp"
#include "core/linear_model.hpp"
#include "core/pitch.hpp"
#include "core/reduced_phugoid.hpp"
#include "core/trim.hpp"

namespace phugoid {

struct FullComparison {
    ComparisonRow full, quasi_static, quasi_static_1, cg, lanchester, phillips;
};

struct FullAnalysis {
    FullTrim trim;
    FullLinearization linearization;  // status not ok: nothing below is set (or only partly)
    Quintic characteristic;
    std::array<Complex, 5> eigenvalues{};
    FullModes modes;
    std::optional<QuasiStatic> quasi_static;
    std::optional<CubicPhugoid> quasi_static_1;
    LinearModel cg_linear;  // the notes' A_CG, B_CG at the same trim
    CubicPhugoid cg;
    Lanchester lanchester;
    Phillips phillips;
    FullComparison comparison;
    PhugoidFlyingQualities flying_qualities, cg_flying_qualities;

    bool ok() const { return linearization.status == FullModelStatus::ok; }
};

// Precondition: trim.status == ok.
FullAnalysis full_analysis(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                           const AtmosphereState& atmosphere, const TrimResult& trim);
// In place, for a sweep that reuses one FullAnalysis.
void full_analysis(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                   const AtmosphereState& atmosphere, const TrimResult& trim, FullAnalysis& out);

}  // namespace phugoid
