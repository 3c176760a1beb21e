// phugoid identify's input and outputs: the automatic window's two-pointer search against brute
// force, the recording's reader, the simulate -> identify round trip through --case (the linear
// model's roots to 1e-8), and the fit table's measured - fitted = residual as printed.
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/flight_test.hpp"
#include "io/input_error.hpp"
#include "test_support.hpp"

namespace {

using phugoid::test::config;
using phugoid::test::run;

TEST(IdentifyWindow, TwoPointerRunEqualsBruteForce) {
    std::mt19937_64 gen(7);
    for (int trial = 0; trial < 200; ++trial) {
        // A random step signal with a few levels, some missing samples.
        std::vector<double> e(60);
        double level = 0.0;
        for (double& x : e) {
            const auto r = gen() % 10;
            if (r < 2) level += static_cast<double>(static_cast<int>(gen() % 5) - 2) * 0.03;
            x = r == 9 && gen() % 3 == 0 ? std::nan("") : level;
        }
        const double band = 0.06;
        std::size_t bi = 0, bj = 0;
        bool found = false;
        for (std::size_t i = 0; i < e.size(); ++i)
            for (std::size_t j = i; j < e.size(); ++j) {
                bool ok = true;
                double mn = INFINITY, mx = -INFINITY;
                for (std::size_t k = i; k <= j && ok; ++k) {
                    if (std::isnan(e[k])) ok = false;
                    mn = std::min(mn, e[k]);
                    mx = std::max(mx, e[k]);
                }
                if (!ok || mx - mn > band) continue;
                if (!found || j - i > bj - bi) {
                    bi = i;
                    bj = j;
                    found = true;
                }
            }
        const auto run2 = phugoid::io::longest_band_run(e, band);
        ASSERT_EQ(run2.has_value(), found);
        if (found) {
            EXPECT_EQ((*run2)[0], bi) << trial;
            EXPECT_EQ((*run2)[1], bj) << trial;
        }
    }
}

phugoid::io::FlightTestSpec spec_of(std::vector<double> missing = {}) {
    phugoid::io::FlightTestSpec s;
    phugoid::io::ColumnRef t, v;
    t.header = "t";
    v.header = "TAS [km/h]";
    v.to_si = 1000.0 / 3600.0;
    s.columns[0] = t;
    s.columns[1] = v;
    s.missing_values = std::move(missing);
    return s;
}

TEST(IdentifyRecording, HeadersQuotesCommentsAndSentinels) {
    const std::string text = "# a comment\n\n t ; \"TAS [km/h]\" ; note\n0;360;a\n0.5;-9999;b\n1;nan;c\n1.5;1e-310;d\n";
    const auto rec = phugoid::io::parse_recording(spec_of({-9999}), "r.csv", text);
    ASSERT_EQ(rec.rows, 4u);
    EXPECT_DOUBLE_EQ(rec.values[1][0], 100.0);  // 360 km/h
    for (std::size_t i = 1; i < 4; ++i) EXPECT_TRUE(std::isnan(rec.values[1][i])) << i;
    EXPECT_EQ(rec.line[0], 4);
    EXPECT_EQ(rec.column_names[1], "TAS [km/h]");
}

TEST(IdentifyRecording, ErrorsNameFileLineAndField) {
    try {
        phugoid::io::parse_recording(spec_of(), "r.csv", "t,TAS [km/h]\n0,100\n1,1O0\n");
        FAIL() << "no error";
    } catch (const phugoid::io::InputError& e) {
        EXPECT_EQ(e.where().line, 3);
        EXPECT_EQ(e.where().column, 2);
        EXPECT_NE(e.message().find("expected a number, got \"1O0\""), std::string::npos) << e.message();
    }
    EXPECT_THROW(phugoid::io::parse_recording(spec_of(), "r.csv", "t,TAS [km/h]\n0,100\n,100\n"), phugoid::io::InputError);
    EXPECT_THROW(phugoid::io::parse_recording(spec_of(), "r.csv", "t,speed\n0,100\n"), phugoid::io::InputError);
}

// A noise-free linear record through the files a user would write: the joint and per-channel fits
// return the linear CG model's omega_n and zeta to 1e-8 (spec §15.2).
TEST(IdentifyRoundTrip, SimulateThenIdentifyReturnsTheModelsRoots) {
    const std::filesystem::path dir = phugoid::test::empty_test_scratch_dir();
    const std::string csv = (dir / "run.csv").string(), cas = (dir / "run.yaml").string(), truth = (dir / "truth.json").string();
    std::vector<std::string> args{"simulate-flight-test", config("lab-airplane.yaml"), "--set", "simulate.model=linear",
                                  "--output", csv, "--case", cas, "--truth", truth};
    for (const char* q : {"speed", "altitude", "pitch"})
        for (const char* kind : {"white", "coloured"}) {
            args.push_back("--set");
            args.push_back(std::string("simulate.noise.") + kind + "." + q + "=0");
        }
    const auto sim = run(args);
    ASSERT_EQ(sim.code, 0) << sim.err;
    std::ifstream in(truth);
    const nlohmann::json t = nlohmann::json::parse(in);
    const double wn = t["phugoid"]["natural_frequency_rad_s"], zeta = t["phugoid"]["damping_ratio"];
    EXPECT_NEAR(wn, 0.226326, 1e-6);  // spec §15.3
    const auto id = run({"identify", cas, "--format", "json"});
    ASSERT_EQ(id.code, 0) << id.err;
    const nlohmann::json j = nlohmann::json::parse(id.out);
    EXPECT_NEAR(j["joint"]["natural_frequency_rad_s"].get<double>(), wn, 1e-8 * wn);
    EXPECT_NEAR(j["joint"]["damping_ratio"].get<double>(), zeta, 1e-8);
    for (const char* c : {"speed", "altitude", "pitch"}) {
        EXPECT_NEAR(j["channels"][c]["natural_frequency_rad_s"].get<double>(), wn, 1e-8 * wn) << c;
        EXPECT_NEAR(j["channels"][c]["damping_ratio"].get<double>(), zeta, 1e-8) << c;
        EXPECT_NEAR(j["peaks"][c]["natural_frequency_rad_s"].get<double>(), wn, 1e-3 * wn) << c;
        EXPECT_NEAR(j["peaks"][c]["damping_ratio"].get<double>(), zeta, 1e-4) << c;
    }
    // The CG model's row agrees with the measurement (the same model made the record).
    const nlohmann::json& cg = j["prediction"]["comparison"][0];
    EXPECT_EQ(cg["model"], "cg");
    EXPECT_LT(std::abs(cg["rel_error_natural_frequency"].get<double>()), 1e-8);
    EXPECT_EQ(j["ci_covers"], "measurement_noise");
    EXPECT_EQ(j["flying_qualities"]["level"], 1);
}

TEST(IdentifyOutput, FitTableResidualIsMeasuredMinusFittedAsPrinted) {
    const auto r = run({"identify", config("lab-airplane-flight.yaml"), "--format", "csv", "--table", "fit"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header.substr(0, 71), "t_s,speed_mps_measured,speed_mps_fitted,speed_mps_baseline,speed_mps_re");
    int rows = 0;
    for (std::string line; std::getline(lines, line); ++rows) {
        std::vector<double> v;
        std::istringstream fields(line);
        for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
        ASSERT_EQ(v.size(), 13u);
        for (std::size_t k = 1; k < 13; k += 4) EXPECT_EQ(v[k] - v[k + 1], v[k + 3]) << line;
    }
    EXPECT_EQ(rows, 2001);
}

}  // namespace
