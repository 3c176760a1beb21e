// A subcommand as the table of cli/app.cpp holds it: its name, its one-line help, the setup that
// declares its options into a typed request, and the run of that request. app.cpp adds every
// command of the table and dispatches to the one parsed from the same entry, so a command cannot
// be added without being run.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "cli/app.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

// The run of a command whose options are parsed.
using CommandRun = std::function<int(Streams)>;

struct Command {
    std::string name;
    std::string help;
    // Declares the options on `command` (the subcommand CLI11 made of name and help) into a request
    // it owns, and returns the run of that request, for once the command line is parsed.
    std::function<CommandRun(CLI::App& command)> add;
};

// The Command of a request type: `setup` declares the options that fill a Request, `run` runs it.
template <class Request>
Command make_command(std::string name, std::string help, void (*setup)(CLI::App&, Request&),
                     int (*run)(const Request&, Streams)) {
    return {std::move(name), std::move(help), [setup, run](CLI::App& cmd) -> CommandRun {
                auto request = std::make_shared<Request>();
                setup(cmd, *request);
                return [request, run](Streams s) { return run(*request, s); };
            }};
}

}  // namespace phugoid::cli
