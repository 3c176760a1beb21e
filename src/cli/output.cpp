#include "cli/output.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <ostream>
#include <string_view>

#include <CLI/CLI.hpp>

#include "core/constants.hpp"
#include "io/atomic_file.hpp"
#include "io/case_schema.hpp"
#include "io/input_error.hpp"
#include "io/input_warning.hpp"

namespace phugoid::cli {
namespace {

// The command-line quantities whose bare numbers (SI) are checked for plausibility: a step in alpha
// of more than 10 deg is far outside the linear model, while 0.5 meant in degrees is usual.
struct OptionPlausibility {
    std::string_view option;
    io::Plausible plausible;
};
constexpr std::array option_plausibility{
    OptionPlausibility{"--dalpha", {-10.0 * constants::deg_rad, 10.0 * constants::deg_rad, "±10 deg", "deg"}},
};

bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

void add_output_options(CLI::App& command, OutputOptions& options) {
    command.add_option("--format", options.format,
                       "table, csv or json (default: a table on a terminal, CSV when piped or redirected, "
                       "or as the --output file's extension says)")
        ->check(CLI::IsMember({"table", "csv", "json"}));
    command.add_option("-o,--output", options.path,
                       "write to this file instead of standard output; written atomically (a failed run "
                       "leaves no partial file)");
}

Format resolve_format(const OutputOptions& o, bool stdout_is_terminal) {
    if (o.format == "table") return Format::table;
    if (o.format == "csv") return Format::csv;
    if (o.format == "json") return Format::json;
    if (ends_with(o.path, ".csv")) return Format::csv;
    if (ends_with(o.path, ".json")) return Format::json;
    if (!o.path.empty()) return Format::table;
    return stdout_is_terminal ? Format::table : Format::csv;
}

double option_quantity(const std::string& option, const std::string& text, io::Dimension d) {
    const io::QuantityResult r = io::parse_quantity(text, d);
    if (!r.quantity) throw io::InputError({option, 0, 0}, "", r.error);
    if (r.quantity->unit.empty()) {
        for (const OptionPlausibility& p : option_plausibility) {
            if (p.option != option) continue;
            const std::string reason = io::implausible_bare_number(text, r.quantity->value_si, d, p.plausible);
            if (!reason.empty()) io::warn(io::InputError({option, 0, 0}, "", reason));
        }
    }
    return r.quantity->value_si;
}

void write_output(const std::string& text, const OutputOptions& o, std::ostream& out) {
    if (!o.path.empty()) {
        io::write_file_atomically(o.path, text);
        return;
    }
    errno = 0;
    out << text;
    out.flush();
    if (!out) {
        const int error = errno;
        throw io::IoError(std::string("cannot write to standard output") + (error != 0 ? ": " + std::string(std::strerror(error)) : ""));
    }
}

void write_rendered(const Renderers& r, int precision, const OutputOptions& o, Streams s) {
    std::string text;
    switch (resolve_format(o, s.stdout_is_terminal)) {
        case Format::table: text = r.table(); break;
        case Format::json: text = r.json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n'; break;
        case Format::csv: {
            io::CsvOptions csv;
            if (precision > 0) csv.precision = precision;
            text = io::to_csv(r.csv(), csv);
            break;
        }
    }
    write_output(text, o, s.out);
}

}  // namespace phugoid::cli
