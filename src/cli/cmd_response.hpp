// phugoid response: time histories of the free response (notes §10.3), linear and nonlinear.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/option_checks.hpp"  // the checks of the options that setup_x declares
#include "cli/output.hpp"
#include "core/analysis.hpp"
#include "core/case.hpp"
#include "core/full_analysis.hpp"
#include "core/time_grid.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

struct ResponseOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;  // --set KEY=VALUE
    std::size_t perturbation = 1;        // 1-based
    std::string t_end;                   // empty: the default horizon
    std::string dt;                      // empty: the default step
    bool nonlinear = false;
    std::string model = "cg";            // "cg" (the notes' point-mass model) or "full" (5 states)
    double tolerance = 1e-10;            // the integrator's relative tolerance
    int precision = 0;                   // CSV significant digits; 0: round-trip
    OutputOptions output;
};
CLI::App* setup_response(CLI::App& app, ResponseOptions& options);
int run_response(const ResponseOptions& options, Streams streams);

// Shared by response and step.

// The help text of --t-end and --dt's defaults.
extern const char* const time_grid_help;

// The grid from --t-end and --dt (each optional, with units), or nullopt for the default; checked:
// both > 0 and finite, dt <= t_end, at most max_grid_points samples. Throws io::InputError
// naming the option.
std::optional<TimeGrid> grid_from_options(const std::string& t_end, const std::string& dt, const Roots& roots);

// Loads the case and analyses it; a no-trim case is reported on `err` and gives exit_no_trim.
struct LoadedCase {
    Case c;
    Analysis analysis;
};
// `model` is --model's value: a stability_derivatives case needs "etkin" (and "etkin" needs one).
LoadedCase load_and_analyze(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
                            const std::string& model);
int report_no_trim(const LoadedCase& loaded, const std::vector<std::string>& files, Streams streams);

// The full model of a loaded, trimmed case (--model full). Throws io::InputError (exit 2) when the
// aircraft has no pitch data or the full model is singular.
FullAnalysis full_model_of(const LoadedCase& loaded, const std::vector<std::string>& files);

// The --model option of response and step; `etkin`: the command takes Etkin & Reid's form too.
void add_model_option(CLI::App& cmd, std::string& model, bool etkin);

// The source label of an input error about the case as a whole: the files joined with " + ".
std::string files_label(const std::vector<std::string>& files);

}  // namespace phugoid::cli
