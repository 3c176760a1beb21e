// identify's report (the table format), in the report's language.
#include "io/render_identify.hpp"

#include <fmt/format.h>

#include <cmath>

#include "io/i18n.hpp"
#include "io/render_identify_parts.hpp"

namespace phugoid::io {

using namespace identify_parts;

namespace {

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
