#include "io/number_format.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstddef>

namespace phugoid::io {
namespace {

std::string chars(double x, std::optional<int> digits) {
    if (x == 0.0) x = 0.0;  // -0 reads as a sign error to a person; both compare equal
    std::array<char, 64> buf{};
    const auto result = digits ? std::to_chars(buf.data(), buf.data() + buf.size(), x, std::chars_format::general, *digits)
                               : std::to_chars(buf.data(), buf.data() + buf.size(), x);
    return std::string(buf.data(), result.ptr);
}

bool is_whole_column(const Table& table, std::size_t j) {
    return std::find(table.whole_columns.begin(), table.whole_columns.end(), j) != table.whole_columns.end();
}

// `digits` significant digits, more where fewer would write the number in exponent form (1e+03).
std::string whole_number(double x, std::optional<int> digits) {
    std::string s = chars(x, digits);
    while (digits && *digits < 17 && s.find('e') != std::string::npos) s = chars(x, ++*digits);
    return s;
}

std::size_t display_width(std::string_view s) {
    return static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;  // not a UTF-8 continuation byte
    }));
}

// With the decimal comma a number that has one is quoted ("0,015"): a pt-BR spreadsheet's default
// import splits at commas as well as at semicolons, and would make 0,015 two cells.
std::string csv_number(double x, const CsvOptions& o, bool whole = false) {
    std::string s = whole ? whole_number(x, o.precision) : chars(x, o.precision);
    if (!o.decimal_comma) return s;
    std::replace(s.begin(), s.end(), '.', ',');
    return s.find(',') == std::string::npos ? s : '"' + s + '"';
}

int current_table_digits = 6;  // TableDigitsScope's

}  // namespace

std::string format_roundtrip(double x) { return chars(x, std::nullopt); }

std::string format_significant(double x, int digits) { return chars(x, digits); }

Cell cell(const std::optional<double>& x) {
    if (x) return *x;
    return std::monostate{};
}

void append_csv_field(std::string& out, std::string_view field, char separator) {
    // ';' is the --decimal-comma CSV's separator: its reader splits at ',' and tabs too.
    const std::string special = separator == ';' ? std::string(";,\t\"\n\r") : std::string{separator, '"', '\n', '\r'};
    const bool quote = field.find_first_of(special) != std::string_view::npos;
    if (!quote) {
        out += field;
        return;
    }
    out += '"';
    for (char c : field) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}

std::string to_csv(const Table& table, const CsvOptions& o) {
    const char sep = o.tab ? '\t' : o.decimal_comma ? ';' : ',';
    std::string out;
    auto record = [&](auto&& fields) {
        bool first = true;
        std::size_t j = 0;
        for (const auto& f : fields) {
            if (!first) out += sep;
            first = false;
            const bool whole = is_whole_column(table, j++);
            if constexpr (std::is_same_v<std::decay_t<decltype(f)>, Cell>) {
                if (const double* x = std::get_if<double>(&f)) out += csv_number(*x, o, whole);
                else if (const std::string* s = std::get_if<std::string>(&f)) append_csv_field(out, *s, sep);
            } else {
                append_csv_field(out, f, sep);
            }
        }
        out += '\n';
    };
    if (o.header) record(table.header);
    for (const auto& row : table.rows) record(row);
    return out;
}

int table_digits() { return current_table_digits; }

TableDigitsScope::TableDigitsScope(int digits) : previous_(current_table_digits) { current_table_digits = digits; }
TableDigitsScope::~TableDigitsScope() { current_table_digits = previous_; }

std::string to_text(const Table& table, int digits) {
    const std::size_t columns = std::max(table.header.size(),
        table.rows.empty() ? std::size_t{0} : std::max_element(table.rows.begin(), table.rows.end(),
            [](const auto& x, const auto& y) { return x.size() < y.size(); })->size());
    std::vector<std::vector<std::string>> text;
    std::vector<std::vector<bool>> right;
    for (const auto& row : table.rows) {
        auto& t = text.emplace_back();
        auto& r = right.emplace_back();
        for (const Cell& c : row) {
            if (const double* x = std::get_if<double>(&c)) {
                t.push_back(is_whole_column(table, t.size()) ? whole_number(*x, digits)
                                                             : format_significant(*x, digits));
                r.push_back(true);
            } else if (const std::string* s = std::get_if<std::string>(&c)) {
                t.push_back(*s);
                r.push_back(false);
            } else {
                t.emplace_back("-");
                r.push_back(true);
            }
        }
    }
    std::vector<std::size_t> width(columns, 0);
    for (std::size_t j = 0; j < table.header.size(); ++j) width[j] = display_width(table.header[j]);
    for (const auto& t : text)
        for (std::size_t j = 0; j < t.size(); ++j) width[j] = std::max(width[j], display_width(t[j]));

    std::string out;
    if (!table.title.empty()) out += table.title + '\n';
    auto line = [&](const std::vector<std::string>& cells, const std::vector<bool>* align_right) {
        std::string l = " ";
        for (std::size_t j = 0; j < cells.size(); ++j) {
            const std::size_t pad = width[j] - display_width(cells[j]);
            const bool r = align_right && (*align_right)[j];
            l += j == 0 ? " " : "  ";
            if (r) l.append(pad, ' ');
            l += cells[j];
            if (!r && j + 1 < cells.size()) l.append(pad, ' ');
        }
        while (!l.empty() && l.back() == ' ') l.pop_back();
        out += l + '\n';
    };
    if (!table.header.empty()) {
        std::vector<bool> header_right(table.header.size(), false);
        // A heading over a numeric column is right-aligned with its numbers.
        for (std::size_t j = 0; j < table.header.size(); ++j)
            for (const auto& r : right)
                if (j < r.size() && r[j]) header_right[j] = true;
        line(table.header, &header_right);
    }
    for (std::size_t i = 0; i < text.size(); ++i) line(text[i], &right[i]);
    if (!table.note.empty()) out += table.note + '\n';
    return out;
}

}  // namespace phugoid::io
