// The phugoid command line, runnable in-process: tests call run() without a shell.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace phugoid::cli {

// Exit codes of the README, "Exit status".
enum ExitCode : int {
    exit_ok = 0,
    exit_io_error = 1,
    exit_bad_input = 2,
    exit_no_trim = 3,
    exit_sweep_failures = 4,
    exit_identification_refused = 5,  // phugoid identify: the data do not support an answer (or --strict)
};

struct Streams {
    std::ostream& out;
    std::ostream& err;
    bool stdout_is_terminal = false;
};

// Parses the arguments (args[0] is the program name), runs the command and returns its exit code.
int run(const std::vector<std::string>& args, Streams streams);

std::string version_text();

// The subcommands of the command table, in the order of `phugoid --help`.
std::vector<std::string> command_names();

}  // namespace phugoid::cli
