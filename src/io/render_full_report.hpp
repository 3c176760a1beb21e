// The full longitudinal model's part of `phugoid analyze` (docs/model.md §4):
// text sections, JSON keys and the warnings for stderr. Empty for a case without pitch data.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis.hpp"

namespace phugoid::io {

// The full model's (or the Etkin form's) sections of the human report; empty without them.
std::string full_model_text(const Analysis& analysis);

// Adds the full-model keys to `j` (the JSON of analysis_json); nothing without pitch data.
void add_full_model_json(nlohmann::json& j, const Analysis& analysis);

// One line each, without the "phugoid: warning: " prefix: a statically unstable airplane.
std::vector<std::string> analysis_warnings(const Case& c, const Analysis& analysis);

// "Level 1", "Level 2", "Level 3" or "below Level 3".
std::string level_text(FlyingQualitiesLevel level);

}  // namespace phugoid::io
