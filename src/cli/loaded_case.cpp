#include "cli/loaded_case.hpp"

#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/number_format.hpp"
#include "io/outcome_text.hpp"
#include "io/trim_warnings.hpp"

namespace phugoid::cli {

std::string files_label(const std::vector<std::string>& files) { return fmt::format("{}", fmt::join(files, " + ")); }

void add_case_arguments(CLI::App& cmd, std::vector<std::string>& files, std::vector<std::string>& overrides,
                        const std::string& files_help, const std::string& set_help) {
    cmd.add_option("files", files, files_help)->required();
    cmd.add_option("--set", overrides, set_help)->allow_extra_args(false);
}

namespace {
std::pair<std::vector<io::CaseSource>, std::vector<io::Override>> sources_of(const std::vector<std::string>& files,
                                                                             const std::vector<std::string>& overrides) {
    std::pair<std::vector<io::CaseSource>, std::vector<io::Override>> out;
    for (const std::string& f : files) out.first.push_back({f});
    for (const std::string& a : overrides) out.second.push_back({a});
    return out;
}
}  // namespace

io::CaseTree case_tree_of(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
    const auto [sources, sets] = sources_of(files, overrides);
    return io::load_case_tree(sources, sets);
}

Case case_of(const std::vector<std::string>& files, const std::vector<std::string>& overrides) {
    const auto [sources, sets] = sources_of(files, overrides);
    return io::load_case(sources, sets);
}

LoadedCase load_and_analyze(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
                            const std::string& model) {
    LoadedCase loaded{case_of(files, overrides), {}};
    if (loaded.c.stability_derivatives && model != "etkin") {
        throw io::InputError({files_label(files), 0, 0}, "stability_derivatives",
                             "the case is Etkin & Reid's stability-axis form: phugoid response and step take it "
                             "with --model etkin (the CG and full models need aircraft and condition)");
    }
    if (loaded.c.dimensional_derivatives) {
        throw io::InputError({files_label(files), 0, 0}, "dimensional_derivatives",
                             "the case is given by its dimensional derivatives: phugoid analyze and sweep take it; "
                             "response and step do not yet");
    }
    if (!loaded.c.stability_derivatives && model == "etkin") {
        throw io::InputError({"--model", 0, 0}, "",
                             fmt::format("--model etkin needs a case given by its stability_derivatives, which {} is "
                                         "not",
                                         files_label(files)));
    }
    loaded.analysis = analyze(loaded.c);
    // Before any output: under --strict a trim outside the models' range is an error (exit 2).
    if (loaded.analysis.trim) io::warn_of_trim(loaded.c, *loaded.analysis.trim, {files_label(files), 0, 0});
    return loaded;
}

int report_no_trim(const LoadedCase& l, const std::vector<std::string>& files, Streams s) {
    s.err << fmt::format("phugoid: error: {}: no trim at H = {} m, V = {} m/s: {}\n", files_label(files),
                         io::format_significant(l.analysis.atmosphere->altitude_m, 6),
                         io::format_significant(l.analysis.trim->speed_mps, 6), io::analysis_failure_text(l.analysis, false));
    return exit_code(l.analysis.status);
}

FullAnalysis full_model_of(const LoadedCase& l, const std::vector<std::string>& files) {
    if (!l.c.aircraft || !l.c.aircraft->pitch)
        throw io::InputError({"--model", 0, 0}, "",
                             fmt::format("--model full needs the aircraft's pitch data (chord, pitch_inertia, Cm_alpha and "
                                         "Cm_q under aircraft:), which {} does not give",
                                         files_label(files)));
    FullAnalysis full = full_analysis(*l.c.aircraft, *l.c.aircraft->pitch, *l.c.condition, *l.analysis.atmosphere,
                                      *l.analysis.trim);
    if (!full.ok())
        throw io::InputError({files_label(files), 0, 0}, "aircraft",
                             io::full_model_failure_text(full.linearization, false));
    return full;
}

void add_model_option(CLI::App& cmd, std::string& model, bool etkin) {
    const std::string models =
        "cg: the notes' point-mass model (3 states); full: the rigid-body longitudinal model (5 states, needs the "
        "aircraft's pitch data; docs/model.md)";
    if (!etkin) {
        cmd.add_option("--model", model, models)->capture_default_str()->transform(one_of({"cg", "full"}));
        return;
    }
    cmd.add_option("--model", model,
                   models + "; etkin: Etkin & Reid's stability-axis form (4 states, a case given by its "
                            "stability_derivatives; linear only)")
        ->capture_default_str()
        ->transform(one_of({"cg", "full", "etkin"}));
}

}  // namespace phugoid::cli
