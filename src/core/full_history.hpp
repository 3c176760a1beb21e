// Time histories of the full longitudinal model (phugoid response --model full): the linear free
// response X(t) = e^{At} X0 of the 5-state model (docs/model.md §4), in modal
// form, beside the nonlinear equations integrated from the same state.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/trim.hpp"
#include "core/case.hpp"
#include "core/full_analysis.hpp"
#include "core/full_simulate.hpp"
#include "core/history.hpp"
#include "core/linear_system.hpp"
#include "core/time_grid.hpp"

namespace phugoid {

// The full model's free response in modal form (linear_system.hpp).
using FullModal = Modal<5>;
// modal() with full_scaling().
FullModal full_modal(const Matrix5d& A, const Vector5d& x0, const Vector5d& scale = Vector5d::Ones());
// (1, g/V^2, 1, 1, c/(2V)): scales (dV/V_e, dH, gamma, dalpha, q) to components of one size.
Vector5d full_scaling(const FullModel& model);

// The full model's roots in the CG model's form, for the default time grid and the decay tables:
// s1 the height root, the pair (or two real roots) the phugoid.
Roots full_grid_roots(const FullModes& modes);

// X0 of a perturbation: (dV/V_e, dH, gamma, dalpha = 0, q = 0).
Vector5d full_perturbation_state(const Perturbation& p, double speed_mps);

struct FullHistoryOptions {
    std::optional<TimeGrid> grid;  // the default for full_grid_roots when absent
    bool nonlinear = false;
    double tolerance = 1e-10;      // the integrator's relative tolerance
};

struct FullResponseRequest : FullHistoryOptions {
    std::size_t perturbation = 0;  // 0-based
};

struct FullResponseRun : HistoryGrid {
    Roots roots;  // full_grid_roots
    Vector5d x0 = Vector5d::Zero();
    FullModal response;
    std::vector<Vector5d> linear;
    std::array<Peak, 5> linear_peaks{};
    std::optional<FullSimulation> nonlinear;
    std::optional<std::array<Peak, 5>> nonlinear_peaks;
    std::optional<std::array<Peak, 5>> max_difference;  // of nonlinear - linear, over the common samples
    DecayTables decay;
    double tolerance = 1e-10;  // the integrator's, as requested
};

// Precondition: full.ok() (at `trim`), c.aircraft->pitch set, request.perturbation in range.
FullResponseRun full_response_run(const Case& c, const TrimResult& trim, const FullAnalysis& full,
                                  const FullResponseRequest& request);

}  // namespace phugoid
