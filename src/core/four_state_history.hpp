// The free response of a 4-state form (four_state.hpp: phugoid response --model etkin or
// dimensional): the linear history of x = (dV, dalpha, q, dtheta) from a perturbation, by the one
// linear-system core (linear_system.hpp: the modal solution, the horizon from every root, the stop
// before an overflow). The forms have no nonlinear equations: the history is linear.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/four_state.hpp"
#include "core/history.hpp"
#include "core/linear_system.hpp"
#include "core/time_grid.hpp"

namespace phugoid {

struct FourStateResponseRun : HistoryGrid {
    Roots roots;  // the phugoid as the CG model's pair, for the grid's reference time
    Vector4d x0 = Vector4d::Zero();
    Modal<4> response;
    std::vector<Vector4d> linear;
    std::array<Peak, 4> linear_peaks{};
    // Always empty (no nonlinear equations): the fields the history renderers read.
    std::optional<SimulationOf<4>> nonlinear;
    std::optional<std::array<Peak, 4>> nonlinear_peaks, max_difference;
};

FourStateResponseRun four_state_response_run(const FourStateForm& form, const Vector4d& x0,
                                             const std::optional<TimeGrid>& grid);

}  // namespace phugoid
