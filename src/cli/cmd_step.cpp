#include "cli/cmd_step.hpp"

#include <cmath>
#include <optional>
#include <ostream>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "cli/time_grid_options.hpp"
#include "core/four_state_step.hpp"
#include "core/full_step.hpp"
#include "core/step.hpp"
#include "io/input_error.hpp"
#include "io/outcome_text.hpp"
#include "io/render_response.hpp"
#include "io/units.hpp"

namespace phugoid::cli {

namespace {

// --perturbation (1-based; 0 starts from trim) names one of the case's perturbations.
void check_perturbation(const StepOptions& o, const LoadedCase& l) {
    const std::size_t count = l.c.perturbations.size();
    if (o.perturbation > count)
        throw io::InputError({"--perturbation", 0, 0}, "",
                             count == 0 ? std::string("the case has no perturbations")
                                        : fmt::format("expected 1 to {}, got {}", count, o.perturbation));
}

int run_step_full(const StepOptions& o, const LoadedCase& l, double delevator, double dthrust, Streams s) {
    const FullAnalysis full = full_model_of(l, o.files);
    if (delevator != 0.0 && !l.c.aircraft->pitch->Cm_delta)
        throw io::InputError({"--delevator", 0, 0}, "",
                             fmt::format("an elevator step needs the elevator's pitching moment Cm_delta under "
                                         "aircraft:, which {} does not give",
                                         files_label(o.files)));
    check_perturbation(o, l);
    FullStepRequest request;
    request.control = {delevator, dthrust};
    if (o.perturbation > 0) request.perturbation = o.perturbation - 1;
    request.grid = grid_from_options(o.t_end, o.dt, full_grid_roots(full.modes));
    request.nonlinear = o.nonlinear;
    request.tolerance = o.tolerance;
    const FullStepRun run = full_step_run(l.c, *l.analysis.trim, full, request);
    write_rendered({[&] { return io::full_step_text(l.c, l.analysis, run); },
                    [&] { return io::full_step_table(l.analysis, run); },
                    [&] { return io::full_step_json(l.analysis, run); }},
                   o.precision, o.output, s);
    return exit_ok;
}

// A 4-state form (Etkin & Reid's, the dimensional derivatives'): U = (delta_e, delta_p = dF/F_e)
// through B from the case's control derivatives; linear only.
int run_step_four_state(const StepOptions& o, const LoadedCase& l, double delevator, double dthrust, Streams s) {
    const std::string form = model_words(o.model);
    if (o.nonlinear)
        throw io::InputError({"--nonlinear", 0, 0}, "",
                             fmt::format("{} has no nonlinear equations (its derivatives are all it gives): drop "
                                         "--nonlinear, or give the airplane as aircraft and condition",
                                         form));
    const FourStateCase f = four_state_of(l, o.model, o.files);
    if (delevator == 0.0 && dthrust == 0.0)
        throw io::InputError({"step", 0, 0}, "",
                             f.view.names.throttle
                                 ? "a step is needed: --delevator (an angle such as \"-1 deg\") and/or --dthrust "
                                   "(dF/F_e, such as 0.1)"
                                 : "a step is needed: --delevator (an angle such as \"-1 deg\")");
    for (const FourStateControl u : {u4_elevator, u4_throttle}) {
        const std::string& missing = f.control_missing[static_cast<std::size_t>(u)];
        if ((u == u4_elevator ? delevator : dthrust) != 0.0 && !missing.empty())
            throw io::InputError({files_label(o.files), 0, 0}, f.section, missing);
    }
    check_perturbation(o, l);
    FourStateStepRequest request;
    request.control = {delevator, dthrust};
    if (o.perturbation > 0) {
        const std::optional<Vector4d> x0 =
            four_state_perturbation(l.c.perturbations[o.perturbation - 1], f.view.form.speed_mps);
        if (!x0)
            throw io::InputError({files_label(o.files), 0, 0}, fmt::format("perturbations[{}].dH", o.perturbation - 1),
                                 fmt::format("{} has no altitude state: its perturbation is a speed dV and a "
                                             "flight-path angle gamma (dH must be 0)",
                                             form));
        request.x0 = *x0;
    }
    request.grid = grid_from_options(o.t_end, o.dt, full_grid_roots(f.view.form.modes));
    const FourStateStepRun run = four_state_step_run(f.view.form, request);
    write_rendered({[&] { return io::four_state_step_text(l.analysis, f.view, run); },
                    [&] { return io::four_state_step_table(f.view, run); },
                    [&] { return io::four_state_step_json(l.analysis, f.view, run); }},
                   o.precision, o.output, s);
    return exit_ok;
}

}  // namespace

void setup_step(CLI::App& cmd, StepOptions& o) {
    add_case_arguments(cmd, o.files, o.overrides,
                       "case files (YAML), merged in order; - reads standard input",
                       "override a key after the files are merged (repeatable)");
    cmd.add_option("--dalpha", o.dalpha,
                   "step in angle of attack, an angle such as \"1 deg\" (a bare number is rad); a step needs "
                   "--dalpha and/or --dthrust")
        ->capture_default_str();
    cmd.add_option("--dthrust", o.dthrust, "step in thrust, dF/F_e (0.1 is +10 %)")->capture_default_str();
    cmd.add_option("--delevator", o.delevator,
                   "with --model full, etkin or dimensional: step in elevator, an angle such as \"1 deg\" (trailing edge "
                   "down > 0; needs Cm_delta, the form's Cx, Cz and Cm_delta_e, or M_de)")
        ->capture_default_str();
    cmd.add_option("--perturbation", o.perturbation,
                   "start from this perturbation of the case file (1-based) instead of from trim")
        ->transform(whole_number_from(0, "0 starts from trim; the case's perturbations count from 1"));
    cmd.add_option("--t-end", o.t_end, "horizon, a time such as \"20 min\" (default: see below)");
    cmd.add_option("--dt", o.dt, "output step, a time such as 0.5 (default: see below)");
    cmd.add_flag("--nonlinear", o.nonlinear,
                 "also integrate the nonlinear equations (1) with alpha_e + dalpha and the thrust times (1 + dthrust), "
                 "and re-trim them at the new settings to compare the linear X_ss with the nonlinear equilibrium");
    cmd.add_option("--tolerance", o.tolerance, "the integrator's relative tolerance")
        ->capture_default_str()
        ->transform(number_between(1e-14, 1e-3));
    add_model_option(cmd, o.model);
    add_precision_option(cmd, o.precision);
    add_output_options(cmd, o.output);
    add_decimal_comma_option(cmd, o.output);
    cmd.footer(std::string(time_grid_help) +
               "\n\nTime to within 5 %: per variable, the last time |x - x_ss| exceeds 5 % of |x_ss - x0| (of the "
               "largest |x - x_ss| when x_ss = x0, as for gamma from level flight); overall, the largest of them.\n"
               "CSV columns: t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg (+ the *_nonlinear forms with --nonlinear).\n"
               "With --model full: U = (delevator, dthrust), X_ss = -A^-1 B U of the 5 states, the columns "
               "+ dalpha_rad,dalpha_deg,q_rad_s,q_deg_s; --nonlinear integrates the full nonlinear equations and "
               "re-trims them (V, H and alpha at gamma = q = 0). --dalpha is the CG model's (alpha is a state of the "
               "full model).\n"
               "With --model etkin (a case given by its stability_derivatives): U = (delevator, dthrust) through B from "
               "the control derivatives Cx, Cz, Cm_delta_e and _delta_p (dthrust is delta_p = dF/F_e), the 4 states "
               "(du, dalpha, q, dtheta), the columns of phugoid response --model etkin; linear only.\n"
               "With --model dimensional (a case given by its dimensional_derivatives): U = (delevator) through the "
               "elevator's derivatives X_de, Z_de and M_de (no thrust control), the 4 states (dV, dalpha, q, dtheta), "
               "the columns of phugoid response --model dimensional; linear only.\n"
               "Examples:\n"
               "  phugoid step configs/mirage-iii.yaml --dthrust 0.1\n"
               "  phugoid step configs/mirage-iii.yaml --dalpha \"1 deg\" --dthrust 0.1 --nonlinear\n"
               "  phugoid step configs/mirage-iii.yaml --dalpha \"0.5 deg\" --format csv > step.csv\n"
               "  phugoid step case.yaml --model full --delevator \"-1 deg\" --nonlinear\n"
               "  phugoid step configs/boeing-747-etkin.yaml --model etkin --delevator \"-1 deg\"\n"
               "  phugoid step configs/boeing-747-fc10-dimensional.yaml --model dimensional --delevator \"-1 deg\"\n"
               "Exit status: 0 ok, 1 I/O error, 2 bad input, 3 no trim.");
}

int run_step(const StepOptions& o, Streams s) {
    const double dalpha = option_quantity("--dalpha", o.dalpha, io::Dimension::angle);
    const double dthrust = option_quantity("--dthrust", o.dthrust, io::Dimension::dimensionless);
    if (!(std::abs(dalpha) <= 0.5))
        throw io::InputError({"--dalpha", 0, 0}, "", fmt::format("expected a step within ±0.5 rad (28.6 deg), got \"{}\"", o.dalpha));
    if (!(dthrust > -1.0 && dthrust <= 10.0))
        throw io::InputError({"--dthrust", 0, 0}, "",
                             fmt::format("expected dF/F_e above -1 (no negative thrust) and at most 10, got \"{}\"", o.dthrust));

    const double delevator = option_quantity("--delevator", o.delevator, io::Dimension::angle);
    if (o.model == "cg" && delevator != 0.0)
        throw io::InputError({"--delevator", 0, 0}, "",
                             "the elevator is a control of the full model and the 4-state forms: add --model full "
                             "(or etkin, dimensional; the CG model's control is --dalpha)");
    if (o.model != "cg" && dalpha != 0.0)
        throw io::InputError({"--dalpha", 0, 0}, "",
                             fmt::format("alpha is a state of {}, not a control: step the elevator with --delevator",
                                         model_words(o.model)));
    if (!(std::abs(delevator) <= 0.5))
        throw io::InputError({"--delevator", 0, 0}, "",
                             fmt::format("expected a step within ±0.5 rad (28.6 deg), got \"{}\"", o.delevator));

    const LoadedCase l = load_and_analyze(o.files, o.overrides, o.model);
    if (l.analysis.status != AnalysisStatus::ok) return report_no_trim(l, o.files, s);
    if (is_four_state_model(o.model)) return run_step_four_state(o, l, delevator, dthrust, s);
    if (o.model == "full") return run_step_full(o, l, delevator, dthrust, s);
    if (!l.analysis.model->B())
        throw io::InputError({files_label(o.files), 0, 0}, "linear_model",
                             "a step needs the control derivatives U_alpha, U_F, Gamma_alpha and Gamma_F (B), which "
                             "this linear model does not give");
    check_perturbation(o, l);
    if (dalpha == 0.0 && dthrust == 0.0)
        throw io::InputError({"step", 0, 0}, "",
                             "a step is needed: --dalpha (an angle such as \"1 deg\"; with --model full, --delevator) and/or --dthrust (dF/F_e, "
                             "such as 0.1); without one nothing moves (for the free response to a perturbation, "
                             "see phugoid response)");
    if (o.nonlinear && !l.c.aircraft)
        throw io::InputError({"--nonlinear", 0, 0}, "",
                             "the case is given as a linear_model (an A matrix): the nonlinear equations need an "
                             "aircraft and a flight condition");

    StepRequest request;
    request.control = {dalpha, dthrust};
    if (o.perturbation > 0) request.perturbation = o.perturbation - 1;
    request.grid = grid_from_options(o.t_end, o.dt, l.analysis.roots);
    request.nonlinear = o.nonlinear;
    request.integrator.tolerance = o.tolerance;
    const StepRun run = step_run(l.c, l.analysis.cg(), request);

    write_rendered({[&] { return io::step_text(l.c, l.analysis, run); }, [&] { return io::step_table(l.analysis, run); },
                    [&] { return io::step_json(l.analysis, run); }},
                   o.precision, o.output, s);
    return exit_ok;
}

Command step_command() {
    return make_command<StepOptions>(
        "step",
        "Response to a step in angle of attack and/or thrust held from t = 0 (notes §10.5): the new equilibrium "
        "X_ss = -A^-1 B U, the time to get within 5 % of it, the overshoot, and the history X(t) = X_ss + "
        "e^{At}(X0 - X_ss). With a singular A (constant density, rocket, ramjet) there is no new equilibrium and "
        "the steady rates are reported instead.",
        setup_step, run_step);
}

}  // namespace phugoid::cli
