#include "io/columns.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include "core/constants.hpp"

namespace phugoid::io {
namespace {

// A reader's result: the value into `out`, true when it exists.
bool put(double& out, double x) {
    out = x;
    return true;
}
bool put(double& out, const std::optional<double>& x) {
    if (x) out = *x;
    return x.has_value();
}

// The trim's numbers exist only for a usable trim (alpha_deg also when it exceeds alpha_max).
bool trimmed(const Analysis& a) {
    return a.trim && a.trim->status == TrimStatus::ok && a.status != AnalysisStatus::overflow;
}
bool pair(const Analysis& a) { return a.ok() && a.roots.kind == RootsKind::oscillatory; }

// The full model's (or the Etkin form's) modes, when computed.
const FullModes* full_modes(const Analysis& a) {
    if (a.full && a.full->ok()) return &a.full->modes;
    if (a.etkin && a.etkin->ok()) return &a.etkin->modes;
    if (a.dimensional && a.dimensional->ok()) return &a.dimensional->modes;
    return nullptr;
}
const Mode* full_phugoid(const Analysis& a) {
    const FullModes* m = full_modes(a);
    return m != nullptr ? &m->phugoid : nullptr;
}
const Mode* full_oscillatory_phugoid(const Analysis& a) {
    const Mode* m = full_phugoid(a);
    return m != nullptr && m->kind == ModeKind::oscillatory ? m : nullptr;
}
const Mode* short_period(const Analysis& a) {
    const FullModes* m = full_modes(a);
    return m != nullptr ? &m->short_period : nullptr;
}
const Mode* quasi_static_phugoid(const Analysis& a) {
    if (a.full && a.full->ok()) return a.full->quasi_static ? &a.full->quasi_static->model.phugoid : nullptr;
    if (a.etkin && a.etkin->ok()) return a.etkin->quasi_static ? &a.etkin->quasi_static->phugoid : nullptr;
    if (a.dimensional && a.dimensional->ok())
        return a.dimensional->quasi_static ? &a.dimensional->quasi_static->phugoid : nullptr;
    return nullptr;
}
const ComparisonRow* cg_row(const Analysis& a) { return a.full && a.full->ok() ? &a.full->comparison.cg : nullptr; }

std::string_view level_name(FlyingQualitiesLevel level) {
    switch (level) {
        case FlyingQualitiesLevel::level_1: return "1";
        case FlyingQualitiesLevel::level_2: return "2";
        case FlyingQualitiesLevel::level_3: return "3";
        case FlyingQualitiesLevel::below_level_3: break;
    }
    return "below level 3";
}

const LongitudinalFlyingQualities* fq(const Analysis& a) {
    return a.flying_qualities ? &*a.flying_qualities : nullptr;
}
std::string_view level_name(const std::optional<FlyingQualitiesLevel>& level) {
    return level ? level_name(*level) : std::string_view();
}
std::string_view level_name(const std::optional<FqVerdict>& v) {
    return v ? level_name(v->level) : std::string_view();
}

constexpr auto registry = std::to_array<Column>({
    {"name", "", "the case's name", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view { return a.name; }},
    {"altitude_m", "m", "geopotential altitude H_e",
     [](const Analysis& a, double& v) { return a.atmosphere && put(v, a.atmosphere->altitude_m); }},
    {"speed_mps", "m/s", "true airspeed V_e",
     [](const Analysis& a, double& v) {
         if (a.trim) return put(v, a.trim->speed_mps);
         if (a.etkin) return put(v, a.etkin->speed_mps);  // u0 of stability derivatives
         if (a.dimensional) return put(v, a.dimensional->V_mps);
         return a.model && put(v, a.model->speed_mps);
     }},
    {"mach", "1", "Mach number V_e/a", [](const Analysis& a, double& v) { return a.trim && put(v, a.trim->mach); }},
    {"density_kg_m3", "kg/m^3", "air density rho",
     [](const Analysis& a, double& v) {
         if (a.etkin) return put(v, a.etkin->density_kg_m3);  // rho of stability derivatives
         return a.atmosphere && put(v, a.atmosphere->density_kg_m3);
     }},
    {"rho_H_per_m", "1/m", "density gradient rho_H = (1/rho) drho/dH",
     [](const Analysis& a, double& v) { return a.atmosphere && put(v, a.atmosphere->rho_H_per_m); }},
    {"alpha_deg", "deg", "trim angle of attack alpha_e (also when above alpha_max)",
     [](const Analysis& a, double& v) {
         if (!a.trim || a.status == AnalysisStatus::overflow) return false;
         if (a.trim->status != TrimStatus::ok && a.trim->status != TrimStatus::alpha_above_max) return false;
         return put(v, a.trim->alpha_rad * constants::rad_deg);
     }},
    {"CL", "1", "trim lift coefficient C_L",
     [](const Analysis& a, double& v) { return trimmed(a) && put(v, a.trim->CL); }},
    {"CD", "1", "trim drag coefficient C_D",
     [](const Analysis& a, double& v) { return trimmed(a) && put(v, a.trim->CD); }},
    {"thrust_N", "N", "trim thrust F_e",
     [](const Analysis& a, double& v) { return trimmed(a) && put(v, a.trim->thrust_N); }},
    {"E_prime", "1", "E' = C_L/C_D + tan(alpha_e + alpha_F)",
     [](const Analysis& a, double& v) { return trimmed(a) && put(v, a.trim->E_prime); }},
    {"n_V", "1", "thrust exponent of speed, F ~ V^n_V",
     [](const Analysis& a, double& v) { return a.engine && put(v, a.engine->n_V); }},
    {"n_rho", "1", "thrust exponent of density, F ~ rho^n_rho",
     [](const Analysis& a, double& v) { return a.engine && put(v, a.engine->n_rho); }},
    {"A1", "1/s", "characteristic cubic s^3 + A1 s^2 + A2 s + A3",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.characteristic.A1); }},
    {"A2", "1/s^2", "characteristic cubic coefficient A2",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.characteristic.A2); }},
    {"A3", "1/s^3", "characteristic cubic coefficient A3",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.characteristic.A3); }},
    {"s1", "1/s", "the real root (height mode)",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.roots.s1); }},
    {"a", "1/s", "real part of the phugoid pair a +- ib",
     [](const Analysis& a, double& v) { return pair(a) && put(v, a.roots.a); }},
    {"b", "rad/s", "imaginary part of the phugoid pair (b > 0)",
     [](const Analysis& a, double& v) { return pair(a) && put(v, a.roots.b); }},
    {"period_s", "s", "phugoid period 2 pi/b",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.period_s); }},
    {"damping_ratio", "1", "phugoid damping ratio -a/sqrt(a^2 + b^2)",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.damping_ratio); }},
    {"time_to_half_s", "s", "phugoid time to half amplitude",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.time_to_half_s); }},
    {"s1_approx", "1/s", "approximation -A3/A2 of s1",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.s1.approx); }},
    {"a_approx", "1/s", "approximation (A3/A2 - A1)/2 of a",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.a.approx); }},
    {"b_approx", "rad/s", "approximation sqrt(A2 + 2a A3/A2 - a^2) of b",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.b.approx); }},
    {"period_approx_s", "s", "approximate period 2 pi/sqrt(g (2g/V^2 - rho_H))",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.period_s.approx); }},
    {"period_lanchester_s", "s", "Lanchester's period pi sqrt(2) V/g",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.period_lanchester_s.approx); }},
    {"status", "", "ok, or no_trim: and the reason", nullptr,
     [](const Analysis& a, std::string& scratch) { return status_text(a, scratch); }},
    {"natural_frequency_rad_s", "rad/s", "phugoid natural frequency sqrt(a^2 + b^2)",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.natural_frequency_rad_s); }},
    {"time_to_double_s", "s", "phugoid time to double amplitude ln 2/a (a growing pair)",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.time_to_double_s); }},
    {"cycles_to_half", "1", "phugoid cycles to half amplitude, time_to_half_s/period_s",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.cycles_to_half); }},
    {"time_to_half_s1_s", "s", "height mode's time to half ln 2/-s1 (s1 < 0)",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.time_to_half_aperiodic_s); }},
    {"time_to_double_s1_s", "s", "height mode's time to double ln 2/s1 (s1 > 0)",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.modes.time_to_double_aperiodic_s); }},
    {"stability", "", "stable, neutral (a root with zero real part) or unstable (a growing root)", nullptr,
     [](const Analysis& a, std::string&) { return a.ok() ? stability_text(a.modes.stability) : std::string_view(); }},
    {"rel_error_s1", "1", "relative error (s1_approx - s1)/s1",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.s1.rel_error()); }},
    {"rel_error_a", "1", "relative error (a_approx - a)/a",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.a.rel_error()); }},
    {"rel_error_b", "1", "relative error (b_approx - b)/b",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.b.rel_error()); }},
    {"rel_error_period", "1", "relative error (period_approx_s - period_s)/period_s",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.period_s.rel_error()); }},
    {"rel_error_period_lanchester", "1", "relative error (period_lanchester_s - period_s)/period_s",
     [](const Analysis& a, double& v) { return a.ok() && put(v, a.approximations.period_lanchester_s.rel_error()); }},
    {"delta_e_deg", "deg", "full model: trim elevator -(Cm0 + Cm_alpha alpha_e)/Cm_delta (needs Cm_delta)",
     [](const Analysis& a, double& v) {
         return a.full && a.full->trim.delta_e_rad && put(v, *a.full->trim.delta_e_rad * constants::rad_deg);
     },
     nullptr, true},
    {"static_margin", "1", "full model: static margin -Cm_alpha/CL_alpha [chords]",
     [](const Analysis& a, double& v) { return a.full && put(v, a.full->trim.static_margin); }, nullptr, true},
    {"s1_full", "1/s", "full model: the height root",
     [](const Analysis& a, double& v) {
         const FullModes* m = full_modes(a);
         return m != nullptr && m->height && put(v, m->height->eigenvalue);
     },
     nullptr, true},
    {"a_full", "1/s", "full model: real part of the phugoid pair",
     [](const Analysis& a, double& v) {
         const Mode* m = full_oscillatory_phugoid(a);
         return m != nullptr && put(v, m->eigenvalues[0].real());
     },
     nullptr, true},
    {"b_full", "rad/s", "full model: imaginary part of the phugoid pair (b > 0)",
     [](const Analysis& a, double& v) {
         const Mode* m = full_oscillatory_phugoid(a);
         return m != nullptr && put(v, std::abs(m->eigenvalues[0].imag()));
     },
     nullptr, true},
    {"natural_frequency_full_rad_s", "rad/s", "full model: phugoid natural frequency",
     [](const Analysis& a, double& v) {
         const Mode* m = full_phugoid(a);
         return m != nullptr && put(v, m->natural_frequency_rad_s);
     },
     nullptr, true},
    {"damping_ratio_full", "1", "full model: phugoid damping ratio",
     [](const Analysis& a, double& v) {
         const Mode* m = full_phugoid(a);
         return m != nullptr && put(v, m->damping_ratio);
     },
     nullptr, true},
    {"period_full_s", "s", "full model: phugoid period",
     [](const Analysis& a, double& v) {
         const Mode* m = full_phugoid(a);
         return m != nullptr && put(v, m->period_s);
     },
     nullptr, true},
    {"sp_natural_frequency_rad_s", "rad/s", "full model: short-period natural frequency",
     [](const Analysis& a, double& v) {
         const Mode* m = short_period(a);
         return m != nullptr && put(v, m->natural_frequency_rad_s);
     },
     nullptr, true},
    {"sp_damping_ratio", "1", "full model: short-period damping ratio",
     [](const Analysis& a, double& v) {
         const Mode* m = short_period(a);
         return m != nullptr && put(v, m->damping_ratio);
     },
     nullptr, true},
    {"period_qs_s", "s", "full model: phugoid period of the quasi-static reduction",
     [](const Analysis& a, double& v) {
         const Mode* m = quasi_static_phugoid(a);
         return m != nullptr && put(v, m->period_s);
     },
     nullptr, true, full_part_quasi_static},
    {"damping_ratio_qs", "1", "full model: phugoid damping ratio of the quasi-static reduction",
     [](const Analysis& a, double& v) {
         const Mode* m = quasi_static_phugoid(a);
         return m != nullptr && put(v, m->damping_ratio);
     },
     nullptr, true, full_part_quasi_static},
    {"period_error_cg", "1", "full model: the CG model's period error (T_cg - T_full)/T_full",
     [](const Analysis& a, double& v) {
         const ComparisonRow* r = cg_row(a);
         return r != nullptr && put(v, r->rel_error_period);
     },
     nullptr, true, full_part_comparison},
    {"damping_ratio_error_cg", "1", "full model: the CG model's damping-ratio error (zeta_cg - zeta_full)/zeta_full",
     [](const Analysis& a, double& v) {
         const ComparisonRow* r = cg_row(a);
         return r != nullptr && put(v, r->rel_error_damping_ratio);
     },
     nullptr, true, full_part_comparison},
    {"phugoid_level", "", "full model: MIL-F-8785C 3.2.1.2 phugoid level (1, 2, 3 or below level 3)", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view {
         if (a.full && a.full->ok()) return level_name(a.full->flying_qualities.level);
         if (a.etkin && a.etkin->ok()) return level_name(a.etkin->flying_qualities.level);
         if (a.dimensional && a.dimensional->ok()) return level_name(a.dimensional->flying_qualities.level);
         return {};
     },
     true, full_part_flying_qualities, true},
    {"phugoid_level_cg", "", "full model: MIL-F-8785C 3.2.1.2 level of the CG model's phugoid", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view {
         return a.full && a.full->ok() ? level_name(a.full->cg_flying_qualities.level) : std::string_view();
     },
     true, full_part_cg_flying_qualities, true},
    {"fq_category", "", "full model: MIL-F-8785C Flight Phase Category used (A, B, C)", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view {
         if (!fq(a)) return {};
         switch (fq(a)->input.category) {
             case FlightPhaseCategory::A: return "A";
             case FlightPhaseCategory::B: return "B";
             case FlightPhaseCategory::C: break;
         }
         return "C";
     },
     true, full_part_longitudinal_fq},
    {"fq_class", "", "full model: MIL-F-8785C airplane Class given (empty if none)", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view {
         if (!fq(a) || !fq(a)->input.airplane_class) return {};
         switch (*fq(a)->input.airplane_class) {
             case AirplaneClass::I: return "I";
             case AirplaneClass::II: return "II";
             case AirplaneClass::II_L: return "II-L";
             case AirplaneClass::II_C: return "II-C";
             case AirplaneClass::III: return "III";
             case AirplaneClass::IV: break;
         }
         return "IV";
     },
     true, full_part_longitudinal_fq},
    {"n_alpha_g_per_rad", "g/rad", "full model: n/alpha: steady normal load factor per rad of alpha at constant speed",
     [](const Analysis& a, double& v) { return fq(a) && put(v, fq(a)->quantities.n_alpha_g_per_rad); },
     nullptr, true, full_part_longitudinal_fq},
    {"cap_per_g_s2", "1/(s^2 g)", "full model: CAP = omega_sp^2/(n/alpha), the criterion's",
     [](const Analysis& a, double& v) { return fq(a) && put(v, fq(a)->cap_per_g_s2); },
     nullptr, true, full_part_longitudinal_fq},
    {"cap_response_per_g_s2", "1/(s^2 g)", "full model: CAP of an elevator step: q_dot(0+)/dn_ss",
     [](const Analysis& a, double& v) { return fq(a) && put(v, fq(a)->quantities.cap_response_per_g_s2); },
     nullptr, true, full_part_longitudinal_fq},
    {"elevator_per_g_deg", "deg/g", "full model: elevator per g of steady load factor at constant speed",
     [](const Analysis& a, double& v) {
         return fq(a) && fq(a)->quantities.elevator_per_g_rad &&
                put(v, *fq(a)->quantities.elevator_per_g_rad * constants::rad_deg);
     },
     nullptr, true, full_part_longitudinal_fq},
    {"flight_path_slope_deg_per_kt", "deg/kt", "full model: dgamma/dV at fixed throttle, the speed changed by the elevator",
     [](const Analysis& a, double& v) { return fq(a) && put(v, fq(a)->flight_path_slope_deg_per_kt); },
     nullptr, true, full_part_longitudinal_fq},
    {"sp_damping_level", "", "full model: MIL-F-8785C 3.2.2.1.2 short-period damping level", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view { return fq(a) ? level_name(fq(a)->sp_damping) : ""; },
     true, full_part_longitudinal_fq, true},
    {"sp_frequency_level", "", "full model: MIL-F-8785C 3.2.2.1.1 short-period frequency (CAP) level", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view { return fq(a) ? level_name(fq(a)->sp_frequency) : ""; },
     true, full_part_longitudinal_fq, true},
    {"sp_level", "", "full model: the worse of the two short-period levels", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view { return fq(a) ? level_name(fq(a)->sp_level()) : ""; },
     true, full_part_longitudinal_fq, true},
    {"speed_stability_level", "", "full model: MIL-F-8785C 3.2.1.1 speed stability (tuck) level", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view {
         return fq(a) ? level_name(fq(a)->speed_stability.verdict.level) : "";
     },
     true, full_part_longitudinal_fq, true},
    {"tuck_time_to_double_s", "s", "full model: time to double of the tuck (empty without one)",
     [](const Analysis& a, double& v) { return fq(a) && put(v, fq(a)->speed_stability.time_to_double_s); },
     nullptr, true, full_part_longitudinal_fq},
    {"flight_path_level", "", "full model: MIL-F-8785C 3.2.1.3 flight-path stability level (empty unless category C)", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view { return fq(a) ? level_name(fq(a)->flight_path) : ""; },
     true, full_part_longitudinal_fq, true},
    {"fq_level", "", "full model: MIL-F-8785C longitudinal level: the worst of the criteria", nullptr,
     [](const Analysis& a, std::string&) -> std::string_view { return fq(a) ? level_name(fq(a)->level) : ""; },
     true, full_part_longitudinal_fq, true},
});

// The columns before the first full-model column.
constexpr std::size_t cg_column_count = [] {
    std::size_t n = 0;
    while (n < registry.size() && !registry[n].full_model) ++n;
    return n;
}();

}  // namespace

std::span<const Column> columns() { return columns(false); }

std::span<const Column> columns(bool full_model) {
    return full_model ? std::span<const Column>(registry) : std::span<const Column>(registry).first(cg_column_count);
}

const Column* find_column(std::string_view name) {
    for (const Column& c : registry)
        if (c.name == name) return &c;
    return nullptr;
}

std::string_view status_text(const Analysis& an, std::string& scratch) {
    if (an.full && !an.full->ok())
        return an.full->linearization.status == FullModelStatus::singular_descriptor
                   ? "full_model: singular descriptor (CL_alpha_dot = -2mu)"
                   : "full_model: numerical failure";
    if (an.etkin && !an.etkin->ok()) return "stability_derivatives: singular descriptor (Cz_alpha_dot = 2mu)";
    switch (an.status) {
        case AnalysisStatus::ok: return "ok";
        case AnalysisStatus::overflow: return "no_trim: numerical failure";
        case AnalysisStatus::no_trim: break;
    }
    const TrimStatus trim = an.trim ? an.trim->status : TrimStatus::no_solution;
    switch (trim) {
        case TrimStatus::alpha_above_max: {
            char text[160];
            const int n = std::snprintf(text, sizeof text, "no_trim: alpha %.4g deg > alpha_max %.4g deg",
                                        an.trim->alpha_rad * constants::rad_deg,
                                        an.trim->alpha_max_rad * constants::rad_deg);
            scratch.assign(text, static_cast<std::size_t>(n));
            return scratch;
        }
        case TrimStatus::degenerate: return "no_trim: degenerate trim (E' not usable)";
        case TrimStatus::not_converged: return "no_trim: solver did not converge";
        case TrimStatus::no_solution:
        case TrimStatus::ok: break;
    }
    return "no_trim: no level-flight solution";
}

std::string_view stability_text(Stability s) {
    switch (s) {
        case Stability::stable: return "stable";
        case Stability::neutral: return "neutral";
        case Stability::unstable: break;
    }
    return "unstable";
}

std::string status_text(const Analysis& an) {
    std::string scratch;
    return std::string(status_text(an, scratch));
}

}  // namespace phugoid::io
