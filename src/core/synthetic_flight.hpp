// Synthetic flight-test records of known truth (phugoid simulate-flight-test): the CG model's free
// phugoid (the nonlinear point-mass equations, or the exact discretisation of the linear ones) with
// seeded white and AR(1) sensor noise, sensor drift and a vertical-gust process noise, bit-reproducible
// on every standard library (mt19937_64, Box-Muller by hand).
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "core/case.hpp"
#include "core/integrator.hpp"
#include "core/linear_model.hpp"
#include "core/modes.hpp"

namespace phugoid {

// Standard normals from std::mt19937_64, whose sequence the C++ standard fixes (std::normal_distribution's
// it does not): u = ((x >> 11) + 0.5) 2^-53, Box-Muller in pairs (cos, then sin of the same pair).
class NormalStream {
public:
    explicit NormalStream(std::uint64_t seed) : engine_(seed) {}
    double uniform();
    double next();

private:
    std::mt19937_64 engine_;
    bool have_spare_ = false;
    double spare_ = 0.0;
};

// The sensor channels, in SI except the angles (deg).
struct SensorLevels {
    double speed_mps = 0.0, altitude_m = 0.0, pitch_deg = 0.0, alpha_deg = 0.0;
};

enum class SyntheticModel { nonlinear, linear };

struct SyntheticSettings {
    SyntheticModel model = SyntheticModel::nonlinear;
    // The initial state (dV/V_e, dH, gamma); empty: the pure phugoid of speed amplitude amplitude_mps.
    std::optional<Eigen::Vector3d> x0;
    std::optional<double> amplitude_mps;  // default 5 % of V_e
    double duration_s = 200.0, sample_interval_s = 0.1, start_time_s = 0.0;
    std::uint64_t seed = 1;
    SensorLevels white, coloured;
    double time_constant_s = 5.0;
    double gust_mps = 0.0;  // sigma_v: the stationary speed standard deviation the gusts alone would cause
    double drift_speed_mps2 = 0.0, drift_altitude_mps = 0.0, drift_pitch_deg_s = 0.0;
    double elevator_deg = 0.0;
};

struct SyntheticTruth {
    double natural_frequency_rad_s = 0.0, damping_ratio = 0.0, period_s = 0.0, sigma_per_s = 0.0, omega_d_rad_s = 0.0;
    double s1 = 0.0;
    double q_alpha = 0.0;  // gust intensity [rad^2 s]
    double speed_mps = 0.0, altitude_m = 0.0, alpha_deg = 0.0;
};

struct SyntheticRecord {
    SimulationStatus status = SimulationStatus::ok;  // a nonlinear run stopped early: fewer samples
    double stopped_at_s = 0.0;
    bool oscillatory = true;  // false: the CG model has no phugoid pair (start: phugoid impossible)
    std::vector<double> times_s;
    std::vector<double> speed_mps, altitude_m, pitch_deg, alpha_deg, elevator_deg;
    SyntheticTruth truth;
};

// The pure phugoid initial state of speed amplitude A_V: (A_V/V_e) Re(v/v_1), v the eigenvector of the
// phugoid eigenvalue a + ib (b > 0). Precondition: roots oscillatory.
Eigen::Vector3d phugoid_initial_state(const LinearModel& model, const Roots& roots, double amplitude_mps);

// Precondition: c.aircraft and c.condition set; cg.trim set (a trimmed aircraft).
SyntheticRecord synthetic_flight(const Case& c, const CgLinear& cg, const SyntheticSettings& settings);

}  // namespace phugoid
