#include "cli/loaded_case.hpp"

#include <ostream>
#include <string_view>
#include <tuple>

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
    if (loaded.c.dimensional_derivatives && model != "dimensional") {
        throw io::InputError({files_label(files), 0, 0}, "dimensional_derivatives",
                             "the case is given by its dimensional derivatives: phugoid response and step take it "
                             "with --model dimensional (the CG and full models need aircraft and condition)");
    }
    for (const auto& [form, section, given] :
         {std::tuple{"etkin", "stability_derivatives", loaded.c.stability_derivatives.has_value()},
          std::tuple{"dimensional", "dimensional_derivatives", loaded.c.dimensional_derivatives.has_value()}})
        if (model == form && !given)
            throw io::InputError({"--model", 0, 0}, "",
                                 fmt::format("--model {} needs a case given by its {}, which {} is not", form, section,
                                             files_label(files)));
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

void add_model_option(CLI::App& cmd, std::string& model) {
    cmd.add_option("--model", model,
                   "cg: the notes' point-mass model (3 states); full: the rigid-body longitudinal model (5 states, "
                   "needs the aircraft's pitch data; docs/model.md); etkin: Etkin & Reid's stability-axis form (4 "
                   "states, a case given by its stability_derivatives; linear only); dimensional: the 4-state model "
                   "of a case given by its dimensional_derivatives (linear only)")
        ->capture_default_str()
        ->transform(one_of({"cg", "full", "etkin", "dimensional"}));
}

std::string model_words(const std::string& model) {
    if (model == "full") return "the full model";
    if (model == "etkin") return "Etkin & Reid's form";
    if (model == "dimensional") return "the dimensional-derivative model";
    return "the CG model";
}

bool is_four_state_model(const std::string& model) { return model == "etkin" || model == "dimensional"; }

FourStateCase four_state_of(const LoadedCase& l, const std::string& model, const std::vector<std::string>& files) {
    FourStateCase f;
    if (model == "etkin") {
        const StabilityDerivatives& d = *l.c.stability_derivatives;
        const EtkinAnalysis& an = *l.analysis.etkin;
        if (!an.ok()) throw io::InputError({files_label(files), 0, 0}, "stability_derivatives", io::etkin_failure_text(an, false));
        f.view = {etkin_form(d, an), io::history::etkin_names(d.speed_mps)};
        f.section = "stability_derivatives";
        for (const FourStateControl u : {u4_elevator, u4_throttle}) {
            const std::vector<std::string_view> missing = etkin_missing_control_derivatives(d, u);
            if (missing.empty()) continue;
            const bool elevator = u == u4_elevator;
            f.control_missing[static_cast<std::size_t>(u)] = fmt::format(
                "a step of {} needs the {} control derivatives {} (B), which the case does not give: missing {}",
                elevator ? "--delevator" : "--dthrust", elevator ? "elevator's" : "throttle's (per dF/F_e)",
                elevator ? "Cx_delta_e, Cz_delta_e and Cm_delta_e" : "Cx_delta_p, Cz_delta_p and Cm_delta_p",
                fmt::join(missing, ", "));
        }
        return f;
    }
    const DimensionalAnalysis& an = *l.analysis.dimensional;
    // The schema refuses 1 - Z_wdot = 0, the one way the analysis fails: never reached from a case file.
    if (!an.ok())
        throw io::InputError({files_label(files), 0, 0}, "dimensional_derivatives.Z_wdot",
                             "1 - Z_wdot = 0: the descriptor E is singular");
    f.view = {dimensional_form(an), io::history::dimensional_names(an.V_mps)};
    f.section = "dimensional_derivatives";
    if (!an.has_elevator)
        f.control_missing[u4_elevator] =
            "a step of --delevator needs the elevator's derivative M_de (with X_de and Z_de, 0 when absent), which "
            "the case does not give";
    f.control_missing[u4_throttle] =
        "dimensional derivatives carry no thrust control (X_dT, Z_dT, M_dT): a step of --dthrust is not possible; "
        "step the elevator with --delevator";
    return f;
}

}  // namespace phugoid::cli
