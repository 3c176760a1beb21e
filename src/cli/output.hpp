// Where a command's output goes, and in which format.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/app.hpp"
#include "io/number_format.hpp"
#include "io/units.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

enum class Format { table, csv, tsv, json };

struct OutputOptions {
    std::string format;  // "table", "csv", "tsv", "json" or empty (chosen by resolve_format)
    std::string path;    // empty: standard output
    bool decimal_comma = false;  // CSV with ';' between fields and ',' as the decimal mark
};

// Adds --format and --output to a subcommand.
void add_output_options(CLI::App& command, OutputOptions& options);

// Adds --decimal-comma (CSV for spreadsheets in locales such as pt_BR).
void add_decimal_comma_option(CLI::App& command, OutputOptions& options);

// Adds --precision as analyze, response and step take it: 1 to 17 significant digits of CSV, TSV
// and the table; 0 (not given) is the shortest round-trip, 6 in a table.
void add_precision_option(CLI::App& command, int& precision);

// The explicit --format; else, with --output, the file's extension in any case (.json: JSON, .txt:
// a table, .tsv: TSV, anything else, .csv or none: CSV, as for a redirected standard output); else a
// table on a terminal and CSV otherwise (a pipe or a file), also on a terminal with --decimal-comma.
// Throws io::InputError for an --output that names a spreadsheet workbook (.xlsx, .ods, .xls).
Format resolve_format(const OutputOptions& options, bool stdout_is_terminal);

// A command-line quantity such as --t-end "20 min" or --from "10000 ft", converted to SI by the
// case files' grammar (io/units.hpp). Throws io::InputError naming the option; warns (io::warn)
// when a bare number is implausible for the option in SI units (--dalpha 0.5 is 28.6 deg).
double option_quantity(const std::string& option, const std::string& text, io::Dimension dimension);

// Writes text to the --output file through io::AtomicFile (a temporary file in the same directory,
// renamed over the target only once complete), or to `out`. Throws io::IoError on failure.
void write_output(const std::string& text, const OutputOptions& options, std::ostream& out);

// A command's result in each format: a table's text, the io::Table of its CSV (and TSV), its JSON.
struct Renderers {
    std::function<std::string()> table;
    std::function<io::Table()> csv;
    std::function<nlohmann::json()> json;
};

// Throws io::InputError for --precision (significant digits) with JSON or --decimal-comma with a
// format other than CSV, which they do not apply to, rather than ignoring them.
void check_csv_only_options(Format format, int precision, const OutputOptions& options);

// Renders in the format resolve_format picks (CSV and TSV with `precision` significant digits, 0:
// the shortest round-trip; a table with `precision` digits, 0: 6, through io::TableDigitsScope;
// JSON indented by 2) and writes the text as write_output does.
void write_rendered(const Renderers& renderers, int precision, const OutputOptions& options, Streams streams);

}  // namespace phugoid::cli
