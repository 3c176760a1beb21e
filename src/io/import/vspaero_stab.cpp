#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <utility>

#include "io/import/vspaero.hpp"

namespace phugoid::io::import {
namespace {

bool is_star_line(std::string_view line) {
    line = trim(line);
    return !line.empty() && std::all_of(line.begin(), line.end(), [](char c) { return c == '*'; });
}

}  // namespace

VspStab read_vspaero_stab(const std::string& file, std::string_view text) {
    const SourceLines src = split_lines(file, text);
    VspStab out;
    out.file = src.file;
    out.last_line = static_cast<int>(src.lines.size());
    enum class Part { header, cases, derivatives, results };
    Part part = Part::header;
    int unit_lines = 0;  // '#' lines seen after the derivative table's header
    for (std::size_t i = 0; i < src.lines.size(); ++i) {
        const std::string& line = src.lines[i];
        const int n = static_cast<int>(i) + 1;
        if (is_star_line(line)) {
            out.blocks.push_back({});
            out.blocks.back().line = n;
            part = Part::header;
            continue;
        }
        if (out.blocks.empty()) continue;
        VspBlock& b = out.blocks.back();
        b.last_line = n;
        const std::vector<Token> t = tokens(line);
        if (t.empty()) continue;
        const std::string_view first = t[0].text;
        if (first == "#") {
            if (t.size() > 1 && t[1].text == "Result") part = Part::results;
            if (part == Part::derivatives && b.rows.empty() && ++unit_lines == 2)
                for (std::size_t k = 2; k < t.size() && b.units.size() < b.columns.size(); ++k)
                    b.units.emplace_back(t[k].text);
            if (part == Part::cases && !b.cases.empty()) part = Part::header;  // the case table ends
            continue;
        }
        if (first == "Case" && t.size() > 1 && t[1].text == "Delta") {
            part = Part::cases;
            continue;
        }
        if (first == "Coef") {
            part = Part::derivatives;
            b.coef_line = n;
            b.columns.clear();
            b.units.clear();
            unit_lines = 0;
            for (std::size_t k = 1; k < t.size(); ++k) b.columns.emplace_back(t[k].text);
            continue;
        }
        switch (part) {
            case Part::header:
                if (t.size() >= 2 && !b.header.contains(std::string(first)))
                    b.header.emplace(std::string(first),
                                     VspHeaderValue{{std::string(t[1].text), n, t[1].column},
                                                    t.size() > 2 ? std::string(t[2].text) : std::string()});
                break;
            case Part::cases: b.cases.emplace_back(std::string(first), n); break;
            case Part::derivatives: {
                if (t.size() - 1 != b.columns.size())
                    fail_at(out.file, n, 0, first,
                            fmt::format("{} values for the {} columns of the table at line {}", t.size() - 1,
                                        b.columns.size(), b.coef_line));
                std::vector<RawValue> values;
                for (std::size_t k = 1; k < t.size(); ++k) values.push_back({std::string(t[k].text), n, t[k].column});
                b.rows.emplace(std::string(first), std::move(values));
                break;
            }
            case Part::results:
                if (t.size() >= 2) b.results.emplace(std::string(first), RawValue{std::string(t[1].text), n, t[1].column});
                break;
        }
    }
    if (out.blocks.empty())
        fail_at(out.file, 1, 0, "", "not a VSPAERO stability file (no block starting with a line of '*')");
    for (const VspBlock& b : out.blocks)
        if (b.coef_line == 0)
            fail_at(out.file, 0, 0, "",
                    fmt::format("no derivative table (\"Coef Total Alpha …\") in the block at line {}", b.line));
    return out;
}

}  // namespace phugoid::io::import
