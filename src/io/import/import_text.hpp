// What every reader of `phugoid import` shares (docs/import.md): the lines of a source file, its
// numbers (Fortran's and C's spellings), the provenance of each value, and the unit names of the
// sources. Pure: the readers get the text, never a path to open, so they are testable and fuzzable.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/input_error.hpp"

namespace phugoid::io::import {

// A number read from a source, with where it came from: file base name, 1-based line and column,
// the source's own name for it ("Cma", "CMm[q]") and the token as printed ("-0.919822").
struct Sourced {
    double value = 0.0;
    std::string file;
    int line = 0;
    int column = 0;
    std::string name;
    std::string text;
};

// A source file as lines: "\r\n" and "\r" end lines like "\n", a tab is a space. `complete_last`:
// whether the last line ended with a newline (a cut DERMATS record is a truncation).
struct SourceLines {
    std::string file;  // the base name, for messages and comments
    std::vector<std::string> lines;
    bool complete_last = true;
};
// Throws InputError "not a text file" for a NUL byte or more than 64 MiB.
SourceLines split_lines(std::string file, std::string_view text);

// The base name of a path ("dir/pelican.st" -> "pelican.st").
std::string base_name(std::string_view path);

// A token as a number: a leading '+' dropped, a Fortran D exponent read as E, the whole token
// consumed; empty when it is not a number (inf and nan included: see is_unprintable).
std::optional<double> parse_number(std::string_view token);
// Whether a value token is Fortran's overflow (contains '*') or C's nan/inf.
bool is_overflow(std::string_view token);
bool is_not_a_number(std::string_view token);

// Whitespace-separated tokens of a line, with their 1-based columns.
struct Token {
    std::string_view text;
    int column = 0;
};
std::vector<Token> tokens(std::string_view line);

std::string_view trim(std::string_view s);
std::string lowercase(std::string_view s);

// An error at FILE:LINE (no column) or FILE:LINE:COL, worded "FILE:LINE[:COL]: NAME: message".
[[noreturn]] void fail_at(const std::string& file, int line, int column, std::string_view name,
                          const std::string& message);

// The value of a token that the importer uses, or the located error: overflow, nan, not a number.
Sourced read_value(const std::string& file, int line, int column, std::string_view name, std::string_view token,
                   std::string_view producer);

// A unit string of a source ("m/s", "kg-m^2", "slug/ft^3", "Lunit", "Munit/Lunit^3"): factors joined
// by '-' (product) and '/' (quotient), each NAME or NAME^N. `lunit`, `munit`: the geometry units in
// SI (empty when unknown: a value in them is then an error the caller words). Returns the factor to
// SI, or empty when a name is unknown; `needs` is set to "Lunit"/"Munit" when the unit uses one that is
// not known.
struct UnitFactor {
    std::optional<double> factor;
    std::string unknown;  // the unknown name, when factor is empty and needs is empty
    std::string needs;    // "Lunit" or "Munit" when that is what is missing
};
UnitFactor unit_factor(std::string_view unit, std::optional<double> lunit, std::optional<double> munit);

// A length or mass unit given on the command line or in a .mass line: "m", "ft", "0.0254 m",
// "1.0 kg". Empty when it is not one.
std::optional<double> length_unit(std::string_view text);
std::optional<double> mass_unit(std::string_view text);

}  // namespace phugoid::io::import
