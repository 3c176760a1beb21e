// phugoid export: the transfer functions (docs/export.md) against the spec's Navion numbers and the
// identities every transfer function meets (poles = eig(A), num(0)/den(0) = DC gain, G(iw) from
// num/den = c (iwI - A)^-1 b, factored = polynomial form), the exported matrices against analyze's
// JSON, the command's errors, and the Octave and Python scripts run (when the tools are installed).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/analysis.hpp"
#include "core/transfer_function.hpp"
#include "io/case_loader.hpp"
#include "io/export_model.hpp"
#include "test_support.hpp"

namespace phugoid {
namespace {

using test::config;
using test::run;
using nlohmann::json;
using C = std::complex<double>;

Analysis analyze_config(const std::string& name) { return analyze(io::load_case({io::CaseSource{config(name)}}, {})); }

const io::ExportModel& model_named(const std::vector<io::ExportModel>& models, const std::string& name) {
    for (const io::ExportModel& m : models)
        if (m.model == name) return m;
    throw std::runtime_error("no model " + name);
}

const io::ExportTransferFunction& tf_named(const io::ExportModel& m, const std::string& name) {
    for (const io::ExportTransferFunction& t : m.transfer_functions)
        if (t.name == name) return t;
    throw std::runtime_error("no transfer function " + name);
}

// The ratio of two polynomials at s.
C ratio(const TransferFunction& tf, C s) { return polynomial_value(tf.num, s) / polynomial_value(tf.den, s); }

// ---- the spec's Navion (configs/navion.yaml, ISA, full model) ----

TEST(ExportNavion, DenominatorIsTheQuinticOfTheSpec) {
    const io::ExportModel full = model_named(io::export_models(analyze_config("navion.yaml"), "full"), "full");
    const std::vector<double> expected{1.0, 5.0479518213786125, 13.091328052661689, 0.9462461588143419,
                                       0.5959713384126525, 0.0005556343642418025};
    const TransferFunction& tf = tf_named(full, "q/de").tf;
    ASSERT_EQ(tf.den.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_REL(tf.den[i], expected[i], 1e-9) << i;
}

TEST(ExportNavion, PitchRateToElevatorHasAnExactZeroAtTheOrigin) {
    const io::ExportModel full = model_named(io::export_models(analyze_config("navion.yaml"), "full"), "full");
    const io::ExportTransferFunction& t = tf_named(full, "q/de");
    EXPECT_EQ(t.variable, "full_q_de");
    EXPECT_EQ(t.unit, "rad/s per rad");
    const TransferFunction& tf = t.tf;
    // the spec: -11.733702 s^4 - 23.401399 s^3 - 1.7219443 s^2 - 7.5087924e-4 s + 0 (its 6.7e-14 is noise)
    const std::vector<double> num{-11.733701633612421, -23.401398561842978, -1.721944253701646, -0.0007508792360471968};
    ASSERT_EQ(tf.num.size(), 5u);
    for (std::size_t i = 0; i < num.size(); ++i) EXPECT_REL(tf.num[i], num[i], 1e-9) << i;
    EXPECT_EQ(tf.num[4], 0.0);
    ASSERT_EQ(tf.zeros.size(), 4u);
    EXPECT_EQ(tf.zeros[0], C(0.0, 0.0));
    const std::vector<double> zeros{-0.00043867947617275935, -0.0760619824965107, -1.9178741135719095};
    for (std::size_t i = 0; i < zeros.size(); ++i) {
        EXPECT_REL(tf.zeros[i + 1].real(), zeros[i], 1e-9) << i;
        EXPECT_EQ(tf.zeros[i + 1].imag(), 0.0) << i;
    }
    EXPECT_REL(tf.gain, -11.733701633612421, 1e-9);
    ASSERT_TRUE(tf.dc_gain);
    EXPECT_EQ(*tf.dc_gain, 0.0);
}

TEST(ExportNavion, DcGainsOfTheSpec) {
    const io::ExportModel full = model_named(io::export_models(analyze_config("navion.yaml"), "full"), "full");
    const TransferFunction& theta = tf_named(full, "theta/de").tf;
    EXPECT_PRINTED(theta.dc_gain, -1.3513909);
    // theta/de: q/de's zeros without the origin
    ASSERT_EQ(theta.zeros.size(), 3u);
    EXPECT_REL(theta.zeros[0].real(), -0.00043867947617275935, 1e-8);
    EXPECT_REL(theta.zeros[1].real(), -0.0760619824965107, 1e-8);
    EXPECT_REL(theta.zeros[2].real(), -1.9178741135719095, 1e-8);
    EXPECT_PRINTED(tf_named(full, "V/dT").tf.dc_gain, 17.8816);
    EXPECT_EQ(tf_named(full, "V/dT").unit, "m/s per 1");
}

// h/dT's leading coefficient is genuine, not noise: this trim's alpha of 5e-9 rad leaves a 2e-12 in
// the gamma row of B's dT column; it gives a zero near -4e9.
TEST(ExportNavion, HeightToThrustKeepsItsTinyLeadingCoefficient) {
    const io::ExportModel full = model_named(io::export_models(analyze_config("navion.yaml"), "full"), "full");
    const TransferFunction& tf = tf_named(full, "h/dT").tf;
    ASSERT_EQ(tf.num.size(), 4u);
    EXPECT_PRINTED(tf.num[0], 1.1e-10);
    ASSERT_EQ(tf.zeros.size(), 3u);
    EXPECT_GT(std::abs(tf.zeros[2]), 3e9);
    EXPECT_LT(std::abs(tf.zeros[2]), 5e9);
    EXPECT_EQ(tf.zeros[2].imag(), 0.0);
}

TEST(ExportNavion, PolesInAnalyzesOrder) {
    const Analysis an = analyze_config("navion.yaml");
    const io::ExportModel full = model_named(io::export_models(an, "all"), "full");
    ASSERT_EQ(full.poles.size(), 5u);
    EXPECT_REL(full.poles[0].real(), -0.000933683519145485, 1e-9);
    EXPECT_REL(full.poles[1].real(), -2.4960405586305647, 1e-9);
    EXPECT_REL(full.poles[1].imag(), 2.5564683318013977, 1e-9);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(full.poles[i], an.full->eigenvalues[i]) << i;
    for (const io::ExportTransferFunction& t : full.transfer_functions) EXPECT_EQ(t.tf.poles, full.poles) << t.name;
    // the twelve of the spec, in its order
    std::vector<std::string> names;
    for (const io::ExportTransferFunction& t : full.transfer_functions) names.push_back(t.name);
    EXPECT_EQ(names, (std::vector<std::string>{"q/de", "theta/de", "V/de", "h/de", "alpha/de", "gamma/de", "q/dT",
                                               "theta/dT", "V/dT", "h/dT", "alpha/dT", "gamma/dT"}));
}

// ---- the identities, on four shipped cases ----

// |dl| <= 1e-9 |l| + 1e-12 |A| between each pole and the nearest eigenvalue of A by an independent solve.
void expect_poles_are_eigenvalues(const io::ExportModel& m) {
    const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(m.A).eigenvalues();
    ASSERT_EQ(static_cast<Eigen::Index>(m.poles.size()), eig.size());
    std::vector<bool> used(m.poles.size(), false);
    for (Eigen::Index i = 0; i < eig.size(); ++i) {
        std::size_t best = 0;
        double distance = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < m.poles.size(); ++j)
            if (!used[j] && std::abs(m.poles[j] - eig(i)) < distance) {
                distance = std::abs(m.poles[j] - eig(i));
                best = j;
            }
        used[best] = true;
        EXPECT_LE(distance, 1e-9 * std::abs(eig(i)) + 1e-12 * m.A.norm()) << m.model << " eigenvalue " << eig(i);
    }
}

void expect_identities(const io::ExportModel& m, const std::vector<double>& frequencies) {
    expect_poles_are_eigenvalues(m);
    const auto n = m.A.rows();
    for (const io::ExportTransferFunction& t : m.transfer_functions) {
        const TransferFunction& tf = t.tf;
        SCOPED_TRACE(t.variable);
        EXPECT_EQ(tf.den.front(), 1.0);
        EXPECT_EQ(tf.den.size(), static_cast<std::size_t>(n) + 1);
        EXPECT_EQ(tf.gain, tf.num.front());
        // num(0)/den(0) = the DC gain of the LU solve
        if (tf.dc_gain && tf.den.back() != 0.0) {
            const Eigen::VectorXd x = m.A.fullPivLu().solve(Eigen::VectorXd(m.B.col(t.input)));
            const double lu = -m.C.row(t.output).dot(x);
            const double scale = m.C.row(t.output).norm() * x.norm();
            EXPECT_NEAR(tf.num.back() / tf.den.back(), *tf.dc_gain, 1e-9 * std::abs(*tf.dc_gain) + 1e-12 * scale);
            EXPECT_NEAR(*tf.dc_gain, lu, 1e-9 * std::abs(lu) + 1e-12 * scale);
        }
        for (double w : frequencies) {
            const C s(0.0, w);
            const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - m.A.cast<C>();
            const Eigen::VectorXcd x = M.partialPivLu().solve(Eigen::VectorXcd(m.B.col(t.input).cast<C>()));
            const C direct = (m.C.row(t.output).cast<C>() * x)(0);
            const double noise = 1e-13 * m.C.row(t.output).norm() * x.norm();
            const C polynomial = ratio(tf, s);
            EXPECT_LE(std::abs(polynomial - direct), 1e-9 * std::abs(direct) + noise) << "w = " << w;
            // K prod(s - z)/prod(s - p) = num/den
            C factored = tf.gain;
            for (const C& z : tf.zeros) factored *= s - z;
            for (const C& p : tf.poles) factored /= s - p;
            EXPECT_LE(std::abs(factored - polynomial), 1e-9 * std::abs(polynomial) + noise) << "w = " << w;
        }
    }
}

double pair_frequency(const Mode& m) { return m.characteristic_frequency_rad_s; }

TEST(ExportIdentities, FullAndCgModelsOfNavionAndAirbus) {
    for (const char* name : {"navion.yaml", "airbus.yaml"}) {
        SCOPED_TRACE(name);
        const Analysis an = analyze_config(name);
        const std::vector<io::ExportModel> models = io::export_models(an, "all");
        ASSERT_EQ(models.size(), 2u);
        EXPECT_EQ(models[0].model, "full");
        EXPECT_EQ(models[1].model, "cg");
        const double w_ph = pair_frequency(an.full->modes.phugoid), w_sp = pair_frequency(an.full->modes.short_period);
        expect_identities(models[0], {w_ph, w_sp});
        expect_identities(models[1], {*an.modes.natural_frequency_rad_s, w_sp});
        EXPECT_EQ(models[0].transfer_functions.size(), 12u);
        EXPECT_EQ(models[1].transfer_functions.size(), 6u);
    }
}

TEST(ExportIdentities, CgModelOfTheMirage) {
    const Analysis an = analyze_config("mirage-iii.yaml");
    const std::vector<io::ExportModel> models = io::export_models(an, "all");
    ASSERT_EQ(models.size(), 1u);
    const io::ExportModel& cg = models[0];
    EXPECT_EQ(cg.model, "cg");
    const double w = *an.modes.natural_frequency_rad_s;
    expect_identities(cg, {w, 10.0 * w});
    std::vector<std::string> names;
    for (const io::ExportTransferFunction& t : cg.transfer_functions) names.push_back(t.variable);
    EXPECT_EQ(names, (std::vector<std::string>{"cg_V_alpha", "cg_h_alpha", "cg_gamma_alpha", "cg_V_dT", "cg_h_dT",
                                               "cg_gamma_dT"}));
    // V_mps = V_e V_hat: C(0, 0) is the trim speed, 200 m/s
    EXPECT_EQ(cg.C(0, 0), 200.0);
}

TEST(ExportIdentities, EtkinFormOfThe747HasNoInputs) {
    const Analysis an = analyze_config("boeing-747-etkin.yaml");
    const std::vector<io::ExportModel> models = io::export_models(an, "all");
    ASSERT_EQ(models.size(), 1u);
    EXPECT_EQ(models[0].model, "etkin");
    EXPECT_EQ(models[0].B.cols(), 0);
    EXPECT_EQ(models[0].D.rows(), 4);
    EXPECT_EQ(models[0].D.cols(), 0);
    EXPECT_TRUE(models[0].C.isIdentity(0.0));
    EXPECT_TRUE(models[0].transfer_functions.empty());
    expect_poles_are_eigenvalues(models[0]);
}

// CR-2144's 747 at FC10 as dimensional derivatives: its 4 states, the elevator as its input, q, theta,
// u, w for delta_e, and the identities at its two pairs' frequencies.
TEST(ExportIdentities, DimensionalModelOfThe747Fc10) {
    const Analysis an = analyze_config("boeing-747-fc10-dimensional.yaml");
    ASSERT_TRUE(an.dimensional && an.dimensional->ok());
    const std::vector<io::ExportModel> models = io::export_models(an, "all");
    ASSERT_EQ(models.size(), 1u);
    const io::ExportModel& m = models[0];
    EXPECT_EQ(m.model, "dimensional");
    EXPECT_EQ(m.B.cols(), 1);
    EXPECT_TRUE(m.C.isIdentity(0.0));
    std::vector<std::string> names;
    for (const io::ExportTransferFunction& t : m.transfer_functions) names.push_back(t.variable);
    EXPECT_EQ(names, (std::vector<std::string>{"dimensional_q_de", "dimensional_theta_de", "dimensional_u_de",
                                               "dimensional_w_de"}));
    expect_identities(m, {pair_frequency(an.dimensional->modes.phugoid), pair_frequency(an.dimensional->modes.short_period)});
    // q/de's numerator has its zero at the origin (a constant pitch rate needs a growing attitude).
    EXPECT_EQ(m.transfer_functions[0].tf.num.back(), 0.0);
}

// A linear_model case without B's entries: B of 0 columns, no inputs, no transfer functions.
TEST(ExportIdentities, LinearModelWithoutBHasNoInputs) {
    const Analysis an = analyze_config("airbus-linear.yaml");
    const std::vector<io::ExportModel> models = io::export_models(an, "all");
    ASSERT_EQ(models.size(), 1u);
    EXPECT_EQ(models[0].model, "cg");
    EXPECT_EQ(models[0].B.rows(), 3);
    EXPECT_EQ(models[0].B.cols(), 0);
    EXPECT_TRUE(models[0].inputs.empty());
    EXPECT_TRUE(models[0].transfer_functions.empty());
    EXPECT_EQ(models[0].A(2, 1), -5.90646e-6);  // Gamma_H as the case gives it
    expect_poles_are_eigenvalues(models[0]);
}

// A neutral height root (constant density: s1 = 0 exactly) leaves no DC gain.
TEST(ExportIdentities, NoDcGainWithANeutralHeightRoot) {
    for (const char* model : {"full", "cg"}) {
        const Analysis an = analyze(io::load_case({io::CaseSource{config("navion.yaml")}},
                                                  {{"condition.atmosphere=constant_density"}}));
        const io::ExportModel m = io::export_models(an, model).front();
        EXPECT_EQ(m.characteristic.back(), 0.0) << model;
        for (const io::ExportTransferFunction& t : m.transfer_functions) EXPECT_FALSE(t.tf.dc_gain) << t.variable;
        expect_identities(m, {0.1, 3.0});
    }
}

// Faddeev-LeVerrier on a hand-made system: G(s) = (s + 3)/((s + 1)(s + 2)) in companion form.
TEST(TransferFunction, HandMadeSecondOrder) {
    Eigen::MatrixXd A(2, 2);
    A << 0, 1, -2, -3;
    const Eigen::VectorXd b = Eigen::Vector2d(0, 1);
    const Eigen::RowVectorXd c = Eigen::RowVector2d(3, 1);
    const std::vector<double> characteristic{3.0, 2.0};
    const std::vector<C> poles{C(-1, 0), C(-2, 0)};
    const TransferFunction tf = transfer_function(A, b, c, 0.5, characteristic, poles);
    // c adj b = s + 3, plus d den = 0.5 s^2 + 1.5 s + 1: 0.5 (s^2 + 5 s + 8), zeros -2.5 +- i sqrt(7)/2
    EXPECT_EQ(tf.num, (std::vector<double>{0.5, 2.5, 4.0}));
    EXPECT_EQ(tf.gain, 0.5);
    ASSERT_EQ(tf.zeros.size(), 2u);
    EXPECT_NEAR(tf.zeros[0].real(), -2.5, 1e-14);
    EXPECT_NEAR(tf.zeros[0].imag(), std::sqrt(7.0) / 2.0, 1e-14);
    EXPECT_EQ(tf.zeros[1], std::conj(tf.zeros[0]));
    ASSERT_TRUE(tf.dc_gain);
    EXPECT_NEAR(*tf.dc_gain, 3.0 / 2.0 + 0.5, 1e-15);  // G(0) = 3/2 + d
}

// An input that reaches no output (the elevator's column of B without Cm_delta and CL_delta): G = 0.
TEST(TransferFunction, IdenticallyZero) {
    Eigen::MatrixXd A(2, 2);
    A << 0, 1, -2, -3;
    const std::vector<double> characteristic{3.0, 2.0};
    const std::vector<C> poles{C(-1, 0), C(-2, 0)};
    const TransferFunction tf =
        transfer_function(A, Eigen::Vector2d::Zero(), Eigen::RowVector2d(3, 1), 0.0, characteristic, poles);
    EXPECT_EQ(tf.num, std::vector<double>{0.0});
    EXPECT_EQ(tf.gain, 0.0);
    EXPECT_TRUE(tf.zeros.empty());
    ASSERT_TRUE(tf.dc_gain);
    EXPECT_EQ(*tf.dc_gain, 0.0);
    EXPECT_EQ(tf.den, (std::vector<double>{1.0, 3.0, 2.0}));
}

TEST(TransferFunction, RootsKeepPairsTogetherPositiveImaginaryFirst) {
    // (s^2 + 2 s + 5)(s + 3) s = s^4 + 5 s^3 + 11 s^2 + 15 s
    const std::vector<C> r = polynomial_roots(std::vector<double>{1, 5, 11, 15, 0});
    ASSERT_EQ(r.size(), 4u);
    EXPECT_EQ(r[0], C(0, 0));
    EXPECT_NEAR(r[1].real(), -1.0, 1e-13);
    EXPECT_NEAR(r[1].imag(), 2.0, 1e-13);
    EXPECT_EQ(r[2], std::conj(r[1]));
    EXPECT_NEAR(r[3].real(), -3.0, 1e-13);
}

// ---- the command ----

json export_json_of(const std::string& name) {
    const test::Result r = run({"export", "json", config(name)});
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(r.out);
}

json analyze_json_of(const std::string& name) {
    const test::Result r = run({"analyze", config(name), "--format", "json"});
    EXPECT_EQ(r.code, 0) << r.err;
    return json::parse(r.out);
}

const json& model_json(const json& j, const std::string& name) {
    for (const json& m : j["models"])
        if (m["model"] == name) return m;
    throw std::runtime_error("no model " + name);
}

TEST(ExportCommand, JsonMatricesAreAnalyzesForTheFourConfigs) {
    for (const char* name : {"navion.yaml", "airbus.yaml", "mirage-iii.yaml"}) {
        SCOPED_TRACE(name);
        const json e = export_json_of(name), a = analyze_json_of(name);
        EXPECT_EQ(e["name"], a["name"]);
        EXPECT_EQ(model_json(e, "cg")["A"], a["linear_model"]["A"]);
        EXPECT_EQ(model_json(e, "cg")["B"], a["linear_model"]["B"]);
        if (a.contains("full_model")) {
            EXPECT_EQ(model_json(e, "full")["A"], a["full_model"]["A"]);
            EXPECT_EQ(model_json(e, "full")["B"], a["full_model"]["B"]);
            EXPECT_EQ(e["models"][0]["model"], "full");  // full first
        }
    }
    const json e = export_json_of("boeing-747-etkin.yaml"), a = analyze_json_of("boeing-747-etkin.yaml");
    ASSERT_EQ(e["models"].size(), 1u);
    EXPECT_EQ(model_json(e, "etkin")["A"], a["stability_model"]["A"]);
    EXPECT_EQ(model_json(e, "etkin")["B"], json::array({json::array(), json::array(), json::array(), json::array()}));
    const json ed = export_json_of("boeing-747-fc10-dimensional.yaml"), ad = analyze_json_of("boeing-747-fc10-dimensional.yaml");
    ASSERT_EQ(ed["models"].size(), 1u);
    EXPECT_EQ(model_json(ed, "dimensional")["A"], ad["dimensional_model"]["A"]);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(model_json(ed, "dimensional")["B"][i][0], ad["dimensional_model"]["B"][i][0]) << i;
}

TEST(ExportCommand, JsonLayout) {
    const json e = export_json_of("navion.yaml");
    const json& full = model_json(e, "full");
    EXPECT_EQ(full["states"][0], (json{{"name", "V_hat"}, {"unit", "1"}, {"meaning", "dV/V_e"}}));
    EXPECT_EQ(full["inputs"][0]["name"], "delta_e_rad");
    EXPECT_EQ(full["outputs"][5]["name"], "theta_rad");
    EXPECT_EQ(full["C"][5], json::array({0.0, 0.0, 1.0, 1.0, 0.0}));  // theta = gamma + alpha
    EXPECT_EQ(full["C"][0][0], 176 * 0.3048);                       // V_mps = V_e V_hat
    const json& q = full["transfer_functions"][0];
    EXPECT_EQ(q["name"], "q/de");
    EXPECT_EQ(q["output"], "q_rad_s");
    EXPECT_EQ(q["input"], "delta_e_rad");
    EXPECT_EQ(q["unit"], "rad/s per rad");
    EXPECT_EQ(q["dc_gain"], 0.0);
    EXPECT_EQ(q["zeros"][0], json::array({0.0, 0.0}));
    EXPECT_EQ(full["characteristic"][0], 1.0);
    const test::Result cd = run({"export", "json", config("navion.yaml"), "--set", "condition.atmosphere=constant_density"});
    ASSERT_EQ(cd.code, 0) << cd.err;
    EXPECT_TRUE(model_json(json::parse(cd.out), "cg")["transfer_functions"][0]["dc_gain"].is_null());
}

TEST(ExportCommand, CsvTables) {
    const test::Result m = run({"export", "csv", config("navion.yaml"), "--model", "full"});
    ASSERT_EQ(m.code, 0) << m.err;
    EXPECT_EQ(m.out.substr(0, m.out.find('\n')), "model,matrix,row,column,value");
    EXPECT_NE(m.out.find("\nfull,A,V_hat,gamma_rad,"), std::string::npos);
    EXPECT_NE(m.out.find("\nfull,C,theta_rad,alpha_rad,1\n"), std::string::npos);
    // 25 + 10 + 30 + 12 entries and the header
    EXPECT_EQ(std::count(m.out.begin(), m.out.end(), '\n'), 78);
    const test::Result t = run({"export", "csv", config("navion.yaml"), "--table", "transfer_functions"});
    ASSERT_EQ(t.code, 0) << t.err;
    EXPECT_EQ(t.out.substr(0, t.out.find('\n')), "model,name,output,input,part,index,re,im");
    EXPECT_NE(t.out.find("\nfull,q/de,q_rad_s,delta_e_rad,num,0,0,0\n"), std::string::npos);
    EXPECT_NE(t.out.find("\nfull,q/de,q_rad_s,delta_e_rad,den,5,1,0\n"), std::string::npos);
    EXPECT_NE(t.out.find("\nfull,q/de,q_rad_s,delta_e_rad,dc_gain,0,0,0\n"), std::string::npos);
    const test::Result cd = run({"export", "csv", config("mirage-iii.yaml"), "--set",
                                 "condition.atmosphere=constant_density", "--table", "transfer_functions"});
    EXPECT_NE(cd.out.find("\ncg,V/alpha,V_mps,alpha_rad,dc_gain,0,,\n"), std::string::npos) << cd.out;
    const test::Result comma = run({"export", "csv", config("mirage-iii.yaml"), "--decimal-comma"});
    EXPECT_EQ(comma.out.substr(0, comma.out.find('\n')), "model;matrix;row;column;value");
    EXPECT_NE(comma.out.find("\ncg;A;H_m;gamma_rad;200\n"), std::string::npos);
}

TEST(ExportCommand, OutputFile) {
    const auto dir = test::empty_test_scratch_dir();
    const std::string path = (dir / "navion.m").string();
    const test::Result r = run({"export", "matlab", config("navion.yaml"), "--output", path});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str().rfind("% phugoid export matlab ", 0), 0u);
    EXPECT_NE(text.str().find("\nsys_full = ss(A_full, B_full, C_full, D_full, ...\n"), std::string::npos);
    EXPECT_NE(text.str().find("\ndcgain_full_q_de = 0;\n"), std::string::npos);
}

// analyze's warnings, on standard error, and the export still written (a divergent real root is a pole).
TEST(ExportCommand, WarnsAsAnalyzeDoes) {
    const test::Result r = run({"export", "json", config("navion.yaml"), "--set", "aircraft.Cm_alpha=0.2"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err.rfind("phugoid: warning: statically unstable: C_malpha = 0.2 > 0", 0), 0u) << r.err;
    const json e = json::parse(r.out);
    const json& full = model_json(e, "full");
    bool divergent = false;
    for (const json& p : full["poles"]) divergent = divergent || (p[0].get<double>() > 0.0 && p[1].get<double>() == 0.0);
    EXPECT_TRUE(divergent) << full["poles"];
}

struct ExportError {
    std::vector<std::string> args;
    int code;
    std::string message;
};

TEST(ExportCommand, ErrorsSayWhatAndWriteNothing) {
    const std::vector<ExportError> cases{
        {{"export", "octave", config("mirage-iii.yaml"), "--model", "full"},
         2,
         "mirage-iii.yaml has no full model: it needs the pitch data aircraft.chord, aircraft.pitch_inertia"},
        {{"export", "json", config("navion.yaml"), "--model", "etkin"},
         2,
         "navion.yaml has no etkin model: Etkin & Reid's form is the model of a case of stability_derivatives"},
        {{"export", "python", config("boeing-747-etkin.yaml"), "--model", "cg"},
         2,
         "boeing-747-etkin.yaml has no cg model: a case of stability_derivatives has Etkin & Reid's form alone"},
        {{"export", "octave", config("navion.yaml"), "--table", "matrices"}, 2, "--table: applies to export csv only"},
        {{"export", "json", config("navion.yaml"), "--decimal-comma"}, 2, "--decimal-comma: applies to export csv only"},
        {{"export", "simulink", config("navion.yaml")}, 2, "simulink"},
        {{"export", "csv", config("navion.yaml"), "--model", "ful"}, 2, "did you mean \"full\"?"},
        {{"export", "csv", config("navion.yaml"), "--table", "poles"}, 2, "poles"},
        {{"export", "csv", config("navion.yaml"), "--set", "aircraft.mas=1 kg"}, 2, "aircraft.mas: unknown key; did you mean \"mass\"?"},
        {{"export", config("navion.yaml")}, 2, "navion.yaml"},
        {{"export", "csv", config("mirage-iii.yaml"), "--set", "condition.speed=20 m/s", "--set",
          "aircraft.alpha_max=10 deg"},
         3,
         "no trim"},
        {{"export", "csv", "no-such-case.yaml"}, 1, "no-such-case.yaml"},
        {{"export", "csv"}, 2, "export: no case file given (e.g. phugoid export csv configs/mirage-iii.yaml)"},
    };
    for (const ExportError& e : cases) {
        const test::Result r = run(e.args);
        EXPECT_EQ(r.code, e.code) << e.args[1] << " " << r.err;
        EXPECT_EQ(r.out, "") << e.args[1];
        EXPECT_NE(r.err.find(e.message), std::string::npos) << r.err;
    }
}

// ---- the scripts, run by the tools they are for ----

std::string read_command(const std::string& command) {
    std::string out;
    FILE* p = popen(command.c_str(), "r");
    if (!p) return out;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, p)) > 0) out.append(buffer, n);
    pclose(p);
    return out;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

// "name re im" lines: each model's eig(A) as the tool computed it, matched against analyze's poles.
void expect_printed_eigenvalues_are_the_roots(const std::string& printed, const std::string& case_name,
                                              const std::string& model, const std::vector<C>& poles) {
    std::istringstream lines(printed);
    std::vector<C> eig;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string tag, m;
        double re = 0, im = 0;
        if (in >> tag >> m >> re >> im && tag == case_name && m == model) eig.emplace_back(re, im);
    }
    ASSERT_EQ(eig.size(), poles.size()) << case_name << " " << model << "\n" << printed;
    double radius = 0.0;
    for (const C& p : poles) radius = std::max(radius, std::abs(p));
    for (const C& p : poles) {
        double best = std::numeric_limits<double>::infinity();
        for (const C& e : eig) best = std::min(best, std::abs(e - p));
        EXPECT_LE(best, 1e-9 * std::abs(p) + 1e-15 * radius) << case_name << " " << model << " pole " << p;
    }
}

const std::vector<std::string> script_cases{"navion",        "airbus", "mirage-iii", "boeing-747-etkin",
                                             "airbus-linear", "boeing-747-fc10-dimensional"};

TEST(ExportScripts, OctaveScriptsRunAndTheirEigenvaluesAreAnalyzesRoots) {
    if (std::system("octave --no-gui -q --eval \"pkg load control\" >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "octave with its control package is not installed (Debian: octave, octave-control)";
    const auto dir = test::empty_test_scratch_dir();
    std::string driver;
    for (const std::string& name : script_cases) {
        const test::Result r = run({"export", "octave", config(name + ".yaml")});
        ASSERT_EQ(r.code, 0) << r.err;
        std::string file = "m_" + name;  // an Octave script's name is an identifier
        std::replace(file.begin(), file.end(), '-', '_');
        write_text(dir / (file + ".m"), r.out);
        driver += file + ";\n";
        for (const std::string model : {"full", "cg", "etkin", "dimensional"})
            driver += "if exist('A_" + model + "', 'var'), e = eig(A_" + model + "); for k = 1:numel(e), printf('" + name +
                      " " + model + " %.17g %.17g\\n', real(e(k)), imag(e(k))); end; " +
                      "assert(isequal(size(sys_" + model + ".a), size(A_" + model + "))); end\n";
        // Octave's own dcgain of each zpk beside the exported DC gain
        driver += "names = who('G_*'); for k = 1:numel(names), n = names{k}(3:end); d = eval(['dcgain_' n]); "
                  "if ~isnan(d), printf('dc %s %.17g %.17g\\n', n, dcgain(eval(names{k})), d); end; end\n";
        driver += "clear A_full A_cg A_etkin A_dimensional G_* dcgain_*;\n";
    }
    write_text(dir / "driver.m", driver);
    const std::string out = read_command("cd '" + dir.string() + "' && octave --no-gui -q driver.m 2>&1; echo exit=$?");
    ASSERT_NE(out.find("exit=0"), std::string::npos) << out;
    // damp() printed each model's table
    EXPECT_NE(out.find("Damping"), std::string::npos) << out;
    for (const std::string& name : script_cases) {
        const Analysis an = analyze_config(name + ".yaml");
        for (const io::ExportModel& m : io::export_models(an, "all"))
            expect_printed_eigenvalues_are_the_roots(out, name, m.model, m.poles);
    }
    // zpk(zeros, poles, gain)'s DC gain, by Octave, is the exported one (to 1e-8: the zpk product of
    // the factors against the LU solve)
    std::istringstream lines(out);
    int dc = 0;
    for (std::string line; std::getline(lines, line);) {
        std::istringstream in(line);
        std::string tag, variable;
        double octave = 0, exported = 0;
        if (!(in >> tag >> variable >> octave >> exported) || tag != "dc") continue;
        EXPECT_NEAR(octave, exported, 1e-8 * std::abs(exported) + 1e-12) << variable;
        ++dc;
    }
    EXPECT_EQ(dc, 2 * 18 + 6 + 4);  // navion and airbus: 12 + 6 each; mirage: 6 (none undefined, ISA); FC10: 4
}

// A stand-in for python-control (not in Debian 12): ss() keeps its matrices and names, tf() its
// polynomials, damp() prints numpy's eigenvalues of A, one "damp MODEL re im" line each.
const char* const control_stub = R"(import numpy as np
calls = []
class StateSpace:
    def __init__(self, A, B, C, D, name, states, inputs, outputs):
        self.A, self.B, self.C, self.D, self.name = A, B, C, D, name
        self.states, self.inputs, self.outputs = states, inputs, outputs
def ss(A, B, C, D, name=None, states=None, inputs=None, outputs=None):
    assert A.shape == (len(states), len(states)) and B.shape == (len(states), len(inputs))
    assert C.shape == (len(outputs), len(states)) and D.shape == (len(outputs), len(inputs))
    calls.append(("ss", name))
    return StateSpace(A, B, C, D, name, states, inputs, outputs)
def tf(num, den):
    calls.append(("tf", len(num), len(den)))
    return (num, den)
def damp(sys):
    for e in np.linalg.eigvals(sys.A):
        print("damp", sys.name, repr(float(e.real)), repr(float(e.imag)))
)";

std::string python_with_numpy() {
    for (const char* python : {"python3", "/usr/bin/python3"})
        if (std::system((std::string(python) + " -c 'import numpy' >/dev/null 2>&1").c_str()) == 0) return python;
    return {};
}

TEST(ExportScripts, PythonScriptsRunWithAStubControlModule) {
    const std::string python = python_with_numpy();
    if (python.empty()) GTEST_SKIP() << "no python3 with numpy (Debian: python3-numpy)";
    const auto dir = test::empty_test_scratch_dir();
    write_text(dir / "control.py", control_stub);
    // One process for every case (each start of python with numpy costs about 0.1 s): each module
    // imported with its output captured (it must print nothing), its poles printed back, the count
    // of ss and tf calls, then run as __main__ (its damp tables).
    std::string driver = "import contextlib, io, runpy, control\n";
    for (const std::string& name : script_cases) {
        const test::Result r = run({"export", "python", config(name + ".yaml")});
        ASSERT_EQ(r.code, 0) << r.err;
        std::string module = "m_" + name;
        std::replace(module.begin(), module.end(), '-', '_');
        write_text(dir / (module + ".py"), r.out);
        driver += "control.calls.clear()\nbuffer = io.StringIO()\nwith contextlib.redirect_stdout(buffer):\n    import " +
                  module + "\nprint(\"" + name + " import-output\", repr(buffer.getvalue()))\n" +
                  "for m in (\"full\", \"cg\", \"etkin\", \"dimensional\"):\n    if hasattr(" + module + ", \"poles_\" + m):\n" +
                  "        for p in getattr(" + module + ", \"poles_\" + m): print(\"poles-" + name +
                  "\", m, repr(p.real), repr(p.imag))\n" + "print(\"" + name + " calls\", len(control.calls))\n" +
                  "print(\"run " + name + "\")\nrunpy.run_path(\"" + module + ".py\", run_name=\"__main__\")\n";
    }
    write_text(dir / "driver.py", driver);
    const std::string out = read_command("cd '" + dir.string() + "' && " + python + " driver.py 2>&1; echo exit=$?");
    ASSERT_NE(out.find("exit=0"), std::string::npos) << out;
    for (const std::string& name : script_cases) {
        SCOPED_TRACE(name);
        EXPECT_NE(out.find(name + " import-output ''\n"), std::string::npos) << out;
        // the damp lines of this case: those after its "run" line
        const std::size_t from = out.find("run " + name + "\n");
        ASSERT_NE(from, std::string::npos);
        const std::size_t to = out.find("\nrun ", from + 1);
        const std::string damp = out.substr(from, to == std::string::npos ? std::string::npos : to - from);
        std::size_t calls = 0;
        for (const io::ExportModel& m : io::export_models(analyze_config(name + ".yaml"), "all")) {
            expect_printed_eigenvalues_are_the_roots(damp, "damp", m.model, m.poles);  // numpy's eig(A)
            calls += 1 + m.transfer_functions.size();
            // the exported poles read back exactly
            std::istringstream lines(out);
            std::vector<C> read;
            for (std::string line; std::getline(lines, line);) {
                std::istringstream in(line);
                std::string tag, model;
                double re = 0, im = 0;
                if (in >> tag >> model >> re >> im && tag == "poles-" + name && model == m.model) read.emplace_back(re, im);
            }
            EXPECT_EQ(read, m.poles);
        }
        EXPECT_NE(out.find(name + " calls " + std::to_string(calls) + "\n"), std::string::npos) << out;
    }
    // a DC gain that does not exist is nan
    const test::Result cd =
        run({"export", "python", config("mirage-iii.yaml"), "--set", "condition.atmosphere=constant_density"});
    EXPECT_NE(cd.out.find("\ndcgain_cg_V_alpha = np.nan\n"), std::string::npos);
}

}  // namespace
}  // namespace phugoid
