// The full model in `analyze` and `sweep`: the text report, the JSON keys and the CSV columns,
// against docs/model.md §4 (its 747 FC2 comparison table) and the core.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/full_modes.hpp"
#include "io/columns.hpp"
#include "io/render.hpp"
#include "io/render_full_report.hpp"
#include "io/sweep_output.hpp"
#include "test_full_model_cases.hpp"
#include "column_contract.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

using full::Fc2;
using full::Navion;

Case full_case(const full::FullCase& f, std::string name = "fc2") {
    Case c;
    c.name = std::move(name);
    c.aircraft = f.aircraft;
    c.aircraft->pitch = f.pitch;
    c.condition = f.condition;
    return c;
}

Case etkin_case() {
    Case c;
    c.name = "etkin-747";
    c.stability_derivatives = full::etkin_747();
    return c;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::size_t begin = 0;
    while (begin < text.size()) {
        const std::size_t end = text.find('\n', begin);
        out.push_back(text.substr(begin, end - begin));
        if (end == std::string::npos) break;
        begin = end + 1;
    }
    return out;
}

// The line of `text` that starts with `label` (after leading spaces), split on runs of spaces.
std::vector<std::string> row_fields(const std::string& text, const std::string& label) {
    for (const std::string& line : lines_of(text)) {
        const std::size_t first = line.find_first_not_of(' ');
        if (first == std::string::npos || line.compare(first, label.size(), label) != 0) continue;
        std::vector<std::string> fields;
        std::size_t p = first + label.size();
        while (p < line.size()) {
            const std::size_t b = line.find_first_not_of(' ', p);
            if (b == std::string::npos) break;
            const std::size_t e = line.find(' ', b);
            fields.push_back(line.substr(b, e == std::string::npos ? std::string::npos : e - b));
            p = e == std::string::npos ? line.size() : e;
        }
        return fields;
    }
    return {};
}

std::string csv_of(const Analysis& an) { return io::to_csv(io::summary_table({&an})); }

TEST(FullOutput, CaseWithoutPitchDataHasNoFullModel) {
    const Analysis an = analyze(aircraft_case(mirage(), level_flight(0.0, 150.0)));
    EXPECT_FALSE(an.full);
    EXPECT_FALSE(an.etkin);
    EXPECT_FALSE(an.full_model_case);
    const nlohmann::json j = io::analysis_json(an);
    for (const char* k : {"full_model", "quasi_static", "cg_model", "comparison", "flying_qualities", "stability_model"})
        EXPECT_FALSE(j.contains(k)) << k;
    EXPECT_FALSE(j["trim"].contains("delta_e_deg"));
    EXPECT_EQ(io::analysis_text(Case{}, an).find("Full"), std::string::npos);
}

TEST(FullOutput, AnalysisCarriesTheCoreFullAnalysis) {
    const full::FullCase f = full::boeing_fc2(Fc2::physical);
    const Analysis an = analyze(full_case(f));
    ASSERT_TRUE(an.full);
    ASSERT_TRUE(an.full->ok());
    const full::Solved s = full::solve(f);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(an.full->characteristic.c[i], s.analysis.characteristic.c[i]);
    EXPECT_PRINTED(an.full->modes.phugoid.natural_frequency_rad_s, 0.139637);
    EXPECT_PRINTED(an.full->modes.phugoid.damping_ratio, 0.0124211);
    EXPECT_PRINTED(an.full->modes.short_period.natural_frequency_rad_s, 0.909418);
    EXPECT_PRINTED(an.full->modes.short_period.damping_ratio, 0.629786);
    // The CG analysis is the one a case without pitch data gets.
    Case cg = full_case(f);
    cg.aircraft->pitch.reset();
    const Analysis plain = analyze(cg);
    EXPECT_EQ(plain.characteristic.A3, an.characteristic.A3);
    EXPECT_EQ(plain.roots.a, an.roots.a);
}

// The comparison table of docs/model.md §4.6 for the 747 FC2 (physical model), as printed.
TEST(FullOutput, ComparisonTableOf747Fc2AsPublished) {
    const Case c = full_case(full::boeing_fc2(Fc2::physical));
    const std::string text = io::analysis_text(c, analyze(c));
    using V = std::vector<std::string>;
    EXPECT_EQ(row_fields(text, "full model (5 states)"), (V{"0.13964", "0.01242", "45.000", "-8.318e-4", "—", "—", "—"}))
        << text;
    EXPECT_EQ(row_fields(text, "quasi-static, 1st order"),
              (V{"0.14129", "0.01318", "44.475", "-8.318e-4", "+1.18%", "+6.11%", "-1.17%"}));
    EXPECT_EQ(row_fields(text, "CG model (notes)"),
              (V{"0.16601", "0.06162", "37.921", "-7.237e-4", "+18.89%", "+396.1%", "-15.73%"}));
    EXPECT_EQ(row_fields(text, "Lanchester"), (V{"0.16339", "0.06498", "38.456", "—", "+17.01%", "+423.1%", "-14.54%"}));
    EXPECT_EQ(row_fields(text, "Phillips (2000, eq. 38)"),
              (V{"0.13328", "0.01459", "47.147", "—", "-4.55%", "+17.42%", "+4.77%"}));
    EXPECT_NE(text.find("MIL-F-8785C 3.2.1.2 phugoid: Level 2 (zeta 0.0124 < 0.04); CG model: Level 1"), std::string::npos);
    const auto qs = row_fields(text, "quasi-static");
    EXPECT_EQ(qs, (V{"0.14054", "0.05268", "44.769", "-8.318e-4", "+0.65%", "+324.1%", "-0.51%"}));
}

TEST(FullOutput, ReportShowsTrimModesAndNamedEntries) {
    const full::FullCase f = full::boeing_fc2(Fc2::physical);
    const Case c = full_case(f);
    const Analysis an = analyze(c);
    const std::string text = io::analysis_text(c, an);
    const FullModel& m = *an.full->linearization.model;
    // Static margin -Cm_alpha/CL_alpha = 1.26/5.70 chords.
    const auto sm = row_fields(text, "static margin");
    ASSERT_FALSE(sm.empty()) << text;
    EXPECT_PRINTED(std::stod(sm[0]), 0.221053);
    EXPECT_EQ(row_fields(text, "elevator δ_e")[0], "—");  // no Cm_delta
    // The M row of the named entries, to six digits of the core's values.
    const auto M = row_fields(text, "M (q row)");
    ASSERT_EQ(M.size(), 7u);
    EXPECT_REL(std::stod(M[3]), m.M_alpha, 1e-5);
    EXPECT_REL(std::stod(M[4]), m.M_q, 1e-5);
    const auto c5 = row_fields(text, "c5");
    ASSERT_FALSE(c5.empty());
    EXPECT_REL(std::stod(c5[0]), an.full->characteristic.c[4], 1e-5);
    const auto height = row_fields(text, "height");
    ASSERT_FALSE(height.empty());
    EXPECT_PRINTED(std::stod(height[0]), -8.31785e-4);
    const auto ph = row_fields(text, "phugoid  ");
    ASSERT_GE(ph.size(), 5u);
    EXPECT_PRINTED(std::stod(ph[3]), 0.139637);  // "a ± bi" takes three fields
    EXPECT_PRINTED(std::stod(ph[4]), 0.0124211);
}

TEST(FullOutput, JsonKeysOfTheSpec) {
    const Analysis an = analyze(full_case(full::navion(Navion::physical)));
    const nlohmann::json j = io::analysis_json(an);
    EXPECT_TRUE(j["atmosphere"].contains("speed_of_sound_mps"));
    EXPECT_TRUE(j["atmosphere"].contains("a_H_per_m"));
    for (const char* k : {"mach", "delta_e_deg", "static_margin"}) EXPECT_TRUE(j["trim"].contains(k)) << k;
    EXPECT_PRINTED(j["trim"]["static_margin"].get<double>(), 0.153829);  // 0.683/4.44
    const nlohmann::json& fm = j["full_model"];
    for (const char* k : {"states", "controls", "two_mu", "D", "entries", "descriptor", "A", "B", "characteristic",
                          "eigenvalues", "modes"})
        EXPECT_TRUE(fm.contains(k)) << k;
    EXPECT_EQ(fm["states"], nlohmann::json({"V_hat", "H_m", "gamma_rad", "alpha_rad", "q_rad_s"}));
    EXPECT_EQ(fm["A"].size(), 5u);
    EXPECT_EQ(fm["B"][0].size(), 2u);
    EXPECT_EQ(fm["characteristic"].size(), 5u);
    for (const char* k : {"U_V", "U_F", "Gamma_q", "Alpha_F", "M_F"}) EXPECT_TRUE(fm["entries"].contains(k)) << k;
    for (const char* k : {"Gamma_prime_V", "M_prime_alphadot"}) EXPECT_TRUE(fm["descriptor"]["entries"].contains(k)) << k;
    const nlohmann::json& ph = fm["modes"]["phugoid"];
    EXPECT_EQ(ph["kind"], "oscillatory");
    EXPECT_PRINTED(ph["natural_frequency_rad_s"].get<double>(), 0.215909);
    EXPECT_PRINTED(ph["damping_ratio"].get<double>(), 0.127222);
    EXPECT_TRUE(ph["time_to_double_s"].is_null());
    EXPECT_PRINTED(fm["modes"]["height"]["eigenvalue"].get<double>(), -9.33684e-4);
    EXPECT_FALSE(fm["modes"]["height"]["neutral"].get<bool>());
    EXPECT_PRINTED(j["quasi_static"]["phugoid"]["natural_frequency_rad_s"].get<double>(), 0.216103);
    EXPECT_PRINTED(j["quasi_static"]["phugoid"]["damping_ratio"].get<double>(), 0.132910);
    for (const char* k : {"A", "A1", "A2", "A3", "D_qs", "k_V", "k_H_per_m", "phugoid", "height"})
        EXPECT_TRUE(j["quasi_static"].contains(k)) << k;
    for (const char* k : {"A", "B", "A1", "A2", "A3", "phugoid", "height"}) EXPECT_TRUE(j["cg_model"].contains(k)) << k;
    EXPECT_PRINTED(j["cg_model"]["phugoid"]["natural_frequency_rad_s"].get<double>(), 0.260224);
    EXPECT_PRINTED(j["comparison"]["phillips"]["natural_frequency_rad_s"].get<double>(), 0.212029);
    EXPECT_PRINTED(j["comparison"]["phillips"]["damping_ratio"].get<double>(), 0.0768090);
    EXPECT_TRUE(j["comparison"]["lanchester"]["s1"].is_null());
    EXPECT_TRUE(j["comparison"]["lanchester"]["rel_error_s1"].is_null());
    EXPECT_TRUE(j["comparison"]["full"]["rel_error_period"].is_null());
    for (const char* k : {"R_s", "R_D", "R_P"}) EXPECT_TRUE(j["phillips"].contains(k)) << k;
    EXPECT_TRUE(j["flying_qualities"]["phugoid"].contains("level"));
    EXPECT_TRUE(j["flying_qualities"]["cg_phugoid"].contains("level"));
}

TEST(FullOutput, JsonNullRules) {
    // Elevator data gives delta_e; constant density gives a neutral height root and s1 errors null.
    full::FullCase f = full::navion(Navion::nelson);
    const Analysis an = analyze(full_case(f));
    const nlohmann::json j = io::analysis_json(an);
    EXPECT_TRUE(j["trim"]["delta_e_deg"].is_number());
    EXPECT_EQ(j["full_model"]["modes"]["height"]["eigenvalue"].get<double>(), 0.0);
    EXPECT_TRUE(j["full_model"]["modes"]["height"]["neutral"].get<bool>());
    EXPECT_TRUE(j["comparison"]["quasi_static"]["rel_error_s1"].is_null());  // x_full = 0
    // Nelson's roots.
    EXPECT_PRINTED(j["full_model"]["modes"]["phugoid"]["eigenvalues"][0][0].get<double>(), -0.0170999);
    EXPECT_PRINTED(j["full_model"]["modes"]["phugoid"]["eigenvalues"][0][1].get<double>(), 0.212881);
    // Without Cm_delta: null.
    f.pitch.Cm_delta.reset();
    EXPECT_TRUE(io::analysis_json(analyze(full_case(f)))["trim"]["delta_e_deg"].is_null());
}

TEST(FullOutput, EtkinForm) {
    const Case c = etkin_case();
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.etkin);
    EXPECT_EQ(an.status, AnalysisStatus::ok);
    const nlohmann::json j = io::analysis_json(an);
    EXPECT_EQ(j["stability_model"]["states"], nlohmann::json({"u_mps", "w_mps", "q_rad_s", "theta_rad"}));
    const nlohmann::json& ch = j["stability_model"]["characteristic"];
    EXPECT_PRINTED(ch[0].get<double>(), 0.750352);
    EXPECT_PRINTED(ch[3].get<double>(), 4.19322e-3);
    EXPECT_PRINTED(j["stability_model"]["modes"]["phugoid"]["natural_frequency_rad_s"].get<double>(), 0.0673151);
    EXPECT_TRUE(j["stability_model"]["modes"]["height"].is_null());
    EXPECT_PRINTED(j["quasi_static"]["phugoid"]["damping_ratio"].get<double>(), 0.0628769);
    EXPECT_PRINTED(j["quasi_static_1"]["phugoid"]["damping_ratio"].get<double>(), 0.0490539);
    EXPECT_TRUE(j["comparison"]["cg"].is_null());
    EXPECT_TRUE(j["comparison"]["lanchester"]["damping_ratio"].is_null());
    EXPECT_PRINTED(j["comparison"]["lanchester"]["period_s"].get<double>(), 106.795);
    EXPECT_PRINTED(j["comparison"]["phillips"]["natural_frequency_rad_s"].get<double>(), 0.0575059);
    const std::string text = io::analysis_text(c, an);
    const auto row = row_fields(text, "stability-axis model (4 states)");
    ASSERT_GE(row.size(), 3u) << text;
    EXPECT_EQ(row[0], "0.06732");
    EXPECT_EQ(row[1], "0.04888");
    EXPECT_EQ(row[2], "93.452");
    EXPECT_EQ(text.find("CG model"), std::string::npos);
    const std::string csv = csv_of(an);
    EXPECT_NE(csv.find("phugoid_level"), std::string::npos);
}

TEST(FullOutput, StaticallyUnstableAirplaneWarnsAndShowsTheDivergentRoot) {
    full::FullCase f = full::navion(Navion::physical);
    f.pitch.Cm_alpha = 0.2;
    const Case c = full_case(f);
    const Analysis an = analyze(c);
    ASSERT_TRUE(an.full && an.full->ok());
    double divergent = 0.0;
    for (const Complex& s : an.full->eigenvalues)
        if (s.imag() == 0.0) divergent = std::max(divergent, s.real());
    ASSERT_GT(divergent, 0.0);
    const std::vector<std::string> w = io::analysis_warnings(c, an);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_EQ(w[0].rfind("statically unstable: C_malpha = 0.2 > 0; the divergent root s = ", 0), 0u) << w[0];
    EXPECT_REL(std::stod(w[0].substr(w[0].find("s = ") + 4)), divergent, 1e-5);
    EXPECT_NE(io::analysis_text(c, an).find(io::format_significant(divergent, 6)), std::string::npos);
    EXPECT_TRUE(io::analysis_warnings(full_case(full::navion(Navion::physical)), analyze(full_case(full::navion(Navion::physical)))).empty());
}

TEST(FullOutput, SingularDescriptorIsATypedOutcome) {
    full::FullCase f = full::navion(Navion::physical);
    const Case base = full_case(f);
    const Analysis ok = analyze(base);
    f.pitch.CL_alpha_dot = -ok.full->linearization.two_mu;
    const Analysis an = analyze(full_case(f));
    ASSERT_TRUE(an.full);
    EXPECT_EQ(an.full->linearization.status, FullModelStatus::singular_descriptor);
    EXPECT_TRUE(an.ok());  // the CG model stands
    EXPECT_EQ(io::status_text(an), "full_model: singular descriptor (CL_alpha_dot = -2mu)");
    const nlohmann::json j = io::analysis_json(an);
    EXPECT_EQ(j["full_model"]["status"], "singular_descriptor");
    EXPECT_TRUE(j["comparison"].is_null());
}

const std::vector<std::string> full_columns = column_names(full_model_columns);

std::vector<std::string> header_of(const std::string& csv) {
    std::vector<std::string> out;
    const std::string line = csv.substr(0, csv.find('\n'));
    std::size_t b = 0;
    while (true) {
        const std::size_t e = line.find(',', b);
        out.push_back(line.substr(b, e - b));
        if (e == std::string::npos) return out;
        b = e + 1;
    }
}

TEST(FullOutput, CsvHeaderCgOnlyUnchangedAndFullModelAfterStatus) {
    const std::vector<std::string> cg = header_of(csv_of(analyze(aircraft_case(mirage(), level_flight(0.0, 150.0)))));
    EXPECT_EQ(cg.back(), "rel_error_period_lanchester");  // the damping columns follow status
    EXPECT_EQ(cg.at(27), "status");
    for (const std::string& n : full_columns) EXPECT_EQ(std::find(cg.begin(), cg.end(), n), cg.end()) << n;
    const Analysis an = analyze(full_case(full::boeing_fc2(Fc2::physical)));
    const std::vector<std::string> h = header_of(csv_of(an));
    ASSERT_EQ(h.size(), cg.size() + full_columns.size());
    EXPECT_TRUE(std::equal(cg.begin(), cg.end(), h.begin()));
    EXPECT_TRUE(std::equal(full_columns.begin(), full_columns.end(), h.begin() + static_cast<std::ptrdiff_t>(cg.size())));
    // Values: the spec's FC2 numbers.
    EXPECT_PRINTED(io::find_column("natural_frequency_full_rad_s")->value(an), 0.139637);
    EXPECT_PRINTED(io::find_column("damping_ratio_full")->value(an), 0.0124211);
    EXPECT_PRINTED(io::find_column("sp_natural_frequency_rad_s")->value(an), 0.909418);
    EXPECT_PRINTED(io::find_column("s1_full")->value(an), -8.31785e-4);
    EXPECT_PRINTED(io::find_column("period_error_cg")->value(an), -0.1573);
    EXPECT_PRINTED(io::find_column("damping_ratio_error_cg")->value(an), 3.961);
    EXPECT_FALSE(io::find_column("delta_e_deg")->value(an));
    std::string scratch;
    EXPECT_EQ(io::find_column("phugoid_level")->text(an, scratch), "2");
    EXPECT_EQ(io::find_column("phugoid_level_cg")->text(an, scratch), "1");
    // The registry marks them, in its meanings too.
    std::size_t marked = 0;
    for (const io::Column& col : io::columns(true))
        if (col.full_model && col.meaning.rfind("full model:", 0) == 0) ++marked;
    EXPECT_EQ(marked, full_columns.size());
}

TEST(FullOutput, SweepRowEqualsAnalyzeCsvRow) {
    // One Analysis reused as a sweep does: a CG-only point, then a full point, then a failed trim.
    Analysis reused;
    analyze_summary(aircraft_case(mirage(), level_flight(0.0, 150.0)), reused);
    const Case c = full_case(full::boeing_fc2(Fc2::physical));
    analyze_summary(c, reused);
    const std::string analyze_csv = csv_of(analyze(c));
    io::SweepFormatter rows(io::sweep_columns({}, {}, io::full_model_case(c)), {}, {});
    io::TextBuffer text;
    rows.header(text);
    rows.row(text, reused, {});
    EXPECT_EQ(std::string(text.data(), text.size()), analyze_csv);

    Case stall = c;
    stall.aircraft->alpha_max_rad = 1.0 * deg;
    analyze_summary(stall, reused);
    EXPECT_FALSE(reused.full);
    text.clear();
    rows.row(text, reused, {});
    const std::string row(text.data(), text.size());
    EXPECT_EQ(row, lines_of(csv_of(analyze(stall)))[1] + "\n");
    EXPECT_NE(row.find("no_trim"), std::string::npos);
    EXPECT_EQ(row.substr(row.size() - full_columns.size() - 1), std::string(full_columns.size(), ',') + "\n");
}


TEST(FullOutput, SweepJsonGivesTheLevelAsANumberAsAnalyzeDoes) {
    // The 747 in power approach as it flies: Level 2 (zeta 0.0124 < 0.04), the CG model's Level 1
    // (docs/model.md §4.9). analyze's JSON writes the level as the number 2; the sweep's JSON row
    // wrote the string "2".
    const std::string file = config("boeing-747-approach.yaml");
    const Result analyzed = run({"analyze", file, "--format", "json"});
    ASSERT_EQ(analyzed.code, 0) << analyzed.err;
    const nlohmann::json a = nlohmann::json::parse(analyzed.out);
    EXPECT_EQ(a["flying_qualities"]["phugoid"]["level"], 2);
    const Result swept = run({"sweep", file, "--vary", "name=747", "--format", "json", "--columns",
                              "phugoid_level,phugoid_level_cg"});
    ASSERT_EQ(swept.code, 0) << swept.err;
    const nlohmann::json row = nlohmann::json::parse(swept.out);
    ASSERT_TRUE(row["phugoid_level"].is_number()) << swept.out;
    EXPECT_EQ(row["phugoid_level"], a["flying_qualities"]["phugoid"]["level"]);
    ASSERT_TRUE(row["phugoid_level_cg"].is_number()) << swept.out;
    EXPECT_EQ(row["phugoid_level_cg"], 1);
    // CSV keeps the text.
    const Result csv = run({"sweep", file, "--vary", "name=747", "--format", "csv", "--columns", "phugoid_level"});
    EXPECT_EQ(csv.out, "phugoid_level\n2\n");
}

TEST(FullOutput, JsonGivesBothTimesOfAModeOfTwoRealRoots) {
    // The Navion with ten times its pitch damping: an overdamped short period, two real roots. The
    // table printed the slower root's time to half, the JSON null.
    const Result r = run({"analyze", config("navion.yaml"), "--set", "aircraft.Cm_q=-100", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json sp = nlohmann::json::parse(r.out)["full_model"]["modes"]["short_period"];
    ASSERT_EQ(sp["kind"], "real");
    const double s1 = sp["eigenvalues"][0][0].get<double>(), s2 = sp["eigenvalues"][1][0].get<double>();
    ASSERT_LT(s1, s2);
    ASSERT_LT(s2, 0.0);
    const double ln2 = std::log(2.0);
    EXPECT_REL(sp["time_to_half_s"].get<double>(), ln2 / -s2, 1e-15);  // the mode's: its slower root
    EXPECT_TRUE(sp["time_to_double_s"].is_null());
    EXPECT_REL(sp["root_time_to_half_s"][0].get<double>(), ln2 / -s1, 1e-15);
    EXPECT_REL(sp["root_time_to_half_s"][1].get<double>(), ln2 / -s2, 1e-15);
    EXPECT_TRUE(sp["root_time_to_double_s"][0].is_null());
    // A pair: both entries are the pair's.
    const nlohmann::json ph = nlohmann::json::parse(r.out)["full_model"]["modes"]["phugoid"];
    ASSERT_EQ(ph["kind"], "oscillatory");
    EXPECT_EQ(ph["root_time_to_half_s"][0], ph["time_to_half_s"]);
    EXPECT_EQ(ph["root_time_to_half_s"][1], ph["time_to_half_s"]);
    EXPECT_REL(ph["time_to_half_s"].get<double>(), ln2 / -ph["eigenvalues"][0][0].get<double>(), 1e-15);
}

TEST(FullModes, ARealModeHasTheTimesOfItsSlowerRoot) {
    const Mode decaying = make_mode(-0.5, -2.0);
    EXPECT_REL(decaying.time_to_half_s, std::log(2.0) / 0.5, 1e-15);
    EXPECT_FALSE(decaying.time_to_double_s);
    const Mode split = make_mode(0.3, -2.0);  // a statically unstable airplane's: one root grows
    EXPECT_REL(split.time_to_double_s, std::log(2.0) / 0.3, 1e-15);
    EXPECT_FALSE(split.time_to_half_s);
}

TEST(FullOutput, ZeroHeightRootNamesItsCause) {
    // C_malpha = 0 with the ISA (rho_H = -9.6e-5 /m): the height root is 0 because the moment fixes
    // no alpha; the report said "rho_H = 0".
    const Result stiffless =
        run({"analyze", config("navion.yaml"), "--set", "aircraft.Cm_alpha=0", "--format", "table"});
    ASSERT_EQ(stiffless.code, 0) << stiffless.err;
    EXPECT_NE(stiffless.out.find("density gradient ρ_H  -9.60028e-05"), std::string::npos) << stiffless.out;
    EXPECT_EQ(stiffless.out.find("(ρ_H = 0"), std::string::npos) << stiffless.out;
    EXPECT_NE(stiffless.out.find("altitude is neutrally stable (C_mα = 0"), std::string::npos) << stiffless.out;
    // Constant density: that is the cause.
    const Result constant = run({"analyze", config("navion.yaml"), "--set", "condition.atmosphere=constant_density",
                                 "--format", "table"});
    ASSERT_EQ(constant.code, 0) << constant.err;
    EXPECT_NE(constant.out.find("altitude is neutrally stable (ρ_H = 0"), std::string::npos) << constant.out;
    // The ISA Navion as it flies: no zero height root, no such note.
    const Result isa = run({"analyze", config("navion.yaml"), "--format", "table"});
    EXPECT_EQ(isa.out.find("neutrally stable"), std::string::npos);
}

TEST(FullOutput, TheEtkinFormSweepsLikeTheFullModel) {
    // The sweep refused a stability_derivatives case. Its row at the case's own C_malpha is analyze's
    // CSV row, and the phugoid there is Etkin & Reid's (docs/model.md §4.9: omega_n 0.0673151,
    // zeta 0.0488829); a more stable C_malpha = -1.2 raises the damping.
    const std::string file = config("boeing-747-etkin.yaml");
    const Result analyzed = run({"analyze", file, "--format", "csv"});
    ASSERT_EQ(analyzed.code, 0) << analyzed.err;
    const Result swept =
        run({"sweep", file, "--vary", "stability_derivatives.Cm_alpha=-1.2,-1.023", "--format", "csv"});
    ASSERT_EQ(swept.code, 0) << swept.err;
    const std::vector<std::string> rows = lines_of(swept.out);
    ASSERT_EQ(rows.size(), 3u);
    const std::string own = rows[2].substr(rows[2].find(',') + 1);  // without the varied column
    EXPECT_EQ(own, lines_of(analyzed.out)[1]);
    const std::vector<std::string> header = header_of(swept.out);
    // The fields of a row, a quoted one (the name holds a comma) as one.
    const auto fields = [](const std::string& row) {
        std::vector<std::string> out(1);
        bool quoted = false;
        for (const char ch : row) {
            if (ch == '"') quoted = !quoted;
            else if (ch == ',' && !quoted) out.emplace_back();
            else out.back() += ch;
        }
        return out;
    };
    const auto column = [&](const std::string& row, const std::string& name) {
        const auto at = std::find(header.begin(), header.end(), name);
        EXPECT_NE(at, header.end()) << name;
        return std::stod(fields(row).at(static_cast<std::size_t>(at - header.begin())));
    };
    EXPECT_PRINTED(column(rows[2], "natural_frequency_full_rad_s"), 0.0673151);
    EXPECT_PRINTED(column(rows[2], "damping_ratio_full"), 0.0488829);
    EXPECT_GT(column(rows[1], "damping_ratio_full"), column(rows[2], "damping_ratio_full"));
}

}  // namespace
}  // namespace phugoid::test
