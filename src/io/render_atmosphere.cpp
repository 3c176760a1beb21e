#include <cmath>

#include "core/atmosphere.hpp"
#include "io/render.hpp"

namespace phugoid::io {

Table atmosphere_table(double from_m, double to_m, double step_m, double isa_offset_K) {
    Table t;
    t.header = {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3", "rho_H_per_m", "speed_of_sound_mps"};
    // Points are from + i*step (no accumulated rounding), the stop included when it lies on the grid.
    const double count = std::floor((to_m - from_m) / step_m * (1.0 + 1e-12) + 1e-9);
    for (long i = 0; i <= static_cast<long>(count); ++i) {
        const double h = from_m + static_cast<double>(i) * step_m;
        const AtmosphereState s = isa(h, isa_offset_K);
        t.rows.push_back({h, s.temperature_K, s.pressure_Pa, s.density_kg_m3, s.rho_H_per_m, s.speed_of_sound_mps});
    }
    return t;
}

}  // namespace phugoid::io
