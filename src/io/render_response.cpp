// The output of `phugoid response`, and the pieces `phugoid step` shares (io/render_history.hpp).
#include "io/render_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/i18n.hpp"
#include "io/render_history.hpp"

namespace phugoid::io {

namespace history {

using nlohmann::json;
using constants::rad_deg;

std::vector<Form> forms(double speed_mps) {
    return {{"dV_hat", 0, 1.0, "ΔV/V_e", false, true},
            {"dV_mps", 0, speed_mps, "ΔV [m/s]", true, true},
            {"dH_m", 1, 1.0, "ΔH [m]", true, true},
            {"gamma_rad", 2, 1.0, "γ [rad]", false, false},
            {"gamma_deg", 2, rad_deg, "γ [deg]", true, true}};
}

namespace {
// dalpha, q and dtheta, the states every 4-state form shares.
void add_four_state_angles(std::vector<Form>& fs) {
    fs.insert(fs.end(), {{"dalpha_rad", s4_alpha, 1.0, "Δα [rad]", false, false},
                         {"dalpha_deg", s4_alpha, rad_deg, "Δα [deg]", true, true},
                         {"q_rad_s", s4_q, 1.0, "q [rad/s]", false, false},
                         {"q_deg_s", s4_q, rad_deg, "q [deg/s]", true, true},
                         {"dtheta_rad", s4_theta, 1.0, "Δθ [rad]", false, false},
                         {"dtheta_deg", s4_theta, rad_deg, "Δθ [deg]", true, true}});
}
}  // namespace

FourStateNames etkin_names(double u0_mps) {
    FourStateNames n{"etkin", tr_later("Etkin & Reid's form"), "Δu", "u₀", true,
                     {{"du_mps", s4_speed, 1.0, "Δu [m/s]", true, true},
                      {"dV_hat", s4_speed, 1.0 / u0_mps, "Δu/u₀", false, true}},
                     {"u_mps", "dalpha_rad", "q_rad_s", "dtheta_rad"},
                     {"u_mps2", "dalpha_rad_per_s", "q_rad_s2", "dtheta_rad_per_s"}};
    add_four_state_angles(n.forms);
    return n;
}

FourStateNames dimensional_names(double V_mps) {
    FourStateNames n{"dimensional", tr_later("the dimensional-derivative model"), "ΔV", "V", false,
                     {{"dV_mps", s4_speed, 1.0, "ΔV [m/s]", true, true},
                      {"dV_hat", s4_speed, 1.0 / V_mps, "ΔV/V", false, true}},
                     {"V_mps", "dalpha_rad", "q_rad_s", "dtheta_rad"},
                     {"V_mps2", "dalpha_rad_per_s", "q_rad_s2", "dtheta_rad_per_s"}};
    add_four_state_angles(n.forms);
    return n;
}

std::vector<Form> full_forms(double speed_mps) {
    std::vector<Form> fs = forms(speed_mps);
    fs.insert(fs.end(), {{"dalpha_rad", 3, 1.0, "Δα [rad]", false, false},
                         {"dalpha_deg", 3, rad_deg, "Δα [deg]", true, true},
                         {"q_rad_s", 4, 1.0, "q [rad/s]", false, false},
                         {"q_deg_s", 4, rad_deg, "q [deg/s]", true, true}});
    return fs;
}

Table history_table(const std::vector<SeriesColumn>& columns, std::size_t samples) {
    Table t;
    for (const SeriesColumn& c : columns) t.header.push_back(c.name);
    t.rows.resize(samples);
    for (std::size_t k = 0; k < samples; ++k) {
        t.rows[k].reserve(columns.size());
        for (const SeriesColumn& c : columns) t.rows[k].push_back(c.at(k));
    }
    return t;
}

std::string number(double x) { return format_significant(x, digits); }

// 3 significant digits, without an exponent.
std::string percent(double share) {
    const double p = 100.0 * share;
    return std::abs(p) >= 1000.0 ? fmt::format("{:.0f} %", p) : fmt::format("{:.3g} %", p);
}

json optional_json(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

json columns_json(const Table& t) {
    json series = json::object();
    for (std::size_t j = 0; j < t.header.size(); ++j) {
        json column = json::array();
        for (const auto& row : t.rows) {
            const double* x = j < row.size() ? std::get_if<double>(&row[j]) : nullptr;
            column.push_back(x ? json(*x) : json(nullptr));
        }
        series[t.header[j]] = std::move(column);
    }
    return series;
}

json state_json(const Eigen::Vector3d& x) { return keyed_state_json<3>(x, state_keys); }
json state_json(const Vector5d& x) { return keyed_state_json<5>(x, full_state_keys); }
json state_json(const Vector4d& x, const FourStateNames& names) { return keyed_state_json<4>(x, names.state_keys); }

std::string horizon_text(const DefaultTimeGrid& d, bool translate);

json grid_json(const HistoryGrid& h) {
    return {{"t_end_s", h.grid.t_end_s},
            {"dt_s", h.grid.dt_s},
            {"samples", h.times.size()},
            {"default", h.default_used},
            {"default_t_end_s", h.default_grid.grid.t_end_s},
            {"default_dt_s", h.default_grid.grid.dt_s},
            {"default_rule", horizon_text(h.default_grid, false)},
            {"linear_stopped_at_s", optional_json(h.linear_stopped_s)}};
}

// The default horizon's rule in words: in the report's language, or in English (`translate`
// false) for the JSON's default_rule, which never changes with the language.
std::string horizon_text(const DefaultTimeGrid& d, bool translate) {
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    // Each format straight in snprintf: tr() is a format_arg function, so the compiler checks the
    // msgid's directives against the argument (-Wformat=2), and msgfmt --check each translation's.
    char text[200] = "";
    const double t = d.unrounded_horizon_s;
    switch (d.rule) {
        case HorizonRule::decay_to_1_percent:
            std::snprintf(text, sizeof text, tr("both modes decay to 1 %%: ln(100)/|slowest root| = %.4g s"), t);
            break;
        case HorizonRule::floor_5_periods:
            std::snprintf(text, sizeof text, tr("5 periods (the modes decay to 1 %% sooner, by %.4g s)"), t);
            break;
        case HorizonRule::cap_2_hours:
            std::snprintf(text, sizeof text, tr("capped at 2 h (decay to 1 %% or 10 periods would take %.4g s)"), t);
            break;
        case HorizonRule::neutral_10_periods:
            return tr("10 periods: a mode is neutral (a root with zero real part) and never decays");
        case HorizonRule::unstable_10_periods:
            return tr("10 periods: a mode grows (unstable)");
        case HorizonRule::grows_100_fold:
            std::snprintf(text, sizeof text,
                          tr("a root grows (unstable): ln(100)/its growth rate = %.4g s, a 100-fold growth"), t);
            break;
    }
    return text;
}

std::string grid_text(const HistoryGrid& h) {
    std::string text =
        trf("Time grid: 0 to {} s by {} s, {} samples", number(h.grid.t_end_s), number(h.grid.dt_s), h.times.size());
    if (h.default_used) text += trf(" (default horizon: {})", horizon_text(h.default_grid, true));
    if (h.linear_stopped_s)
        text += "\n" + trf("LINEAR HISTORY STOPPED at t = {} s: a growing mode took the scaled state past {}; the "
                           "later samples are left empty",
                           number(*h.linear_stopped_s), format_significant(linear_history_limit, 1));
    return text + '\n';
}

namespace {

const char* simulation_status_name(SimulationStatus s) {
    switch (s) {
        case SimulationStatus::ok: return "ok";
        case SimulationStatus::left_atmosphere: return "left_atmosphere";
        case SimulationStatus::speed_collapsed: return "speed_collapsed";
        case SimulationStatus::alpha_beyond_90: return "alpha_beyond_90";
        case SimulationStatus::not_finite: return "not_finite";
        case SimulationStatus::too_many_steps: return "too_many_steps";
    }
    return "not_finite";
}

// Why a nonlinear history stopped, and when: "WHAT at t = T s; the nonlinear history stops there"
// (English, as the README promises for the solvers' messages).
std::string stop_text(SimulationStatus status, double t) {
    const char* what = "";
    switch (status) {
        case SimulationStatus::ok: return {};
        case SimulationStatus::left_atmosphere: what = "the altitude left the ISA's range (-5000 m to 84852 m)"; break;
        case SimulationStatus::speed_collapsed: what = "the speed fell below 5 % of V_e"; break;
        case SimulationStatus::alpha_beyond_90: what = "the angle of attack passed 90 deg"; break;
        case SimulationStatus::not_finite: what = "the state is no longer finite"; break;
        case SimulationStatus::too_many_steps: what = "the integrator took too many steps"; break;
    }
    char text[160];
    std::snprintf(text, sizeof text, "%s at t = %.4g s; the nonlinear history stops there", what, t);
    return text;
}

// Every `stride`-th sample and the last one, at most about 20 rows: the history a person reads.
std::vector<std::size_t> sampled_rows(std::size_t n) {
    std::vector<std::size_t> rows;
    if (n == 0) return rows;
    const std::size_t stride = std::max<std::size_t>(1, (n + 19) / 20);
    for (std::size_t k = 0; k < n; k += stride) rows.push_back(k);
    // The loop's last row is (n - 1) / stride * stride (not rows.back(), which GCC's
    // -Wnull-dereference reads as possibly of an empty vector).
    if ((n - 1) % stride != 0) rows.push_back(n - 1);
    return rows;
}

}  // namespace

json integrator_json(const Simulation& sim) {
    return {{"status", simulation_status_name(sim.status)},
            {"message", sim.status == SimulationStatus::ok ? json(nullptr) : json(stop_text(sim.status, sim.stopped_at_s))},
            {"method", "Boost.Odeint runge_kutta_dopri5, controlled, dense output"},
            {"relative_tolerance", sim.relative_tolerance},
            {"absolute_tolerance_scaled", sim.absolute_tolerance},
            {"claimed_accuracy", integrator_accuracy},
            {"steps", sim.steps},
            {"evaluations", sim.evaluations}};
}

std::string integrator_text(const Simulation& sim) {
    std::string text =
        trf("  nonlinear: the notes' equations (1) integrated by Boost.Odeint's Dormand–Prince 5(4), tolerance {} "
            "({} steps); error below {} of the motion's size",
            format_significant(sim.relative_tolerance, 3), sim.steps, format_significant(integrator_accuracy, 1));
    if (sim.status != SimulationStatus::ok)
        text += "\n  " + trf("NONLINEAR HISTORY STOPPED: {}", stop_text(sim.status, sim.stopped_at_s));
    return text;
}

json integrator_json(const FullSimulation& sim, double tolerance) {
    return {{"status", simulation_status_name(sim.status)},
            {"message", sim.ok() ? json(nullptr) : json(stop_text(sim.status, sim.stopped_at_s))},
            {"equations", "full nonlinear longitudinal equations (docs/model.md §4.2)"},
            {"method", "Boost.Odeint runge_kutta_dopri5, controlled, dense output"},
            {"relative_tolerance", tolerance}};
}

std::string integrator_text(const FullSimulation& sim, double tolerance) {
    std::string text =
        trf("  nonlinear: the full model's nonlinear equations integrated by Boost.Odeint's Dormand–Prince 5(4), "
            "tolerance {}",
            format_significant(tolerance, 3));
    if (!sim.ok()) text += "\n  " + trf("NONLINEAR HISTORY STOPPED: {}", stop_text(sim.status, sim.stopped_at_s));
    return text;
}

std::string initial_text(const Eigen::Vector3d& x0, double V) {
    return fmt::format("ΔV = {} m/s (ΔV/V_e = {}), ΔH = {} m, γ = {} deg", number(x0(0) * V), number(x0(0)), number(x0(1)),
                       number(x0(2) * rad_deg));
}

std::string initial_text(const Vector5d& x0, double V) {
    return initial_text(Eigen::Vector3d(x0(0), x0(1), x0(2)), V) +
           fmt::format(", Δα = {} deg, q = {} deg/s", number(x0(3) * rad_deg), number(x0(4) * rad_deg));
}

std::string initial_text(const Vector4d& x0, const FourStateNames& names) {
    return fmt::format("{} = {} m/s, Δα = {} deg, q = {} deg/s, Δθ = {} deg", names.speed, number(x0(s4_speed)),
                       number(x0(s4_alpha) * rad_deg), number(x0(s4_q) * rad_deg), number(x0(s4_theta) * rad_deg));
}

std::string sampled_history_text(const Table& all, const std::vector<Form>& fs, bool nonlinear, const char* more) {
    // t and the forms marked `read`, linear then nonlinear, taken from the full table by column name.
    std::vector<std::string> names{"t_s"};
    Table t;
    t.header.emplace_back("t [s]");
    for (const Form& f : fs)
        if (f.read) {
            names.emplace_back(f.name);
            t.header.emplace_back(f.label);
        }
    if (nonlinear)
        for (const Form& f : fs)
            if (f.read) {
                names.push_back(std::string(f.name) + "_nonlinear");
                t.header.push_back(trf("{} nonlinear", f.label));
            }
    std::vector<std::size_t> columns;
    for (const std::string& name : names)
        columns.push_back(static_cast<std::size_t>(std::find(all.header.begin(), all.header.end(), name) - all.header.begin()));
    for (std::size_t k : sampled_rows(all.rows.size())) {
        auto& row = t.rows.emplace_back();
        for (std::size_t j : columns) row.push_back(all.rows[k][j]);
    }
    t.title =
        trf("History ({} of the {} samples; --format csv for all of them{})", t.rows.size(), all.rows.size(), more);
    return to_text(t, digits);
}

}  // namespace history

namespace {

using nlohmann::json;
using namespace history;

std::string four(double x) { return fmt::format("{:#.4g}", x); }

// The largest |x| of each form, and when: {"dV_mps": {"value", "t_s"}, ...}.
template <std::size_t N>
json peaks_json(const std::vector<Form>& fs, const std::array<Peak, N>& p) {
    json o;
    for (const Form& f : fs) {
        const Peak& q = p[static_cast<std::size_t>(f.var)];
        o[f.name] = {{"value", q.value * f.factor}, {"t_s", q.t_s}};
    }
    return o;
}

// The JSON summary's peaks: linear, nonlinear and their largest difference.
template <typename Run>
json peaks_summary(const std::vector<Form>& fs, const Run& run) {
    json summary;
    summary["peaks_linear"] = peaks_json(fs, run.linear_peaks);
    summary["peaks_nonlinear"] = run.nonlinear_peaks ? peaks_json(fs, *run.nonlinear_peaks) : json(nullptr);
    summary["max_difference"] = run.max_difference ? peaks_json(fs, *run.max_difference) : json(nullptr);
    return summary;
}

// The peak excursion of each form a person reads, linear and (with the nonlinear run) nonlinear.
template <typename Run>
Table peaks_table(const std::vector<Form>& fs, const Run& run) {
    Table p{
        tr("Peak excursions (the largest |x| over the history, and when)"), {"", tr("linear"), tr("at [s]")}, {}, {}};
    if (run.nonlinear)
        p.header.insert(p.header.end(), {tr("nonlinear"), tr("at [s]"), tr("max |nonlinear − linear|"), tr("at [s]"),
                                         tr("of the peak")});
    for (const Form& form : fs) {
        if (!form.read) continue;
        const auto v = static_cast<std::size_t>(form.var);
        const Peak& lin = run.linear_peaks[v];
        std::vector<Cell> row{std::string(form.label), lin.value * form.factor, lin.t_s};
        if (run.nonlinear) {
            const Peak& nl = (*run.nonlinear_peaks)[v];
            const Peak& d = (*run.max_difference)[v];
            row.insert(row.end(), {nl.value * form.factor, nl.t_s, std::abs(d.value) * form.factor, d.t_s});
            if (lin.value != 0.0)
                row.emplace_back(percent(std::abs(d.value / lin.value)));
            else
                row.emplace_back();  // no share of a zero peak
        }
        p.rows.push_back(std::move(row));
    }
    return p;
}

json full_roots_json(const FullModes& modes) {
    auto mode_json = [](const Mode& m) {
        return json{{"kind", m.kind == ModeKind::oscillatory ? "oscillatory" : "real"},
                    {"eigenvalues", {{{"re", m.eigenvalues[0].real()}, {"im", m.eigenvalues[0].imag()}},
                                     {{"re", m.eigenvalues[1].real()}, {"im", m.eigenvalues[1].imag()}}}},
                    {"period_s", optional_json(m.period_s)},
                    {"damping_ratio", optional_json(m.damping_ratio)}};
    };
    return {{"height", modes.height ? json(modes.height->eigenvalue) : json(nullptr)},
            {"phugoid", mode_json(modes.phugoid)},
            {"short_period", mode_json(modes.short_period)}};
}

}  // namespace

Table response_table(const Analysis& an, const ResponseRun& run) {
    const std::vector<Form> fs = forms(an.model->speed_mps);
    std::vector<SeriesColumn> columns = linear_columns(fs, run.times, run.linear.total);
    for (const Form& f : fs) {
        columns.push_back(form_column(std::string(f.name) + "_aperiodic", run.linear.aperiodic, f));
        columns.push_back(form_column(std::string(f.name) + "_oscillatory", run.linear.oscillatory, f));
    }
    if (run.nonlinear) add_nonlinear_columns(columns, fs, run.nonlinear->states);
    return history_table(columns, run.times.size());
}

json response_json(const Analysis& an, const ResponseRun& run, std::size_t perturbation) {
    const std::vector<Form> fs = forms(an.model->speed_mps);
    json j;
    j["name"] = an.name;
    j["perturbation"] = perturbation;
    j["initial"] = state_json(run.x0);
    j["time_grid"] = grid_json(run);
    const Roots& r = an.roots;
    const bool osc = r.kind == RootsKind::oscillatory;
    j["roots"] = {{"kind", osc ? "oscillatory" : "real"},
                  {"s1", r.s1},
                  {"a", osc ? json(r.a) : json(nullptr)},
                  {"b", osc ? json(r.b) : json(nullptr)},
                  {"period_s", optional_json(an.modes.period_s)}};
    json summary = peaks_summary(fs, run);
    json aperiodic = json::array(), phugoid = json::array();
    for (const DecayPoint& d : run.decay.aperiodic) aperiodic.push_back({{"t_s", d.t_s}, {"t_min", d.t_s / 60.0}, {"value", d.value}});
    for (const DecayPoint& d : run.decay.phugoid) phugoid.push_back({{"periods", d.periods}, {"t_s", d.t_s}, {"value", d.value}});
    summary["decay_aperiodic"] = aperiodic;
    summary["decay_phugoid"] = osc ? phugoid : json(nullptr);
    j["summary"] = summary;
    j["nonlinear"] = run.nonlinear ? integrator_json(*run.nonlinear) : json(nullptr);
    j["series"] = columns_json(response_table(an, run));
    return j;
}

std::string response_text(const Analysis& an, const ResponseRun& run, std::size_t perturbation) {
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = forms(V);
    std::string out =
        trf("phugoid response: {}, perturbation {}: {}", an.name, perturbation, initial_text(run.x0, V)) + '\n';
    out += grid_text(run) + '\n';

    Table p = peaks_table(fs, run);
    if (run.nonlinear) p.note = integrator_text(*run.nonlinear);
    out += to_text(p, digits) + '\n';

    const Roots& r = an.roots;
    Table a{trf("Aperiodic mode e^(s1 t), s1 = {} 1/s (the notes' App. 1 table)", number(r.s1)), {"t"}, {}, {}};
    std::vector<Cell> values{std::string("e^(s1 t)")};
    for (const DecayPoint& d : run.decay.aperiodic) {
        a.header.push_back(fmt::format("{} min", number(d.t_s / 60.0)));
        values.emplace_back(four(d.value));
    }
    a.rows.push_back(std::move(values));
    if (r.s1 == 0.0) a.note = tr("  s1 = 0: the aperiodic mode neither decays nor grows (neutral)");
    out += to_text(a, digits) + '\n';
    if (!run.decay.phugoid.empty()) {
        Table o{trf("Phugoid envelope e^(at) at whole periods (= e^(at) cos bt there), a = {} 1/s, T = {} s",
                    number(r.a), number(*an.modes.period_s)),
                {"t"},
                {},
                {}};
        std::vector<Cell> times{std::string("t [s]")}, envelope{std::string("e^(at)")};
        for (const DecayPoint& d : run.decay.phugoid) {
            o.header.push_back(d.periods == 1.0 ? std::string("T") : fmt::format("{}T", number(d.periods)));
            times.emplace_back(format_significant(d.t_s, 5));
            envelope.emplace_back(four(d.value));
        }
        o.rows.push_back(std::move(times));
        o.rows.push_back(std::move(envelope));
        out += to_text(o, digits) + '\n';
    } else {
        out += std::string(tr("Three real roots: no phugoid oscillation, no period table.")) + "\n\n";
    }
    return out +
           sampled_history_text(response_table(an, run), fs, run.nonlinear.has_value(), tr(", with each mode's share"));
}

Table full_response_table(const Analysis& an, const FullResponseRun& run) {
    return state_history_table(full_forms(an.model->speed_mps), run.times, run.linear, run.nonlinear);
}

json full_response_json(const Analysis& an, const FullAnalysis& full, const FullResponseRun& run, std::size_t perturbation) {
    json j;
    j["name"] = an.name;
    j["model"] = "full";
    j["perturbation"] = perturbation;
    j["initial"] = state_json(run.x0);
    j["time_grid"] = grid_json(run);
    j["roots"] = full_roots_json(full.modes);
    j["summary"] = peaks_summary(full_forms(an.model->speed_mps), run);
    j["nonlinear"] = run.nonlinear ? integrator_json(*run.nonlinear, run.tolerance) : json(nullptr);
    j["series"] = columns_json(full_response_table(an, run));
    return j;
}

std::string full_response_text(const Analysis& an, const FullAnalysis& full, const FullResponseRun& run,
                               std::size_t perturbation) {
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = full_forms(V);
    std::string out = trf("phugoid response: {}, full model (5 states), perturbation {}: {}", an.name, perturbation,
                          initial_text(run.x0, V)) +
                      '\n';
    out += grid_text(run);
    const Mode& ph = full.modes.phugoid;
    if (ph.period_s)
        out += trf("Phugoid {} ± {}i 1/s (T = {} s), height root {} 1/s", number(ph.eigenvalues[0].real()),
                   number(std::abs(ph.eigenvalues[0].imag())), number(*ph.period_s),
                   number(full.modes.height ? full.modes.height->eigenvalue : 0.0)) +
               '\n';
    out += '\n';

    Table p = peaks_table(fs, run);
    if (run.nonlinear) p.note = integrator_text(*run.nonlinear, run.tolerance);
    out += to_text(p, digits) + '\n';
    return out + sampled_history_text(full_response_table(an, run), fs, run.nonlinear.has_value());
}

Table four_state_response_table(const FourStateView& v, const FourStateResponseRun& run) {
    return state_history_table(v.names.forms, run.times, run.linear, run.nonlinear);
}

json four_state_response_json(const Analysis& an, const FourStateView& v, const FourStateResponseRun& run,
                              std::size_t perturbation) {
    json j;
    j["name"] = an.name;
    j["model"] = v.names.model;
    j["perturbation"] = perturbation;
    j["initial"] = state_json(run.x0, v.names);
    j["time_grid"] = grid_json(run);
    j["roots"] = full_roots_json(v.form.modes);
    j["summary"] = peaks_summary(v.names.forms, run);
    j["nonlinear"] = nullptr;
    j["series"] = columns_json(four_state_response_table(v, run));
    return j;
}

std::string four_state_response_text(const Analysis& an, const FourStateView& v, const FourStateResponseRun& run,
                                     std::size_t perturbation) {
    std::string out = trf("phugoid response: {}, {} (4 states), perturbation {}: {} = {} m/s, Δθ = {} deg", an.name,
                          tr(v.names.title), perturbation, v.names.speed, number(run.x0(s4_speed)),
                          number(run.x0(s4_theta) * rad_deg)) +
                      '\n';
    out += grid_text(run);
    const Mode& ph = v.form.modes.phugoid;
    if (ph.period_s)
        out += trf("Phugoid {} ± {}i 1/s (T = {} s)", number(ph.eigenvalues[0].real()),
                   number(std::abs(ph.eigenvalues[0].imag())), number(*ph.period_s)) +
               '\n';
    out += '\n' + to_text(peaks_table(v.names.forms, run), digits) + '\n';
    return out + sampled_history_text(four_state_response_table(v, run), v.names.forms, false);
}

}  // namespace phugoid::io
