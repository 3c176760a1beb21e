// The column registry (io/columns.hpp): the one list analyze, sweep, --columns and `phugoid
// columns` are derived from, the README's reference to it, and status text from the outcome's
// enums rather than from its message.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/analysis.hpp"
#include "io/case_loader.hpp"
#include "io/columns.hpp"
#include "io/outcome_text.hpp"
#include "io/render.hpp"
#include "column_contract.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;

// What `phugoid columns` lists: both, in that order.
std::vector<std::pair<std::string, std::string>> listed_columns() {
    std::vector<std::pair<std::string, std::string>> all = summary_columns;
    all.insert(all.end(), full_model_columns.begin(), full_model_columns.end());
    return all;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> csv_fields(const std::string& line) {
    std::vector<std::string> out(1);
    for (const char c : line) {
        if (c == ',') out.emplace_back();
        else out.back() += c;
    }
    return out;
}

// `phugoid analyze CONFIG --set ... --format csv`: its one row, keyed by the header.
std::map<std::string, std::string> analyze_row(const std::string& file, const std::vector<std::string>& sets = {}) {
    std::vector<std::string> args{"analyze", config(file), "--format", "csv"};
    for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> l = lines(r.out);
    std::map<std::string, std::string> row;
    if (l.size() != 2) return row;
    const std::vector<std::string> header = csv_fields(l[0]), fields = csv_fields(l[1]);
    EXPECT_EQ(header.size(), fields.size()) << l[1];
    for (std::size_t j = 0; j < std::min(header.size(), fields.size()); ++j) row[header[j]] = fields[j];
    return row;
}

double number(const std::map<std::string, std::string>& row, const std::string& column) {
    const auto it = row.find(column);
    if (it == row.end() || it->second.empty()) {
        ADD_FAILURE() << column << " is missing or empty";
        return std::nan("");
    }
    return std::stod(it->second);
}

Analysis mirage_with(const std::vector<std::string>& overrides) {
    std::vector<io::Override> o;
    for (const std::string& s : overrides) o.push_back({s});
    return analyze(io::load_case({{config("mirage-iii.yaml")}}, o));
}

TEST(ColumnRegistry, NamesAndUnitsInInterfaceOrder) {
    const auto registry = io::columns();
    ASSERT_EQ(registry.size(), summary_columns.size());
    for (std::size_t j = 0; j < registry.size(); ++j) {
        EXPECT_EQ(registry[j].name, summary_columns[j].first);
        EXPECT_EQ(registry[j].unit, summary_columns[j].second) << registry[j].name;
        EXPECT_FALSE(registry[j].meaning.empty()) << registry[j].name;
        EXPECT_NE(registry[j].number == nullptr, registry[j].text == nullptr) << registry[j].name;
        EXPECT_EQ(io::find_column(registry[j].name), &registry[j]);
    }
    EXPECT_EQ(io::find_column("period"), nullptr);
    // The contract's columns keep their positions: name first, status last of them.
    EXPECT_EQ(registry[0].name, "name");
    EXPECT_EQ(registry[contract_column_count - 1].name, "status");
}

TEST(ColumnRegistry, AnalyzeAndSweepCsvHaveEveryColumnWithTheSameValues) {
    const Result analyzed = run({"analyze", config("mirage-iii.yaml"), "--format", "csv"});
    ASSERT_EQ(analyzed.code, 0) << analyzed.err;
    ASSERT_EQ(lines(analyzed.out).size(), 2u);
    EXPECT_EQ(lines(analyzed.out)[0], summary_header());
    const std::string row = lines(analyzed.out)[1];
    const std::string name = row.substr(0, row.find(','));
    // Varying the name alone leaves every other column as analyze computes it.
    const Result swept = run({"sweep", config("mirage-iii.yaml"), "--vary", "name=" + name, "--format", "csv"});
    ASSERT_EQ(swept.code, 0) << swept.err;
    ASSERT_EQ(lines(swept.out).size(), 2u);
    EXPECT_EQ(lines(swept.out)[0], "name," + summary_header());
    EXPECT_EQ(lines(swept.out)[1], name + "," + row);
    // The reference case fills every column but the two times to double (it decays).
    const std::vector<std::string> fields = csv_fields(row);
    ASSERT_EQ(fields.size(), summary_columns.size());
    for (std::size_t j = 0; j < fields.size(); ++j) {
        const std::string& column = summary_columns[j].first;
        EXPECT_EQ(fields[j].empty(), column == "time_to_double_s" || column == "time_to_double_s1_s") << column;
    }
}

// A sweep reads a batch of rows with each column's batch reader (Column::numbers): the same
// values, and the same gaps, as the reader of one value, over ok and failed points and over the
// other kinds of case (pitch data, stability derivatives, a linear model).
TEST(ColumnRegistry, BatchReaderAgreesWithTheReaderOfEachValue) {
    std::vector<Analysis> analyses;
    for (const auto& overrides : std::vector<std::vector<std::string>>{
             {}, {"aircraft.alpha_max=2 deg"}, {"aircraft.thrust_angle=89 deg", "condition.speed=250"},
             {"aircraft.CD0=1e-310", "aircraft.k=0"}, {"aircraft.mass=1e-300 kg"}})
        analyses.push_back(mirage_with(overrides));
    for (const char* file : {"boeing-747-approach.yaml", "boeing-747-etkin.yaml", "airbus-linear.yaml", "navion.yaml",
                             "boeing-747-fc10-dimensional.yaml"})
        analyses.push_back(analyze(io::load_case({{config(file)}}, {})));
    std::size_t numbers = 0;
    for (const io::Column& c : io::columns(true)) {
        SCOPED_TRACE(std::string(c.name));
        ASSERT_EQ(c.numbers != nullptr, c.number != nullptr);
        if (c.number == nullptr) continue;
        ++numbers;
        std::vector<double> values(analyses.size(), -1.0);
        std::vector<unsigned char> present(analyses.size(), 7);
        c.numbers(analyses, values.data(), present.data());
        for (std::size_t k = 0; k < analyses.size(); ++k) {
            double x = 0.0;
            const bool exists = c.number(analyses[k], x);
            EXPECT_EQ(present[k], exists ? 1 : 0) << "analysis " << k;
            if (exists) {
                EXPECT_EQ(std::bit_cast<std::uint64_t>(values[k]), std::bit_cast<std::uint64_t>(x)) << "analysis " << k;
            }
        }
    }
    // All but the 13 text columns (name, status, stability, phugoid_level, phugoid_level_cg, and
    // fq_category, fq_class and the six flying-qualities levels).
    EXPECT_EQ(numbers, summary_columns.size() + full_model_columns.size() - 13);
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
        EXPECT_EQ(io::status_text(an), p.text);
        EXPECT_EQ(io::analysis_json(an).at("status"), p.text);
    }
    Analysis unconverged = mirage_with({"aircraft.thrust_angle=89 deg", "condition.speed=250"});
    unconverged.trim->status = TrimStatus::not_converged;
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
    EXPECT_NE(io::analysis_failure_text(an, false).find("numerical failure"), std::string::npos);
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.mass=1e-300 kg", "--format", "table"});
    EXPECT_EQ(r.code, cli::exit_no_trim);
    EXPECT_NE(r.out.find("NO TRIM: numerical failure"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("numerical failure: the characteristic equation overflows"), std::string::npos) << r.err;
    // Core returns the status; io words it, so the Portuguese report says it in Portuguese while
    // the error message stays English.
    const Result pt = run({"--lang", "pt", "analyze", config("mirage-iii.yaml"), "--set", "aircraft.mass=1e-300 kg",
                           "--format", "table"});
    EXPECT_NE(pt.out.find("SEM EQUILÍBRIO: falha numérica: a equação característica"), std::string::npos) << pt.out;
    EXPECT_EQ(pt.out.find("numerical failure"), std::string::npos) << pt.out;
    EXPECT_NE(pt.err.find("numerical failure: the characteristic equation overflows"), std::string::npos) << pt.err;
}

}  // namespace

namespace {

using namespace phugoid;
using namespace phugoid::test;

constexpr double ln2 = 0.69314718055994530942;

// Issue 11: the damping columns at the notes' condition, from the spec's printed roots
// (docs/model.md §3.1: s1 = -3.50827e-3, a = -8.77322e-3, b = 0.0746539, 6 digits).
TEST(DampColumns, MirageIiiAgreesWithTheSpecsRoots) {
    const auto row = analyze_row("mirage-iii.yaml");
    const double s1 = -3.50827e-3, a = -8.77322e-3, b = 0.0746539;
    EXPECT_REL(number(row, "natural_frequency_rad_s"), std::sqrt(a * a + b * b), 2e-6);
    EXPECT_PRINTED(number(row, "natural_frequency_rad_s"), 0.0751676);
    EXPECT_REL(number(row, "cycles_to_half"), (ln2 / -a) / (2.0 * pi / b), 3e-6);
    EXPECT_REL(number(row, "time_to_half_s1_s"), ln2 / -s1, 3e-6);
    EXPECT_PRINTED(number(row, "time_to_half_s1_s"), 197.575);
    EXPECT_EQ(row.at("time_to_double_s"), "");
    EXPECT_EQ(row.at("time_to_double_s1_s"), "");
    EXPECT_EQ(row.at("stability"), "stable");
    EXPECT_PRINTED(number(row, "rel_error_s1"), -1.08e-2);  // the spec's -1.08 %
    EXPECT_PRINTED(number(row, "rel_error_a"), 2.15e-3);    // +0.215 %
}

// Each rel_error_* is (approx - exact)/exact of the columns the CSV prints beside it (signed:
// s1's approximation is smaller in magnitude, Lanchester's period longer).
TEST(DampColumns, RelativeErrorsAreThoseOfThePrintedColumns) {
    for (const std::vector<std::string>& sets : std::vector<std::vector<std::string>>{
             {}, {"condition.altitude=9000", "condition.speed=250"}, {"aircraft.engine=turboprop"}}) {
        const auto row = analyze_row("mirage-iii.yaml", sets);
        SCOPED_TRACE(sets.empty() ? "notes' condition" : sets[0]);
        const auto rel = [&](const char* approx, const char* exact) {
            return (number(row, approx) - number(row, exact)) / number(row, exact);
        };
        EXPECT_REL(number(row, "rel_error_s1"), rel("s1_approx", "s1"), 1e-12);
        EXPECT_REL(number(row, "rel_error_a"), rel("a_approx", "a"), 1e-12);
        EXPECT_REL(number(row, "rel_error_b"), rel("b_approx", "b"), 1e-12);
        EXPECT_REL(number(row, "rel_error_period"), rel("period_approx_s", "period_s"), 1e-12);
        EXPECT_REL(number(row, "rel_error_period_lanchester"), rel("period_lanchester_s", "period_s"), 1e-12);
        EXPECT_LT(number(row, "rel_error_s1"), 0.0);
        EXPECT_GT(number(row, "rel_error_period_lanchester"), 0.0);
    }
}

// The rocket: A3 = 0, so s1 = 0 exactly (README, "Conventions"): neutral, no time to half or
// double of s1, and no relative error of an approximation of zero.
TEST(DampColumns, RocketIsNeutral) {
    const auto row = analyze_row("mirage-iii.yaml", {"aircraft.engine=rocket", "condition.speed=250",
                                                     "condition.altitude=3000"});
    EXPECT_EQ(number(row, "A3"), 0.0);
    EXPECT_EQ(row.at("stability"), "neutral");
    for (const char* column : {"time_to_half_s1_s", "time_to_double_s1_s", "rel_error_s1", "time_to_double_s"})
        EXPECT_EQ(row.at(column), "") << column;
    const double a = number(row, "a"), b = number(row, "b");
    EXPECT_LT(a, 0.0);
    EXPECT_REL(number(row, "natural_frequency_rad_s"), std::sqrt(a * a + b * b), 1e-15);
    EXPECT_REL(number(row, "cycles_to_half"), (ln2 / -a) / (2.0 * pi / b), 1e-14);
}

// n_V > 2 n_rho with rho_H < 0 makes A3 = g^2 rho_H (n_V - 2 n_rho)/(V E') < 0, and A3 = -s1 omega_n^2
// (docs/model.md §1.5, §1.6) then s1 > 0: the height mode grows, unstable, a time to double, no time to half.
TEST(DampColumns, GrowingHeightModeIsUnstable) {
    const auto row = analyze_row("mirage-iii.yaml", {"aircraft.engine.n_V=1", "aircraft.engine.n_rho=0"});
    const double s1 = number(row, "s1");
    EXPECT_GT(s1, 0.0);
    EXPECT_LT(number(row, "A3"), 0.0);
    EXPECT_EQ(row.at("stability"), "unstable");
    EXPECT_EQ(row.at("time_to_half_s1_s"), "");
    EXPECT_REL(number(row, "time_to_double_s1_s"), ln2 / s1, 1e-15);
}

// n_V = 3 > 2 makes U_V = (n_V - 2) g/(V_e E') > 0 (docs/model.md §1.4): at 100 m/s the phugoid grows, a > 0,
// a time to double ln 2/a, no time to half nor cycles to half.
TEST(DampColumns, GrowingPhugoidIsUnstable) {
    const auto row = analyze_row("mirage-iii.yaml", {"aircraft.engine.n_V=3", "aircraft.engine.n_rho=0",
                                                     "condition.speed=100"});
    const double a = number(row, "a");
    EXPECT_GT(a, 0.0);
    EXPECT_LT(number(row, "damping_ratio"), 0.0);
    EXPECT_EQ(row.at("stability"), "unstable");
    EXPECT_REL(number(row, "time_to_double_s"), ln2 / a, 1e-15);
    EXPECT_EQ(row.at("time_to_half_s"), "");
    EXPECT_EQ(row.at("cycles_to_half"), "");
}

// A point without a trim has no damping columns: empty in CSV, null in JSON, "-" in a table.
TEST(DampColumns, FailedPointLeavesThemEmpty) {
    const std::string selection = "condition.speed,stability,natural_frequency_rad_s,rel_error_s1";
    const auto sweep = [&](const char* format) {
        return run({"sweep", config("mirage-iii.yaml"), "--vary", "condition.speed=50", "--columns", selection,
                    "--format", format});
    };
    EXPECT_EQ(lines(sweep("csv").out).at(1), "50,,,");
    EXPECT_EQ(lines(sweep("json").out).at(0),
              R"({"condition.speed":50,"stability":null,"natural_frequency_rad_s":null,"rel_error_s1":null})");
    const std::vector<std::string> table = lines(sweep("table").out);
    ASSERT_EQ(table.size(), 2u);
    EXPECT_EQ(std::count(table[1].begin(), table[1].end(), '-'), 3) << table[1];
}

// --columns selects the new columns in every sweep format, with the same numbers.
TEST(DampColumns, SweepSelectsThemInCsvTableAndJson) {
    const std::string selection =
        "condition.speed,natural_frequency_rad_s,cycles_to_half,time_to_half_s1_s,time_to_double_s1_s,stability,"
        "rel_error_period";
    const auto sweep = [&](const char* format) {
        return run({"sweep", config("mirage-iii.yaml"), "--vary", "condition.speed=150:250:50", "--columns", selection,
                    "--format", format});
    };
    const Result csv = sweep("csv"), table = sweep("table"), json = sweep("json");
    ASSERT_EQ(csv.code, 0) << csv.err;
    ASSERT_EQ(table.code, 0) << table.err;
    ASSERT_EQ(json.code, 0) << json.err;
    const std::vector<std::string> csv_lines = lines(csv.out), json_lines = lines(json.out);
    ASSERT_EQ(csv_lines.size(), 4u);
    ASSERT_EQ(json_lines.size(), 3u);
    EXPECT_EQ(csv_lines[0], selection);
    const std::vector<std::string> table_lines = lines(table.out);
    ASSERT_GE(table_lines.size(), 4u);
    for (const std::string& name : csv_fields(selection)) EXPECT_NE(table_lines[0].find(name), std::string::npos) << name;
    for (std::size_t k = 0; k < 3; ++k) {
        const std::vector<std::string> f = csv_fields(csv_lines[k + 1]);
        ASSERT_EQ(f.size(), 7u);
        const nlohmann::json j = nlohmann::json::parse(json_lines[k]);
        const auto analyzed = analyze_row("mirage-iii.yaml", {"condition.speed=" + f[0]});
        EXPECT_EQ(f[1], analyzed.at("natural_frequency_rad_s"));
        EXPECT_EQ(j.at("natural_frequency_rad_s").get<double>(), std::stod(f[1]));
        EXPECT_EQ(j.at("cycles_to_half").get<double>(), std::stod(f[2]));
        EXPECT_EQ(j.at("time_to_half_s1_s").get<double>(), std::stod(f[3]));
        EXPECT_EQ(f[4], "");
        EXPECT_TRUE(j.at("time_to_double_s1_s").is_null());
        EXPECT_EQ(f[5], "stable");
        EXPECT_EQ(j.at("stability"), "stable");
        EXPECT_EQ(j.at("rel_error_period").get<double>(), std::stod(f[6]));
        EXPECT_NE(table_lines[k + 1].find("stable"), std::string::npos) << table_lines[k + 1];
    }
}

}  // namespace
