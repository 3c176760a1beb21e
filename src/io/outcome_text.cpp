#include "io/outcome_text.hpp"

#include <optional>

#include "core/constants.hpp"
#include "io/i18n.hpp"

namespace phugoid::io {

std::string trim_failure_text(const TrimResult& t, bool translate) {
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    switch (t.status) {
        case TrimStatus::ok: return {};
        case TrimStatus::alpha_above_max:
            return trf("alpha {:.4g} deg > alpha_max {:.4g} deg", t.alpha_rad * constants::rad_deg,
                       t.alpha_max_rad * constants::rad_deg);
        case TrimStatus::no_solution:
            return t.thrust_exceeds_weight_at_zero_lift
                       ? tr("no positive-lift trim: the thrust needed to balance drag already exceeds the weight at "
                            "zero lift (check thrust_angle and CL0)")
                       : tr("no level-flight trim: even at alpha near 90 deg the lift and thrust cannot carry the "
                            "weight at this speed and altitude");
        case TrimStatus::degenerate:
            return tr("degenerate trim: the lift-to-drag ratio E' is not a usable positive number (a weight too "
                      "small, or a speed too high, for this aircraft?)");
        case TrimStatus::not_converged: break;
    }
    return tr("the trim solver did not converge");
}

std::string analysis_failure_text(const Analysis& an, bool translate) {
    switch (an.status) {
        case AnalysisStatus::ok: return {};
        case AnalysisStatus::no_trim: return an.trim ? trim_failure_text(*an.trim, translate) : std::string();
        case AnalysisStatus::overflow: break;
    }
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    return tr("numerical failure: the characteristic equation overflows (weight, speed or aircraft data far outside "
              "any physical range?)");
}

std::string full_model_failure_text(const FullLinearization& l, bool translate) {
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    switch (l.status) {
        case FullModelStatus::ok: return {};
        case FullModelStatus::singular_descriptor:
            return trf("CL_alpha_dot = {:.6g} equals -2mu = -4m/(rho S c) = {:.6g}: the pitch equations do not "
                       "determine alpha_dot",
                       l.CL_alpha_dot, -l.two_mu);
        case FullModelStatus::not_finite: break;
    }
    return tr("numerical failure: the full model's characteristic equation overflows (pitch data far outside any "
              "physical range?)");
}

std::string etkin_failure_text(const EtkinAnalysis& e, bool translate) {
    if (e.status == EtkinStatus::ok) return {};
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    return trf("Cz_alpha_dot = {:.6g} equals 2mu = 4m/(rho S c) = {:.6g}: the equations do not determine w_dot",
               e.Cz_alpha_dot, 2.0 * e.dimensional.mu);
}

std::string retrim_failure_text(RetrimStatus status, double residual, int iterations, bool residual_in_g,
                                bool translate) {
    if (status != RetrimStatus::not_converged) return {};
    std::optional<LanguageScope> english;
    if (!translate) english.emplace(Language::en);
    return trf("the nonlinear re-trim did not converge (residual {:.3g}{} after {} iterations): the step may be too "
               "large for a nearby equilibrium to exist",
               residual, residual_in_g ? " g" : "", iterations);
}

}  // namespace phugoid::io
