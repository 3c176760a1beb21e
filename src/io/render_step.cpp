// The output of `phugoid step`, for the CG model (3 states), the full model (5 states) and the
// 4-state forms (Etkin & Reid's, the dimensional derivatives') alike.
#include <array>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/i18n.hpp"
#include "io/outcome_text.hpp"
#include "io/json_values.hpp"
#include "io/render_history.hpp"
#include "io/render_response.hpp"

namespace phugoid::io {
namespace {

using nlohmann::json;
using constants::rad_deg;
using namespace history;

const char* retrim_status_name(RetrimStatus s) {
    switch (s) {
        case RetrimStatus::ok: return "ok";
        case RetrimStatus::not_converged: return "not_converged";
        case RetrimStatus::no_equilibrium: return "no_equilibrium";
    }
    return "no_equilibrium";
}

// Why a step has no new equilibrium, in words: in the report's language, or in English
// (`translate` false) for the JSON, which never changes with the language. `full_model`: the full
// model's constant-density climb also settles at a new angle of attack.
std::string no_equilibrium_text(NoEquilibrium why, bool full_model, bool translate) {
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    switch (why) {
        case NoEquilibrium::none: break;
        case NoEquilibrium::constant_density:
            return full_model ? tr("the density does not change with height (rho_H = 0), so no new height restores the "
                                   "balance of forces: the airplane settles at a new speed and angle of attack on a "
                                   "steady climb or descent, dH/dt = V_e gamma")
                              : tr("the density does not change with height (rho_H = 0), so no new height restores the "
                                   "balance of forces: the airplane settles at a new speed on a steady climb or "
                                   "descent, dH/dt = V_e gamma");
        case NoEquilibrium::drift_along_equilibria:
            return tr("A3 = 0 (n_V = 2 n_rho, as for a rocket or a ramjet): thrust and drag change alike along the "
                      "level-flight equilibria, so none of them is picked out and the state drifts along them at "
                      "constant rates");
        case NoEquilibrium::no_pitch_stiffness:
            return tr("C_malpha = 0 and no moment of speed or height: the moment fixes no angle of attack, so none "
                      "of the level-flight equilibria is picked out and the state drifts along them at constant rates");
        case NoEquilibrium::singular_to_rounding:
            return tr("A is singular to rounding: the equilibria form a line and the state drifts along it at "
                      "constant rates");
    }
    return {};
}

// The re-trim's message: its Newton solve's, or why there is no equilibrium to re-trim to.
template <typename Retrim>
std::string retrim_message(const Retrim& rt, NoEquilibrium why, bool full_model, bool translate) {
    if (rt.status != RetrimStatus::no_equilibrium)
        return retrim_failure_text(rt.status, rt.residual, rt.iterations, !full_model, translate);
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    return trf("no equilibrium to re-trim to: {}", no_equilibrium_text(why, full_model, translate));
}

// The keys of the steady rates under a singular A, in state order.
constexpr std::array<const char*, 5> rate_keys{"V_hat_per_s", "H_mps", "gamma_rad_per_s", "dalpha_rad_per_s", "q_rad_s2"};
constexpr std::array<const char*, 3> cg_rate_keys{rate_keys[0], rate_keys[1], rate_keys[2]};

// The JSON every model writes alike: initial state, new equilibrium (or the asymptote and rates of a
// singular A), each variable's metrics and the time grid. `run` is a StepRun, a FullStepRun or a
// FourStateStepRun; `keys` and `rates` name its states and their rates.
template <std::size_t N, typename Run>
json step_json_common(const std::array<const char*, N>& keys, const std::array<const char*, N>& rates, const Run& run) {
    const auto& s = run.response;
    json j, steady, vars;
    j["initial"] = keyed_state_json<static_cast<int>(N)>(s.x0, keys);
    j["singular"] = s.singular;
    for (std::size_t i = 0; i < N; ++i)
        steady[keys[i]] = s.settles[i] ? json(s.steady_state(static_cast<Eigen::Index>(i))) : json(nullptr);
    j["steady_state"] = steady;
    if (s.singular) {
        json steady_rates;
        for (std::size_t i = 0; i < N; ++i) steady_rates[rates[i]] = s.rates(static_cast<Eigen::Index>(i));
        j["steady_rates"] = steady_rates;
        j["asymptote_at_t0"] = keyed_state_json<static_cast<int>(N)>(s.steady_state, keys);
        j["explanation"] = no_equilibrium_text(s.why_singular, N == 5, false);
    } else {
        j["steady_rates"] = nullptr;
        j["asymptote_at_t0"] = nullptr;
        j["explanation"] = nullptr;
    }
    j["settling_band"] = settling_band;
    j["settling_time_s"] = optional_json(run.settling_time_s);
    for (std::size_t i = 0; i < N; ++i) {
        const StepMetrics& m = run.metrics[i];
        const auto k = static_cast<Eigen::Index>(i);
        if (!s.settles[i]) {
            vars[keys[i]] = {{"start", s.x0(k)}, {"steady", nullptr}, {"rate_per_s", s.rates(k)}, {"change", nullptr},
                             {"peak", nullptr}, {"peak_time_s", nullptr}, {"overshoot", nullptr}, {"settling_time_s", nullptr}};
            continue;
        }
        vars[keys[i]] = {{"start", s.x0(k)},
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
    return j;
}

// The nonlinear run's JSON: the integrator's report `nl`, the end state and the re-trim
// (its residual under `residual_key`: in g for the CG model, mixed for the full one).
template <std::size_t N, typename Run>
json nonlinear_step_json(json nl, const std::array<const char*, N>& keys, const Run& run, double V, const char* residual_key) {
    const auto& s = run.response;
    const auto& sim = *run.nonlinear;
    const auto& rt = *run.retrim;
    nl["end_state"] = sim.states.size() == run.times.size() ? state_json(sim.states.back()) : json(nullptr);
    nl["end_time_s"] = run.times.back();
    json retrim = {{"status", retrim_status_name(rt.status)},
                   {"message", rt.status == RetrimStatus::ok ? json(nullptr)
                                                              : json(retrim_message(rt, s.why_singular, N == 5, false))},
                   {"iterations", rt.iterations},
                   {residual_key, rt.residual}};
    if (rt.status == RetrimStatus::ok) {
        retrim["state"] = state_json(rt.state);
        retrim["speed_mps"] = V * (1.0 + rt.state(0));
        retrim["climb_rate_mps"] = rt.climb ? json(rt.climb_rate_mps) : json(0.0);
        json diff;
        for (std::size_t i = 0; i < N; ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            diff[keys[i]] = s.settles[i] ? json(s.steady_state(k) - rt.state(k)) : json(nullptr);
        }
        retrim["linear_minus_retrim"] = diff;
    } else {
        retrim["state"] = nullptr;
        retrim["linear_minus_retrim"] = nullptr;
    }
    nl["retrim"] = retrim;
    return nl;
}

// The table of the new equilibrium: start, steady state (and rate), change, peak, overshoot and
// settling of each form in the step's tables.
template <typename Run>
Table equilibrium_table(std::string singular_title, const std::vector<Form>& fs, const Run& run) {
    const auto& s = run.response;
    Table t{s.singular ? std::move(singular_title) : std::string(tr("New equilibrium X_ss = −A⁻¹ B U")),
            {"", tr("start"), tr("steady state"), tr("change"), tr("peak"), tr("at [s]"), tr("overshoot"),
             // xgettext:no-c-format
             tr("within 5 % after [s]")},
            {}, {}};
    if (s.singular) t.header.insert(t.header.begin() + 3, tr("steady rate [/s]"));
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
    return t;
}

std::string settling_note(const std::optional<double>& settling_time_s) {
    if (settling_time_s)
        // xgettext:no-c-format
        return trf("  Time to within 5 % of the new state, every variable that settles: {} s",
                   number(*settling_time_s)) +
               '\n';
    return std::string(
               tr("  Some variable never settles (a neutral or growing mode, or a ramp): no time to within 5 %.")) +
           '\n';
}

// The table of the linear equilibrium against the nonlinear re-trim and the nonlinear run's end.
template <typename Run>
Table retrim_table(std::string title, const std::vector<Form>& fs, const Run& run) {
    const auto& s = run.response;
    const auto& sim = *run.nonlinear;
    const auto& rt = *run.retrim;
    Table n{std::move(title),
            {"", tr("linear X_ss"), tr("nonlinear re-trim"), tr("linear − re-trim"),
             trf("nonlinear at {} s", number(run.times.back()))},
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
    return n;
}

// What the re-trim solved (`climb_solved` at constant density, else `level_solved`), its Newton
// iterations and residual (in `residual_unit`), or why it failed.
template <typename Retrim>
std::string retrim_note(const Retrim& rt, NoEquilibrium why, bool full_model, double V, double altitude_m,
                        std::string_view climb_solved, std::string_view level_solved, std::string_view residual_unit) {
    if (rt.status != RetrimStatus::ok) return trf("  re-trim: {}", retrim_message(rt, why, full_model, true));
    const std::string residual = format_significant(rt.residual, 2);
    if (rt.climb)
        return trf(
            "  re-trim: steady climb at constant density, {}; climb rate {} m/s; {} Newton iterations, "
            "residual {}{}",
            climb_solved, number(rt.climb_rate_mps), rt.iterations, residual, residual_unit);
    return trf("  re-trim: {} (Newton, {} iterations, residual {}{}): V = {} m/s, H = {} m", level_solved,
               rt.iterations, residual, residual_unit, number(V * (1.0 + rt.state(0))),
               number(altitude_m + rt.state(1)));
}

}  // namespace

Table step_table(const Analysis& an, const StepRun& run) {
    return state_history_table(forms(an.model->speed_mps), run.times, run.history, run.nonlinear);
}

json step_json(const Analysis& an, const StepRun& run) {
    const StepResponse& s = run.response;
    const double V = an.model->speed_mps;
    json j = step_json_common(state_keys, cg_rate_keys, run);
    j["steady_state_V_mps"] = s.settles[0] ? json(s.steady_state(0) * V) : json(nullptr);
    j["steady_state_gamma_deg"] = s.settles[2] ? json(s.steady_state(2) * rad_deg) : json(nullptr);
    j["name"] = an.name;
    j["control"] = {{"dalpha_rad", s.control(0)}, {"dalpha_deg", s.control(0) * rad_deg}, {"dthrust", s.control(1)}};
    j["nonlinear"] = run.nonlinear ? nonlinear_step_json(integrator_json(*run.nonlinear), state_keys, run, V, "residual_g")
                                   : json(nullptr);
    j["series"] = columns_json(step_table(an, run));
    return j;
}

std::string step_text(const Case& c, const Analysis& an, const StepRun& run) {
    const StepResponse& s = run.response;
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = forms(V);
    std::string out =
        trf("phugoid step: {}: Δα = {} deg, ΔF/F_e = {:+}, ", an.name, number(s.control(0) * rad_deg), s.control(1));
    out +=
        (s.x0 == Eigen::Vector3d::Zero() ? std::string(tr("from trim")) : trf("from {}", initial_text(s.x0, V))) + '\n';
    if (c.aircraft && c.aircraft->alpha_max_rad && an.trim &&
        an.trim->alpha_rad + s.control(0) > *c.aircraft->alpha_max_rad)
        out +=
            trf("WARNING: α_e + Δα = {} deg is above alpha_max = {} deg",
                number((an.trim->alpha_rad + s.control(0)) * rad_deg), number(*c.aircraft->alpha_max_rad * rad_deg)) +
            '\n';
    out += grid_text(run) + '\n';

    Table t = equilibrium_table(tr("No new equilibrium: A is singular (A3 = 0)"), fs, run);
    std::string note;
    if (s.singular) {
        note += "  " + no_equilibrium_text(s.why_singular, false, true) + ".\n";
        note += trf("  Steady rates: dH/dt = {} m/s, d(ΔV)/dt = {} m/s², dγ/dt = {} deg/s; 'steady state' of a "
                    "ramping variable is blank.",
                    number(s.rates(1)), number(s.rates(0) * V), number(s.rates(2) * rad_deg)) +
                '\n';
    }
    note += settling_note(run.settling_time_s);
    // xgettext:no-c-format
    note += tr("  within 5 % after: the last time |x − x_ss| exceeds 5 % of |x_ss − x0| (of the largest |x − x_ss| when\n"
               "  x_ss = x0, as for γ from level flight); overshoot: how far x passes x_ss, as a share of the change;\n"
               "  peak: the extreme value in the direction of the change (blank when x approaches x_ss without passing "
               "it).");
    t.note = note;
    out += to_text(t, digits) + '\n';

    if (run.nonlinear) {
        Table n =
            retrim_table(tr("Nonlinear: the notes' equations (1) at α_e + Δα and thrust × (1 + ΔF/F_e)"), fs, run);
        n.note = retrim_note(*run.retrim, s.why_singular, false, V, c.condition->altitude_m,
                             tr("dV/dt = 0 and dγ/dt = 0 solved for V and γ"),
                             tr("dV/dt = 0 and dγ/dt = 0 at γ = 0 solved for V and H"), " g") +
                 '\n' + integrator_text(*run.nonlinear);
        out += to_text(n, digits) + '\n';
    }
    return out + sampled_history_text(step_table(an, run), fs, run.nonlinear.has_value());
}

Table full_step_table(const Analysis& an, const FullStepRun& run) {
    return state_history_table(full_forms(an.model->speed_mps), run.times, run.history, run.nonlinear);
}

json full_step_json(const Analysis& an, const FullStepRun& run) {
    const FullStepResponse& s = run.response;
    const double V = an.model->speed_mps;
    json j = step_json_common(full_state_keys, rate_keys, run);
    j["steady_state_V_mps"] = s.settles[0] ? json(s.steady_state(0) * V) : json(nullptr);
    j["steady_state_gamma_deg"] = s.settles[2] ? json(s.steady_state(2) * rad_deg) : json(nullptr);
    j["name"] = an.name;
    j["model"] = "full";
    j["control"] = {{"delevator_rad", s.control(0)}, {"delevator_deg", s.control(0) * rad_deg}, {"dthrust", s.control(1)}};
    j["steady_state_dalpha_deg"] = s.settles[3] ? json(s.steady_state(3) * rad_deg) : json(nullptr);
    j["nonlinear"] = run.nonlinear ? nonlinear_step_json(integrator_json(*run.nonlinear, run.tolerance), full_state_keys,
                                                         run, V, "residual")
                                   : json(nullptr);
    j["series"] = columns_json(full_step_table(an, run));
    return j;
}

std::string full_step_text(const Case& c, const Analysis& an, const FullStepRun& run) {
    const FullStepResponse& s = run.response;
    const double V = an.model->speed_mps;
    const std::vector<Form> fs = full_forms(V);
    std::string out = trf("phugoid step: {}, full model (5 states): Δδ_e = {} deg, ΔF/F_e = {:+}, ", an.name,
                          number(s.control(0) * rad_deg), s.control(1));
    out += (s.x0 == Vector5d::Zero() ? std::string(tr("from trim")) : trf("from {}", initial_text(s.x0, V))) + '\n';
    out += grid_text(run) + '\n';

    Table t = equilibrium_table(tr("No new equilibrium: A is singular (height root 0)"), fs, run);
    std::string note;
    if (s.singular)
        note +=
            "  " + no_equilibrium_text(s.why_singular, true, true) + ".\n" +
            trf("  Steady rate: dH/dt = {} m/s; 'steady state' of a ramping variable is blank.", number(s.rates(1))) +
            '\n';
    note += settling_note(run.settling_time_s);
    // xgettext:no-c-format
    note += tr("  within 5 % after, overshoot and peak as for the CG model's step (phugoid step --help).");
    t.note = note;
    out += to_text(t, digits) + '\n';

    if (run.nonlinear) {
        Table n =
            retrim_table(tr("Nonlinear: the full model's equations at δ_e + Δδ_e and thrust × (1 + ΔF/F_e)"), fs, run);
        n.note =
            retrim_note(*run.retrim, s.why_singular, true, V, c.condition->altitude_m,
                        tr("dV/dt = dγ/dt = dq/dt = 0 solved for V, γ and α"),
                        tr("dV/dt = dγ/dt = dq/dt = 0 at γ = 0, q = 0 solved for V, H and α"), "") +
            '\n' + integrator_text(*run.nonlinear, run.tolerance);
        out += to_text(n, digits) + '\n';
    }
    return out + sampled_history_text(full_step_table(an, run), fs, run.nonlinear.has_value());
}

Table four_state_step_table(const FourStateView& v, const FourStateStepRun& run) {
    return state_history_table(v.names.forms, run.times, run.history, std::optional<SimulationOf<4>>{});
}

json four_state_step_json(const Analysis& an, const FourStateView& v, const FourStateStepRun& run) {
    const FourStateStep& s = run.response;
    json j = step_json_common(v.names.state_keys, v.names.rate_keys, run);
    j["name"] = an.name;
    j["model"] = v.names.model;
    j["control"] = {{"delevator_rad", s.control(u4_elevator)}, {"delevator_deg", s.control(u4_elevator) * rad_deg}};
    if (v.names.throttle) j["control"]["dthrust"] = s.control(u4_throttle);
    // The system stepped, so that -A^-1 B U can be checked; a control without its derivatives has
    // a column of nulls (its step is refused).
    json B = matrix_json(v.form.system.B);
    for (const FourStateControl u : {u4_elevator, u4_throttle})
        if (!v.form.control_given[static_cast<std::size_t>(u)])
            for (json& row : B) row[static_cast<std::size_t>(u)] = nullptr;
    if (!v.names.throttle)
        for (json& row : B) row.erase(static_cast<std::size_t>(u4_throttle));
    json controls = {"delevator_rad"};
    if (v.names.throttle) controls.push_back("dthrust");
    j["state_space"] = {
        {"states", v.names.state_keys}, {"controls", controls}, {"A", matrix_json(v.form.system.A)}, {"B", B}};
    const auto settles = [&](FourState i) { return s.settles[static_cast<std::size_t>(i)]; };
    const auto deg = [&](FourState i) { return settles(i) ? json(s.steady_state(i) * rad_deg) : json(nullptr); };
    j["steady_state_dalpha_deg"] = deg(s4_alpha);
    j["steady_state_dtheta_deg"] = deg(s4_theta);
    const bool climb = settles(s4_alpha) && settles(s4_theta);
    const double gamma = s.steady_state(s4_theta) - s.steady_state(s4_alpha);
    j["steady_state_gamma_deg"] = climb ? json(gamma * rad_deg) : json(nullptr);
    j["steady_climb_rate_mps"] = climb ? json(v.form.speed_mps * gamma) : json(nullptr);
    j["nonlinear"] = nullptr;
    j["series"] = columns_json(four_state_step_table(v, run));
    return j;
}

std::string four_state_step_text(const Analysis& an, const FourStateView& v, const FourStateStepRun& run) {
    const FourStateStep& s = run.response;
    const std::vector<Form>& fs = v.names.forms;
    std::string out = trf("phugoid step: {}, {} (4 states): Δδ_e = {} deg, ", an.name, tr(v.names.title),
                          number(s.control(u4_elevator) * rad_deg));
    if (v.names.throttle) out += fmt::format("ΔF/F_e = {:+}, ", s.control(u4_throttle));
    out += (s.x0 == Vector4d::Zero() ? std::string(tr("from trim")) : trf("from {}", initial_text(s.x0, v.names))) +
           '\n';
    out += grid_text(run) + '\n';

    Table t = equilibrium_table(tr("No new equilibrium: A is singular (a root 0)"), fs, run);
    std::string note;
    if (s.singular)
        note += "  " + no_equilibrium_text(s.why_singular, false, true) + ".\n" +
                std::string(tr("  'steady state' of a ramping variable is blank.")) + '\n';
    else {
        const double gamma = s.steady_state(s4_theta) - s.steady_state(s4_alpha);
        note += trf("  The form has no altitude: the new equilibrium is a steady climb or descent, Δγ = Δθ − Δα = {} "
                    "deg, dH/dt = {} Δγ = {} m/s.",
                    number(gamma * rad_deg), v.names.reference_speed, number(v.form.speed_mps * gamma)) +
                '\n';
    }
    note += settling_note(run.settling_time_s);
    // xgettext:no-c-format
    note += tr("  within 5 % after, overshoot and peak as for the CG model's step (phugoid step --help).");
    t.note = note;
    out += to_text(t, digits) + '\n';
    return out + sampled_history_text(four_state_step_table(v, run), fs, false);
}

}  // namespace phugoid::io
