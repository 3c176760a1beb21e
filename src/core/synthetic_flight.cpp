#include "core/synthetic_flight.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "core/linear_system.hpp"
#include "core/simulate.hpp"

namespace phugoid {

double NormalStream::uniform() {
    return (static_cast<double>(engine_() >> 11) + 0.5) * 0x1p-53;
}

double NormalStream::next() {
    if (have_spare_) {
        have_spare_ = false;
        return spare_;
    }
    const double u1 = uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double phi = 2.0 * std::numbers::pi * u2;
    spare_ = r * std::sin(phi);
    have_spare_ = true;
    return r * std::cos(phi);
}

Eigen::Vector3d phugoid_initial_state(const LinearModel& model, const Roots& roots, double amplitude_mps) {
    const Eigen::Vector3cd v = eigenvector(model.A(), {roots.a, roots.b});
    const Eigen::Vector3cd normalised = v / v(0);
    return (amplitude_mps / model.speed_mps) * normalised.real();
}

namespace {

// x_0 = sigma_c z_0, x_k = phi x_{k-1} + sigma_c sqrt(1 - phi^2) z_k: stationary AR(1) of sd sigma_c.
void add_noise(std::vector<double>& y, NormalStream& normals, double white, double coloured, double phi,
               double drift_per_s, double dt) {
    const std::size_t n = y.size();
    std::vector<double> zw(n), zc(n);
    for (double& z : zw) z = normals.next();
    for (double& z : zc) z = normals.next();
    double x = 0.0;
    const double innovation = std::sqrt(1.0 - phi * phi);
    for (std::size_t k = 0; k < n; ++k) {
        x = k == 0 ? coloured * zc[0] : phi * x + coloured * innovation * zc[k];
        y[k] += white * zw[k] + x + drift_per_s * static_cast<double>(k) * dt;
    }
}

}  // namespace

SyntheticRecord synthetic_flight(const Case& c, const CgLinear& cg, const SyntheticSettings& s) {
    SyntheticRecord rec;
    const LinearModel& model = cg.model;
    const TrimResult& trim = *cg.trim;
    const double V = trim.speed_mps, g = model.gravity_mps2;
    const std::size_t n = static_cast<std::size_t>(std::floor(s.duration_s / s.sample_interval_s + 1e-9)) + 1;
    const double dt = s.sample_interval_s;
    rec.truth.speed_mps = V;
    rec.truth.altitude_m = c.condition->altitude_m;
    rec.truth.alpha_deg = trim.alpha_rad * constants::rad_deg;
    rec.truth.s1 = cg.roots.s1;
    rec.oscillatory = cg.roots.kind == RootsKind::oscillatory;
    if (rec.oscillatory) {
        rec.truth.sigma_per_s = -cg.roots.a;
        rec.truth.omega_d_rad_s = cg.roots.b;
        rec.truth.natural_frequency_rad_s = std::hypot(cg.roots.a, cg.roots.b);
        rec.truth.damping_ratio = -cg.roots.a / rec.truth.natural_frequency_rad_s;
        rec.truth.period_s = 2.0 * std::numbers::pi / cg.roots.b;
    }
    const double zeta = rec.truth.damping_ratio, wn = rec.truth.natural_frequency_rad_s;
    const double Gamma_alpha = model.Gamma_alpha.value_or(0.0);
    if (s.gust_mps > 0.0 && Gamma_alpha != 0.0)
        rec.truth.q_alpha = 4.0 * zeta * wn * wn * wn * s.gust_mps * s.gust_mps / ((g * Gamma_alpha) * (g * Gamma_alpha));

    Eigen::Vector3d x0 = Eigen::Vector3d::Zero();
    if (s.x0) x0 = *s.x0;
    else if (rec.oscillatory) x0 = phugoid_initial_state(model, cg.roots, s.amplitude_mps.value_or(0.05 * V));

    NormalStream normals(s.seed);
    std::vector<double> gust(n > 0 ? n - 1 : 0);
    const double gust_scale = std::sqrt(rec.truth.q_alpha / dt);
    for (double& z : gust) z = gust_scale * normals.next();

    std::vector<Eigen::Vector3d> states;
    states.reserve(n);
    states.push_back(x0);
    if (s.model == SyntheticModel::linear) {
        // x_{k+1} = Phi x_k + Gamma_d dalpha_k, both from e^{[[A, B_alpha], [0, 0]] dt}.
        Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(4, 4);
        aug.topLeftCorner(3, 3) = model.A() * dt;
        aug(0, 3) = model.U_alpha.value_or(0.0) * dt;
        aug(2, 3) = Gamma_alpha * dt;
        Eigen::Matrix3d Phi;
        for (int j = 0; j < 3; ++j) Phi.col(j) = detail::exponential_times(aug, Eigen::Vector4d::Unit(j)).head(3);
        const Eigen::Vector3d Gd = detail::exponential_times(aug, Eigen::Vector4d::Unit(3)).head(3);
        for (std::size_t k = 1; k < n; ++k) states.push_back(Phi * states.back() + Gd * gust[k - 1]);
    } else {
        IntegratorOptions options;
        options.motion_scale = scaled_size(x0, V, g);
        if (!(options.motion_scale > 0.0)) options.motion_scale = 1e-6;
        const bool gusty = rec.truth.q_alpha > 0.0;
        if (!gusty) {
            std::vector<double> times(n);
            for (std::size_t k = 0; k < n; ++k) times[k] = static_cast<double>(k) * dt;
            const Simulation sim = simulate(*c.aircraft, *c.condition, trim, x0, Eigen::Vector2d::Zero(), times, options);
            states = sim.states;
            rec.status = sim.status;
            rec.stopped_at_s = sim.stopped_at_s;
        } else {
            // Restarted at each sample with that interval's gust angle held.
            for (std::size_t k = 1; k < n; ++k) {
                const double t0 = static_cast<double>(k - 1) * dt;
                const Simulation sim = simulate(*c.aircraft, *c.condition, trim, states.back(),
                                                Eigen::Vector2d(gust[k - 1], 0.0), {t0, t0 + dt}, options);
                if (!sim.ok() || sim.states.size() < 2) {
                    rec.status = sim.status;
                    rec.stopped_at_s = sim.stopped_at_s;
                    break;
                }
                states.push_back(sim.states[1]);
            }
        }
    }
    const std::size_t m = states.size();
    rec.times_s.resize(m);
    rec.speed_mps.resize(m);
    rec.altitude_m.resize(m);
    rec.pitch_deg.resize(m);
    rec.alpha_deg.resize(m);
    rec.elevator_deg.assign(m, s.elevator_deg);
    for (std::size_t k = 0; k < m; ++k) {
        const double dalpha = k + 1 < n && k < gust.size() ? gust[k] : 0.0;
        rec.times_s[k] = s.start_time_s + static_cast<double>(k) * dt;
        rec.speed_mps[k] = V * (1.0 + states[k](0));
        rec.altitude_m[k] = c.condition->altitude_m + states[k](1);
        rec.pitch_deg[k] = (trim.alpha_rad + states[k](2)) * constants::rad_deg;
        rec.alpha_deg[k] = (trim.alpha_rad + dalpha) * constants::rad_deg;
    }
    // Every block drawn whether or not its noise is on, so that a seed's white noise is the same
    // whatever the other settings are.
    const double phi = std::exp(-dt / s.time_constant_s);
    add_noise(rec.speed_mps, normals, s.white.speed_mps, s.coloured.speed_mps, phi, s.drift_speed_mps2, dt);
    add_noise(rec.altitude_m, normals, s.white.altitude_m, s.coloured.altitude_m, phi, s.drift_altitude_mps, dt);
    add_noise(rec.pitch_deg, normals, s.white.pitch_deg, s.coloured.pitch_deg, phi, s.drift_pitch_deg_s, dt);
    add_noise(rec.alpha_deg, normals, s.white.alpha_deg, s.coloured.alpha_deg, phi, 0.0, dt);
    return rec;
}

}  // namespace phugoid
