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
    app.footer("Run 'phugoid COMMAND --help' for a command's options. Case-file keys and units: see README.md.\n"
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

    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e, s.out, s.err);
        return code == 0 ? exit_ok : exit_bad_input;
    }

    try {
        if (analyze_cmd->parsed()) return run_analyze(analyze, s);
        if (atmosphere_cmd->parsed()) return run_atmosphere(atmosphere, s);
        if (response_cmd->parsed()) return run_response(response, s);
        if (step_cmd->parsed()) return run_step(step, s);
        if (sweep_cmd->parsed()) return run_sweep(sweep, s);
        if (columns_cmd->parsed()) return run_columns(columns, s);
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
