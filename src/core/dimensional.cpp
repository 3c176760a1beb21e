#include "core/dimensional.hpp"

#include <cmath>

#include <Eigen/LU>

namespace phugoid {

bool dimensional_singular(const DimensionalDerivatives& d) { return !(std::abs(1.0 - d.Z_wdot) >= 1e-12); }

DimensionalAnalysis dimensional_analysis(const DimensionalDerivatives& d) {
    DimensionalAnalysis out;
    const double U0 = d.U0_mps, W0 = d.W0_mps, g = d.gravity_mps2, t0 = d.theta0_rad;
    const double V = std::hypot(U0, W0);
    out.U0_mps = U0;
    out.W0_mps = W0;
    out.V_mps = V;
    out.theta0_rad = t0;
    out.gravity_mps2 = g;
    out.body_axes = d.body_axes;
    out.has_elevator = d.M_de.has_value();
    if (dimensional_singular(d)) {
        out.status = DimensionalStatus::singular_descriptor;
        return out;
    }
    const double st = std::sin(t0), ct = std::cos(t0);
    out.E << 1.0, -d.X_wdot, 0.0, 0.0,
             0.0, 1.0 - d.Z_wdot, 0.0, 0.0,
             0.0, -d.M_wdot, 1.0, 0.0,
             0.0, 0.0, 0.0, 1.0;
    out.A_prime << d.X_u, d.X_w, d.X_q - W0, -g * ct,
                   d.Z_u, d.Z_w, U0 + d.Z_q, -g * st,
                   d.M_u, d.M_w, d.M_q, 0.0,
                   0.0, 0.0, 1.0, 0.0;
    if (d.M_de) out.B_prime << d.X_de.value_or(0.0), d.Z_de.value_or(0.0), *d.M_de, 0.0;
    // E^-1 by its structure (spec §6.2): the w row divided by d = 1 - Z_wdot, then added to the u
    // and q rows with X_wdot and M_wdot.
    const double dd = 1.0 - d.Z_wdot;
    const auto solve = [&](const auto& rows) {
        Eigen::Matrix<double, 4, Eigen::Dynamic> x = rows;
        x.row(1) /= dd;
        x.row(0) += d.X_wdot * x.row(1);
        x.row(2) += d.M_wdot * x.row(1);
        return x;
    };
    out.A = solve(out.A_prime);
    out.B = solve(out.B_prime);

    // Faddeev-LeVerrier on the similar matrix in (du, dw/V, q, dtheta): entries of the size of rates.
    const Eigen::Vector4d T(1.0, 1.0 / V, 1.0, 1.0);
    const Eigen::Matrix4d As = T.asDiagonal() * out.A * T.cwiseInverse().asDiagonal();
    Eigen::Matrix4d Mk = Eigen::Matrix4d::Identity();
    double ck = 1.0;
    for (int k = 1; k <= 4; ++k) {
        if (k > 1) Mk = As * Mk + ck * Eigen::Matrix4d::Identity();
        ck = -(As * Mk).trace() / k;
        out.characteristic[static_cast<std::size_t>(k - 1)] = ck;
    }
    out.eigenvalues = quartic_roots(out.characteristic);
    out.modes = classify_modes(out.eigenvalues);

    // The wind variables (spec §6.3) and the reductions with slow (dV, dgamma), fast (dalpha, q).
    Eigen::Matrix4d& P = out.P;
    P << U0 / V, W0 / V, 0.0, 0.0,
         W0 / (V * V), -U0 / (V * V), 0.0, 1.0,
         -W0 / (V * V), U0 / (V * V), 0.0, 0.0,
         0.0, 0.0, 1.0, 0.0;
    const Eigen::Matrix4d Ay = P * out.A * P.inverse();
    out.quasi_static = slow_fast_reduced(Ay, 0);
    out.quasi_static_1 = slow_fast_reduced(Ay, 1);
    out.lanchester = lanchester(V, g, std::nullopt, std::nullopt);

    out.comparison =
        four_state_comparison(out.modes.phugoid, out.quasi_static, out.quasi_static_1, out.lanchester, std::nullopt);
    out.flying_qualities = phugoid_flying_qualities(out.modes.phugoid);
    return out;
}

LinearSystem<4, 1> dimensional_system(const DimensionalAnalysis& a) {
    LinearSystem<4, 1> s;
    s.A = a.A;
    s.B = a.B;
    s.scale = Eigen::Vector4d(1.0 / a.V_mps, 1.0 / a.V_mps, 1.0, 1.0);
    return s;
}

FourStateForm dimensional_form(const DimensionalAnalysis& a) {
    const double U0 = a.U0_mps, W0 = a.W0_mps, V = a.V_mps;
    // T and its inverse by hand: the speed and angle-of-attack rows are a rotation by alpha0 with the
    // angle's row divided by V, so T^-1 is the transposed rotation with that column times V.
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity(), T_inv = Eigen::Matrix4d::Identity();
    T.topLeftCorner<2, 2>() << U0 / V, W0 / V, -W0 / (V * V), U0 / (V * V);
    T_inv.topLeftCorner<2, 2>() << U0 / V, -W0, W0 / V, U0;
    FourStateForm f;
    f.system.A = T * a.A * T_inv;
    f.system.B.col(u4_elevator) = T * a.B;
    f.system.scale = Vector4d(1.0 / V, 1.0, 1.0, 1.0);
    f.control_given[u4_elevator] = a.has_elevator;
    f.control_given[u4_throttle] = false;
    f.eigenvalues = a.eigenvalues;
    f.characteristic = a.characteristic;
    f.modes = a.modes;
    f.speed_mps = V;
    return f;
}

}  // namespace phugoid
