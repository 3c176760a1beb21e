#include <fmt/format.h>

#include <charconv>
#include <cstddef>
#include <utility>

#include "io/import/avl.hpp"

namespace phugoid::io::import {

AvlRun read_avl_run(const std::string& file, std::string_view text) {
    const SourceLines src = split_lines(file, text);
    AvlRun run;
    run.file = src.file;
    for (std::size_t i = 0; i < src.lines.size(); ++i) {
        const std::string& line = src.lines[i];
        const int n = static_cast<int>(i) + 1;
        const std::string_view t = trim(line);
        if (t.starts_with("Run case")) {
            // "Run case  1:  loiter"
            const std::size_t colon = t.find(':');
            const std::string_view number = trim(t.substr(8, colon == std::string_view::npos ? t.npos : colon - 8));
            AvlRunCase c;
            const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), c.number);
            if (ec != std::errc() || end != number.data() + number.size())
                fail_at(run.file, n, 0, "", fmt::format("expected \"Run case N: title\", got {}", in_quotes(t)));
            c.title = colon == std::string_view::npos ? "" : std::string(trim(t.substr(colon + 1)));
            c.line = n;
            for (const AvlRunCase& other : run.cases)
                if (other.number == c.number)
                    fail_at(run.file, n, 0, "",
                            fmt::format("run case {} given twice (also at line {})", c.number, other.line));
            run.cases.push_back(std::move(c));
            continue;
        }
        if (run.cases.empty() || line.find("->") != std::string::npos) continue;
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) continue;
        const std::string name(trim(std::string_view(line).substr(0, eq)));
        const std::vector<Token> rest = tokens(std::string_view(line).substr(eq + 1));
        if (name.empty() || rest.empty()) continue;
        AvlRunValue v;
        const int offset = static_cast<int>(eq) + 1;
        v.value = {std::string(rest[0].text), n, rest[0].column + offset};
        if (rest.size() > 1) {
            const std::size_t from = static_cast<std::size_t>(rest[1].column - 1) + eq + 1;
            v.unit = std::string(trim(std::string_view(line).substr(from)));
            v.unit_column = rest[1].column + offset;
        }
        run.cases.back().values.emplace(name, std::move(v));
    }
    if (run.cases.empty()) fail_at(run.file, 0, 0, "", "not an AVL .run file (no \"Run case N: title\" line)");
    return run;
}

AvlMass read_avl_mass(const std::string& file, std::string_view text) {
    const SourceLines src = split_lines(file, text);
    AvlMass m;
    m.file = src.file;
    double scale[2] = {1.0, 1.0}, shift[2] = {0.0, 0.0};
    double total = 0.0, moment = 0.0;
    bool items = false;
    for (std::size_t i = 0; i < src.lines.size(); ++i) {
        std::string_view line = src.lines[i];
        const int n = static_cast<int>(i) + 1;
        if (const std::size_t c = line.find_first_of("#!"); c != std::string_view::npos) line = line.substr(0, c);
        line = trim(line);
        if (line.empty()) continue;
        if (const std::size_t eq = line.find('='); eq != std::string_view::npos) {
            const std::string name(trim(line.substr(0, eq)));
            const std::string_view value = trim(line.substr(eq + 1));
            const std::vector<Token> t = tokens(value);
            const int column = t.empty() ? 0 : t[0].column + static_cast<int>(eq) + 1;
            if (name == "Lunit" || name == "Munit") {
                const std::optional<double> u = name == "Lunit" ? length_unit(value) : mass_unit(value);
                if (!u)
                    fail_at(m.file, n, column, name,
                            fmt::format("unknown unit {} (expected a value and one of {})", in_quotes(value),
                                        name == "Lunit" ? "m, cm, mm, km, ft, in" : "kg, g, lb, slug"));
                (name == "Lunit" ? m.lunit : m.munit) = u;
                (name == "Lunit" ? m.lunit_text : m.munit_text) = std::string(value);
                (name == "Lunit" ? m.lunit_line : m.munit_line) = n;
            } else if ((name == "g" || name == "rho") && !t.empty()) {
                Sourced s = read_value(m.file, n, column, name, t[0].text, "AVL");
                (name == "g" ? m.g : m.rho) = std::move(s);
            }
            continue;
        }
        const bool multiplier = line.starts_with('*'), adder = line.starts_with('+');
        if (multiplier || adder) line = trim(line.substr(1));
        std::vector<double> v;
        for (const Token& token : tokens(line)) {
            const std::optional<double> x = parse_number(token.text);
            if (!x) break;
            v.push_back(*x);
        }
        if (v.size() < 2) continue;
        if (multiplier || adder) {
            for (std::size_t k = 0; k < 2; ++k) (multiplier ? scale : shift)[k] = v[k];
            continue;
        }
        const double mass = v[0] * scale[0] + shift[0];
        const double x = v[1] * scale[1] + shift[1];
        total += mass;
        moment += mass * x;
        items = true;
    }
    if (items && total > 0.0) {
        m.items_mass = total;
        m.items_x = moment / total;
    }
    return m;
}

}  // namespace phugoid::io::import
