// Renders the histories of `phugoid response` and `phugoid step` as CSV tables, JSON and a human
// summary, with the names of the README, "Time histories". Pure: returns text or JSON.
#pragma once

#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/case.hpp"
#include "core/four_state_history.hpp"
#include "core/four_state_step.hpp"
#include "core/full_analysis.hpp"
#include "core/full_history.hpp"
#include "core/full_step.hpp"
#include "core/history.hpp"
#include "core/step.hpp"
#include "io/number_format.hpp"
#include "io/render_history.hpp"

namespace phugoid::io {

// t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg, then each variable's aperiodic and oscillatory parts
// (dV_hat_aperiodic,dV_hat_oscillatory,...), then with the nonlinear run the *_nonlinear columns
// (empty cells after an early stop). One row per sample.
Table response_table(const Analysis& analysis, const ResponseRun& run);
// `perturbation` is 1-based, as on the command line.
nlohmann::json response_json(const Analysis& analysis, const ResponseRun& run, std::size_t perturbation);
std::string response_text(const Analysis& analysis, const ResponseRun& run, std::size_t perturbation);

// t_s,dV_hat,dV_mps,dH_m,gamma_rad,gamma_deg (+ the *_nonlinear columns).
Table step_table(const Analysis& analysis, const StepRun& run);
nlohmann::json step_json(const Analysis& analysis, const StepRun& run);
std::string step_text(const Case& c, const Analysis& analysis, const StepRun& run);

// The full model (--model full): the same columns plus dalpha_rad,dalpha_deg,q_rad_s,q_deg_s (and
// their *_nonlinear forms); no mode shares. JSON as the CG model's plus the extra states.
Table full_response_table(const Analysis& analysis, const FullResponseRun& run);
nlohmann::json full_response_json(const Analysis& analysis, const FullAnalysis& full, const FullResponseRun& run,
                                  std::size_t perturbation);
std::string full_response_text(const Analysis& analysis, const FullAnalysis& full, const FullResponseRun& run,
                               std::size_t perturbation);
// A 4-state form (--model etkin or dimensional, four_state.hpp) as its histories and steps show it:
// the form and its states' names (render_history.hpp: etkin_names, dimensional_names).
struct FourStateView {
    FourStateForm form;
    history::FourStateNames names;
};

// The free response of a 4-state form: t_s and its names' columns (Etkin & Reid's: du_mps,dV_hat,
// dalpha_rad,dalpha_deg,q_rad_s,q_deg_s,dtheta_rad,dtheta_deg); linear only.
Table four_state_response_table(const FourStateView& view, const FourStateResponseRun& run);
nlohmann::json four_state_response_json(const Analysis& analysis, const FourStateView& view,
                                        const FourStateResponseRun& run, std::size_t perturbation);
std::string four_state_response_text(const Analysis& analysis, const FourStateView& view,
                                     const FourStateResponseRun& run, std::size_t perturbation);

// The step of a 4-state form: the columns of its response; JSON with its states' keys, the stepped
// system (state_space: A, B, a control the case does not give as a column of nulls) and the steady
// flight-path angle dtheta - dalpha.
Table four_state_step_table(const FourStateView& view, const FourStateStepRun& run);
nlohmann::json four_state_step_json(const Analysis& analysis, const FourStateView& view, const FourStateStepRun& run);
std::string four_state_step_text(const Analysis& analysis, const FourStateView& view, const FourStateStepRun& run);

Table full_step_table(const Analysis& analysis, const FullStepRun& run);
nlohmann::json full_step_json(const Analysis& analysis, const FullStepRun& run);
std::string full_step_text(const Case& c, const Analysis& analysis, const FullStepRun& run);

}  // namespace phugoid::io
