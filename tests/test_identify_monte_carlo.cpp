// Monte-Carlo of the identification on the spec's §15.3 records (200 seeds per noise case): the bias
// and spread of omega_n and zeta against the pass bands of the independent implementation's table,
// and the coverage of the 95 % coloured interval (>= 0.90 for sensor noise; for gusts, where no
// residual-based interval covers the truth, a regression guard >= 0.30). Prints the measured table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/identify_run.hpp"
#include "identify_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::identify;

struct Band {
    double wn_bias_pct, wn_sd_pct, zeta_bias, zeta_sd;
};
struct NoiseCase {
    std::string name;
    SensorLevels white, coloured;
    double gust_mps;
    Band speed, joint;  // the spec's table
    bool sensor_noise;
};

std::vector<NoiseCase> cases() {
    const SensorLevels a{0.2, 2.0, 0.05, 0.0};
    return {
        {"a", a, {}, 0.0, {0.002, 0.038, 0.00003, 0.00037}, {0.001, 0.007, 0.0, 0.00007}, true},
        {"b", a, {0.3, 3.0, 0.1, 0.0}, 0.0, {0.036, 0.385, 0.00015, 0.00354}, {-0.005, 0.094, -0.00010, 0.00096}, true},
        {"c", a, {}, 0.5, {-0.24, 1.65, -0.0008, 0.0135}, {-0.23, 1.63, -0.0009, 0.0135}, false},
        {"d", {0.5, 5.0, 0.1, 0.0}, {}, 1.0, {-0.45, 3.25, -0.0059, 0.0249}, {-0.39, 3.20, -0.0062, 0.0245}, false},
    };
}

struct Tally {
    std::vector<double> wn, zeta;
    int cover_c_wn = 0, cover_c_zeta = 0, cover_w_wn = 0, cover_w_zeta = 0, spread_warnings = 0, spread_tests = 0;
    void add(const Fit& f, double wn_true, double zeta_true) {
        wn.push_back(f.estimate.values[q_natural_frequency]);
        zeta.push_back(f.estimate.values[q_damping_ratio]);
        auto in = [](std::array<double, 2> ci, double x) { return ci[0] <= x && x <= ci[1]; };
        cover_c_wn += in(f.ci_coloured(q_natural_frequency), wn_true);
        cover_c_zeta += in(f.ci_coloured(q_damping_ratio), zeta_true);
        cover_w_wn += in(f.ci_white(q_natural_frequency), wn_true);
        cover_w_zeta += in(f.ci_white(q_damping_ratio), zeta_true);
    }
    void merge(const Tally& o) {
        wn.insert(wn.end(), o.wn.begin(), o.wn.end());
        zeta.insert(zeta.end(), o.zeta.begin(), o.zeta.end());
        cover_c_wn += o.cover_c_wn;
        cover_c_zeta += o.cover_c_zeta;
        cover_w_wn += o.cover_w_wn;
        cover_w_zeta += o.cover_w_zeta;
        spread_warnings += o.spread_warnings;
        spread_tests += o.spread_tests;
    }
};

double mean(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
}
double sd(const std::vector<double>& v) {
    const double m = mean(v);
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

constexpr int seeds = 200;

// The spec's record: the linear model's pure phugoid of 5 m/s, 200 s at 10 Hz, with the case's noise.
SyntheticSettings settings_of(const NoiseCase& nc, int seed) {
    SyntheticSettings s;
    s.model = SyntheticModel::linear;
    s.amplitude_mps = 5.0;
    s.duration_s = 200.0;
    s.white = nc.white;
    s.coloured = nc.coloured;
    s.gust_mps = nc.gust_mps;
    s.seed = static_cast<std::uint64_t>(seed);
    return s;
}

TEST(IdentifyMonteCarlo, BiasSpreadAndCoverageWithinTheSpecsBands) {
    const Case c = test::lab_airplane();
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.ok());
    const double wn_true = std::hypot(an.roots.a, an.roots.b), zeta_true = -an.roots.a / wn_true;
    std::printf("case fit    wn bias %%  wn 1sd %%  zeta bias  zeta 1sd  coloured cover wn/zeta  white cover wn/zeta\n");
    for (const NoiseCase& nc : cases()) {
        auto run = [&](int first, int step, Tally& speed, Tally& joint) {
            for (int seed = first; seed <= seeds; seed += step) {
                const SyntheticRecord r = synthetic_flight(c, an.cg(), settings_of(nc, seed));
                const Record all = test::record_of(r, true, true, true);
                std::vector<Fit> single;
                for (const Eigen::VectorXd& y : all.channels) single.push_back(fit({all.times_s, {y}}, Drift::linear, {1.0}));
                const Fit j = fit_joint(all, Drift::linear, &single);
                if (!single[0].ok() || !j.ok()) {
                    ADD_FAILURE() << "case " << nc.name << " seed " << seed << " refused";
                    continue;
                }
                speed.add(single[0], wn_true, zeta_true);
                joint.add(j, wn_true, zeta_true);
                if (!nc.sensor_noise) continue;  // the spread test's false alarms are asserted for a and b
                const auto spread = channel_spread({&single[0], &single[1], &single[2]}, j.lags);
                if (spread) {
                    ++speed.spread_tests;
                    speed.spread_warnings += spread->p_value < 0.01;
                }
            }
        };
        // The seeds over the machine's threads (each its own records; the tallies merged in seed
        // order of each thread, which no statistic depends on).
        const int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 2u, 8u));
        std::vector<Tally> speed(static_cast<std::size_t>(threads)), joint(static_cast<std::size_t>(threads));
        std::vector<std::thread> pool;
        for (int i = 1; i < threads; ++i)
            pool.emplace_back(run, i + 1, threads, std::ref(speed[static_cast<std::size_t>(i)]),
                              std::ref(joint[static_cast<std::size_t>(i)]));
        run(1, threads, speed[0], joint[0]);
        for (std::thread& th : pool) th.join();
        for (std::size_t i = 1; i < speed.size(); ++i) {
            speed[0].merge(speed[i]);
            joint[0].merge(joint[i]);
        }
        for (int k = 0; k < 2; ++k) {
            const Tally& t = k == 0 ? speed[0] : joint[0];
            const Band& band = k == 0 ? nc.speed : nc.joint;
            const std::string label = nc.name + (k == 0 ? " speed" : " joint");
            ASSERT_EQ(t.wn.size(), static_cast<std::size_t>(seeds)) << label;
            const double n = static_cast<double>(t.wn.size());
            const double wn_bias = 100.0 * (mean(t.wn) - wn_true) / wn_true, wn_sd = 100.0 * sd(t.wn) / wn_true;
            const double z_bias = mean(t.zeta) - zeta_true, z_sd = sd(t.zeta);
            const double cc_wn = t.cover_c_wn / n, cc_z = t.cover_c_zeta / n;
            std::printf("%-10s %+8.3f %9.3f %+10.5f %9.5f        %.3f / %.3f          %.3f / %.3f\n", label.c_str(), wn_bias,
                        wn_sd, z_bias, z_sd, cc_wn, cc_z, t.cover_w_wn / n, t.cover_w_zeta / n);
            // Pass bands of spec §15.3: spread <= 1.25 x the table's, bias within 0.25 x its 1 sd.
            EXPECT_LE(wn_sd, 1.25 * band.wn_sd_pct) << label;
            EXPECT_LE(z_sd, 1.25 * band.zeta_sd) << label;
            EXPECT_NEAR(wn_bias, band.wn_bias_pct, 0.25 * band.wn_sd_pct) << label;
            EXPECT_NEAR(z_bias, band.zeta_bias, 0.25 * band.zeta_sd) << label;
            const double floor = nc.sensor_noise ? 0.90 : 0.30;
            EXPECT_GE(cc_wn, floor) << label;
            EXPECT_GE(cc_z, floor) << label;
        }
        if (nc.sensor_noise) {
            std::printf("%-10s channel_spread warnings %d of %d\n", nc.name.c_str(), speed[0].spread_warnings,
                        speed[0].spread_tests);
            EXPECT_LE(speed[0].spread_warnings, speed[0].spread_tests / 10) << nc.name;
        }
    }
}

// The equation error's intervals, which the spec leaves unchecked for coverage (§8: "approximate"),
// measured on the sensor-noise cases a and b, through the whole run (identify_run, as the command
// calls it: gamma from pitch - alpha, the alpha channel without noise). Printed for the method's page
// (docs/identify.md). Measured (200 seeds): white noise (a) omega_n bias -0.016 %, sd 0.21 %, coverage
// 0.98, zeta bias -0.0030 (5 % low: the integral of the pitch noise), coverage 0.79; coloured noise (b)
// omega_n bias -5.6 %, sd 4.5 %, coverage 0.67 / 0.70: the regressors are integrals of noisy signals
// (errors in variables), which no residual-based interval accounts for. Asserted: case a's omega_n
// within 1.5 % (§8's "about 1 %") with its coverage >= 0.90; otherwise regression guards below the
// measured coverages.
TEST(IdentifyMonteCarlo, EquationErrorIntervalsMeasured) {
    const Case c = test::lab_airplane();
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.ok());
    const double wn_true = std::hypot(an.roots.a, an.roots.b), zeta_true = -an.roots.a / wn_true;
    std::printf("equation error  wn bias %%  wn 1sd %%  zeta bias  zeta 1sd  coloured cover wn/zeta\n");
    for (const NoiseCase& nc : cases()) {
        if (!nc.sensor_noise) continue;
        std::vector<double> wn, zeta;
        int cover_wn = 0, cover_zeta = 0;
        for (int seed = 1; seed <= seeds; ++seed) {
            const SyntheticRecord r = synthetic_flight(c, an.cg(), settings_of(nc, seed));
            RunInput in;
            in.times_s = r.times_s;
            auto samples = [](const std::vector<double>& v) {
                return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
            };
            in.samples[speed] = samples(r.speed_mps);
            in.samples[altitude] = samples(r.altitude_m);
            in.samples[pitch] = samples(r.pitch_deg);
            in.samples[alpha] = samples(r.alpha_deg);
            in.channels = {speed, altitude, pitch};
            in.joint = in.channels;
            const identify::Run run = identify_run(in);
            ASSERT_TRUE(run.equation_error) << nc.name << " seed " << seed;
            const EquationError& e = *run.equation_error;
            ASSERT_TRUE(e.natural_frequency && e.damping_ratio && e.sd_natural_frequency && e.sd_damping_ratio)
                << nc.name << " seed " << seed;
            wn.push_back(*e.natural_frequency);
            zeta.push_back(*e.damping_ratio);
            cover_wn += std::abs(*e.natural_frequency - wn_true) <= e.critical * *e.sd_natural_frequency;
            cover_zeta += std::abs(*e.damping_ratio - zeta_true) <= e.critical * *e.sd_damping_ratio;
        }
        const double n = static_cast<double>(wn.size());
        const double wn_bias = 100.0 * (mean(wn) - wn_true) / wn_true;
        std::printf("%-15s %+8.3f %9.3f %+10.5f %9.5f        %.3f / %.3f\n", nc.name.c_str(), wn_bias, 100.0 * sd(wn) / wn_true,
                    mean(zeta) - zeta_true, sd(zeta), cover_wn / n, cover_zeta / n);
        if (nc.name == "a") {
            EXPECT_LT(std::abs(wn_bias), 1.5);
            EXPECT_GE(cover_wn / n, 0.90);
            EXPECT_GE(cover_zeta / n, 0.70);
        } else {
            EXPECT_GE(cover_wn / n, 0.55) << nc.name;
            EXPECT_GE(cover_zeta / n, 0.55) << nc.name;
        }
    }
}

}  // namespace
