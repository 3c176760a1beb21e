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

// The parts of a FullAnalysis beyond the trim, the linear model, the quintic and the modes (always
// computed: they decide ok()), as bits to OR together: a sweep asks only for what its columns read.
// A part not asked for is left empty (nullopt, or default values).
// FullPart: 1.7x on bench-full-model's 10^6-point sweep, --threads 1 (tests/benchmarks/README.md).
enum FullPart : unsigned {
    full_part_none = 0,
    full_part_quasi_static = 1u << 0,
    full_part_quasi_static_1 = 1u << 1,
    full_part_cg = 1u << 2,                // cg_linear and cg
    full_part_lanchester = 1u << 3,
    full_part_phillips = 1u << 4,
    full_part_comparison = 1u << 5,        // all the rows: implies every part above
    full_part_flying_qualities = 1u << 6,  // of the full model's phugoid
    full_part_cg_flying_qualities = 1u << 7,
    full_part_longitudinal_fq = 1u << 8,   // Analysis::flying_qualities (all the criteria)
    full_part_all = (1u << 9) - 1,
};
using FullParts = unsigned;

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
    FullParts parts = full_part_none;  // the parts above that are set (the others are empty)

    bool ok() const { return linearization.status == FullModelStatus::ok; }
};

// Precondition: trim.status == ok.
FullAnalysis full_analysis(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                           const AtmosphereState& atmosphere, const TrimResult& trim);
// In place, for a sweep that reuses one FullAnalysis, computing `parts` (what the full analysis computes is
// bit-identical whatever else is asked).
void full_analysis(const Aircraft& aircraft, const PitchData& pitch, const Condition& condition,
                   const AtmosphereState& atmosphere, const TrimResult& trim, FullAnalysis& out,
                   FullParts parts = full_part_all);

}  // namespace phugoid
