// The phugoid measured from a flight-test record (phugoid identify): the variable-projection fit of
// damped sinusoids on a polynomial baseline to one or several channels with a shared (sigma, omega_d)
// (Golub & Pereyra 1973), its white and coloured-residual (Morelli & Klein 1997, Bartlett lag window,
// Kiefer & Vogelsang fixed-b critical value) covariances, the log-decrement cross-check, the
// equation-error fit of the CG model's A, the channel-spread test and the MIL-F-8785C level with its
// interval. Pure numerics: statuses and numbers, no sentences (io words them).
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/flying_qualities.hpp"
#include "core/modes.hpp"

namespace phugoid::identify {

// The baseline of every channel: 1, 2 or 3 polynomial terms in tau/T_w.
enum class Drift { constant = 1, linear = 2, quadratic = 3 };
inline int drift_terms(Drift d) { return static_cast<int>(d); }

enum class FitStatus {
    ok,
    too_few_cycles,   // fewer than 1.5 cycles in the window
    too_few_samples,  // fewer than 8 samples per period
    no_oscillation,   // fewer than 3 zero crossings of the smoothed first channel
    no_convergence,   // no start converged to omega_d > 0
};

// The derived characteristics of one (sigma, omega_d), and their standard deviations by the delta
// method. Index order of Characteristics::values: see the enum.
enum Quantity : std::size_t { q_sigma, q_omega_d, q_natural_frequency, q_damping_ratio, q_period, q_time_to_half,
                              quantity_count };
struct Characteristics {
    // time to half is ln2/sigma, NaN unless sigma > 0 (then time_to_double = ln2/(-sigma) for sigma < 0)
    std::array<double, quantity_count> values{};
    std::optional<double> time_to_half_s() const;
    std::optional<double> time_to_double_s() const;
};
Characteristics characteristics(double sigma, double omega_d);
// sd of each quantity from the 2x2 covariance of (sigma, omega_d).
std::array<double, quantity_count> standard_deviations(double sigma, double omega_d, const Eigen::Matrix2d& cov);

// The Kiefer-Vogelsang fixed-b 95 % critical value of the Bartlett kernel, b = L/N.
double critical_value(double b);

// S = sum over lags -L..L of kappa(l) R_ab(l) Gamma_ab(l) (Bartlett kappa = 1 - |l|/(L+1),
// R_ab(l) = (1/N) sum_i r_a[i] r_b[i-l], Gamma_ab(l) = sum_i G_a[i]^T G_b[i-l]): the cross term of the
// sandwich covariance of two residual series, O(N L p^2). G_a, G_b are N x p.
Eigen::MatrixXd lag_sum(const Eigen::MatrixXd& Ga, const Eigen::VectorXd& ra, const Eigen::MatrixXd& Gb,
                        const Eigen::VectorXd& rb, int lags);

// The per-channel terms of a fit (units those of the channel).
struct ChannelTerms {
    double weight = 1.0;
    Eigen::VectorXd coefficients;  // c_j0 .. c_j(d-1), a_j, b_j
    double offset = 0.0, drift_per_s = 0.0, drift_per_s2 = 0.0;
    double baseline_mean = 0.0, baseline_change = 0.0;
    double amplitude = 0.0, phase_deg = 0.0;  // A e^{-sigma tau} cos(omega_d tau + phase)
    double rms_residual = 0.0, lag1_autocorrelation = 0.0;
    Eigen::VectorXd fitted, baseline, residual;  // at the samples
    Eigen::MatrixXd G;                            // P_perp [Phi_sigma c, Phi_omega c], N x 2 (unweighted)
};

struct Fit {
    FitStatus status = FitStatus::ok;
    Drift drift = Drift::linear;
    double sigma = 0.0, omega_d = 0.0;  // the refusal's estimate when it has one (too_few_*)
    Characteristics estimate;
    std::array<double, quantity_count> sd_white{}, sd_coloured{};
    Eigen::Matrix2d cov_white = Eigen::Matrix2d::Zero(), cov_coloured = Eigen::Matrix2d::Zero();
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();  // M = sum_j G~_j^T G~_j
    int lags = 0;
    double bandwidth_ratio = 0.0, critical = 1.96;
    double cycles_in_window = 0.0;
    int iterations = 0;
    double cost = 0.0;
    std::vector<ChannelTerms> channels;
    bool ok() const { return status == FitStatus::ok; }
    // [low, high] of quantity q: white (1.96 sd) or coloured (c(b) sd).
    std::array<double, 2> ci_white(Quantity q) const;
    std::array<double, 2> ci_coloured(Quantity q) const;
};

struct Record {
    std::vector<double> times_s;          // strictly increasing
    std::vector<Eigen::VectorXd> channels;  // each of times_s.size()
};

// The median spacing of the times.
double median_spacing(const std::vector<double>& times_s);

// The basis Phi(theta) = [1, tau/T_w, ..., e^{-sigma tau} cos, e^{-sigma tau} sin] at tau = t - t_0.
Eigen::MatrixXd basis(const std::vector<double>& times_s, Drift drift, double sigma, double omega_d);

// The stacked weighted projected residual and its Jacobian (the full Golub-Pereyra form).
struct Projection {
    Eigen::VectorXd residual;  // [w_1 r_1; ...]
    Eigen::MatrixXd jacobian;  // nN x 2
};
Projection projection(const std::vector<double>& times_s, const std::vector<Eigen::VectorXd>& channels,
                      const std::vector<double>& weights, Drift drift, double sigma, double omega_d);

// omega estimate from the zero crossings of the detrended, 2-s-smoothed channel; empty below 3 crossings.
std::optional<double> crossing_frequency(const std::vector<double>& times_s, const Eigen::VectorXd& y);

// One fit with given weights (1 for one channel). `start`: iterate once from it instead of the nine
// starts of the zero-crossing estimate (the drift-sensitivity refit). `coloured` false skips the
// coloured covariance (an intermediate pass).
Fit fit(const Record& record, Drift drift, const std::vector<double>& weights,
        std::optional<std::array<double, 2>> start = std::nullopt, bool coloured = true);
// The joint fit: per-channel fits give the weights 1/rms, then two weighted passes.
// `single` may hold the per-channel fits already made (same order), else they are made here.
Fit fit_joint(const Record& record, Drift drift, const std::vector<Fit>* single = nullptr);

// The log-decrement estimate of one channel from its per-channel fit's baseline and period.
enum class PeaksStatus { ok, too_few_extrema };
struct Extremum {
    double t_s = 0.0, deviation = 0.0;
};
struct Peaks {
    PeaksStatus status = PeaksStatus::ok;
    std::vector<Extremum> extrema;
    double log_decrement_half = 0.0, damping_ratio = 0.0, omega_d = 0.0, natural_frequency = 0.0, period_s = 0.0;
};
Peaks log_decrement(const std::vector<double>& times_s, const Eigen::VectorXd& deviation, double period_s);

// The centred moving average of 2m+1 samples, m = round(1 s / dt); defined on m .. N-1-m (the
// returned first index is m).
Eigen::VectorXd moving_average(const Eigen::VectorXd& y, int half_width);
int smoothing_half_width(double dt_s);

// Equation error (integral form) of the CG model's A with U_gamma = -g/V0 and U_H = 0.
enum class GammaSource { pitch_minus_alpha, altitude_rate };
struct EquationErrorInput {
    std::vector<double> times_s;
    Eigen::VectorXd V_hat, dH_m, gamma_rad;
    double speed_mps = 0.0, gravity_mps2 = 9.80665;
    int lags = 0;  // from the LS fit's period
};
struct EquationError {
    double U_V = 0.0, Gamma_V = 0.0, Gamma_H = 0.0;
    double A1 = 0.0, A2 = 0.0, A3 = 0.0;
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Roots roots;
    std::optional<double> natural_frequency, damping_ratio, period_s;
    double r_squared_speed = 0.0, r_squared_gamma = 0.0;
    Eigen::Matrix3d cov_coloured = Eigen::Matrix3d::Zero();  // of (U_V, Gamma_V, Gamma_H)
    std::array<double, 3> sd_A{};                              // A1, A2, A3
    std::optional<double> sd_natural_frequency, sd_damping_ratio;
    double critical = 1.96;
};
// gamma = H_dot / V with H_dot the slope of a local least-squares line over 2 s.
Eigen::VectorXd flight_path_from_altitude(const std::vector<double>& times_s, const Eigen::VectorXd& dH_m,
                                          double speed_mps);
EquationError equation_error(const EquationErrorInput& in);

// The channel-spread Wald test over per-channel fits (each ok), cross-covariances with L lags.
struct PairDifference {
    std::size_t a = 0, b = 0;
    double natural_frequency_difference = 0.0, damping_ratio_difference = 0.0;
    double z_natural_frequency = 0.0, z_damping_ratio = 0.0;
};
struct ChannelSpread {
    double wald = 0.0;
    int dof = 0;
    double p_value = 1.0;
    std::vector<PairDifference> pairs;
};
std::optional<ChannelSpread> channel_spread(const std::vector<const Fit*>& fits, int lags);
// p of a chi-square with an even number of degrees of freedom (closed form).
double chi_square_even_survival(double w, int dof);

// MIL-F-8785C 3.2.1.2 at the estimate and at both ends of the coloured interval of zeta (with the
// matching ends of sigma's for a negative zeta): ends[0] at the upper zeta end, ends[1] at the lower.
struct LevelEstimate {
    PhugoidFlyingQualities estimate;
    std::array<PhugoidFlyingQualities, 2> ends;
    std::array<double, 2> damping_ratio_ci{};
};
LevelEstimate level_with_interval(const Fit& fit);
PhugoidFlyingQualities level_of(double damping_ratio, double sigma, double omega_d);

}  // namespace phugoid::identify
