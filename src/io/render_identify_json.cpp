// identify's JSON (one object; SI; null where a value does not exist).
#include "io/render_identify.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/json_values.hpp"
#include "io/render_identify_parts.hpp"

namespace phugoid::io {

using namespace identify_parts;

namespace {

json opt(const std::optional<double>& x) { return x && std::isfinite(*x) ? json(*x) : json(nullptr); }
json finite(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

json quantities_json(const std::array<double, identify::quantity_count>& v) {
    return {{"sigma_per_s", finite(v[q_sigma])},
            {"omega_d_rad_s", finite(v[q_omega_d])},
            {"natural_frequency_rad_s", finite(v[q_natural_frequency])},
            {"damping_ratio", finite(v[q_damping_ratio])},
            {"period_s", finite(v[q_period])},
            {"time_to_half_s", finite(v[q_time_to_half])}};
}

json intervals_json(const Fit& f, bool coloured) {
    json j;
    const std::array<std::pair<const char*, identify::Quantity>, 6> keys{
        std::pair{"sigma_per_s", q_sigma}, std::pair{"omega_d_rad_s", q_omega_d},
        std::pair{"natural_frequency_rad_s", q_natural_frequency}, std::pair{"damping_ratio", q_damping_ratio},
        std::pair{"period_s", q_period}, std::pair{"time_to_half_s", q_time_to_half}};
    for (const auto& [k, q] : keys) {
        const auto ci = coloured ? f.ci_coloured(q) : f.ci_white(q);
        j[k] = std::isfinite(ci[0]) && std::isfinite(ci[1]) ? json::array({ci[0], ci[1]}) : json(nullptr);
    }
    return j;
}

json fit_json(const Fit& f, const std::vector<Channel>& channels, identify::Drift drift) {
    json j;
    json names = json::array();
    for (Channel c : channels) names.push_back(channel_name(c));
    j["channels"] = names;
    j["drift"] = drift_name(drift);
    j["status"] = fit_status_code(f.status);
    j["reason"] = f.ok() ? json(nullptr) : json(fit_refusal_text(f));
    const bool has = f.ok();
    json weights = json::object();
    for (std::size_t k = 0; k < channels.size() && k < f.channels.size(); ++k)
        weights[std::string(channel_name(channels[k]))] = f.channels[k].weight;
    j["weights"] = weights;
    auto value = [&](double x) { return has ? finite(x) : json(nullptr); };
    j["sigma_per_s"] = value(f.sigma);
    j["omega_d_rad_s"] = value(f.omega_d);
    j["natural_frequency_rad_s"] = value(f.estimate.values[q_natural_frequency]);
    j["damping_ratio"] = value(f.estimate.values[q_damping_ratio]);
    j["period_s"] = value(f.estimate.values[q_period]);
    j["time_to_half_s"] = has ? opt(f.estimate.time_to_half_s()) : json(nullptr);
    j["time_to_double_s"] = has ? opt(f.estimate.time_to_double_s()) : json(nullptr);
    j["cycles_in_window"] = f.channels.empty() ? json(nullptr) : json(f.cycles_in_window);
    j["iterations"] = f.iterations;
    j["cost"] = f.channels.empty() ? json(nullptr) : json(f.cost);
    if (has) {
        j["sd_white"] = quantities_json(f.sd_white);
        j["sd_coloured"] = quantities_json(f.sd_coloured);
        j["ci_white"] = intervals_json(f, false);
        j["ci_coloured"] = intervals_json(f, true);
        j["coloured"] = {{"lags", f.lags}, {"bandwidth_ratio", f.bandwidth_ratio}, {"critical_value", f.critical}};
    } else {
        for (const char* k : {"sd_white", "sd_coloured", "ci_white", "ci_coloured", "coloured"}) j[k] = nullptr;
    }
    json terms = json::object();
    for (std::size_t k = 0; k < channels.size() && k < f.channels.size() && has; ++k) {
        const identify::ChannelTerms& t = f.channels[k];
        terms[std::string(channel_name(channels[k]))] = {{"unit", channel_unit(channels[k])},
                                                         {"offset", t.offset},
                                                         {"drift_per_s", t.drift_per_s},
                                                         {"drift_per_s2", t.drift_per_s2},
                                                         {"baseline_mean", t.baseline_mean},
                                                         {"baseline_change", t.baseline_change},
                                                         {"amplitude", t.amplitude},
                                                         {"phase_deg", t.phase_deg},
                                                         {"rms_residual", t.rms_residual},
                                                         {"lag1_autocorrelation", t.lag1_autocorrelation}};
    }
    j["terms"] = terms;
    return j;
}

json peaks_json(const identify::Peaks& p) {
    const bool ok = p.status == identify::PeaksStatus::ok;
    json ext = json::array();
    for (const identify::Extremum& e : p.extrema) ext.push_back({{"t_s", e.t_s}, {"deviation", e.deviation}});
    auto v = [&](double x) { return ok ? finite(x) : json(nullptr); };
    return {{"status", ok ? "ok" : "too_few_extrema"},
            {"reason", ok ? json(nullptr)
                          : json(fmt::format("{} extrema found; at least 3 are needed", p.extrema.size()))},
            {"count", p.extrema.size()},
            {"extrema", ext},
            {"log_decrement_half", v(p.log_decrement_half)},
            {"damping_ratio", v(p.damping_ratio)},
            {"omega_d_rad_s", v(p.omega_d)},
            {"natural_frequency_rad_s", v(p.natural_frequency)},
            {"period_s", v(p.period_s)}};
}

}  // namespace

json identify_json(const IdentifyReport& r) {
    const identify::Run& run = *r.run;
    const Recording& rec = *r.recording;
    const Window& w = *r.window;
    const FlightTestSpec& spec = *r.spec;
    json j;
    j["name"] = r.name;
    j["headline"] = {{"method", r.headline.method}, {"estimate", r.headline.estimate}};
    json channels = json::object();
    for (std::size_t q = 1; q < quantity_count; ++q) {
        if (!spec.columns[q]) continue;
        json c = {{"column", rec.column_names[q]}, {"unit", spec.columns[q]->unit}};
        if (static_cast<Quantity>(q) == Quantity::speed) c["speed_is"] = spec.speed_is_cas ? "cas" : "tas";
        channels[std::string(quantity_names[q])] = c;
    }
    j["data"] = {{"file", rec.file},
                 {"layout", rec.columns_layout ? "columns" : "table"},
                 {"rows", rec.rows},
                 {"sample_interval_s", run.sample_interval_s},
                 {"uniform", run.uniform},
                 {"missing_ignored", w.missing_ignored},
                 {"t_first_s", rec.time_s.front()},
                 {"t_last_s", rec.time_s.back()},
                 {"channels", channels}};
    json wauto = nullptr;
    if (w.automatic) {
        const AutoWindow& aw = *spec.auto_window;
        wauto = {{"run_start_s", w.run_start_s},
                 {"run_end_s", w.run_end_s},
                 {"elevator_mid_deg", w.elevator_mid_deg},
                 {"elevator_range_deg", w.elevator_range_deg},
                 {"tolerance_deg", aw.tolerance_deg},
                 {"settle_s", aw.settle_s},
                 {"search_s", aw.search_s ? json::array({(*aw.search_s)[0], (*aw.search_s)[1]})
                                          : json::array({rec.time_s.front(), rec.time_s.back()})}};
    }
    j["window"] = {{"start_s", rec.time_s[w.first]},
                   {"end_s", rec.time_s[w.last]},
                   {"duration_s", rec.time_s[w.last] - rec.time_s[w.first]},
                   {"samples", w.samples()},
                   {"source", w.automatic ? "auto" : "fixed"},
                   {"auto", wauto}};
    j["reference"] = {{"speed_mps", opt(run.reference_speed_mps)},
                      {"altitude_m", run.has_altitude ? json(run.mean_altitude_m) : json(nullptr)},
                      {"gravity_mps2", r.input->gravity_mps2},
                      {"height_scale", r.input->height_scale}};
    j["joint"] = fit_json(run.joint, r.input->joint, r.input->drift);
    json single = json::object(), peaks = json::object();
    for (Channel c : r.input->channels) {
        single[std::string(channel_name(c))] = fit_json(*run.single[c], {c}, r.input->drift);
        if (run.peaks[c]) peaks[std::string(channel_name(c))] = peaks_json(*run.peaks[c]);
    }
    j["channels"] = single;
    j["peaks"] = peaks;
    if (run.equation_error) {
        const auto& e = *run.equation_error;
        const double V0 = *run.reference_speed_mps, g = r.input->gravity_mps2;
        json A = json::array();
        for (int i = 0; i < 3; ++i) A.push_back({e.A(i, 0), e.A(i, 1), e.A(i, 2)});
        auto ci = [&](const std::optional<double>& x, const std::optional<double>& sd) -> json {
            if (!x || !sd) return nullptr;
            return json::array({*x - e.critical * *sd, *x + e.critical * *sd});
        };
        auto sdp = [&](int k) { return std::sqrt(std::max(0.0, e.cov_coloured(k, k))); };
        j["equation_error"] = {
            {"gamma_source", run.gamma_from_pitch ? "pitch_minus_alpha" : "altitude_rate"},
            {"U_V", e.U_V},
            {"U_H", 0.0},
            {"U_gamma", -g / V0},
            {"Gamma_V", e.Gamma_V},
            {"Gamma_H", e.Gamma_H},
            {"A", A},
            {"A1", e.A1},
            {"A2", e.A2},
            {"A3", e.A3},
            {"s1", e.roots.s1},
            {"phugoid",
             {{"natural_frequency_rad_s", opt(e.natural_frequency)}, {"damping_ratio", opt(e.damping_ratio)}, {"period_s", opt(e.period_s)}}},
            {"r_squared", {{"speed_row", e.r_squared_speed}, {"gamma_row", e.r_squared_gamma}}},
            {"sd_coloured",
             {{"U_V", sdp(0)}, {"Gamma_V", sdp(1)}, {"Gamma_H", sdp(2)}, {"A1", e.sd_A[0]}, {"A2", e.sd_A[1]}, {"A3", e.sd_A[2]},
              {"natural_frequency_rad_s", opt(e.sd_natural_frequency)}, {"damping_ratio", opt(e.sd_damping_ratio)}}},
            {"ci_coloured",
             {{"natural_frequency_rad_s", ci(e.natural_frequency, e.sd_natural_frequency)},
              {"damping_ratio", ci(e.damping_ratio, e.sd_damping_ratio)}}},
            {"theory", {{"Gamma_V_2g_over_V", 2.0 * g / V0}, {"A2_lanchester", 2.0 * g * g / (V0 * V0)}}}};
    } else {
        j["equation_error"] = nullptr;
    }
    j["output_error"] = nullptr;
    json amps = json::object();
    for (std::size_t c = 0; c < identify::channel_count; ++c)
        if (run.amplitudes[c])
            amps[std::string(channel_name(static_cast<Channel>(c)))] = {{"amplitude", run.amplitudes[c]->amplitude},
                                                                       {"phase_deg", run.amplitudes[c]->phase_deg},
                                                                       {"unit", channel_unit(static_cast<Channel>(c))}};
    json spread = nullptr;
    if (run.spread) {
        json pairs = json::array();
        for (const identify::PairDifference& p : run.spread->pairs)
            pairs.push_back({{"a", channel_name(run.spread_channels[p.a])},
                             {"b", channel_name(run.spread_channels[p.b])},
                             {"natural_frequency_difference", p.natural_frequency_difference},
                             {"damping_ratio_difference", p.damping_ratio_difference},
                             {"z_natural_frequency", finite(p.z_natural_frequency)},
                             {"z_damping_ratio", finite(p.z_damping_ratio)}});
        json names = json::array();
        for (Channel c : run.spread_channels) names.push_back(channel_name(c));
        spread = {{"channels", names},
                  {"wald_statistic", run.spread->wald},
                  {"dof", run.spread->dof},
                  {"p_value", run.spread->p_value},
                  {"pairs", pairs}};
    }
    json drift = nullptr;
    if (run.drift_next)
        drift = {{"drift", drift_name(*run.drift_next)},
                 {"natural_frequency_change", opt(run.drift_delta_wn)},
                 {"damping_ratio_change", opt(run.drift_delta_zeta)}};
    j["diagnostics"] = {{"amplitudes", amps},
                        {"energy_ratio", opt(run.energy_ratio)},
                        {"H_over_V", opt(run.H_over_V)},
                        {"phase_H_minus_V_deg", opt(run.phase_H_minus_V_deg)},
                        {"alpha_over_pitch", opt(run.alpha_over_pitch)},
                        {"channel_spread", spread},
                        {"drift_sensitivity", drift}};
    if (run.level) {
        const auto& L = *run.level;
        j["flying_qualities"] = {{"criterion", "MIL-F-8785C 3.2.1.2"},
                                 {"estimate", "joint"},
                                 {"damping_ratio", run.joint.estimate.values[q_damping_ratio]},
                                 {"damping_ratio_ci", {L.damping_ratio_ci[0], L.damping_ratio_ci[1]}},
                                 {"level", level_number(L.estimate.level)},
                                 {"level_ci", {level_number(L.ends[0].level), level_number(L.ends[1].level)}},
                                 {"time_to_double_s", opt(L.estimate.time_to_double_s)},
                                 {"statement", level_statement(L, false)}};
    } else {
        j["flying_qualities"] = nullptr;
    }
    if (r.prediction) {
        const Prediction& p = *r.prediction;
        const HeadlineEstimate& h = r.headline;
        json rows = json::array();
        for (const Compared& c : compared_rows(p, h)) {
            const ModelRow& m = *c.model;
            const auto flag = [](const std::optional<bool>& b) { return b ? json(*b) : json(nullptr); };
            rows.push_back({{"model", m.model},
                            {"natural_frequency_rad_s", opt(m.natural_frequency)},
                            {"damping_ratio", opt(m.damping_ratio)},
                            {"period_s", opt(m.period_s)},
                            {"rel_error_natural_frequency", opt(c.rel_natural_frequency)},
                            {"rel_error_damping_ratio", opt(c.rel_damping_ratio)},
                            {"rel_error_period", opt(c.rel_period)},
                            {"error_damping_ratio", opt(c.error_damping_ratio)},
                            {"z_natural_frequency", opt(c.z_natural_frequency)},
                            {"z_damping_ratio", opt(c.z_damping_ratio)},
                            {"inside_ci",
                             {{"natural_frequency", flag(c.inside_natural_frequency)},
                              {"damping_ratio", flag(c.inside_damping_ratio)}}},
                            {"level", opt(c.level)}});
        }
        j["prediction"] = {{"condition",
                            {{"altitude_m", p.altitude_m},
                             {"speed_mps", p.speed_mps},
                             {"isa_offset_K", p.isa_offset_K},
                             {"source", p.from_case ? "case" : "data"}}},
                           {"comparison", rows},
                           {"mode_shape", {{"H_over_V", opt(p.H_over_V)}, {"phase_H_minus_V_deg", opt(p.phase_H_minus_V_deg)}}}};
    } else {
        j["prediction"] = nullptr;
    }
    json warnings = json::array();
    for (const identify::Warning& wn : run.warnings)
        warnings.push_back({{"code", warning_code(wn.code)}, {"message", warning_text(wn, run, false)}});
    j["warnings"] = warnings;
    json notes = json::array({sensor_noise_note});
    if (run.equation_error) notes.push_back(equation_error_note);
    j["notes"] = notes;
    j["ci_covers"] = "measurement_noise";
    return j;
}


}  // namespace phugoid::io
