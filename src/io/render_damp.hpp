// The per-root table users know from MATLAB's and python-control's damp(): each root with its
// natural frequency |s|, damping ratio -Re s/|s| (-sign(s) for a real root), time constant
// -1/Re s, period 2 pi/|Im s| and time to half or double its amplitude (root_damping, in core).
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/linear_system.hpp"

namespace phugoid::io {

std::vector<RootDamping> damp(const Roots& roots);  // root_damping() (core/linear_system.hpp)

std::string damp_text(const Analysis& analysis);
nlohmann::json damp_json(const Analysis& analysis);

}  // namespace phugoid::io
