// Core's typed outcomes (a trim that failed, a model that could not be built) in words: in the
// report's language, or in English (`translate` false) for error messages and JSON, which never
// change with the language. Core returns the status and the numbers; only io writes sentences.
#pragma once

#include <string>

#include "core/analysis.hpp"
#include "core/etkin.hpp"
#include "core/full_model.hpp"
#include "core/retrim.hpp"
#include "core/trim.hpp"

namespace phugoid::io {

// Why the trim failed (status != ok).
std::string trim_failure_text(const TrimResult& trim, bool translate);

// Why the analysis stopped (status != ok): the trim's failure, or the overflow.
std::string analysis_failure_text(const Analysis& analysis, bool translate);

// Why the full model was not built (status != ok): the singular descriptor or the overflow.
std::string full_model_failure_text(const FullLinearization& linearization, bool translate);

// Why Etkin & Reid's form was not built (status != ok): the singular descriptor.
std::string etkin_failure_text(const EtkinAnalysis& etkin, bool translate);

// Why a re-trim's Newton solve failed (not_converged; empty otherwise): its final residual (a
// share of g when `residual_in_g`, the CG model's; the full model's mixes g and kappa) and
// iterations.
std::string retrim_failure_text(RetrimStatus status, double residual, int iterations, bool residual_in_g,
                                bool translate);

}  // namespace phugoid::io
