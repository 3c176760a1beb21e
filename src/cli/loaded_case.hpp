// The case files and --set of every command that reads a case, and the case of a history command
// (phugoid response, phugoid step), loaded and analysed for the model its --model option asks for,
// and the full model of it.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "core/analysis.hpp"
#include "core/case.hpp"
#include "core/full_analysis.hpp"
#include "io/case_loader.hpp"
#include "io/render_response.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

// The positional case files (required; - reads standard input) and the repeatable --set KEY=VALUE,
// with each command's own help texts.
void add_case_arguments(CLI::App& cmd, std::vector<std::string>& files, std::vector<std::string>& overrides,
                        const std::string& files_help, const std::string& set_help);
// The files merged in order, then the overrides (io::load_case_tree, io::load_case).
io::CaseTree case_tree_of(const std::vector<std::string>& files, const std::vector<std::string>& overrides);
Case case_of(const std::vector<std::string>& files, const std::vector<std::string>& overrides);

// Loads the case and analyses it; a no-trim case is reported on `err` and gives exit_no_trim.
struct LoadedCase {
    Case c;
    Analysis analysis;
};
// `model` is --model's value: a stability_derivatives case needs "etkin", a dimensional_derivatives
// case "dimensional" (and each of them needs its case).
LoadedCase load_and_analyze(const std::vector<std::string>& files, const std::vector<std::string>& overrides,
                            const std::string& model);
int report_no_trim(const LoadedCase& loaded, const std::vector<std::string>& files, Streams streams);

// The full model of a loaded, trimmed case (--model full). Throws io::InputError (exit 2) when the
// aircraft has no pitch data or the full model is singular.
FullAnalysis full_model_of(const LoadedCase& loaded, const std::vector<std::string>& files);

// The --model option of response and step: cg, full, etkin or dimensional.
void add_model_option(CLI::App& cmd, std::string& model);

// The model in a message's words: "the full model", "Etkin & Reid's form", ...
std::string model_words(const std::string& model);

// A 4-state form of a loaded case (--model etkin or dimensional; core/four_state.hpp): the form with
// its states' names, the case's section that gives it, and why the case cannot step each control
// (empty: it can), for the messages of response and step.
struct FourStateCase {
    io::FourStateView view;
    std::string section;  // stability_derivatives, dimensional_derivatives
    std::array<std::string, 2> control_missing;
};
bool is_four_state_model(const std::string& model);
// Precondition: load_and_analyze(..., model) with is_four_state_model(model).
FourStateCase four_state_of(const LoadedCase& loaded, const std::string& model, const std::vector<std::string>& files);

// The source label of an input error about the case as a whole: the files joined with " + ".
std::string files_label(const std::vector<std::string>& files);

}  // namespace phugoid::cli
