// The output of `phugoid response` and `phugoid step`.
#include "io/render_response.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "core/constants.hpp"

namespace phugoid::io {
namespace {

using nlohmann::json;
using constants::rad_deg;
constexpr int digits = 6;

// One output form of a state variable: dV_hat, dV_mps, dH_m, gamma_rad, gamma_deg.
struct Form {
    const char* name;
    Eigen::Index var;
    double factor;
    const char* label;  // for the human table
    bool read;          // a form a person reads (m/s, m and degrees): in the sampled history
    bool summary;       // in the step's tables
};

std::vector<Form> forms(double speed_mps) {
    return {{"dV_hat", 0, 1.0, "ΔV/V_e", false, true},
            {"dV_mps", 0, speed_mps, "ΔV [m/s]", true, true},
            {"dH_m", 1, 1.0, "ΔH [m]", true, true},
            {"gamma_rad", 2, 1.0, "γ [rad]", false, false},
            {"gamma_deg", 2, rad_deg, "γ [deg]", true, true}};
}

// The full model's forms: the CG ones, then dalpha and q.
std::vector<Form> full_forms(double speed_mps) {
    std::vector<Form> fs = forms(speed_mps);
    fs.insert(fs.end(), {{"dalpha_rad", 3, 1.0, "Δα [rad]", false, false},
                         {"dalpha_deg", 3, rad_deg, "Δα [deg]", true, true},
                         {"q_rad_s", 4, 1.0, "q [rad/s]", false, false},
                         {"q_deg_s", 4, rad_deg, "q [deg/s]", true, true}});
    return fs;
}

// A column of a history table: its name and its cell at sample k.
struct Column {
    std::string name;
    std::function<Cell(std::size_t)> at;
};

Table history_table(const std::vector<Column>& columns, std::size_t samples) {
    Table t;
    for (const Column& c : columns) t.header.push_back(c.name);
    t.rows.resize(samples);
    for (std::size_t k = 0; k < samples; ++k) {
        t.rows[k].reserve(columns.size());
        for (const Column& c : columns) t.rows[k].push_back(c.at(k));
    }
    return t;
}

// Form f of the history x: empty cells where x has no sample k (after an early stop, or no shares).
template <typename State>
Column form_column(std::string name, const std::vector<State>& x, const Form& f) {
    return {std::move(name), [&x, f](std::size_t k) { return k < x.size() ? Cell(x[k](f.var) * f.factor) : Cell(); }};
}

// t_s, then each form of the linear history x.
template <typename State>
std::vector<Column> linear_columns(const std::vector<Form>& fs, const std::vector<double>& times,
                                   const std::vector<State>& x) {
    std::vector<Column> columns{{"t_s", [&times](std::size_t k) { return Cell(times[k]); }}};
    for (const Form& f : fs) columns.push_back(form_column(f.name, x, f));
    return columns;
}

template <typename State>
void add_nonlinear_columns(std::vector<Column>& columns, const std::vector<Form>& fs, const std::vector<State>& states) {
    for (const Form& f : fs) columns.push_back(form_column(std::string(f.name) + "_nonlinear", states, f));
}

std::string number(double x) { return format_significant(x, digits); }

json optional_json(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

// A table's columns as arrays, keyed by the header: the JSON series.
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

json state_json(const Eigen::Vector3d& x) { return {{"V_hat", x(0)}, {"H_m", x(1)}, {"gamma_rad", x(2)}}; }

json grid_json(const HistoryGrid& h) {
    return {{"t_end_s", h.grid.t_end_s},
            {"dt_s", h.grid.dt_s},
            {"samples", h.times.size()},
            {"default", h.default_used},
            {"default_t_end_s", h.default_grid.grid.t_end_s},
            {"default_dt_s", h.default_grid.grid.dt_s},
            {"default_rule", describe(h.default_grid)}};
}

std::string grid_text(const HistoryGrid& h) {
    std::string text =
        fmt::format("Time grid: 0 to {} s by {} s, {} samples", number(h.grid.t_end_s), number(h.grid.dt_s), h.times.size());
    if (h.default_used) text += fmt::format(" (default horizon: {})", describe(h.default_grid));
    return text + '\n';
}

const char* simulation_status_name(SimulationStatus s) {
    switch (s) {
        case SimulationStatus::ok: return "ok";
        case SimulationStatus::left_atmosphere: return "left_atmosphere";
        case SimulationStatus::speed_collapsed: return "speed_collapsed";
        case SimulationStatus::not_finite: return "not_finite";
        case SimulationStatus::too_many_steps: return "too_many_steps";
    }
    return "not_finite";
}

json integrator_json(const Simulation& sim) {
    return {{"status", simulation_status_name(sim.status)},
            {"message", sim.status == SimulationStatus::ok ? json(nullptr) : json(sim.message)},
            {"method", "Boost.Odeint runge_kutta_dopri5, controlled, dense output"},
            {"relative_tolerance", sim.relative_tolerance},
            {"absolute_tolerance_scaled", sim.absolute_tolerance},
            {"claimed_accuracy", integrator_accuracy},
            {"steps", sim.steps},
            {"evaluations", sim.evaluations}};
}

std::string integrator_text(const Simulation& sim) {
    std::string text = fmt::format(
        "  nonlinear: the notes' equations (1) integrated by Boost.Odeint's Dormand–Prince 5(4), tolerance {} "
        "({} steps); error below {} of the motion's size",
        format_significant(sim.relative_tolerance, 3), sim.steps, format_significant(integrator_accuracy, 1));
    if (sim.status != SimulationStatus::ok) text += "\n  NONLINEAR HISTORY STOPPED: " + sim.message;
    return text;
}

// Every `stride`-th sample and the last one, at most about 20 rows: the history a person reads.
std::vector<std::size_t> sampled_rows(std::size_t n) {
    std::vector<std::size_t> rows;
    if (n == 0) return rows;
    const std::size_t stride = std::max<std::size_t>(1, (n + 19) / 20);
    for (std::size_t k = 0; k < n; k += stride) rows.push_back(k);
    if (rows.back() != n - 1) rows.push_back(n - 1);
    return rows;
}

// The history a person reads: t and the forms marked `read`, linear then (from a run with the
// nonlinear columns) nonlinear, taken from the full table by column name.
Table sampled_history(const Table& full, const std::vector<Form>& fs, bool nonlinear) {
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
                t.header.push_back(std::string(f.label) + " nonlinear");
            }
    std::vector<std::size_t> columns;
    for (const std::string& name : names)
        columns.push_back(static_cast<std::size_t>(std::find(full.header.begin(), full.header.end(), name) - full.header.begin()));
    for (std::size_t k : sampled_rows(full.rows.size())) {
        auto& row = t.rows.emplace_back();
        for (std::size_t j : columns) row.push_back(full.rows[k][j]);
    }
    return t;
}

std::string initial_text(const Eigen::Vector3d& x0, double V) {
    return fmt::format("ΔV = {} m/s (ΔV/V_e = {}), ΔH = {} m, γ = {} deg", number(x0(0) * V), number(x0(0)), number(x0(1)),
                       number(x0(2) * rad_deg));
}

// A share as a percentage, 3 significant digits, without an exponent: "0.271 %", "1897 %".
std::string percent(double share) {
    const double p = 100.0 * share;
    return std::abs(p) >= 1000.0 ? fmt::format("{:.0f} %", p) : fmt::format("{:.3g} %", p);
}

std::string four(double x) { return fmt::format("{:#.4g}", x); }

}  // namespace

// ---- phugoid response ----

Table response_table(const Analysis& an, const ResponseRun& run) {
    const std::vector<Form> fs = forms(an.model->speed_mps);
    std::vector<Column> columns = linear_columns(fs, run.times, run.linear.total);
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
    auto peaks_json = [&](const std::array<Peak, 3>& p) {
        json o;
        for (const Form& f : fs) {
            const Peak& q = p[static_cast<std::size_t>(f.var)];
            o[f.name] = {{"value", q.value * f.factor}, {"t_s", q.t_s}};
        }
        return o;
    };
    json summary;
    summary["peaks_linear"] = peaks_json(run.linear_peaks);
    summary["peaks_nonlinear"] = run.nonlinear_peaks ? peaks_json(*run.nonlinear_peaks) : json(nullptr);
    summary["max_difference"] = run.max_difference ? peaks_json(*run.max_difference) : json(nullptr);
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
    std::string out = fmt::format("phugoid response: {}, perturbation {}: {}\n", an.name, perturbation, initial_text(run.x0, V));
    out += grid_text(run) + '\n';

    Table p{"Peak excursions (the largest |x| over the history, and when)", {"", "linear", "at [s]"}, {}, {}};
    if (run.nonlinear)
        p.header.insert(p.header.end(), {"nonlinear", "at [s]", "max |nonlinear − linear|", "at [s]", "of the peak"});
    for (const Form& form : fs) {
        if (!form.read) continue;
        const auto v = static_cast<std::size_t>(form.var);
        const Peak& lin = run.linear_peaks[v];
        std::vector<Cell> row{std::string(form.label), lin.value * form.factor, lin.t_s};
        if (run.nonlinear) {
            const Peak& nl = (*run.nonlinear_peaks)[v];
            const Peak& d = (*run.max_difference)[v];
            row.insert(row.end(), {nl.value * form.factor, nl.t_s, std::abs(d.value) * form.factor, d.t_s});
            row.emplace_back(lin.value != 0.0 ? Cell(percent(std::abs(d.value / lin.value))) : Cell());
        }
        p.rows.push_back(std::move(row));
    }
    if (run.nonlinear) p.note = integrator_text(*run.nonlinear);
    out += to_text(p, digits) + '\n';

    const Roots& r = an.roots;
    Table a{fmt::format("Aperiodic mode e^(s1 t), s1 = {} 1/s (the notes' App. 1 table)", number(r.s1)), {"t"}, {}, {}};
    std::vector<Cell> values{std::string("e^(s1 t)")};
    for (const DecayPoint& d : run.decay.aperiodic) {
        a.header.push_back(fmt::format("{} min", number(d.t_s / 60.0)));
        values.emplace_back(four(d.value));
    }
    a.rows.push_back(std::move(values));
    if (r.s1 == 0.0) a.note = "  s1 = 0: the aperiodic mode neither decays nor grows (neutral)";
    out += to_text(a, digits) + '\n';
    if (!run.decay.phugoid.empty()) {
        Table o{fmt::format("Phugoid envelope e^(at) at whole periods (= e^(at) cos bt there), a = {} 1/s, T = {} s",
                            number(r.a), number(*an.modes.period_s)),
                {"t"}, {}, {}};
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
        out += "Three real roots: no phugoid oscillation, no period table.\n\n";
    }

    const Table full = response_table(an, run);
    Table h = sampled_history(full, fs, run.nonlinear.has_value());
    h.title = fmt::format("History ({} of the {} samples; --format csv for all of them, with each mode's share)",
                          h.rows.size(), full.rows.size());
    out += to_text(h, digits);
    return out;
}

// ---- phugoid step ----

Table step_table(const Analysis& an, const StepRun& run) {
    const std::vector<Form> fs = forms(an.model->speed_mps);
    std::vector<Column> columns = linear_columns(fs, run.times, run.history);
    if (run.nonlinear) add_nonlinear_columns(columns, fs, run.nonlinear->states);
    return history_table(columns, run.times.size());
}

namespace {

const char* retrim_status_name(RetrimStatus s) {
    switch (s) {
        case RetrimStatus::ok: return "ok";
        case RetrimStatus::not_converged: return "not_converged";
        case RetrimStatus::no_equilibrium: return "no_equilibrium";
    }
    return "no_equilibrium";
}

const char* const state_keys[3] = {"V_hat", "H_m", "gamma_rad"};

}  // namespace

json step_json(const Analysis& an, const StepRun& run) {
    const StepResponse& s = run.response;
    const double V = an.model->speed_mps;
    json j;
    j["name"] = an.name;
    j["control"] = {{"dalpha_rad", s.control(0)}, {"dalpha_deg", s.control(0) * rad_deg}, {"dthrust", s.control(1)}};
    j["initial"] = state_json(s.x0);
    j["singular"] = s.singular;
    json steady, rates;
    for (std::size_t i = 0; i < 3; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        steady[state_keys[i]] = s.settles[i] ? json(s.steady_state(k)) : json(nullptr);
    }
    j["steady_state"] = steady;
    j["steady_state_V_mps"] = s.settles[0] ? json(s.steady_state(0) * V) : json(nullptr);
    j["steady_state_gamma_deg"] = s.settles[2] ? json(s.steady_state(2) * rad_deg) : json(nullptr);
    if (s.singular) {
        j["steady_rates"] = {{"V_hat_per_s", s.rates(0)}, {"H_mps", s.rates(1)}, {"gamma_rad_per_s", s.rates(2)}};
        j["asymptote_at_t0"] = state_json(s.steady_state);
        j["explanation"] = s.explanation;
    } else {
        j["steady_rates"] = nullptr;
        j["asymptote_at_t0"] = nullptr;
        j["explanation"] = nullptr;
    }
    j["settling_band"] = settling_band;
    j["settling_time_s"] = optional_json(run.settling_time_s);
    json vars;
    for (std::size_t i = 0; i < 3; ++i) {
        const StepMetrics& m = run.metrics[i];
        const auto k = static_cast<Eigen::Index>(i);
        if (!s.settles[i]) {
            vars[state_keys[i]] = {{"start", s.x0(k)}, {"steady", nullptr}, {"rate_per_s", s.rates(k)}, {"change", nullptr},
                                   {"peak", nullptr}, {"peak_time_s", nullptr}, {"overshoot", nullptr}, {"settling_time_s", nullptr}};
            continue;
        }
        vars[state_keys[i]] = {{"start", s.x0(k)},
                               {"steady", s.steady_state(k)},
                               {"rate_per_s", 0.0},
                               {"change", m.change},
                               {"peak", optional_json(m.peak_value)},
                               {"peak_time_s", optional_json(m.peak_time_s)},
                               {"overshoot", optional_json(m.overshoot)},
                               {"settling_time_s", optional_json(m.settling_time_s)}};
    }
    j["variables"] = vars;
    j["time_grid"] = grid_json(run);
    if (run.nonlinear) {
        json nl = integrator_json(*run.nonlinear);
        const Simulation& sim = *run.nonlinear;
        nl["end_state"] = sim.states.size() == run.times.size() ? state_json(sim.states.back()) : json(nullptr);
        nl["end_time_s"] = run.times.back();
        const Retrim& rt = *run.retrim;
        json retrim = {{"status", retrim_status_name(rt.status)},
                       {"message", rt.message.empty() ? json(nullptr) : json(rt.message)},
                       {"iterations", rt.iterations},
                       {"residual_g", rt.residual}};
        if (rt.status == RetrimStatus::ok) {
            retrim["state"] = state_json(rt.state);
            retrim["speed_mps"] = V * (1.0 + rt.state(0));
            retrim["climb_rate_mps"] = rt.climb ? json(rt.climb_rate_mps) : json(0.0);
            json diff;
            for (std::size_t i = 0; i < 3; ++i) {
                const auto k = static_cast<Eigen::Index>(i);
                diff[state_keys[i]] = s.settles[i] ? json(s.steady_state(k) - rt.state(k)) : json(nullptr);
            }
            retrim["linear_minus_retrim"] = diff;
        } else {
            retrim["state"] = nullptr;
            retrim["linear_minus_retrim"] = nullptr;
        }
        nl["retrim"] = retrim;
        j["nonlinear"] = nl;
    } else {
        j["nonlinear"] = nullptr;
    }
    j["series"] = columns_json(step_table(an, run));
    return j;
}

std::string step_text(const Case& c, const Analysis& an, const StepRun& run) {
    const StepResponse& s = run.response;
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = forms(V);
    std::string out = fmt::format("phugoid step: {}: Δα = {} deg, ΔF/F_e = {:+}, ", an.name, number(s.control(0) * rad_deg),
                                  s.control(1));
    out += s.x0 == Eigen::Vector3d::Zero() ? std::string("from trim\n") : "from " + initial_text(s.x0, V) + '\n';
    if (c.aircraft && c.aircraft->alpha_max_rad && an.trim &&
        an.trim->alpha_rad + s.control(0) > *c.aircraft->alpha_max_rad)
        out += fmt::format("WARNING: α_e + Δα = {} deg is above alpha_max = {} deg\n",
                           number((an.trim->alpha_rad + s.control(0)) * rad_deg), number(*c.aircraft->alpha_max_rad * rad_deg));
    out += grid_text(run) + '\n';

    Table t{s.singular ? std::string("No new equilibrium: A is singular (A3 = 0)") : std::string("New equilibrium X_ss = −A⁻¹ B U"),
            {"", "start", "steady state", "change", "peak", "at [s]", "overshoot", "within 5 % after [s]"}, {}, {}};
    if (s.singular) t.header.insert(t.header.begin() + 3, "steady rate [/s]");
    for (const Form& form : fs) {
        if (!form.summary) continue;
        const auto i = static_cast<std::size_t>(form.var);
        const StepMetrics& m = run.metrics[i];
        auto scaled = [&](const std::optional<double>& x) -> Cell { return x ? Cell(*x * form.factor) : Cell(); };
        std::vector<Cell> row{std::string(form.label), s.x0(form.var) * form.factor};
        row.push_back(s.settles[i] ? Cell(s.steady_state(form.var) * form.factor) : Cell());
        if (s.singular) row.emplace_back(s.rates(form.var) * form.factor);
        row.push_back(s.settles[i] ? Cell(m.change * form.factor) : Cell());
        row.push_back(s.settles[i] ? scaled(m.peak_value) : Cell());
        row.push_back(s.settles[i] ? cell(m.peak_time_s) : Cell());
        row.push_back(m.overshoot ? Cell(percent(*m.overshoot)) : Cell());
        row.push_back(s.settles[i] ? cell(m.settling_time_s) : Cell());
        t.rows.push_back(std::move(row));
    }
    std::string note;
    if (s.singular) {
        note += "  " + s.explanation + ".\n";
        note += fmt::format("  Steady rates: dH/dt = {} m/s, d(ΔV)/dt = {} m/s², dγ/dt = {} deg/s; 'steady state' of a "
                            "ramping variable is blank.\n",
                            number(s.rates(1)), number(s.rates(0) * V), number(s.rates(2) * rad_deg));
    }
    if (run.settling_time_s)
        note += fmt::format("  Time to within 5 % of the new state, every variable that settles: {} s\n", number(*run.settling_time_s));
    else
        note += "  Some variable never settles (a neutral or growing mode, or a ramp): no time to within 5 %.\n";
    note += "  within 5 % after: the last time |x − x_ss| exceeds 5 % of |x_ss − x0| (of the largest |x − x_ss| when\n"
            "  x_ss = x0, as for γ from level flight); overshoot: how far x passes x_ss, as a share of the change;\n"
            "  peak: the extreme value in the direction of the change (blank when x approaches x_ss without passing it).";
    t.note = note;
    out += to_text(t, digits) + '\n';

    if (run.nonlinear) {
        const Simulation& sim = *run.nonlinear;
        const Retrim& rt = *run.retrim;
        Table n{"Nonlinear: the notes' equations (1) at α_e + Δα and thrust × (1 + ΔF/F_e)",
                {"", "linear X_ss", "nonlinear re-trim", "linear − re-trim", fmt::format("nonlinear at {} s", number(run.times.back()))},
                {}, {}};
        const bool ended = sim.states.size() == run.times.size();
        for (const Form& form : fs) {
            if (!form.summary) continue;
            const auto i = static_cast<std::size_t>(form.var);
            std::vector<Cell> row{std::string(form.label)};
            row.push_back(s.settles[i] ? Cell(s.steady_state(form.var) * form.factor) : Cell());
            const bool have = rt.status == RetrimStatus::ok && s.settles[i];
            row.push_back(have ? Cell(rt.state(form.var) * form.factor) : Cell());
            row.push_back(have ? Cell((s.steady_state(form.var) - rt.state(form.var)) * form.factor) : Cell());
            row.push_back(ended ? Cell(sim.states.back()(form.var) * form.factor) : Cell());
            n.rows.push_back(std::move(row));
        }
        std::string nn;
        if (rt.status == RetrimStatus::ok)
            nn = rt.climb ? fmt::format("  re-trim: steady climb at constant density, dV/dt = 0 and dγ/dt = 0 solved for V and γ; "
                                        "climb rate {} m/s; {} Newton iterations, residual {} g",
                                        number(rt.climb_rate_mps), rt.iterations, format_significant(rt.residual, 2))
                          : fmt::format("  re-trim: dV/dt = 0 and dγ/dt = 0 at γ = 0 solved for V and H (Newton, {} iterations, "
                                        "residual {} g): V = {} m/s, H = {} m",
                                        rt.iterations, format_significant(rt.residual, 2), number(V * (1.0 + rt.state(0))),
                                        number(c.condition->altitude_m + rt.state(1)));
        else
            nn = "  re-trim: " + rt.message;
        n.note = nn + '\n' + integrator_text(sim);
        out += to_text(n, digits) + '\n';
    }

    const Table full = step_table(an, run);
    Table h = sampled_history(full, fs, run.nonlinear.has_value());
    h.title = fmt::format("History ({} of the {} samples; --format csv for all of them)", h.rows.size(), full.rows.size());
    out += to_text(h, digits);
    return out;
}

// ---- the full model (--model full) ----

namespace {

json full_state_json(const Vector5d& x) {
    return {{"V_hat", x(0)}, {"H_m", x(1)}, {"gamma_rad", x(2)}, {"dalpha_rad", x(3)}, {"q_rad_s", x(4)}};
}

const char* const full_state_keys[5] = {"V_hat", "H_m", "gamma_rad", "dalpha_rad", "q_rad_s"};

json full_integrator_json(const FullSimulation& sim, double tolerance) {
    return {{"status", sim.ok ? "ok" : "failed"},
            {"message", sim.ok ? json(nullptr) : json("the integration stopped (a non-finite state or too many steps)")},
            {"equations", "full nonlinear longitudinal equations (docs/model.md §4.2)"},
            {"method", "Boost.Odeint runge_kutta_dopri5, controlled, dense output"},
            {"relative_tolerance", tolerance}};
}

std::string full_integrator_text(const FullSimulation& sim, double tolerance) {
    std::string text = fmt::format(
        "  nonlinear: the full model's nonlinear equations integrated by Boost.Odeint's Dormand–Prince 5(4), "
        "tolerance {}",
        format_significant(tolerance, 3));
    if (!sim.ok) text += "\n  NONLINEAR HISTORY STOPPED: a non-finite state or too many steps";
    return text;
}

json full_roots_json(const FullAnalysis& full) {
    auto mode_json = [](const Mode& m) {
        return json{{"kind", m.kind == ModeKind::oscillatory ? "oscillatory" : "real"},
                    {"eigenvalues", {{{"re", m.eigenvalues[0].real()}, {"im", m.eigenvalues[0].imag()}},
                                     {{"re", m.eigenvalues[1].real()}, {"im", m.eigenvalues[1].imag()}}}},
                    {"period_s", optional_json(m.period_s)},
                    {"damping_ratio", optional_json(m.damping_ratio)}};
    };
    return {{"height", full.modes.height ? json(full.modes.height->eigenvalue) : json(nullptr)},
            {"phugoid", mode_json(full.modes.phugoid)},
            {"short_period", mode_json(full.modes.short_period)}};
}

std::string full_initial_text(const Vector5d& x0, double V) {
    return initial_text(Eigen::Vector3d(x0(0), x0(1), x0(2)), V) +
           fmt::format(", Δα = {} deg, q = {} deg/s", number(x0(3) * rad_deg), number(x0(4) * rad_deg));
}

}  // namespace

Table full_response_table(const Analysis& an, const FullResponseRun& run) {
    const std::vector<Form> fs = full_forms(an.model->speed_mps);
    std::vector<Column> columns = linear_columns(fs, run.times, run.linear);
    if (run.nonlinear) add_nonlinear_columns(columns, fs, run.nonlinear->states);
    return history_table(columns, run.times.size());
}

json full_response_json(const Analysis& an, const FullAnalysis& full, const FullResponseRun& run, std::size_t perturbation) {
    const std::vector<Form> fs = full_forms(an.model->speed_mps);
    json j;
    j["name"] = an.name;
    j["model"] = "full";
    j["perturbation"] = perturbation;
    j["initial"] = full_state_json(run.x0);
    j["time_grid"] = grid_json(run);
    j["roots"] = full_roots_json(full);
    auto peaks_json = [&](const std::array<Peak, 5>& p) {
        json o;
        for (const Form& f : fs) {
            const Peak& q = p[static_cast<std::size_t>(f.var)];
            o[f.name] = {{"value", q.value * f.factor}, {"t_s", q.t_s}};
        }
        return o;
    };
    json summary;
    summary["peaks_linear"] = peaks_json(run.linear_peaks);
    summary["peaks_nonlinear"] = run.nonlinear_peaks ? peaks_json(*run.nonlinear_peaks) : json(nullptr);
    summary["max_difference"] = run.max_difference ? peaks_json(*run.max_difference) : json(nullptr);
    j["summary"] = summary;
    j["nonlinear"] = run.nonlinear ? full_integrator_json(*run.nonlinear, run.tolerance) : json(nullptr);
    j["series"] = columns_json(full_response_table(an, run));
    return j;
}

std::string full_response_text(const Analysis& an, const FullAnalysis& full, const FullResponseRun& run,
                               std::size_t perturbation) {
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = full_forms(V);
    std::string out = fmt::format("phugoid response: {}, full model (5 states), perturbation {}: {}\n", an.name, perturbation,
                                  full_initial_text(run.x0, V));
    out += grid_text(run);
    const Mode& ph = full.modes.phugoid;
    if (ph.period_s)
        out += fmt::format("Phugoid {} ± {}i 1/s (T = {} s), height root {} 1/s\n", number(ph.eigenvalues[0].real()),
                           number(std::abs(ph.eigenvalues[0].imag())), number(*ph.period_s),
                           number(full.modes.height ? full.modes.height->eigenvalue : 0.0));
    out += '\n';

    Table p{"Peak excursions (the largest |x| over the history, and when)", {"", "linear", "at [s]"}, {}, {}};
    if (run.nonlinear)
        p.header.insert(p.header.end(), {"nonlinear", "at [s]", "max |nonlinear − linear|", "at [s]", "of the peak"});
    for (const Form& form : fs) {
        if (!form.read) continue;
        const auto v = static_cast<std::size_t>(form.var);
        const Peak& lin = run.linear_peaks[v];
        std::vector<Cell> row{std::string(form.label), lin.value * form.factor, lin.t_s};
        if (run.nonlinear) {
            const Peak& nl = (*run.nonlinear_peaks)[v];
            const Peak& d = (*run.max_difference)[v];
            row.insert(row.end(), {nl.value * form.factor, nl.t_s, std::abs(d.value) * form.factor, d.t_s});
            row.emplace_back(lin.value != 0.0 ? Cell(percent(std::abs(d.value / lin.value))) : Cell());
        }
        p.rows.push_back(std::move(row));
    }
    if (run.nonlinear) p.note = full_integrator_text(*run.nonlinear, run.tolerance);
    out += to_text(p, digits) + '\n';

    const Table all = full_response_table(an, run);
    Table h = sampled_history(all, fs, run.nonlinear.has_value());
    h.title = fmt::format("History ({} of the {} samples; --format csv for all of them)", h.rows.size(), all.rows.size());
    out += to_text(h, digits);
    return out;
}

Table full_step_table(const Analysis& an, const FullStepRun& run) {
    const std::vector<Form> fs = full_forms(an.model->speed_mps);
    std::vector<Column> columns = linear_columns(fs, run.times, run.history);
    if (run.nonlinear) add_nonlinear_columns(columns, fs, run.nonlinear->states);
    return history_table(columns, run.times.size());
}

json full_step_json(const Analysis& an, const FullStepRun& run) {
    const FullStepResponse& s = run.response;
    const double V = an.model->speed_mps;
    json j;
    j["name"] = an.name;
    j["model"] = "full";
    j["control"] = {{"delevator_rad", s.control(0)}, {"delevator_deg", s.control(0) * rad_deg}, {"dthrust", s.control(1)}};
    j["initial"] = full_state_json(s.x0);
    j["singular"] = s.singular;
    json steady;
    for (std::size_t i = 0; i < 5; ++i)
        steady[full_state_keys[i]] = s.settles[i] ? json(s.steady_state(static_cast<Eigen::Index>(i))) : json(nullptr);
    j["steady_state"] = steady;
    j["steady_state_V_mps"] = s.settles[0] ? json(s.steady_state(0) * V) : json(nullptr);
    j["steady_state_gamma_deg"] = s.settles[2] ? json(s.steady_state(2) * rad_deg) : json(nullptr);
    j["steady_state_dalpha_deg"] = s.settles[3] ? json(s.steady_state(3) * rad_deg) : json(nullptr);
    if (s.singular) {
        j["steady_rates"] = {{"V_hat_per_s", s.rates(0)}, {"H_mps", s.rates(1)}, {"gamma_rad_per_s", s.rates(2)},
                             {"dalpha_rad_per_s", s.rates(3)}, {"q_rad_s2", s.rates(4)}};
        j["asymptote_at_t0"] = full_state_json(s.steady_state);
        j["explanation"] = s.explanation;
    } else {
        j["steady_rates"] = nullptr;
        j["asymptote_at_t0"] = nullptr;
        j["explanation"] = nullptr;
    }
    j["settling_band"] = settling_band;
    j["settling_time_s"] = optional_json(run.settling_time_s);
    json vars;
    for (std::size_t i = 0; i < 5; ++i) {
        const StepMetrics& m = run.metrics[i];
        const auto k = static_cast<Eigen::Index>(i);
        if (!s.settles[i]) {
            vars[full_state_keys[i]] = {{"start", s.x0(k)}, {"steady", nullptr}, {"rate_per_s", s.rates(k)},
                                        {"change", nullptr}, {"peak", nullptr}, {"peak_time_s", nullptr},
                                        {"overshoot", nullptr}, {"settling_time_s", nullptr}};
            continue;
        }
        vars[full_state_keys[i]] = {{"start", s.x0(k)},
                                    {"steady", s.steady_state(k)},
                                    {"rate_per_s", 0.0},
                                    {"change", m.change},
                                    {"peak", optional_json(m.peak_value)},
                                    {"peak_time_s", optional_json(m.peak_time_s)},
                                    {"overshoot", optional_json(m.overshoot)},
                                    {"settling_time_s", optional_json(m.settling_time_s)}};
    }
    j["variables"] = vars;
    j["time_grid"] = grid_json(run);
    if (run.nonlinear) {
        json nl = full_integrator_json(*run.nonlinear, run.tolerance);
        const FullSimulation& sim = *run.nonlinear;
        nl["end_state"] = sim.states.size() == run.times.size() ? full_state_json(sim.states.back()) : json(nullptr);
        nl["end_time_s"] = run.times.back();
        const FullRetrim& rt = *run.retrim;
        json retrim = {{"status", retrim_status_name(rt.status)},
                       {"message", rt.message.empty() ? json(nullptr) : json(rt.message)},
                       {"iterations", rt.iterations},
                       {"residual", rt.residual}};
        if (rt.status == RetrimStatus::ok) {
            retrim["state"] = full_state_json(rt.state);
            retrim["speed_mps"] = V * (1.0 + rt.state(0));
            retrim["climb_rate_mps"] = rt.climb ? json(rt.climb_rate_mps) : json(0.0);
            json diff;
            for (std::size_t i = 0; i < 5; ++i) {
                const auto k = static_cast<Eigen::Index>(i);
                diff[full_state_keys[i]] = s.settles[i] ? json(s.steady_state(k) - rt.state(k)) : json(nullptr);
            }
            retrim["linear_minus_retrim"] = diff;
        } else {
            retrim["state"] = nullptr;
            retrim["linear_minus_retrim"] = nullptr;
        }
        nl["retrim"] = retrim;
        j["nonlinear"] = nl;
    } else {
        j["nonlinear"] = nullptr;
    }
    j["series"] = columns_json(full_step_table(an, run));
    return j;
}

std::string full_step_text(const Case& c, const Analysis& an, const FullStepRun& run) {
    const FullStepResponse& s = run.response;
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = full_forms(V);
    std::string out = fmt::format("phugoid step: {}, full model (5 states): Δδ_e = {} deg, ΔF/F_e = {:+}, ", an.name,
                                  number(s.control(0) * rad_deg), s.control(1));
    out += s.x0 == Vector5d::Zero() ? std::string("from trim\n") : "from " + full_initial_text(s.x0, V) + '\n';
    out += grid_text(run) + '\n';

    Table t{s.singular ? std::string("No new equilibrium: A is singular (height root 0)")
                       : std::string("New equilibrium X_ss = −A⁻¹ B U"),
            {"", "start", "steady state", "change", "peak", "at [s]", "overshoot", "within 5 % after [s]"}, {}, {}};
    if (s.singular) t.header.insert(t.header.begin() + 3, "steady rate [/s]");
    for (const Form& form : fs) {
        if (!form.summary) continue;
        const auto i = static_cast<std::size_t>(form.var);
        const StepMetrics& m = run.metrics[i];
        auto scaled = [&](const std::optional<double>& x) -> Cell { return x ? Cell(*x * form.factor) : Cell(); };
        std::vector<Cell> row{std::string(form.label), s.x0(form.var) * form.factor};
        row.push_back(s.settles[i] ? Cell(s.steady_state(form.var) * form.factor) : Cell());
        if (s.singular) row.emplace_back(s.rates(form.var) * form.factor);
        row.push_back(s.settles[i] ? Cell(m.change * form.factor) : Cell());
        row.push_back(s.settles[i] ? scaled(m.peak_value) : Cell());
        row.push_back(s.settles[i] ? cell(m.peak_time_s) : Cell());
        row.push_back(m.overshoot ? Cell(percent(*m.overshoot)) : Cell());
        row.push_back(s.settles[i] ? cell(m.settling_time_s) : Cell());
        t.rows.push_back(std::move(row));
    }
    std::string note;
    if (s.singular)
        note += "  " + s.explanation + fmt::format(".\n  Steady rate: dH/dt = {} m/s; 'steady state' of a ramping variable is blank.\n",
                                                   number(s.rates(1)));
    if (run.settling_time_s)
        note += fmt::format("  Time to within 5 % of the new state, every variable that settles: {} s\n", number(*run.settling_time_s));
    else
        note += "  Some variable never settles (a neutral or growing mode, or a ramp): no time to within 5 %.\n";
    note += "  within 5 % after, overshoot and peak as for the CG model's step (phugoid step --help).";
    t.note = note;
    out += to_text(t, digits) + '\n';

    if (run.nonlinear) {
        const FullSimulation& sim = *run.nonlinear;
        const FullRetrim& rt = *run.retrim;
        Table n{"Nonlinear: the full model's equations at δ_e + Δδ_e and thrust × (1 + ΔF/F_e)",
                {"", "linear X_ss", "nonlinear re-trim", "linear − re-trim", fmt::format("nonlinear at {} s", number(run.times.back()))},
                {}, {}};
        const bool ended = sim.states.size() == run.times.size();
        for (const Form& form : fs) {
            if (!form.summary) continue;
            const auto i = static_cast<std::size_t>(form.var);
            std::vector<Cell> row{std::string(form.label)};
            row.push_back(s.settles[i] ? Cell(s.steady_state(form.var) * form.factor) : Cell());
            const bool have = rt.status == RetrimStatus::ok && s.settles[i];
            row.push_back(have ? Cell(rt.state(form.var) * form.factor) : Cell());
            row.push_back(have ? Cell((s.steady_state(form.var) - rt.state(form.var)) * form.factor) : Cell());
            row.push_back(ended ? Cell(sim.states.back()(form.var) * form.factor) : Cell());
            n.rows.push_back(std::move(row));
        }
        std::string nn;
        if (rt.status == RetrimStatus::ok)
            nn = rt.climb ? fmt::format("  re-trim: steady climb at constant density, dV/dt = dγ/dt = dq/dt = 0 solved for V, γ "
                                        "and α; climb rate {} m/s; {} Newton iterations, residual {}",
                                        number(rt.climb_rate_mps), rt.iterations, format_significant(rt.residual, 2))
                          : fmt::format("  re-trim: dV/dt = dγ/dt = dq/dt = 0 at γ = 0, q = 0 solved for V, H and α (Newton, "
                                        "{} iterations, residual {}): V = {} m/s, H = {} m",
                                        rt.iterations, format_significant(rt.residual, 2), number(V * (1.0 + rt.state(0))),
                                        number(c.condition->altitude_m + rt.state(1)));
        else
            nn = "  re-trim: " + rt.message;
        n.note = nn + '\n' + full_integrator_text(sim, run.tolerance);
        out += to_text(n, digits) + '\n';
    }

    const Table all = full_step_table(an, run);
    Table h = sampled_history(all, fs, run.nonlinear.has_value());
    h.title = fmt::format("History ({} of the {} samples; --format csv for all of them)", h.rows.size(), all.rows.size());
    out += to_text(h, digits);
    return out;
}

}  // namespace phugoid::io
