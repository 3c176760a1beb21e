// phugoid export: the linear models of a case as an Octave/MATLAB or python-control script, JSON or
// CSV (docs/export.md). The models and their transfer functions are io/export_model's; this file
// reads the case as analyze does and picks the writer.
#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "io/export_model.hpp"
#include "io/input_error.hpp"
#include "io/render_full_report.hpp"
#include "io/trim_warnings.hpp"

namespace phugoid::cli {

void setup_export(CLI::App& cmd, ExportOptions& o) {
    cmd.add_option("format", o.format,
                   "octave (or matlab: the same script, for GNU Octave's control package and MATLAB's Control "
                   "System Toolbox), python (python-control), json or csv")
        ->required()
        ->transform(one_of({"octave", "matlab", "python", "json", "csv"}));
    add_case_arguments(cmd, o.files, o.overrides,
                       "case files (YAML), merged in order as analyze merges them; - reads standard input",
                       "override a key after the files are merged, as for analyze (repeatable)");
    std::vector<std::string> models{"all"};
    for (std::string_view m : io::export_model_names()) models.emplace_back(m);
    cmd.add_option("--model", o.model,
                   "the model to write: full (5 states, with pitch data), cg (the notes' 3 states), etkin (Etkin & "
                   "Reid's 4 states, a case of stability_derivatives), dimensional (the 4 states of a case of "
                   "dimensional_derivatives) or all (default: every model the case has)")
        ->transform(one_of(models));
    cmd.add_option("--table", o.table,
                   "CSV only: matrices (default; one line per entry of A, B, C, D) or transfer_functions (one line "
                   "per coefficient, zero, pole, gain and DC gain)")
        ->transform(one_of({"matrices", "transfer_functions"}));
    cmd.add_option("-o,--output", o.output.path,
                   "write to this file instead of standard output; written atomically (a failed run leaves no "
                   "partial file)");
    add_decimal_comma_option(cmd, o.output);
    cmd.footer(
        "Examples:\n"
        "  phugoid export octave configs/navion.yaml > navion.m && octave --no-gui -q navion.m\n"
        "  phugoid export python configs/navion.yaml --model full --output navion.py\n"
        "  phugoid export json configs/boeing-747-etkin.yaml\n"
        "  phugoid export csv configs/mirage-iii.yaml --table transfer_functions\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input (or a model the case does not have), 3 no trim.");
}

int run_export(const ExportOptions& o, Streams s) {
    const bool csv = o.format == "csv";
    if (!o.table.empty() && !csv)
        throw io::InputError({"--table", 0, 0}, "", "applies to export csv only: the other formats hold every table");
    if (o.output.decimal_comma && !csv)
        throw io::InputError({"--decimal-comma", 0, 0}, "", "applies to export csv only");
    LoadedCase loaded{case_of(o.files, o.overrides), {}};
    loaded.analysis = analyze(loaded.c);
    if (loaded.analysis.trim) io::warn_of_trim(loaded.c, *loaded.analysis.trim, {files_label(o.files), 0, 0});
    if (loaded.analysis.status != AnalysisStatus::ok) return report_no_trim(loaded, o.files, s);
    const std::vector<io::ExportModel> models = io::export_models(loaded.analysis, o.model, files_label(o.files));
    if (models.empty())
        throw io::InputError({files_label(o.files), 0, 0}, "", "the case has no linear model to export");

    const io::ExportHeader header{loaded.analysis.name,
                                  fmt::format("phugoid export {} {}", o.format, fmt::join(o.files, " ")),
                                  fmt::format("phugoid {}", PHUGOID_VERSION)};
    std::string text;
    if (o.format == "octave" || o.format == "matlab") {
        text = io::export_octave(header, models);
    } else if (o.format == "python") {
        text = io::export_python(header, models);
    } else if (o.format == "json") {
        text = io::export_json(header, models).dump(2) + "\n";
    } else {
        io::CsvOptions options;
        options.decimal_comma = o.output.decimal_comma;
        text = io::to_csv(o.table == "transfer_functions" ? io::export_transfer_functions_table(models)
                                                          : io::export_matrices_table(models),
                          options);
    }
    write_output(text, o.output, s.out);
    for (const std::string& w : io::analysis_warnings(loaded.c, loaded.analysis)) s.err << "phugoid: warning: " << w << '\n';
    return exit_ok;
}

Command export_command() {
    return make_command<ExportOptions>(
        "export",
        "The linear models (full, CG, Etkin & Reid's form) as state space with named states, inputs and outputs, "
        "and their transfer functions: an Octave/MATLAB or python-control script, JSON or CSV.",
        setup_export, run_export);
}

}  // namespace phugoid::cli
