// The human report of `phugoid analyze`.
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/i18n.hpp"
#include "io/outcome_text.hpp"
#include "io/phase_forms.hpp"
#include "io/render_damp.hpp"
#include "io/render.hpp"
#include "io/render_full_report.hpp"
#include "io/report_rows.hpp"

namespace phugoid::io {
namespace {

constexpr double rad_to_deg = constants::rad_deg;

using report::number;
using report::quantity;
using report::Row;
using report::section;

// An engine preset as the report names it: the case file's word in English, words in Portuguese
// (the msgids of the presets without an underscore are the figures' legends too).
std::string engine_label(const std::string& preset) {
    if (preset == "rocket") return tr("rocket");
    if (preset == "ramjet") return tr("ramjet");
    if (preset == "supersonic_jet") return tr("supersonic_jet");
    if (preset == "subsonic_jet") return tr("subsonic_jet");
    if (preset == "turbofan") return tr("turbofan");
    if (preset == "turboprop") return tr("turboprop");
    if (preset == "piston") return tr("piston");
    return preset;
}

std::string header_text(const Case& c, const Analysis& an) {
    std::string out = trf("phugoid analysis: {}", an.name) + "\n\n";
    if (!c.aircraft) return out;
    const Aircraft& ac = *c.aircraft;
    Table t{tr("Aircraft"), {}, {}, {}};
    t.rows.push_back(quantity(tr("mass m"), ac.mass_kg, "kg"));
    t.rows.push_back(quantity(tr("wing area S"), ac.wing_area_m2, "m²"));
    t.rows.push_back(quantity(tr("thrust angle α_F"), ac.thrust_angle_rad * rad_to_deg, "deg"));
    t.rows.push_back(quantity(tr("zero-α lift C_L0"), ac.CL0, ""));
    t.rows.push_back(quantity(tr("lift slope C_Lα"), ac.CL_alpha_per_rad, "1/rad",
                              fmt::format("= {} /deg", number(ac.CL_alpha_per_rad / rad_to_deg))));
    t.rows.push_back(quantity(tr("zero-lift drag C_D0"), ac.CD0, "", "C_D = C_D0 + k C_L²"));
    t.rows.push_back(quantity(tr("induced drag factor k"), ac.k, ""));
    if (ac.alpha_max_rad) t.rows.push_back(quantity(tr("alpha_max"), *ac.alpha_max_rad * rad_to_deg, "deg"));
    const std::string engine =
        ac.engine.preset.empty() ? std::string(tr("explicit exponents")) : engine_label(ac.engine.preset);
    t.rows.push_back({std::string(tr("engine")), engine, std::string(),
                      fmt::format("n_V = {}, n_ρ = {}: F/F_e = (V/V_e)^n_V (ρ/ρ_e)^n_ρ", number(ac.engine.n_V),
                                  number(ac.engine.n_rho))});
    return out + section(t);
}

std::string atmosphere_text(const Case& c, const Analysis& an) {
    const AtmosphereState& s = *an.atmosphere;
    const Condition& cond = *c.condition;
    std::string model = cond.atmosphere == AtmosphereModel::isa ? "ISA" : tr("ISA values, constant density (ρ_H = 0)");
    if (cond.isa_offset_K != 0.0)
        model += trf(", ISA{}{} K (pressure altitude)", cond.isa_offset_K > 0.0 ? "+" : "", number(cond.isa_offset_K));
    Table t{trf("Atmosphere ({})", model), {}, {}, {}};
    t.rows.push_back(quantity(tr("altitude H_e"), s.altitude_m, "m", tr("geopotential")));
    t.rows.push_back(quantity(tr("temperature T"), s.temperature_K, "K"));
    t.rows.push_back(quantity(tr("pressure p"), s.pressure_Pa, "Pa"));
    t.rows.push_back(quantity(tr("density ρ"), s.density_kg_m3, "kg/m³"));
    t.rows.push_back(quantity(tr("density gradient ρ_H"), s.rho_H_per_m, "1/m", "(1/ρ) dρ/dH"));
    t.rows.push_back(quantity(tr("speed of sound"), s.speed_of_sound_mps, "m/s"));
    return section(t);
}

// The trim's limits at this altitude, one line: the least speed at alpha_max and that of least thrust.
std::string trim_limits_line(const Analysis& an) {
    if (!an.trim_limits) return {};
    const TrimLimits& l = *an.trim_limits;
    const auto speed = [](const std::optional<double>& v) { return v ? number(*v) + " m/s" : std::string(tr("none")); };
    return "\n  " + trf("limits: least speed (at α_max) {}; speed of least thrust (best E' cos(α+α_F)) {}",
                        l.alpha_max_rad ? speed(l.min_speed_mps) : std::string(tr("— (no alpha_max)")),
                        speed(l.best_E_prime_speed_mps));
}

std::string trim_text(const Analysis& an) {
    const TrimResult& r = *an.trim;
    Table t{tr("Level-flight trim"), {}, {}, {}};
    t.rows.push_back(quantity(tr("speed V_e"), r.speed_mps, "m/s"));
    t.rows.push_back(quantity("Mach", r.mach, ""));
    t.rows.push_back(quantity(tr("dynamic pressure q"), r.dynamic_pressure_Pa, "Pa"));
    if (r.status != TrimStatus::ok || an.status == AnalysisStatus::overflow) {
        if (r.status == TrimStatus::alpha_above_max)
            t.rows.push_back(quantity(tr("angle of attack α_e"), r.alpha_rad * rad_to_deg, "deg"));
        t.note = "  " + trf("NO TRIM: {}", analysis_failure_text(an, true)) + trim_limits_line(an);
        return section(t);
    }
    t.rows.push_back(quantity(tr("angle of attack α_e"), r.alpha_rad * rad_to_deg, "deg"));
    t.rows.push_back(quantity(tr("lift coefficient C_L"), r.CL, ""));
    t.rows.push_back(quantity(tr("drag coefficient C_D"), r.CD, ""));
    t.rows.push_back(quantity("C_Dα = 2k C_L C_Lα", r.CD_alpha_per_rad, "1/rad"));
    t.rows.push_back(quantity(tr("thrust F_e"), r.thrust_N, "N"));
    t.rows.push_back(quantity("E' = C_L/C_D + tan(α_e+α_F)", r.E_prime, ""));
    t.note = "  " +
             trf("solver iterations: {}, relative residual {}", r.iterations, format_significant(r.residual, 2)) +
             trim_limits_line(an);
    return section(t);
}

std::string model_text(const Analysis& an) {
    const LinearModel& m = *an.model;
    const Eigen::Matrix3d A = m.A();
    const auto B = m.B();
    Table t{tr("Linear model  dX/dt = A X + B U,  X = (ΔV/V_e, ΔH, γ),  U = (Δα, ΔF/F_e)"), {}, {}, {}};
    t.header = {"", "ΔV/V_e", "ΔH [m]", "γ [rad]"};
    if (B) t.header.insert(t.header.end(), {"Δα [rad]", "ΔF/F_e"});
    const char* rows[3] = {"d(ΔV/V_e)/dt [1/s]", "d(ΔH)/dt [m/s]", "dγ/dt [rad/s]"};
    for (int i = 0; i < 3; ++i) {
        Row row{std::string(rows[i]), A(i, 0), A(i, 1), A(i, 2)};
        if (B) row.insert(row.end(), {(*B)(i, 0), (*B)(i, 1)});
        t.rows.push_back(row);
    }
    std::string out = section(t);
    Table e{"", {}, {}, {}};
    e.rows.push_back(quantity("U_V", m.U_V, "1/s"));
    e.rows.push_back(quantity("U_H", m.U_H, "1/(m s)"));
    e.rows.push_back(quantity("U_γ", m.U_gamma, "1/s", "−g/V_e"));
    e.rows.push_back(quantity("Γ_V", m.Gamma_V, "1/s"));
    e.rows.push_back(quantity("Γ_H", m.Gamma_H, "1/(m s)"));
    if (B) {
        e.rows.push_back(quantity("U_α", m.U_alpha, "1/s"));
        e.rows.push_back(quantity("U_F", m.U_F, "1/s"));
        e.rows.push_back(quantity("Γ_α", m.Gamma_alpha, "1/s"));
        e.rows.push_back(quantity("Γ_F", m.Gamma_F, "1/s"));
    }
    return out + section(e);
}

std::string roots_text(const Analysis& an) {
    const Characteristic& c = an.characteristic;
    Table ce{tr("Characteristic equation  s³ + A1 s² + A2 s + A3 = 0"), {}, {}, {}};
    ce.rows.push_back(quantity("A1", c.A1, "1/s"));
    ce.rows.push_back(quantity("A2", c.A2, "1/s²"));
    ce.rows.push_back(quantity("A3", c.A3, "1/s³"));

    const Roots& r = an.roots;
    const ModeCharacteristics& m = an.modes;
    const char* stability = m.stability == Stability::stable     ? tr("stable")
                             : m.stability == Stability::neutral ? tr("neutral")
                                                                 : tr("UNSTABLE");
    Table t{trf("Roots ({})", stability), {}, {}, {}};
    t.rows.push_back(quantity(tr("aperiodic root s1"), r.s1, "1/s"));
    if (r.kind == RootsKind::oscillatory) {
        t.rows.push_back({std::string(tr("phugoid pair a ± ib")), fmt::format("{} ± {}i", number(r.a), number(r.b)),
                          std::string("1/s"), std::string()});
        t.rows.push_back(quantity(tr("period T = 2π/b"), m.period_s, "s"));
        t.rows.push_back(quantity(tr("natural frequency ω_n"), m.natural_frequency_rad_s, "rad/s"));
        t.rows.push_back(quantity(tr("damping ratio ζ = −a/ω_n"), m.damping_ratio, ""));
        if (m.time_to_half_s) {
            t.rows.push_back(quantity(tr("phugoid time to half amplitude"), m.time_to_half_s, "s"));
            t.rows.push_back(quantity(tr("cycles to half amplitude"), m.cycles_to_half, ""));
        } else if (m.time_to_double_s) {
            t.rows.push_back(quantity(tr("phugoid time to DOUBLE amplitude"), m.time_to_double_s, "s"));
        } else {
            t.rows.push_back({std::string(tr("phugoid amplitude")), std::string(tr("constant (a = 0)")), std::string(),
                              std::string()});
        }
    } else {
        t.rows.push_back({std::string(tr("other roots s2, s3")), fmt::format("{}, {}", number(r.s2), number(r.s3)),
                          std::string("1/s"), std::string(tr("three real roots: no oscillation"))});
    }
    if (m.time_to_half_aperiodic_s)
        t.rows.push_back(quantity(tr("aperiodic time to half"), m.time_to_half_aperiodic_s, "s"));
    else if (m.time_to_double_aperiodic_s)
        t.rows.push_back(quantity(tr("aperiodic time to DOUBLE"), m.time_to_double_aperiodic_s, "s"));
    else
        t.rows.push_back(
            {std::string(tr("aperiodic mode")), std::string(tr("neutral (s1 = 0)")), std::string(), std::string()});
    return section(ce) + section(t);
}

std::string approximations_text(const Analysis& an) {
    const Approximations& ap = an.approximations;
    Table t{tr("Approximations (notes §10.4) against the exact values"),
            {"", tr("approximation"), tr("exact"), tr("rel. error")},
            {},
            {}};
    auto row = [&](std::string label, const Estimate& e) {
        Cell err;
        if (const auto rel_error = e.rel_error()) {
            const double percent = *rel_error * 100.0;
            err = fmt::format("{:+.3f} %", std::abs(percent) < 0.0005 ? 0.0 : percent);  // +0.000 %, never -0.000 %
        }
        if (e.approx || e.exact) t.rows.push_back({std::move(label), cell(e.approx), cell(e.exact), err});
    };
    row("s1 ≈ −A3/A2 [1/s]", ap.s1);
    row("s1 ≈ gρ_H(2n_ρ−n_V)/(V E'(2g/V²−ρ_H))", ap.s1_physical);
    row("a ≈ (A3/A2 − A1)/2 [1/s]", ap.a);
    row("a ≈ (g/2VE')(−(2n_ρ−n_V)ρ_H/(2g/V²−ρ_H) + n_V−2)", ap.a_physical);
    row("b ≈ √(A2 + 2a A3/A2 − a²) [1/s]", ap.b);
    row("b ≈ √A2 [1/s]", ap.b_sqrtA2);
    row("T ≈ 2π/√(g(2g/V²−ρ_H)) [s]", ap.period_s);
    row("T ≈ π√2 V/g (Lanchester) [s]", ap.period_lanchester_s);
    row("ζ ≈ 1/(√2 E')", ap.damping_ratio);
    return section(t);
}

std::string shapes_text(const Analysis& an) {
    const AperiodicShape& a = an.shapes.aperiodic;
    Table t{tr("Mode shapes (eigenvector ratios; V is ΔV/V_e, H in m, γ in rad; independent of the initial condition)"),
            {"", tr("aperiodic (A ratios)"), tr("phugoid (K ratios)"), tr("phugoid phase"), tr("sine form [deg]"),
             tr("cosine form [deg]")},
            {},
            {}};
    const std::optional<PhugoidShape>& p = an.shapes.phugoid;
    auto pick = [&](auto member) -> std::optional<double> { return p ? (*p).*member : std::nullopt; };
    auto row = [&](const char* ratio, const std::optional<double>& aperiodic, const std::optional<double>& phugoid,
                   const char* difference, const std::optional<double>& sine_deg) {
        t.rows.push_back({std::string(ratio), cell(aperiodic), cell(phugoid), p ? Cell(std::string(difference)) : Cell(),
                          cell(sine_deg), cell(cosine_form_difference_deg(sine_deg))});
    };
    row("H/V", a.H_over_V, pick(&PhugoidShape::H_over_V), "ψ_H − ψ_V", pick(&PhugoidShape::phase_H_minus_V_deg));
    row("H/γ", a.H_over_gamma, pick(&PhugoidShape::H_over_gamma), "ψ_H − ψ_γ", pick(&PhugoidShape::phase_H_minus_gamma_deg));
    row("V/γ", a.V_over_gamma, pick(&PhugoidShape::V_over_gamma), "ψ_γ − ψ_V", pick(&PhugoidShape::phase_gamma_minus_V_deg));
    t.note = tr(
        "  sine form: x = K e^{at} sin(bt + ψ), in (−180°, 180°]; cosine form, the notes': x = K e^{at} cos(bt − ψ),\n"
        "  a difference the negative of the sine form's, in [0°, 360°)");
    return section(t);
}

std::string responses_text(const Analysis& an) {
    std::string out;
    const double V = an.model->speed_mps;
    const bool osc = an.roots.kind == RootsKind::oscillatory;
    for (std::size_t i = 0; i < an.responses.size(); ++i) {
        const FreeResponse& fr = an.responses[i];
        Table t{trf("Free response {}: ΔV = {} m/s (ΔV/V_e = {}), ΔH = {} m, γ = {} deg", i + 1, number(fr.x0(0) * V),
                    number(fr.x0(0)), number(fr.x0(1)), number(fr.x0(2) * rad_to_deg)),
                {},
                {},
                {}};
        if (!fr.variables) {
            t.note = tr("  repeated roots: the response is not a sum of distinct exponentials");
            out += section(t);
            continue;
        }
        if (osc) {
            t.header = {"", "A", "B", "C", "K", "ψ [deg]", "ψ_cos [deg]"};
            t.note = tr("  x = A e^{s1 t} + e^{at} (B cos bt + C sin bt) = A e^{s1 t} + K e^{at} sin(bt + ψ)\n"
                        "  ψ_cos: the same as K e^{at} cos(bt − ψ_cos), the phase the notes' Airbus table prints");
        } else {
            t.header = {"", "A (e^{s1 t})", "A2 (e^{s2 t})", "A3 (e^{s3 t})"};
            t.note = "  x = A e^{s1 t} + A2 e^{s2 t} + A3 e^{s3 t}";
        }
        struct Line { const char* label; std::size_t var; double factor; };
        const Line lines[] = {{"ΔV/V_e", 0, 1.0}, {"ΔV [m/s]", 0, V}, {"ΔH [m]", 1, 1.0}, {"γ [rad]", 2, 1.0}, {"γ [deg]", 2, rad_to_deg}};
        for (const Line& l : lines) {
            const VariableResponse& v = (*fr.variables)[l.var];
            auto s = [&](const std::optional<double>& x) -> Cell { return x ? Cell(*x * l.factor) : Cell(); };
            auto deg = [&](const std::optional<double>& x) -> Cell { return x ? Cell(*x * rad_to_deg) : Cell(); };
            if (osc) t.rows.push_back({std::string(l.label), v.A * l.factor, s(v.B), s(v.C), s(v.K), deg(v.psi_rad), deg(v.psi_cos_rad)});
            else t.rows.push_back({std::string(l.label), v.A * l.factor, s(v.A2), s(v.A3)});
        }
        if (fr.ill_conditioned)
            t.note += "\n  " + trf("WARNING: the roots nearly coincide (relative separation {}): "
                                   "these coefficients are large, cancel and are only as good as the "
                                   "roots; time histories use e^(At) x0",
                                   format_significant(fr.root_separation, 2));
        out += section(t);
    }
    return out;
}

}  // namespace

std::string analysis_text(const Case& c, const Analysis& an) {
    std::string out = header_text(c, an);
    if (an.atmosphere) out += atmosphere_text(c, an);
    if (an.trim) out += trim_text(an);
    out += full_model_text(an);
    if (!an.ok()) return out;
    out += model_text(an) + roots_text(an) + damp_text(an) + approximations_text(an) + shapes_text(an) + responses_text(an);
    while (out.size() >= 2 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
    return out;
}

}  // namespace phugoid::io
