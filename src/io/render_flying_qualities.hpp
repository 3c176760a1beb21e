// MIL-F-8785C's longitudinal criteria of a case (core/flying_qualities_model.hpp) in words: the
// report's section, the reason of each level, and the JSON object.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/flying_qualities_model.hpp"

namespace phugoid::io {

// The section of the analyze table.
std::string flying_qualities_text(const LongitudinalFlyingQualities& fq);
// analyze's `flying_qualities` object; `cg_phugoid`: the CG model's phugoid, where there is one.
nlohmann::json flying_qualities_json(const LongitudinalFlyingQualities& fq, const Mode* cg_phugoid);
// Each criterion's reason, in the report's language (`translate`) or in English (JSON).
std::string sp_damping_reason(const LongitudinalFlyingQualities& fq, bool translate);
std::string sp_frequency_reason(const LongitudinalFlyingQualities& fq, bool translate);
std::string phugoid_reason(const LongitudinalFlyingQualities& fq, bool translate);
std::string speed_stability_reason(const LongitudinalFlyingQualities& fq, bool translate);
std::string flight_path_reason(const LongitudinalFlyingQualities& fq, bool translate);

}  // namespace phugoid::io
