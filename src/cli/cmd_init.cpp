#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <string_view>

#include "cli/commands.hpp"
#include "io/atomic_file.hpp"
#include "io/case_schema.hpp"
#include "io/input_error.hpp"
#include "io/units.hpp"

namespace phugoid::cli {
namespace {

// The notes' Mirage III at sea level, 200 m/s (Application 1, configs/mirage-iii.yaml): the values
// the template gives. Keys not here are written commented out, with their default.
const std::map<std::string, std::string, std::less<>> mirage_values{
    {"name", "Mirage III"},
    {"aircraft.mass", "7400 kg"},
    {"aircraft.wing_area", "36 m^2"},
    {"aircraft.thrust_angle", "0 deg"},
    {"aircraft.CL0", "0"},
    {"aircraft.CL_alpha", "0.03846153846153846 /deg"},
    {"aircraft.CD0", "0.015"},
    {"aircraft.k", "0.4"},
    {"aircraft.alpha_max", "26 deg"},
    {"aircraft.engine", "subsonic_jet"},
    {"condition.altitude", "0 m"},
    {"condition.speed", "200 m/s"},
    {"condition.atmosphere", "isa"},
    {"perturbations[].dV", "2 m/s"},
    {"perturbations[].dH", "0 m"},
    {"perturbations[].gamma", "0 deg"},
};

// Values shown commented out where a key has no default: the alternatives to the Mirage's keys, and
// the notes' Airbus linear model (§10.3, configs/airbus-linear.yaml).
const std::map<std::string, std::string, std::less<>> alternative_values{
    {"condition.mach", "0.6"},
    {"aircraft.engine.n_V", "0"},
    {"aircraft.engine.n_rho", "1"},
    {"linear_model.speed", "200 m/s"},
    {"linear_model.U_V", "-5.88707e-3"},
    {"linear_model.U_H", "0"},
    {"linear_model.U_gamma", "-4.90333e-2"},
    {"linear_model.Gamma_V", "9.74698e-2"},
    {"linear_model.Gamma_H", "-5.90646e-6"},
};

// The value to show for a key the Mirage does not give: an alternative, else its default.
std::string shown_value(const io::KeyDoc& k) {
    const auto it = alternative_values.find(k.path);
    if (it != alternative_values.end()) return it->second;
    return k.default_text == "none" ? std::string() : std::string(k.default_text);
}

// "m, the airplane's mass (mass, SI kg; required)"
std::string key_comment(const io::KeyDoc& k) {
    std::string kind(k.kind);
    if (k.dimension && !io::si_unit(*k.dimension).empty()) kind += fmt::format(", SI {}", io::si_unit(*k.dimension));
    const std::string presence = k.required == "yes"        ? "required"
                                 : k.required != "no"       ? fmt::format("required: {}", k.required)
                                 : k.default_text == "none" ? "optional, no default"
                                                            : fmt::format("default {}", k.default_text);
    return fmt::format("{} ({}; {})", k.meaning, kind, presence);
}

// One key's line: "  mass: 7400 kg   # meaning (...)", commented out when it takes its default.
std::string key_line(std::string_view indent, std::string_view key, const std::string& value, bool commented,
                     const io::KeyDoc& doc) {
    const std::string code = fmt::format("{}{}{}: {}", indent, commented ? "# " : "", key, value);
    return fmt::format("{:<44} # {}\n", code, key_comment(doc));
}

std::string template_text() {
    std::string text =
        "# A phugoid case: the Mirage III of the course notes' Application 1 (sec. 10.2), at sea level and\n"
        "# 200 m/s, with every key of a case file. A commented-out key takes its default. A quantity is a\n"
        "# bare number in SI units or \"<number> <unit>\" (phugoid units lists the units; phugoid keys the\n"
        "# keys). Run it with: phugoid analyze FILE\n";
    std::string section;
    for (const io::KeyDoc& k : io::key_docs()) {
        const std::size_t dot = k.path.find('.');
        const std::string head = dot == std::string::npos ? std::string() : k.path.substr(0, dot);
        const std::string key = dot == std::string::npos ? k.path : k.path.substr(k.path.rfind('.') + 1);
        const bool derivatives = head == "stability_derivatives";
        const bool dimensional = head == io::keys::dimensional_derivatives;
        const bool fq = head == io::keys::flying_qualities;
        const bool linear = head == io::keys::linear_model || derivatives || dimensional || fq;
        if (head != section) {
            section = head;
            if (derivatives) {
                text +=
                    "# Or, instead of all the above, Etkin & Reid's nondimensional stability derivatives (the full\n"
                    "# model's 4-state form; condition.gravity is the only other key it takes):\n"
                    "# stability_derivatives:\n";
            } else if (dimensional) {
                text +=
                    "# Or NASA CR-2144's dimensional derivatives per unit mass and pitch inertia (a 4-state model;\n"
                    "# condition.gravity is the only other key it takes):\n"
                    "# dimensional_derivatives:\n";
            } else if (fq) {
                text +=
                    "# The MIL-F-8785C Flight Phase Category and airplane Class of the flying-qualities levels:\n"
                    "# flying_qualities:\n";
            } else if (linear) {
                text +=
                    "# Instead of aircraft and condition, a case may give its linear model (the A matrix) directly:\n"
                    "# linear_model:\n";
            } else if (head == "perturbations[]") {
                text +=
                    "perturbations:                               # initial conditions of the free response (a list)\n"
                    "  -\n";
            } else {
                text += head + ":\n";
            }
        }
        const auto value = mirage_values.find(k.path);
        if (linear) {
            text += key_line("#   ", key, shown_value(k), false, k);
        } else if (k.path.rfind("aircraft.engine.", 0) == 0) {
            text += key_line("  #   ", key, shown_value(k), false, k);
        } else if (value != mirage_values.end()) {
            const std::string indent = head.empty() ? "" : head == "perturbations[]" ? "    " : "  ";
            text += key_line(indent, key, value->second, false, k);
            if (k.path == "aircraft.engine")
                text += "  # engine:                                   # or the exponents:\n";
        } else {
            const std::string indent = head == "perturbations[]" ? "    " : "  ";
            text += key_line(indent, key, shown_value(k), true, k);
        }
    }
    return text;
}

}  // namespace

void setup_init(CLI::App& cmd, InitOptions& o) {
    cmd.add_option("FILE", o.path, "the case file to write (refused if it exists, unless --force)");
    cmd.add_flag("--force", o.force, "overwrite FILE if it exists");
    cmd.footer("Examples:\n  phugoid init my-case.yaml\n  phugoid analyze my-case.yaml");
}

int run_init(const InitOptions& o, Streams s) {
    const std::string text = template_text();
    if (o.path.empty()) {
        s.out << text;
        return exit_ok;
    }
    std::error_code ec;
    if (!o.force && std::filesystem::exists(o.path, ec)) {
        throw io::InputError({o.path, 0, 0}, "", "the file exists; give --force to overwrite it");
    }
    io::write_file_atomically(o.path, text);
    return exit_ok;
}

Command init_command() {
    return make_command<InitOptions>(
        "init",
        "Writes a template case: the notes' Mirage III with every key commented (meaning, unit, default), "
        "to standard output or to FILE.",
        setup_init, run_init);
}

}  // namespace phugoid::cli
