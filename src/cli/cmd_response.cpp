#include "cli/cmd_response.hpp"

#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "cli/time_grid_options.hpp"
#include "core/four_state_history.hpp"
#include "core/full_history.hpp"
#include "core/history.hpp"
#include "io/input_error.hpp"
#include "io/outcome_text.hpp"
#include "io/render_response.hpp"

namespace phugoid::cli {

namespace {

int run_response_full(const ResponseOptions& o, const LoadedCase& l, Streams s) {
    const FullAnalysis full = full_model_of(l, o.files);
    FullResponseRequest request;
    request.perturbation = o.perturbation - 1;
    request.grid = grid_from_options(o.t_end, o.dt, full_grid_roots(full.modes));
    request.nonlinear = o.nonlinear;
    request.tolerance = o.tolerance;
    const FullResponseRun run = full_response_run(l.c, *l.analysis.trim, full, request);
    write_rendered({[&] { return io::full_response_text(l.analysis, full, run, o.perturbation); },
                    [&] { return io::full_response_table(l.analysis, run); },
                    [&] { return io::full_response_json(l.analysis, full, run, o.perturbation); }},
                   o.precision, o.output, s);
    return exit_ok;
}

// A 4-state form (Etkin & Reid's, the dimensional derivatives'): the linear history of its states, no
// trim, no nonlinear equations.
int run_response_four_state(const ResponseOptions& o, const LoadedCase& l, Streams s) {
    const std::string form = model_words(o.model);
    if (o.nonlinear)
        throw io::InputError({"--nonlinear", 0, 0}, "",
                             fmt::format("{} has no nonlinear equations (its derivatives are all it gives): drop "
                                         "--nonlinear, or give the airplane as aircraft and condition",
                                         form));
    const FourStateCase f = four_state_of(l, o.model, o.files);
    const std::optional<Vector4d> x0 = four_state_perturbation(l.c.perturbations[o.perturbation - 1], f.view.form.speed_mps);
    if (!x0)
        throw io::InputError({files_label(o.files), 0, 0}, fmt::format("perturbations[{}].dH", o.perturbation - 1),
                             fmt::format("{} has no altitude state: its perturbation is a speed dV and a flight-path "
                                         "angle gamma (dH must be 0)",
                                         form));
    const FourStateResponseRun run =
        four_state_response_run(f.view.form, *x0, grid_from_options(o.t_end, o.dt, full_grid_roots(f.view.form.modes)));
    write_rendered({[&] { return io::four_state_response_text(l.analysis, f.view, run, o.perturbation); },
                    [&] { return io::four_state_response_table(f.view, run); },
                    [&] { return io::four_state_response_json(l.analysis, f.view, run, o.perturbation); }},
                   o.precision, o.output, s);
    return exit_ok;
}

}  // namespace

void setup_response(CLI::App& cmd, ResponseOptions& o) {
    add_case_arguments(cmd, o.files, o.overrides,
                       "case files (YAML), merged in order; - reads standard input",
                       "override a key after the files are merged (repeatable)");
    cmd.add_option("--perturbation", o.perturbation, "which perturbation of the case file (1-based)")
        ->capture_default_str()
        ->transform(whole_number_from(1, "the case's perturbations count from 1"));
    cmd.add_option("--t-end", o.t_end, "horizon, a time such as \"20 min\" or 1200 (default: see below)");
    cmd.add_option("--dt", o.dt, "output step, a time such as \"0.5 s\" or 0.5 (default: see below)");
    cmd.add_flag("--nonlinear", o.nonlinear,
                 "also integrate the nonlinear equations (1) (alpha and throttle fixed, thrust F_e (V/V_e)^n_V "
                 "(rho/rho_e)^n_rho, ISA density along the path); adds the *_nonlinear columns");
    cmd.add_option("--tolerance", o.tolerance,
                   "the integrator's relative tolerance (Dormand-Prince 5(4)); the default 1e-10 keeps the error "
                   "below 1e-8 of the motion's size")
        ->capture_default_str()
        ->transform(number_between(1e-14, 1e-3));
    add_model_option(cmd, o.model);
    add_precision_option(cmd, o.precision);
    add_output_options(cmd, o.output);
    add_decimal_comma_option(cmd, o.output);
    cmd.footer(
        std::string(time_grid_help) +
        "\n\nWith --model full: the 5 states (dalpha = q = 0 at t = 0), the grid from the full model's phugoid "
        "and height roots, CSV columns t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg,dalpha_rad,dalpha_deg,q_rad_s,"
        "q_deg_s (+ the *_nonlinear forms: the full nonlinear equations), no mode shares."
        "\n\nWith --model etkin (a case given by its stability_derivatives): Etkin & Reid's 4 states from the "
        "perturbation's dV and gamma (du = dV, dtheta = gamma, dalpha = q = 0; dH must be 0), the grid from "
        "its phugoid, CSV columns t_s,du_mps,dV_hat,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,"
        "dtheta_deg; linear only."
        "\n\nWith --model dimensional (a case given by its dimensional_derivatives): the model's 4 states as "
        "(dV, dalpha, q, dtheta) in any axes of the input, from the perturbation's dV and gamma as for etkin, CSV "
        "columns t_s,dV_mps,dV_hat,dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,dtheta_deg; linear only."
        "\n\nCSV columns: t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg, then each one's _aperiodic and _oscillatory "
        "parts, then with --nonlinear dV_hat_nonlinear,dV_mps_nonlinear,dH_m_nonlinear,gamma_rad_nonlinear,"
        "gamma_deg_nonlinear.\n"
        "Examples:\n"
        "  phugoid response configs/mirage-iii.yaml\n"
        "  phugoid response configs/mirage-iii-12km.yaml --nonlinear --format csv > r.csv\n"
        "  phugoid response configs/airbus-linear.yaml --perturbation 2 --t-end \"30 min\" --dt 1\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input, 3 no trim.");
}

int run_response(const ResponseOptions& o, Streams s) {
    const LoadedCase l = load_and_analyze(o.files, o.overrides, o.model);
    if (l.analysis.status != AnalysisStatus::ok) return report_no_trim(l, o.files, s);
    const std::size_t count = l.c.perturbations.size();
    if (count == 0)
        throw io::InputError({files_label(o.files), 0, 0}, "perturbations",
                             "the case has no perturbation to respond to; add one, e.g. --set 'perturbations=[{dV: 2 m/s}]'");
    if (o.perturbation < 1 || o.perturbation > count)
        throw io::InputError({"--perturbation", 0, 0}, "",
                             fmt::format("expected 1 to {} (the case has {} perturbation{}), got {}", count, count,
                                         count == 1 ? "" : "s", o.perturbation));
    if (is_four_state_model(o.model)) return run_response_four_state(o, l, s);
    if (o.nonlinear && !l.c.aircraft)
        throw io::InputError({"--nonlinear", 0, 0}, "",
                             "the case is given as a linear_model (an A matrix): the nonlinear equations need an "
                             "aircraft and a flight condition");
    if (o.model == "full") return run_response_full(o, l, s);

    ResponseRequest request;
    request.perturbation = o.perturbation - 1;
    request.grid = grid_from_options(o.t_end, o.dt, l.analysis.roots);
    request.nonlinear = o.nonlinear;
    request.integrator.tolerance = o.tolerance;
    const ResponseRun run = response_run(l.c, l.analysis.cg(), request);

    write_rendered({[&] { return io::response_text(l.analysis, run, o.perturbation); },
                    [&] { return io::response_table(l.analysis, run); },
                    [&] { return io::response_json(l.analysis, run, o.perturbation); }},
                   o.precision, o.output, s);
    return exit_ok;
}

Command response_command() {
    return make_command<ResponseOptions>(
        "response",
        "Time history of the free response to a perturbation of the case: the analytic linear solution (notes "
        "§10.3), each mode's share, and with --nonlinear the point-mass equations (1) integrated numerically from "
        "the same state. The table shows the peak excursions and the notes' decay tables (App. 1).",
        setup_response, run_response);
}

}  // namespace phugoid::cli
