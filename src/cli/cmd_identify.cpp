// phugoid identify: the phugoid measured from a flight-test record, beside the tool's predictions.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "cli/plot_identify_script.hpp"
#include "core/analysis.hpp"
#include "core/atmosphere.hpp"
#include "core/identify_run.hpp"
#include "core/reduced_phugoid.hpp"
#include "io/case_loader.hpp"
#include "io/case_schema.hpp"
#include "io/flight_test.hpp"
#include "io/i18n.hpp"
#include "io/input_error.hpp"
#include "io/input_warning.hpp"
#include "io/render_identify.hpp"

namespace phugoid::cli {

void setup_identify(CLI::App& cmd, IdentifyOptions& o) {
    add_case_arguments(cmd, o.files, o.overrides,
                       "case files (YAML) merged in order, with a flight_test: section (and optionally aircraft: and "
                       "condition:, for the predictions); - reads standard input",
                       "override a key after the files are merged, e.g. --set flight_test.window=auto (repeatable)");
    cmd.add_option("--method", o.method,
                   "the headline estimate, which the level and the comparison use: ls (the joint least-squares "
                   "fit, default), peaks (the log decrement of the first joint channel), equation-error (the CG "
                   "model's A identified); every other estimate is reported too")
        ->transform(one_of({"ls", "peaks", "equation-error", "output-error"}));
    cmd.add_option("--table", o.table,
                   "summary (one row per estimate, default), fit (the joint fit's time series: measured, fitted, "
                   "baseline, residual) or comparison (measured vs models): the CSV's rows, or with a table that "
                   "table alone; not with JSON")
        ->transform(one_of({"summary", "fit", "comparison"}));
    cmd.add_option("--plot", o.plot,
                   "also draw the joint fit (data, fit and baseline above, residual below, per channel) with gnuplot "
                   "into this file: .svg, .png or .pdf");
    add_precision_option(cmd, o.precision);
    add_output_options(cmd, o.output);
    add_decimal_comma_option(cmd, o.output);
    cmd.footer(
        "Examples:\n"
        "  phugoid identify configs/lab-airplane-flight.yaml\n"
        "  phugoid identify configs/lab-airplane-flight.yaml --plot fit.svg\n"
        "  phugoid identify configs/lab-airplane-flight.yaml --format json\n"
        "  phugoid identify configs/lab-airplane-flight.yaml --table fit --format csv > fit.csv\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input or bad recording, 5 identification refused (the data do "
        "not support an answer, or a warning under --strict).");
}

namespace {

using identify::Channel;

Channel channel_of(io::Quantity q) {
    switch (q) {
        case io::Quantity::speed: return identify::speed;
        case io::Quantity::altitude: return identify::altitude;
        case io::Quantity::pitch: return identify::pitch;
        default: return identify::alpha;
    }
}

std::optional<double> mode_value(const std::optional<double>& x) { return x; }

// The phugoid of every model the case allows, at the test's condition.
// Without a condition in the case, the record's: its mean pressure altitude and reference speed, with
// the record's ISA offset (from its temperature column, else flight_test.isa_offset).
std::optional<io::Prediction> predictions(const Case& c, const identify::Run& run, double gravity, double record_isa_offset_K,
                                          std::vector<std::string>& extra_warnings) {
    io::Prediction p;
    if (!c.aircraft && !c.linear_model) {
        // No model: Lanchester's phugoid needs only V0 (its damping needs a trim, so is absent).
        if (!run.reference_speed_mps) return std::nullopt;
        p.speed_mps = *run.reference_speed_mps;
        p.altitude_m = run.has_altitude ? run.mean_altitude_m : 0.0;
        const Lanchester l = lanchester(p.speed_mps, gravity, std::nullopt, std::nullopt);
        p.rows.push_back({"lanchester", l.natural_frequency_rad_s, l.damping_ratio, l.period_s});
        if (run.equation_error && run.equation_error->natural_frequency)
            p.rows.push_back({"equation_error", run.equation_error->natural_frequency, run.equation_error->damping_ratio,
                              run.equation_error->period_s});
        return p;
    }
    Case at = c;
    at.perturbations.clear();
    if (c.aircraft && !c.condition) {
        if (!run.reference_speed_mps || !run.has_altitude) return std::nullopt;
        Condition cond;
        cond.altitude_m = run.mean_altitude_m;
        cond.speed_mps = *run.reference_speed_mps;
        cond.gravity_mps2 = gravity;
        cond.isa_offset_K = record_isa_offset_K;
        at.condition = cond;
    }
    p.from_case = c.condition.has_value();
    const Analysis an = analyze(at);
    if (an.atmosphere) p.altitude_m = an.atmosphere->altitude_m;
    if (at.condition) p.isa_offset_K = at.condition->isa_offset_K;
    if (an.trim) p.speed_mps = an.trim->speed_mps;
    else if (an.model) p.speed_mps = an.model->speed_mps;
    if (p.from_case && run.reference_speed_mps && an.trim) {
        const double dV = std::abs(an.trim->speed_mps - *run.reference_speed_mps) / *run.reference_speed_mps;
        const double dH = run.has_altitude ? std::abs(p.altitude_m - run.mean_altitude_m) : 0.0;
        if (dV > 0.03 || dH > 150.0)
            extra_warnings.push_back(fmt::format(
                "condition_mismatch: the case's condition ({} m, {} m/s) differs from the record's ({} m, {} m/s)",
                io::format_significant(p.altitude_m, 5), io::format_significant(p.speed_mps, 5),
                io::format_significant(run.mean_altitude_m, 5), io::format_significant(*run.reference_speed_mps, 5)));
    }
    if (an.ok() && an.roots.kind == RootsKind::oscillatory) {
        const double wn = std::hypot(an.roots.a, an.roots.b);
        p.rows.push_back({"cg", wn, -an.roots.a / wn, 2.0 * std::numbers::pi / an.roots.b});
        if (an.shapes.phugoid) {
            p.H_over_V = an.shapes.phugoid->H_over_V;
            p.phase_H_minus_V_deg = an.shapes.phugoid->phase_H_minus_V_deg;
        }
    }
    if (an.full && an.full->ok()) {
        const FullAnalysis& f = *an.full;
        auto mode_row = [&](const char* name, const Mode& m) {
            p.rows.push_back({name, mode_value(m.natural_frequency_rad_s), mode_value(m.damping_ratio), mode_value(m.period_s)});
        };
        mode_row("full", f.modes.phugoid);
        if (f.quasi_static) mode_row("quasi_static", f.quasi_static->model.phugoid);
        if (f.quasi_static_1) mode_row("quasi_static_1", f.quasi_static_1->phugoid);
        p.rows.push_back({"phillips", f.phillips.natural_frequency_rad_s, f.phillips.damping_ratio, f.phillips.period_s});
    }
    const double V = p.speed_mps > 0.0 ? p.speed_mps : run.reference_speed_mps.value_or(0.0);
    if (V > 0.0) {
        const Lanchester l = lanchester(V, gravity, an.trim ? std::optional(an.trim->CL) : std::nullopt,
                                        an.trim ? std::optional(an.trim->CD) : std::nullopt);
        p.rows.push_back({"lanchester", l.natural_frequency_rad_s, l.damping_ratio, l.period_s});
    }
    if (run.equation_error && run.equation_error->natural_frequency)
        p.rows.push_back({"equation_error", run.equation_error->natural_frequency, run.equation_error->damping_ratio,
                          run.equation_error->period_s});
    return p;
}

// The executable `name` on PATH, if any.
std::optional<std::filesystem::path> on_path(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (path == nullptr) return std::nullopt;
    std::string_view rest(path);
    while (!rest.empty()) {
        const std::size_t colon = rest.find(':');
        const std::string dir(rest.substr(0, colon));
        rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
        const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return std::nullopt;
}

// Writes the fit table and the script to a scratch folder and runs gnuplot on them.
void draw_fit(const io::IdentifyReport& report, const std::string& plot) {
    const std::string ext = std::filesystem::path(plot).extension().string();
    if (ext != ".svg" && ext != ".png" && ext != ".pdf")
        throw io::InputError({"--plot", 0, 0}, "", fmt::format("expected a file ending in .svg, .png or .pdf, got {}", io::in_quotes(plot)));
    const auto gnuplot = on_path("gnuplot");
    if (!gnuplot) throw io::IoError("--plot: gnuplot not found on PATH (Debian: apt-get install gnuplot-nox)");
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / fmt::format("phugoid-plot-{}", ::getpid());
    fs::create_directories(dir);
    const fs::path data = dir / "fit.csv", script = dir / "plot-identify.gp";
    {
        std::ofstream d(data), g(script);
        d << io::to_csv(io::identify_fit_table(report));
        g << plot_identify_script;
        if (!d || !g) throw io::IoError(fmt::format("--plot: cannot write to {}", dir.string()));
    }
    std::vector<std::string> names;
    for (identify::Channel c : report.input->joint) names.emplace_back(io::channel_name(c));
    const auto& f = report.run->joint;
    std::string title = report.name;
    if (f.ok())
        title += fmt::format(", wn {} [{}, {}] rad/s, zeta {} [{}, {}], T {} s",
                             io::format_significant(f.estimate.values[identify::q_natural_frequency], 5),
                             io::format_significant(f.ci_coloured(identify::q_natural_frequency)[0], 5),
                             io::format_significant(f.ci_coloured(identify::q_natural_frequency)[1], 5),
                             io::format_significant(f.estimate.values[identify::q_damping_ratio], 3),
                             io::format_significant(f.ci_coloured(identify::q_damping_ratio)[0], 3),
                             io::format_significant(f.ci_coloured(identify::q_damping_ratio)[1], 3),
                             io::format_significant(f.estimate.values[identify::q_period], 5));
    auto quoted = [](const std::string& x) {
        std::string q = "'";
        for (char ch : x) q += ch == '\'' ? std::string("''") : std::string(1, ch);
        return q + "'";
    };
    const std::string vars = fmt::format("data={}; out={}; channels={}; title={}; lang={}", quoted(data.string()),
                                         quoted(fs::absolute(plot).string()), quoted(fmt::format("{}", fmt::join(names, " "))),
                                         quoted(title), io::current_language() == io::Language::pt ? "'pt'" : "'en'");
    const pid_t pid = ::fork();
    if (pid == 0) {
        const std::string g = gnuplot->string(), s = script.string();
        ::execl(g.c_str(), g.c_str(), "-e", vars.c_str(), s.c_str(), static_cast<char*>(nullptr));
        ::_exit(127);
    }
    int status = 0;
    if (pid > 0) ::waitpid(pid, &status, 0);
    std::error_code ec;
    fs::remove_all(dir, ec);
    if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw io::IoError(fmt::format("--plot: gnuplot failed writing {}", plot));
}

}  // namespace

int run_identify(const IdentifyOptions& o, Streams s) {
    if (o.method == "output-error")
        throw io::InputError({"--method", 0, 0}, "",
                             "output-error is not implemented yet: use ls (default), peaks or equation-error");
    io::CaseTree tree = case_tree_of(o.files, o.overrides);
    const Case c = io::to_case(tree.root, tree.default_name, io::ModelRequirement::optional);
    const io::Entry* ft = io::find_entry(tree.root, io::keys::flight_test);
    if (ft == nullptr)
        throw io::InputError(tree.root.where, "",
                             "missing required key \"flight_test\" (the recording: file, columns, units, window)");
    const io::FlightTestSpec spec = io::read_flight_test(ft->value, std::string(io::keys::flight_test));
    io::Recording rec = io::read_recording(spec);
    const io::Window window = io::select_window(spec, rec);
    const double isa_offset = spec.isa_offset_K.value_or(c.condition ? c.condition->isa_offset_K : 0.0);
    io::convert_calibrated_airspeed(spec, rec, window, isa_offset);

    const Format format = resolve_format(o.output, s.stdout_is_terminal);
    if (format == Format::json && o.table != "summary")
        throw io::InputError({"--table", 0, 0}, "", "applies to CSV, TSV and the table only: the JSON holds every estimate");
    check_csv_only_options(format, o.precision, o.output);

    identify::RunInput in;
    const auto first = static_cast<std::ptrdiff_t>(window.first), end = static_cast<std::ptrdiff_t>(window.last) + 1;
    in.times_s.assign(rec.time_s.begin() + first, rec.time_s.begin() + end);
    for (io::Quantity q : {io::Quantity::speed, io::Quantity::altitude, io::Quantity::pitch, io::Quantity::alpha}) {
        const std::vector<double>& v = rec.values[static_cast<std::size_t>(q)];
        if (v.empty()) continue;
        in.samples[channel_of(q)] = Eigen::Map<const Eigen::VectorXd>(v.data() + first, end - first);
    }
    for (io::Quantity q : spec.channels) in.channels.push_back(channel_of(q));
    for (io::Quantity q : spec.joint) in.joint.push_back(channel_of(q));
    in.drift = spec.drift;
    in.gravity_mps2 = c.condition ? c.condition->gravity_mps2 : constants::g0_mps2;
    if (c.condition && c.condition->speed_mps) in.condition_speed_mps = *c.condition->speed_mps;
    // Pressure-altitude deviations to real height (dz = (T/T_ISA) dH), with the temperature column,
    // else the ISA offset of flight_test (else of the condition).
    const std::optional<io::WindowTemperature> temperature = io::window_temperature(rec, window, isa_offset);
    if (temperature) in.height_scale = temperature->height_scale();
    const identify::Run run = identify::identify_run(in);

    const io::Headline method = o.method == "peaks" ? io::Headline::peaks
                                : o.method == "equation-error" ? io::Headline::equation_error
                                                               : io::Headline::ls;
    io::IdentifyReport report;
    report.name = c.name;
    report.spec = &spec;
    report.recording = &rec;
    report.window = &window;
    report.run = &run;
    report.input = &in;
    report.headline = io::headline_of(run, method, in.joint);
    std::vector<std::string> extra;
    report.prediction = predictions(c, run, in.gravity_mps2, temperature ? temperature->isa_offset_K() : isa_offset, extra);

    // Refusals: the headline estimate does not exist (exit 5, with the reason and what to change).
    if (!report.headline.natural_frequency) {
        std::string reason;
        if (method == io::Headline::ls) reason = fmt::format("{}: {}", io::fit_status_code(run.joint.status), io::fit_refusal_text(run.joint));
        else if (method == io::Headline::peaks) reason = "too_few_extrema: fewer than 3 extrema of the smoothed deviation";
        else reason = "the equation-error model has no oscillatory pair (or needs the speed and altitude channels)";
        s.err << fmt::format("phugoid identify: error: {}: identification refused: {}\n", spec.file, reason);
        return exit_identification_refused;
    }
    for (const identify::Warning& w : run.warnings)
        extra.push_back(fmt::format("{}: {}", io::warning_code(w.code), io::warning_text(w, run, false)));
    for (const std::string& w : extra) s.err << "phugoid identify: warning: " << w << '\n';
    if (!extra.empty() && io::warnings_are_errors()) {
        s.err << "phugoid identify: error: identification refused: a warning under --strict\n";
        return exit_identification_refused;
    }
    write_rendered({[&] {
                        if (o.table == "fit") return io::to_text(io::identify_fit_table(report), io::table_digits());
                        if (o.table == "comparison") return io::to_text(io::identify_comparison_table(report), io::table_digits());
                        return io::identify_text(report);
                    },
                    [&] {
                        if (o.table == "fit") return io::identify_fit_table(report);
                        if (o.table == "comparison") return io::identify_comparison_table(report);
                        return io::identify_summary_table(report);
                    },
                    [&] {
                        nlohmann::json j = io::identify_json(report);
                        for (const std::string& w : extra)
                            if (w.rfind("condition_mismatch", 0) == 0)
                                j["warnings"].push_back({{"code", "condition_mismatch"}, {"message", w.substr(20)}});
                        return j;
                    }},
                   o.precision, o.output, s);
    if (!o.plot.empty()) draw_fit(report, o.plot);
    return exit_ok;
}

Command identify_command() {
    return make_command<IdentifyOptions>(
        "identify",
        "The phugoid measured from a flight-test record (flight_test: section): damped-sinusoid least squares "
        "per channel and joint, with white and coloured 95 % intervals, the log decrement, the CG model's A by "
        "equation error, diagnostics, the MIL-F-8785C level, and every prediction of the tool beside it.",
        setup_identify, run_identify);
}

}  // namespace phugoid::cli
