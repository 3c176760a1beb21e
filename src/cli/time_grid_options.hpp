// The time grid of a history command (phugoid response, phugoid step): --t-end and --dt, and the
// help text of their defaults.
#pragma once

#include <optional>
#include <string>

#include "core/modes.hpp"
#include "core/time_grid.hpp"

namespace phugoid::cli {

// The help text of --t-end and --dt's defaults.
extern const char* const time_grid_help;

// The grid from --t-end and --dt (each optional, with units), or nullopt for the default; each
// given time must be > 0 and finite, and the grid is core's requested_time_grid (dt <= t_end, at
// most max_grid_points samples, a step not given at most t_end/50). Throws io::InputError naming
// the option.
std::optional<TimeGrid> grid_from_options(const std::string& t_end, const std::string& dt, const Roots& roots);

}  // namespace phugoid::cli
