#include "core/identify_run.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/QR>

namespace phugoid::identify {
namespace {

double wrap_deg(double x) {
    while (x <= -180.0) x += 360.0;
    while (x > 180.0) x -= 360.0;
    return x;
}

// Amplitude and phase of y on the basis at (sigma, omega_d), by the same projection as the fits.
Amplitude amplitude_of(const std::vector<double>& t, const Eigen::VectorXd& y, Drift drift, double sigma, double omega_d) {
    const Eigen::MatrixXd Phi = basis(t, drift, sigma, omega_d);
    const Eigen::VectorXd c = Phi.householderQr().solve(y);
    const int d = drift_terms(drift);
    return {std::hypot(c(d), c(d + 1)), std::atan2(-c(d + 1), c(d)) * 180.0 / std::numbers::pi};
}

}  // namespace

Run identify_run(const RunInput& in) {
    Run run;
    run.times_s = in.times_s;
    const std::vector<double>& t = in.times_s;
    run.sample_interval_s = median_spacing(t);
    double worst = 0.0;
    for (std::size_t i = 1; i < t.size(); ++i)
        worst = std::max(worst, std::abs((t[i] - t[i - 1]) - run.sample_interval_s) / run.sample_interval_s);
    run.uniform = worst <= 1e-3;
    if (!run.uniform) run.warnings.push_back({WarningCode::nonuniform_sampling, std::nullopt, {worst, 0, 0, 0}});

    for (Channel ch : in.channels) run.single[ch] = fit({t, {*in.samples[ch]}}, in.drift, {1.0});
    // The joint fit's per-channel fits: those made above, and any channel of `joint` not in `channels`.
    std::vector<Fit> joint_single;
    Record joint_record{t, {}};
    for (Channel ch : in.joint) {
        joint_record.channels.push_back(*in.samples[ch]);
        joint_single.push_back(run.single[ch] ? *run.single[ch] : fit({t, {*in.samples[ch]}}, in.drift, {1.0}));
    }
    run.joint = fit_joint(joint_record, in.drift, &joint_single);

    // Reference speed V0: the mean fitted baseline of the speed channel.
    const auto speed_pos = std::find(in.joint.begin(), in.joint.end(), speed);
    if (speed_pos != in.joint.end() && !run.joint.channels.empty())
        run.reference_speed_mps = run.joint.channels[static_cast<std::size_t>(speed_pos - in.joint.begin())].baseline_mean;
    else if (run.single[speed] && !run.single[speed]->channels.empty())
        run.reference_speed_mps = run.single[speed]->channels[0].baseline_mean;
    else
        run.reference_speed_mps = in.condition_speed_mps;
    if (in.samples[altitude]) {
        run.has_altitude = true;
        run.mean_altitude_m = in.samples[altitude]->mean();
    }

    // Log decrement of each channel about its own fit's baseline.
    for (Channel ch : in.channels) {
        const Fit& f = *run.single[ch];
        if (f.channels.empty() || !(f.omega_d > 0.0)) continue;
        run.peaks[ch] = log_decrement(t, *in.samples[ch] - f.channels[0].baseline, f.estimate.values[q_period]);
    }

    if (run.joint.ok()) {
        const Fit& j = run.joint;
        for (std::size_t k = 0; k < channel_count; ++k)
            if (in.samples[k]) run.amplitudes[k] = amplitude_of(t, *in.samples[k], in.drift, j.sigma, j.omega_d);
        const std::optional<double>& V0 = run.reference_speed_mps;
        if (run.amplitudes[speed] && run.amplitudes[altitude] && V0) {
            const double AV = run.amplitudes[speed]->amplitude, AH = run.amplitudes[altitude]->amplitude * in.height_scale;
            run.energy_ratio = in.gravity_mps2 * AH / (*V0 * AV);
            run.H_over_V = *V0 * AH / AV;
            run.phase_H_minus_V_deg = wrap_deg(run.amplitudes[altitude]->phase_deg - run.amplitudes[speed]->phase_deg);
            if (*run.energy_ratio < 0.8 || *run.energy_ratio > 1.25)
                run.warnings.push_back({WarningCode::energy_ratio, std::nullopt, {*run.energy_ratio, 0, 0, 0}});
            if (std::abs(*run.phase_H_minus_V_deg) < 135.0)
                run.warnings.push_back({WarningCode::phase, std::nullopt, {*run.phase_H_minus_V_deg, 0, 0, 0}});
        }
        if (run.amplitudes[alpha] && run.amplitudes[pitch] && run.amplitudes[pitch]->amplitude > 0.0) {
            run.alpha_over_pitch = run.amplitudes[alpha]->amplitude / run.amplitudes[pitch]->amplitude;
            if (*run.alpha_over_pitch > 0.1)
                run.warnings.push_back({WarningCode::frozen_alpha, std::nullopt, {*run.alpha_over_pitch, 0, 0, 0}});
        }
        for (std::size_t k = 0; k < in.joint.size(); ++k) {
            const ChannelTerms& ct = j.channels[k];
            if (std::abs(ct.baseline_change) > ct.amplitude)
                run.warnings.push_back({WarningCode::baseline_drift, in.joint[k], {ct.baseline_change, ct.amplitude, 0, 0}});
        }
        if (j.cycles_in_window < 2.5)
            run.warnings.push_back({WarningCode::few_cycles, std::nullopt, {j.cycles_in_window, 0, 0, 0}});
        // Channel spread over the per-channel fits.
        std::vector<const Fit*> fits;
        for (Channel ch : in.channels)
            if (run.single[ch] && run.single[ch]->ok()) {
                fits.push_back(&*run.single[ch]);
                run.spread_channels.push_back(ch);
            }
        if (fits.size() == in.channels.size()) run.spread = channel_spread(fits, j.lags);
        if (run.spread && run.spread->p_value < 0.01) {
            Warning w{WarningCode::channel_spread, std::nullopt, {run.spread->p_value, 0, 0, 0}};
            run.warnings.push_back(w);
        }
        // Drift-model sensitivity: the next order, one iteration from the joint solution.
        if (in.drift != Drift::quadratic) {
            const Drift next = in.drift == Drift::constant ? Drift::linear : Drift::quadratic;
            std::vector<double> w;
            for (const ChannelTerms& ct : j.channels) w.push_back(ct.weight);
            const Fit f = fit(joint_record, next, w, std::array<double, 2>{j.sigma, j.omega_d}, false);
            if (!f.channels.empty() && f.omega_d > 0.0) {
                run.drift_next = next;
                run.drift_delta_wn = f.estimate.values[q_natural_frequency] - j.estimate.values[q_natural_frequency];
                run.drift_delta_zeta = f.estimate.values[q_damping_ratio] - j.estimate.values[q_damping_ratio];
                const double sz = j.sd_coloured[q_damping_ratio], sw = j.sd_coloured[q_natural_frequency];
                if (std::abs(*run.drift_delta_zeta) > sz || std::abs(*run.drift_delta_wn) > sw)
                    run.warnings.push_back({WarningCode::drift_model, std::nullopt,
                                            {*run.drift_delta_zeta, *run.drift_delta_wn,
                                             sz > 0.0 ? std::abs(*run.drift_delta_zeta) / sz : 0.0, 0}});
            }
        }
        // Log decrement against least squares, per channel.
        for (Channel ch : in.channels) {
            if (!run.peaks[ch] || run.peaks[ch]->status != PeaksStatus::ok || !run.single[ch]->ok()) continue;
            const Fit& f = *run.single[ch];
            const Peaks& p = *run.peaks[ch];
            const double wn = f.estimate.values[q_natural_frequency], z = f.estimate.values[q_damping_ratio];
            if (std::abs(p.natural_frequency - wn) > 0.02 * wn ||
                std::abs(p.damping_ratio - z) > std::max(0.01, 3.0 * f.sd_coloured[q_damping_ratio]))
                run.warnings.push_back({WarningCode::methods_disagree, ch, {p.damping_ratio, z, p.natural_frequency, wn}});
        }
        run.level = level_with_interval(j);
    }

    // Equation error: needs V0, speed and altitude, and gamma from pitch - alpha or from the altitude rate.
    if (run.joint.ok() && run.reference_speed_mps && in.samples[speed] && in.samples[altitude]) {
        EquationErrorInput e;
        e.times_s = t;
        const double V0 = *run.reference_speed_mps;
        e.V_hat = (in.samples[speed]->array() - V0) / V0;
        e.dH_m = (in.samples[altitude]->array() - run.mean_altitude_m) * in.height_scale;
        if (in.samples[pitch] && in.samples[alpha]) {
            e.gamma_rad = (*in.samples[pitch] - *in.samples[alpha]) * (std::numbers::pi / 180.0);
            run.gamma_from_pitch = true;
        } else {
            e.gamma_rad = flight_path_from_altitude(t, e.dH_m, V0);
        }
        e.speed_mps = V0;
        e.gravity_mps2 = in.gravity_mps2;
        e.lags = run.joint.lags;
        run.equation_error = equation_error(e);
    }
    return run;
}

}  // namespace phugoid::identify
