// AVL (.st, .run, .mass) to the case keys (docs/import.md).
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

namespace {

// The value of a name of the .st file that the importer uses (an overflow there is an error).
struct StReader {
    const AvlSt& st;
    std::optional<Sourced> get(const std::string& name) const {
        const auto it = st.values.find(name);
        if (it == st.values.end()) return std::nullopt;
        return read_raw(name, it->second);
    }
    Sourced read_raw(const std::string& name, const RawValue& v) const {
        Sourced s = read_value(st.file, v.line, v.column, name, v.text, "AVL");
        if (std::abs(s.value) >= 1e30)  // DERMATS's "undefined"
            fail_at(st.file, v.line, v.column, name,
                    fmt::format("the value is AVL's \"undefined\" ({})", in_quotes(v.text)));
        return s;
    }
};

}  // namespace

ImportedCase map_avl(const AvlSt& st, const AvlRun* run, const AvlMass* mass, const ImportOptions& o) {
    ImportedCase c;
    c.format = "AVL";
    c.file = st.file;
    Builder b(c);
    const StReader r{st};

    // The elevator: --elevator (a name or dK / d0K), else the one control whose name contains "elev".
    const AvlControl* elevator = nullptr;
    std::size_t elevator_index = 0;
    if (!o.elevator.empty()) {
        for (std::size_t k = 0; k < st.controls.size(); ++k) {
            const std::string number = fmt::format("{}", k + 1);
            const std::string lower = lowercase(o.elevator);
            if (lowercase(st.controls[k].name) == lower || lower == "d" + number ||
                (lower.size() == 3 && lower == fmt::format("d{:02}", k + 1))) {
                elevator = &st.controls[k];
                elevator_index = k;
            }
        }
        if (elevator == nullptr) {
            std::vector<std::string> names;
            for (const AvlControl& ctl : st.controls) names.push_back(ctl.name);
            fail_at(st.file, st.controls.empty() ? 0 : st.controls.front().line, 0, "--elevator",
                    fmt::format("no control {} (the file has {})", in_quotes(o.elevator),
                                names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
        }
    } else {
        std::vector<std::size_t> matches;
        for (std::size_t k = 0; k < st.controls.size(); ++k)
            if (lowercase(st.controls[k].name).find("elev") != std::string::npos) matches.push_back(k);
        if (matches.size() > 1) {
            std::vector<std::string> names;
            for (const std::size_t k : matches) names.push_back(st.controls[k].name);
            fail_at(st.file, st.controls[matches.front()].line, 0, "",
                    fmt::format("{} controls match \"elev\": {}: choose with --elevator", matches.size(),
                                fmt::join(names, ", ")));
        }
        if (matches.size() == 1) {
            elevator_index = matches.front();
            elevator = &st.controls[elevator_index];
        }
    }
    const std::string label = elevator == nullptr ? "" : (elevator->label.empty() ? fmt::format("d{}", elevator_index + 1) : elevator->label);

    // Everything the mapping needs, in the order of the file: all missing ones at once.
    {
        std::vector<std::string> missing;
        for (const char* name : {"Sref", "Cref", "Xref", "Alpha", "CLtot", "CDtot", "CLa", "Cma", "CLq", "Cmq"})
            if (!st.values.contains(name)) missing.emplace_back(name);
        if (elevator != nullptr) {
            if (!elevator->CL) missing.push_back("CL" + label);
            if (!elevator->Cm) missing.push_back("Cm" + label);
        }
        if (!st.values.contains("Xnp")) missing.emplace_back("Xnp");
        if (!missing.empty())
            fail_at(st.file, st.last_line, 0, "",
                    fmt::format("end of file before {} (the file seems truncated)", fmt::join(missing, ", ")));
        if (st.cut_record)
            fail_at(st.file, st.last_line, 0, "", "end of file inside a record (the file seems truncated)");
    }
    for (const std::string& w : st.warnings) b.warn({}, w);

    const Sourced Sref = *r.get("Sref"), Cref = *r.get("Cref"), Xref = *r.get("Xref");
    const Sourced Alpha = *r.get("Alpha"), CLtot = *r.get("CLtot"), CDtot = *r.get("CDtot");
    const Sourced CLa = *r.get("CLa"), Cma = *r.get("Cma"), CLq = *r.get("CLq"), Cmq = *r.get("Cmq");
    const Sourced Xnp = *r.get("Xnp");
    const std::optional<Sourced> Zref = r.get("Zref"), CDa = r.get("CDa"), CDq = r.get("CDq"), Mach = r.get("Mach");
    std::optional<Sourced> Cmtot = r.get("Cmtot"), CDvis = r.get("CDvis");
    const std::optional<Sourced> CDind = r.get("CDind");

    // The units of the geometry.
    std::optional<double> lunit = o.length_unit_m, munit = o.mass_unit_kg;
    std::string lunit_note;
    if (lunit) {
        lunit_note = fmt::format("Lunit = {} m (--length-unit {})", shortest(*lunit), o.length_unit_text);
    } else if (mass != nullptr && mass->lunit) {
        lunit = mass->lunit;
        lunit_note = fmt::format("Lunit = {} m ({}:{})", shortest(*lunit), mass->file, mass->lunit_line);
    }
    if (!munit && mass != nullptr) munit = mass->munit;
    if (!lunit) fail_at(st.file, Sref.line, 0, "Sref", "in Lunit, but no .mass and no --length-unit");
    const double L = *lunit;

    c.name = st.configuration;
    c.description = fmt::format("AVL stability derivatives, {}: configuration \"{}\", run case \"{}\".",
                                st.dermats ? "machine-readable DERMATS layout" : "classic text layout",
                                st.configuration, st.run_case);

    // The run case.
    const AvlRunCase* rc = nullptr;
    if (run != nullptr) {
        auto listing = [&] {
            std::vector<std::string> items;
            for (const AvlRunCase& k : run->cases) {
                if (items.size() == 20) {
                    items.emplace_back("…");
                    break;
                }
                items.push_back(fmt::format("{}: {}", k.number, printable(k.title)));
            }
            return fmt::format("{}", fmt::join(items, ", "));
        };
        if (o.run_case) {
            for (const AvlRunCase& k : run->cases)
                if (k.number == *o.run_case) rc = &k;
            if (rc == nullptr)
                fail_at(run->file, 0, 0, "", fmt::format("--run-case {}: no such run case ({})", *o.run_case, listing()));
        } else if (run->cases.size() == 1) {
            rc = &run->cases.front();
        } else {
            std::size_t same = 0;
            for (const AvlRunCase& k : run->cases)
                if (k.title == st.run_case) {
                    rc = &k;
                    ++same;
                }
            if (same != 1)
                fail_at(run->file, 0, 0, "",
                        fmt::format("{} run cases ({}): choose one with --run-case N", run->cases.size(), listing()));
        }
    }
    auto run_value = [&](const std::string& name) -> std::optional<RunValue> {
        if (rc == nullptr) return std::nullopt;
        const auto it = rc->values.find(name);
        if (it == rc->values.end()) return std::nullopt;
        const AvlRunValue& v = it->second;
        RunValue out{read_value(run->file, v.value.line, v.value.column, name, v.value.text, "AVL"), v.unit, 0.0};
        double factor = 1.0;
        if (!v.unit.empty()) {
            const UnitFactor u = unit_factor(v.unit, lunit, munit);
            if (!u.needs.empty())
                fail_at(run->file, v.value.line, 0, name,
                        fmt::format("in {}, but no .mass and no --{}-unit", u.needs, u.needs == "Lunit" ? "length" : "mass"));
            if (!u.factor)
                fail_at(run->file, v.value.line, v.unit_column, name, fmt::format("unknown unit {}", in_quotes(v.unit)));
            factor = *u.factor;
        }
        out.si = out.s.value * factor;
        return out;
    };

    // Geometry.
    const double S = Sref.value * L * L, cbar = Cref.value * L;
    if (!(S > 0.0)) fail_at(st.file, Sref.line, Sref.column, "Sref", fmt::format("expected > 0, got {}", Sref.text));
    if (!(cbar > 0.0)) fail_at(st.file, Cref.line, Cref.column, "Cref", fmt::format("expected > 0, got {}", Cref.text));

    const std::optional<RunValue> run_mass = run_value("mass"), Iyy = run_value("Iyy");
    for (const std::optional<RunValue>* v : {&run_mass, &Iyy})
        if (*v && !((*v)->si > 0.0))
            fail_at(run->file, (*v)->s.line, (*v)->s.column, (*v)->s.name, fmt::format("expected > 0, got {}", (*v)->s.text));
    if (!(CLa.value > 0.0))
        fail_at(st.file, CLa.line, CLa.column, "CLa", fmt::format("the lift-curve slope must be > 0, got {}", CLa.text));
    if (run_mass)
        b.value("mass", shortest(run_mass->si) + " kg", cite(run_mass->s, run_mass->unit), source_of(run_mass->s, run_mass->unit));
    else
        b.required("mass");
    b.value("wing_area", shortest(S) + " m^2", cite(Sref, "Lunit^2") + "; " + lunit_note, source_of(Sref, "Lunit^2"));
    b.value("chord", shortest(cbar) + " m", cite(Cref, "Lunit"), source_of(Cref, "Lunit"));
    if (Iyy)
        b.value("pitch_inertia", shortest(Iyy->si) + " kg m^2", cite(Iyy->s, Iyy->unit), source_of(Iyy->s, Iyy->unit));
    else
        b.required("pitch_inertia");
    b.value("thrust_angle", "0 deg", "assumed (see warnings)");

    // The moment reference and the CG (positive aft, in the geometry axes).
    const double x_ref = Xref.value * L;
    double x_cg = x_ref;
    std::string cg_text;  // how the CG is named in the warning and comments
    bool coincide = false;
    const std::optional<RunValue> X_cg = run_value("X_cg"), Z_cg = run_value("Z_cg");
    if (o.x_cg_m) {
        x_cg = *o.x_cg_m;
        cg_text = fmt::format("--x-cg = {} m", shortest(x_cg));
        coincide = std::abs(x_cg - x_ref) <= half_ulp(Xref.text) * L;
    } else if (X_cg) {
        x_cg = X_cg->si;
        cg_text = fmt::format("X_cg = {} m", shortest(x_cg));
        const double factor = X_cg->s.value != 0.0 ? X_cg->si / X_cg->s.value : L;
        coincide = std::abs(x_cg - x_ref) <= std::max(half_ulp(Xref.text) * L, half_ulp(X_cg->s.text) * factor);
    } else {
        b.warn({}, fmt::format("the CG is taken at the moment reference Xref = {} m (no .run X_cg and no --x-cg)",
                               shortest(x_ref)));
        coincide = true;
    }
    const double d = coincide ? 0.0 : (x_cg - x_ref) / cbar;
    if (Z_cg && Zref && std::abs(Z_cg->si - Zref->value * L) > 0.01 * cbar)
        b.warn({}, fmt::format("the CG is {} m off the moment reference vertically (Z_cg - Zref); the drag's lever arm is "
                               "ignored",
                               shortest(Z_cg->si - Zref->value * L)));

    // Lift, drag.
    const double alpha = rad(Alpha.value);
    const double CL0 = CLtot.value - CLa.value * alpha;
    b.value("CL0", shortest(CL0),
            "CLtot - CLa*Alpha: " + cite_list({{&CLtot, ""}, {&CLa, ""}, {&Alpha, "deg"}}));
    b.value("CL_alpha", shortest(CLa.value) + " /rad", cite(CLa) + " (stability axes, per rad)", source_of(CLa));
    if (!CDvis) {
        b.warn({}, fmt::format("{}: no CDvis: the viscous drag is taken as 0", st.file));
        CDvis = Sourced{0.0, st.file, CDtot.line, 0, "CDvis", "0"};
    }
    if (CDvis->value < 0.0)
        fail_at(st.file, CDvis->line, CDvis->column, "CD0", fmt::format("CDvis = {} must be >= 0", CDvis->text));
    b.value("CD0", shortest(CDvis->value), cite(*CDvis) + " (viscous drag, taken independent of CL)", source_of(*CDvis));
    double k = 0.0;
    if (CDind) {
        k = CDind->value / (CLtot.value * CLtot.value);
        if (!(k > 0.0) || !std::isfinite(k))
            fail_at(st.file, CDind->line, 0, "k", fmt::format("CDind/CLtot^2 = {:.2g} must be > 0", k));
        b.value("k", shortest(k), "CDind/CLtot^2: " + cite_list({{&*CDind, ""}, {&CLtot, ""}}));
    } else {
        k = (CDtot.value - CDvis->value) / (CLtot.value * CLtot.value);
        if (!(k > 0.0) || !std::isfinite(k))
            fail_at(st.file, CDtot.line, 0, "k", fmt::format("(CDtot - CDvis)/CLtot^2 = {:.2g} must be > 0", k));
        b.value("k", shortest(k), "(CDtot - CDvis)/CLtot^2: " + cite_list({{&CDtot, ""}, {&*CDvis, ""}, {&CLtot, ""}}));
    }
    b.value("engine", "subsonic_jet", "assumed (see warnings)");

    // Pitch: the derivatives about the CG.
    const std::string d_text = fmt::format("d = {:+.6g}", d);
    const double Cm_alpha = Cma.value + d * CLa.value;
    const double CL_q = CLq.value - 2.0 * d * CLa.value;
    const double Cm_q = Cmq.value - 2.0 * d * Cma.value + d * CLq.value - 2.0 * d * d * CLa.value;
    const std::string about = coincide && (o.x_cg_m || X_cg) ? " (about Xref = X_cg within the printed digits)" : "";
    if (d != 0.0) {
        b.value("Cm_alpha", shortest(Cm_alpha) + " /rad",
                "Cma + d*CLa: " + cite_list({{&Cma, ""}, {&CLa, ""}}) + ", " + d_text);
        b.value("Cm_q", shortest(Cm_q), "Cmq - 2d*Cma + d*CLq - 2d^2*CLa: " + cite_list({{&Cmq, ""}}) + " (per q^ = qc/2V)");
        b.value("CL_q", shortest(CL_q), "CLq - 2d*CLa: " + cite_list({{&CLq, ""}}) + " (per q^ = qc/2V)");
    } else {
        b.value("Cm_alpha", shortest(Cm_alpha) + " /rad", cite(Cma) + " (stability axes, per rad)" + about, source_of(Cma));
        b.value("Cm_q", shortest(Cm_q), cite(Cmq) + " (per q^ = qc/2V)", source_of(Cmq));
        b.value("CL_q", shortest(CL_q), cite(CLq) + " (per q^ = qc/2V)", source_of(CLq));
    }
    b.absent("Cm_alpha_dot", "not provided by AVL (steady vortex lattice)");
    b.absent("CL_alpha_dot", "not provided by AVL (steady vortex lattice)");
    for (const char* key : {"CL_M", "CD_M", "Cm_M"}) b.absent(key, "not provided by AVL (one Mach number per run)");

    if (!Cmtot) {
        b.warn({}, fmt::format("{}: no Cmtot: the run's moment is taken as 0", st.file));
        Cmtot = Sourced{0.0, st.file, CLtot.line, 0, "Cmtot", "0"};
    }
    std::optional<double> CL_delta_value, Cm_delta_value, Cm0_value;
    if (elevator != nullptr) {
        const Sourced CLd = r.read_raw("CL" + label, *elevator->CL), Cmd = r.read_raw("Cm" + label, *elevator->Cm);
        const double CL_delta = per_rad(CLd.value);
        const double Cm_delta = per_rad(Cmd.value) + d * CL_delta;
        if (Cm_delta == 0.0)
            fail_at(st.file, Cmd.line, Cmd.column, "Cm_delta",
                    fmt::format("{} = {}: the elevator has no pitching moment", Cmd.name, Cmd.text));
        CL_delta_value = CL_delta;
        Cm_delta_value = Cm_delta;
        b.value("CL_delta", shortest(CL_delta) + " /rad",
                fmt::format("{} per deg (control {} \"{}\", {}:{})", cite(CLd), elevator_index + 1, elevator->name,
                            st.file, elevator->line),
                source_of(CLd, "per deg"));
        if (d != 0.0)
            b.value("Cm_delta", shortest(Cm_delta) + " /rad",
                    fmt::format("{} + d*{}: {} per deg", Cmd.name, CLd.name, cite_list({{&Cmd, ""}})));
        else
            b.value("Cm_delta", shortest(Cm_delta) + " /rad", cite(Cmd) + " per deg", source_of(Cmd, "per deg"));
        double delta_e = 0.0;
        std::optional<Sourced> setting;
        if (elevator->setting) {
            setting = r.read_raw(elevator->name, *elevator->setting);
            delta_e = rad(setting->value);
        } else {
            b.warn({}, fmt::format("{}: no deflection of \"{}\" in the run's header: taken as 0", st.file, elevator->name));
        }
        const double Cm_total = Cmtot->value + d * CLtot.value;
        const double Cm0 = Cm_total - Cm_alpha * alpha - Cm_delta * delta_e;
        Cm0_value = Cm0;
        std::vector<Cite> cites{{&*Cmtot, ""}};
        if (setting) cites.push_back({&*setting, "deg"});
        b.value("Cm0", shortest(Cm0),
                std::string(d != 0.0 ? "Cmtot - Cm_alpha*Alpha - Cm_delta*elevator at X_cg: "
                                     : "Cmtot - Cm_alpha*Alpha - Cm_delta*elevator: ") +
                    cite_list(cites));
    } else {
        b.absent("CL_delta", "not provided by AVL (no control named like an elevator: give --elevator NAME)");
        b.absent("Cm_delta", "not provided by AVL (no control named like an elevator: give --elevator NAME)");
        b.absent("Cm0", "not written without Cm_delta (the moment is taken as trimmed)");
    }

    // The flight condition.
    const std::optional<RunValue> velocity = run_value("velocity"), density = run_value("density"),
                                  gravity = run_value("grav.acc.");
    std::optional<double> rho;
    std::string rho_text;
    int rho_line = 0;
    std::string rho_file;
    if (density) {
        rho = density->si;
        rho_text = fmt::format("ISA altitude of density = {} {} ({}:{})", density->s.text, density->unit, run->file,
                               density->s.line);
        rho_line = density->s.line;
        rho_file = run->file;
    } else if (run != nullptr && mass != nullptr && mass->rho && munit && lunit) {  // .mass defaults for a .run without
        rho = mass->rho->value * *munit / (L * L * L);
        rho_text = fmt::format("ISA altitude of rho = {} Munit/Lunit^3 ({}:{})", mass->rho->text, mass->file, mass->rho->line);
        rho_line = mass->rho->line;
        rho_file = mass->file;
    }
    std::optional<double> altitude;
    if (rho) {
        altitude = isa_altitude_of_density(*rho);
        if (!altitude)
            fail_at(rho_file, rho_line, 0, "",
                    *rho > 1.0 ? fmt::format("density {} kg/m^3 is denser than the ISA at -5 km", shortest(*rho))
                               : fmt::format("density {} kg/m^3 is thinner than the ISA at 84.852 km", shortest(*rho)));
        b.value("altitude", shortest(*altitude) + " m", rho_text);
    } else {
        b.required("altitude");
    }
    atmosphere_of_density(b, o);
    const bool isa_asked = o.atmosphere == "isa";
    if (velocity) {
        if (!(velocity->si > 0.0))
            fail_at(run->file, velocity->s.line, velocity->s.column, "velocity",
                    fmt::format("expected a speed > 0, got {}", velocity->s.text));
        b.value("speed", shortest(velocity->si) + " m/s", cite(velocity->s, velocity->unit),
                source_of(velocity->s, velocity->unit));
    } else {
        b.required("speed");
    }
    if (gravity && !(gravity->si > 0.0))
        fail_at(run->file, gravity->s.line, gravity->s.column, "grav.acc.", fmt::format("expected > 0, got {}", gravity->s.text));
    if (gravity) {
        b.value("gravity", shortest(gravity->si) + " m/s^2", cite(gravity->s, gravity->unit),
                source_of(gravity->s, gravity->unit));
    } else if (run != nullptr && mass != nullptr && mass->g) {
        b.value("gravity", shortest(mass->g->value * L) + " m/s^2", cite(*mass->g, "Lunit/Tunit^2"));
    } else {
        b.absent("gravity", "not provided by AVL (the default 9.80665 m/s^2 applies)");
    }

    // Warnings, in the layout's order.
    b.warn({"Cm_alpha_dot", "CL_alpha_dot"}, ": not provided by AVL (steady vortex lattice); the model takes 0");
    b.warn({"CL_M", "CD_M", "Cm_M"}, ": not provided by AVL (one Mach number per run); the model takes 0");
    b.warn({"engine"}, ": not provided by AVL (no thrust model); subsonic_jet assumed (n_V = 0, like AVL's force derivatives)");
    b.warn({"thrust_angle"}, ": not provided by AVL; 0 deg assumed (thrust along the body x axis)");
    if (elevator == nullptr)
        b.warn({"CL_delta", "Cm_delta"}, ": not provided by AVL (no control named like an elevator); the case has no elevator");
    if (d != 0.0)
        b.warn({}, fmt::format("moments transferred from Xref = {} m to {} (d = (X_cg - Xref)/Cref = {:+.6g})",
                               shortest(x_ref), cg_text, d));
    else if (coincide && (o.x_cg_m || X_cg))
        b.warn({}, fmt::format("moments about Xref = {} m, which is {} within the printed digits (d = 0)", shortest(x_ref),
                               cg_text));
    if (!isa_asked && rho)
        b.warn({"atmosphere"}, ": constant_density at the ISA altitude of the run's density (AVL's modes have no density gradient)");

    // Checks (warnings only).
    if (rc != nullptr) {
        if (const auto a = run_value("alpha"); a && std::abs(a->s.value - Alpha.value) > 0.01)
            b.warn({}, fmt::format("the .run is not the run of the .st: alpha = {} deg ({}:{}), Alpha = {} deg ({}:{})",
                                   a->s.text, run->file, a->s.line, Alpha.text, st.file, Alpha.line),
                   false);
        if (const auto cdo = run_value("CDo"); cdo && cdo->s.value > CDvis->value)
            b.warn({}, fmt::format("{}:{}: CDo = {} exceeds the .st's CDvis = {}", run->file, cdo->s.line, cdo->s.text,
                                   CDvis->text));
        for (const char* name : {"visc CL_a", "visc CL_u", "visc CM_a", "visc CM_u"})
            if (const auto v = run_value(name); v && v->s.value != 0.0)
                b.warn({}, fmt::format("{}:{}: {} = {}: AVL's extra eigenmode derivatives are not imported", run->file,
                                       v->s.line, name, v->s.text));
        const std::optional<RunValue> run_mach = run_value("Mach");
        const std::optional<Sourced> mach = run_mach ? std::optional<Sourced>(run_mach->s) : Mach;
        if (mach && velocity && altitude) {
            const double m_isa = velocity->si / isa(*altitude).speed_of_sound_mps;
            if (std::abs(mach->value - m_isa) > 0.01)
                b.warn({}, fmt::format("{}:{}: Mach = {} differs from V/a = {:.4f} at the ISA altitude of the density "
                                       "(the tool computes the Mach number from the speed)",
                                       mach->file, mach->line, mach->text, m_isa));
        }
    }
    if (mass != nullptr && mass->items_mass && run_mass && munit) {
        const double m_items = *mass->items_mass * *munit;
        if (std::abs(m_items / run_mass->si - 1.0) > 0.005)
            b.warn({}, fmt::format("{}: the items' mass {} kg differs from the .run's {} kg by more than 0.5 %", mass->file,
                                   shortest(m_items), shortest(run_mass->si)));
        if (X_cg && mass->items_x && std::abs(*mass->items_x * L - X_cg->si) > 0.005 * cbar)
            b.warn({}, fmt::format("{}: the items' x centroid {} m differs from the .run's X_cg = {} m", mass->file,
                                   shortest(*mass->items_x * L), shortest(X_cg->si)));
    }
    if (std::abs(Xref.value - Cref.value * Cma.value / CLa.value - Xnp.value) > 1e-4 * Cref.value)
        b.warn({}, fmt::format("{}:{}: the file is inconsistent: Xref - Cref*Cma/CLa = {:.6g} but Xnp = {}", st.file,
                               Xnp.line, Xref.value - Cref.value * Cma.value / CLa.value, Xnp.text));
    // The trim's elevator lift, left out of the lift curve when the run is not trimmed.
    if (CL_delta_value && Cm_delta_value && run_mass && velocity && rho) {
        const double g = gravity ? gravity->si : constants::g0_mps2;
        const double CLw = run_mass->si * g / (0.5 * *rho * velocity->si * velocity->si * S);
        warn_elevator_lift(b, CL0, CLa.value, *CL_delta_value, *Cm0_value, Cm_alpha, *Cm_delta_value, CLw,
                           "the run's, at its own elevator setting");
    }
    // Unused longitudinal numbers and unreadable lateral ones.
    const double polar_CDa = 2.0 * k * CLtot.value * CLa.value;
    if (CDa) {
        const double diff = (CDa->value - polar_CDa) / polar_CDa;
        c.not_used.push_back(fmt::format("CDa = {} /rad ({}:{}); the polar gives 2 k CLtot CLa = {:.6g} /rad ({:+.1f} %)",
                                         CDa->text, st.file, CDa->line, polar_CDa, 100.0 * diff));
        if (std::abs(diff) > 0.1)
            b.warn({}, fmt::format("{}:{}: CDa = {} differs from the polar's 2 k CLtot CLa = {:.6g} by {:+.1f} %", st.file,
                                   CDa->line, CDa->text, polar_CDa, 100.0 * diff));
    }
    {
        std::vector<std::string> parts;
        if (CDq) parts.push_back(fmt::format("CDq = {} ({}:{})", CDq->text, st.file, CDq->line));
        if (elevator != nullptr && elevator->CD) {
            const Sourced CDd = r.read_raw("CD" + label, *elevator->CD);
            parts.push_back(fmt::format("{} = {} per deg ({}:{})", CDd.name, CDd.text, st.file, CDd.line));
        }
        if (!parts.empty()) c.not_used.push_back(fmt::format("{}", fmt::join(parts, "; ")));
    }
    static const std::vector<std::string> used{"Sref", "Cref", "Xref", "Zref", "Alpha", "CLtot", "CDtot", "Cmtot",
                                               "CDvis", "CDind", "CLa", "Cma", "CLq", "Cmq", "CDa", "CDq", "Xnp", "Mach"};
    for (const auto& [name, v] : st.values) {
        if (std::find(used.begin(), used.end(), name) != used.end()) continue;
        if (is_overflow(v.text) || is_not_a_number(v.text))
            b.warn({}, fmt::format("{}:{}: {} = {} could not be printed by AVL (not used)", st.file, v.line, name,
                                   printable(v.text)));
    }
    return c;
}

}  // namespace phugoid::io::import
