// DATCOM (for006.dat) to the case keys (docs/import.md).
#include "io/import/import_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "io/import/import_mapping.hpp"

namespace phugoid::io::import {

using namespace mapping;

ImportedCase map_datcom(const DatcomOutput& out, const ImportOptions& o) {
    ImportedCase c;
    c.format = "DATCOM";
    c.file = out.file;
    Builder b(c);
    const std::string& file = out.file;
    auto field = [&](const RawValue& v, const std::string& name) { return read_value(file, v.line, v.column, name, v.text, "DATCOM"); };
    auto is_na = [](const RawValue& v) { return v.text == "NA" || v.text == "NDM"; };

    // The configuration: the most components (never a partial one of the PART card), or --configuration.
    std::vector<const DatcomPage*> statics;
    for (const DatcomPage& p : out.pages)
        if (p.kind == DatcomPageKind::static_derivatives &&
            (o.configuration.empty() || p.configuration.find(o.configuration) != std::string::npos))
            statics.push_back(&p);
    if (statics.empty())
        fail_at(file, 0, 0, "--configuration",
                fmt::format("no static page of a configuration containing {}", in_quotes(o.configuration)));
    int most = 0;
    for (const DatcomPage* p : statics) most = std::max(most, datcom_components(p->configuration));
    std::vector<std::string> configurations;
    for (const DatcomPage* p : statics)
        if (datcom_components(p->configuration) == most &&
            std::find(configurations.begin(), configurations.end(), p->configuration) == configurations.end())
            configurations.push_back(p->configuration);
    if (configurations.size() > 1)
        fail_at(file, 0, 0, "",
                fmt::format("{} configurations with {} components ({}): choose one with --configuration TEXT",
                            configurations.size(), most, fmt::join(configurations, "; ")));
    const std::string configuration = configurations.front();

    // The flight condition (and the case id) of the static page.
    auto mach_of = [&](const DatcomPage& p) { return p.condition.empty() ? 0.0 : parse_number(p.condition[0].text).value_or(0.0); };
    auto length_unit_of = [&](const DatcomPage& p) {
        return p.length_unit == "FT" ? 0.3048 : p.length_unit == "IN" ? 0.0254 : p.length_unit == "CM" ? 0.01 : 1.0;
    };
    auto altitude_of = [&](const DatcomPage& p) {
        return p.condition.size() < 2 ? 0.0 : scaled_length(parse_number(p.condition[1].text).value_or(0.0), length_unit_of(p));
    };
    std::vector<const DatcomPage*> chosen;
    for (const DatcomPage* p : statics) {
        if (p->configuration != configuration) continue;
        if (p->condition.size() != 11)
            fail_at(file, p->line, 0, "", "the page has no flight-condition line (MACH ALTITUDE ... VERT)");
        if (o.mach && std::abs(mach_of(*p) - *o.mach) > 1e-6) continue;
        if (o.altitude_m && std::abs(altitude_of(*p) - *o.altitude_m) > 1e-3) continue;
        if (!o.case_text.empty() && p->case_id.find(o.case_text) == std::string::npos) continue;
        chosen.push_back(p);
    }
    auto conditions = [&] {
        std::vector<std::string> items;
        for (const DatcomPage* p : statics)
            if (items.size() == 20) {
                items.emplace_back("…");
                break;
            } else if (p->configuration == configuration && p->condition.size() == 11)
                items.push_back(fmt::format("Mach {}, altitude {} {}{}", p->condition[0].text, p->condition[1].text,
                                            lowercase(p->length_unit), p->case_id.empty() ? "" : ", " + p->case_id));
        return fmt::format("{}", fmt::join(items, "; "));
    };
    if (chosen.empty())
        fail_at(file, 0, 0, "", fmt::format("no static page at --mach, --altitude, --case given ({})", conditions()));
    if (chosen.size() > 1)
        fail_at(file, 0, 0, "",
                fmt::format("{} static pages of {} ({}): choose one with --mach, --altitude or --case", chosen.size(),
                            configuration, conditions()));
    const DatcomPage& page = *chosen.front();
    const double L = length_unit_of(page);

    // The derivative unit: the page's, else the DERIV card's, else per degree.
    auto unit_of = [&](const DatcomPage& p) {
        const std::string card = out.deriv_card == "RAD" ? "RADIAN" : out.deriv_card == "DEG" ? "DEGREE" : "";
        if (!p.derivative_unit.empty() && !card.empty() && p.derivative_unit != card)
            fail_at(file, 0, 0, "",
                    fmt::format("derivative unit: the page at line {} says PER {}, the DERIV card says {}",
                                p.derivative_unit_line, p.derivative_unit, out.deriv_card));
        const std::string unit = !p.derivative_unit.empty() ? p.derivative_unit : !card.empty() ? card : "DEGREE";
        return unit == "RADIAN" ? 1.0 : 180.0 / pi;
    };
    const double u = unit_of(page);
    if (page.header_line == 0 || page.rows.empty())
        fail_at(file, out.last_line, 0, "", "end of file before the static table (the file seems truncated)");
    if (!page.table_complete && !out.end_of_job)
        fail_at(file, out.last_line, 0, "",
                "end of file inside the static table (no \"END OF JOB.\"): the file seems truncated");
    if (!out.end_of_job)
        b.warn({}, fmt::format("{}: no \"END OF JOB.\" at the end: the file seems truncated, but the pages used are complete", file));

    // The row of --alpha.
    std::vector<double> alphas;
    for (const auto& row : page.rows) {
        if (row.size() != 12 && row.size() != 10 && row.size() != 9)
            fail_at(file, row[0].line, 0, "",
                    fmt::format("expected 12, 10 or 9 fields in a row of the static table (ALPHA CD CL CM CN CA XCP CLA "
                                "CMA ...), got {}",
                                row.size()));
        alphas.push_back(field(row[0], "ALPHA").value);
    }
    std::optional<std::size_t> at;
    for (std::size_t i = 0; i < alphas.size(); ++i)
        if (!o.alpha_rad ? alphas.size() == 1 : std::abs(alphas[i] - *o.alpha_rad * 180.0 / pi) <= 1e-6) at = i;
    if (!at) {
        if (o.alpha_rad)
            fail_at(file, page.header_line, 0, "",
                    fmt::format("--alpha {}: no row at that angle of attack (ALPHA {} deg)", o.alpha_text, angles_list(alphas)));
        fail_at(file, page.header_line, 0, "",
                fmt::format("{} angles of attack ({} deg): choose one with --alpha", alphas.size(), angles_list(alphas)));
    }
    const std::size_t i0 = *at;
    const std::vector<RawValue>& row0 = page.rows[i0];
    auto needed = [&](const std::vector<RawValue>& row, std::size_t k, const std::string& name) {
        if (is_na(row[k]))
            fail_at(file, row[k].line, row[k].column, name,
                    fmt::format("{} at ALPHA = {}: {} (DATCOM gives no value; the case needs it)", name, row[0].text, row[k].text));
        Sourced s = field(row[k], name);
        return s;
    };
    const Sourced alpha_s = field(row0[0], "ALPHA");
    const Sourced CD = needed(row0, 1, "CD"), CL = needed(row0, 2, "CL"), CM = needed(row0, 3, "CM");
    const Sourced CLA = needed(row0, 7, "CLA"), CMA = needed(row0, 8, "CMA");
    const double alpha = rad(alpha_s.value);

    // The page's geometry and condition.
    const std::vector<RawValue>& fc = page.condition;
    const Sourced mach = field(fc[0], "MACH"), altitude = field(fc[1], "ALTITUDE"), velocity = field(fc[2], "VELOCITY"),
                  pressure = field(fc[3], "PRESSURE"), temperature = field(fc[4], "TEMPERATURE"),
                  area = field(fc[6], "REF. AREA"), chord = field(fc[7], "LONG."), horiz = field(fc[9], "HORIZ");
    const double S = scaled_length(area.value, L, 2), cbar = scaled_length(chord.value, L);
    if (!(S > 0.0)) fail_at(file, area.line, area.column, "REF. AREA", fmt::format("expected > 0, got {}", area.text));
    if (!(cbar > 0.0)) fail_at(file, chord.line, chord.column, "LONG.", fmt::format("expected > 0, got {}", chord.text));
    const std::string unit = lowercase(page.length_unit);
    c.name = page.case_id.empty() ? configuration : page.case_id;
    c.description = fmt::format("Digital DATCOM derivatives: {}, the static page at line {} (Mach {}, altitude {} {}), "
                                "ALPHA = {} deg.",
                                lowercase(configuration), page.line, mach.text, altitude.text, unit, alpha_s.text);

    b.required("mass");
    const std::string lnote = fmt::format("{} = {} m ({}:{})", page.length_unit, shortest(L), file, page.condition_line - 1);
    b.value("wing_area", shortest(S) + " m^2", cite(area, unit + "^2") + "; " + lnote, source_of(area, unit + "^2"));
    b.value("chord", shortest(cbar) + " m", cite(chord, unit), source_of(chord, unit));
    b.required("pitch_inertia");
    b.value("thrust_angle", "0 deg", "assumed (see warnings)");
    b.required("engine");

    // The CG: HORIZ is the moment reference; --x-cg transfers.
    const double x_ref = scaled_length(horiz.value, L);
    const double x_cg = o.x_cg_m.value_or(x_ref);
    const double d = o.x_cg_m && std::abs(x_cg - x_ref) > half_ulp(horiz.text) * L ? (x_cg - x_ref) / cbar : 0.0;
    const std::string per = u == 1.0 ? "per rad" : "per deg";

    const double CL_alpha = u * CLA.value;
    if (!(CL_alpha > 0.0)) fail_at(file, CLA.line, CLA.column, "CLA", fmt::format("the lift-curve slope must be > 0, got {}", CLA.text));
    const double CL0 = CL.value - CL_alpha * alpha;
    b.value("CL0", shortest(CL0), "CL - CL_alpha*ALPHA: " + cite_list({{&CL, ""}, {&CLA, ""}, {&alpha_s, "deg"}}));
    b.value("CL_alpha", shortest(CL_alpha) + " /rad", cite(CLA) + " (" + per + ")", source_of(CLA, per));
    // The polar: the chord of the rows either side (at a table end, the row and its neighbour).
    if (page.rows.size() < 2) fail_at(file, CD.line, 0, "k", "one row of the static table: the drag polar cannot be fitted");
    const std::size_t lo = i0 == 0 ? 0 : i0 - 1, hi = i0 + 1 < page.rows.size() ? i0 + 1 : i0;
    const std::size_t lo2 = hi == i0 ? i0 - 1 : lo;
    const Sourced CDm = needed(page.rows[lo2], 1, "CD"), CLm = needed(page.rows[lo2], 2, "CL");
    const Sourced CDp = needed(page.rows[hi], 1, "CD"), CLp = needed(page.rows[hi], 2, "CL");
    const double k = (CDp.value - CDm.value) / (CLp.value * CLp.value - CLm.value * CLm.value);
    if (!(k > 0.0) || !std::isfinite(k))
        fail_at(file, CD.line, 0, "k", fmt::format("(CD+ - CD-)/(CL+^2 - CL-^2) = {:.2g} must be > 0", k));
    const double CD0 = CD.value - k * CL.value * CL.value;
    if (CD0 < 0.0) fail_at(file, CD.line, CD.column, "CD0", fmt::format("CD - k*CL^2 = {:.3g} must be >= 0", CD0));
    b.value("CD0", shortest(CD0), "CD - k*CL^2: " + cite_list({{&CD, ""}, {&CL, ""}}));
    b.value("k", shortest(k), "(CD+ - CD-)/(CL+^2 - CL-^2): " + cite_list({{&CDp, ""}, {&CLp, ""}, {&CDm, ""}, {&CLm, ""}}));
    // CLA against the central difference of CL.
    {
        const double a0 = field(page.rows[lo2][0], "ALPHA").value, a1 = field(page.rows[hi][0], "ALPHA").value;
        const double slope = (CLp.value - CLm.value) / rad(a1 - a0);
        if (std::abs(slope / CL_alpha - 1.0) > 0.1)
            b.warn({}, fmt::format("{}:{}: CLA = {} differs by more than 10 % from the slope of CL between ALPHA {} and {} "
                                   "({:.4g} /rad)",
                                   file, CLA.line, CLA.text, page.rows[lo2][0].text, page.rows[hi][0].text, slope));
    }
    // The dynamic page of the same configuration and condition.
    const DatcomPage* dyn = nullptr;
    const DatcomPage* ctl = nullptr;
    auto same_condition = [&](const DatcomPage& p) {
        return p.condition.size() == 11 && p.condition[0].text == fc[0].text && p.condition[1].text == fc[1].text &&
               p.case_id == page.case_id;
    };
    for (const DatcomPage& p : out.pages) {
        if (p.kind == DatcomPageKind::dynamic_derivatives && p.configuration == configuration && same_condition(p)) dyn = &p;
        if (p.kind == DatcomPageKind::control && same_condition(p)) {
            if (p.configuration.starts_with("TAIL")) ctl = &p;
            else if (p.configuration.starts_with("WING"))
                b.warn({}, fmt::format("{}:{}: a wing flap ({}) is not an elevator: not used", file, p.line, p.configuration));
        }
    }
    std::optional<Sourced> CLQ, CMQ, CLAD, CMAD;
    if (dyn != nullptr && dyn->header_line != 0 && !dyn->rows.empty()) {
        const double ud = unit_of(*dyn);
        const auto& first = dyn->rows.front();
        if (first.size() != 10 && first.size() != 5)
            fail_at(file, first[0].line, 0, "", fmt::format("expected 10 or 5 fields in the first row of the dynamic table, got {}", first.size()));
        auto opt = [&](const RawValue& v, const std::string& name) -> std::optional<Sourced> {
            if (is_na(v)) {
                b.warn({}, fmt::format("{}:{}: {} = {}: not provided by DATCOM", file, v.line, name, v.text));
                return std::nullopt;
            }
            Sourced s = field(v, name);
            s.value *= ud;
            return s;
        };
        CLQ = opt(first[1], "CLQ");
        CMQ = opt(first[2], "CMQ");
        for (const auto& r : dyn->rows) {
            const double a = field(r[0], "ALPHA").value;
            if (std::abs(a - alpha_s.value) > 1e-6) continue;
            const std::size_t off = &r == &dyn->rows.front() ? 3 : 1;
            if (r.size() < off + 2)
                fail_at(file, r[0].line, 0, "", fmt::format("expected CLAD and CMAD in the dynamic table's row at ALPHA = {}", r[0].text));
            CLAD = opt(r[off], "CLAD");
            CMAD = opt(r[off + 1], "CMAD");
        }
        if (!dyn->table_complete && !out.end_of_job)
            fail_at(file, out.last_line, 0, "", "end of file inside the dynamic table (no \"END OF JOB.\"): the file seems truncated");
    }
    std::optional<Sourced> DCLm, DCLp, DCMm, DCMp, Dm, Dp;
    if (ctl != nullptr && ctl->rows.size() >= 2) {
        // The rows either side of DELTA = 0 (or bracketing it).
        std::optional<std::size_t> below, above;
        for (std::size_t i = 0; i < ctl->rows.size(); ++i) {
            const double delta = field(ctl->rows[i][0], "DELTA").value;
            if (delta < 0.0 && (!below || delta > field(ctl->rows[*below][0], "DELTA").value)) below = i;
            if (delta > 0.0 && (!above || delta < field(ctl->rows[*above][0], "DELTA").value)) above = i;
        }
        if (below && above && ctl->rows[*below].size() >= 3 && ctl->rows[*above].size() >= 3) {
            Dm = field(ctl->rows[*below][0], "DELTA");
            Dp = field(ctl->rows[*above][0], "DELTA");
            DCLm = field(ctl->rows[*below][1], "D(CL)");
            DCLp = field(ctl->rows[*above][1], "D(CL)");
            DCMm = field(ctl->rows[*below][2], "D(CM)");
            DCMp = field(ctl->rows[*above][2], "D(CM)");
        }
    }

    const bool pitch = CMQ.has_value();
    const double Cm_alpha = u * CMA.value + d * CL_alpha;
    if (pitch) {
        const double Cm_q = CMQ->value - 2.0 * d * u * CMA.value + d * (CLQ ? CLQ->value : 0.0) - 2.0 * d * d * CL_alpha;
        b.value("Cm_alpha", shortest(Cm_alpha) + " /rad",
                d != 0.0 ? "CMA + d*CLA: " + cite_list({{&CMA, ""}, {&CLA, ""}}) + fmt::format(", d = {:+.6g}", d)
                         : cite(CMA) + " (" + per + ", about HORIZ)",
                source_of(CMA, per));
        b.value("Cm_q", shortest(Cm_q), cite(*CMQ) + " (per q^ = qc/2V)", source_of(*CMQ));
        if (CMAD) b.value("Cm_alpha_dot", shortest(CMAD->value), cite(*CMAD) + " (per alpha_dot^)", source_of(*CMAD));
        else b.absent("Cm_alpha_dot", "not provided by DATCOM (NA)");
        if (CLQ) b.value("CL_q", shortest(CLQ->value - 2.0 * d * CL_alpha), cite(*CLQ) + " (per q^ = qc/2V)", source_of(*CLQ));
        else b.absent("CL_q", "not provided by DATCOM (NA)");
        if (CLAD) b.value("CL_alpha_dot", shortest(CLAD->value), cite(*CLAD) + " (per alpha_dot^)", source_of(*CLAD));
        else b.absent("CL_alpha_dot", "not provided by DATCOM (NA)");
        if (DCLm && DCLp && DCMm && DCMp) {
            const double CL_delta = (DCLp->value - DCLm->value) / (Dp->value - Dm->value) * 180.0 / pi;
            const double Cm_delta = (DCMp->value - DCMm->value) / (Dp->value - Dm->value) * 180.0 / pi + d * CL_delta;
            b.value("CL_delta", shortest(CL_delta) + " /rad",
                    "(D(CL)+ - D(CL)-)/(DELTA+ - DELTA-) per deg: " + cite_list({{&*DCLp, ""}, {&*DCLm, ""}, {&*Dp, "deg"}, {&*Dm, "deg"}}));
            b.value("Cm_delta", shortest(Cm_delta) + " /rad",
                    "(D(CM)+ - D(CM)-)/(DELTA+ - DELTA-) per deg: " + cite_list({{&*DCMp, ""}, {&*DCMm, ""}}));
            const double Cm0 = CM.value + d * CL.value - Cm_alpha * alpha;
            b.value("Cm0", shortest(Cm0), "CM - Cm_alpha*ALPHA (elevator at 0): " + cite_list({{&CM, ""}, {&alpha_s, "deg"}}));
        } else {
            b.absent("CL_delta", "not provided by DATCOM (no tail control-device page)");
            b.absent("Cm_delta", "not provided by DATCOM (no tail control-device page)");
            b.absent("Cm0", "not written without Cm_delta (the moment is taken as trimmed)");
        }
    } else {
        for (const char* key : {"chord", "pitch_inertia", "Cm0", "Cm_alpha", "Cm_q", "Cm_alpha_dot", "CL_q", "CL_alpha_dot",
                                "CL_delta", "Cm_delta"}) {
            CaseEntry& e = b.at(key);
            e.required = false;
            b.absent(key, "not written: no pitch-damping derivative (DATCOM without the DAMP card)");
        }
        b.warn({}, "no pitch-damping derivative (no DYNAMIC DERIVATIVES page: DATCOM's DAMP card): the case has the CG model only");
    }
    for (const char* key : {"CL_M", "CD_M", "Cm_M"}) b.absent(key, "not provided by DATCOM (one Mach number per page)");

    // The condition: the ISA at DATCOM's altitude.
    const double H = scaled_length(altitude.value, L);
    if (!(H >= constants::isa_bottom_m && H <= constants::isa_top_m))
        fail_at(file, altitude.line, altitude.column, "ALTITUDE", fmt::format("{} {} is outside the ISA's range", altitude.text, unit));
    b.value("altitude", shortest(H) + " m", cite(altitude, unit), source_of(altitude, unit));
    const bool constant = o.atmosphere == "constant_density";
    b.value("atmosphere", constant ? "constant_density" : "isa",
            constant ? "--atmosphere constant_density" : "DATCOM gives an altitude: the ISA there, with its density gradient");
    const double V = scaled_length(velocity.value, L);
    if (!(V > 0.0)) fail_at(file, velocity.line, velocity.column, "VELOCITY", fmt::format("expected > 0, got {}", velocity.text));
    b.value("speed", shortest(V) + " m/s", cite(velocity, unit + "/s"), source_of(velocity, unit + "/s"));
    b.absent("gravity", "not provided by DATCOM (the default 9.80665 m/s^2 applies)");

    b.warn({"thrust_angle"}, ": not provided by DATCOM; 0 deg assumed (thrust along the body x axis)");
    if (pitch && !(DCLm && DCLp)) b.warn({"CL_delta", "Cm_delta"}, ": not provided by DATCOM (no tail control-device page); the case has no elevator");
    b.warn({"CL_M", "CD_M", "Cm_M"}, ": not provided by DATCOM (one Mach number per page); the model takes 0");
    if (d != 0.0)
        b.warn({}, fmt::format("moments transferred from HORIZ = {} m to --x-cg = {} m (d = (x_cg - HORIZ)/c = {:+.6g})",
                               shortest(x_ref), shortest(x_cg), d));
    // The page's pressure and temperature against the ISA's at its altitude.
    {
        const AtmosphereState atm = isa(H);
        const bool si = page.length_unit == "M";
        const double p_si = si ? pressure.value : pressure.value * constants::lbf_N / (0.3048 * 0.3048);
        const double T_si = si ? temperature.value : temperature.value * 5.0 / 9.0;
        if (std::abs(p_si / atm.pressure_Pa - 1.0) > 0.005 || std::abs(T_si / atm.temperature_K - 1.0) > 0.005)
            b.warn({}, fmt::format("{}:{}: the page's pressure and temperature differ from the ISA's at {} m by more than "
                                   "0.5 %: the case uses the ISA",
                                   file, pressure.line, shortest(H)));
        const double m_isa = V / atm.speed_of_sound_mps;
        if (std::abs(mach.value - m_isa) > 0.01)
            b.warn({}, fmt::format("{}:{}: MACH = {} differs from V/a = {:.4f} at the ISA altitude (the tool computes the "
                                   "Mach number from the speed)",
                                   file, mach.line, mach.text, m_isa));
    }
    return c;
}

}  // namespace phugoid::io::import
