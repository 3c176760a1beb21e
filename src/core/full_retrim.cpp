#include "core/full_retrim.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "core/atmosphere.hpp"
#include "core/damped_newton.hpp"
#include "core/linear_model.hpp"

namespace phugoid {
namespace {

struct Problem {
    const Aircraft& ac;
    const PitchData& p;
    const Condition& cond;
    const TrimResult& tr;
    Eigen::Vector2d u;
    bool climb;     // unknowns (V_hat, gamma, dalpha) instead of (V_hat, dH/L, dalpha)
    double L;       // V_e^2/g: the height scale
    double kappa;   // rho_e V_e^2 S c/(2 I_y) [1/s^2]: dq/dt per unit C_m at trim

    Vector5d state(const Eigen::Vector3d& y) const {
        Vector5d x;
        if (climb) x << y(0), 0.0, y(1), y(2), 0.0;
        else x << y(0), y(1) * L, 0.0, y(2), 0.0;
        return x;
    }
    bool feasible(const Eigen::Vector3d& y) const {
        if (!y.allFinite() || y(0) <= -0.95 || std::abs(y(2)) >= 0.5) return false;
        if (climb) return std::abs(y(1)) < 1.5;
        return cond.atmosphere != AtmosphereModel::isa || isa_altitude_in_range(pressure_altitude_at(cond, y(1) * L));
    }
    Eigen::Vector3d residual(const Eigen::Vector3d& y) const {
        const Vector5d r = full_nonlinear_rates(ac, p, cond, tr, state(y), u);
        const double k = tr.speed_mps / cond.gravity_mps2;
        return {r(0) * k, r(2) * k, r(4) / kappa};
    }
};

}  // namespace

FullRetrim full_nonlinear_retrim(const Aircraft& ac, const PitchData& pitch, const Condition& cond, const TrimResult& tr,
                                 const Eigen::Vector2d& u, const Vector5d& guess, RetrimKind kind) {
    FullRetrim out;
    const bool climb = kind == RetrimKind::climb;
    const double V = tr.speed_mps;
    const double rho = atmosphere_at(cond).density_kg_m3;
    const Problem p{ac, pitch, cond, tr, u, climb, V * V / cond.gravity_mps2,
                    rho * V * V * ac.wing_area_m2 * pitch.chord_m / (2.0 * pitch.pitch_inertia_kg_m2)};
    out.climb = climb;
    Eigen::Vector3d y = climb ? Eigen::Vector3d(guess(0), guess(2), guess(3)) : Eigen::Vector3d(guess(0), guess(1) / p.L, guess(3));
    if (!p.feasible(y)) y.setZero();
    Eigen::Vector3d F = p.residual(y);
    out.iterations = damped_newton<3>(p, y, F, 1e-13, 60);
    out.residual = F.cwiseAbs().maxCoeff();
    out.state = p.state(y);
    if (climb) out.climb_rate_mps = V * (1.0 + y(0)) * std::sin(y(1));
    out.status = retrim_status(out.residual);
    return out;
}

}  // namespace phugoid
