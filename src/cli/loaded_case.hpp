// The case files and --set of every command that reads a case, and the case of a history command
// (phugoid response, phugoid step), loaded and analysed for the model its --model option asks for,
// and the full model of it.
#pragma once

#include <string>
#include <vector>

#include "cli/app.hpp"
#include "core/analysis.hpp"
#include "core/case.hpp"
#include "core/full_analysis.hpp"
#include "io/case_loader.hpp"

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
