// The §15.3 lab airplane and its synthetic records, shared by the identification tests.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/analysis.hpp"
#include "core/identify.hpp"
#include "core/synthetic_flight.hpp"

namespace phugoid::test {

// m 2000 kg, S 19.39 m^2, C_L0 0.25, C_Lalpha 5.0 /rad, C_D0 0.015, k 0.055, alpha_max 15 deg, piston,
// ISA 3000 ft, 120 kt (written with the published exact factors, not the tool's constants).
inline Case lab_airplane() {
    Case c;
    c.name = "lab airplane";
    Aircraft a;
    a.mass_kg = 2000.0;
    a.wing_area_m2 = 19.39;
    a.CL0 = 0.25;
    a.CL_alpha_per_rad = 5.0;
    a.CD0 = 0.015;
    a.k = 0.055;
    a.alpha_max_rad = 15.0 * 3.14159265358979323846 / 180.0;
    a.engine = {-1.0, 1.0, "piston"};
    c.aircraft = a;
    Condition cond;
    cond.altitude_m = 3000.0 * 0.3048;
    cond.speed_mps = 120.0 * 1852.0 / 3600.0;
    c.condition = cond;
    return c;
}

inline identify::Record record_of(const SyntheticRecord& r, bool speed, bool altitude, bool pitch) {
    identify::Record rec;
    rec.times_s = r.times_s;
    auto add = [&](const std::vector<double>& v) {
        rec.channels.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    if (speed) add(r.speed_mps);
    if (altitude) add(r.altitude_m);
    if (pitch) add(r.pitch_deg);
    return rec;
}

}  // namespace phugoid::test
