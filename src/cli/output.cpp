#include "cli/output.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <ostream>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/option_checks.hpp"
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

// The file name's extension in lower case ("csv" for "o.CSV"), empty when there is none.
std::string extension(std::string_view path) {
    const std::size_t slash = path.find_last_of('/');
    const std::string_view name = slash == std::string_view::npos ? path : path.substr(slash + 1);
    const std::size_t dot = name.find_last_of('.');
    if (dot == std::string_view::npos || dot == 0) return {};
    std::string e(name.substr(dot + 1));
    for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return e;
}

// The extensions of spreadsheet workbooks: zip or binary containers that a spreadsheet opens by
// their extension, so the text phugoid writes in one reads as a corrupt workbook, not as a table.
constexpr std::array<std::string_view, 5> workbook_extensions{"xlsx", "xlsm", "xlsb", "xls", "ods"};

// Throws io::InputError for an --output path that names a spreadsheet workbook, with the name to
// use instead (checked where the format is chosen, so before anything is written).
void check_output_path(const OutputOptions& o) {
    if (o.path.empty()) return;
    const std::string e = extension(o.path);
    if (std::find(workbook_extensions.begin(), workbook_extensions.end(), e) == workbook_extensions.end()) return;
    const std::size_t slash = o.path.find_last_of('/');
    const std::string name = o.path.substr(slash == std::string::npos ? 0 : slash + 1);
    const std::string stem = io::printable(name.substr(0, name.size() - e.size()));  // with its dot
    throw io::InputError({"--output", 0, 0}, "",
                         fmt::format("{}: phugoid writes text, not a spreadsheet workbook, and a spreadsheet calls a "
                                     ".{} file of text corrupt; write {}csv instead, which spreadsheets open as it is "
                                     "(with --decimal-comma for one in pt-BR or another locale with a decimal comma), "
                                     "or {}tsv (tab-separated)",
                                     io::in_quotes(o.path), e, stem, stem));
}

}  // namespace

void add_output_options(CLI::App& command, OutputOptions& options) {
    command.add_option("--format", options.format,
                       "table, csv, tsv (tab-separated) or json (default: a table on a terminal, CSV when piped or "
                       "redirected; with --output the file's extension, in any case: .json JSON, .txt a table, .tsv "
                       "TSV, any other CSV)")
        ->transform(one_of({"table", "csv", "tsv", "json"}));
    command.add_option("-o,--output", options.path,
                       "write to this file instead of standard output; written atomically (a failed run "
                       "leaves no partial file); text, so a spreadsheet workbook's name (.xlsx, .xls, .ods) is "
                       "refused");
}

void add_decimal_comma_option(CLI::App& command, OutputOptions& options) {
    command.add_flag("--decimal-comma", options.decimal_comma,
                     "CSV for spreadsheets in locales such as pt_BR: ';' between fields, ',' as the decimal mark and "
                     "every field with a comma quoted (\"0,015\"), as such a spreadsheet imports it with its default "
                     "settings (CSV also on a terminal)");
}

void add_precision_option(CLI::App& command, int& precision) {
    command.add_option("--precision", precision,
                       "significant digits of CSV, TSV and the table (default: shortest round-trip; the table 6); "
                       "an error with JSON (exact)")
        ->transform(whole_number(1, 17, "significant digits"));
}

Format resolve_format(const OutputOptions& o, bool stdout_is_terminal) {
    check_output_path(o);
    if (o.format == "table") return Format::table;
    if (o.format == "csv") return Format::csv;
    if (o.format == "tsv") return Format::tsv;
    if (o.format == "json") return Format::json;
    if (o.path.empty()) return stdout_is_terminal && !o.decimal_comma ? Format::table : Format::csv;
    const std::string e = extension(o.path);
    if (e == "json") return Format::json;
    if (e == "txt") return Format::table;
    if (e == "tsv") return Format::tsv;
    return Format::csv;  // .csv, and any other file, as when standard output is redirected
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
        check_output_path(o);  // also where no format is chosen (keys --names)
        io::write_file_atomically(o.path, text);
        return;
    }
    errno = 0;
    out << text;
    out.flush();
    if (!out) {
        const int error = errno;
        throw io::IoError(std::string("cannot write to standard output") + (error != 0 ? ": " + io::system_error_text(error) : ""));
    }
}

void check_csv_only_options(Format format, int precision, const OutputOptions& o) {
    if (o.decimal_comma && format != Format::csv)
        throw io::InputError({"--decimal-comma", 0, 0}, "", "applies to CSV only (--format csv)");
    if (precision > 0 && format == Format::json)
        throw io::InputError({"--precision", 0, 0}, "",
                             "applies to CSV, TSV and tables only: JSON numbers always read back to the exact "
                             "doubles computed");
}

void write_rendered(const Renderers& r, int precision, const OutputOptions& o, Streams s) {
    std::string text;
    const Format format = resolve_format(o, s.stdout_is_terminal);
    check_csv_only_options(format, precision, o);
    switch (format) {
        case Format::table: {
            // The renderers read the digits where they format a number (io::table_digits()).
            const io::TableDigitsScope digits(precision > 0 ? precision : 6);
            text = r.table();
            break;
        }
        case Format::json: text = r.json().dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n'; break;
        case Format::csv:
        case Format::tsv: {
            io::CsvOptions csv;
            if (precision > 0) csv.precision = precision;
            csv.decimal_comma = o.decimal_comma;
            csv.tab = format == Format::tsv;
            text = io::to_csv(r.csv(), csv);
            break;
        }
    }
    write_output(text, o, s.out);
}

}  // namespace phugoid::cli
