// phugoid identify's input and outputs: the automatic window's two-pointer search against brute
// force, the recording's reader, calibrated airspeed and the temperature column, the simulate -> identify round trip through --case (the linear
// model's roots to 1e-8), and the fit table's measured - fitted = residual as printed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/airspeed.hpp"
#include "core/atmosphere.hpp"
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
                double mn = std::numeric_limits<double>::infinity(), mx = -std::numeric_limits<double>::infinity();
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

// The case --case writes is the case as merged, every model it holds included: a record of the lab
// airplane given the Navion's pitch data (two files and a --set) identifies with the full model's rows
// beside the CG model's, and the written case analyses to the same roots as the merged source.
TEST(IdentifyRoundTrip, WrittenCaseKeepsThePitchDataAndEveryKey) {
    const std::filesystem::path dir = phugoid::test::empty_test_scratch_dir();
    const std::string csv = (dir / "run.csv").string(), cas = (dir / "run.yaml").string();
    const std::vector<std::string> source{config("navion.yaml"), config("lab-airplane.yaml"), "--set", "aircraft.mass=1200 kg"};
    std::vector<std::string> args{"simulate-flight-test"};
    args.insert(args.end(), source.begin(), source.end());
    args.insert(args.end(), {"--output", csv, "--case", cas});
    const auto sim = run(args);
    ASSERT_EQ(sim.code, 0) << sim.err;
    std::vector<std::string> analyze_source{"analyze"};
    analyze_source.insert(analyze_source.end(), source.begin(), source.end());
    analyze_source.insert(analyze_source.end(), {"--format", "json"});
    const auto a = run(analyze_source), b = run({"analyze", cas, "--format", "json"});
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    const nlohmann::json ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
    EXPECT_EQ(ja["roots"], jb["roots"]);
    EXPECT_EQ(ja["full_model"]["modes"], jb["full_model"]["modes"]);
    const auto id = run({"identify", cas, "--format", "json"});
    ASSERT_EQ(id.code, 0) << id.err;
    const nlohmann::json j = nlohmann::json::parse(id.out);
    std::vector<std::string> models;
    for (const auto& row : j["prediction"]["comparison"]) models.push_back(row["model"]);
    for (const char* m : {"cg", "full", "quasi_static", "phillips", "lanchester"})
        EXPECT_NE(std::find(models.begin(), models.end(), m), models.end()) << m;
}

// Each model's phugoid level beside the measured one (spec §11, §12), by MIL-F-8785C 3.2.1.2's
// limits applied to the row's own zeta: Level 1 from 0.04, Level 2 from 0.
TEST(IdentifyOutput, ComparisonRowsCarryTheModelsLevel) {
    const auto r = run({"identify", config("lab-airplane-flight.yaml"), "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const auto& rows = j["prediction"]["comparison"];
    ASSERT_GE(rows.size(), 3u);
    int levels_1 = 0, levels_2 = 0;
    for (const auto& row : rows) {
        const double zeta = row["damping_ratio"].get<double>();
        const int expected = zeta >= 0.04 ? 1 : zeta >= 0.0 ? 2 : 3;
        EXPECT_EQ(row["level"].get<int>(), expected) << row["model"];
        (expected == 1 ? levels_1 : levels_2) += 1;
    }
    // The record's models straddle 0.04: the CG model (0.0595) is Level 1, the equation error's 0.034 is 2.
    EXPECT_GE(levels_1, 1);
    EXPECT_GE(levels_2, 1);
    const auto csv = run({"identify", config("lab-airplane-flight.yaml"), "--format", "csv", "--table", "comparison"});
    ASSERT_EQ(csv.code, 0) << csv.err;
    const std::string header = csv.out.substr(0, csv.out.find('\n'));
    EXPECT_EQ(header.substr(header.rfind(',') + 1), "level");
    // The measured row's level is the joint fit's (zeta 0.0592: Level 1).
    const std::string measured = csv.out.substr(header.size() + 1, csv.out.find('\n', header.size() + 1) - header.size() - 1);
    EXPECT_EQ(measured.substr(measured.rfind(',') + 1), "1") << measured;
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

namespace {

// The inverse, written from the textbook relations with the published constants (gamma 1.4,
// R 287.05287 J/(kg K), p0 101325 Pa, T0 288.15 K): the oracle of the CAS -> TAS conversion.
double calibrated_from_true(double V, double p, double T) {
    const double g = 1.4, R = 287.05287, p0 = 101325.0, a0 = std::sqrt(g * R * 288.15);
    const double M = V / std::sqrt(g * R * T);
    const double qc = p * (std::pow(1.0 + 0.2 * M * M, 3.5) - 1.0);
    return a0 * std::sqrt(5.0 * (std::pow(qc / p0 + 1.0, 1.0 / 3.5) - 1.0));
}

TEST(IdentifyAirspeed, CalibratedIsTrueAtSeaLevelIsa) {
    for (double V : {20.0, 61.7, 150.0, 300.0}) EXPECT_NEAR(phugoid::true_airspeed(V, 101325.0, 288.15).speed_mps, V, 1e-13 * V);
}

TEST(IdentifyAirspeed, TrueToCalibratedToTrueRoundTrips) {
    for (double H = 0.0; H <= 12000.0; H += 1500.0) {
        phugoid::Condition at;
        at.altitude_m = H;
        const phugoid::AtmosphereState s = phugoid::atmosphere_at(at);
        for (double M : {0.1, 0.3, 0.6, 0.9}) {
            const double V = M * std::sqrt(1.4 * 287.05287 * s.temperature_K);
            const double Vc = calibrated_from_true(V, s.pressure_Pa, s.temperature_K);
            const phugoid::TrueAirspeed back = phugoid::true_airspeed(Vc, s.pressure_Pa, s.temperature_K);
            EXPECT_NEAR(back.speed_mps, V, 1e-12 * V) << H << " m, M " << M;
            EXPECT_NEAR(back.mach, M, 1e-12) << H;
        }
    }
}

// The shipped record with its speed rewritten as the calibrated airspeed it is on a day of ISA +
// dT (the static temperature T_ISA(H) + dT), and with that temperature as a column in degC when
// `temperature_column`.
std::filesystem::path write_calibrated_record(const std::filesystem::path& dir, double dT, bool temperature_column) {
    const std::filesystem::path path = dir / (temperature_column ? "cas-t.csv" : "cas.csv");
    std::ifstream in(config("lab-airplane-run1.csv"));
    std::ofstream out(path);
    std::string line;
    std::getline(in, line);
    out << line << (temperature_column ? ",oat_C" : "") << '\n';
    const double kt = 1852.0 / 3600.0, ft = 0.3048;
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
        phugoid::Condition at;
        at.altitude_m = std::stod(f[2]) * ft;
        const phugoid::AtmosphereState s = phugoid::atmosphere_at(at);
        const double T = s.temperature_K + dT;
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", calibrated_from_true(std::stod(f[1]) * kt, s.pressure_Pa, T) / kt);
        out << f[0] << ',' << buf << ',' << f[2] << ',' << f[3] << ',' << f[4] << ',' << f[5];
        if (temperature_column) {
            std::snprintf(buf, sizeof buf, "%.17g", T - 273.15);
            out << ',' << buf;
        }
        out << '\n';
    }
    return path;
}

// The shipped record with its speed rewritten as calibrated airspeed identifies as the true one.
TEST(IdentifyAirspeed, CasRecordAgreesWithTasRecord) {
    const std::filesystem::path dir = phugoid::test::empty_test_scratch_dir();
    const std::string cas_file = write_calibrated_record(dir, 0.0, false).string();
    const auto tas = run({"identify", config("lab-airplane-flight.yaml"), "--format", "json"});
    const auto cas = run({"identify", config("lab-airplane-flight.yaml"), "--set", "flight_test.file=" + cas_file,
                          "--set", "flight_test.speed_is=cas", "--format", "json"});
    ASSERT_EQ(tas.code, 0) << tas.err;
    ASSERT_EQ(cas.code, 0) << cas.err;
    const auto jt = nlohmann::json::parse(tas.out), jc = nlohmann::json::parse(cas.out);
    EXPECT_EQ(jc["data"]["channels"]["speed"]["speed_is"], "cas");
    for (const char* k : {"natural_frequency_rad_s", "damping_ratio"}) {
        EXPECT_NEAR(jc["joint"][k].get<double>(), jt["joint"][k].get<double>(), 1e-6 * jt["joint"][k].get<double>()) << k;
        EXPECT_NEAR(jc["channels"]["speed"][k].get<double>(), jt["channels"]["speed"][k].get<double>(),
                    1e-6 * jt["channels"]["speed"][k].get<double>()) << k;
    }
}

// The temperature column (degC) is the static temperature of the CAS -> TAS conversion and of the
// height scale: a calibrated record of an ISA + 15 K day with its temperature column identifies as
// the true-airspeed record with flight_test.isa_offset = 15 K, the height-dependent numbers (the
// equation error's Gamma_H, the height amplitude) included. Without the column the conversion takes
// ISA's temperature, and the reference speed is low by sqrt(T_ISA/T) (about 2.6 %).
TEST(IdentifyAirspeed, TemperatureColumnDrivesTheConversionAndTheHeightScale) {
    const std::filesystem::path dir = phugoid::test::empty_test_scratch_dir();
    const std::string with_t = write_calibrated_record(dir, 15.0, true).string();
    const std::string without_t = write_calibrated_record(dir, 15.0, false).string();
    const auto tas = run({"identify", config("lab-airplane-flight.yaml"), "--set", "flight_test.isa_offset=15 K", "--format", "json"});
    const auto cas = run({"identify", config("lab-airplane-flight.yaml"), "--set", "flight_test.file=" + with_t, "--set",
                          "flight_test.speed_is=cas", "--set", "flight_test.columns.temperature=oat_C", "--set",
                          "flight_test.units.temperature=degC", "--format", "json"});
    const auto isa = run({"identify", config("lab-airplane-flight.yaml"), "--set", "flight_test.file=" + without_t, "--set",
                          "flight_test.speed_is=cas", "--format", "json"});
    ASSERT_EQ(tas.code, 0) << tas.err;
    ASSERT_EQ(cas.code, 0) << cas.err;
    ASSERT_EQ(isa.code, 0) << isa.err;
    const auto jt = nlohmann::json::parse(tas.out), jc = nlohmann::json::parse(cas.out), ji = nlohmann::json::parse(isa.out);
    EXPECT_EQ(jc["data"]["channels"]["temperature"]["unit"], "degC");
    for (const char* k : {"natural_frequency_rad_s", "damping_ratio"})
        EXPECT_NEAR(jc["joint"][k].get<double>(), jt["joint"][k].get<double>(), 1e-6 * jt["joint"][k].get<double>()) << k;
    for (const char* k : {"Gamma_H", "Gamma_V", "A3"}) {
        const double a = jc["equation_error"][k].get<double>(), b = jt["equation_error"][k].get<double>();
        EXPECT_NEAR(a, b, 1e-6 * std::abs(b)) << k;
    }
    const double V_t = jt["reference"]["speed_mps"].get<double>(), V_c = jc["reference"]["speed_mps"].get<double>();
    const double V_i = ji["reference"]["speed_mps"].get<double>();
    EXPECT_NEAR(V_c, V_t, 1e-7 * V_t);
    // T_ISA at the record's 914 m pressure altitude: 288.15 - 0.0065 * 914.4 K.
    const double T_isa = 288.15 - 0.0065 * 914.4;
    EXPECT_NEAR(V_i / V_t, std::sqrt(T_isa / (T_isa + 15.0)), 2e-3);
}

TEST(IdentifyAirspeed, TemperatureColumnErrors) {
    const std::filesystem::path dir = phugoid::test::empty_test_scratch_dir();
    const std::string with_t = write_calibrated_record(dir, 15.0, true).string();
    const std::vector<std::string> base{"identify", config("lab-airplane-flight.yaml"), "--set", "flight_test.file=" + with_t,
                                        "--set", "flight_test.columns.temperature=oat_C"};
    auto with = [&](std::vector<std::string> extra) {
        std::vector<std::string> a = base;
        a.insert(a.end(), extra.begin(), extra.end());
        return run(a);
    };
    const auto no_unit = with({});
    EXPECT_EQ(no_unit.code, 2);
    EXPECT_NE(no_unit.err.find("temperature is mapped to column \"oat_C\" but has no unit: give flight_test.units.temperature (e.g. degC)"),
              std::string::npos) << no_unit.err;
    const auto fahrenheit = with({"--set", "flight_test.units.temperature=degF"});
    EXPECT_EQ(fahrenheit.code, 2);
    EXPECT_NE(fahrenheit.err.find("(K, degC), got \"degF\""), std::string::npos) << fahrenheit.err;
    // degC given as kelvin: 20 K of static air is not plausible, located at the first row.
    const auto kelvin = with({"--set", "flight_test.units.temperature=K"});
    EXPECT_EQ(kelvin.code, 2);
    EXPECT_NE(kelvin.err.find("cas-t.csv:2:7"), std::string::npos) << kelvin.err;
    EXPECT_NE(kelvin.err.find("not plausible (check flight_test.units.temperature)"), std::string::npos) << kelvin.err;
}

}  // namespace
