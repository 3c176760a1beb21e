#include "core/analysis.hpp"

namespace phugoid {
namespace {

void analyze_model(Analysis& an, const Case& c, const std::optional<PhysicalParameters>& physical) {
    const LinearModel& model = *an.model;
    const Eigen::Matrix3d A = model.A();
    an.characteristic = characteristic(model);
    an.roots = solve_characteristic(an.characteristic);
    an.modes = characterize(an.roots);
    an.shapes = mode_shapes(A, an.roots);
    an.approximations = approximate(model, an.characteristic, an.roots, an.modes, physical);
    for (const Perturbation& p : c.perturbations)
        an.responses.push_back(free_response(A, an.roots, perturbation_state(p, model.speed_mps)));
}

}  // namespace

Eigen::Vector3d perturbation_state(const Perturbation& p, double speed_mps) {
    const double V_hat = p.dV_hat ? *p.dV_hat : p.dV_mps.value_or(0.0) / speed_mps;
    return {V_hat, p.dH_m, p.gamma_rad};
}

Analysis analyze(const Case& c) {
    Analysis an;
    an.name = c.name;
    if (c.linear_model) {
        an.model = linear_model_from_input(*c.linear_model);
        analyze_model(an, c, std::nullopt);
        return an;
    }
    const Aircraft& ac = *c.aircraft;
    const Condition& cond = *c.condition;
    an.engine = ac.engine;
    an.atmosphere = atmosphere_at(cond);
    an.trim = trim(ac, *an.atmosphere, condition_speed(cond, *an.atmosphere), cond.gravity_mps2);
    if (an.trim->status != TrimStatus::ok) return an;
    an.model = linearize(ac, *an.atmosphere, *an.trim, cond.gravity_mps2);
    const PhysicalParameters physical{an.trim->speed_mps, cond.gravity_mps2, an.atmosphere->rho_H_per_m,
                                      an.trim->E_prime, ac.engine.n_V, ac.engine.n_rho};
    analyze_model(an, c, physical);
    return an;
}

}  // namespace phugoid
