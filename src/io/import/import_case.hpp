// The mapping of a source's numbers to the case keys (docs/import.md): the lift curve, Cm0 and the
// elevator, the polar, the moment transfer to the CG, the flight condition and what the source lacks.
// The result is an ImportedCase, which case_writer.cpp writes as a commented case file.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/import/avl.hpp"
#include "io/import/datcom.hpp"
#include "io/import/vspaero.hpp"
#include "io/import/import_text.hpp"

namespace phugoid::io::import {

// The options of `phugoid import` that change the numbers (the command line's, already checked).
struct ImportOptions {
    std::optional<double> length_unit_m;  // --length-unit in metres
    std::string length_unit_text;
    std::optional<double> mass_unit_kg;  // --mass-unit in kilograms
    std::string mass_unit_text;
    std::optional<double> x_cg_m;  // --x-cg, in metres
    std::string x_cg_text;
    std::string atmosphere;  // "isa", "constant_density" or empty (the source decides)
    std::string elevator;    // --elevator; empty: the one control whose name contains "elev"
    std::optional<int> run_case;
    std::optional<double> alpha_rad;  // --alpha
    std::string alpha_text;
    std::optional<double> mach;  // --mach
    std::optional<double> altitude_m;  // --altitude (DATCOM)
    std::string altitude_text;
    std::string case_text;      // --case (DATCOM): a substring of the case id
    std::string configuration;  // --configuration (DATCOM): a substring of the configuration line
    // The --set values the checks need (VSPAERO has no mass): aircraft.mass, condition.gravity in SI.
    std::optional<double> mass_kg, gravity_mps2;
};

// One key of the case's layout: a value with its comment, or a commented line in its place.
struct CaseEntry {
    std::string section;  // "aircraft" or "condition"
    std::string key;
    std::optional<std::string> value;  // "5.2 kg"; empty: the key is not written
    std::string comment;               // after the value; for a commented key the text after "KEY: "
    std::string source;                // "pelican.run:26 mass = 5.20000 kg", for a --set's comment
    bool required = false;             // a required key: missing without --set is an error
};

// A warning; `keys` are the keys it is about (a --set of all of them drops it, of some rewords it as
// "KEYS" + suffix).
struct ImportWarning {
    std::vector<std::string> keys;
    std::string text;    // the whole line when keys is empty, else the text after the keys
    bool in_file = true;  // also a comment in the case's header
};

struct ImportedCase {
    std::string format;       // "AVL", "VSPAERO", "DATCOM"
    std::string file;         // the main source's base name, for messages about the case as a whole
    std::string description;  // the header's second line, without "# "
    std::string name;
    std::vector<CaseEntry> entries;  // in the layout's order
    std::vector<ImportWarning> warnings;
    std::vector<std::string> not_used;  // the trailing comment block's lines
};

// The mapping of AVL's files (the .run and .mass are optional).
ImportedCase map_avl(const AvlSt& st, const AvlRun* run, const AvlMass* mass, const ImportOptions& options);

// The mapping of a VSPAERO .stab: the block at --alpha (and --mach) among those at beta 0.
ImportedCase map_vspaero(const VspStab& stab, const ImportOptions& options);

// The mapping of Digital DATCOM's for006.dat: the static page of the configuration with the most
// components, its row at --alpha, the dynamic and control pages of the same flight condition.
ImportedCase map_datcom(const DatcomOutput& out, const ImportOptions& options);

// A length in source units times the unit in metres, exact for the decimal units (ft: v*3048/10000,
// so 3000 ft is 914.4 m and not 914.4000000000001); `power` 2 for an area.
double scaled_length(double v, double unit_m, int power = 1);

// How the case is written: the header's command line, the --set values (KEY=VALUE, in order;
// already checked against the schema), --name and --partial.
struct WriteOptions {
    std::string command_line;
    std::vector<std::pair<std::string, std::string>> sets;  // {"aircraft.mass", "9.7 kg"}
    std::string name;                                       // --name; empty: the source's title
    bool partial = false;
};
struct WrittenCase {
    std::string text;
    std::vector<std::string> warnings;  // stderr's lines, without the "phugoid import: warning: " prefix
};
// The case file (docs/import.md "The case file written"). Throws InputError when required keys are
// missing and neither --set nor --partial gives them. `placeholders`: every missing required key gets
// a valid value, so that the text checks the --set values with the case loader.
WrittenCase write_case(const ImportedCase& c, const WriteOptions& options, bool placeholders = false);

// The ISA geopotential altitude where the density is rho (kg/m^3), to |rho_ISA(H)/rho - 1| <= 1e-12;
// empty outside the ISA's range.
std::optional<double> isa_altitude_of_density(double rho);

// The shortest text that reads back to the same double ("5.2", "0.2210459071955982").
std::string shortest(double v);

// The layout's keys of a section, in order.
const std::vector<std::string_view>& layout_keys(std::string_view section);

}  // namespace phugoid::io::import
