// A flight test's recording (io/flight_test.hpp): the table or the folder of columns, read with every
// value located (file:line:field), units converted at the boundary, missing values and placeholders.
#include "io/flight_test.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/units.hpp"

namespace phugoid::io {
namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

struct Field {
    std::string_view text;
    int column = 1;  // 1-based character column of the field's start
};

std::vector<Field> split(std::string_view line, char delimiter) {
    std::vector<Field> out;
    if (delimiter == ' ') {
        std::size_t i = 0;
        while (i < line.size()) {
            while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
            if (i >= line.size()) break;
            const std::size_t start = i;
            while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
            out.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
        }
        return out;
    }
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = line.find(delimiter, start);
        out.push_back({line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start),
                       static_cast<int>(start) + 1});
        if (end == std::string_view::npos) break;
        start = end + 1;
    }
    return out;
}

bool is_missing_word(std::string_view t) {
    std::string lower(t);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return lower.empty() || lower == "nan" || lower == "inf" || lower == "-inf" || lower == "+inf" || lower == "-nan";
}

std::optional<double> parse_number(std::string_view t, bool decimal_comma) {
    std::string s(t);
    if (decimal_comma) std::replace(s.begin(), s.end(), ',', '.');
    const char* b = s.data();
    if (!s.empty() && s[0] == '+') ++b;
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(b, s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size()) return std::nullopt;
    return v;
}

// One recorded value in the quantity's reported unit; NaN where missing. Throws at a field that is
// neither a number nor a missing marker.
double read_value(const FlightTestSpec& spec, std::size_t qi, std::string_view raw, const Location& at,
                  const std::string& column) {
    const std::string_view t = trim(raw);
    if (is_missing_word(t)) return nan;
    const auto parsed = parse_number(t, spec.decimal_comma);
    if (!parsed) {
        const bool comma = !spec.decimal_comma && parse_number(t, true).has_value();
        throw InputError(at, "",
                         fmt::format("{} (column {}): expected a number, got {}{}", quantity_names[qi], in_quotes(column),
                                     in_quotes(t), comma ? " (set flight_test.decimal_comma: true for a decimal comma)" : ""));
    }
    const double v = *parsed * spec.columns[qi]->to_si + spec.columns[qi]->offset;
    const bool sentinel =
        std::find(spec.missing_values.begin(), spec.missing_values.end(), *parsed) != spec.missing_values.end();
    // A placeholder: acquisition systems fill channels without data with denormal-range values.
    const bool placeholder = *parsed != 0.0 && std::abs(*parsed) < 1e-30;
    return sentinel || placeholder || !std::isfinite(v) ? nan : v;
}

// Every row's time present and strictly increasing over the whole record.
void check_time(Recording& rec, double v, const Location& at, std::string_view raw) {
    const auto qi = static_cast<std::size_t>(Quantity::time);
    if (!std::isfinite(v))
        throw InputError(at, "",
                         fmt::format("time (column {}) is missing ({}): every row needs its time",
                                     in_quotes(rec.column_names[qi]), trim(raw).empty() ? "empty" : printable(trim(raw))));
    if (!rec.time_s.empty() && !(v > rec.time_s.back())) {
        const std::size_t r = rec.time_s.size() - 1;
        throw InputError(at, "",
                         fmt::format("time {:g} s is not after {:g} s (line {}): time must increase strictly", v,
                                     rec.time_s.back(), rec.where(qi, r).line));
    }
    rec.time_s.push_back(v);
}

}  // namespace

Location Recording::where(std::size_t q, std::size_t r) const {
    if (columns_layout) return {files[q], lines[q][r], 1};
    return {file, line[r], static_cast<int>(column_index[q])};
}

Recording parse_recording(const FlightTestSpec& spec, const std::string& file, std::string_view text) {
    Recording rec;
    rec.file = file;
    std::vector<std::pair<int, std::string_view>> lines;
    {
        int n = 0;
        std::size_t start = 0;
        while (start <= text.size()) {
            const std::size_t end = text.find('\n', start);
            std::string_view l = text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start);
            ++n;
            if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
            const std::string_view tl = trim(l);
            if (!tl.empty() && tl.front() != '#') lines.emplace_back(n, l);
            if (end == std::string_view::npos) break;
            start = end + 1;
        }
    }
    if (lines.empty()) throw InputError({file, 1, 1}, "", "the recording has no data lines");
    char delimiter = spec.delimiter;
    if (delimiter == 0) {
        const std::string_view first = lines.front().second;
        std::size_t best = 0;
        delimiter = ' ';
        for (char c : {',', ';', '\t'}) {
            const auto count = static_cast<std::size_t>(std::count(first.begin(), first.end(), c));
            if (count > best) {
                best = count;
                delimiter = c;
            }
        }
    }
    std::vector<std::string> headers;
    std::size_t fields = 0;
    std::size_t data_start = 0;
    if (spec.header) {
        for (const Field& f : split(lines.front().second, delimiter)) {
            std::string_view h = trim(f.text);
            if (h.size() >= 2 && h.front() == '"' && h.back() == '"') h = h.substr(1, h.size() - 2);
            headers.emplace_back(trim(h));
        }
        fields = headers.size();
        data_start = 1;
    } else {
        fields = split(lines.front().second, delimiter).size();
    }
    const Location header_where{file, lines.front().first, 1};
    for (std::size_t qi = 0; qi < quantity_count; ++qi) {
        const auto& ref = spec.columns[qi];
        if (!ref) continue;
        std::size_t index = 0;
        if (ref->header) {
            const auto it = std::find(headers.begin(), headers.end(), *ref->header);
            if (it == headers.end()) {
                std::vector<std::string_view> names(headers.begin(), headers.end());
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     fmt::format("{} has no column {}{} (columns: {})", file, in_quotes(*ref->header),
                                 did_you_mean(*ref->header, names), fmt::join(names, ", ")));
            }
            index = static_cast<std::size_t>(it - headers.begin()) + 1;
        } else {
            index = *ref->index;
            if (index > fields)
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     fmt::format("column {} does not exist: {} has {} columns", index, file, fields));
        }
        rec.column_index[qi] = index;
        rec.column_names[qi] = headers.empty() ? fmt::format("column {}", index) : headers[index - 1];
        rec.values[qi].reserve(lines.size());
    }
    (void)header_where;
    for (std::size_t li = data_start; li < lines.size(); ++li) {
        const auto& [number, line] = lines[li];
        const std::vector<Field> f = split(line, delimiter);
        if (f.size() != fields)
            throw InputError({file, number, 1}, "",
                             fmt::format("{} fields, where the {} has {}", f.size(), spec.header ? "header" : "first line", fields));
        rec.line.push_back(number);
        for (std::size_t qi = 0; qi < quantity_count; ++qi) {
            if (rec.column_index[qi] == 0) continue;
            const Field& field = f[rec.column_index[qi] - 1];
            const Location at{file, number, static_cast<int>(rec.column_index[qi])};
            const double v = read_value(spec, qi, field.text, at, rec.column_names[qi]);
            if (static_cast<Quantity>(qi) == Quantity::time) check_time(rec, v, at, field.text);
            rec.values[qi].push_back(v);
        }
    }
    rec.rows = rec.time_s.size();
    if (rec.rows == 0) throw InputError({file, lines.front().first, 1}, "", "the recording has a header but no data rows");
    return rec;
}

namespace {
std::string read_text(const std::string& path, const std::string& what) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(fmt::format("cannot read {} ({})", path, what));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}
}  // namespace

Recording parse_columns(const FlightTestSpec& spec, const std::string& folder,
                        const std::array<std::optional<std::pair<std::string, std::string>>, quantity_count>& files) {
    Recording rec;
    rec.file = folder;
    rec.columns_layout = true;
    std::vector<std::string> counts;
    std::optional<std::size_t> rows;
    bool unequal = false;
    for (std::size_t qi = 0; qi < quantity_count; ++qi) {
        if (!files[qi]) continue;
        const auto& [name, text] = *files[qi];
        rec.files[qi] = name;
        rec.column_index[qi] = 1;
        rec.column_names[qi] = std::filesystem::path(name).filename().string();
        std::vector<std::pair<int, std::string_view>> values;
        int n = 0;
        std::size_t start = 0;
        bool first = true;
        while (start <= text.size()) {
            const std::size_t end = text.find('\n', start);
            std::string_view l = std::string_view(text).substr(start, end == std::string::npos ? std::string_view::npos : end - start);
            ++n;
            const std::string_view tl = trim(l);
            if (!tl.empty() && tl.front() != '#') {
                // A first line that is not a number (nor a missing marker) is a header.
                const bool header = first && !is_missing_word(tl) && !parse_number(tl, spec.decimal_comma);
                if (!header) values.emplace_back(n, tl);
                first = false;
            }
            if (end == std::string::npos) break;
            start = end + 1;
        }
        counts.push_back(fmt::format("{} {} values", name, values.size()));
        if (rows && *rows != values.size()) unequal = true;
        if (!rows) rows = values.size();
        for (const auto& [line, t] : values) {
            rec.lines[qi].push_back(line);
            const Location at{name, line, 1};
            const double v = read_value(spec, qi, t, at, rec.column_names[qi]);
            if (static_cast<Quantity>(qi) == Quantity::time) check_time(rec, v, at, t);
            rec.values[qi].push_back(v);
        }
    }
    if (unequal)
        throw InputError({folder, 0, 0}, "flight_test.file",
                         fmt::format("the column files have different numbers of values: {}", fmt::join(counts, ", ")));
    rec.rows = rec.time_s.size();
    if (rec.rows == 0) throw InputError({folder, 0, 0}, "flight_test.file", "the column files hold no values");
    return rec;
}

Recording read_recording(const FlightTestSpec& spec) {
    if (spec.columns_layout) {
        std::array<std::optional<std::pair<std::string, std::string>>, quantity_count> files;
        for (std::size_t qi = 0; qi < quantity_count; ++qi) {
            const auto& ref = spec.columns[qi];
            if (!ref) continue;
            if (!ref->header)
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     "layout: columns names each quantity's file, not a column index");
            std::optional<std::string> found_path;
            for (const char* ext : {"", ".csv", ".txt"}) {
                const std::filesystem::path p = std::filesystem::path(spec.file) / (*ref->header + ext);
                std::error_code ec;
                if (std::filesystem::is_regular_file(p, ec)) {
                    found_path = p.string();
                    break;
                }
            }
            if (!found_path)
                fail(ref->where, fmt::format("flight_test.columns.{}", quantity_names[qi]),
                     fmt::format("the folder {} has no file {} (nor with .csv or .txt)", spec.file, in_quotes(*ref->header)));
            files[qi] = std::pair{*found_path, read_text(*found_path, "flight_test.file")};
        }
        return parse_columns(spec, spec.file, files);
    }
    std::ifstream in(spec.file, std::ios::binary);
    if (!in) throw IoError(fmt::format("cannot read {} (flight_test.file)", spec.file));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return parse_recording(spec, spec.file, buffer.str());
}

}  // namespace phugoid::io
