#include "harness.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/import/avl.hpp"
#include "io/import/import_case.hpp"
#include "io/render.hpp"
#include "io/units.hpp"

namespace phugoid::fuzz {
namespace {

void check(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}

bool finite(double x) { return std::isfinite(x); }

// What the loader promises about a case it accepted (the ranges documented in the README).
void check_case(const Case& c) {
    check(int{c.linear_model.has_value()} + int{c.aircraft.has_value() && c.condition.has_value()} +
                  int{c.stability_derivatives.has_value()} + int{c.dimensional_derivatives.has_value()} ==
              1,
          "exactly one of linear_model, aircraft+condition, stability_derivatives and dimensional_derivatives");
    if (c.aircraft) {
        const Aircraft& a = *c.aircraft;
        check(finite(a.mass_kg) && a.mass_kg > 0.0, "mass > 0");
        check(finite(a.wing_area_m2) && a.wing_area_m2 > 0.0, "wing area > 0");
        check(finite(a.CL_alpha_per_rad) && a.CL_alpha_per_rad > 0.0, "CL_alpha > 0");
        check(finite(a.CD0) && a.CD0 >= 0.0 && finite(a.k) && a.k >= 0.0, "drag polar");
        check(finite(a.CL0) && std::abs(a.thrust_angle_rad) < 1.5707963267948966, "CL0, thrust angle");
        check(finite(a.engine.n_V) && finite(a.engine.n_rho), "engine exponents");
        const Condition& k = *c.condition;
        check(k.altitude_m >= -5000.0 && k.altitude_m <= 84852.0, "altitude in the ISA range");
        check(k.speed_mps.has_value() != k.mach.has_value(), "speed or mach");
        check(finite(k.gravity_mps2) && k.gravity_mps2 > 0.0 && finite(k.isa_offset_K), "gravity, offset");
    }
    for (const Perturbation& p : c.perturbations)
        check(finite(p.dH_m) && finite(p.gamma_rad) && finite(p.dV_hat.value_or(0.0)) && finite(p.dV_mps.value_or(0.0)),
              "finite perturbation");
}

// What analyze promises: a result or a status, and no NaN/infinity in what it reports as ok.
void check_analysis(const Analysis& an) {
    if (an.etkin) {  // Etkin & Reid's derivatives: no trim and no CG model, the 4-state model only
        if (an.etkin->ok())
            for (const auto& s : an.etkin->eigenvalues) check(finite(s.real()) && finite(s.imag()), "finite roots");
        (void)io::analysis_json(an).dump();
        return;
    }
    if (an.dimensional) {  // dimensional derivatives: the 4-state model only, as Etkin's form
        if (an.dimensional->ok())
            for (const auto& s : an.dimensional->eigenvalues) check(finite(s.real()) && finite(s.imag()), "finite roots");
        (void)io::analysis_json(an).dump();
        return;
    }
    if (!an.ok()) {
        check(io::status_text(an) != "ok", "a failed analysis has a reason");
        return;
    }
    check(finite(an.characteristic.A1) && finite(an.characteristic.A2) && finite(an.characteristic.A3) &&
              finite(an.roots.s1),
          "finite characteristic and s1");
    // Rendering must work for every analysis, whatever its numbers.
    (void)io::analysis_json(an).dump();
    (void)io::to_csv(io::summary_table({&an}));
    (void)io::to_csv(io::responses_table(an));
}

// A valid case that a fuzzed --set is applied to.
constexpr std::string_view base_yaml =
    "aircraft: {mass: 7400 kg, wing_area: 36 m^2, CL_alpha: 0.0384615 /deg, CD0: 0.015, k: 0.4, "
    "engine: subsonic_jet}\ncondition: {altitude: 0 m, speed: 200 m/s}\n";

void load_and_analyze(const std::string& text, const std::vector<io::Override>& overrides) {
    try {
        const Case c = io::load_case_from_strings({"fuzz.yaml"}, {text}, overrides);
        check_case(c);
        const Analysis an = analyze(c);
        check_analysis(an);
        (void)io::analysis_text(c, an);
    } catch (const io::InputError&) {
    }
}

// An AVL .st through the mapper and the writer: a written case loads, or is refused cleanly.
void import_st(const std::string& text) {
    io::import::ImportOptions options;
    options.length_unit_m = 1.0;
    const io::import::AvlSt st = io::import::read_avl_st("fuzz.st", text);
    const io::import::ImportedCase c = io::import::map_avl(st, nullptr, nullptr, options);
    const io::import::WrittenCase w = io::import::write_case(c, {}, true);
    try {
        (void)io::load_case_from_strings({"imported.yaml"}, {w.text});
    } catch (const io::InputError&) {
    }
}

// A VSPAERO .stab and a DATCOM output through their mappers (with the units and angle they need).
void import_other(const std::string& text, bool vspaero) {
    io::import::ImportOptions options;
    options.length_unit_m = 1.0;
    options.alpha_rad = 0.0523598775598298873;  // 3 deg
    const io::import::ImportedCase c =
        vspaero ? io::import::map_vspaero(io::import::read_vspaero_stab("fuzz.stab", text), options)
                : io::import::map_datcom(io::import::read_datcom_output("fuzz.dat", text),
                                         [] {
                                             io::import::ImportOptions d;
                                             d.alpha_rad = 0.0349065850398865915;  // 2 deg
                                             return d;
                                         }());
    const io::import::WrittenCase w = io::import::write_case(c, {}, true);
    try {
        (void)io::load_case_from_strings({"imported.yaml"}, {w.text});
    } catch (const io::InputError&) {
    }
}

// The import readers: the whole input as an AVL .st, then the rest after a format byte as the file
// that byte chooses (.st, .run, .mass, .stab, for006.dat).
void import_readers(const std::string& text) {
    for (int format = 0; format < 3; ++format) {  // the whole input as each of the three formats
        try {
            if (format == 0) import_st(text);
            else import_other(text, format == 1);
        } catch (const io::InputError&) {
        }
    }
    if (text.empty()) return;
    const std::string body = text.substr(1);
    try {
        switch (static_cast<unsigned char>(text[0]) % 5) {
            case 0: import_st(body); break;
            case 1: (void)io::import::read_avl_run("fuzz.run", body); break;
            case 2: (void)io::import::read_avl_mass("fuzz.mass", body); break;
            case 3: import_other(body, true); break;
            default: import_other(body, false); break;
        }
    } catch (const io::InputError&) {
    }
}

}  // namespace

void run_one_input(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);

    // The whole input as a case file.
    load_and_analyze(text, {});

    // Its first line as a quantity of every dimension, and as a --set over a valid case.
    const std::string first_line = text.substr(0, text.find('\n'));
    for (int d = 0; d <= static_cast<int>(io::Dimension::dimensionless); ++d) {
        const io::QuantityResult q = io::parse_quantity(first_line, static_cast<io::Dimension>(d));
        check(q.quantity.has_value() != !q.error.empty(), "a quantity or an error");
        if (q.quantity) check(finite(q.quantity->value_si), "finite quantity");
    }
    if (first_line.find('=') != std::string::npos) load_and_analyze(std::string(base_yaml), {{first_line}});

    import_readers(text);
}

}  // namespace phugoid::fuzz
