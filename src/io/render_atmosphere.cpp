#include <cmath>

#include "core/atmosphere.hpp"
#include "io/render.hpp"

namespace phugoid::io {

Table atmosphere_table(const AltitudeGrid& grid, double isa_offset_K) {
    Table t;
    t.header = {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3", "rho_H_per_m", "speed_of_sound_mps"};
    t.whole_columns = {0};  // the grid's altitudes, never 1e+03 whatever --precision
    const bool other_unit = !grid.unit_column.empty();
    if (other_unit) {
        t.header.push_back("altitude_" + grid.unit_column);
        t.whole_columns.push_back(t.header.size() - 1);
    }
    // Points are from + i*step in the unit asked (no accumulated rounding), each converted to metres
    // once as a case file's "3000 ft" is, the stop included when it lies on the grid.
    const double count = std::floor((grid.to - grid.from) / grid.step * (1.0 + 1e-12) + 1e-9);
    for (long i = 0; i <= static_cast<long>(count); ++i) {
        const double h_unit = grid.from + static_cast<double>(i) * grid.step;
        const double h = other_unit ? h_unit * grid.unit_m : h_unit;
        const AtmosphereState s = isa(h, isa_offset_K);
        t.rows.push_back({h, s.temperature_K, s.pressure_Pa, s.density_kg_m3, s.rho_H_per_m, s.speed_of_sound_mps});
        if (other_unit) t.rows.back().emplace_back(h_unit);
    }
    return t;
}

Table atmosphere_table(double from_m, double to_m, double step_m, double isa_offset_K) {
    return atmosphere_table(AltitudeGrid{from_m, to_m, step_m, 1.0, {}}, isa_offset_K);
}

}  // namespace phugoid::io
