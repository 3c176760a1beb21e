#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

#include "cli/commands.hpp"
#include "io/number_format.hpp"
#include "io/units.hpp"

namespace phugoid::cli {
namespace {

// One row per spelling: its kind, the SI unit and the factor to it (value_si = value * factor), and
// its name in a sweep's KEY_UNIT column.
io::Table units_table() {
    io::Table t;
    t.header = {"unit", "kind", "si_unit", "factor", "listed", "column"};
    for (const io::Dimension d : io::dimensions()) {
        for (const io::UnitSpelling& u : io::unit_spellings()) {
            if (u.dimension != d) continue;
            t.rows.push_back({std::string(u.symbol), std::string(io::dimension_name(d)), std::string(io::si_unit(d)),
                              u.to_si, std::string(u.listed ? "yes" : "variant"), std::string(u.column)});
        }
    }
    return t;
}

nlohmann::json units_json() {
    nlohmann::json rows = nlohmann::json::array();
    for (const io::UnitSpelling& u : io::unit_spellings()) {
        rows.push_back({{"unit", u.symbol},
                        {"kind", io::dimension_name(u.dimension)},
                        {"si_unit", io::si_unit(u.dimension)},
                        {"factor", u.to_si},
                        {"listed", u.listed},
                        {"column", u.column}});
    }
    return rows;
}

// "length (SI m): m, km, ft; also M, FT", one line per kind.
std::string units_text() {
    std::string text = "A quantity is a bare number in SI units, or \"<number> <unit>\" (e.g. \"30000 ft\").\n";
    for (const io::Dimension d : io::dimensions()) {
        std::string listed;
        std::string variants;
        for (const io::UnitSpelling& u : io::unit_spellings()) {
            if (u.dimension != d) continue;
            std::string& to = u.listed ? listed : variants;
            to += (to.empty() ? "" : ", ") + std::string(u.symbol);
        }
        if (listed.empty()) continue;
        text += std::string(io::dimension_name(d)) + " (SI " + std::string(io::si_unit(d)) + "): " + listed;
        if (!variants.empty()) text += "; also " + variants;
        text += '\n';
    }
    text += "A dimensionless number takes no unit. 'phugoid units --format csv' gives each unit's factor to SI.\n";
    return text;
}

}  // namespace

void setup_units(CLI::App& cmd, UnitsOptions& o) {
    add_output_options(cmd, o.output);
    cmd.footer("Examples:\n  phugoid units\n  phugoid units --format csv");
}

int run_units(const UnitsOptions& o, Streams s) {
    OutputOptions output = o.output;
    if (output.format.empty() && output.path.empty()) output.format = "table";  // a listing to read, piped or not
    write_rendered({units_text, units_table, units_json}, 0, output, s);
    return exit_ok;
}

Command units_command() {
    return make_command<UnitsOptions>(
        "units",
        "Every unit a quantity accepts, by kind (a listing by default; CSV or JSON give each "
        "unit's factor to SI units, and its name in a sweep's KEY_UNIT column).",
        setup_units, run_units);
}

}  // namespace phugoid::cli
