// identify's words (the refusals, warnings and level statements), its headline estimate and its CSV
// tables (summary, fit, comparison), and the pieces its JSON and report share (render_identify_parts).
#include "io/render_identify.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "core/relative_error.hpp"
#include "io/i18n.hpp"
#include "io/render_identify_parts.hpp"

namespace phugoid::io {

using namespace identify_parts;

namespace {

std::string channels_joined(const std::vector<Channel>& c, std::string_view sep) {
    std::vector<std::string_view> names;
    for (Channel ch : c) names.push_back(channel_name(ch));
    return fmt::format("{}", fmt::join(names, sep));
}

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

}  // namespace

namespace identify_parts {

std::string num(double x, int digits) { return format_significant(x, digits); }

std::string_view drift_name(identify::Drift d) {
    switch (d) {
        case identify::Drift::constant: return "constant";
        case identify::Drift::linear: return "linear";
        case identify::Drift::quadratic: return "quadratic";
    }
    return "linear";
}

int level_number(FlyingQualitiesLevel l) { return static_cast<int>(l) + 1; }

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

}  // namespace identify_parts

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
    const auto hi = L.ends[0].level, lo = L.ends[1].level;
    const std::string ci = fmt::format("[{}, {}]", num(L.damping_ratio_ci[0], 3), num(L.damping_ratio_ci[1], 3));
    if (hi == lo) {
        switch (hi) {
            case FlyingQualitiesLevel::level_1:
                // xgettext:no-c-format
                return tr_if(translate, "Level 1: the whole 95 % interval of zeta {} lies above 0.04", ci);
            case FlyingQualitiesLevel::level_2:
                // xgettext:no-c-format
                return tr_if(translate, "Level 2: the whole 95 % interval of zeta {} lies below 0.04 (and above 0)", ci);
            default: {
                const std::string n =
                    hi == FlyingQualitiesLevel::level_3 ? tr_if(translate, "Level 3") : tr_if(translate, "below Level 3");
                // xgettext:no-c-format
                return tr_if(translate, "{}: the whole 95 % interval of zeta {} lies below 0", n, ci);
            }
        }
    }
    const int a = level_number(hi), b = level_number(lo);
    const std::string boundary = hi == FlyingQualitiesLevel::level_1 ? "0.04" : tr_if(translate, "a boundary");
    // xgettext:no-c-format
    return tr_if(translate, "Level {} or {}: the 95 % interval of zeta {} straddles {}", a, b, ci, boundary);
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


}  // namespace phugoid::io
