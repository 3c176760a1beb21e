// One identification of a flight-test window (phugoid identify): every fit the data allow (per
// channel, joint, log decrement, equation error), the diagnostics and the warnings, as numbers and
// codes (io words them). The window's samples come in SI (speed m/s, altitude m) and degrees.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/identify.hpp"

namespace phugoid::identify {

enum Channel : std::size_t { speed, altitude, pitch, alpha, channel_count };

struct RunInput {
    std::vector<double> times_s;
    std::array<std::optional<Eigen::VectorXd>, channel_count> samples;  // mapped channels
    std::vector<Channel> channels, joint;                               // of speed, altitude, pitch
    Drift drift = Drift::linear;
    double gravity_mps2 = 9.80665;
    std::optional<double> condition_speed_mps;  // V0 when no speed channel
    double height_scale = 1.0;                  // T/T_ISA: pressure-altitude deviations to real height
};

enum class WarningCode {
    channel_spread,      // values: p, then per channel zeta in `channel_values`
    drift_model,         // values: next drift order's delta zeta, delta wn, zeta sd-ratio
    baseline_drift,      // channel; values: baseline change, amplitude
    few_cycles,          // values: cycles
    frozen_alpha,        // values: ratio
    energy_ratio,        // values: ratio
    phase,               // values: phase deg
    methods_disagree,    // channel; values: peaks zeta, LS zeta, peaks wn, LS wn
    nonuniform_sampling, // values: max spacing deviation (relative)
};
struct Warning {
    WarningCode code;
    std::optional<Channel> channel;
    std::array<double, 4> values{};
};

struct Amplitude {
    double amplitude = 0.0, phase_deg = 0.0;
};

struct Run {
    std::vector<double> times_s;  // of the window
    double sample_interval_s = 0.0;
    bool uniform = true;
    Fit joint;
    std::array<std::optional<Fit>, 3> single;   // speed, altitude, pitch (those of `channels`)
    std::array<std::optional<Peaks>, 3> peaks;  // from the per-channel fits that succeeded
    std::optional<EquationError> equation_error;
    bool gamma_from_pitch = false;
    std::optional<double> reference_speed_mps;  // V0
    double mean_altitude_m = 0.0;               // H bar (pressure altitude)
    bool has_altitude = false;
    std::array<std::optional<Amplitude>, channel_count> amplitudes;  // at the joint fit's (sigma, omega_d)
    std::optional<double> energy_ratio, H_over_V, phase_H_minus_V_deg, alpha_over_pitch;
    std::optional<ChannelSpread> spread;
    std::vector<Channel> spread_channels;
    std::optional<Drift> drift_next;
    std::optional<double> drift_delta_wn, drift_delta_zeta;
    std::optional<LevelEstimate> level;
    std::vector<Warning> warnings;
};

Run identify_run(const RunInput& in);

}  // namespace phugoid::identify
