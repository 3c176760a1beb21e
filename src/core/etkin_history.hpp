// The free response of Etkin & Reid's stability-axis form (phugoid response --model etkin): the
// linear history of its 4 states x = (du [m/s], dalpha [rad], q [rad/s], dtheta [rad]) from a
// perturbation, by the one linear-system core (linear_system.hpp: the modal solution, the horizon
// from every root, the stop before an overflow). The form has no altitude state, no trim and no
// nonlinear equations: a perturbation is a speed and a flight-path angle, and the history is linear.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/etkin.hpp"
#include "core/history.hpp"
#include "core/linear_system.hpp"
#include "core/pitch.hpp"
#include "core/time_grid.hpp"

namespace phugoid {

using Vector4d = Eigen::Matrix<double, 4, 1>;

// Indices of the Etkin form's history states (EtkinAnalysis::A_alpha).
enum EtkinState { es_u = 0, es_alpha = 1, es_q = 2, es_theta = 3 };

// x0 of a perturbation: du = dV, dalpha = 0, q = 0, dtheta = gamma (alpha unchanged). Empty when the
// perturbation has a height change, which the form cannot hold.
std::optional<Vector4d> etkin_perturbation_state(const Perturbation& p, double u0_mps);

// (1/u0, 1, c/(2 u0), 1): scales x to components of one size.
Vector4d etkin_scaling(const StabilityDerivatives& d);

struct EtkinResponseRun : HistoryGrid {
    Roots roots;  // the phugoid as the CG model's pair, for the grid's reference time
    Vector4d x0 = Vector4d::Zero();
    Modal<4> response;
    std::vector<Vector4d> linear;
    std::array<Peak, 4> linear_peaks{};
    // Always empty (no nonlinear equations): the fields the history renderers read.
    std::optional<SimulationOf<4>> nonlinear;
    std::optional<std::array<Peak, 4>> nonlinear_peaks, max_difference;
};

// Precondition: analysis.ok().
EtkinResponseRun etkin_response_run(const StabilityDerivatives& d, const EtkinAnalysis& analysis, const Vector4d& x0,
                                    const std::optional<TimeGrid>& grid);

}  // namespace phugoid
