// The readers of AVL's files (docs/import.md "AVL"): the stability derivatives of the ST command in
// both layouts (classic text and the machine-readable DERMATS), the .run file of run cases and the
// .mass file of units. Pure functions of a file's text; the mapping to case keys is import_case's.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/import/import_text.hpp"

namespace phugoid::io::import {

// A value token as printed, not yet read as a number: the mapper reads the ones it uses (an overflow
// there is an error) and only warns about the others.
struct RawValue {
    std::string text;
    int line = 0;
    int column = 0;
};

struct AvlControl {
    std::string name;
    int line = 0;       // where its name is printed (the derivative table's header, or the setting)
    std::string label;  // the derivative label's suffix: "d2", "d02" or "d*"
    std::optional<RawValue> setting;  // the run's deflection, deg
    std::optional<RawValue> CL, Cm, CD;  // per deg
};

struct AvlSt {
    std::string file;
    bool dermats = false;
    std::string configuration;
    std::string run_case;
    std::map<std::string, RawValue> values;  // Sref, Cref, Xref, Zref, Alpha, Mach, CLtot, CDtot, Cmtot,
                                             // CDvis, CDind, CLa, Cma, CLq, Cmq, CDa, CDq, Xnp, ...
    std::vector<AvlControl> controls;
    int last_line = 0;
    bool cut_record = false;  // DERMATS: the last line, without its newline, is not a whole record
    std::vector<std::string> warnings;
};

// Throws InputError for a file that is not AVL's ST output, a record whose count of values differs
// from its names', a control label out of place. Missing values are the mapper's to report (it
// knows which control is the elevator).
AvlSt read_avl_st(const std::string& file, std::string_view text);

// One run case of a .run file: each "NAME = VALUE [UNIT]" line.
struct AvlRunValue {
    RawValue value;
    std::string unit;  // as printed, may be empty
    int unit_column = 0;
};
struct AvlRunCase {
    int number = 0;
    std::string title;
    int line = 0;
    std::map<std::string, AvlRunValue> values;  // "velocity", "visc CL_a", ...
};
struct AvlRun {
    std::string file;
    std::vector<AvlRunCase> cases;
};
// Throws InputError when the file has no "Run case" line or one case number twice.
AvlRun read_avl_run(const std::string& file, std::string_view text);

struct AvlMass {
    std::string file;
    std::optional<double> lunit, munit;  // in m, kg
    std::string lunit_text, munit_text;  // "1.0 m"
    int lunit_line = 0, munit_line = 0;
    std::optional<Sourced> g, rho;
    // The cross-check of the item rows: total mass (in Munit) and its x centroid (in Lunit).
    std::optional<double> items_mass, items_x;
};
AvlMass read_avl_mass(const std::string& file, std::string_view text);

}  // namespace phugoid::io::import
