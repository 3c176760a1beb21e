#include "io/render_damp.hpp"

#include <cmath>
#include <array>

#include <fmt/format.h>

#include "io/i18n.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {

std::vector<RootDamping> damp(const Roots& roots) {
    const std::array<std::complex<double>, 3> s = roots.eigenvalues();
    return root_damping(s);
}

std::string damp_text(const Analysis& an) {
    Table t{tr("Roots one by one (as damp() in MATLAB and python-control)"),
            {"", tr("root s [1/s]"), "ω_n = |s| [rad/s]", "ζ = −Re s/|s|", "τ = −1/Re s [s]", tr("period [s]"),
             tr("time to half [s]"), tr("time to double [s]")},
            {},
            {}};
    const bool osc = an.roots.kind == RootsKind::oscillatory;
    const char* labels[] = {tr("s1 (aperiodic)"), osc ? tr("a + ib (phugoid)") : "s2",
                            osc ? tr("a − ib (phugoid)") : "s3"};
    const std::vector<RootDamping> roots = damp(an.roots);
    for (std::size_t i = 0; i < roots.size(); ++i) {
        const RootDamping& d = roots[i];
        const int digits = table_digits();
        const std::string s = d.s.imag() == 0.0 ? format_significant(d.s.real(), digits)
                                                : fmt::format("{} {} {}i", format_significant(d.s.real(), digits),
                                                              d.s.imag() < 0.0 ? "−" : "+",
                                                              format_significant(std::abs(d.s.imag()), digits));
        t.rows.push_back({std::string(labels[i]), s, d.natural_frequency_rad_s, cell(d.damping_ratio),
                          cell(d.time_constant_s), cell(d.period_s), cell(d.time_to_half_s), cell(d.time_to_double_s)});
    }
    t.note = tr("  ζ = −sign(s) for a real root; τ < 0 and a time to double for a growing one");
    return to_text(t, table_digits()) + '\n';
}

nlohmann::json damp_json(const Analysis& an) {
    const auto value = [](const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
    nlohmann::json out = nlohmann::json::array();
    for (const RootDamping& d : damp(an.roots))
        out.push_back({{"re", d.s.real()},
                       {"im", d.s.imag()},
                       {"natural_frequency_rad_s", d.natural_frequency_rad_s},
                       {"damping_ratio", value(d.damping_ratio)},
                       {"time_constant_s", value(d.time_constant_s)},
                       {"period_s", value(d.period_s)},
                       {"time_to_half_s", value(d.time_to_half_s)},
                       {"time_to_double_s", value(d.time_to_double_s)}});
    return out;
}

}  // namespace phugoid::io
