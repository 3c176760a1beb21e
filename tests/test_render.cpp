// Output formats: number formatting, CSV quoting, the README's output names, and that what is
// written reads back to the very numbers computed.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/render.hpp"
#include "column_contract.hpp"

namespace {

using phugoid::Analysis;
using phugoid::io::Table;

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, sep)) out.push_back(field);
    if (!line.empty() && line.back() == sep) out.emplace_back();
    return out;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

phugoid::Case load_config(const std::string& name) {
    return phugoid::io::load_case({{std::string(PHUGOID_SOURCE_DIR) + "/configs/" + name}}, {});
}

TEST(NumberFormat, RoundTripIsShortestAndExact) {
    EXPECT_EQ(phugoid::io::format_roundtrip(0.1), "0.1");
    EXPECT_EQ(phugoid::io::format_roundtrip(200.0), "200");
    EXPECT_EQ(phugoid::io::format_roundtrip(-9.60028e-05), "-9.60028e-05");
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
    std::uniform_int_distribution<int> exponent(-300, 300);
    for (int i = 0; i < 10000; ++i) {
        const double x = std::ldexp(mantissa(rng), exponent(rng));
        const std::string s = phugoid::io::format_roundtrip(x);
        EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
    }
}

TEST(NumberFormat, NegativeZeroIsWrittenAsZero) {
    EXPECT_EQ(phugoid::io::format_roundtrip(-0.0), "0");
    EXPECT_EQ(phugoid::io::format_significant(-0.0, 6), "0");
}

TEST(NumberFormat, SignificantDigits) {
    EXPECT_EQ(phugoid::io::format_significant(84.16421478, 6), "84.1642");
    EXPECT_EQ(phugoid::io::format_significant(-0.0035082657, 4), "-0.003508");
    EXPECT_EQ(phugoid::io::format_significant(15591.18, 9), "15591.18");
}

TEST(Csv, QuotesFieldsPerRfc4180) {
    Table t;
    t.header = {"name", "x"};
    t.rows.push_back({std::string("Mirage III, \"clean\""), 1.5});
    t.rows.push_back({std::string("two\nlines"), std::monostate{}});
    EXPECT_EQ(phugoid::io::to_csv(t), "name,x\n\"Mirage III, \"\"clean\"\"\",1.5\n\"two\nlines\",\n");
}

TEST(Csv, DecimalCommaUsesSemicolons) {
    Table t;
    t.header = {"a", "b"};
    t.rows.push_back({-0.0035, std::string("x;y")});
    phugoid::io::CsvOptions o;
    o.decimal_comma = true;
    EXPECT_EQ(phugoid::io::to_csv(t, o), "a;b\n\"-0,0035\";\"x;y\"\n");
}

TEST(Csv, DecimalCommaQuotesEveryFieldWithAComma) {
    // A pt-BR spreadsheet splits at ',' and tabs as well as at ';': a number with its decimal comma
    // and a text with a comma or a tab are quoted; a whole number and other text are not.
    Table t;
    t.header = {"name", "x", "n", "big", "note"};
    t.rows.push_back({std::string("Mirage III, clean"), 0.015, 200.0, 1.5e21, std::string("a\tb")});
    t.rows.push_back({std::string("Mirage III"), -9.600284151538574e-05, 0.0, 1e21, std::monostate{}});
    phugoid::io::CsvOptions o;
    o.decimal_comma = true;
    EXPECT_EQ(phugoid::io::to_csv(t, o),
              "name;x;n;big;note\n"
              "\"Mirage III, clean\";\"0,015\";200;\"1,5e+21\";\"a\tb\"\n"
              "Mirage III;\"-9,600284151538574e-05\";0;1e+21;\n");
    o.precision = 3;
    EXPECT_EQ(phugoid::io::to_csv(t, o),
              "name;x;n;big;note\n"
              "\"Mirage III, clean\";\"0,015\";200;\"1,5e+21\";\"a\tb\"\n"
              "Mirage III;\"-9,6e-05\";0;1e+21;\n");
    // The plain CSV is as it was: a tab is no reason to quote there.
    EXPECT_EQ(phugoid::io::to_csv(t),
              "name,x,n,big,note\n"
              "\"Mirage III, clean\",0.015,200,1.5e+21,a\tb\n"
              "Mirage III,-9.600284151538574e-05,0,1e+21,\n");
}

TEST(Tsv, TabsBetweenFieldsAndQuotesOnlyForATabAQuoteOrALineBreak) {
    // A comma is an ordinary character in TSV; the three a TSV reader cannot take bare are quoted
    // as in CSV, quotes doubled.
    Table t;
    t.header = {"name", "x", "note", "q"};
    t.rows.push_back({std::string("Mirage III, clean"), 0.015, std::string("a\tb"), std::string("x\"y")});
    t.rows.push_back({std::string("two\nlines"), -9.600284151538574e-05, std::monostate{}, 200.0});
    phugoid::io::CsvOptions o;
    o.tab = true;
    EXPECT_EQ(phugoid::io::to_csv(t, o),
              "name\tx\tnote\tq\n"
              "Mirage III, clean\t0.015\t\"a\tb\"\t\"x\"\"y\"\n"
              "\"two\nlines\"\t-9.600284151538574e-05\t\t200\n");
}

TEST(Csv, PrecisionAndNoHeader) {
    Table t;
    t.header = {"a"};
    t.rows.push_back({84.16421478});
    phugoid::io::CsvOptions o;
    o.precision = 3;
    o.header = false;
    EXPECT_EQ(phugoid::io::to_csv(t, o), "84.2\n");
}

TEST(Text, AlignsColumnsCountingCodePoints) {
    Table t;
    t.header = {"", "ρ [kg/m³]"};
    t.rows.push_back({std::string("γ"), 1.225});
    t.rows.push_back({std::string("ab"), 10.0});
    const auto l = lines(phugoid::io::to_text(t, 6));
    ASSERT_EQ(l.size(), 3u);
    // "ρ [kg/m³]" has 9 code points; the numbers are right-aligned under it.
    EXPECT_EQ(l[1], "  γ       1.225");
    EXPECT_EQ(l[2], "  ab         10");
}

TEST(Summary, ColumnsAreThoseOfTheInterfaceInOrder) {
    // README, "Output": the CSV of analyze and sweep.
    const std::string expected = phugoid::test::summary_header();
    const Analysis an = phugoid::analyze(load_config("mirage-iii.yaml"));
    EXPECT_EQ(lines(phugoid::io::to_csv(phugoid::io::summary_table({&an})))[0], expected);
}

TEST(Summary, CsvReadsBackToTheComputedNumbers) {
    const Analysis an = phugoid::analyze(load_config("mirage-iii.yaml"));
    const auto l = lines(phugoid::io::to_csv(phugoid::io::summary_table({&an})));
    ASSERT_EQ(l.size(), 2u);
    const auto header = split(l[0], ',');
    const auto row = split(l[1], ',');
    ASSERT_EQ(header.size(), row.size());
    auto field = [&](const std::string& name) {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return row[i];
        ADD_FAILURE() << "no column " << name;
        return std::string();
    };
    EXPECT_EQ(std::strtod(field("s1").c_str(), nullptr), an.roots.s1);
    EXPECT_EQ(std::strtod(field("b").c_str(), nullptr), an.roots.b);
    EXPECT_EQ(std::strtod(field("thrust_N").c_str(), nullptr), an.trim->thrust_N);
    EXPECT_EQ(field("status"), "ok");
    EXPECT_EQ(field("name"), "Mirage III");
    // And these are the spec's numbers (docs/model.md §3.1).
    EXPECT_NEAR(std::strtod(field("s1").c_str(), nullptr), -3.50827e-3, 0.5e-8);
    EXPECT_NEAR(std::strtod(field("period_s").c_str(), nullptr), 84.1642, 0.5e-4);
}

TEST(Summary, LinearModelCaseLeavesTrimFieldsEmpty) {
    const Analysis an = phugoid::analyze(load_config("airbus-linear.yaml"));
    const auto l = lines(phugoid::io::to_csv(phugoid::io::summary_table({&an})));
    const auto header = split(l[0], ',');
    const auto row = split(l[1], ',');
    ASSERT_EQ(header.size(), row.size());
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == "alpha_deg" || header[i] == "altitude_m" || header[i] == "thrust_N" ||
            header[i] == "period_approx_s") {
            EXPECT_EQ(row[i], "") << header[i];
        }
        if (header[i] == "speed_mps") {
            EXPECT_EQ(row[i], "200");
        }
    }
}

TEST(Json, HasTheInterfaceKeys) {
    const nlohmann::json j = phugoid::io::analysis_json(phugoid::analyze(load_config("mirage-iii.yaml")));
    const std::vector<std::pair<std::string, std::vector<std::string>>> keys = {
        {"atmosphere", {"altitude_m", "temperature_K", "pressure_Pa", "density_kg_m3", "rho_H_per_m", "speed_of_sound_mps"}},
        {"trim", {"speed_mps", "mach", "alpha_deg", "CL", "CD", "thrust_N", "E_prime"}},
        {"linear_model", {"A", "B", "U_V", "U_H", "U_gamma", "Gamma_V", "Gamma_H", "U_alpha", "U_F", "Gamma_alpha", "Gamma_F"}},
        {"characteristic", {"A1", "A2", "A3"}},
        {"roots", {"kind", "s1", "a", "b", "eigenvalues", "period_s", "damping_ratio", "natural_frequency_rad_s",
                   "time_to_half_s", "time_to_half_aperiodic_s", "cycles_to_half", "stable"}},
        {"approximations", {"s1", "a", "b", "b_sqrtA2", "period_s", "period_lanchester_s", "rel_error_s1", "rel_error_a",
                            "rel_error_b"}},
        {"mode_shapes", {"aperiodic", "phugoid"}},
    };
    EXPECT_EQ(j.at("name"), "Mirage III");
    for (const auto& [section, names] : keys)
        for (const auto& k : names) EXPECT_TRUE(j.at(section).contains(k)) << section << "." << k;
    for (const char* k : {"H_over_V", "H_over_gamma", "V_over_gamma", "phase_H_minus_V_deg", "phase_H_minus_gamma_deg",
                          "phase_gamma_minus_V_deg"})
        EXPECT_TRUE(j.at("mode_shapes").at("phugoid").contains(k)) << k;
    const auto& r = j.at("responses").at(0);
    for (const char* var : {"V_hat", "H", "gamma"})
        for (const char* k : {"A", "B", "C", "K", "psi_deg", "psi_cos_deg"}) EXPECT_TRUE(r.at(var).contains(k)) << var << k;
    for (const char* k : {"V_hat", "H_m", "gamma_rad"}) EXPECT_TRUE(r.at("initial").contains(k)) << k;
    EXPECT_EQ(j.at("linear_model").at("A").size(), 3u);
    EXPECT_EQ(j.at("linear_model").at("B").at(0).size(), 2u);
    EXPECT_EQ(j.at("roots").at("kind"), "oscillatory");
    EXPECT_EQ(j.at("roots").at("stable"), true);
    EXPECT_NEAR(j.at("responses").at(0).at("V_hat").at("A").get<double>() * 200.0, 0.340578, 1e-6);
}

TEST(Json, AbsentQuantitiesAreNull) {
    // Constant density: s1 = 0, so there is no aperiodic time to half.
    const nlohmann::json j = phugoid::io::analysis_json(phugoid::analyze(load_config("mirage-iii-constant-density.yaml")));
    EXPECT_TRUE(j.at("roots").at("time_to_half_aperiodic_s").is_null());
    EXPECT_EQ(j.at("roots").at("s1").get<double>(), 0.0);
    EXPECT_TRUE(j.at("approximations").at("rel_error_s1").is_null());
    EXPECT_EQ(j.at("roots").at("stability"), "neutral");
    // A linear model has no atmosphere or trim.
    const nlohmann::json l = phugoid::io::analysis_json(phugoid::analyze(load_config("airbus-linear.yaml")));
    EXPECT_TRUE(l.at("atmosphere").is_null());
    EXPECT_TRUE(l.at("trim").is_null());
    EXPECT_TRUE(l.at("approximations").at("period_s").is_null());
    EXPECT_EQ(l.at("responses").size(), 3u);
}

TEST(Json, NoTrimGivesStatusAndNulls) {
    auto c = load_config("mirage-iii.yaml");
    c.condition->speed_mps = 50.0;
    const nlohmann::json j = phugoid::io::analysis_json(phugoid::analyze(c));
    EXPECT_EQ(j.at("status").get<std::string>().rfind("no_trim: alpha ", 0), 0u) << j.at("status");
    EXPECT_TRUE(j.at("roots").is_null());
    EXPECT_TRUE(j.at("trim").at("CL").is_null());
}

TEST(Responses, TableHasOneRowPerPerturbationAndVariable) {
    const Analysis an = phugoid::analyze(load_config("airbus-linear.yaml"));
    const auto l = lines(phugoid::io::to_csv(phugoid::io::responses_table(an)));
    ASSERT_EQ(l.size(), 1u + 3u * 3u);
    EXPECT_EQ(l[0], "name,perturbation,variable,A,B,C,K,psi_deg,psi_cos_deg");
    const auto row = split(l[2], ',');  // case (a), H_m
    EXPECT_EQ(row[1], "1");
    EXPECT_EQ(row[2], "H_m");
    EXPECT_NEAR(std::strtod(row[3].c_str(), nullptr), 32.7580, 0.5e-4);   // docs/model.md §3.3
    EXPECT_NEAR(std::strtod(row[8].c_str(), nullptr), -179.115, 0.5e-3);
}

TEST(Report, TextShowsEverySectionWithUnits) {
    const auto c = load_config("mirage-iii.yaml");
    const std::string text = phugoid::io::analysis_text(c, phugoid::analyze(c));
    for (const char* s : {"Atmosphere", "Level-flight trim", "Linear model", "Characteristic equation", "Roots",
                          "Approximations", "Mode shapes", "Free response 1", "-0.00350827",
                          "-0.00877322 ± 0.0746539i", "-1.078 %", "+0.215 %"})
        EXPECT_NE(text.find(s), std::string::npos) << s;
    // A value and its unit on one line (docs/model.md §3.1).
    const std::vector<std::pair<std::string, std::string>> with_units = {
        {"angle of attack", " 2.12221  deg"}, {"thrust F_e", " 15591.2  N"}, {"period T", " 84.1642  s"}};
    const auto l = lines(text);
    for (const auto& [label_text, value] : with_units) {
        const std::string& label = label_text;  // clang 14 cannot capture a structured binding
        const auto it = std::find_if(l.begin(), l.end(), [&](const std::string& x) { return x.find(label) != std::string::npos; });
        ASSERT_NE(it, l.end()) << label;
        EXPECT_NE(it->find(value), std::string::npos) << *it;
    }
}

TEST(Atmosphere, TableIncludesTheStopWithoutAccumulatedRounding) {
    const Table t = phugoid::io::atmosphere_table(0.0, 1000.0, 0.1, 0.0);
    ASSERT_EQ(t.rows.size(), 10001u);
    EXPECT_EQ(std::get<double>(t.rows.back()[0]), 1000.0);
    EXPECT_EQ(std::get<double>(t.rows[3][0]), 3 * 0.1);
}

}  // namespace
