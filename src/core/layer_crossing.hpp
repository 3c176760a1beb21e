// Restarting a Dormand-Prince integration where the altitude crosses an ISA layer boundary: the
// lapse rate jumps there, so the density's slope does and the right-hand side has a kink that the
// step control does not see (a step across it loses orders of accuracy). The crossing is an event:
// detected from a step's ends, located on the step's dense output, and the step redone to end there.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/constants.hpp"

namespace phugoid {

// Real heights above the trim (m) of the ISA layer boundaries inside the ISA's range; none for a
// constant density.
inline std::vector<double> layer_boundary_heights(const Condition& cond) {
    std::vector<double> heights;
    if (cond.atmosphere != AtmosphereModel::isa) return heights;
    for (std::size_t i = 1; i < constants::isa_layers.size(); ++i)
        heights.push_back(height_between(cond.altitude_m, constants::isa_layers[i].base_altitude_m, cond.isa_offset_K));
    return heights;
}

// One accepted step of a dense-output stepper that never steps across a boundary: a step whose
// ends lie on either side of a boundary (each further than `near` from it, in the units of
// `height(state)`) is redone from its start to end at the crossing, as many times as it takes.
template <class Stepper, class System, class Height>
void step_without_crossing(Stepper& stepper, System& system, const std::vector<double>& boundaries, double near,
                           const Height& height) {
    const auto start = stepper.current_state();
    const double t0 = stepper.current_time();
    const double h0 = height(start);
    stepper.do_step(system);
    for (int attempt = 0; attempt < 10; ++attempt) {
        const double h1 = height(stepper.current_state());
        // The first boundary crossed is the one nearest the start.
        const double* crossed = nullptr;
        for (const double& b : boundaries)
            if (std::abs(h0 - b) > near && std::abs(h1 - b) > near && (h0 < b) != (h1 < b) &&
                (!crossed || std::abs(b - h0) < std::abs(*crossed - h0)))
                crossed = &b;
        if (!crossed) return;
        // Bisection on the dense output for the time the height reaches the boundary.
        double lo = t0, hi = stepper.current_time();
        auto state = start;
        for (int k = 0; k < 100 && hi - lo > 1e-15 * std::abs(hi); ++k) {
            const double mid = 0.5 * (lo + hi);
            stepper.calc_state(mid, state);
            ((height(state) < *crossed) == (h0 < *crossed) ? lo : hi) = mid;
        }
        stepper.initialize(start, t0, hi - t0);
        stepper.do_step(system);
    }
}

}  // namespace phugoid
