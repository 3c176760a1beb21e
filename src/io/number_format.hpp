// Number formatting for output: shortest round-trip for CSV, fixed significant digits for tables.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace phugoid::io {

// Shortest text that reads back to the same double (std::to_chars); -0 is written as 0.
std::string format_roundtrip(double x);
// `digits` significant digits, %g style; -0 is written as 0.
std::string format_significant(double x, int digits);

// A table cell: empty (a quantity that does not exist), a number, or text.
using Cell = std::variant<std::monostate, double, std::string>;
Cell cell(const std::optional<double>& x);

// A rectangular table: the one shape every output format is rendered from.
struct Table {
    std::string title;                 // printed above the table in text form; not in CSV
    std::vector<std::string> header;   // column names (CSV) or headings (text)
    std::vector<std::vector<Cell>> rows;
    std::string note;                  // printed below the table in text form
    // Columns whose numbers keep their whole integer part whatever the digits asked (--precision 3
    // prints an altitude of 1000 m as 1000, not 1e+03): a grid's keys, such as atmosphere's altitudes.
    std::vector<std::size_t> whole_columns{};
};

struct CsvOptions {
    bool header = true;
    std::optional<int> precision;  // significant digits; round-trip when absent
    // ';' between fields and ',' as the decimal mark, every field that holds a ',' quoted ("0,015"),
    // as a pt-BR spreadsheet's default import (separators ',', ';' and tab) reads it.
    bool decimal_comma = false;
    // TSV: a tab between fields, quoting as CSV's with the tab for the comma (only a field with a
    // tab, a quote or a line break is quoted: no number or column name has one).
    bool tab = false;
};

// RFC 4180 quoting (a field with the separator, a quote or a line break is quoted, quotes doubled),
// one record per line ending in LF.
std::string to_csv(const Table& table, const CsvOptions& options = {});
// A field so quoted for `separator`; with ';' (the decimal-comma CSV) a field with a ',' or a tab
// is quoted too, as its reader splits there as well.
void append_csv_field(std::string& out, std::string_view field, char separator);

// Aligned columns for a terminal: numbers right-aligned to `digits` significant digits, text
// left-aligned, "-" for an empty cell. Widths count UTF-8 code points.
std::string to_text(const Table& table, int digits = 6);

// The significant digits of the text reports' numbers (the tables of analyze, response and step):
// 6, or --precision's while a TableDigitsScope lives. The renderers read it where they format a
// number, so the option reaches every table without passing through each of them. One scope at
// a time (the command layer's, around the rendering), as the language's.
int table_digits();
class TableDigitsScope {
public:
    explicit TableDigitsScope(int digits);
    ~TableDigitsScope();
    TableDigitsScope(const TableDigitsScope&) = delete;
    TableDigitsScope& operator=(const TableDigitsScope&) = delete;

private:
    int previous_;
};

}  // namespace phugoid::io
