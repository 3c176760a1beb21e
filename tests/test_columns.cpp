// The column registry (io/columns.hpp): the one list analyze, sweep, --columns and `phugoid
// columns` are derived from, the README's reference to it, and status text from the outcome's
// enums rather than from its message.
#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/columns.hpp"
#include "io/render.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;

// The README's ("Output") summary columns and their SI units, written out independently of the registry.
const std::vector<std::pair<std::string, std::string>> expected_columns{
    {"name", ""},           {"altitude_m", "m"},      {"speed_mps", "m/s"},     {"mach", "1"},
    {"density_kg_m3", "kg/m^3"}, {"rho_H_per_m", "1/m"}, {"alpha_deg", "deg"},   {"CL", "1"},
    {"CD", "1"},            {"thrust_N", "N"},        {"E_prime", "1"},         {"n_V", "1"},
    {"n_rho", "1"},         {"A1", "1/s"},            {"A2", "1/s^2"},          {"A3", "1/s^3"},
    {"s1", "1/s"},          {"a", "1/s"},             {"b", "rad/s"},           {"period_s", "s"},
    {"damping_ratio", "1"}, {"time_to_half_s", "s"},  {"s1_approx", "1/s"},     {"a_approx", "1/s"},
    {"b_approx", "rad/s"},  {"period_approx_s", "s"}, {"period_lanchester_s", "s"}, {"status", ""}};
// The full model's columns (written after status for a case with pitch data), docs/model.md §4.
const std::vector<std::pair<std::string, std::string>> expected_full_columns{
    {"delta_e_deg", "deg"}, {"static_margin", "1"}, {"s1_full", "1/s"}, {"a_full", "1/s"}, {"b_full", "rad/s"},
    {"natural_frequency_full_rad_s", "rad/s"}, {"damping_ratio_full", "1"}, {"period_full_s", "s"},
    {"sp_natural_frequency_rad_s", "rad/s"}, {"sp_damping_ratio", "1"}, {"period_qs_s", "s"},
    {"damping_ratio_qs", "1"}, {"period_error_cg", "1"}, {"damping_ratio_error_cg", "1"}, {"phugoid_level", ""},
    {"phugoid_level_cg", ""}};
// What `phugoid columns` lists: both, in that order.
std::vector<std::pair<std::string, std::string>> listed_columns() {
    std::vector<std::pair<std::string, std::string>> all = expected_columns;
    all.insert(all.end(), expected_full_columns.begin(), expected_full_columns.end());
    return all;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::string joined_names() {
    std::string out;
    for (const auto& [name, unit] : expected_columns) {
        if (!out.empty()) out += ',';
        out += name;
    }
    return out;
}

Analysis mirage_with(const std::vector<std::string>& overrides) {
    std::vector<io::Override> o;
    for (const std::string& s : overrides) o.push_back({s});
    return analyze(io::load_case({{config("mirage-iii.yaml")}}, o));
}

TEST(ColumnRegistry, NamesAndUnitsInInterfaceOrder) {
    const auto registry = io::columns();
    ASSERT_EQ(registry.size(), expected_columns.size());
    for (std::size_t j = 0; j < registry.size(); ++j) {
        EXPECT_EQ(registry[j].name, expected_columns[j].first);
        EXPECT_EQ(registry[j].unit, expected_columns[j].second) << registry[j].name;
        EXPECT_FALSE(registry[j].meaning.empty()) << registry[j].name;
        EXPECT_NE(registry[j].number == nullptr, registry[j].text == nullptr) << registry[j].name;
        EXPECT_EQ(io::find_column(registry[j].name), &registry[j]);
    }
    EXPECT_EQ(io::find_column("period"), nullptr);
}

TEST(ColumnRegistry, AnalyzeAndSweepCsvHaveEveryColumnWithTheSameValues) {
    const Result analyzed = run({"analyze", config("mirage-iii.yaml"), "--format", "csv"});
    ASSERT_EQ(analyzed.code, 0) << analyzed.err;
    ASSERT_EQ(lines(analyzed.out).size(), 2u);
    EXPECT_EQ(lines(analyzed.out)[0], joined_names());
    const std::string row = lines(analyzed.out)[1];
    const std::string name = row.substr(0, row.find(','));
    // Varying the name alone leaves every other column as analyze computes it.
    const Result swept = run({"sweep", config("mirage-iii.yaml"), "--vary", "name=" + name, "--format", "csv"});
    ASSERT_EQ(swept.code, 0) << swept.err;
    ASSERT_EQ(lines(swept.out).size(), 2u);
    EXPECT_EQ(lines(swept.out)[0], "name," + joined_names());
    EXPECT_EQ(lines(swept.out)[1], name + "," + row);
    EXPECT_EQ(row.find(",,"), std::string::npos) << "the reference case fills every column: " << row;
}

TEST(ColumnRegistry, SweepColumnsSelectionIsValidatedWithASuggestion) {
    const Result r = run({"sweep", config("mirage-iii.yaml"), "--vary", "condition.speed=200", "--columns",
                          "s1,damping_ratoi"});
    EXPECT_EQ(r.code, cli::exit_bad_input);
    EXPECT_NE(r.err.find("--columns"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("unknown column \"damping_ratoi\""), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did you mean \"damping_ratio\""), std::string::npos) << r.err;
    // Every registry column, and the varied key, is selectable.
    std::string all = "condition.speed";
    for (const io::Column& c : io::columns()) {
        all += ',';
        all += c.name;
    }
    const Result ok = run({"sweep", config("mirage-iii.yaml"), "--vary", "condition.speed=200", "--columns", all,
                           "--format", "csv"});
    EXPECT_EQ(ok.code, 0) << ok.err;
    EXPECT_EQ(lines(ok.out).at(0), all);
}

TEST(ColumnsCommand, CsvListsNameUnitAndMeaning) {
    const auto listed = listed_columns();
    const Result r = run({"columns", "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> rows = lines(r.out);
    ASSERT_EQ(rows.size(), listed.size() + 1);
    EXPECT_EQ(rows[0], "name,unit,meaning");
    for (std::size_t j = 0; j < listed.size(); ++j) {
        const auto& [name, unit] = listed[j];
        EXPECT_EQ(rows[j + 1].rfind(name + "," + unit + ",", 0), 0u) << rows[j + 1];
    }
}

TEST(ColumnsCommand, JsonIsAnArrayOfObjects) {
    const auto listed = listed_columns();
    const Result r = run({"columns", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), listed.size());
    for (std::size_t k = 0; k < j.size(); ++k) {
        const auto& [name, unit] = listed[k];
        EXPECT_EQ(j[k].at("name"), name);
        if (unit.empty())
            EXPECT_TRUE(j[k].at("unit").is_null()) << name;
        else
            EXPECT_EQ(j[k].at("unit"), unit);
        EXPECT_FALSE(j[k].at("meaning").get<std::string>().empty()) << name;
        EXPECT_EQ(j[k].at("full_model").get<bool>(), k >= phugoid::io::columns().size()) << name;
    }
}

TEST(ColumnsCommand, TableIsTheDefaultOnATerminal) {
    const auto listed = listed_columns();
    const Result r = run({"columns"}, true);
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> rows = lines(r.out);
    ASSERT_GE(rows.size(), listed.size() + 1);
    EXPECT_EQ(rows[0].rfind("  name", 0), 0u) << rows[0];
    EXPECT_NE(rows[0].find("unit"), std::string::npos);
    EXPECT_NE(rows[0].find("meaning"), std::string::npos);
    for (const auto& [name, unit] : listed) EXPECT_NE(r.out.find("\n  " + name + " "), std::string::npos) << name;
    // Piped, the same command writes CSV, as every command does.
    EXPECT_EQ(run({"columns"}, false).out, run({"columns", "--format", "csv"}).out);
    EXPECT_NE(run({"--help"}).out.find("columns"), std::string::npos);
}

// README.md's column reference: the header line and the table of name, unit and meaning under
// "Columns, in order", checked against `phugoid columns`.
TEST(ColumnsCommand, ReadmeColumnReferenceMatches) {
    std::ifstream in(std::string(PHUGOID_SOURCE_DIR) + "/README.md");
    ASSERT_TRUE(in) << "README.md";
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<std::string> readme = lines(text.str());
    const auto start = std::find_if(readme.begin(), readme.end(),
                                    [](const std::string& l) { return l.find("Columns, in order:") != std::string::npos; });
    ASSERT_NE(start, readme.end());
    const nlohmann::json listed = nlohmann::json::parse(run({"columns", "--format", "json"}).out);
    std::string names;  // the CSV header of a case without pitch data
    for (const auto& c : listed) {
        if (c.at("full_model").get<bool>()) continue;
        if (!names.empty()) names += ',';
        names += c.at("name").get<std::string>();
    }
    // The first line of the ```text block under "Columns, in order:".
    const auto fence = std::find_if(start, readme.end(), [](const std::string& l) { return l.starts_with("```"); });
    ASSERT_TRUE(fence + 1 < readme.end());
    EXPECT_EQ(*(fence + 1), names) << "the header line under \"Columns, in order:\"";

    std::vector<std::string> rows;
    for (auto it = start; it != readme.end() && rows.size() < listed.size(); ++it)
        if (it->rfind("| `", 0) == 0) rows.push_back(*it);
    ASSERT_EQ(rows.size(), listed.size()) << "README rows | `name` | unit | meaning |";
    for (std::size_t k = 0; k < rows.size(); ++k) {
        const nlohmann::json& c = listed[k];
        const std::string unit = c.at("unit").is_null() ? "" : " " + c.at("unit").get<std::string>();
        const std::string want = "| `" + c.at("name").get<std::string>() + "` |" + unit + " | " +
                                 c.at("meaning").get<std::string>() + " |";
        EXPECT_EQ(rows[k], want);
    }
}

TEST(OutcomeStatus, TextComesFromTheEnumsNotTheMessage) {
    struct Point {
        std::vector<std::string> overrides;
        AnalysisStatus status;
        TrimStatus trim;
        const char* text;
    };
    const std::vector<Point> points{
        {{}, AnalysisStatus::ok, TrimStatus::ok, "ok"},
        // The trim needs 2.12221 deg (spec), above alpha_max = 2 deg.
        {{"aircraft.alpha_max=2 deg"}, AnalysisStatus::no_trim, TrimStatus::alpha_above_max,
         "no_trim: alpha 2.122 deg > alpha_max 2 deg"},
        {{"aircraft.thrust_angle=89 deg", "condition.speed=250"}, AnalysisStatus::no_trim, TrimStatus::no_solution,
         "no_trim: no level-flight solution"},
        {{"aircraft.CD0=1e-310", "aircraft.k=0"}, AnalysisStatus::no_trim, TrimStatus::degenerate,
         "no_trim: degenerate trim (E' not usable)"},
        // The trim exists, the cubic's coefficients overflow: the trim's own status stays ok.
        {{"aircraft.mass=1e-300 kg"}, AnalysisStatus::overflow, TrimStatus::ok, "no_trim: numerical failure"},
    };
    for (const Point& p : points) {
        Analysis an = mirage_with(p.overrides);
        SCOPED_TRACE(p.text);
        EXPECT_EQ(an.status, p.status);
        ASSERT_TRUE(an.trim);
        EXPECT_EQ(an.trim->status, p.trim);
        EXPECT_EQ(an.ok(), p.status == AnalysisStatus::ok);
        EXPECT_EQ(cli::exit_code(an.status), p.status == AnalysisStatus::ok ? cli::exit_ok : cli::exit_no_trim);
        const std::string csv = io::to_csv(io::summary_table({&an}));
        an.trim->message = "reworded, with \"quotes\" and a comma";
        EXPECT_EQ(io::status_text(an), p.text);
        EXPECT_EQ(io::to_csv(io::summary_table({&an})), csv) << "rewording a message changed the CSV";
        EXPECT_EQ(io::analysis_json(an).at("status"), p.text);
    }
    Analysis unconverged = mirage_with({"aircraft.thrust_angle=89 deg", "condition.speed=250"});
    unconverged.trim->status = TrimStatus::not_converged;
    unconverged.trim->message.clear();
    EXPECT_EQ(io::status_text(unconverged), "no_trim: solver did not converge");
}

TEST(OutcomeStatus, OverflowHidesTheTrimNumbersAndExitsThree) {
    // Regression: an overflow was once recorded by overwriting the trim's status and message.
    const Analysis an = mirage_with({"aircraft.mass=1e-300 kg"});
    ASSERT_EQ(an.status, AnalysisStatus::overflow);
    for (const char* name : {"alpha_deg", "CL", "CD", "thrust_N", "E_prime", "A1", "s1", "period_s"})
        EXPECT_FALSE(io::find_column(name)->value(an).has_value()) << name;
    EXPECT_TRUE(io::find_column("speed_mps")->value(an).has_value());
    const nlohmann::json j = io::analysis_json(an);
    EXPECT_TRUE(j.at("trim").at("alpha_deg").is_null());
    EXPECT_TRUE(j.at("trim").at("CL").is_null());
    EXPECT_TRUE(j.at("linear_model").is_null());
    EXPECT_NE(failure_message(an).find("numerical failure"), std::string::npos);
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.mass=1e-300 kg", "--format", "table"});
    EXPECT_EQ(r.code, cli::exit_no_trim);
    EXPECT_NE(r.out.find("NO TRIM: numerical failure"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("numerical failure: the characteristic equation overflows"), std::string::npos) << r.err;
}

}  // namespace
