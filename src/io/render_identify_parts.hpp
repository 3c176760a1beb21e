// The pieces identify's three renderings share (render_identify.cpp: the words and the CSV tables;
// render_identify_json.cpp; render_identify_text.cpp): internal to io.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/flying_qualities.hpp"
#include "io/render_identify.hpp"

namespace phugoid::io::identify_parts {

using identify::Channel;
using identify::Fit;
using identify::FitStatus;
using identify::q_damping_ratio;
using identify::q_natural_frequency;
using identify::q_omega_d;
using identify::q_period;
using identify::q_sigma;
using identify::q_time_to_half;
using nlohmann::json;

// x to `digits` significant digits.
std::string num(double x, int digits = 6);
std::string_view drift_name(identify::Drift d);
int level_number(FlyingQualitiesLevel l);

// A model's row against the headline estimate, computed once for the CSV, the JSON and the table.
struct Compared {
    const ModelRow* model = nullptr;
    std::optional<double> rel_natural_frequency, rel_damping_ratio, rel_period;  // (model - measured)/measured
    std::optional<double> error_damping_ratio;                                   // model - measured
    std::optional<double> z_natural_frequency, z_damping_ratio;
    std::optional<bool> inside_natural_frequency, inside_damping_ratio;
    std::optional<double> level;  // MIL-F-8785C 3.2.1.2, of the model's own zeta
};
std::vector<Compared> compared_rows(const Prediction& p, const HeadlineEstimate& h);
// The measured row's level: the joint fit's, when it is the headline.
std::optional<double> measured_level(const IdentifyReport& r);

}  // namespace phugoid::io::identify_parts
