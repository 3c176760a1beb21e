#include "cli/app.hpp"

#include <ostream>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/cmd_response.hpp"
#include "cli/cmd_step.hpp"
#include "cli/cmd_sweep.hpp"
#include "cli/commands.hpp"
#include "io/input_error.hpp"
#include "io/input_warning.hpp"

namespace phugoid::cli {

std::string version_text() {
    return fmt::format("phugoid {}\nbuilt with Eigen {}.{}.{}, CLI11 {}, yaml-cpp {}, fmt {}.{}.{}, nlohmann-json {}.{}.{}",
                       PHUGOID_VERSION, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, CLI11_VERSION,
                       PHUGOID_YAML_CPP_VERSION, FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100,
                       NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
}

int run(const std::vector<std::string>& args, Streams s) {
    CLI::App app{"phugoid: the phugoid (long-period) motion of an airplane, from level-flight trim to the roots of "
                 "the characteristic cubic, their classic approximations and the free response (course notes "
                 "§10, after Paglione & Zanardi and Etkin & Reid).",
                 "phugoid"};
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text());
    bool strict = false;
    app.add_flag("--strict", strict,
                 "make input warnings (a bare number that is implausible in SI units) errors, exit status 2");
    app.fallthrough();  // --strict may also follow the command
    app.footer("Run 'phugoid COMMAND --help' for a command's options, 'phugoid keys' for the case-file keys,\n"
               "'phugoid units' for the units, 'phugoid columns' for the output columns, 'man phugoid' for all.\n"
               "Exit status: 0 ok, 1 I/O error, 2 bad command line or input, 3 no trim, 4 sweep with failed points.");

    AnalyzeOptions analyze;
    CLI::App* analyze_cmd = setup_analyze(app, analyze);
    AtmosphereOptions atmosphere;
    CLI::App* atmosphere_cmd = setup_atmosphere(app, atmosphere);
    ResponseOptions response;
    CLI::App* response_cmd = setup_response(app, response);
    StepOptions step;
    CLI::App* step_cmd = setup_step(app, step);
    SweepOptions sweep;
    CLI::App* sweep_cmd = setup_sweep(app, sweep);
    ColumnsOptions columns;
    CLI::App* columns_cmd = setup_columns(app, columns);
    KeysOptions keys;
    CLI::App* keys_cmd = setup_keys(app, keys);
    UnitsOptions units;
    CLI::App* units_cmd = setup_units(app, units);
    InitOptions init;
    CLI::App* init_cmd = setup_init(app, init);

    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e, s.out, s.err);
        return code == 0 ? exit_ok : exit_bad_input;
    }

    const io::WarningScope warnings([&](const io::InputError& w) {
        if (strict) throw io::InputError(w.where(), w.key_path(), w.message() + " (an error under --strict)");
        s.err << "phugoid: warning: " << w.what() << '\n';
    });
    try {
        if (analyze_cmd->parsed()) return run_analyze(analyze, s);
        if (atmosphere_cmd->parsed()) return run_atmosphere(atmosphere, s);
        if (response_cmd->parsed()) return run_response(response, s);
        if (step_cmd->parsed()) return run_step(step, s);
        if (sweep_cmd->parsed()) return run_sweep(sweep, s);
        if (columns_cmd->parsed()) return run_columns(columns, s);
        if (keys_cmd->parsed()) return run_keys(keys, s);
        if (units_cmd->parsed()) return run_units(units, s);
        if (init_cmd->parsed()) return run_init(init, s);
    } catch (const io::InputError& e) {
        s.err << "phugoid: error: " << e.what() << '\n';
        return exit_bad_input;
    } catch (const io::IoError& e) {
        s.err << "phugoid: error: " << e.what() << '\n';
        return exit_io_error;
    }
    return exit_bad_input;
}

}  // namespace phugoid::cli
