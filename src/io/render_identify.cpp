#include "io/render_identify.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/relative_error.hpp"
#include "io/i18n.hpp"
#include "io/json_values.hpp"

namespace phugoid::io {
namespace {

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

std::string num(double x, int digits = 6) { return format_significant(x, digits); }

json opt(const std::optional<double>& x) { return x && std::isfinite(*x) ? json(*x) : json(nullptr); }
json finite(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

std::string_view drift_name(identify::Drift d) {
    switch (d) {
        case identify::Drift::constant: return "constant";
        case identify::Drift::linear: return "linear";
        case identify::Drift::quadratic: return "quadratic";
    }
    return "linear";
}

std::string channels_joined(const std::vector<Channel>& c, std::string_view sep) {
    std::vector<std::string_view> names;
    for (Channel ch : c) names.push_back(channel_name(ch));
    return fmt::format("{}", fmt::join(names, sep));
}

int level_number(FlyingQualitiesLevel l) { return static_cast<int>(l) + 1; }

// A format in English (standard error, JSON) or in the report's language (the table); extract.sh
// takes its second argument for the catalogue.
template <typename... Args>
std::string tr_if(bool translate, const char* format, const Args&... args) {
    return fmt::vformat(translate ? tr(format) : format, fmt::make_format_args(args...));
}

// A model's phugoid level (MIL-F-8785C 3.2.1.2, the tool's one rule), from its omega_n and zeta: no
// interval, the model has none.
std::optional<PhugoidFlyingQualities> model_level(const ModelRow& m) {
    if (!m.natural_frequency || !m.damping_ratio || !(std::abs(*m.damping_ratio) < 1.0)) return std::nullopt;
    const double wn = *m.natural_frequency, zeta = *m.damping_ratio;
    return identify::level_of(zeta, zeta * wn, wn * std::sqrt(1.0 - zeta * zeta));
}
std::optional<double> model_level_number(const ModelRow& m) {
    const auto l = model_level(m);
    return l ? std::optional<double>(level_number(l->level)) : std::nullopt;
}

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

// z = (model - measured)/sd, and whether the model lies inside the measured interval +- c sd.
std::optional<double> zscore(const std::optional<double>& m, const std::optional<double>& x, const std::optional<double>& sd) {
    if (!m || !x || !sd || !(*sd > 0.0)) return std::nullopt;
    return (*m - *x) / *sd;
}
std::optional<bool> inside(const std::optional<double>& m, const std::optional<double>& x, const std::optional<double>& sd,
                           double c) {
    if (!m || !x || !sd) return std::nullopt;
    return std::abs(*m - *x) <= c * *sd;
}

// A model's row against the headline estimate, computed once for the CSV, the JSON and the table.
struct Compared {
    const ModelRow* model = nullptr;
    std::optional<double> rel_natural_frequency, rel_damping_ratio, rel_period;  // (model - measured)/measured
    std::optional<double> error_damping_ratio;                                   // model - measured
    std::optional<double> z_natural_frequency, z_damping_ratio;
    std::optional<bool> inside_natural_frequency, inside_damping_ratio;
    std::optional<double> level;  // MIL-F-8785C 3.2.1.2, of the model's own zeta
};

std::vector<Compared> compared_rows(const Prediction& p, const HeadlineEstimate& h) {
    std::vector<Compared> out;
    for (const ModelRow& m : p.rows) {
        Compared c;
        c.model = &m;
        c.rel_natural_frequency = relative_error(m.natural_frequency, h.natural_frequency);
        c.rel_damping_ratio = relative_error(m.damping_ratio, h.damping_ratio);
        c.rel_period = relative_error(m.period_s, h.period_s);
        if (m.damping_ratio && h.damping_ratio) c.error_damping_ratio = *m.damping_ratio - *h.damping_ratio;
        c.z_natural_frequency = zscore(m.natural_frequency, h.natural_frequency, h.sd_natural_frequency);
        c.z_damping_ratio = zscore(m.damping_ratio, h.damping_ratio, h.sd_damping_ratio);
        c.inside_natural_frequency = inside(m.natural_frequency, h.natural_frequency, h.sd_natural_frequency, h.critical);
        c.inside_damping_ratio = inside(m.damping_ratio, h.damping_ratio, h.sd_damping_ratio, h.critical);
        c.level = model_level_number(m);
        out.push_back(c);
    }
    return out;
}

// The measured row's level: the joint fit's, when it is the headline.
std::optional<double> measured_level(const IdentifyReport& r) {
    const bool joint = r.headline.method == "ls" && r.headline.estimate == "joint";
    if (!joint || !r.run->level) return std::nullopt;
    return level_number(r.run->level->estimate.level);
}

// "speed [m/s]" in the report's language.
const char* channel_word(Channel c) {
    switch (c) {
        case identify::speed: return tr("speed");
        case identify::altitude: return tr("altitude");
        case identify::pitch: return tr("pitch");
        default: return tr("alpha");
    }
}
const char* drift_word(identify::Drift d) {
    switch (d) {
        case identify::Drift::constant: return tr("constant");
        case identify::Drift::linear: return tr("linear");
        case identify::Drift::quadratic: return tr("quadratic");
    }
    return "";
}
std::string channel_label(Channel c) { return fmt::format("{} [{}]", channel_word(c), channel_unit(c)); }
std::string channels_label(const std::vector<Channel>& c) {
    std::vector<std::string> names;
    for (Channel ch : c) names.emplace_back(channel_word(ch));
    return fmt::format("{}", fmt::join(names, ", "));
}

std::string pct(const std::optional<double>& x) { return x ? fmt::format("{:+.2f}%", 100.0 * *x) : std::string("-"); }

std::string interval_text(std::array<double, 2> ci, int digits) {
    return fmt::format("[{}, {}]", num(ci[0], digits), num(ci[1], digits));
}

}  // namespace

std::string_view channel_name(Channel c) {
    switch (c) {
        case identify::speed: return "speed";
        case identify::altitude: return "altitude";
        case identify::pitch: return "pitch";
        case identify::alpha: return "alpha";
        default: return "";
    }
}
std::string_view channel_unit(Channel c) {
    switch (c) {
        case identify::speed: return "m/s";
        case identify::altitude: return "m";
        default: return "deg";
    }
}

std::string_view fit_status_code(FitStatus s) {
    switch (s) {
        case FitStatus::ok: return "ok";
        case FitStatus::too_few_cycles: return "too_few_cycles";
        case FitStatus::too_few_samples: return "too_few_samples";
        case FitStatus::no_oscillation: return "no_oscillation";
        case FitStatus::no_convergence: return "no_convergence";
    }
    return "";
}

std::string fit_refusal_text(const Fit& f) {
    switch (f.status) {
        case FitStatus::ok: return {};
        case FitStatus::too_few_cycles:
            return fmt::format("the window holds {:.2g} cycles of the phugoid (T ~ {} s); at least 1.5 are needed for "
                               "sigma and omega_d to be told apart; lengthen the window",
                               f.cycles_in_window, num(f.estimate.values[q_period], 4));
        case FitStatus::too_few_samples:
            return fmt::format("fewer than 8 samples per period (T ~ {} s): the record is sampled too coarsely",
                               num(f.estimate.values[q_period], 4));
        case FitStatus::no_oscillation:
            return "the record shows no oscillation (fewer than 3 zero crossings of the detrended, smoothed first "
                   "channel); check the window and the channels";
        case FitStatus::no_convergence:
            return "no start of the least-squares iteration converged; check the window and the channels";
    }
    return {};
}

std::string_view warning_code(identify::WarningCode c) {
    using W = identify::WarningCode;
    switch (c) {
        case W::channel_spread: return "channel_spread";
        case W::drift_model: return "drift_model";
        case W::baseline_drift: return "baseline_drift";
        case W::few_cycles: return "few_cycles";
        case W::frozen_alpha: return "frozen_alpha";
        case W::energy_ratio: return "energy_ratio";
        case W::phase: return "phase";
        case W::methods_disagree: return "methods_disagree";
        case W::nonuniform_sampling: return "nonuniform_sampling";
    }
    return "";
}

std::string warning_text(const identify::Warning& w, const identify::Run& run, bool translate) {
    using W = identify::WarningCode;
    const auto& v = w.values;
    switch (w.code) {
        case W::channel_spread: {
            std::vector<std::string> parts;
            for (Channel c : run.spread_channels)
                parts.push_back(fmt::format("{} zeta {}", channel_name(c),
                                            num(run.single[c]->estimate.values[q_damping_ratio], 3)));
            return tr_if(translate,
                         "channels disagree (p = {}): {}; the model is inadequate for this record (drift, control motion, "
                         "short window); trust the per-channel spread more than the joint interval",
                         num(v[0], 2), fmt::format("{}", fmt::join(parts, ", ")));
        }
        case W::drift_model:
            return tr_if(translate,
                         "the result depends on the drift model: with a {} baseline zeta changes by {:+.2g} ({:.2g} sigma) "
                         "and wn by {:+.3g} rad/s",
                         drift_name(*run.drift_next), v[0], v[2], v[1]);
        case W::baseline_drift:
            return tr_if(translate,
                         "{} baseline drifts by {} {} over the window, more than the oscillation ({} {}): the trim was "
                         "not steady",
                         channel_name(*w.channel), num(std::abs(v[0]), 3), channel_unit(*w.channel), num(v[1], 3),
                         channel_unit(*w.channel));
        case W::few_cycles: return tr_if(translate, "only {:.2g} cycles in the window: zeta is poorly determined", v[0]);
        case W::frozen_alpha:
            return tr_if(translate,
                         // xgettext:no-c-format
                         "alpha varies by {:.0f} % of theta at the phugoid frequency: the CG model's frozen-alpha "
                         "assumption is strained",
                         100.0 * v[0]);
        case W::energy_ratio:
            return tr_if(translate,
                         "energy ratio {} (Lanchester exchange predicts ~ 1): check the altitude/speed units or thrust "
                         "changes",
                         num(v[0], 2));
        case W::phase:
            return tr_if(translate,
                         "altitude and speed are not near antiphase (phase {:.0f} deg): check the channels' signs and "
                         "mapping",
                         v[0]);
        case W::methods_disagree:
            return tr_if(translate, "log-decrement and least squares disagree on {}: zeta {} vs {}, wn {} vs {} rad/s",
                         channel_name(*w.channel), num(v[0], 3), num(v[1], 3), num(v[2], 4), num(v[3], 4));
        case W::nonuniform_sampling:
            return tr_if(translate,
                         // xgettext:no-c-format
                         "the sampling is not uniform (a spacing differs from the median by {:.2g} %): the fits use the "
                         "actual times, the coloured intervals count lags in samples",
                         100.0 * v[0]);
    }
    return {};
}

std::string level_statement(const identify::LevelEstimate& L, bool translate) {
    // Named tr so that extract.sh finds the literals; the table translates, JSON does not.
    const auto tr = [translate](const char* text) { return translate ? io::tr(text) : text; };
    const auto hi = L.ends[0].level, lo = L.ends[1].level;
    const std::string ci = fmt::format("[{}, {}]", num(L.damping_ratio_ci[0], 3), num(L.damping_ratio_ci[1], 3));
    const auto name = [&](FlyingQualitiesLevel l) {
        return std::string(l == FlyingQualitiesLevel::level_3 ? tr("Level 3") : tr("below Level 3"));
    };
    if (hi == lo) {
        switch (hi) {
            case FlyingQualitiesLevel::level_1:
                // xgettext:no-c-format
                return fmt::vformat(tr("Level 1: the whole 95 % interval of zeta {} lies above 0.04"), fmt::make_format_args(ci));
            case FlyingQualitiesLevel::level_2:
                // xgettext:no-c-format
                return fmt::vformat(tr("Level 2: the whole 95 % interval of zeta {} lies below 0.04 (and above 0)"),
                                    fmt::make_format_args(ci));
            default: {
                const std::string n = name(hi);
                // xgettext:no-c-format
                return fmt::vformat(tr("{}: the whole 95 % interval of zeta {} lies below 0"), fmt::make_format_args(n, ci));
            }
        }
    }
    const int a = level_number(hi), b = level_number(lo);
    const std::string boundary = hi == FlyingQualitiesLevel::level_1 ? "0.04" : tr("a boundary");
    // xgettext:no-c-format
    return fmt::vformat(tr("Level {} or {}: the 95 % interval of zeta {} straddles {}"), fmt::make_format_args(a, b, ci, boundary));
}

HeadlineEstimate headline_of(const identify::Run& run, Headline method, const std::vector<Channel>& joint) {
    HeadlineEstimate h;
    if (method == Headline::ls) {
        h.method = "ls";
        h.estimate = "joint";
        if (run.joint.ok()) {
            const Fit& f = run.joint;
            h.natural_frequency = f.estimate.values[q_natural_frequency];
            h.damping_ratio = f.estimate.values[q_damping_ratio];
            h.period_s = f.estimate.values[q_period];
            h.sd_natural_frequency = f.sd_coloured[q_natural_frequency];
            h.sd_damping_ratio = f.sd_coloured[q_damping_ratio];
            h.sd_period = f.sd_coloured[q_period];
            h.critical = f.critical;
        }
    } else if (method == Headline::peaks) {
        h.method = "peaks";
        const Channel c = joint.front();
        h.estimate = fmt::format("peaks:{}", channel_name(c));
        if (run.peaks[c] && run.peaks[c]->status == identify::PeaksStatus::ok) {
            h.natural_frequency = run.peaks[c]->natural_frequency;
            h.damping_ratio = run.peaks[c]->damping_ratio;
            h.period_s = run.peaks[c]->period_s;
        }
    } else {
        h.method = "equation-error";
        h.estimate = "equation_error";
        if (run.equation_error) {
            const auto& e = *run.equation_error;
            h.natural_frequency = e.natural_frequency;
            h.damping_ratio = e.damping_ratio;
            h.period_s = e.period_s;
            h.sd_natural_frequency = e.sd_natural_frequency;
            h.sd_damping_ratio = e.sd_damping_ratio;
            h.critical = e.critical;
        }
    }
    return h;
}

Table identify_summary_table(const IdentifyReport& r) {
    Table t;
    t.header = {"estimate", "method", "channels", "natural_frequency_rad_s", "natural_frequency_low_rad_s",
                "natural_frequency_high_rad_s", "damping_ratio", "damping_ratio_low", "damping_ratio_high", "period_s",
                "period_low_s", "period_high_s", "sigma_per_s", "omega_d_rad_s", "time_to_half_s", "cycles_in_window",
                "status"};
    const identify::Run& run = *r.run;
    auto fit_row = [&](const std::string& estimate, const Fit& f, const std::vector<Channel>& ch) {
        std::vector<Cell> row{estimate, std::string("ls"), channels_joined(ch, "+")};
        if (f.ok()) {
            for (auto q : {q_natural_frequency, q_damping_ratio, q_period}) {
                const auto ci = f.ci_coloured(q);
                row.insert(row.end(), {f.estimate.values[q], ci[0], ci[1]});
            }
            row.insert(row.end(), {f.sigma, f.omega_d, cell(f.estimate.time_to_half_s()), f.cycles_in_window});
        } else {
            row.resize(16);
        }
        row.emplace_back(std::string(fit_status_code(f.status)));
        t.rows.push_back(row);
    };
    fit_row("joint", run.joint, r.input->joint);
    for (Channel c : r.input->channels) fit_row(std::string(channel_name(c)), *run.single[c], {c});
    for (Channel c : r.input->channels) {
        if (!run.peaks[c]) continue;
        const identify::Peaks& p = *run.peaks[c];
        const bool ok = p.status == identify::PeaksStatus::ok;
        std::vector<Cell> row{fmt::format("peaks:{}", channel_name(c)), std::string("peaks"), std::string(channel_name(c))};
        if (ok) {
            row.insert(row.end(), {p.natural_frequency, Cell{}, Cell{}, p.damping_ratio, Cell{}, Cell{}, p.period_s, Cell{},
                                   Cell{}, p.damping_ratio * p.natural_frequency, p.omega_d, Cell{}, Cell{}});
        } else {
            row.resize(16);
        }
        row.emplace_back(std::string(ok ? "ok" : "too_few_extrema"));
        t.rows.push_back(row);
    }
    if (run.equation_error) {
        const auto& e = *run.equation_error;
        std::vector<Cell> row{std::string("equation_error"), std::string("equation-error"),
                              std::string(run.gamma_from_pitch ? "speed+altitude+pitch+alpha" : "speed+altitude")};
        auto with_ci = [&](const std::optional<double>& x, const std::optional<double>& sd) {
            row.push_back(cell(x));
            if (x && sd) {
                row.insert(row.end(), {*x - e.critical * *sd, *x + e.critical * *sd});
            } else {
                row.insert(row.end(), {Cell{}, Cell{}});
            }
        };
        with_ci(e.natural_frequency, e.sd_natural_frequency);
        with_ci(e.damping_ratio, e.sd_damping_ratio);
        row.insert(row.end(), {cell(e.period_s), Cell{}, Cell{}});
        if (e.roots.kind == RootsKind::oscillatory) row.insert(row.end(), {-e.roots.a, e.roots.b});
        else row.insert(row.end(), {Cell{}, Cell{}});
        row.insert(row.end(), {Cell{}, Cell{}, std::string(e.natural_frequency ? "ok" : "no_oscillation")});
        t.rows.push_back(row);
    }
    return t;
}

Table identify_fit_table(const IdentifyReport& r) {
    Table t;
    t.header = {"t_s"};
    const identify::Run& run = *r.run;
    for (Channel c : r.input->joint) {
        const std::string q = c == identify::speed ? "speed_mps" : c == identify::altitude ? "altitude_m" : "pitch_deg";
        for (const char* suffix : {"_measured", "_fitted", "_baseline", "_residual"}) t.header.push_back(q + suffix);
    }
    if (run.joint.channels.empty()) return t;
    for (std::size_t i = 0; i < run.times_s.size(); ++i) {
        std::vector<Cell> row{run.times_s[i]};
        for (std::size_t k = 0; k < r.input->joint.size(); ++k) {
            const identify::ChannelTerms& ct = run.joint.channels[k];
            const double measured = (*r.input->samples[r.input->joint[k]])(static_cast<Eigen::Index>(i));
            const double fitted = ct.fitted(static_cast<Eigen::Index>(i));
            // measured - fitted is the residual exactly as printed (both round-trip).
            row.insert(row.end(), {measured, fitted, ct.baseline(static_cast<Eigen::Index>(i)), measured - fitted});
        }
        t.rows.push_back(row);
    }
    return t;
}

Table identify_comparison_table(const IdentifyReport& r) {
    Table t;
    t.header = {"model", "natural_frequency_rad_s", "damping_ratio", "period_s", "rel_error_natural_frequency",
                "rel_error_damping_ratio", "rel_error_period", "z_natural_frequency", "z_damping_ratio", "level"};
    const HeadlineEstimate& h = r.headline;
    t.rows.push_back({std::string("measured"), cell(h.natural_frequency), cell(h.damping_ratio), cell(h.period_s), Cell{},
                      Cell{}, Cell{}, Cell{}, Cell{}, cell(measured_level(r))});
    if (!r.prediction) return t;
    for (const Compared& c : compared_rows(*r.prediction, h)) {
        const ModelRow& m = *c.model;
        t.rows.push_back({m.model, cell(m.natural_frequency), cell(m.damping_ratio), cell(m.period_s),
                          cell(c.rel_natural_frequency), cell(c.rel_damping_ratio), cell(c.rel_period),
                          cell(c.z_natural_frequency), cell(c.z_damping_ratio), cell(c.level)});
    }
    return t;
}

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

std::string identify_text(const IdentifyReport& r) {
    const identify::Run& run = *r.run;
    const Recording& rec = *r.recording;
    const Window& w = *r.window;
    const FlightTestSpec& spec = *r.spec;
    const identify::RunInput& in = *r.input;
    std::string out = trf("phugoid identify: {}\n", r.name);
    std::vector<std::string> ch;
    for (std::size_t q = 1; q < quantity_count; ++q)
        if (spec.columns[q]) ch.push_back(fmt::format("{} {}", quantity_names[q], spec.columns[q]->unit));
    out += trf("Data    {} ({}, {} rows, dt {} s, {}{}); {}\n", rec.file, rec.columns_layout ? tr("columns") : tr("table"), rec.rows, num(run.sample_interval_s, 4),
                       run.uniform ? tr("uniform") : tr("non-uniform"),
                       w.missing_ignored ? trf(", {} missing values outside the window ignored", w.missing_ignored) : "",
                       fmt::join(ch, ", "));
    out += trf("Window  {} - {} s ({}), {} samples, {} cycles\n", num(rec.time_s[w.first]), num(rec.time_s[w.last]),
                       w.automatic ? tr("auto") : tr("fixed"), w.samples(),
                       run.joint.channels.empty() ? std::string("-") : num(run.joint.cycles_in_window, 3));
    if (w.automatic)
        out += trf("        elevator held within {} deg of {} deg from {} s to {} s (settle {} s)\n",
                           num(spec.auto_window->tolerance_deg, 3), num(w.elevator_mid_deg, 4), num(w.run_start_s),
                           num(w.run_end_s), num(spec.auto_window->settle_s, 3));
    out += trf("Reference V0 {} m/s{}\n", run.reference_speed_mps ? num(*run.reference_speed_mps) : std::string("-"),
                       run.has_altitude ? trf(", H {} m (mean pressure altitude)", num(run.mean_altitude_m)) : "");
    const Fit& j = run.joint;
    out += trf("\nJoint fit ({}; shared sigma, omega_d; drift {})\n", channels_label(in.joint), drift_word(in.drift));
    if (!j.ok()) {
        out += trf("  refused ({}): {}\n", fit_status_code(j.status), fit_refusal_text(j));
    } else {
        Table t;
        // xgettext:no-c-format
        t.header = {"", tr("estimate"), tr("coloured 95%"), tr("white 95%")};
        auto row = [&](const char* label, identify::Quantity q, int digits) {
            t.rows.push_back({std::string(label), num(j.estimate.values[q], digits), interval_text(j.ci_coloured(q), digits),
                              interval_text(j.ci_white(q), digits)});
        };
        row(tr("wn [rad/s]"), q_natural_frequency, 5);
        row(tr("zeta"), q_damping_ratio, 3);
        row(tr("period T [s]"), q_period, 5);
        if (j.estimate.time_to_half_s()) row(tr("time to half [s]"), q_time_to_half, 4);
        else if (j.estimate.time_to_double_s())
            t.rows.push_back({std::string(tr("time to double [s]")), num(*j.estimate.time_to_double_s(), 4), std::string(""), std::string("")});
        out += to_text(t);
        out += trf("  coloured: Bartlett lag window {} lags, critical value {}\n", j.lags, num(j.critical, 4));
        Table terms;
        terms.header = {tr("channel"), tr("weight"), tr("offset"), tr("drift [/s]"), tr("amplitude"), tr("phase [deg]"), tr("rms"), tr("lag-1 rho")};
        for (std::size_t k = 0; k < in.joint.size(); ++k) {
            const identify::ChannelTerms& c = j.channels[k];
            terms.rows.push_back({channel_label(in.joint[k]), c.weight,
                                  c.offset, c.drift_per_s, c.amplitude, c.phase_deg, c.rms_residual, c.lag1_autocorrelation});
        }
        out += to_text(terms, 4);
    }
    {
        out += std::string("\n") + tr("Per channel") + "\n";
        Table t;
        // xgettext:no-c-format
        t.header = {tr("channel"), tr("wn [rad/s]"), tr("coloured 95%"), tr("zeta"), tr("coloured 95%"), tr("rms"), tr("lag-1 rho")};
        for (Channel c : in.channels) {
            const Fit& f = *run.single[c];
            const std::string label = channel_label(c);
            if (!f.ok()) {
                t.rows.push_back({label, std::string(fit_status_code(f.status)), Cell{}, Cell{}, Cell{}, Cell{}, Cell{}});
                continue;
            }
            t.rows.push_back({label, num(f.estimate.values[q_natural_frequency], 5), interval_text(f.ci_coloured(q_natural_frequency), 5),
                              num(f.estimate.values[q_damping_ratio], 3), interval_text(f.ci_coloured(q_damping_ratio), 3),
                              f.channels[0].rms_residual, f.channels[0].lag1_autocorrelation});
        }
        out += to_text(t, 3);
        if (run.spread)
            out += trf("  channel spread: W {} ({} dof), p {} - {}\n", num(run.spread->wald, 3), run.spread->dof,
                               num(run.spread->p_value, 2),
                               // xgettext:no-c-format
                               run.spread->p_value < 0.01 ? tr("the channels disagree (p < 0.01)") : tr("consistent (p >= 0.01)"));
    }
    {
        out += std::string("\n") + tr("Log decrement (peaks)") + "\n";
        Table t;
        t.header = {tr("channel"), tr("extrema"), tr("delta 1/2"), tr("wn [rad/s]"), tr("zeta"), tr("period T [s]")};
        for (Channel c : in.channels) {
            if (!run.peaks[c]) continue;
            const identify::Peaks& p = *run.peaks[c];
            if (p.status != identify::PeaksStatus::ok) {
                t.rows.push_back({std::string(channel_word(c)), static_cast<double>(p.extrema.size()), std::string(tr("too few extrema")), Cell{}, Cell{}, Cell{}});
                continue;
            }
            t.rows.push_back({std::string(channel_word(c)), static_cast<double>(p.extrema.size()), p.log_decrement_half,
                              p.natural_frequency, p.damping_ratio, p.period_s});
        }
        out += to_text(t, 5);
    }
    if (run.equation_error) {
        const auto& e = *run.equation_error;
        out += trf("\nEquation error (CG model's A; gamma from {})\n",
                           run.gamma_from_pitch ? tr("pitch - alpha") : tr("the altitude rate"));
        out += fmt::format("  U_V {} 1/s, Gamma_V {} 1/s, Gamma_H {} 1/(m s)   (R^2 {} and {})\n", num(e.U_V, 5),
                           num(e.Gamma_V, 5), num(e.Gamma_H, 5), num(e.r_squared_speed, 6), num(e.r_squared_gamma, 6));
        out += fmt::format("  A1 {} (+- {}), A2 {} (+- {}), A3 {} (+- {}); s1 {} 1/s\n", num(e.A1, 5), num(e.sd_A[0], 2),
                           num(e.A2, 5), num(e.sd_A[1], 2), num(e.A3, 5), num(e.sd_A[2], 2), num(e.roots.s1, 4));
        if (e.natural_frequency)
            out += trf("  phugoid: wn {} rad/s, zeta {}, T {} s\n", num(*e.natural_frequency, 5), num(*e.damping_ratio, 3),
                               num(*e.period_s, 5));
    }
    {
        std::vector<std::string> d;
        if (run.energy_ratio) d.push_back(trf("energy ratio {} (~ 1 expected)", num(*run.energy_ratio, 3)));
        if (run.H_over_V) d.push_back(trf("H/V {} m per unit V_hat", num(*run.H_over_V, 4)));
        if (run.phase_H_minus_V_deg) d.push_back(trf("phase H - V {} deg", num(*run.phase_H_minus_V_deg, 4)));
        if (run.alpha_over_pitch) d.push_back(trf("alpha/theta {}", num(*run.alpha_over_pitch, 3)));
        if (run.drift_next && run.drift_delta_zeta)
            d.push_back(trf("with a {} baseline zeta changes by {:+.2g}", drift_word(*run.drift_next), *run.drift_delta_zeta));
        if (!d.empty()) out += trf("\nDiagnostics  {}\n", fmt::format("{}", fmt::join(d, "; ")));
    }
    if (run.level) out += trf("MIL-F-8785C 3.2.1.2 phugoid: {}\n", level_statement(*run.level, true));
    if (r.prediction) {
        const Prediction& p = *r.prediction;
        const HeadlineEstimate& h = r.headline;
        out += trf("\nMeasured vs predicted phugoid (condition from the {}: {} m, {} m/s)\n", p.from_case ? tr("case") : tr("record"),
                           num(p.altitude_m, 5), num(p.speed_mps, 5));
        Table t;
        t.header = {tr("model"), tr("wn [rad/s]"), tr("zeta"), tr("T [s]"), tr("err wn"), tr("err zeta"), tr("err T"), tr("wn in CI"), tr("zeta in CI"), tr("level")};
        auto level_cell = [](const std::optional<double>& n) { return n ? fmt::format("{}", *n) : std::string("-"); };
        t.rows.push_back({trf("measured ({})", h.estimate), cell(h.natural_frequency), cell(h.damping_ratio), cell(h.period_s),
                          std::string("-"), std::string("-"), std::string("-"), std::string("-"), std::string("-"),
                          level_cell(measured_level(r))});
        auto yes = [](const std::optional<bool>& b) { return std::string(!b ? "-" : *b ? tr("yes") : tr("no")); };
        for (const Compared& c : compared_rows(p, h)) {
            const ModelRow& m = *c.model;
            t.rows.push_back({m.model, cell(m.natural_frequency), cell(m.damping_ratio), cell(m.period_s),
                              pct(c.rel_natural_frequency), pct(c.rel_damping_ratio), pct(c.rel_period),
                              yes(c.inside_natural_frequency), yes(c.inside_damping_ratio), level_cell(c.level)});
        }
        out += to_text(t, 5);
    }
    for (const identify::Warning& wn : run.warnings)
        out += trf("Warning: {}: {}\n", warning_code(wn.code), warning_text(wn, run, true));
    out += trf("Note: {}\n", tr("intervals cover sensor noise; turbulence during the run widens the true uncertainty (repeat the run)"));
    if (run.equation_error) out += trf("Note: {}\n", tr("equation-error damping is sensitive to channel time lags"));
    return out;
}

}  // namespace phugoid::io
