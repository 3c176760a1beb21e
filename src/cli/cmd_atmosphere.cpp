#include <cmath>
#include <cstdlib>
#include <string>
#include <ostream>
#include <tuple>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "io/input_error.hpp"
#include "io/render.hpp"
#include "io/units.hpp"

namespace phugoid::cli {
void setup_atmosphere(CLI::App& cmd, AtmosphereOptions& o) {
    cmd.add_option("--from", o.from, "first altitude (a length: \"0 m\", \"10000 ft\")")->capture_default_str();
    cmd.add_option("--to", o.to, "last altitude, included when on the grid (up to 84852 m)")->capture_default_str();
    cmd.add_option("--step", o.step, "altitude step (> 0)")->capture_default_str();
    cmd.add_option("--isa-offset", o.isa_offset,
                   "temperature deviation (\"15 K\"); the altitude is then a pressure altitude")
        ->capture_default_str();
    cmd.add_option("--precision", o.precision,
                   "significant digits of the table, CSV and TSV (default: 6 in a table, shortest round-trip in "
                   "CSV and TSV); not with JSON (exact)")
        ->transform(whole_number(1, 17, "significant digits"));
    add_output_options(cmd, o.output);
    add_decimal_comma_option(cmd, o.output);
    cmd.footer("Example:\n  phugoid atmosphere --from 0 --to \"40000 ft\" --step \"5000 ft\" --format csv");
}

namespace {

// The grid in the length unit the options were given in, when it is not the metre (--step's unit,
// else --to's when --step is a bare number, else --from's): "--to \"40000 ft\" --step \"5000 ft\""
// is the grid 0, 5000, ... ft.
io::AltitudeGrid altitude_grid(const AtmosphereOptions& o, double from, double to, double step) {
    const io::UnitSpelling* unit = nullptr;
    for (const std::string* text : {&o.step, &o.to, &o.from}) {
        const io::QuantityResult q = io::parse_quantity(*text, io::Dimension::length);
        if (!q.quantity || q.quantity->unit.empty()) continue;  // a bare number: the next option says
        for (const io::UnitSpelling& u : io::unit_spellings())
            if (u.symbol == q.quantity->unit && u.column != "m") unit = &u;
        break;
    }
    if (unit == nullptr) return {from, to, step, 1.0, {}};
    // A value given in the unit is the number as written (5000, not 5000 * 0.3048 / 0.3048); any
    // other, such as a bare 0, is converted.
    auto in_unit = [&](const std::string& text, double si) {
        const io::QuantityResult q = io::parse_quantity(text, io::Dimension::length);
        if (q.quantity && io::unit_column_name(q.quantity->unit) == unit->column) {
            const double written = std::strtod(text.c_str(), nullptr);
            if (written * unit->to_si == si) return written;
        }
        return si / unit->to_si;
    };
    return {in_unit(o.from, from), in_unit(o.to, to), in_unit(o.step, step), unit->to_si, std::string(unit->column)};
}

}  // namespace

int run_atmosphere(const AtmosphereOptions& o, Streams s) {
    const double from = option_quantity("--from", o.from, io::Dimension::length);
    const double to = option_quantity("--to", o.to, io::Dimension::length);
    const double step = option_quantity("--step", o.step, io::Dimension::length);
    const double offset = option_quantity("--isa-offset", o.isa_offset, io::Dimension::temperature);
    // Each message names the option, what it takes and the text given, as CLI11's checks do (cli/option_checks).
    for (const auto& [name, h, text] : {std::tuple{"--from", from, &o.from}, std::tuple{"--to", to, &o.to}})
        if (!isa_altitude_in_range(h))
            throw io::InputError(
                {name, 0, 0}, "",
                fmt::format("expected an altitude from {:g} m to {:g} m geopotential (the ISA's range, 86 km "
                            "geometric), got {}",
                            constants::isa_bottom_m, constants::isa_top_m, io::in_quotes(*text)));
    if (!(step > 0.0))
        throw io::InputError({"--step", 0, 0}, "",
                             fmt::format("expected a length > 0 such as \"1000 m\", got {}", io::in_quotes(o.step)));
    if (!(to >= from))
        throw io::InputError({"--to", 0, 0}, "",
                             fmt::format("expected an altitude at or above --from {}, got {}", io::in_quotes(o.from),
                                         io::in_quotes(o.to)));
    if ((to - from) / step > 1e6)
        throw io::InputError({"--step", 0, 0}, "",
                             fmt::format("expected at most a million altitudes from --from to --to, got {:.3g} with "
                                         "--step {}",
                                         (to - from) / step, io::in_quotes(o.step)));
    if (!isa_offset_in_range(offset))
        throw io::InputError({"--isa-offset", 0, 0}, "",
                             fmt::format("expected a temperature difference within ±{:g} K, got {}",
                                         constants::isa_offset_max_K, io::in_quotes(o.isa_offset)));

    const io::Table t = io::atmosphere_table(altitude_grid(o, from, to, step), offset);
    std::string text;
    const Format format = resolve_format(o.output, s.stdout_is_terminal);
    check_csv_only_options(format, o.precision, o.output);
    switch (format) {
        case Format::table: text = io::to_text(t, o.precision > 0 ? o.precision : 6); break;
        case Format::csv:
        case Format::tsv: {
            io::CsvOptions csv;
            if (o.precision > 0) csv.precision = o.precision;
            csv.decimal_comma = o.output.decimal_comma;
            csv.tab = format == Format::tsv;
            text = io::to_csv(t, csv);
            break;
        }
        case Format::json: {
            nlohmann::json rows = nlohmann::json::array();
            for (const auto& row : t.rows) {
                nlohmann::json r;
                for (std::size_t j = 0; j < t.header.size(); ++j) r[t.header[j]] = std::get<double>(row[j]);
                rows.push_back(r);
            }
            text = rows.dump(2) + '\n';
            break;
        }
    }
    write_output(text, o.output, s.out);
    return exit_ok;
}

Command atmosphere_command() {
    return make_command<AtmosphereOptions>(
        "atmosphere",
        "The International Standard Atmosphere (ISO 2533): T, p, ρ, ρ_H = (1/ρ) dρ/dH and the "
        "speed of sound from --from to --to (included) by --step, geopotential altitude. Given in "
        "feet (or km), the grid is in feet and a last column, altitude_ft (altitude_km), holds it; "
        "the altitudes are printed in full whatever --precision.",
        setup_atmosphere, run_atmosphere);
}

}  // namespace phugoid::cli
