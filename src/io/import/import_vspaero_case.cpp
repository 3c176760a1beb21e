// VSPAERO (.stab) to the case keys (docs/import.md).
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

ImportedCase map_vspaero(const VspStab& stab, const ImportOptions& o) {
    ImportedCase c;
    c.format = "VSPAERO";
    c.file = stab.file;
    Builder b(c);
    const std::string& file = stab.file;
    auto header = [&](const VspBlock& block, const std::string& name) -> std::optional<Sourced> {
        const auto it = block.header.find(name);
        if (it == block.header.end()) return std::nullopt;
        Sourced s = read_value(file, it->second.value.line, it->second.value.column, name, it->second.value.text, "VSPAERO");
        return s;
    };
    auto need = [&](const VspBlock& block, const std::string& name) {
        const std::optional<Sourced> s = header(block, name);
        if (!s) fail_at(file, block.line, 0, "", fmt::format("the block at line {} has no {} line", block.line, name));
        return *s;
    };

    // The blocks at beta 0, and the one asked for.
    std::vector<const VspBlock*> candidates;
    for (const VspBlock& block : stab.blocks) {
        const std::optional<Sourced> beta = header(block, "Beta_");
        if (beta && beta->value != 0.0) continue;
        candidates.push_back(&block);
    }
    if (candidates.empty()) fail_at(file, 0, 0, "", "no block at beta 0 (a stability run at zero sideslip)");
    std::vector<double> aoas;
    for (const VspBlock* block : candidates) aoas.push_back(need(*block, "AoA_").value);
    std::vector<const VspBlock*> chosen;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
        if (o.alpha_rad && std::abs(aoas[k] - *o.alpha_rad * 180.0 / pi) > 1e-6) continue;
        if (o.mach && std::abs(need(*candidates[k], "Mach_").value - *o.mach) > 1e-6) continue;
        chosen.push_back(candidates[k]);
    }
    auto machs = [&] {
        std::vector<double> m;
        for (const VspBlock* block : candidates) {
            const double v = need(*block, "Mach_").value;
            if (std::find(m.begin(), m.end(), v) == m.end()) m.push_back(v);
        }
        return angles_list(m);
    };
    if (chosen.empty()) {
        const VspBlock& first = *candidates.front();
        const int line = first.header.at("AoA_").value.line;
        if (o.alpha_rad)
            fail_at(file, line, 0, "",
                    fmt::format("--alpha {}: no block at that angle of attack{} (AoA {} deg)", o.alpha_text,
                                o.mach ? fmt::format(" and Mach {:g}", *o.mach) : "", angles_list(aoas)));
        fail_at(file, line, 0, "", fmt::format("--mach {:g}: no block at that Mach number (Mach {})", *o.mach, machs()));
    }
    if (chosen.size() > 1)
        fail_at(file, 0, 0, "",
                fmt::format("{} blocks at beta 0 (AoA {} deg, Mach {}): choose one with --alpha{}", chosen.size(),
                            angles_list(aoas), machs(), o.alpha_rad ? " and --mach" : ""));
    const VspBlock& blk = *chosen.front();

    // The derivative table.
    auto column_of = [&](const std::string& name) -> std::optional<std::size_t> {
        for (std::size_t k = 0; k < blk.columns.size(); ++k)
            if (blk.columns[k] == name) return k;
        return std::nullopt;
    };
    {
        std::vector<std::string> missing;
        for (const char* row : {"CL", "CD", "CMm"})
            if (!blk.rows.contains(row)) missing.emplace_back(row);
        if (!missing.empty()) {
            if (&blk == &stab.blocks.back())
                fail_at(file, stab.last_line, 0, "",
                        fmt::format("end of file before the {} row{} of the derivative table (the file seems truncated)",
                                    fmt::join(missing, ", "), missing.size() == 1 ? "" : "s"));
            fail_at(file, blk.coef_line, 0, "",
                    fmt::format("the derivative table has no {} row", fmt::join(missing, ", ")));
        }
        for (const char* column : {"Total", "Alpha", "q"})
            if (!column_of(column))
                fail_at(file, blk.coef_line, 0, "", fmt::format("the derivative table has no {} column", column));
    }
    // A value of the table: per radian (a column whose unit row says deg is converted).
    auto value = [&](const std::string& row, const std::string& column) -> std::optional<Sourced> {
        const std::optional<std::size_t> k = column_of(column);
        if (!k) return std::nullopt;
        const RawValue& v = blk.rows.at(row)[*k];
        Sourced s = read_value(file, v.line, v.column, row + "[" + column + "]", v.text, "VSPAERO");
        if (*k < blk.units.size() && blk.units[*k] == "deg") s.value = per_rad(s.value);
        return s;
    };

    // The units.
    if (!o.length_unit_m)
        fail_at(file, 0, 0, "", "--length-unit is required: a .stab file never says its length unit (give --length-unit m)");
    const double L = *o.length_unit_m;
    const std::string lunit_note = fmt::format("Lunit = {} m (--length-unit {})", shortest(L), o.length_unit_text);

    const Sourced Sref = need(blk, "Sref_"), Cref = need(blk, "Cref_"), Xcg = need(blk, "Xcg_"), AoA = need(blk, "AoA_");
    const std::optional<Sourced> Zcg = header(blk, "Zcg_"), Mach = header(blk, "Mach_"), Rho = header(blk, "Rho_"),
                                 Vinf = header(blk, "Vinf_");
    const double S = Sref.value * L * L, cbar = Cref.value * L;
    if (!(S > 0.0)) fail_at(file, Sref.line, Sref.column, "Sref_", fmt::format("expected > 0, got {}", Sref.text));
    if (!(cbar > 0.0)) fail_at(file, Cref.line, Cref.column, "Cref_", fmt::format("expected > 0, got {}", Cref.text));
    c.name = base_name(file);
    if (const std::size_t dot = c.name.rfind('.'); dot != std::string::npos && dot > 0) c.name.resize(dot);
    c.description = fmt::format("VSPAERO stability derivatives: the block at line {} (AoA {} deg, Mach {}).", blk.line,
                                AoA.text, Mach ? Mach->text : std::string("?"));

    b.required("mass");
    b.value("wing_area", shortest(S) + " m^2", cite(Sref, "Lunit^2") + "; " + lunit_note, source_of(Sref, "Lunit^2"));
    b.value("chord", shortest(cbar) + " m", cite(Cref, "Lunit"), source_of(Cref, "Lunit"));
    b.required("pitch_inertia");
    b.value("thrust_angle", "0 deg", "assumed (see warnings)");
    b.required("engine");

    // The CG: Xcg_ is the moment reference; --x-cg transfers.
    const double x_ref = Xcg.value * L;
    const double x_cg = o.x_cg_m.value_or(x_ref);
    const double d = o.x_cg_m && std::abs(x_cg - x_ref) > half_ulp(Xcg.text) * L ? (x_cg - x_ref) / cbar : 0.0;

    const double alpha = rad(AoA.value);
    const Sourced CL = *value("CL", "Total"), CLa = *value("CL", "Alpha"), CLq = *value("CL", "q");
    const Sourced CD = *value("CD", "Total"), CDa = *value("CD", "Alpha");
    const Sourced CM = *value("CMm", "Total"), CMa = *value("CMm", "Alpha"), CMq = *value("CMm", "q");
    if (!(CLa.value > 0.0))
        fail_at(file, CLa.line, CLa.column, CLa.name, fmt::format("the lift-curve slope must be > 0, got {}", CLa.text));
    const double CL0 = CL.value - CLa.value * alpha;
    b.value("CL0", shortest(CL0), "CL - CL_alpha*AoA: " + cite_list({{&CL, ""}, {&CLa, ""}, {&AoA, "deg"}}));
    b.value("CL_alpha", shortest(CLa.value) + " /rad", cite(CLa) + " (stability axes, per rad)", source_of(CLa));

    // The polar: the local slope, else the chord of the neighbouring blocks.
    double k = CDa.value / (2.0 * CL.value * CLa.value);
    std::string k_comment = "CD[Alpha]/(2 CL CL[Alpha]): " + cite_list({{&CDa, ""}, {&CL, ""}, {&CLa, ""}});
    if (std::abs(CL.value) < 0.05 || !(k > 0.0) || !std::isfinite(k)) {
        const VspBlock* below = nullptr;
        const VspBlock* above = nullptr;
        double a_below = -HUGE_VAL, a_above = HUGE_VAL;
        const double mach0 = Mach ? Mach->value : 0.0;
        for (const VspBlock* other : candidates) {
            const std::optional<Sourced> m = header(*other, "Mach_");
            if ((m ? m->value : 0.0) != mach0 || other == &blk || !other->rows.contains("CL") || !other->rows.contains("CD"))
                continue;
            const double a = need(*other, "AoA_").value;
            if (a < AoA.value && a > a_below) {
                a_below = a;
                below = other;
            }
            if (a > AoA.value && a < a_above) {
                a_above = a;
                above = other;
            }
        }
        if (below == nullptr || above == nullptr)
            fail_at(file, CD.line, 0, "k",
                    "cannot fit the drag polar at CL ≈ 0: give --set aircraft.k=… and aircraft.CD0=…");
        auto total = [&](const VspBlock& other, const std::string& row) {
            std::size_t k2 = 0;  // the other block's own Total column
            while (k2 < other.columns.size() && other.columns[k2] != "Total") ++k2;
            if (k2 == other.columns.size())
                fail_at(file, other.coef_line, 0, "", "the derivative table has no Total column");
            const RawValue& v = other.rows.at(row)[k2];
            return read_value(file, v.line, v.column, row + "[Total]", v.text, "VSPAERO");
        };
        const Sourced CLm = total(*below, "CL"), CLp = total(*above, "CL"), CDm = total(*below, "CD"),
                      CDp = total(*above, "CD");
        k = (CDp.value - CDm.value) / (CLp.value * CLp.value - CLm.value * CLm.value);
        if (!(k > 0.0) || !std::isfinite(k))
            fail_at(file, CD.line, 0, "k", fmt::format("the neighbouring blocks give k = {:.2g}: it must be > 0", k));
        k_comment = "(CD+ - CD-)/(CL+^2 - CL-^2) of the neighbouring blocks: " +
                    cite_list({{&CDp, ""}, {&CDm, ""}, {&CLp, ""}, {&CLm, ""}});
        b.warn({}, fmt::format("k: the local slope CD[Alpha] cannot give the polar at CL = {}: the chord of the blocks at "
                               "AoA {:g} and {:g} deg is used",
                               CL.text, a_below, a_above));
    }
    const double CD0 = CD.value - k * CL.value * CL.value;
    if (CD0 < 0.0)
        fail_at(file, CD.line, CD.column, "CD0", fmt::format("CD - k*CL^2 = {:.3g} must be >= 0", CD0));
    b.value("CD0", shortest(CD0), "CD - k*CL^2: " + cite_list({{&CD, ""}, {&CL, ""}}));
    b.value("k", shortest(k), k_comment);

    // Pitch, about the CG.
    const double Cm_alpha = CMa.value + d * CLa.value;
    const double CL_q = CLq.value - 2.0 * d * CLa.value;
    const double Cm_q = CMq.value - 2.0 * d * CMa.value + d * CLq.value - 2.0 * d * d * CLa.value;
    const std::string d_text = fmt::format("d = {:+.6g}", d);
    if (d != 0.0) {
        b.value("Cm_alpha", shortest(Cm_alpha) + " /rad", "CMm[Alpha] + d*CL[Alpha]: " + cite_list({{&CMa, ""}, {&CLa, ""}}) + ", " + d_text);
        b.value("Cm_q", shortest(Cm_q), "CMm[q] - 2d*CMm[Alpha] + d*CL[q] - 2d^2*CL[Alpha]: " + cite_list({{&CMq, ""}}) + " (per q^ = qc/2V)");
        b.value("CL_q", shortest(CL_q), "CL[q] - 2d*CL[Alpha]: " + cite_list({{&CLq, ""}}) + " (per q^ = qc/2V)");
    } else {
        b.value("Cm_alpha", shortest(Cm_alpha) + " /rad", cite(CMa) + " (about Xcg_, per rad)", source_of(CMa));
        b.value("Cm_q", shortest(Cm_q), cite(CMq) + " (per q^ = qc/2V)", source_of(CMq));
        b.value("CL_q", shortest(CL_q), cite(CLq) + " (per q^ = qc/2V)", source_of(CLq));
    }
    b.absent("Cm_alpha_dot", "not provided by VSPAERO (steady vortex lattice)");
    b.absent("CL_alpha_dot", "not provided by VSPAERO (steady vortex lattice)");
    for (const auto& [key, row] : {std::pair{"CL_M", "CL"}, std::pair{"CD_M", "CD"}, std::pair{"Cm_M", "CMm"}}) {
        if (const std::optional<Sourced> m = value(row, "Mach"))
            b.value(key, shortest(m->value), cite(*m) + " (per unit Mach)", source_of(*m));
        else
            b.absent(key, "not provided by VSPAERO (no Mach column)");
    }

    // The elevator: a control group, named in the case table after the Mach (or U) row.
    std::vector<std::pair<std::string, int>> groups;
    {
        bool after = false;
        std::size_t last_fixed = 0;
        for (std::size_t i = 0; i < blk.cases.size(); ++i)
            if (blk.cases[i].first == "Mach" || blk.cases[i].first == "U") last_fixed = i + 1;
        for (std::size_t i = last_fixed; i < blk.cases.size(); ++i) groups.push_back(blk.cases[i]);
        (void)after;
    }
    std::optional<std::size_t> elevator;
    if (!o.elevator.empty()) {
        for (std::size_t g = 0; g < groups.size(); ++g)
            if (lowercase(groups[g].first) == lowercase(o.elevator) ||
                lowercase(o.elevator) == lowercase(fmt::format("ConGrp_{}", g + 1)))
                elevator = g;
        if (!elevator) {
            std::vector<std::string> names;
            for (const auto& g : groups) names.push_back(g.first);
            fail_at(file, blk.cases.empty() ? 0 : blk.cases.front().second, 0, "--elevator",
                    fmt::format("no control group {} (the block has {})", in_quotes(o.elevator),
                                names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
        }
    } else {
        std::vector<std::size_t> matches;
        for (std::size_t g = 0; g < groups.size(); ++g)
            if (lowercase(groups[g].first).find("elev") != std::string::npos) matches.push_back(g);
        if (matches.size() > 1) {
            std::vector<std::string> names;
            for (const std::size_t g : matches) names.push_back(groups[g].first);
            fail_at(file, groups[matches.front()].second, 0, "",
                    fmt::format("{} control groups match \"elev\": {}: choose with --elevator", matches.size(),
                                fmt::join(names, ", ")));
        }
        if (matches.size() == 1) elevator = matches.front();
    }
    std::optional<Sourced> CLd, CMd, CDd;
    if (elevator) {
        const std::string column = fmt::format("ConGrp_{}", *elevator + 1);
        CLd = value("CL", column);
        CMd = value("CMm", column);
        CDd = value("CD", column);
        if (!CLd || !CMd)
            fail_at(file, blk.coef_line, 0, "", fmt::format("the derivative table has no {} column", column));
    }
    const double Cm_total = CM.value + d * CL.value;
    if (CLd && CMd) {
        const double Cm_delta = CMd->value + d * CLd->value;
        if (Cm_delta == 0.0)
            fail_at(file, CMd->line, CMd->column, "Cm_delta", fmt::format("{} = {}: the elevator has no pitching moment", CMd->name, CMd->text));
        const auto& g = groups[*elevator];
        b.value("CL_delta", shortest(CLd->value) + " /rad",
                fmt::format("{} (per rad; {} \"{}\", {}:{})", cite(*CLd), fmt::format("ConGrp_{}", *elevator + 1), g.first, file, g.second),
                source_of(*CLd));
        if (d != 0.0)
            b.value("Cm_delta", shortest(Cm_delta) + " /rad", fmt::format("{} + d*{}: {} (per rad)", CMd->name, CLd->name, cite_list({{&*CMd, ""}})));
        else
            b.value("Cm_delta", shortest(Cm_delta) + " /rad", cite(*CMd) + " (per rad)", source_of(*CMd));
        const double Cm0 = Cm_total - Cm_alpha * alpha;
        b.value("Cm0", shortest(Cm0), std::string(d != 0.0 ? "CMm - Cm_alpha*AoA at the CG (control groups at 0): " : "CMm - Cm_alpha*AoA (control groups at 0): ") + cite_list({{&CM, ""}, {&AoA, "deg"}}));
    } else {
        b.absent("CL_delta", "not provided by VSPAERO (no control group named like an elevator: give --elevator NAME)");
        b.absent("Cm_delta", "not provided by VSPAERO (no control group named like an elevator: give --elevator NAME)");
        b.absent("Cm0", "not written without Cm_delta (the moment is taken as trimmed)");
    }

    // The flight condition.
    std::optional<double> altitude;
    if (Rho) {
        const std::string rho_unit = L == 1.0 ? "kg/m^3" : L == 0.3048 ? "slug/ft^3" : "";
        if (rho_unit.empty()) {
            b.warn({}, fmt::format("{}:{}: Rho_ = {} is not used: its unit is known only for --length-unit m (kg/m^3) or ft "
                                   "(slug/ft^3); give --set condition.altitude=…",
                                   file, Rho->line, Rho->text));
            b.required("altitude");
        } else {
            const double rho = L == 1.0 ? Rho->value : Rho->value * 14.59390293720636 / (0.3048 * 0.3048 * 0.3048);
            altitude = isa_altitude_of_density(rho);
            if (!altitude)
                fail_at(file, Rho->line, 0, "",
                        rho > 1.0 ? fmt::format("density {} kg/m^3 is denser than the ISA at -5 km", shortest(rho))
                                  : fmt::format("density {} kg/m^3 is thinner than the ISA at 84.852 km", shortest(rho)));
            b.value("altitude", shortest(*altitude) + " m",
                    fmt::format("ISA altitude of Rho_ = {} {} ({}:{})", Rho->text, rho_unit, file, Rho->line));
            if (L == 1.0 && std::abs(Rho->value - 0.002377) < 5e-7)
                b.warn({}, fmt::format("{}:{}: Rho_ = {} with --length-unit m is VSPAERO's default in slug/ft^3, often left "
                                       "as it is: check the density",
                                       file, Rho->line, Rho->text));
        }
    } else {
        b.required("altitude");
    }
    atmosphere_of_density(b, o);
    const bool isa_asked = o.atmosphere == "isa";
    if (Vinf) {
        if (!(Vinf->value > 0.0))
            fail_at(file, Vinf->line, Vinf->column, "Vinf_", fmt::format("expected a speed > 0, got {}", Vinf->text));
        b.value("speed", shortest(Vinf->value * L) + " m/s", cite(*Vinf, "Lunit/Tunit"), source_of(*Vinf, "Lunit/Tunit"));
    } else {
        b.required("speed");
    }
    b.absent("gravity", "not provided by VSPAERO (the default 9.80665 m/s^2 applies)");

    // Warnings, in the layout's order.
    b.warn({"Cm_alpha_dot", "CL_alpha_dot"}, ": not provided by VSPAERO (steady vortex lattice); the model takes 0");
    b.warn({"thrust_angle"}, ": not provided by VSPAERO; 0 deg assumed (thrust along the body x axis)");
    if (!CLd)
        b.warn({"CL_delta", "Cm_delta"}, ": not provided by VSPAERO (no control group named like an elevator); the case has no elevator");
    else if (o.mass_kg && Vinf && altitude)
        warn_elevator_lift(b, CL0, CLa.value, CLd->value, Cm_total - Cm_alpha * alpha, Cm_alpha, CMd->value + d * CLd->value,
                           *o.mass_kg * o.gravity_mps2.value_or(constants::g0_mps2) /
                               (0.5 * isa(*altitude).density_kg_m3 * Vinf->value * L * Vinf->value * L * S),
                           "VSPAERO's at delta_e = 0");
    if (d != 0.0)
        b.warn({}, fmt::format("moments transferred from Xcg_ = {} m to --x-cg = {} m (d = (x_cg - Xcg_)/Cref = {:+.6g})",
                               shortest(x_ref), shortest(x_cg), d));
    if (!isa_asked && altitude)
        b.warn({"atmosphere"}, ": constant_density at the ISA altitude of Rho_ (VSPAERO's derivatives are at one density)");
    if (Zcg && o.x_cg_m && std::abs(Zcg->value) * L > 0.01 * cbar)
        b.warn({}, "the vertical offset of the CG from the moment reference (Zcg_) is ignored");
    if (Mach && Vinf && altitude) {
        const double m_isa = Vinf->value * L / isa(*altitude).speed_of_sound_mps;
        if (std::abs(Mach->value - m_isa) > 0.01)
            b.warn({}, fmt::format("{}:{}: Mach_ = {} differs from V/a = {:.4f} at the ISA altitude of the density (the "
                                   "tool computes the Mach number from the speed)",
                                   file, Mach->line, Mach->text, m_isa));
    }
    // The base case's body-axis forces against its lift and drag (OpenVSP axes: x aft, z up).
    if (const auto CFx = blk.rows.find("CFx"), CFz = blk.rows.find("CFz"); CFx != blk.rows.end() && CFz != blk.rows.end()) {
        const std::optional<double> fx = parse_number(CFx->second[0].text), fz = parse_number(CFz->second[0].text);
        if (fx && fz &&
            (std::abs(*fx - (CD.value * std::cos(alpha) - CL.value * std::sin(alpha))) > 2e-6 ||
             std::abs(*fz - (CL.value * std::cos(alpha) + CD.value * std::sin(alpha))) > 2e-6))
            b.warn({}, fmt::format("{}:{}: the base case's CFx, CFz do not match CL, CD rotated by AoA_ (VSPAERO versions "
                                   "differ); CL and CD are used",
                                   file, CFx->second[0].line));
    }
    if (const auto sm = blk.results.find("SM"), xnp = blk.results.find("X_np"); sm != blk.results.end() && xnp != blk.results.end()) {
        const std::optional<double> s = parse_number(sm->second.text), x = parse_number(xnp->second.text);
        if (s && x && std::abs(Xcg.value + *s * Cref.value - *x) > 1e-4 * Cref.value)
            b.warn({}, fmt::format("{}:{}: the file is inconsistent: Xcg_ + SM*Cref_ = {:.7g} but X_np = {}", file,
                                   xnp->second.line, Xcg.value + *s * Cref.value, xnp->second.text));
    }
    {
        std::vector<std::string> parts;
        if (const std::optional<Sourced> CDq = value("CD", "q"))
            parts.push_back(fmt::format("CD[q] = {} ({}:{})", CDq->text, file, CDq->line));
        if (CDd) parts.push_back(fmt::format("{} = {} /rad ({}:{})", CDd->name, CDd->text, file, CDd->line));
        if (!parts.empty()) c.not_used.push_back(fmt::format("{}", fmt::join(parts, "; ")));
    }
    // Unreadable values the mapping does not use.
    for (const auto& [row, values] : blk.rows)
        for (std::size_t k2 = 0; k2 < values.size(); ++k2)
            if (is_overflow(values[k2].text) || is_not_a_number(values[k2].text))
                b.warn({}, fmt::format("{}:{}: {}[{}] = {} could not be printed by VSPAERO (not used)", file,
                                           values[k2].line, row, k2 < blk.columns.size() ? blk.columns[k2] : "?",
                                           printable(values[k2].text)));
    return c;
}

}  // namespace phugoid::io::import
