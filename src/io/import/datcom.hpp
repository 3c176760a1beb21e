// The reader of USAF Digital DATCOM's printed output (for006.dat, docs/import.md "DATCOM"): its
// pages (static, dynamic, control devices), each with its configuration, flight condition and table.
// A pure function of the file's text.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/import/avl.hpp"

namespace phugoid::io::import {

enum class DatcomPageKind { static_derivatives, dynamic_derivatives, control, other };

struct DatcomPage {
    DatcomPageKind kind = DatcomPageKind::other;
    int line = 0;  // of its "AUTOMATED STABILITY AND CONTROL METHODS" line
    std::string title, configuration, case_id;
    // The flight conditions: MACH, ALTITUDE, VELOCITY, PRESSURE, TEMPERATURE, REYNOLDS, REF. AREA,
    // LONG., LAT., HORIZ, VERT; the length unit's name (FT, M, IN, CM) and its line.
    std::vector<RawValue> condition;
    std::string length_unit;
    int condition_line = 0;
    std::string derivative_unit;  // "RADIAN", "DEGREE" or empty
    int derivative_unit_line = 0;
    int header_line = 0;                     // the table's header (ALPHA ..., DELTA ...); 0: none
    std::vector<std::vector<RawValue>> rows;  // the table's rows, their fields in order
    bool table_complete = false;              // a line after the rows was read
};

struct DatcomOutput {
    std::string file;
    std::string deriv_card;  // "RAD", "DEG" or empty (the input echo's DERIV card)
    int deriv_card_line = 0;
    std::vector<DatcomPage> pages;
    bool end_of_job = false;
    int last_line = 0;
};

// Throws InputError for Missile DATCOM, a flight-condition line of another count of numbers, a
// file with no static page.
DatcomOutput read_datcom_output(const std::string& file, std::string_view text);

// The count of components (BODY, WING, HORIZONTAL TAIL, VERTICAL TAIL, VENTRAL FIN, CANARD) of a
// configuration line.
int datcom_components(std::string_view configuration);

}  // namespace phugoid::io::import
