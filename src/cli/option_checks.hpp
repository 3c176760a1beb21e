// The checks of the command-line values that CLI11 converts itself (counts, digits, tolerances)
// and of the names chosen from a short list, written once for every command. A value refused says
// what was expected, in the words of phugoid's other messages ("--threads: expected a whole number
// from 1 to 1024, got \"0\""), before CLI11's range check or conversion could word it. Each is a
// CLI11 transform (add it with ->transform): it may rewrite the value it accepts.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class Validator;  // <CLI/CLI.hpp>, which the setup functions include
}

namespace phugoid::cli {

// A whole number from `min` to `max`, in decimal; `meaning`, when given, follows in parentheses.
// Rewritten in plain decimal ("+08" is 8): CLI11 would read "010" as octal and "0x10" as hex.
CLI::Validator whole_number(long long min, long long max, const std::string& meaning = "");
// A whole number of at least `min`, with no upper bound beyond the option's type.
CLI::Validator whole_number_from(long long min, const std::string& meaning = "");
// A finite number from `min` to `max` ("1e-10"), as the C++ grammar writes it (no hex, inf or nan).
CLI::Validator number_between(double min, double max, const std::string& meaning = "");
// One of `names`, in any case ("CSV" is csv), rewritten to the name; else the nearest is suggested.
CLI::Validator one_of(std::vector<std::string> names);

}  // namespace phugoid::cli
