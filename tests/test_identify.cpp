// The identification's numerics (core/identify): the identities of the variable-projection fit and
// its covariances, and exact synthetic records returning the generating model's own roots.
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "identify_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::identify;
using Eigen::MatrixXd;
using Eigen::VectorXd;

std::vector<double> grid(double t0, double dt, int n) {
    std::vector<double> t(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = t0 + dt * i;
    return t;
}

// A damped sinusoid on a drifting baseline plus uniform noise from a fixed generator.
Record noisy_record(int channels, std::uint64_t seed) {
    Record r;
    r.times_s = grid(0.0, 0.1, 1201);
    std::mt19937_64 gen(seed);
    for (int j = 0; j < channels; ++j) {
        VectorXd y(1201);
        for (Eigen::Index i = 0; i < y.size(); ++i) {
            const double t = r.times_s[static_cast<std::size_t>(i)];
            const double noise = (static_cast<double>(gen() >> 11) * 0x1p-53 - 0.5) * 0.2;
            y(i) = 3.0 + 0.01 * t + (1.0 + j) * std::exp(-0.015 * t) * std::cos(0.23 * t + j) + noise;
        }
        r.channels.push_back(y);
    }
    return r;
}

TEST(IdentifyNumerics, VarproJacobianEqualsCentralDifferences) {
    const Record r = noisy_record(2, 3);
    const std::vector<double> w{1.0, 0.7};
    const double s = 0.014, wd = 0.231;
    const Projection p = projection(r.times_s, r.channels, w, Drift::quadratic, s, wd);
    for (int k = 0; k < 2; ++k) {
        const double h = 1e-6;
        const double ds = k == 0 ? h : 0.0, dw = k == 1 ? h : 0.0;
        const VectorXd plus = projection(r.times_s, r.channels, w, Drift::quadratic, s + ds, wd + dw).residual;
        const VectorXd minus = projection(r.times_s, r.channels, w, Drift::quadratic, s - ds, wd - dw).residual;
        const VectorXd fd = (plus - minus) / (2.0 * h);
        EXPECT_LT((fd - p.jacobian.col(k)).norm(), 1e-6 * fd.norm()) << "column " << k;
    }
}

TEST(IdentifyNumerics, ProjectedCovarianceIsTheFullParameterBlock) {
    const Record r = noisy_record(1, 5);
    const Fit f = fit(r, Drift::linear, {1.0});
    ASSERT_TRUE(f.ok());
    // Full-parameter Jacobian of the model Phi(theta) c: columns d/dsigma, d/domega, then Phi.
    const MatrixXd Phi = basis(r.times_s, Drift::linear, f.sigma, f.omega_d);
    const VectorXd c = f.channels[0].coefficients;
    MatrixXd J(Phi.rows(), 2 + Phi.cols());
    for (Eigen::Index i = 0; i < Phi.rows(); ++i) {
        const double tau = r.times_s[static_cast<std::size_t>(i)];
        const double ec = Phi(i, 2), es = Phi(i, 3);
        J(i, 0) = -tau * (c(2) * ec + c(3) * es);
        J(i, 1) = tau * (-c(2) * es + c(3) * ec);
    }
    J.rightCols(Phi.cols()) = Phi;
    const MatrixXd full = (J.transpose() * J).inverse();
    const Eigen::Matrix2d projected = f.information.inverse();
    EXPECT_LT((full.topLeftCorner(2, 2) - projected).norm(), 1e-10 * projected.norm());
    // Coloured: the sandwich with the full Jacobian gives the same block.
    const VectorXd res = f.channels[0].residual;
    const MatrixXd Sfull = lag_sum(J, res, J, res, f.lags);
    const MatrixXd Cfull = full * Sfull * full;
    EXPECT_LT((Cfull.topLeftCorner(2, 2) - f.cov_coloured).norm(), 1e-9 * f.cov_coloured.norm());
}

TEST(IdentifyNumerics, LagSumEqualsTheDirectDoubleSum) {
    std::mt19937_64 gen(11);
    auto u = [&] { return static_cast<double>(gen() >> 11) * 0x1p-53 - 0.5; };
    const Eigen::Index N = 150;
    const int L = 9;
    MatrixXd Ga(N, 2), Gb(N, 2);
    VectorXd ra(N), rb(N);
    for (Eigen::Index i = 0; i < N; ++i) {
        Ga.row(i) << u(), u();
        Gb.row(i) << u(), u();
        ra(i) = u();
        rb(i) = u();
    }
    auto R = [&](Eigen::Index l) {
        double s = 0.0;
        if (l >= 0)
            for (Eigen::Index i = l; i < N; ++i) s += ra(i) * rb(i - l);
        else
            for (Eigen::Index i = -l; i < N; ++i) s += rb(i) * ra(i + l);
        return s / static_cast<double>(N);
    };
    Eigen::Matrix2d direct = Eigen::Matrix2d::Zero();
    for (Eigen::Index i = 0; i < N; ++i)
        for (Eigen::Index l = 0; l < N; ++l) {
            const Eigen::Index lag = i - l;
            if (std::abs(lag) > L) continue;
            const double kappa = 1.0 - static_cast<double>(std::abs(lag)) / (L + 1);
            direct += kappa * R(lag) * Ga.row(i).transpose() * Gb.row(l);
        }
    const MatrixXd fast = lag_sum(Ga, ra, Gb, rb, L);
    EXPECT_LT((fast - direct).norm(), 1e-12 * direct.norm());
    // L = 0, one channel: S = R(0) M.
    const MatrixXd s0 = lag_sum(Ga, ra, Ga, ra, 0);
    EXPECT_LT((s0 - ra.squaredNorm() / N * Ga.transpose() * Ga).norm(), 1e-14 * s0.norm());
}

TEST(IdentifyNumerics, CriticalValueAndChiSquareQuantiles) {
    EXPECT_DOUBLE_EQ(critical_value(0.0), 1.96);
    EXPECT_NEAR(chi_square_even_survival(9.210, 2), 0.01, 2e-5);    // tabulated 0.99 quantiles
    EXPECT_NEAR(chi_square_even_survival(13.277, 4), 0.01, 2e-5);
}

TEST(IdentifyNumerics, RefusesTooFewCyclesAndNoOscillation) {
    Record r;
    r.times_s = grid(0.0, 0.1, 301);  // 30 s: 1.1 cycles of a 27-s period
    VectorXd y(301);
    for (Eigen::Index i = 0; i < 301; ++i) y(i) = std::cos(0.23 * r.times_s[static_cast<std::size_t>(i)]);
    r.channels = {y};
    // 1.1 cycles: fewer than 3 crossings of the smoothed signal, or a fit with too few cycles.
    const Fit f = fit(r, Drift::linear, {1.0});
    EXPECT_TRUE(f.status == FitStatus::too_few_cycles || f.status == FitStatus::no_oscillation);
    Record flat;
    flat.times_s = grid(0.0, 0.1, 2001);
    flat.channels = {VectorXd::LinSpaced(2001, 0.0, 1.0)};
    EXPECT_EQ(fit(flat, Drift::linear, {1.0}).status, FitStatus::no_oscillation);
    Record short_window;
    short_window.times_s = grid(0.0, 0.1, 481);  // 48 s: 1.77 cycles
    VectorXd z(481);
    for (Eigen::Index i = 0; i < 481; ++i) z(i) = std::cos(0.23 * short_window.times_s[static_cast<std::size_t>(i)]);
    short_window.channels = {z};
    const Fit g = fit(short_window, Drift::constant, {1.0});
    ASSERT_TRUE(g.ok());
    EXPECT_NEAR(g.cycles_in_window, 48.0 * 0.23 / (2.0 * std::numbers::pi), 1e-6);
}

class IdentifyExact : public ::testing::Test {
protected:
    Case c = test::lab_airplane();
    Analysis a = analyze(c);
    SyntheticRecord rec(SyntheticModel model, double amplitude_mps) {
        SyntheticSettings s;
        s.model = model;
        s.amplitude_mps = amplitude_mps;
        s.duration_s = 200.0;
        return synthetic_flight(c, a.cg(), s);
    }
    double wn() const { return std::hypot(a.roots.a, a.roots.b); }
    double zeta() const { return -a.roots.a / wn(); }
};

TEST_F(IdentifyExact, TheLabAirplaneIsTheSpecsAirplane) {
    ASSERT_TRUE(a.ok());
    EXPECT_NEAR(wn(), 0.226326, 2e-6);  // spec §15.3
    EXPECT_NEAR(zeta(), 0.0594924, 2e-7);
    EXPECT_NEAR(2.0 * std::numbers::pi / a.roots.b, 27.811, 1e-3);
}

TEST_F(IdentifyExact, LinearRecordReturnsTheModelsRoots) {
    const SyntheticRecord r = rec(SyntheticModel::linear, 5.0);
    ASSERT_EQ(r.times_s.size(), 2001u);
    const Record all = test::record_of(r, true, true, true);
    std::vector<Fit> single;
    for (const VectorXd& y : all.channels) {
        single.push_back(fit({all.times_s, {y}}, Drift::linear, {1.0}));
        ASSERT_TRUE(single.back().ok());
        EXPECT_NEAR(single.back().estimate.values[q_natural_frequency], wn(), 1e-8 * wn());
        EXPECT_NEAR(single.back().estimate.values[q_damping_ratio], zeta(), 1e-8);
    }
    const Fit joint = fit_joint(all, Drift::linear, &single);
    ASSERT_TRUE(joint.ok());
    EXPECT_NEAR(joint.estimate.values[q_natural_frequency], wn(), 1e-8 * wn());
    EXPECT_NEAR(joint.estimate.values[q_damping_ratio], zeta(), 1e-8);
    EXPECT_NEAR(joint.channels[0].amplitude, 5.0, 1e-6);  // A_V at the window start
    // Log decrement of the speed channel about its fitted baseline: 0.1 % and 1e-4.
    const Fit& sp = single[0];
    const Peaks pk = log_decrement(all.times_s, all.channels[0] - sp.channels[0].baseline, sp.estimate.values[q_period]);
    ASSERT_EQ(pk.status, PeaksStatus::ok);
    EXPECT_GE(pk.extrema.size(), 12u);
    EXPECT_NEAR(pk.natural_frequency, wn(), 1e-3 * wn());
    EXPECT_NEAR(pk.damping_ratio, zeta(), 1e-4);
}

TEST_F(IdentifyExact, EquationErrorReturnsTheModelsA) {
    const SyntheticRecord r = rec(SyntheticModel::linear, 5.0);
    const LinearModel& m = *a.model;
    const Characteristic ch = characteristic(m);
    EquationErrorInput in;
    in.times_s = r.times_s;
    const Eigen::Index N = static_cast<Eigen::Index>(r.times_s.size());
    in.V_hat.resize(N);
    in.dH_m.resize(N);
    in.gamma_rad.resize(N);
    const double V0 = m.speed_mps;
    for (Eigen::Index i = 0; i < N; ++i) {
        const auto k = static_cast<std::size_t>(i);
        in.V_hat(i) = (r.speed_mps[k] - V0) / V0;
        in.dH_m(i) = r.altitude_m[k] - r.truth.altitude_m;
        in.gamma_rad(i) = (r.pitch_deg[k] - r.alpha_deg[k]) * std::numbers::pi / 180.0;
    }
    in.speed_mps = V0;
    in.gravity_mps2 = 9.80665;
    in.lags = 139;
    const EquationError e = equation_error(in);
    EXPECT_NEAR(e.U_V, m.U_V, 1e-4 * std::abs(m.U_V));
    EXPECT_NEAR(e.Gamma_V, m.Gamma_V, 1e-4 * std::abs(m.Gamma_V));
    EXPECT_NEAR(e.A1, ch.A1, 1e-4 * std::abs(ch.A1));
    EXPECT_NEAR(e.A2, ch.A2, 1e-4 * std::abs(ch.A2));
    EXPECT_NEAR(e.A3, ch.A3, 1e-2 * std::abs(ch.A3));
    ASSERT_TRUE(e.natural_frequency && e.damping_ratio);
    EXPECT_NEAR(*e.natural_frequency, wn(), 1e-4 * wn());
    EXPECT_NEAR(*e.damping_ratio, zeta(), 1e-5);
    EXPECT_GT(e.r_squared_speed, 0.999999);
}

TEST_F(IdentifyExact, NonlinearRecordIsWithinTheAmplitudeEffect) {
    const double Ve = a.trim->speed_mps;
    const SyntheticRecord r = rec(SyntheticModel::nonlinear, 0.08 * Ve);
    ASSERT_EQ(r.status, SimulationStatus::ok);
    const Record all = test::record_of(r, true, true, true);
    for (const VectorXd& y : all.channels) {
        const Fit f = fit({all.times_s, {y}}, Drift::linear, {1.0});
        ASSERT_TRUE(f.ok());
        EXPECT_NEAR(f.estimate.values[q_natural_frequency], wn(), 1e-3 * wn());
        EXPECT_NEAR(f.estimate.values[q_damping_ratio], zeta(), 5e-4);
    }
}

TEST_F(IdentifyExact, TheSeedReproducesTheRecordBitForBit) {
    SyntheticSettings s;
    s.model = SyntheticModel::linear;
    s.white = {0.2, 2.0, 0.05, 0.0};
    s.gust_mps = 0.5;
    s.seed = 42;
    const SyntheticRecord r1 = synthetic_flight(c, a.cg(), s), r2 = synthetic_flight(c, a.cg(), s);
    EXPECT_EQ(r1.speed_mps, r2.speed_mps);
    // The first draws of mt19937_64(42) through the spec's transform, computed independently.
    std::mt19937_64 gen(42);
    const double u1 = (static_cast<double>(gen() >> 11) + 0.5) / 9007199254740992.0;
    const double u2 = (static_cast<double>(gen() >> 11) + 0.5) / 9007199254740992.0;
    NormalStream n(42);
    EXPECT_EQ(n.next(), std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2));
    EXPECT_EQ(n.next(), std::sqrt(-2.0 * std::log(u1)) * std::sin(2.0 * std::numbers::pi * u2));
}

TEST(IdentifyLevel, TheIntervalsEndsGiveTheLevelStatement) {
    Fit f;
    f.sigma = 0.04 * 0.2;
    f.omega_d = 0.2 * std::sqrt(1 - 0.04 * 0.04);
    f.estimate = characteristics(f.sigma, f.omega_d);
    f.sd_coloured = {0.001, 0.0, 0.0, 0.005, 0.0, 0.0};
    f.critical = 2.0;
    const LevelEstimate L = level_with_interval(f);
    EXPECT_EQ(L.estimate.level, FlyingQualitiesLevel::level_1);
    EXPECT_EQ(L.ends[0].level, FlyingQualitiesLevel::level_1);
    EXPECT_EQ(L.ends[1].level, FlyingQualitiesLevel::level_2);
}

}  // namespace
