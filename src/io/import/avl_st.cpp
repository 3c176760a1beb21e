#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <utility>

#include "io/import/avl.hpp"

namespace phugoid::io::import {
namespace {

struct Pair {
    std::string name;
    RawValue value;
};

// The `NAME = VALUE` pairs of line[from..]: every '=' separates a name (the last token before it) from
// a value (the first token after it, which may touch the '=').
std::vector<Pair> pairs(const std::string& line, std::size_t from, int line_number) {
    std::vector<Pair> out;
    std::size_t start = from;
    for (std::size_t eq = line.find('=', from); eq != std::string::npos; eq = line.find('=', eq + 1)) {
        const std::vector<Token> before = tokens(std::string_view(line).substr(start, eq - start));
        std::size_t v = eq + 1;
        while (v < line.size() && line[v] == ' ') ++v;
        std::size_t end = v;
        while (end < line.size() && line[end] != ' ' && line[end] != '=') ++end;
        if (!before.empty() && end > v)
            out.push_back({std::string(before.back().text),
                           {line.substr(v, end - v), line_number, static_cast<int>(v) + 1}});
        start = end;
    }
    return out;
}

bool is_control_label(std::string_view token) {
    if (token.size() < 2 || token[0] != 'd') return false;
    return std::all_of(token.begin() + 1, token.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The classic layout's control header: "aileron d1 elevator d2" (or d01, d02), numbered in order.
std::optional<std::vector<std::string>> control_header(const std::string& line) {
    if (line.find('=') != std::string::npos || line.find('|') != std::string::npos) return std::nullopt;
    const std::vector<Token> t = tokens(line);
    if (t.size() < 2 || t.size() % 2 != 0) return std::nullopt;
    std::vector<std::string> names;
    for (std::size_t i = 0; i < t.size(); i += 2) {
        if (!is_control_label(t[i + 1].text)) return std::nullopt;
        int k = 0;
        const std::string_view digits = t[i + 1].text.substr(1);
        std::from_chars(digits.data(), digits.data() + digits.size(), k);
        if (k != static_cast<int>(i / 2) + 1) return std::nullopt;
        names.emplace_back(t[i].text);
    }
    return names;
}

// A control derivative's label "CLd2", "Cmd02", "CDd*": the row (CL, Cm, CD) and the suffix "d2".
std::optional<std::pair<std::string, std::string>> control_derivative(std::string_view name) {
    for (const std::string_view row : {"CL", "Cm", "CD"}) {
        if (!name.starts_with(row)) continue;
        const std::string_view rest = name.substr(row.size());
        if (rest == "d*" || is_control_label(rest)) return std::pair{std::string(row), std::string(rest)};
    }
    return std::nullopt;
}

const std::vector<std::string_view>& header_names() {
    static const std::vector<std::string_view> names{"Sref", "Cref", "Bref",  "Xref",  "Yref",  "Zref",  "Alpha",
                                                     "Beta", "Mach", "CLtot", "CDtot", "Cmtot", "CDvis", "CDind"};
    return names;
}

void store(AvlSt& st, const std::string& name, RawValue v) {
    st.values.emplace(name, std::move(v));
}

void set_row(AvlControl& c, const std::string& row, RawValue v) {
    if (row == "CL" && !c.CL) c.CL = std::move(v);
    if (row == "Cm" && !c.Cm) c.Cm = std::move(v);
    if (row == "CD" && !c.CD) c.CD = std::move(v);
}

AvlSt read_classic(SourceLines&& src, std::size_t marker) {
    AvlSt st;
    st.file = src.file;
    st.last_line = static_cast<int>(src.lines.size());
    // The header: titles, reference values, the run's totals and, after the Trefftz-plane lines, the
    // control settings (one "NAME = VALUE" per line).
    bool after_trefftz = false;
    std::vector<AvlControl> settings;
    for (std::size_t i = 0; i < marker; ++i) {
        const std::string& line = src.lines[i];
        const int n = static_cast<int>(i) + 1;
        const std::string_view t = trim(line);
        if (t.starts_with("Configuration:")) {
            st.configuration = std::string(trim(t.substr(14)));
            continue;
        }
        if (t.starts_with("Run case:")) {
            st.run_case = std::string(trim(t.substr(9)));
            continue;
        }
        const std::vector<Pair> p = pairs(line, 0, n);
        bool named = false;
        for (const Pair& pair : p) {
            if (std::find(header_names().begin(), header_names().end(), pair.name) == header_names().end()) continue;
            store(st, pair.name, pair.value);
            named = true;
        }
        if (line.find("CYff") != std::string::npos) {
            after_trefftz = true;
            continue;
        }
        if (after_trefftz && !named && p.size() == 1 && tokens(line).size() == 3)
            settings.push_back({p[0].name, n, "", p[0].value, {}, {}, {}});
    }
    st.controls = settings;
    // The derivatives: the pairs after '|', the control header, the neutral point.
    bool header_seen = false;
    for (std::size_t i = marker + 1; i < src.lines.size(); ++i) {
        const std::string& line = src.lines[i];
        const int n = static_cast<int>(i) + 1;
        if (line.find("Clb Cnr") != std::string::npos) continue;
        if (line.find("Neutral point") != std::string::npos) {
            for (const Pair& pair : pairs(line, 0, n)) store(st, pair.name, pair.value);
            continue;
        }
        if (!header_seen) {
            if (const auto names = control_header(line)) {
                header_seen = true;
                const std::vector<Token> t = tokens(line);
                std::vector<AvlControl> controls;
                for (std::size_t k = 0; k < names->size(); ++k) {
                    AvlControl c{(*names)[k], n, std::string(t[2 * k + 1].text), {}, {}, {}, {}};
                    for (const AvlControl& s : settings)
                        if (s.name == c.name) c.setting = s.setting;
                    controls.push_back(std::move(c));
                }
                st.controls = std::move(controls);
                continue;
            }
        }
        const std::size_t bar = line.find('|');
        if (bar == std::string::npos) continue;
        std::size_t position = 0;
        for (Pair& pair : pairs(line, bar + 1, n)) {
            const auto cd = control_derivative(pair.name);
            if (!cd) {
                store(st, pair.name, std::move(pair.value));
                continue;
            }
            ++position;
            const std::string& suffix = cd->second;
            if (suffix != "d*") {
                int k = 0;
                std::from_chars(suffix.data() + 1, suffix.data() + suffix.size(), k);
                if (k != static_cast<int>(position))
                    fail_at(st.file, n, pair.value.column, pair.name,
                            fmt::format("control derivative number {} in position {} of the row", k, position));
            }
            if (position > st.controls.size())
                fail_at(st.file, n, pair.value.column, pair.name,
                        fmt::format("a derivative of control {}, but the file names {} control{}", position,
                                    st.controls.size(), st.controls.size() == 1 ? "" : "s"));
            AvlControl& c = st.controls[position - 1];
            if (c.label.empty()) c.label = suffix;
            set_row(c, cd->first, std::move(pair.value));
        }
    }
    return st;
}

// The names of a DERMATS record: the text after the last ':' (else all of it), split at ','; a name
// with spaces keeps its last word.
std::vector<std::string> record_names(std::string_view right) {
    if (const std::size_t colon = right.rfind(':'); colon != std::string_view::npos) right = right.substr(colon + 1);
    std::vector<std::string> names;
    std::size_t start = 0;
    while (start <= right.size()) {
        std::size_t comma = right.find(',', start);
        if (comma == std::string_view::npos) comma = right.size();
        const std::vector<Token> t = tokens(right.substr(start, comma - start));
        names.emplace_back(t.empty() ? std::string_view() : t.back().text);
        start = comma + 1;
    }
    return names;
}

int count_of(const std::string& file, int line, const Token& t) {
    int k = -1;
    const auto [end, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), k);
    if (ec != std::errc() || end != t.text.data() + t.text.size() || k < 0 || k > 10000)
        fail_at(file, line, t.column, "", fmt::format("expected a count, got {}", in_quotes(t.text)));
    return k;
}

AvlSt read_dermats(SourceLines&& src) {
    AvlSt st;
    st.dermats = true;
    st.file = src.file;
    const std::vector<std::string>& lines = src.lines;
    st.last_line = static_cast<int>(lines.size());
    // A last line without its newline that is not a whole record is a cut record: not read.
    std::size_t end = lines.size();
    if (!src.complete_last && end > 0) {
        // Whole when its values match its names (a per-control record: its controls, known by then).
        const std::string& last = lines[end - 1];
        const std::size_t bar = last.find('|');
        bool whole = false;
        if (bar != std::string::npos) {
            const std::size_t values = tokens(std::string_view(last).substr(0, bar)).size();
            const std::vector<std::string> names = record_names(std::string_view(last).substr(bar + 1));
            whole = values == names.size() || (names.size() == 1 && names[0].ends_with('*'));
        }
        if (!whole) {
            --end;
            st.cut_record = true;
        }
    }
    if (lines.size() > 1) {
        const std::vector<Token> v = tokens(lines[1]);
        if (!(v.size() == 2 && v[0].text == "VERSION" && v[1].text == "1.0"))
            st.warnings.push_back(fmt::format("{}:2: DERMATS {}: read as version 1.0", st.file, printable(trim(lines[1]))));
    }
    if (lines.size() > 3) st.configuration = std::string(trim(lines[3]));
    bool after_xref = false;
    for (std::size_t i = 4; i < end; ++i) {
        const std::string& line = lines[i];
        const int n = static_cast<int>(i) + 1;
        const std::string_view t = trim(line);
        if (t == "CONTROL" || t == "DESIGN") {
            if (i + 1 >= end) break;
            const std::vector<Token> c = tokens(lines[i + 1]);
            if (c.size() != 1) fail_at(st.file, n + 1, 1, "", fmt::format("expected the count of the {} block", t));
            const int count = count_of(st.file, n + 1, c[0]);
            const bool controls = t == "CONTROL";
            i += 1;
            for (int k = 0; k < count && i + 1 < end; ++k) {
                ++i;
                const std::vector<Token> row = tokens(lines[i]);
                if (!controls) continue;
                if (row.size() != 2)
                    fail_at(st.file, static_cast<int>(i) + 1, 1, "",
                            "expected a control's deflection and its name");
                AvlControl c1{std::string(row[1].text), static_cast<int>(i) + 1, fmt::format("d{}", k + 1),
                              RawValue{std::string(row[0].text), static_cast<int>(i) + 1, row[0].column}, {}, {}, {}};
                st.controls.push_back(std::move(c1));
            }
            continue;
        }
        const std::size_t bar = line.find('|');
        if (bar == std::string::npos) {
            if (after_xref && st.run_case.empty() && !t.empty() && t.find("axis orientation") == std::string_view::npos)
                st.run_case = std::string(t);
            continue;
        }
        const std::vector<Token> values = tokens(std::string_view(line).substr(0, bar));
        const std::vector<std::string> names = record_names(std::string_view(line).substr(bar + 1));
        const std::string_view right = trim(std::string_view(line).substr(bar + 1));
        if (right.starts_with("#")) {  // "# control vars", "# design vars", "# surfaces": a count
            if (values.size() != 1) fail_at(st.file, n, 1, "", fmt::format("{} values for a count", values.size()));
            if (right.find("control vars") != std::string_view::npos || right.find("design vars") != std::string_view::npos) {
                const int count = count_of(st.file, n, values[0]);
                const bool controls = right.find("control") != std::string_view::npos;
                for (int k = 0; k < count && i + 1 < end; ++k) {
                    ++i;
                    if (!controls) continue;
                    const std::string name(trim(lines[i]));
                    const auto index = static_cast<std::size_t>(k);
                    if (index < st.controls.size()) {
                        st.controls[index].name = name;
                        st.controls[index].line = static_cast<int>(i) + 1;
                    } else {
                        st.controls.push_back({name, static_cast<int>(i) + 1, fmt::format("d{}", k + 1), {}, {}, {}, {}});
                    }
                }
                if (controls) st.controls.resize(static_cast<std::size_t>(count));
            }
            continue;
        }
        if (names.size() == 1 && names[0].ends_with("d*")) {  // one value per control: CLd*, CYd*, Cmd*, ...
            if (values.size() != st.controls.size())
                fail_at(st.file, n, 0, "",
                        fmt::format("{} value{} for {} control{} ({})", values.size(), values.size() == 1 ? "" : "s",
                                    st.controls.size(), st.controls.size() == 1 ? "" : "s", names[0]));
            if (const auto cd = control_derivative(names[0]))
                for (std::size_t k = 0; k < values.size(); ++k)
                    set_row(st.controls[k], cd->first, {std::string(values[k].text), n, values[k].column});
            continue;
        }
        if (values.size() != names.size())
            fail_at(st.file, n, 0, "",
                    fmt::format("{} value{} for {} name{} ({})", values.size(), values.size() == 1 ? "" : "s",
                                names.size(), names.size() == 1 ? "" : "s", fmt::join(names, ", ")));
        for (std::size_t k = 0; k < values.size(); ++k) {
            store(st, names[k], {std::string(values[k].text), n, values[k].column});
            if (names[k] == "Xref") after_xref = true;
        }
    }
    return st;
}

}  // namespace

AvlSt read_avl_st(const std::string& file, std::string_view text) {
    SourceLines src = split_lines(file, text);
    std::size_t first = 0;
    while (first < src.lines.size() && trim(src.lines[first]).empty()) ++first;
    if (first < src.lines.size() && trim(src.lines[first]) == "DERMATS") return read_dermats(std::move(src));
    for (std::size_t i = 0; i < src.lines.size(); ++i) {
        if (src.lines[i].find("Stability-axis derivatives") != std::string::npos) return read_classic(std::move(src), i);
        if (src.lines[i].find("Geometry-axis derivatives") != std::string::npos)
            fail_at(src.file, static_cast<int>(i) + 1, 0, "", "body-axis derivatives (AVL SB): use the ST output");
    }
    // AVL's header without its derivatives: a file cut before them.
    for (std::size_t i = 0; i < src.lines.size() && i < 5; ++i)
        if (src.lines[i].find("Vortex Lattice Output") != std::string::npos) {
            const std::size_t end = src.lines.size();
            return read_classic(std::move(src), end);
        }
    fail_at(src.file, 1, 0, "",
            "not an AVL stability-derivative file (no \"Stability-axis derivatives...\" line, no \"DERMATS\")");
}

}  // namespace phugoid::io::import
