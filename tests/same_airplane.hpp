// One airplane given two ways, for the tests that hold the 4-state forms against each other: Etkin &
// Reid's dimensional derivatives (EtkinDimensional, EtkinControlDimensional: forces and moments)
// divided by the mass and the pitch inertia are the dimensional-derivative form's in stability axes
// (W0 = 0, X_wdot = X_q = 0; docs/flying-qualities.md).
#pragma once

#include "core/dimensional.hpp"
#include "core/etkin.hpp"

namespace phugoid::test {

// `elevator`: with the elevator's column (X_de, Z_de, M_de of Etkin's control derivatives).
inline DimensionalDerivatives dimensional_of_etkin(const StabilityDerivatives& s, const EtkinAnalysis& e,
                                                   bool elevator) {
    const EtkinDimensional& k = e.dimensional;
    const double m = s.mass_kg, Iy = s.pitch_inertia_kg_m2;
    DimensionalDerivatives d;
    d.body_axes = false;
    d.U0_mps = s.speed_mps;
    d.theta0_rad = s.theta0_rad;
    d.gravity_mps2 = s.gravity_mps2;
    d.X_u = k.X_u / m;
    d.X_w = k.X_w / m;
    d.Z_u = k.Z_u / m;
    d.Z_w = k.Z_w / m;
    d.Z_q = k.Z_q / m;
    d.Z_wdot = k.Z_wdot / m;
    d.M_u = k.M_u / Iy;
    d.M_w = k.M_w / Iy;
    d.M_q = k.M_q / Iy;
    d.M_wdot = k.M_wdot / Iy;
    if (elevator) {
        d.X_de = e.control.X_delta_e / m;
        d.Z_de = e.control.Z_delta_e / m;
        d.M_de = e.control.M_delta_e / Iy;
    }
    return d;
}

}  // namespace phugoid::test
