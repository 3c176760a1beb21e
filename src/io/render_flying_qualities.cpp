#include "io/render_flying_qualities.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/case_schema.hpp"
#include "io/i18n.hpp"
#include "io/json_values.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {
namespace {

using nlohmann::json;

std::string sig(double x, int digits) { return format_significant(x, digits); }

// A limit as the standard's tables write it: 1.0, 10.0, 0.35, 2.7.
std::string limit_text(double x) {
    return x == std::floor(x) ? fmt::format("{:.1f}", x) : fmt::format("{:g}", x);
}

std::string_view op(const FqMiss& m) {
    if (m.maximum) return m.strict ? ">=" : ">";
    return m.strict ? "<=" : "<";
}

std::string miss_text(const FqMiss& m) {
    switch (m.quantity) {
        case FqQuantity::zeta_sp: return fmt::format("{} {} {} {}", tr("zeta_sp"), sig(m.value, 3), op(m), limit_text(m.limit));
        case FqQuantity::cap: return fmt::format("CAP {} {} {}", sig(m.value, 3), op(m), limit_text(m.limit));
        case FqQuantity::omega_sp:
            return fmt::format("{} {} {} {}", tr("omega_sp"), sig(m.value, 3), op(m), limit_text(m.limit));
        case FqQuantity::n_alpha: return fmt::format("n/alpha {} {} {}", sig(m.value, 3), op(m), limit_text(m.limit));
        case FqQuantity::zeta_p: return fmt::format("{} {} {} {:g}", tr("zeta"), sig(m.value, 3), op(m), m.limit);
        case FqQuantity::phugoid_T2:
        case FqQuantity::tuck_T2: return fmt::format("T2 {} s {} {:g} s", sig(m.value, 3), op(m), m.limit);
        case FqQuantity::flight_path_slope:
            return fmt::format("dgamma/dV {} deg/kt {} {:g}", sig(m.value, 3), op(m), m.limit);
    }
    return {};
}

// "meets Level 1", or the misses of the next better level: "CAP 0.18 < 0.28 (Level 1 minimum)".
std::string verdict_text(const FqVerdict& v) {
    if (v.level == FlyingQualitiesLevel::level_1) return tr("meets Level 1");
    if (v.missed_count == 0) return {};
    std::vector<std::string> parts;
    bool minimum = false, maximum = false;
    for (std::size_t i = 0; i < v.missed_count; ++i) {
        parts.push_back(miss_text(v.missed[i]));
        (v.missed[i].maximum ? maximum : minimum) = true;
    }
    const std::string which = minimum && maximum ? trf("(Level {} limits)", v.missed_level)
                              : maximum          ? trf("(Level {} maximum)", v.missed_level)
                                                 : trf("(Level {} minimum)", v.missed_level);
    return fmt::format("{} {}", fmt::join(parts, "; "), which);
}

std::string append(std::string a, const std::string& b) {
    if (a.empty()) return b;
    return b.empty() ? a : a + "; " + b;
}

struct English {
    std::optional<LanguageScope> scope;
    explicit English(bool translate) {
        if (!translate) scope.emplace(Language::en);
    }
};

std::string level_cell(const std::optional<FqVerdict>& v) {
    if (!v) return "—";
    switch (v->level) {
        case FlyingQualitiesLevel::level_1: return "1";
        case FlyingQualitiesLevel::level_2: return "2";
        case FlyingQualitiesLevel::level_3: return "3";
        case FlyingQualitiesLevel::below_level_3: break;
    }
    return tr("below level 3");
}

json level_value(const std::optional<FlyingQualitiesLevel>& level) {
    if (!level) return nullptr;
    switch (*level) {
        case FlyingQualitiesLevel::level_1: return 1;
        case FlyingQualitiesLevel::level_2: return 2;
        case FlyingQualitiesLevel::level_3: return 3;
        case FlyingQualitiesLevel::below_level_3: break;
    }
    return "below level 3";
}
json level_value(const std::optional<FqVerdict>& v) {
    return v ? level_value(std::optional(v->level)) : json(nullptr);
}

std::string_view axes_name(NAlphaAxes axes) {
    switch (axes) {
        case NAlphaAxes::body: return "body";
        case NAlphaAxes::stability: return "stability";
        case NAlphaAxes::wind: break;
    }
    return "wind";
}

std::optional<double> elevator_per_g_deg(const LongitudinalFlyingQualities& fq) {
    const auto& e = fq.quantities.elevator_per_g_rad;
    return e ? std::optional(*e * constants::rad_deg) : std::nullopt;
}

json paragraphs(unsigned deciding) {
    json out = json::array();
    if (deciding & fq_sp_damping) out.push_back("3.2.2.1.2");
    if (deciding & fq_sp_frequency) out.push_back("3.2.2.1.1");
    if (deciding & fq_phugoid) out.push_back("3.2.1.2");
    if (deciding & fq_speed_stability) out.push_back("3.2.1.1");
    if (deciding & fq_flight_path) out.push_back("3.2.1.3");
    return out;
}

}  // namespace

std::string sp_damping_reason(const LongitudinalFlyingQualities& fq, bool translate) {
    const English english(translate);
    if (!fq.sp_damping) return {};
    if (fq.sp_divergent_root) return trf("short period divergent (s = {:+.3g} 1/s)", *fq.sp_divergent_root);
    std::string out = verdict_text(*fq.sp_damping);
    if (fq.damping_note_above_20000_ft)
        out = append(out, tr("Table IV's Level 3 minimum may be reduced above 20 000 ft if the procuring activity "
                             "approves (not applied)"));
    return out;
}

std::string sp_frequency_reason(const LongitudinalFlyingQualities& fq, bool translate) {
    const English english(translate);
    if (!fq.sp_frequency) return {};
    std::string out;
    if (fq.sp_divergent_root) out = trf("short period divergent (s = {:+.3g} 1/s)", *fq.sp_divergent_root);
    else if (!fq.cap_per_g_s2) out = tr("n/alpha <= 0 or not known: CAP undefined");
    else out = verdict_text(*fq.sp_frequency);
    if (fq.input.category == FlightPhaseCategory::C && !fq.input.airplane_class)
        out = append(out, tr("class not given: classes I, II-C, IV limits used"));
    return out;
}

std::string phugoid_reason(const LongitudinalFlyingQualities& fq, bool translate) {
    const English english(translate);
    std::string out = verdict_text(fq.phugoid);
    if (out.empty()) out = tr("real roots");
    if (fq.speed_stability.divergent)
        out = append(out, tr("3.2.1.2 need not be met transonically where 3.2.1.1.1 relaxes static stability"));
    return out;
}

std::string speed_stability_reason(const LongitudinalFlyingQualities& fq, bool translate) {
    const English english(translate);
    const SpeedStability& s = fq.speed_stability;
    if (!s.divergent) return tr("meets Level 1");
    const double T2 = *s.time_to_double_s;
    return trf("aperiodic speed divergence (tuck), s = {:+.3g} 1/s, T2 = {} s {} 6 s", *s.root_per_s, sig(T2, 3),
               T2 >= 6.0 ? ">=" : "<") +
           "; " + tr("3.2.1.1.1 may relax this transonically");
}

std::string flight_path_reason(const LongitudinalFlyingQualities& fq, bool translate) {
    const English english(translate);
    if (!fq.flight_path_applies) return tr("category C only (landing approach)");
    if (!fq.flight_path) return tr("dgamma/dV not known");
    const std::string where = tr("at the trim speed (the standard asks for V_omin)");
    if (fq.flight_path->level == FlyingQualitiesLevel::level_1)
        return fmt::format("dgamma/dV {} deg/kt < 0.06 ", sig(*fq.flight_path_slope_deg_per_kt, 3)) + where;
    return verdict_text(*fq.flight_path) + " " + where;
}

std::string flying_qualities_text(const LongitudinalFlyingQualities& fq) {
    const FlyingQualitiesInput& in = fq.input;
    const std::string category = in.category_given ? trf("category {}", category_name(in.category))
                                                   : trf("category {} by default", category_name(in.category));
    const std::string klass = in.airplane_class ? trf("class {}", airplane_class_name(*in.airplane_class))
                                                : std::string(tr("class not given"));
    Table t{trf("Flying qualities (MIL-F-8785C; {}, {})", category, klass),
            {tr("paragraph"), tr("criterion"), tr("value"), tr("level"), tr("reason")},
            {},
            {}};
    const auto row = [&t](const char* paragraph, std::string criterion, std::string value, std::string level,
                          std::string reason) {
        t.rows.push_back({std::string(paragraph), std::move(criterion), std::move(value), std::move(level),
                          std::move(reason)});
    };
    const std::optional<Mode>& sp = fq.quantities.short_period;
    if (sp) {
        row("3.2.2.1.2", tr("short-period damping"),
            sp->damping_ratio ? fmt::format("{} {}", tr("zeta_sp"), sig(*sp->damping_ratio, 3)) : std::string("—"),
            level_cell(fq.sp_damping), sp_damping_reason(fq, true));
        std::string value = sp->natural_frequency_rad_s
                                ? fmt::format("{} {} rad/s", tr("omega_sp"), sig(*sp->natural_frequency_rad_s, 4))
                                                        : std::string("—");
        if (fq.cap_per_g_s2) value += fmt::format(", CAP {} 1/(s² g)", sig(*fq.cap_per_g_s2, 3));
        row("3.2.2.1.1", tr("short-period frequency"), value, level_cell(fq.sp_frequency), sp_frequency_reason(fq, true));
    }
    const Mode& ph = fq.quantities.phugoid;
    row("3.2.1.2", tr("phugoid"),
        ph.kind == ModeKind::oscillatory && ph.damping_ratio ? fmt::format("{} {}", tr("zeta"), sig(*ph.damping_ratio, 3))
                                                             : std::string(tr("real roots")),
        level_cell(fq.phugoid), phugoid_reason(fq, true));
    const SpeedStability& s = fq.speed_stability;
    row("3.2.1.1", tr("speed stability"),
        s.divergent ? trf("tuck: aperiodic divergence, T2 {} s", sig(*s.time_to_double_s, 3))
                    : std::string(tr("no aperiodic divergence (no tuck)")),
        level_cell(s.verdict), speed_stability_reason(fq, true));
    row("3.2.1.3", tr("flight-path stability"),
        fq.flight_path_slope_deg_per_kt ? fmt::format("dgamma/dV {} deg/kt", sig(*fq.flight_path_slope_deg_per_kt, 3))
                                        : std::string("—"),
        fq.flight_path_applies ? level_cell(fq.flight_path) : std::string("—"), flight_path_reason(fq, true));

    t.note = "  " + trf("longitudinal level: {}", level_cell(std::optional(FqVerdict{fq.level, 0, {}, 0})));
    const LongitudinalQuantities& q = fq.quantities;
    std::vector<std::string> extras;
    if (q.n_alpha_g_per_rad) {
        const char* axes = q.n_alpha_axes == NAlphaAxes::body        ? tr("body axes")
                           : q.n_alpha_axes == NAlphaAxes::stability ? tr("stability axes")
                                                                     : tr("wind axes");
        extras.push_back(trf("n/alpha {} g/rad ({}, {})", sig(*q.n_alpha_g_per_rad, 4), axes,
                             q.n_alpha_elevator_lift ? tr("elevator lift in") : tr("no elevator lift")));
    }
    if (q.cap_response_per_g_s2) extras.push_back(trf("response CAP {} 1/(s² g)", sig(*q.cap_response_per_g_s2, 3)));
    if (const auto e = elevator_per_g_deg(fq)) extras.push_back(trf("elevator {} deg/g", sig(*e, 3)));
    if (!extras.empty()) t.note += fmt::format("\n  {}", fmt::join(extras, "; "));
    return to_text(t, table_digits()) + '\n';
}

json flying_qualities_json(const LongitudinalFlyingQualities& fq, const Mode* cg_phugoid) {
    const LongitudinalQuantities& q = fq.quantities;
    const FlyingQualitiesInput& in = fq.input;
    json j;
    j["standard"] = "MIL-F-8785C";
    j["category"] = category_name(in.category);
    j["category_source"] = in.category_given ? "input" : "default";
    j["class"] = in.airplane_class ? json(airplane_class_name(*in.airplane_class)) : json(nullptr);
    j["n_alpha_g_per_rad"] = value(q.n_alpha_g_per_rad);
    j["n_alpha_axes"] = q.n_alpha_g_per_rad ? json(axes_name(q.n_alpha_axes)) : json(nullptr);
    j["n_alpha_elevator_lift"] = q.n_alpha_elevator_lift;
    j["cap_per_g_s2"] = value(fq.cap_per_g_s2);
    j["cap_response_per_g_s2"] = value(q.cap_response_per_g_s2);
    j["elevator_per_g_deg"] = value(elevator_per_g_deg(fq));
    j["flight_path_slope_deg_per_kt"] = value(fq.flight_path_slope_deg_per_kt);
    j["flight_path_elevator_forces"] = q.flight_path_elevator_forces;
    if (q.short_period) {
        j["short_period_damping"] = {{"paragraph", "3.2.2.1.2"},
                                     {"damping_ratio", value(q.short_period->damping_ratio)},
                                     {"level", level_value(fq.sp_damping)},
                                     {"reason", sp_damping_reason(fq, false)}};
        j["short_period_frequency"] = {{"paragraph", "3.2.2.1.1"},
                                       {"natural_frequency_rad_s", value(q.short_period->natural_frequency_rad_s)},
                                       {"n_alpha_g_per_rad", value(q.n_alpha_g_per_rad)},
                                       {"cap_per_g_s2", value(fq.cap_per_g_s2)},
                                       {"level", level_value(fq.sp_frequency)},
                                       {"reason", sp_frequency_reason(fq, false)}};
    } else {
        j["short_period_damping"] = nullptr;
        j["short_period_frequency"] = nullptr;
    }
    j["phugoid"] = {{"paragraph", "3.2.1.2"},
                    {"level", level_value(std::optional(fq.phugoid.level))},
                    {"time_to_double_s", value(fq.phugoid_time_to_double_s)},
                    {"reason", phugoid_reason(fq, false)}};
    if (cg_phugoid) {
        const PhugoidFlyingQualities cg = phugoid_flying_qualities(*cg_phugoid);
        const English english(false);
        std::string reason = verdict_text(phugoid_verdict(*cg_phugoid));
        j["cg_phugoid"] = {{"paragraph", "3.2.1.2"},
                           {"level", level_value(std::optional(cg.level))},
                           {"time_to_double_s", value(cg.time_to_double_s)},
                           {"reason", reason.empty() ? std::string("real roots") : reason}};
    } else {
        j["cg_phugoid"] = nullptr;
    }
    const SpeedStability& s = fq.speed_stability;
    j["speed_stability"] = {{"paragraph", "3.2.1.1"},
                            {"divergent", s.divergent},
                            {"root_per_s", value(s.root_per_s)},
                            {"time_to_double_s", value(s.time_to_double_s)},
                            {"quasi_static_predicts_tuck",
                             s.quasi_static_predicts_tuck ? json(*s.quasi_static_predicts_tuck) : json(nullptr)},
                            {"level", level_value(std::optional(s.verdict.level))},
                            {"reason", speed_stability_reason(fq, false)}};
    j["flight_path"] = {{"paragraph", "3.2.1.3"},
                        {"applies", fq.flight_path_applies},
                        {"slope_deg_per_kt", value(fq.flight_path_slope_deg_per_kt)},
                        {"level", level_value(fq.flight_path)},
                        {"reason", flight_path_reason(fq, false)}};
    j["level"] = level_value(std::optional(fq.level));
    j["deciding"] = paragraphs(fq.deciding);
    return j;
}

}  // namespace phugoid::io
