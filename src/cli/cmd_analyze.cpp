#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/outcome_text.hpp"
#include "io/render.hpp"
#include "io/render_full_report.hpp"
#include "io/sweep_output.hpp"
#include "io/trim_warnings.hpp"

namespace phugoid::cli {

void setup_analyze(CLI::App& cmd, AnalyzeOptions& o) {
    add_case_arguments(cmd, o.files, o.overrides,
                       "case files (YAML), merged in order: a later file overrides keys of an earlier one, so an "
                       "aircraft file and a flight-condition file can be given separately; - reads standard input",
                       "override a key after the files are merged, e.g. --set condition.altitude=\"30000 ft\" "
                       "--set aircraft.engine=turbofan (repeatable)");
    cmd.add_option("--table", o.table,
                   "summary (one row per case, default) or responses (the free-response coefficients, one row "
                   "per perturbation and variable): the CSV's rows, or with a table that table alone instead of "
                   "the report; not with JSON, which holds both")
        ->transform(one_of({"summary", "responses"}));
    cmd.add_option("--columns", o.columns,
                   "the summary's columns to write, in this order, comma-separated (default: all; 'phugoid "
                   "columns' lists them): the CSV's or TSV's, or with a table that table alone instead of the "
                   "report; not with JSON or --table responses")
        ->delimiter(',');
    add_precision_option(cmd, o.precision);
    add_output_options(cmd, o.output);
    add_decimal_comma_option(cmd, o.output);
    cmd.footer(
        "Examples:\n"
        "  phugoid analyze configs/mirage-iii.yaml\n"
        "  phugoid analyze configs/mirage-iii-aircraft.yaml configs/sea-level-200mps.yaml\n"
        "  phugoid analyze configs/mirage-iii.yaml --set condition.altitude=\"12 km\" --format json\n"
        "  phugoid analyze configs/airbus-linear.yaml --format csv --table responses > responses.csv\n"
        "  phugoid analyze configs/mirage-iii.yaml --columns name,s1,period_s,damping_ratio --format tsv\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input, 3 no trim (infeasible flight condition).");
}

int run_analyze(const AnalyzeOptions& o, Streams s) {
    const Case c = case_of(o.files, o.overrides);

    const bool responses = o.table == "responses";
    const Format format = resolve_format(o.output, s.stdout_is_terminal);
    if (responses && format == Format::json)
        throw io::InputError({"--table", 0, 0}, "",
                             "applies to CSV, TSV and the table only: the JSON holds the summary and the responses");
    // --columns as sweep's (the same names, checks and suggestions), checked before the analysis.
    std::vector<const io::Column*> chosen;
    if (!o.columns.empty()) {
        if (responses)
            throw io::InputError({"--columns", 0, 0}, "",
                                 "picks the summary's columns, not those of --table responses (always all of them)");
        if (format == Format::json)
            throw io::InputError({"--columns", 0, 0}, "",
                                 "applies to CSV, TSV and the table only: the JSON holds every quantity, by name");
        for (const io::SweepColumn& column : io::sweep_columns({}, o.columns, io::full_model_case(c)))
            chosen.push_back(column.column);
    }
    const Analysis an = analyze(c);
    // Before any output: under --strict a trim outside the models' range is an error (exit 2).
    if (an.trim) io::warn_of_trim(c, *an.trim, {fmt::format("{}", fmt::join(o.files, " + ")), 0, 0});
    write_rendered({[&] {
                        if (responses) return io::to_text(io::responses_table(an), io::table_digits());
                        if (!chosen.empty()) return io::to_text(io::summary_table({&an}, chosen), io::table_digits());
                        return io::analysis_text(c, an);
                    },
                    [&] {
                        if (responses) return io::responses_table(an);
                        return chosen.empty() ? io::summary_table({&an}) : io::summary_table({&an}, chosen);
                    },
                    [&] { return io::analysis_json(an); }},
                   o.precision, o.output, s);
    for (const std::string& w : io::analysis_warnings(c, an)) s.err << "phugoid: warning: " << w << '\n';
    if (an.status != AnalysisStatus::ok) {
        const bool too_slow = an.trim->status == TrimStatus::alpha_above_max && an.trim_limits &&
                              an.trim_limits->min_speed_mps;
        s.err << fmt::format("phugoid: error: {}: no trim at H = {} m, V = {} m/s: {}{}\n", fmt::join(o.files, " + "),
                             io::format_significant(an.atmosphere->altitude_m, 6),
                             io::format_significant(an.trim->speed_mps, 6), io::analysis_failure_text(an, false),
                             too_slow ? fmt::format("; the least speed that trims at alpha_max is {} m/s",
                                                    io::format_significant(*an.trim_limits->min_speed_mps, 6))
                                      : std::string());
    }
    return exit_code(an.status);
}

ExitCode exit_code(AnalysisStatus status) {
    switch (status) {
        case AnalysisStatus::ok: return exit_ok;
        case AnalysisStatus::no_trim:
        case AnalysisStatus::overflow: return exit_no_trim;
    }
    return exit_no_trim;
}

Command analyze_command() {
    return make_command<AnalyzeOptions>(
        "analyze",
        "Trim, linear model (A, B), characteristic equation, exact roots beside the notes' approximations, "
        "mode characteristics and shapes, and the free response to each perturbation of the case.",
        setup_analyze, run_analyze);
}

}  // namespace phugoid::cli
