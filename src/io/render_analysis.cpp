#include <algorithm>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/json_values.hpp"
#include "io/phase_forms.hpp"
#include "io/render_damp.hpp"
#include "io/render.hpp"
#include "io/render_full_report.hpp"

namespace phugoid::io {
namespace {

using nlohmann::json;

std::optional<double> scaled(const std::optional<double>& x, double factor) {
    if (x) return *x * factor;
    return std::nullopt;
}

const char* kind_name(RootsKind k) { return k == RootsKind::oscillatory ? "oscillatory" : "real"; }

}  // namespace

Cell column_cell(const Column& c, const Analysis& an) {
    if (c.number != nullptr) return cell(c.value(an));
    std::string scratch;
    const std::string_view text = c.text(an, scratch);
    return text.empty() ? Cell() : Cell(std::string(text));  // absent: "-" in a table, as a number
}

Table summary_table(const std::vector<const Analysis*>& analyses) {
    Table t;
    const bool full = std::any_of(analyses.begin(), analyses.end(), [](const Analysis* a) { return a->full_model_case; });
    for (const Column& c : columns(full)) t.header.emplace_back(c.name);
    for (const Analysis* an : analyses) {
        auto& row = t.rows.emplace_back();
        for (const Column& c : columns(full)) row.push_back(column_cell(c, *an));
    }
    return t;
}

Table summary_table(const std::vector<const Analysis*>& analyses, const std::vector<const Column*>& chosen) {
    Table t;
    for (const Column* c : chosen) t.header.emplace_back(c->name);
    for (const Analysis* an : analyses) {
        auto& row = t.rows.emplace_back();
        for (const Column* c : chosen) row.push_back(column_cell(*c, *an));
    }
    return t;
}

Table columns_table() {
    Table t;
    t.header = {"name", "unit", "meaning"};
    for (const Column& c : columns(true))
        t.rows.push_back({std::string(c.name), std::string(c.unit), std::string(c.meaning)});
    return t;
}

Table responses_table(const Analysis& an) {
    Table t;
    t.header = {"name", "perturbation", "variable", "A", "B", "C", "K", "psi_deg", "psi_cos_deg"};
    static const char* const names[3] = {"V_hat", "H_m", "gamma_rad"};
    for (std::size_t p = 0; p < an.responses.size(); ++p) {
        const FreeResponse& fr = an.responses[p];
        if (!fr.variables) continue;
        for (std::size_t i = 0; i < 3; ++i) {
            const VariableResponse& v = (*fr.variables)[i];
            t.rows.push_back({an.name, static_cast<double>(p + 1), std::string(names[i]), v.A, cell(v.B), cell(v.C),
                              cell(v.K), cell(scaled(v.psi_rad, constants::rad_deg)), cell(scaled(v.psi_cos_rad, constants::rad_deg))});
        }
    }
    return t;
}

namespace {

json estimate_json(const Estimate& e) { return value(e.approx); }

json variable_json(const VariableResponse& v, double factor) {
    return {{"A", v.A * factor},
            {"B", value(scaled(v.B, factor))},
            {"C", value(scaled(v.C, factor))},
            {"K", value(scaled(v.K, factor))},
            {"psi_deg", value(scaled(v.psi_rad, constants::rad_deg))},
            {"psi_cos_deg", value(scaled(v.psi_cos_rad, constants::rad_deg))},
            {"A_s2", value(scaled(v.A2, factor))},
            {"A_s3", value(scaled(v.A3, factor))}};
}

json response_json(const FreeResponse& fr, double speed_mps) {
    json r;
    r["initial"] = {{"V_hat", fr.x0(0)}, {"H_m", fr.x0(1)}, {"gamma_rad", fr.x0(2)}};
    r["initial_rates"] = {{"V_hat", fr.x0_dot(0)}, {"H_m", fr.x0_dot(1)}, {"gamma_rad", fr.x0_dot(2)}};
    r["initial_accelerations"] = {{"V_hat", fr.x0_ddot(0)}, {"H_m", fr.x0_ddot(1)}, {"gamma_rad", fr.x0_ddot(2)}};
    r["root_separation"] = fr.root_separation;
    r["ill_conditioned"] = fr.ill_conditioned;
    if (!fr.variables) {
        r["V_hat"] = r["H"] = r["gamma"] = r["V_mps"] = r["gamma_deg"] = nullptr;
        r["note"] = "repeated roots: the response is not a sum of distinct exponentials";
        return r;
    }
    const auto& v = *fr.variables;
    r["V_hat"] = variable_json(v[0], 1.0);
    r["H"] = variable_json(v[1], 1.0);
    r["gamma"] = variable_json(v[2], 1.0);
    r["V_mps"] = variable_json(v[0], speed_mps);
    r["gamma_deg"] = variable_json(v[2], constants::rad_deg);
    return r;
}

}  // namespace

json analysis_json(const Analysis& an) {
    json j;
    j["name"] = an.name;
    j["status"] = status_text(an);
    if (an.atmosphere) {
        const AtmosphereState& s = *an.atmosphere;
        j["atmosphere"] = {{"altitude_m", s.altitude_m},           {"temperature_K", s.temperature_K},
                           {"pressure_Pa", s.pressure_Pa},         {"density_kg_m3", s.density_kg_m3},
                           {"rho_H_per_m", s.rho_H_per_m},         {"speed_of_sound_mps", s.speed_of_sound_mps}};
    } else {
        j["atmosphere"] = nullptr;
    }
    if (an.trim) {
        const TrimResult& t = *an.trim;
        const bool ok = t.status == TrimStatus::ok && an.status != AnalysisStatus::overflow;
        auto ok_only = [&](double x) { return ok ? json(x) : json(nullptr); };
        j["trim"] = {{"speed_mps", t.speed_mps},
                     {"mach", t.mach},
                     {"alpha_deg", value(find_column("alpha_deg")->value(an))},
                     {"CL", ok_only(t.CL)},
                     {"CD", ok_only(t.CD)},
                     {"CD_alpha_per_rad", ok_only(t.CD_alpha_per_rad)},
                     {"thrust_N", ok_only(t.thrust_N)},
                     {"E_prime", ok_only(t.E_prime)},
                     {"dynamic_pressure_Pa", t.dynamic_pressure_Pa},
                     {"residual", ok_only(t.residual)},
                     {"iterations", t.iterations},
                     {"status", status_text(an)}};
        const TrimLimits limits = an.trim_limits.value_or(TrimLimits{});
        j["trim"]["min_speed_mps"] = value(limits.min_speed_mps);
        j["trim"]["best_E_prime_speed_mps"] = value(limits.best_E_prime_speed_mps);
    } else {
        j["trim"] = nullptr;
    }
    j["engine"] = an.engine ? json{{"n_V", an.engine->n_V}, {"n_rho", an.engine->n_rho},
                                   {"preset", an.engine->preset.empty() ? json(nullptr) : json(an.engine->preset)}}
                            : json(nullptr);
    add_full_model_json(j, an);
    if (!an.ok()) {
        for (const char* k :
             {"linear_model", "characteristic", "roots", "damp", "approximations", "mode_shapes", "responses"})
            j[k] = nullptr;
        return j;
    }
    const LinearModel& m = *an.model;
    const auto B = m.B();
    j["linear_model"] = {{"speed_mps", m.speed_mps},
                         {"gravity_mps2", m.gravity_mps2},
                         {"A", matrix_json(m.A())},
                         {"B", B ? matrix_json(*B) : json(nullptr)},
                         {"U_V", m.U_V},
                         {"U_H", m.U_H == 0.0 ? 0.0 : m.U_H},
                         {"U_gamma", m.U_gamma},
                         {"Gamma_V", m.Gamma_V},
                         {"Gamma_H", m.Gamma_H == 0.0 ? 0.0 : m.Gamma_H},
                         {"U_alpha", value(m.U_alpha)},
                         {"U_F", value(m.U_F)},
                         {"Gamma_alpha", value(m.Gamma_alpha)},
                         {"Gamma_F", value(m.Gamma_F)}};
    j["characteristic"] = {{"A1", an.characteristic.A1}, {"A2", an.characteristic.A2}, {"A3", an.characteristic.A3}};

    const Roots& r = an.roots;
    const ModeCharacteristics& mc = an.modes;
    json eig = json::array();
    for (const auto& z : r.eigenvalues()) eig.push_back({z.real(), z.imag()});
    const bool osc = r.kind == RootsKind::oscillatory;
    j["roots"] = {{"kind", kind_name(r.kind)},
                  {"s1", r.s1},
                  {"a", osc ? json(r.a) : json(nullptr)},
                  {"b", osc ? json(r.b) : json(nullptr)},
                  {"s2", osc ? json(nullptr) : json(r.s2)},
                  {"s3", osc ? json(nullptr) : json(r.s3)},
                  {"eigenvalues", eig},
                  {"period_s", value(mc.period_s)},
                  {"damping_ratio", value(mc.damping_ratio)},
                  {"natural_frequency_rad_s", value(mc.natural_frequency_rad_s)},
                  {"time_to_half_s", value(mc.time_to_half_s)},
                  {"time_to_double_s", value(mc.time_to_double_s)},
                  {"time_to_half_aperiodic_s", value(mc.time_to_half_aperiodic_s)},
                  {"time_to_double_aperiodic_s", value(mc.time_to_double_aperiodic_s)},
                  {"cycles_to_half", value(mc.cycles_to_half)},
                  {"stable", mc.stability == Stability::stable},
                  {"stability", stability_text(mc.stability)}};
    j["damp"] = damp_json(an);

    const Approximations& ap = an.approximations;
    j["approximations"] = {{"s1", estimate_json(ap.s1)},
                           {"a", estimate_json(ap.a)},
                           {"b", estimate_json(ap.b)},
                           {"b_sqrtA2", estimate_json(ap.b_sqrtA2)},
                           {"period_s", estimate_json(ap.period_s)},
                           {"period_lanchester_s", estimate_json(ap.period_lanchester_s)},
                           {"s1_physical", estimate_json(ap.s1_physical)},
                           {"a_physical", estimate_json(ap.a_physical)},
                           {"damping_ratio", estimate_json(ap.damping_ratio)},
                           {"rel_error_s1", value(ap.s1.rel_error())},
                           {"rel_error_a", value(ap.a.rel_error())},
                           {"rel_error_b", value(ap.b.rel_error())},
                           {"rel_error_b_sqrtA2", value(ap.b_sqrtA2.rel_error())},
                           {"rel_error_period", value(ap.period_s.rel_error())},
                           {"rel_error_period_lanchester", value(ap.period_lanchester_s.rel_error())},
                           {"rel_error_s1_physical", value(ap.s1_physical.rel_error())},
                           {"rel_error_a_physical", value(ap.a_physical.rel_error())},
                           {"rel_error_damping_ratio", value(ap.damping_ratio.rel_error())}};

    const AperiodicShape& as = an.shapes.aperiodic;
    json shapes;
    shapes["aperiodic"] = {{"H_over_V", value(as.H_over_V)}, {"H_over_gamma", value(as.H_over_gamma)},
                           {"V_over_gamma", value(as.V_over_gamma)}};
    if (an.shapes.phugoid) {
        const PhugoidShape& ps = *an.shapes.phugoid;
        shapes["phugoid"] = {{"H_over_V", value(ps.H_over_V)},
                             {"H_over_gamma", value(ps.H_over_gamma)},
                             {"V_over_gamma", value(ps.V_over_gamma)},
                             {"phase_H_minus_V_deg", value(ps.phase_H_minus_V_deg)},
                             {"phase_H_minus_gamma_deg", value(ps.phase_H_minus_gamma_deg)},
                             {"phase_gamma_minus_V_deg", value(ps.phase_gamma_minus_V_deg)},
                             {"phase_H_minus_V_cosine_form_deg", value(cosine_form_difference_deg(ps.phase_H_minus_V_deg))},
                             {"phase_H_minus_gamma_cosine_form_deg",
                              value(cosine_form_difference_deg(ps.phase_H_minus_gamma_deg))},
                             {"phase_gamma_minus_V_cosine_form_deg",
                              value(cosine_form_difference_deg(ps.phase_gamma_minus_V_deg))}};
    } else {
        shapes["phugoid"] = nullptr;
    }
    j["mode_shapes"] = shapes;

    json responses = json::array();
    for (const FreeResponse& fr : an.responses) responses.push_back(response_json(fr, m.speed_mps));
    j["responses"] = responses;
    return j;
}

}  // namespace phugoid::io
