// The command layer in-process: exit codes, where output goes, and atomic --output.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "cli/app.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

namespace fs = std::filesystem;

std::string read_file(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Cli, AnalyzeDefaultsToTableOnATerminalAndCsvOtherwise) {
    const Result terminal = run({"analyze", config("mirage-iii.yaml")}, true);
    EXPECT_EQ(terminal.code, 0);
    EXPECT_NE(terminal.out.find("Level-flight trim"), std::string::npos);
    const Result piped = run({"analyze", config("mirage-iii.yaml")}, false);
    EXPECT_EQ(piped.code, 0);
    EXPECT_EQ(piped.out.rfind("name,altitude_m,", 0), 0u) << piped.out;
    EXPECT_TRUE(piped.err.empty()) << piped.err;
}

TEST(Cli, NoTrimExitsThreeAndNamesTheLimit) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "condition.speed=50 m/s", "--format", "csv"});
    EXPECT_EQ(r.code, 3);
    EXPECT_NE(r.err.find("alpha_max 26 deg"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("no_trim: alpha"), std::string::npos) << r.out;  // the row is still written
}

TEST(Cli, BadInputExitsTwoWithNothingOnStdout) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.mass=-7400 kg"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("aircraft.mass"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--set:1:"), std::string::npos) << r.err;
}

TEST(Cli, UnknownOptionExitsTwo) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--frobnicate"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty());
}

TEST(Cli, MissingFileExitsOne) {
    const Result r = run({"analyze", "/nonexistent/case.yaml"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("/nonexistent/case.yaml"), std::string::npos) << r.err;
}

TEST(Cli, HelpAndVersionExitZero) {
    const Result help = run({"analyze", "--help"});
    EXPECT_EQ(help.code, 0);
    EXPECT_NE(help.out.find("--set"), std::string::npos);
    const Result version = run({"--version"});
    EXPECT_EQ(version.code, 0);
    EXPECT_NE(version.out.find("phugoid 0."), std::string::npos) << version.out;
}

TEST(Cli, OutputFileIsWrittenWhole) {
    const fs::path dir = empty_test_scratch_dir();
    const fs::path file = dir / "mirage.json";
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--output", file.string()});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.out.empty());
    const std::string text = read_file(file);
    EXPECT_EQ(text.front(), '{');  // chosen from the extension
    EXPECT_NE(text.find("\"s1\": -0.0035082"), std::string::npos);
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 1u);  // no temporary file left behind
}

TEST(Cli, FailedOutputLeavesThePreviousFileUntouched) {
    const fs::path dir = empty_test_scratch_dir();
    const fs::path file = dir / "result.csv";
    std::ofstream(file) << "previous\n";
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.mass=oops", "--output", file.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(read_file(file), "previous\n");
}

TEST(Cli, EveryCommandKeepsTheOutputFilesModeAndWritesDevicesInPlace) {
    // One writer for all: response, step and atmosphere as analyze and sweep.
    const fs::path dir = empty_test_scratch_dir();
    const fs::path file = dir / "out.csv";
    const std::vector<std::vector<std::string>> commands = {
        {"analyze", config("mirage-iii.yaml")},
        {"response", config("mirage-iii.yaml")},
        {"atmosphere", "--to", "1000", "--step", "500"},
        {"sweep", config("mirage-iii.yaml"), "--vary", "condition.speed=200,250"}};
    for (std::vector<std::string> args : commands) {
        std::ofstream(file) << "previous\n";
        fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
        args.insert(args.end(), {"--output", file.string()});
        const Result r = run(args);
        EXPECT_EQ(r.code, 0) << args[0] << ": " << r.err;
        EXPECT_NE(read_file(file), "previous\n") << args[0];
        EXPECT_EQ(fs::status(file).permissions(), fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read)
            << args[0];
        std::size_t entries = 0;
        for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
        EXPECT_EQ(entries, 1u) << args[0] << ": no temporary file left behind";
        if (fs::exists("/dev/full")) {
            args.back() = "/dev/full";
            const Result full = run(args);
            EXPECT_EQ(full.code, 1) << args[0];
            EXPECT_NE(full.err.find("cannot write /dev/full: No space left on device"), std::string::npos) << full.err;
            EXPECT_TRUE(fs::is_character_file("/dev/full"));
        }
    }
}

TEST(Cli, UnwritableOutputExitsOne) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--output", "/nonexistent-dir/out.csv"});
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("cannot write /nonexistent-dir/out.csv"), std::string::npos) << r.err;
}

TEST(Cli, FailingStdoutExitsOne) {
    std::ostringstream out, err;
    out.setstate(std::ios::badbit);
    const int code = phugoid::cli::run({"phugoid", "analyze", config("mirage-iii.yaml")}, {out, err, false});
    EXPECT_EQ(code, 1);
    EXPECT_NE(err.str().find("standard output"), std::string::npos);
}

TEST(Cli, AtmosphereRejectsAltitudeOutOfRange) {
    const Result r = run({"atmosphere", "--to", "90 km"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--to"), std::string::npos) << r.err;
}

TEST(Cli, AtmosphereInFeet) {
    const Result r = run({"atmosphere", "--from", "0 ft", "--to", "10000 ft", "--step", "10000 ft", "--format", "csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    // 10000 ft = 3048 m exactly; ISA 3048 m: 268.338 K, 69681.7 Pa (ICAO Doc 7488).
    const std::size_t row = r.out.find("\n3048,");
    ASSERT_NE(row, std::string::npos) << r.out;
    char* end = nullptr;
    const double T = std::strtod(r.out.c_str() + row + 6, &end);
    EXPECT_NEAR(T, 268.338, 1e-9);
    EXPECT_NEAR(std::strtod(end + 1, nullptr), 69681.7, 0.1);
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

TEST(CliMessages, UnknownCommandSuggestsTheNearest) {
    const Result r = run({"anlyze", "x"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(starts_with(r.err, "phugoid: error: unknown command \"anlyze\"; did you mean \"analyze\"?\n")) << r.err;
    EXPECT_TRUE(r.out.empty());
    const Result none = run({});
    EXPECT_EQ(none.code, 2);
    EXPECT_TRUE(starts_with(none.err, "phugoid: error: a subcommand is required: analyze,")) << none.err;
}

TEST(CliMessages, EveryCommandLineErrorHasThePrefixAndExitsTwo) {
    const std::string mirage = config("mirage-iii.yaml");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"sweep", mirage, "--vary", "condition.speed=100:200:50", "--thread", "4"},
         "phugoid sweep: unknown option \"--thread\"; did you mean \"--threads\"?"},
        {{"analyze", mirage, "--precison=3"}, "phugoid analyze: unknown option \"--precison\"; did you mean \"--precision\"?"},
        {{"analyze", mirage, "--format"}, "--format: a value is missing"},
        {{"analyze", mirage, "--format", "xml"}, "--format: xml not in {table,csv,json}"},
        {{"analyze"}, "analyze: no case file given"},
        {{"step", mirage, "--perturbation", "abc"}, "--perturbation: expected a number, got \"abc\""},
        {{"atmosphere", "extra"}, "atmosphere: unexpected argument \"extra\""},
        {{"--verison"}, "unknown option \"--verison\"; did you mean \"--version\"?"},
    };
    for (const auto& [args, message] : cases) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 2) << args.back();
        EXPECT_TRUE(starts_with(r.err, "phugoid: error: " + message)) << r.err;
        EXPECT_NE(r.err.find("--help' for"), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

TEST(CliMessages, OutputExtensionDecidesInAnyCaseAndOtherFilesGetCsv) {
    const fs::path dir = empty_test_scratch_dir();
    const std::vector<std::pair<std::string, std::string>> files{
        {"o.dat", "name,altitude_m,"}, {"o.tsv", "name,altitude_m,"}, {"o", "name,altitude_m,"},
        {"o.CSV", "name,altitude_m,"}, {"o.Json", "{"},  {"o.TXT", "Level-flight trim"}};
    for (const auto& [name, start] : files) {
        const Result r = run({"analyze", config("mirage-iii.yaml"), "--output", (dir / name).string()}, true);
        EXPECT_EQ(r.code, 0) << r.err;
        const std::string text = read_file(dir / name);
        EXPECT_TRUE(name == "o.TXT" ? text.find(start) != std::string::npos : starts_with(text, start)) << name << ": " << read_file(dir / name).substr(0, 80);
    }
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--output", (dir / "f.csv").string(), "--format", "json"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(read_file(dir / "f.csv").front(), '{');  // --format wins
}

TEST(CliMessages, SpreadsheetWorkbookOutputIsRefusedOnEveryCommand) {
    // Text in a .xlsx, .ods or .xls is a file a spreadsheet calls corrupt: every command with
    // --output refuses it before writing anything, whatever --format says, and says what to use.
    const fs::path dir = empty_test_scratch_dir();
    const std::string mirage = config("mirage-iii.yaml");
    const std::vector<std::vector<std::string>> commands = {
        {"analyze", mirage},
        {"response", mirage},
        {"step", mirage, "--dthrust", "0.1"},
        {"sweep", mirage, "--vary", "condition.speed=200,250"},
        {"atmosphere", "--to", "1000", "--step", "500"},
        {"columns"},
        {"keys"},
        {"keys", "--names"},
        {"units"}};
    for (const std::string name : {"o.xlsx", "o.XLSX", "o.ods", "o.Xls", "o.xlsm"}) {
        for (std::vector<std::string> args : commands) {
            const fs::path file = dir / name;
            args.insert(args.end(), {"--output", file.string()});
            const Result r = run(args);
            EXPECT_EQ(r.code, 2) << args[0] << " " << name << ": " << r.err;
            EXPECT_TRUE(starts_with(r.err, "phugoid: error: --output: \"/")) << r.err;
            EXPECT_NE(r.err.find("\": phugoid writes text, not a spreadsheet workbook"), std::string::npos) << r.err;
            EXPECT_NE(r.err.find("; write o.csv instead"), std::string::npos) << r.err;
            EXPECT_NE(r.err.find("--decimal-comma"), std::string::npos) << r.err;
            EXPECT_FALSE(fs::exists(file)) << args[0] << " " << name;
            EXPECT_TRUE(r.out.empty()) << r.out;
        }
    }
    const Result explicit_format = run({"analyze", mirage, "--format", "csv", "--output", (dir / "o.xlsx").string()});
    EXPECT_EQ(explicit_format.code, 2) << explicit_format.err;
    // A name that only contains the letters is a file like any other.
    const Result csv = run({"analyze", mirage, "--output", (dir / "xlsx.csv").string()});
    EXPECT_EQ(csv.code, 0) << csv.err;
}

TEST(CliMessages, DecimalCommaOnEveryCsvCommandImpliesCsv) {
    // ISA at 11 km: 216.65 K, 22632.0 Pa (ISO 2533), with ',' as the decimal mark and ';' between.
    const Result atm = run({"atmosphere", "--from", "11 km", "--to", "11 km", "--decimal-comma"}, true);
    EXPECT_EQ(atm.code, 0) << atm.err;
    EXPECT_NE(atm.out.find("\n11000;\"216,65\";\"22632,0"), std::string::npos) << atm.out;
    const std::string mirage = config("mirage-iii.yaml");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"analyze", mirage, "--decimal-comma"},
          std::vector<std::string>{"response", mirage, "--decimal-comma"},
          std::vector<std::string>{"step", mirage, "--dthrust", "0.1", "--decimal-comma"}}) {
        const Result r = run(args, true);
        EXPECT_EQ(r.code, 0) << r.err;
        const std::string first_row = r.out.substr(r.out.find('\n') + 1, 40);
        EXPECT_NE(first_row.find(';'), std::string::npos) << args[0] << ": " << r.out.substr(0, 200);
        EXPECT_NE(first_row.find(','), std::string::npos) << args[0] << ": " << r.out.substr(0, 200);
        EXPECT_EQ(r.out.find('.'), std::string::npos) << args[0];  // no decimal point anywhere
    }
    const Result json = run({"analyze", mirage, "--decimal-comma", "--format", "json"});
    EXPECT_EQ(json.code, 2);
    EXPECT_TRUE(starts_with(json.err, "phugoid: error: --decimal-comma: applies to CSV only")) << json.err;
}

// The fields of a decimal-comma CSV line, split at ';' outside quotes, as written (quotes kept).
std::vector<std::string> semicolon_fields(const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        if (c == ';' && !quoted)
            out.emplace_back();
        else
            out.back() += c;
    }
    return out;
}

TEST(CliMessages, DecimalCommaFieldsAreQuotedForAPtBrSpreadsheet) {
    // LibreOffice in pt-BR imports with ',', ';' and tab as separators: a bare 0,015 would be two
    // cells, so every field that holds a comma is quoted, and a whole number is not.
    const std::string mirage = config("mirage-iii.yaml");
    const Result analyze = run({"analyze", mirage, "--decimal-comma"});
    EXPECT_EQ(analyze.code, 0) << analyze.err;
    EXPECT_TRUE(starts_with(analyze.out.substr(analyze.out.find('\n') + 1),
                            "Mirage III;0;200;\"0,5877271037320436\";\"1,225000018124288\";\"-9,600284151538574e-05\";"))
        << analyze.out.substr(0, 400);
    const Result named = run({"analyze", mirage, "--decimal-comma", "--set", "name=Mirage III, clean"});
    EXPECT_TRUE(starts_with(named.out.substr(named.out.find('\n') + 1), "\"Mirage III, clean\";0;200;\"0,58"))
        << named.out.substr(0, 400);
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"analyze", mirage, "--decimal-comma"},
          std::vector<std::string>{"analyze", mirage, "--decimal-comma", "--precision", "3"},
          std::vector<std::string>{"analyze", config("airbus-linear.yaml"), "--decimal-comma", "--table", "responses"},
          std::vector<std::string>{"response", mirage, "--decimal-comma"},
          std::vector<std::string>{"step", mirage, "--dthrust", "0.1", "--decimal-comma"},
          std::vector<std::string>{"atmosphere", "--decimal-comma"},
          std::vector<std::string>{"sweep", mirage, "--vary", "condition.speed=200.5,250", "--decimal-comma"}}) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 0) << r.err;
        std::istringstream lines(r.out);
        std::size_t quoted = 0;
        for (std::string line; std::getline(lines, line);) {
            for (const std::string& f : semicolon_fields(line)) {
                if (f.find(',') == std::string::npos) {
                    EXPECT_EQ(f.find('"'), std::string::npos) << args[0] << ": " << line;
                    continue;
                }
                ++quoted;
                EXPECT_TRUE(f.size() > 2 && f.front() == '"' && f.back() == '"') << args[0] << ": " << f << " in " << line;
            }
        }
        EXPECT_GT(quoted, 3u) << args[0] << ": " << r.out.substr(0, 200);
    }
}

TEST(CliMessages, OptionsThatWouldDoNothingAreAppliedOrRejected) {
    const std::string mirage = config("mirage-iii.yaml");
    const Result table = run({"analyze", mirage, "--precision", "3"}, true);
    EXPECT_EQ(table.code, 2);
    EXPECT_TRUE(starts_with(table.err, "phugoid: error: --precision: applies to CSV only")) << table.err;
    const Result json = run({"response", mirage, "--precision", "3", "--format", "json"});
    EXPECT_EQ(json.code, 2);
    EXPECT_TRUE(starts_with(json.err, "phugoid: error: --precision: applies to CSV only")) << json.err;
    const Result responses = run({"analyze", config("airbus-linear.yaml"), "--table", "responses"}, true);
    EXPECT_EQ(responses.code, 0) << responses.err;
    EXPECT_NE(responses.out.find("psi_cos_deg"), std::string::npos) << responses.out;
    EXPECT_EQ(responses.out.find("Characteristic"), std::string::npos) << responses.out;
    const Result responses_json = run({"analyze", mirage, "--table", "responses", "--format", "json"});
    EXPECT_EQ(responses_json.code, 2);
    EXPECT_TRUE(starts_with(responses_json.err, "phugoid: error: --table: applies to CSV and the table only"))
        << responses_json.err;
    // atmosphere's table honours --precision: 216.65 K to 3 digits is 217.
    const Result atm = run({"atmosphere", "--from", "11 km", "--to", "11 km", "--precision", "3"}, true);
    EXPECT_EQ(atm.code, 0) << atm.err;
    EXPECT_NE(atm.out.find("217"), std::string::npos) << atm.out;
    EXPECT_EQ(atm.out.find("216.65"), std::string::npos) << atm.out;
}

TEST(CliMessages, ApproximationErrorIsNeverMinusZero) {
    // Constant density: a ≈ (A3/A2 − A1)/2 is exact up to rounding, a relative error of about -1e-16.
    const Result r = run({"analyze", config("mirage-iii-constant-density.yaml"), "--format", "table"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out.find("-0.000 %"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("+0.000 %"), std::string::npos) << r.out;
}

TEST(CliMessages, ZeroPerturbationComponentHasNoPhase) {
    // A zero perturbation: K = 0 for every variable, so no phase: null in JSON, empty in CSV.
    const std::vector<std::string> base{"analyze", config("mirage-iii.yaml"), "--set", "perturbations=[{dV: 0 m/s}]"};
    std::vector<std::string> json_args = base, csv_args = base;
    json_args.insert(json_args.end(), {"--format", "json"});
    csv_args.insert(csv_args.end(), {"--format", "csv", "--table", "responses"});
    const Result json = run(json_args);
    ASSERT_EQ(json.code, 0) << json.err;
    EXPECT_NE(json.out.find("\"psi_deg\": null"), std::string::npos) << json.out;
    EXPECT_NE(json.out.find("\"psi_cos_deg\": null"), std::string::npos) << json.out;
    EXPECT_EQ(json.out.find("\"psi_cos_deg\": 180"), std::string::npos) << json.out;
    const Result csv = run(csv_args);
    ASSERT_EQ(csv.code, 0) << csv.err;
    // name,perturbation,variable,A,B,C,K,psi_deg,psi_cos_deg: the last two fields empty.
    EXPECT_NE(csv.out.find(",0,0,0,0,,\n"), std::string::npos) << csv.out;
}

}  // namespace
