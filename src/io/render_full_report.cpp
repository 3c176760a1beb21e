#include "io/render_full_report.hpp"

#include <cmath>
#include <span>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "io/i18n.hpp"
#include "io/json_values.hpp"
#include "io/number_format.hpp"
#include "io/outcome_text.hpp"
#include "io/report_rows.hpp"
#include "io/render_flying_qualities.hpp"

namespace phugoid::io {
namespace {

using nlohmann::json;
using report::number;
using report::quantity;
using report::Row;
using report::section;

std::string root_text(Complex s) {
    if (s.imag() == 0.0) return number(s.real());
    return fmt::format("{} ± {}i", number(s.real()), number(std::abs(s.imag())));
}

std::string mode_roots(const Mode& m) {
    if (m.kind == ModeKind::oscillatory) return root_text(m.eigenvalues[0]);
    return fmt::format("{}, {}", number(m.eigenvalues[0].real()), number(m.eigenvalues[1].real()));
}

// Time to half (or double) of a real mode: of its slower root (the one that governs the motion).
Row mode_row(std::string label, const Mode& m) {
    return {std::move(label), mode_roots(m), cell(m.natural_frequency_rad_s), cell(m.damping_ratio), cell(m.period_s),
            cell(m.time_to_half_s), cell(m.time_to_double_s), cell(m.cycles_to_half)};
}

// Why the height root is 0, in words (empty when it is not).
std::string_view neutral_height_text(NeutralHeight why) {
    switch (why) {
        case NeutralHeight::none: break;
        case NeutralHeight::constant_density:
            return tr("height root s = 0: altitude is neutrally stable (ρ_H = 0: nothing changes with height)");
        case NeutralHeight::no_pitch_stiffness:
            return tr("height root s = 0: altitude is neutrally stable (C_mα = 0 and no moment of speed or height: the "
                      "moment fixes no α, so no new height is picked out)");
        case NeutralHeight::force_balance:
            return tr("height root s = 0: altitude is neutrally stable (the forces and the moment balance at every "
                      "height: the determinant of their V, H, α derivatives is 0, as for n_V = 2 n_ρ)");
    }
    return {};
}

Table modes_table(const FullModes& modes, NeutralHeight neutral = NeutralHeight::none) {
    Table t{tr("Modes"),
            {"", tr("roots [1/s]"), "ω_n [rad/s]", "ζ", "T [s]", tr("t_half [s]"), tr("t_double [s]"),
             tr("cycles to half")},
            {},
            {}};
    t.rows.push_back(mode_row(tr("short period"), modes.short_period));
    t.rows.push_back(mode_row(tr("phugoid"), modes.phugoid));
    if (modes.height) {
        const HeightMode& h = *modes.height;
        t.rows.push_back({std::string(tr("height")), number(h.eigenvalue), Cell(), Cell(), Cell(),
                          cell(h.time_to_half_s), cell(h.time_to_double_s), Cell()});
    }
    t.note = "  " + trf("mode separation ω_sp/ω_ph = {}", number(modes.mode_separation));
    if (modes.phugoid.kind == ModeKind::real || modes.short_period.kind == ModeKind::real)
        t.note += std::string("\n  ") +
                  tr("a real pair: ω_n and ζ (|ζ| ≥ 1) from s1 s2 when it is > 0; t_half, t_double of its slower root");
    if (modes.height && neutral != NeutralHeight::none)
        t.note += std::string("\n  ") + std::string(neutral_height_text(neutral));
    if (!modes.conventional)
        t.note += std::string("\n  ") +
                  tr("the modes are not well separated: \"short period\" and \"phugoid\" are names by convention only");
    return t;
}

std::string percent(const std::optional<double>& e) {
    if (!e) return "—";
    const double p = *e * 100.0;
    return std::abs(p) < 100.0 ? fmt::format("{:+.2f}%", p) : fmt::format("{:+.1f}%", p);
}

std::string fixed(const std::optional<double>& x, int decimals) {
    return x ? fmt::format("{:.{}f}", *x, decimals) : std::string("—");
}

// -8.318e-4: three decimals, the exponent without padding.
std::string scientific(const std::optional<double>& x) {
    if (!x) return "—";
    if (*x == 0.0 || !std::isfinite(*x)) return number(*x);
    const std::string s = fmt::format("{:.3e}", *x);
    const std::size_t e = s.find('e');
    const int exponent = std::stoi(s.substr(e + 1));
    return s.substr(0, e) + fmt::format("e{}", exponent);
}

Row comparison_cells(std::string label, const ComparisonRow& r, bool full) {
    auto err = [&](const std::optional<double>& e) { return full ? std::string("—") : percent(e); };
    return {std::move(label),
            fixed(r.natural_frequency_rad_s, 5),
            fixed(r.damping_ratio, 5),
            fixed(r.period_s, 3),
            scientific(r.s1),
            err(r.rel_error_natural_frequency),
            err(r.rel_error_damping_ratio),
            err(r.rel_error_period)};
}

Table comparison_header(std::string title) {
    return {std::move(title),
            {tr("model"), tr("wn"), tr("zeta"), "T [s]", "s1", tr("err wn"), tr("err zeta"), tr("err T")},
            {},
            {}};
}

std::string level_reason(const PhugoidFlyingQualities& fq, const Mode& m) {
    std::string out = level_text(fq.level);
    if (m.kind == ModeKind::oscillatory && m.damping_ratio) {
        const std::string z = format_significant(*m.damping_ratio, 3);
        switch (fq.level) {
            case FlyingQualitiesLevel::level_1: return out + trf(" (zeta {} >= 0.04)", z);
            case FlyingQualitiesLevel::level_2: return out + trf(" (zeta {} < 0.04)", z);
            case FlyingQualitiesLevel::level_3:
            case FlyingQualitiesLevel::below_level_3: break;
        }
        out += trf(" (zeta {} < 0", z);
    } else {
        out += tr(" (real roots");
    }
    if (fq.time_to_double_s) out += fmt::format(", T2 = {} s", number(*fq.time_to_double_s));
    return out + ")";
}

std::string trim_extras_text(const FullAnalysis& f) {
    Table t{tr("Full-model trim"), {}, {}, {}};
    const FullTrim& trim = f.trim;
    if (trim.delta_e_rad)
        t.rows.push_back(
            quantity(tr("elevator δ_e"), *trim.delta_e_rad * constants::rad_deg, "deg", "−(C_m0 + C_mα α_e)/C_mδ"));
    else
        t.rows.push_back({std::string(tr("elevator δ_e")), std::string("—"), std::string("deg"),
                          std::string(tr("no Cm_delta: the moment is taken as trimmed"))});
    t.rows.push_back(quantity(tr("static margin"), trim.static_margin, tr("chords"), "−C_mα/C_Lα"));
    t.rows.push_back(quantity(tr("speed-of-sound gradient a_H"), trim.a_H_per_m, "1/m", "(1/a) da/dH"));
    return section(t);
}

std::string full_matrices_text(const FullModel& m) {
    const Matrix5d A = m.A();
    const Matrix52d B = m.B();
    Table t{tr("Full linear model  dX/dt = A X + B U,  X = (ΔV/V_e, ΔH, γ, Δα, q),  U = (Δδ_e, ΔF/F_e)"),
            {"", "ΔV/V_e", "ΔH [m]", "γ [rad]", "Δα [rad]", "q [rad/s]", "Δδ_e [rad]", "ΔF/F_e"}, {}, {}};
    const char* rows[5] = {"d(ΔV/V_e)/dt [1/s]", "d(ΔH)/dt [m/s]", "dγ/dt [rad/s]", "dΔα/dt [rad/s]", "dq/dt [rad/s²]"};
    for (int i = 0; i < 5; ++i) {
        Row row{std::string(rows[i])};
        for (int j = 0; j < 5; ++j) row.emplace_back(A(i, j) == 0.0 ? 0.0 : A(i, j));
        for (int j = 0; j < 2; ++j) row.emplace_back(B(i, j) == 0.0 ? 0.0 : B(i, j));
        t.rows.push_back(std::move(row));
    }
    t.note = fmt::format("  2μ = 4m/(ρSc̄) = {}, det E = D = 1 + C_Lα̇/(2μ) = {}", number(m.two_mu), number(m.D));
    std::string out = section(t);

    Table e{"", {"", "V̂", "H", "γ", "α", "q", "δ_e", "F̂"}, {}, {}};
    auto line = [&](std::string label, std::initializer_list<Cell> cells) {
        Row row{std::move(label)};
        row.insert(row.end(), cells);
        e.rows.push_back(std::move(row));
    };
    line(tr("U (V̂ row)"), {m.U_V, m.U_H, m.U_gamma, m.U_alpha, m.U_q, m.U_delta, m.U_F});
    line(tr("Γ (γ row)"), {m.Gamma_V, m.Gamma_H, 0.0, m.Gamma_alpha, m.Gamma_q, m.Gamma_delta, m.Gamma_F});
    line(tr("Alpha (α row)"), {m.Alpha_V, m.Alpha_H, 0.0, m.Alpha_alpha, m.Alpha_q, m.Alpha_delta, m.Alpha_F});
    line(tr("M (q row)"), {m.M_V, m.M_H, 0.0, m.M_alpha, m.M_q, m.M_delta, m.M_F});
    e.note =
        tr("  units: U, Γ, Alpha rows 1/s per V̂, rad, δ_e and F̂, 1/(m s) per H, 1 per q; M row 1/s² per V̂, rad, "
           "δ_e and F̂, 1/(m s²) per H, 1/s per q");
    return out + section(e);
}

std::string quintic_text(const Quintic& q) {
    Table t{tr("Characteristic equation  s⁵ + c1 s⁴ + c2 s³ + c3 s² + c4 s + c5 = 0"), {}, {}, {}};
    const char* units[5] = {"1/s", "1/s²", "1/s³", "1/s⁴", "1/s⁵"};
    for (std::size_t i = 0; i < 5; ++i) t.rows.push_back(quantity(fmt::format("c{}", i + 1), q.c[i], units[i]));
    return section(t);
}

std::string full_text(const FullAnalysis& f) {
    std::string out = trim_extras_text(f);
    if (!f.ok()) {
        Table t{tr("Full longitudinal model"), {}, {}, {}};
        t.note = "  " + trf("NOT COMPUTED: {}", full_model_failure_text(f.linearization, true));
        return out + section(t);
    }
    const FullModel& m = *f.linearization.model;
    out += full_matrices_text(m) + quintic_text(f.characteristic) + section(modes_table(f.modes, neutral_height(m, f.characteristic)));

    Table c = comparison_header(tr("How good is the phugoid approximation? (relative errors against the full model)"));
    const FullComparison& r = f.comparison;
    c.rows.push_back(comparison_cells(tr("full model (5 states)"), r.full, true));
    c.rows.push_back(comparison_cells(tr("quasi-static"), r.quasi_static, false));
    c.rows.push_back(comparison_cells(tr("quasi-static, 1st order"), r.quasi_static_1, false));
    c.rows.push_back(comparison_cells(tr("CG model (notes)"), r.cg, false));
    c.rows.push_back(comparison_cells("Lanchester", r.lanchester, false));
    c.rows.push_back(comparison_cells("Phillips (2000, eq. 38)", r.phillips, false));
    c.note = "  " + trf("MIL-F-8785C 3.2.1.2 phugoid: {}; CG model: {}",
                        level_reason(f.flying_qualities, f.modes.phugoid), level_text(f.cg_flying_qualities.level));
    if (f.quasi_static)
        c.note += "\n  " + trf("quasi-static: D_qs = {}, Δα_qs = {} ΔV/V_e + {} ΔH [rad]", number(f.quasi_static->D_qs),
                               number(f.quasi_static->k_V), number(f.quasi_static->k_H_per_m));
    c.note += fmt::format("\n  Phillips: R_s = {}, R_D = {}, R_P = {}", number(f.phillips.R_s), number(f.phillips.R_D),
                          number(f.phillips.R_P));
    return out + section(c);
}

// The matrix A of a 4-state form, x = (du, dw, q, dtheta), and a note; with `elevator_column`, or
// when `B` holds one, B's elevator column (a dash in each row without B).
std::string four_state_matrix_table(std::string title, const Eigen::Matrix4d& A,
                                    const std::optional<Eigen::Vector4d>& B, std::string note = {},
                                    bool elevator_column = false) {
    Table t{std::move(title), {"", "Δu [m/s]", "Δw [m/s]", "q [rad/s]", "Δθ [rad]"}, {}, {}};
    if (B || elevator_column) t.header.emplace_back("δ_e [rad]");
    const char* rows[4] = {"dΔu/dt [m/s²]", "dΔw/dt [m/s²]", "dq/dt [rad/s²]", "dΔθ/dt [rad/s]"};
    for (int i = 0; i < 4; ++i) {
        Row row{std::string(rows[i])};
        for (int j = 0; j < 4; ++j) row.emplace_back(A(i, j) == 0.0 ? 0.0 : A(i, j));
        if (B) row.emplace_back((*B)(i) == 0.0 ? 0.0 : (*B)(i));
        else if (elevator_column) row.emplace_back(std::string("—"));
        t.rows.push_back(std::move(row));
    }
    t.note = std::move(note);
    return section(t);
}

Table characteristic_table(const std::array<double, 4>& c) {
    Table ce{tr("Characteristic equation  s⁴ + c1 s³ + c2 s² + c3 s + c4 = 0"), {}, {}, {}};
    const char* units[4] = {"1/s", "1/s²", "1/s³", "1/s⁴"};
    for (std::size_t i = 0; i < 4; ++i) ce.rows.push_back(quantity(fmt::format("c{}", i + 1), c[i], units[i]));
    return ce;
}

// The phugoid of a 4-state form (its row `model`) against its reductions, Lanchester's and, where
// the form has it, Phillips's.
Table four_state_comparison_table(std::string model, const FourStateComparison& r, bool phillips) {
    Table c =
        comparison_header(tr("How good is the phugoid approximation? (relative errors against the 4-state model)"));
    c.rows.push_back(comparison_cells(std::move(model), r.full, true));
    c.rows.push_back(comparison_cells(tr("quasi-static"), r.quasi_static, false));
    c.rows.push_back(comparison_cells(tr("quasi-static, 1st order"), r.quasi_static_1, false));
    c.rows.push_back(comparison_cells("Lanchester", r.lanchester, false));
    if (phillips) c.rows.push_back(comparison_cells("Phillips (2000, eq. 38)", r.phillips, false));
    return c;
}

std::string etkin_text(const EtkinAnalysis& e) {
    if (!e.ok()) {
        Table t{tr("Stability-axis model (Etkin & Reid)"), {}, {}, {}};
        t.note = "  " + trf("NOT COMPUTED: {}", etkin_failure_text(e, true));
        return section(t);
    }
    const EtkinDimensional& d = e.dimensional;
    Table dt{tr("Dimensional derivatives (Etkin & Reid Table 4.4; SI)"), {}, {}, {}};
    dt.rows.push_back(quantity("C_W = mg/(½ρu₀²S)", d.C_W, ""));
    dt.rows.push_back(quantity("μ = 2m/(ρSc̄)", d.mu, ""));
    dt.rows.push_back(quantity("X_u", d.X_u, "kg/s"));
    dt.rows.push_back(quantity("X_w", d.X_w, "kg/s"));
    dt.rows.push_back(quantity("Z_u", d.Z_u, "kg/s"));
    dt.rows.push_back(quantity("Z_w", d.Z_w, "kg/s"));
    dt.rows.push_back(quantity("Z_q", d.Z_q, "kg m/s"));
    dt.rows.push_back(quantity("Z_ẇ", d.Z_wdot, "kg"));
    dt.rows.push_back(quantity("M_u", d.M_u, "kg m/s"));
    dt.rows.push_back(quantity("M_w", d.M_w, "kg m/s"));
    dt.rows.push_back(quantity("M_q", d.M_q, "kg m²/s"));
    dt.rows.push_back(quantity("M_ẇ", d.M_wdot, "kg m"));
    std::string out = section(dt);

    out += four_state_matrix_table(tr("Stability-axis model  dx/dt = A x,  x = (Δu, Δw, q, Δθ)"), e.A, std::nullopt);
    out += section(characteristic_table(e.characteristic)) + section(modes_table(e.modes));
    Table c = four_state_comparison_table(tr("stability-axis model (4 states)"), e.comparison, true);
    c.note = "  " + trf("MIL-F-8785C 3.2.1.2 phugoid: {}", level_reason(e.flying_qualities, e.modes.phugoid));
    c.note += fmt::format("\n  Phillips: R_s = {}, R_D = {}, R_P = {}", number(e.phillips.R_s), number(e.phillips.R_D),
                          number(e.phillips.R_P));
    out += to_text(c, table_digits());
    return out;
}

std::string dimensional_text(const DimensionalAnalysis& d) {
    if (!d.ok()) {
        Table t{tr("Dimensional-derivative model"), {}, {}, {}};
        t.note = "  " + std::string(tr("NOT COMPUTED: 1 - Z_wdot = 0 (singular descriptor)"));
        return section(t);
    }
    std::string out = four_state_matrix_table(
        d.body_axes ? tr("Dimensional-derivative model (body axes)  dx/dt = A x + B δ_e,  x = (Δu, Δw, q, Δθ)")
                    : tr("Dimensional-derivative model (stability axes)  dx/dt = A x + B δ_e,  x = (Δu, Δw, q, Δθ)"),
        d.A, d.has_elevator ? std::optional<Eigen::Vector4d>(d.B) : std::optional<Eigen::Vector4d>(),
        fmt::format("  U0 = {} m/s, W0 = {} m/s, V = {} m/s, θ0 = {} deg", number(d.U0_mps), number(d.W0_mps),
                    number(d.V_mps), number(d.theta0_rad * constants::rad_deg)),
        true);
    out += section(characteristic_table(d.characteristic)) + section(modes_table(d.modes));
    Table c = four_state_comparison_table(tr("dimensional-derivative model (4 states)"), d.comparison, false);
    c.note = "  " + std::string(tr("CG model and Phillips: need the drag polar and the mass data, which dimensional "
                                   "derivatives do not carry"));
    c.note += "\n  " + trf("MIL-F-8785C 3.2.1.2 phugoid: {}", level_reason(d.flying_qualities, d.modes.phugoid));
    return out + section(c);
}

// The divergent real root of a statically unstable airplane (the largest real root > 0).
std::optional<double> divergent_root(std::span<const Complex> roots) {
    std::optional<double> s;
    for (const Complex& r : roots)
        if (r.imag() == 0.0 && r.real() > 0.0 && (!s || r.real() > *s)) s = r.real();
    return s;
}

json eigenvalues_json(std::span<const Complex> roots) {
    json out = json::array();
    for (const Complex& r : roots) out.push_back({r.real(), r.imag()});
    return out;
}

// Each eigenvalue's time, in the order of "eigenvalues": a real mode's two roots', a pair's twice.
json root_times(const Mode& m, const std::array<std::optional<double>, 2>& real_roots, const std::optional<double>& pair) {
    if (m.kind == ModeKind::oscillatory) return json::array({value(pair), value(pair)});
    return json::array({value(real_roots[0]), value(real_roots[1])});
}

json mode_json(const Mode& m) {
    return {{"kind", m.kind == ModeKind::oscillatory ? "oscillatory" : "real"},
            {"eigenvalues", eigenvalues_json(m.eigenvalues)},
            {"natural_frequency_rad_s", value(m.natural_frequency_rad_s)},
            {"damping_ratio", value(m.damping_ratio)},
            {"period_s", value(m.period_s)},
            {"time_to_half_s", value(m.time_to_half_s)},
            {"time_to_double_s", value(m.time_to_double_s)},
            {"cycles_to_half", value(m.cycles_to_half)},
            {"root_time_to_half_s", root_times(m, m.root_time_to_half_s, m.time_to_half_s)},
            {"root_time_to_double_s", root_times(m, m.root_time_to_double_s, m.time_to_double_s)}};
}

json height_json(const HeightMode& h) {
    return {{"eigenvalue", h.eigenvalue},
            {"time_to_half_s", value(h.time_to_half_s)},
            {"time_to_double_s", value(h.time_to_double_s)},
            {"neutral", h.neutral}};
}

json modes_json(const FullModes& m) {
    return {{"short_period", mode_json(m.short_period)},
            {"phugoid", mode_json(m.phugoid)},
            {"height", m.height ? height_json(*m.height) : json(nullptr)},
            {"mode_separation", m.mode_separation},
            {"conventional", m.conventional}};
}

json cubic_json(const CubicPhugoid& c) {
    return {{"A", matrix_json(c.A)},
            {"A1", c.characteristic.A1},
            {"A2", c.characteristic.A2},
            {"A3", c.characteristic.A3},
            {"phugoid", mode_json(c.phugoid)},
            {"height", height_json(c.height)}};
}

json row_json(const std::optional<ComparisonRow>& row) {
    if (!row) return nullptr;
    const ComparisonRow& r = *row;
    return {{"natural_frequency_rad_s", value(r.natural_frequency_rad_s)},
            {"damping_ratio", value(r.damping_ratio)},
            {"period_s", value(r.period_s)},
            {"s1", value(r.s1)},
            {"rel_error_natural_frequency", value(r.rel_error_natural_frequency)},
            {"rel_error_damping_ratio", value(r.rel_error_damping_ratio)},
            {"rel_error_period", value(r.rel_error_period)},
            {"rel_error_s1", value(r.rel_error_s1)}};
}

json level_json(const FlyingQualitiesLevel level) {
    switch (level) {
        case FlyingQualitiesLevel::level_1: return 1;
        case FlyingQualitiesLevel::level_2: return 2;
        case FlyingQualitiesLevel::level_3: return 3;
        case FlyingQualitiesLevel::below_level_3: break;
    }
    return "below level 3";
}

json fq_json(const PhugoidFlyingQualities& fq) {
    return {{"level", level_json(fq.level)}, {"time_to_double_s", value(fq.time_to_double_s)}};
}

json phillips_json(const Phillips& p) { return {{"R_s", p.R_s}, {"R_D", p.R_D}, {"R_P", p.R_P}}; }

json full_model_json(const FullAnalysis& f) {
    const FullModel& m = *f.linearization.model;
    json entries = {{"U_V", m.U_V},         {"U_H", m.U_H},         {"U_gamma", m.U_gamma},   {"U_alpha", m.U_alpha},
                    {"U_q", m.U_q},         {"U_delta", m.U_delta}, {"U_F", m.U_F},           {"Gamma_V", m.Gamma_V},
                    {"Gamma_H", m.Gamma_H}, {"Gamma_alpha", m.Gamma_alpha}, {"Gamma_q", m.Gamma_q},
                    {"Gamma_delta", m.Gamma_delta}, {"Gamma_F", m.Gamma_F}, {"Alpha_V", m.Alpha_V},
                    {"Alpha_H", m.Alpha_H}, {"Alpha_alpha", m.Alpha_alpha}, {"Alpha_q", m.Alpha_q},
                    {"Alpha_delta", m.Alpha_delta}, {"Alpha_F", m.Alpha_F}, {"M_V", m.M_V},
                    {"M_H", m.M_H},         {"M_alpha", m.M_alpha}, {"M_q", m.M_q},           {"M_delta", m.M_delta},
                    {"M_F", m.M_F}};
    json primed = {{"Gamma_prime_V", m.Gamma_p_V},
                   {"Gamma_prime_H", m.Gamma_p_H},
                   {"Gamma_prime_alpha", m.Gamma_p_alpha},
                   {"Gamma_prime_q", m.Gamma_p_q},
                   {"Gamma_prime_alphadot", m.Gamma_p_alpha_dot},
                   {"Gamma_prime_delta", m.Gamma_p_delta},
                   {"Gamma_prime_F", m.Gamma_p_F},
                   {"M_prime_V", m.M_p_V},
                   {"M_prime_H", m.M_p_H},
                   {"M_prime_alpha", m.M_p_alpha},
                   {"M_prime_q", m.M_p_q},
                   {"M_prime_alphadot", m.M_p_alpha_dot},
                   {"M_prime_delta", m.M_p_delta}};
    for (auto& [k, v] : entries.items())
        if (v.get<double>() == 0.0) v = 0.0;
    for (auto& [k, v] : primed.items())
        if (v.get<double>() == 0.0) v = 0.0;
    json c = json::array();
    for (double x : f.characteristic.c) c.push_back(x == 0.0 ? 0.0 : x);
    return {{"states", {"V_hat", "H_m", "gamma_rad", "alpha_rad", "q_rad_s"}},
            {"controls", {"delta_e_rad", "F_hat"}},
            {"two_mu", m.two_mu},
            {"D", m.D},
            {"entries", entries},
            {"descriptor", {{"E", matrix_json(m.E())}, {"A_prime", matrix_json(m.A_prime())},
                            {"B_prime", matrix_json(m.B_prime())}, {"entries", primed}}},
            {"A", matrix_json(m.A())},
            {"B", matrix_json(m.B())},
            {"characteristic", c},
            {"eigenvalues", eigenvalues_json(f.eigenvalues)},
            {"modes", modes_json(f.modes)}};
}

void add_full_json(json& j, const FullAnalysis& f) {
    if (j["atmosphere"].is_object()) j["atmosphere"]["a_H_per_m"] = f.trim.a_H_per_m;
    if (j["trim"].is_object()) {
        j["trim"]["delta_e_deg"] = f.trim.delta_e_rad ? json(*f.trim.delta_e_rad * constants::rad_deg) : json(nullptr);
        j["trim"]["static_margin"] = f.trim.static_margin;
    }
    if (!f.ok()) {
        j["full_model"] = {{"status", f.linearization.status == FullModelStatus::singular_descriptor ? "singular_descriptor" : "not_finite"},
                           {"message", full_model_failure_text(f.linearization, false)}};
        for (const char* k : {"quasi_static", "quasi_static_1", "cg_model", "comparison", "phillips", "flying_qualities"})
            j[k] = nullptr;
        return;
    }
    j["full_model"] = full_model_json(f);
    if (f.quasi_static) {
        const QuasiStatic& q = *f.quasi_static;
        json qs = cubic_json(q.model);
        qs["D_qs"] = q.D_qs;
        qs["k_V"] = q.k_V;
        qs["k_H_per_m"] = q.k_H_per_m;
        j["quasi_static"] = qs;
    } else {
        j["quasi_static"] = nullptr;
    }
    j["quasi_static_1"] = f.quasi_static_1 ? cubic_json(*f.quasi_static_1) : json(nullptr);
    json cg = cubic_json(f.cg);
    const auto B = f.cg_linear.B();
    cg["B"] = B ? matrix_json(*B) : json(nullptr);
    j["cg_model"] = cg;
    const FullComparison& r = f.comparison;
    j["comparison"] = {{"full", row_json(r.full)},
                       {"quasi_static", row_json(r.quasi_static)},
                       {"quasi_static_1", row_json(r.quasi_static_1)},
                       {"cg", row_json(r.cg)},
                       {"lanchester", row_json(r.lanchester)},
                       {"phillips", row_json(r.phillips)}};
    j["phillips"] = phillips_json(f.phillips);
    j["flying_qualities"] = {{"phugoid", fq_json(f.flying_qualities)}, {"cg_phugoid", fq_json(f.cg_flying_qualities)}};
}

json etkin_reduced_json(const std::optional<EtkinReduced>& r) {
    if (!r) return nullptr;
    return {{"A", matrix_json(r->A)}, {"characteristic", {r->characteristic[0], r->characteristic[1]}},
            {"phugoid", mode_json(r->phugoid)}};
}

// What the JSON of every 4-state form has beside its model: the reductions, the comparison (no CG
// row; Phillips's where the form has it, `phillips` not null) and the phugoid's level.
void add_four_state_comparison_json(json& j, const std::optional<EtkinReduced>& quasi_static,
                                    const std::optional<EtkinReduced>& quasi_static_1, const FourStateComparison& c,
                                    const Phillips* phillips, const PhugoidFlyingQualities& fq) {
    j["quasi_static"] = etkin_reduced_json(quasi_static);
    j["quasi_static_1"] = etkin_reduced_json(quasi_static_1);
    j["comparison"] = {{"full", row_json(c.full)},
                       {"quasi_static", row_json(c.quasi_static)},
                       {"quasi_static_1", row_json(c.quasi_static_1)},
                       {"cg", nullptr},
                       {"lanchester", row_json(c.lanchester)},
                       {"phillips", phillips ? row_json(c.phillips) : json(nullptr)}};
    j["phillips"] = phillips ? phillips_json(*phillips) : json(nullptr);
    j["flying_qualities"] = {{"phugoid", fq_json(fq)}, {"cg_phugoid", nullptr}};
}

void add_etkin_json(json& j, const EtkinAnalysis& e) {
    if (!e.ok()) {
        j["stability_model"] = {{"status", "singular_descriptor"}, {"message", etkin_failure_text(e, false)}};
        for (const char* k : {"quasi_static", "quasi_static_1", "comparison", "phillips", "flying_qualities"}) j[k] = nullptr;
        return;
    }
    const EtkinDimensional& d = e.dimensional;
    json c = json::array();
    for (double x : e.characteristic) c.push_back(x);
    j["stability_model"] = {{"states", {"u_mps", "w_mps", "q_rad_s", "theta_rad"}},
                            {"A", matrix_json(e.A)},
                            {"A_alpha", matrix_json(e.A_alpha)},
                            {"dimensional", {{"C_W", d.C_W}, {"X_u", d.X_u}, {"X_w", d.X_w}, {"Z_u", d.Z_u},
                                             {"Z_w", d.Z_w}, {"Z_q", d.Z_q}, {"Z_wdot", d.Z_wdot}, {"M_u", d.M_u},
                                             {"M_w", d.M_w}, {"M_q", d.M_q}, {"M_wdot", d.M_wdot}, {"mu", d.mu}}},
                            {"characteristic", c},
                            {"eigenvalues", eigenvalues_json(e.eigenvalues)},
                            {"modes", modes_json(e.modes)}};
    add_four_state_comparison_json(j, e.quasi_static, e.quasi_static_1, e.comparison, &e.phillips, e.flying_qualities);
}

void add_dimensional_json(json& j, const DimensionalAnalysis& d) {
    if (!d.ok()) {
        j["dimensional_model"] = {{"status", "singular_descriptor"},
                                  {"message", "1 - Z_wdot = 0: the descriptor matrix E is singular"}};
        for (const char* k : {"quasi_static", "quasi_static_1", "comparison", "phillips", "flying_qualities"}) j[k] = nullptr;
        return;
    }
    json c = json::array();
    for (double x : d.characteristic) c.push_back(x);
    const auto column = [](const Eigen::Vector4d& v) {
        json rows = json::array();
        for (int i = 0; i < 4; ++i) rows.push_back(json::array({v[i]}));
        return rows;
    };
    j["dimensional_model"] = {{"axes", d.body_axes ? "body" : "stability"},
                              {"states", {"u_mps", "w_mps", "q_rad_s", "theta_rad"}},
                              {"controls", d.has_elevator ? json::array({"delta_e_rad"}) : json::array()},
                              {"U0_mps", d.U0_mps},
                              {"W0_mps", d.W0_mps},
                              {"V_mps", d.V_mps},
                              {"theta0_rad", d.theta0_rad},
                              {"E", matrix_json(d.E)},
                              {"A_prime", matrix_json(d.A_prime)},
                              {"B_prime", d.has_elevator ? column(d.B_prime) : json(nullptr)},
                              {"A", matrix_json(d.A)},
                              {"B", d.has_elevator ? column(d.B) : json(nullptr)},
                              {"characteristic", c},
                              {"eigenvalues", eigenvalues_json(d.eigenvalues)},
                              {"modes", modes_json(d.modes)}};
    add_four_state_comparison_json(j, d.quasi_static, d.quasi_static_1, d.comparison, nullptr, d.flying_qualities);
}

}  // namespace

std::string level_text(FlyingQualitiesLevel level) {
    switch (level) {
        case FlyingQualitiesLevel::level_1: return tr("Level 1");
        case FlyingQualitiesLevel::level_2: return tr("Level 2");
        case FlyingQualitiesLevel::level_3: return tr("Level 3");
        case FlyingQualitiesLevel::below_level_3: break;
    }
    return tr("below Level 3");
}

std::string full_model_text(const Analysis& an) {
    std::string out;
    if (an.full) out = full_text(*an.full);
    else if (an.etkin) out = etkin_text(*an.etkin);
    else if (an.dimensional) out = dimensional_text(*an.dimensional);
    if (an.flying_qualities) out += (an.etkin ? "\n\n" : "\n") + flying_qualities_text(*an.flying_qualities);
    return out;
}

void add_full_model_json(json& j, const Analysis& an) {
    if (an.full) add_full_json(j, *an.full);
    else if (an.etkin) add_etkin_json(j, *an.etkin);
    else if (an.dimensional) add_dimensional_json(j, *an.dimensional);
    if (an.flying_qualities) {
        const Mode* cg = an.full && an.full->ok() ? &an.full->cg.phugoid : nullptr;
        j["flying_qualities"] = flying_qualities_json(*an.flying_qualities, cg);
    }
}

std::vector<std::string> analysis_warnings(const Case& c, const Analysis& an) {
    std::vector<std::string> out;
    std::optional<double> Cm_alpha, s;
    if (an.full && an.full->ok() && c.aircraft && c.aircraft->pitch) {
        Cm_alpha = c.aircraft->pitch->Cm_alpha;
        s = divergent_root(an.full->eigenvalues);
    } else if (an.etkin && an.etkin->ok() && c.stability_derivatives) {
        Cm_alpha = c.stability_derivatives->Cm_alpha;
        s = divergent_root(an.etkin->eigenvalues);
    }
    if (Cm_alpha && *Cm_alpha > 0.0) {
        out.push_back(fmt::format("statically unstable: C_malpha = {} > 0; {}", number(*Cm_alpha),
                                  s ? fmt::format("the divergent root s = {} 1/s is reported", number(*s))
                                    : std::string("no divergent real root")));
    }
    return out;
}

}  // namespace phugoid::io
