// The reader of OpenVSP VSPAERO's stability file (.stab, docs/import.md "VSPAERO"): one block per
// flight condition, each with its header (reference values and the condition), the case table (for
// the control groups' names) and the derivative table. A pure function of the file's text.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "io/import/avl.hpp"

namespace phugoid::io::import {

struct VspHeaderValue {
    RawValue value;
    std::string unit;
};

struct VspBlock {
    int line = 0;  // of its line of '*'
    std::map<std::string, VspHeaderValue> header;  // "Sref_", "AoA_", ...
    std::vector<std::pair<std::string, int>> cases;  // the case table's first tokens, with their lines
    int coef_line = 0;                               // the derivative table's header; 0: none
    std::vector<std::string> columns;                // "Total", "Alpha", ..., "ConGrp_1"
    std::vector<std::string> units;                  // per column: "-", "rad", "M", "u", "deg"
    std::map<std::string, std::vector<RawValue>> rows;  // "CL" -> one value per column
    std::map<std::string, RawValue> results;          // "SM", "X_np"
    int last_line = 0;
};

struct VspStab {
    std::string file;
    std::vector<VspBlock> blocks;
    int last_line = 0;
};

// Throws InputError for a file without blocks, a block without its derivative table, a row whose
// count of values differs from the table's columns.
VspStab read_vspaero_stab(const std::string& file, std::string_view text);

}  // namespace phugoid::io::import
