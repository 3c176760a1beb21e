#include "cli/time_grid_options.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cli/output.hpp"
#include "io/input_error.hpp"
#include "io/units.hpp"

namespace phugoid::cli {

const char* const time_grid_help =
    "Default time grid: the horizon lets both modes decay to 1 % of their amplitude, t = ln(100)/min(|s1|, |a|), "
    "at least 5 periods and at most 2 h; when a mode does not decay (s1 = 0 at constant density or for a rocket or "
    "ramjet, a = 0, or a growing mode) it is 10 periods, at most 2 h, or the time the fastest growing root takes to "
    "grow 100-fold when that is shorter (every root of the model counts: a statically unstable airplane's "
    "divergence too). The step is T/40 rounded down to 1, 2, 2.5 or "
    "5 x 10^k s. With three real roots T is 2 pi over the largest |root|.";

std::optional<TimeGrid> grid_from_options(const std::string& t_end_text, const std::string& dt_text, const Roots& roots) {
    if (t_end_text.empty() && dt_text.empty()) return std::nullopt;
    auto positive = [](const char* option, const std::string& text) -> std::optional<double> {
        if (text.empty()) return std::nullopt;
        const double x = option_quantity(option, text, io::Dimension::time);
        if (!(x > 0.0) || !std::isfinite(x))
            throw io::InputError({option, 0, 0}, "", fmt::format("expected a time > 0 such as \"20 min\" or 0.5, got \"{}\"", text));
        return x;
    };
    const std::optional<double> t_end = positive("--t-end", t_end_text);
    const std::optional<double> dt = positive("--dt", dt_text);
    const RequestedGrid r = requested_time_grid(roots, t_end, dt);
    const TimeGrid& g = r.grid;
    switch (r.problem) {
        case GridProblem::none: break;
        case GridProblem::step_above_horizon:
            throw io::InputError({"--dt", 0, 0}, "",
                                 fmt::format("the step {} s is longer than the horizon --t-end {} s", g.dt_s,
                                             g.t_end_s));
        case GridProblem::too_many_points:
            throw io::InputError({"--dt", 0, 0}, "",
                                 fmt::format("{} s to {} s by {} s is {:.3g} samples, more than the limit of {}", 0,
                                             g.t_end_s, g.dt_s, r.points, max_grid_points));
    }
    return g;
}

}  // namespace phugoid::cli
