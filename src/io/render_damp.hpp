// The per-root table users know from MATLAB's and python-control's damp(): each root with its
// natural frequency |s|, damping ratio -Re s/|s| (-sign(s) for a real root), time constant
// -1/Re s, period 2 pi/|Im s| and time to half (Re s < 0) or double (Re s > 0) its amplitude.
#pragma once

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/analysis.hpp"

namespace phugoid::io {

struct RootDamping {
    std::complex<double> s;
    double natural_frequency_rad_s = 0.0;  // |s|
    std::optional<double> damping_ratio;   // none at s = 0
    std::optional<double> time_constant_s; // none when Re s = 0
    std::optional<double> period_s;        // none for a real root
    std::optional<double> time_to_half_s, time_to_double_s;
};

// s1 first, then the pair a + ib, a - ib (or s2, s3).
std::vector<RootDamping> damp(const Roots& roots);

std::string damp_text(const Analysis& analysis);
nlohmann::json damp_json(const Analysis& analysis);

}  // namespace phugoid::io
