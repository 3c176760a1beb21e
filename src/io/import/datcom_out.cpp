#include <fmt/format.h>

#include <cstddef>
#include <utility>

#include "io/import/datcom.hpp"

namespace phugoid::io::import {

int datcom_components(std::string_view configuration) {
    int n = 0;
    for (const std::string_view part : {"BODY", "WING", "HORIZONTAL TAIL", "VERTICAL TAIL", "VENTRAL FIN", "CANARD"})
        if (configuration.find(part) != std::string_view::npos) ++n;
    return n;
}

DatcomOutput read_datcom_output(const std::string& file, std::string_view text) {
    SourceLines src = split_lines(file, text);
    DatcomOutput out;
    out.file = src.file;
    out.last_line = static_cast<int>(src.lines.size());
    // Column 1 is Fortran carriage control: dropped.
    for (std::string& l : src.lines) l = l.empty() ? l : l.substr(1);
    bool in_cards = false;
    int title_lines = 0;  // the page's title lines still to read
    bool expect_condition = false;
    bool in_table = false;
    for (std::size_t i = 0; i < src.lines.size(); ++i) {
        const std::string& line = src.lines[i];
        const int n = static_cast<int>(i) + 1;
        const std::string_view t = trim(line);
        if (t.find("MISSILE DATCOM") != std::string_view::npos)
            fail_at(out.file, n, 0, "", "Missile DATCOM output (a different program): phugoid reads Digital DATCOM's");
        if (t.find("END OF JOB") != std::string_view::npos) out.end_of_job = true;
        if (t.find("INPUT DATA CARDS") != std::string_view::npos) {
            in_cards = true;
            continue;
        }
        if (t.find("AUTOMATED STABILITY AND CONTROL METHODS") != std::string_view::npos) {
            in_cards = false;
            if (!out.pages.empty() && in_table) out.pages.back().table_complete = true;
            out.pages.push_back({});
            out.pages.back().line = n;
            title_lines = 3;
            expect_condition = false;
            in_table = false;
            continue;
        }
        const std::vector<Token> tk = tokens(line);
        if (in_cards && tk.size() >= 2 && tk[0].text == "DERIV" && out.deriv_card.empty()) {
            out.deriv_card = std::string(tk[1].text);
            out.deriv_card_line = n;
            continue;
        }
        if (out.pages.empty()) continue;
        DatcomPage& p = out.pages.back();
        if (t.empty()) continue;
        if (title_lines > 0) {
            if (t.find("FLIGHT CONDITIONS") != std::string_view::npos) {
                title_lines = 0;  // no case id
            } else {
                (title_lines == 3 ? p.title : title_lines == 2 ? p.configuration : p.case_id) = std::string(t);
                --title_lines;
                if (title_lines == 2) {
                    if (p.title.find("CHARACTERISTICS AT ANGLE OF ATTACK") != std::string::npos)
                        p.kind = DatcomPageKind::static_derivatives;
                    else if (p.title.find("DYNAMIC DERIVATIVES") != std::string::npos)
                        p.kind = DatcomPageKind::dynamic_derivatives;
                    else if (p.title.find("HIGH LIFT AND CONTROL DEVICES") != std::string::npos)
                        p.kind = DatcomPageKind::control;
                }
                continue;
            }
        }
        if (in_table) {
            if (!tk.empty() && parse_number(tk[0].text)) {
                std::vector<RawValue> fields;
                for (const Token& f : tk) fields.push_back({std::string(f.text), n, f.column + 1});
                p.rows.push_back(std::move(fields));
                continue;
            }
            p.table_complete = true;
            in_table = false;
        }
        if (t.find("(PER RADIAN)") != std::string_view::npos || t.find("(PER DEGREE)") != std::string_view::npos) {
            if (p.derivative_unit.empty()) {
                p.derivative_unit = t.find("(PER RADIAN)") != std::string_view::npos ? "RADIAN" : "DEGREE";
                p.derivative_unit_line = n;
            }
        }
        if (!tk.empty() && (tk[0].text == "FT" || tk[0].text == "M" || tk[0].text == "IN" || tk[0].text == "CM") &&
            p.condition.empty()) {
            p.length_unit = std::string(tk[0].text);
            expect_condition = true;
            continue;
        }
        if (expect_condition) {
            expect_condition = false;
            if (tk.size() != 11)
                fail_at(out.file, n, 0, "",
                        fmt::format("expected the 11 numbers of the flight conditions (MACH ... VERT), got {} fields",
                                    tk.size()));
            for (const Token& f : tk) p.condition.push_back({std::string(f.text), n, f.column + 1});
            p.condition_line = n;
            continue;
        }
        if (!tk.empty() && p.header_line == 0 && (tk[0].text == "ALPHA" || tk[0].text == "DELTA") &&
            p.kind != DatcomPageKind::other) {
            p.header_line = n;
            in_table = true;
        }
    }
    bool any_static = false;
    for (const DatcomPage& p : out.pages) any_static = any_static || p.kind == DatcomPageKind::static_derivatives;
    if (!any_static)
        fail_at(out.file, 0, 0, "", "no \"CHARACTERISTICS AT ANGLE OF ATTACK\" page: is this Digital DATCOM output?");
    return out;
}

}  // namespace phugoid::io::import
