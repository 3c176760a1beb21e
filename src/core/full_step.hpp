// The step of the full model (phugoid step --model full): U = (ddelta_e [rad], dF/F_e) held from
// t = 0 moves the airplane to X_ss = -A^-1 B U (5 states, the elevator step of notes §10.5 as the
// airplane flies it), and X(t) = X_ss + e^{At} (X0 - X_ss). With a singular A (constant density:
// the height root is 0) the height ramps: X(t) = X_a + v t + e^{At} (X0 - X_a), as in step.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/trim.hpp"
#include "core/case.hpp"
#include "core/full_analysis.hpp"
#include "core/full_history.hpp"
#include "core/full_retrim.hpp"
#include "core/linear_step.hpp"
#include "core/settling.hpp"
#include "core/step.hpp"

namespace phugoid {

// The one step of a linear system (linear_step.hpp), of the full model's 5 states and 2 controls.
using FullStepResponse = LinearStep<5, 2>;

// Singular when |det A| <= 1e-10 |c4|^{5/4} (c4 = the sum of the 4x4 principal minors): the
// height root is 0 to rounding.
FullStepResponse full_step_response(const FullModel& model, const Quintic& characteristic, const Vector5d& x0,
                                    const Eigen::Vector2d& control);

// The metrics (settling.hpp) of each variable that settles; `reference_time_s` sets the scan step.
// All empty when the modal form is ill-conditioned (nearly repeated roots).
std::array<StepMetrics, 5> full_step_metrics(const FullStepResponse& response, double reference_time_s);

// The scan step of the metrics: the shortest oscillation period (the short period's), else the
// grid's reference time. For the full model and Etkin & Reid's form alike.
double step_scan_time(const FullModes& modes, const Roots& roots);

struct FullStepRequest : FullHistoryOptions {
    Eigen::Vector2d control = Eigen::Vector2d::Zero();  // (ddelta_e [rad], dF/F_e)
    std::optional<std::size_t> perturbation;            // 0-based; absent: start at trim
};

struct FullStepRun : HistoryGrid {
    Roots roots;  // full_grid_roots
    FullStepResponse response;
    std::array<StepMetrics, 5> metrics{};
    std::optional<double> settling_time_s;  // every variable that settles
    std::vector<Vector5d> history;
    std::optional<FullSimulation> nonlinear;
    std::optional<FullRetrim> retrim;
    double tolerance = 1e-10;  // the integrator's, as requested
};

// Precondition: full.ok() (at `trim`), c.aircraft->pitch set.
FullStepRun full_step_run(const Case& c, const TrimResult& trim, const FullAnalysis& full, const FullStepRequest& request);

}  // namespace phugoid
