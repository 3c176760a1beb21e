#include "cli/cmd_sweep.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <ostream>
#include <thread>
#include <utility>
#include <vector>

#include <sched.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "cli/option_checks.hpp"
#include "core/sweep.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/input_warning.hpp"
#include "io/sweep_output.hpp"
#include "io/sweep_sink.hpp"
#include "io/sweep_spec.hpp"
#include "io/trim_warnings.hpp"

namespace phugoid::cli {
int available_cores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    const unsigned n = std::thread::hardware_concurrency();
    return n > 0 ? static_cast<int>(n) : 1;
}

void setup_sweep(CLI::App& cmd, SweepOptions& o) {
    cmd.add_option("files", o.files, "case files (YAML), merged in order as for analyze; - reads standard input")
        ->required();
    cmd.add_option("--vary", o.vary,
                   "KEY=SPEC, repeatable, the first one the outermost loop. SPEC: start:stop:step with the stop "
                   "included and an optional unit after it (condition.altitude=\"0:40000:1000 ft\"), or a comma "
                   "list (aircraft.engine=rocket,ramjet; \"condition.altitude=0,3000,6000 ft\": a unit after the "
                   "last item applies to the bare numbers before it). Any quantity key of the case file, "
                   "aircraft.engine, condition.atmosphere or name. The key's column holds the value in SI "
                   "units (as a bare number in a case file), or the text of a preset, model or name; a key "
                   "varied with a unit has a second column KEY_UNIT in that unit, the unit named with letters, digits "
                   "and _ only, one name per unit (condition.altitude_ft, condition.speed_kmh, "
                   "aircraft.CL_alpha_per_deg; 'phugoid units --format csv' gives each)")
        ->required()
        ->allow_extra_args(false);
    cmd.add_option("--set", o.overrides, "override a key before the sweep, as for analyze (repeatable)")
        ->allow_extra_args(false);
    cmd.add_option("--columns", o.columns,
                   "the columns to write, in this order, comma-separated (default: the varied keys, then "
                   "analyze's CSV columns; 'phugoid columns' lists them all)")
        ->delimiter(',');
    cmd.add_option("--precision", o.precision,
                   "significant digits, correctly rounded (default: shortest round-trip; table: 6); not with JSON "
                   "(exact)")
        ->transform(whole_number(1, 17, "significant digits"));
    cmd.add_flag("--no-header", o.no_header, "no header row (CSV, TSV) or headings (table)");
    cmd.add_flag("--decimal-comma", o.decimal_comma,
                 "CSV for spreadsheets in locales such as pt_BR: ';' between fields, ',' as the decimal mark and "
                 "every field with a comma quoted (\"0,015\"), as such a spreadsheet imports it with its default "
                 "settings (CSV also on a terminal)");
    cmd.add_option("--threads", o.threads, "threads computing the rows (default: the cores available)")
        ->transform(whole_number(1, 1024));
    cmd.add_option("--shard", o.shard,
                   "K/N: only the K-th of N contiguous blocks of the points (csv, tsv, json), for GNU parallel or a "
                   "Slurm array; shard 1 alone writes the header, so the N outputs concatenated are the whole sweep");
    add_output_options(cmd, o.output);
    cmd.footer(
        "--format json writes JSON lines: one object per point, keys as the CSV header, null where a CSV field "
        "is empty. A table is aligned in blocks of 1024 rows.\n"
        "Examples:\n"
        "  phugoid sweep configs/mirage-iii.yaml --vary condition.altitude=0:12000:3000 "
        "--vary condition.speed=100:250:5 --vary aircraft.engine=rocket,ramjet,subsonic_jet,turboprop\n"
        "  phugoid sweep configs/mirage-iii.yaml --vary \"condition.altitude=0:40000:1000 ft\" "
        "--columns altitude_m,s1,a,b,period_s --precision 6 --output sweep.csv\n"
        "  parallel phugoid sweep configs/mirage-iii.yaml --vary condition.speed=100:300:0.01 --shard {}/8 "
        "--output part{}.csv ::: 1 2 3 4 5 6 7 8; cat part?.csv > sweep.csv\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input, 4 some points failed (no trim; their rows are still "
        "written, with empty numeric fields and the reason in status; with --shard, of the shard's points).");
}

int run_sweep(const SweepOptions& o, Streams s) {
    const Case base = case_of(o.files, o.overrides);

    const std::vector<io::SweepAxis> axes = io::parse_axes(base, o.vary);
    std::vector<std::size_t> sizes;
    for (const io::SweepAxis& axis : axes) sizes.push_back(axis.size());
    const Grid grid(sizes);

    io::SweepFormatOptions format;
    const OutputOptions chosen{o.output.format, o.output.path, o.decimal_comma};
    const Format resolved = resolve_format(chosen, s.stdout_is_terminal);
    // One rule for every command: --decimal-comma is for CSV, --precision not for JSON (exact doubles).
    check_csv_only_options(resolved, o.precision, chosen);
    switch (resolved) {
        case Format::csv: format.format = io::SweepFormat::csv; break;
        case Format::tsv: format.format = io::SweepFormat::tsv; break;
        case Format::table: format.format = io::SweepFormat::table; break;
        case Format::json: format.format = io::SweepFormat::json_lines; break;
    }
    if (o.precision > 0) format.precision = o.precision;
    const io::Shard shard = o.shard ? io::parse_shard(*o.shard) : io::Shard{};
    if (o.shard && format.format == io::SweepFormat::table)
        throw io::InputError({"--shard", 0, 0}, "",
                             "applies to --format csv, tsv and json only (a table is aligned as a whole)");
    const auto points = io::shard_points(shard, grid.size());
    format.header = !o.no_header && shard.k == 1;
    format.decimal_comma = o.decimal_comma;
    const io::SweepFormatter formatter(io::sweep_columns(axes, o.columns, io::full_model_case(base)), format, axes);

    const auto threads = static_cast<std::size_t>(o.threads > 0 ? o.threads : available_cores());
    const std::size_t count = points.second - points.first;
    // A trim outside the models' range (above 30 deg with no alpha_max, a Mach number beyond the
    // polar) is known only once a point is trimmed: a warning after the rows, once per caveat;
    // under --strict an error before any row, from a first pass over the trims alone.
    if (io::warnings_are_errors()) {
        const io::TrimCaveatTally found = io::sweep_trim_caveats(base, axes, grid, points, threads);
        for (const io::InputError& w : io::sweep_trim_warnings(base, axes, grid, found, count)) io::warn(w);
    }

    const std::unique_ptr<io::SweepSink> sink = io::sweep_sink(o.output.path, s.out);
    // Progress only where someone watches it and the rows do not already show it (they go to a
    // file or a pipe, not to the same terminal).
    const bool watched = &s.err == &std::cerr && ::isatty(STDERR_FILENO) == 1 &&
                         (!o.output.path.empty() || !s.stdout_is_terminal);
    io::Progress progress(watched ? &s.err : nullptr, count);
    std::size_t failed = 0;
    io::TrimCaveatTally caveats;
    try {
        failed = io::stream_sweep(base, axes, grid, points, formatter, threads, *sink, progress, &caveats);
    } catch (const io::BrokenPipe&) {
        return exit_ok;
    }
    for (const io::InputError& w : io::sweep_trim_warnings(base, axes, grid, caveats, count)) io::warn(w);
    if (failed > 0) {
        s.err << fmt::format("phugoid: {} of {} points have no trim; their rows have empty numeric fields and the "
                             "reason in `status`\n",
                             failed, count);
        return exit_sweep_failures;
    }
    return exit_ok;
}

Command sweep_command() {
    return make_command<SweepOptions>(
        "sweep",
        "The analysis over the cartesian product of varied keys, one row per point (notes §10.4): the "
        "columns of `analyze --format csv`, after one column per varied key. Rows stream in order as "
        "they are computed, in constant memory.",
        setup_sweep, run_sweep);
}

}  // namespace phugoid::cli
