#include "io/import/import_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <utility>

#include "core/atmosphere.hpp"
#include "core/constants.hpp"

namespace phugoid::io::import {

std::string shortest(double v) {
    if (v == 0.0) return "0";  // never "-0"
    return fmt::format("{}", v);
}

const std::vector<std::string_view>& layout_keys(std::string_view section) {
    static const std::vector<std::string_view> aircraft{
        "mass",   "wing_area", "chord",    "pitch_inertia", "thrust_angle", "CL0",          "CL_alpha",
        "CD0",    "k",         "engine",   "Cm0",           "Cm_alpha",     "Cm_q",         "Cm_alpha_dot",
        "CL_q",   "CL_alpha_dot", "CL_delta", "Cm_delta",   "CL_M",         "CD_M",         "Cm_M"};
    static const std::vector<std::string_view> condition{"altitude", "atmosphere", "speed", "gravity"};
    return section == "aircraft" ? aircraft : condition;
}

std::optional<double> isa_altitude_of_density(double rho) {
    if (!(rho > 0.0) || !std::isfinite(rho)) return std::nullopt;
    double lo = constants::isa_bottom_m, hi = constants::isa_top_m;
    const double rho_lo = isa(lo).density_kg_m3, rho_hi = isa(hi).density_kg_m3;
    if (rho > rho_lo * (1.0 + 1e-12) || rho < rho_hi * (1.0 - 1e-12)) return std::nullopt;
    // The density decreases with altitude: bisection to adjacent doubles, and the lower one (the
    // highest altitude whose density exceeds rho), so that the result is a function of rho alone.
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (isa(mid).density_kg_m3 > rho ? lo : hi) = mid;
    }
    return lo;
}

double scaled_length(double v, double unit_m, int power) {
    // The decimal units as integers over a power of ten, so the product is the correctly rounded decimal one.
    double num = 0.0, den = 0.0;
    if (unit_m == 0.3048) num = 3048.0, den = 10000.0;
    if (unit_m == 0.0254) num = 254.0, den = 10000.0;
    if (den == 0.0) return power == 2 ? v * unit_m * unit_m : v * unit_m;
    return power == 2 ? v * num * num / (den * den) : v * num / den;
}

namespace {

constexpr double pi = std::numbers::pi;
double per_rad(double per_deg) { return per_deg * 180.0 / pi; }
double rad(double deg) { return deg * pi / 180.0; }

// Half a unit of the last printed digit of a number token ("0.28000" -> 5e-6, "12.345" -> 5e-4,
// "2.8E-01" -> 5e-3).
double half_ulp(std::string_view token) {
    std::size_t e = token.find_first_of("eEdD");
    const std::string_view mantissa = token.substr(0, e);
    int exponent = 0;
    if (e != std::string_view::npos) {
        if (const auto x = parse_number(std::string("1E") + std::string(token.substr(e + 1))))
            exponent = static_cast<int>(std::lround(std::log10(*x)));
    }
    const std::size_t dot = mantissa.find('.');
    const int decimals = dot == std::string_view::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

struct Cite {
    const Sourced* s;
    std::string unit;  // printed after the token ("deg", "kg")
};

// "pelican.st:24 CLtot = 0.51239, :39 CLa = 5.209138, :16 Alpha = 3.20452 deg"
std::string cite_list(const std::vector<Cite>& cites) {
    std::string out;
    std::string file;
    for (const Cite& c : cites) {
        if (!out.empty()) out += ", ";
        out += c.s->file == file ? fmt::format(":{}", c.s->line) : fmt::format("{}:{}", c.s->file, c.s->line);
        file = c.s->file;
        out += fmt::format(" {} = {}", c.s->name, c.s->text);
        if (!c.unit.empty()) out += " " + c.unit;
    }
    return out;
}

// "pelican.run:26  mass = 5.20000 kg"
std::string cite(const Sourced& s, std::string_view unit = "") {
    return fmt::format("{}:{}  {} = {}{}{}", s.file, s.line, s.name, s.text, unit.empty() ? "" : " ", unit);
}
// "pelican.run:26 mass = 5.20000 kg" (a --set's record of the file's value)
std::string source_of(const Sourced& s, std::string_view unit = "") {
    return fmt::format("{}:{} {} = {}{}{}", s.file, s.line, s.name, s.text, unit.empty() ? "" : " ", unit);
}

class Builder {
public:
    explicit Builder(ImportedCase& c) : c_(c) {
        for (const std::string_view section : {"aircraft", "condition"})
            for (const std::string_view key : layout_keys(section))
                c_.entries.push_back({std::string(section), std::string(key), std::nullopt, "", "", false});
    }
    CaseEntry& at(std::string_view key) {
        for (CaseEntry& e : c_.entries)
            if (e.key == key) return e;
        throw std::logic_error("no such key");
    }
    void value(std::string_view key, std::string text, std::string comment, std::string source = "") {
        CaseEntry& e = at(key);
        e.value = std::move(text);
        e.comment = std::move(comment);
        e.source = std::move(source);
    }
    void absent(std::string_view key, std::string reason) {
        CaseEntry& e = at(key);
        e.value.reset();
        e.comment = std::move(reason);
    }
    void required(std::string_view key) {
        CaseEntry& e = at(key);
        e.value.reset();
        e.required = true;
        e.comment = fmt::format("REQUIRED, not provided by {}: give --set {}.{}=…", c_.format, e.section, key);
    }
    void warn(std::vector<std::string> keys, std::string text, bool in_file = true) {
        c_.warnings.push_back({std::move(keys), std::move(text), in_file});
    }

private:
    ImportedCase& c_;
};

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

struct RunValue {
    Sourced s;
    std::string unit;
    double si = 0.0;
};


// The atmosphere of a source that gives a density (AVL, VSPAERO): constant density unless --atmosphere
// isa asks for the ISA's gradient.
void atmosphere_of_density(Builder& b, const ImportOptions& o) {
    const bool isa_asked = o.atmosphere == "isa";
    b.value("atmosphere", isa_asked ? "isa" : "constant_density",
            isa_asked ? "--atmosphere isa: the ISA's density gradient added (it raises the phugoid's frequency)"
                      : "assumed (see warnings)");
}

// The elevator lift of the level-flight trim, C_Ldelta*delta_e, which a lift curve at another elevator
// setting leaves out: a warning beyond 2 % of the weight's C_L (the 2x2 linear trim of lift and moment).
void warn_elevator_lift(Builder& b, double CL0, double CLa, double CLd, double Cm0, double Cma, double Cmd, double CLw,
                        std::string_view curve) {
    const double det = CLa * Cmd - CLd * Cma;
    if (det == 0.0 || !std::isfinite(CLw)) return;
    const double delta = (-CLa * Cm0 - Cma * (CLw - CL0)) / det;
    if (std::abs(CLd * delta) > 0.02 * CLw)
        b.warn({}, fmt::format("the trim's elevator lift C_Ldelta*delta_e = {:.3g} is more than 2 % of the weight's C_L = "
                               "{:.4g}: the lift curve is {} (phugoid's is at the trim's elevator setting)",
                               CLd * delta, CLw, curve));
}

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

namespace {

// "2, 3, 4": the distinct values in order, at most 20 of them shown (a file may hold a million blocks).
std::string angles_list(const std::vector<double>& degrees) {
    std::vector<std::string> t;
    for (const double a : degrees) {
        const std::string text = fmt::format("{:g}", a);
        if (std::find(t.begin(), t.end(), text) != t.end()) continue;
        if (t.size() == 20) {
            t.emplace_back("…");
            break;
        }
        t.push_back(text);
    }
    return fmt::format("{}", fmt::join(t, ", "));
}

}  // namespace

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
