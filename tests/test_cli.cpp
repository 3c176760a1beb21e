// The command layer in-process: exit codes, where output goes, and atomic --output.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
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
        {{"analyze", mirage, "--format", "xml"}, "--format: expected table, csv, tsv or json, got \"xml\""},
        {{"analyze"}, "analyze: no case file given"},
        {{"step", mirage, "--perturbation", "abc"},
         "--perturbation: expected a whole number >= 0 (0 starts from trim; the case's perturbations count from 1), "
         "got \"abc\""},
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

// Guards against a command added to CLI11 but not dispatched (it exited 2 with no message): every
// command of the table is listed by --help, has its own help, and runs through the real entry point.
TEST(CliCommands, EveryCommandOfTheTableIsListedAndRuns) {
    const std::vector<std::string> names = phugoid::cli::command_names();
    ASSERT_EQ(names.size(), 13u);
    const Result top = run({"--help"});
    std::istringstream listed(top.out.substr(top.out.find("Subcommands:")));
    std::vector<std::string> subcommands;
    for (std::string line; std::getline(listed, line);)
        if (line.starts_with("  ") && line[2] != ' ') subcommands.push_back(line.substr(2, line.find(' ', 2) - 2));
    EXPECT_EQ(subcommands, names);

    const std::string mirage = config("mirage-iii.yaml");
    const std::map<std::string, std::vector<std::string>> arguments{
        {"analyze", {mirage, "--format", "csv"}},
        {"atmosphere", {"--to", "2000 m", "--format", "csv"}},
        {"response", {mirage, "--t-end", "10", "--format", "csv"}},
        {"step", {mirage, "--dthrust", "0.1", "--t-end", "10", "--format", "csv"}},
        {"sweep", {mirage, "--vary", "condition.speed=200,250", "--threads", "1", "--format", "csv"}},
        {"columns", {"--format", "csv"}},
        {"keys", {"--names"}},
        {"units", {"--format", "csv"}},
        {"init", {}},
        {"identify", {config("lab-airplane-flight.yaml"), "--format", "csv"}},
        {"simulate-flight-test", {config("lab-airplane.yaml")}},
        {"import", {"avl", std::string(PHUGOID_SOURCE_DIR) + "/tests/import/pelican.st", "--run",
                    std::string(PHUGOID_SOURCE_DIR) + "/tests/import/pelican.run", "--mass",
                    std::string(PHUGOID_SOURCE_DIR) + "/tests/import/pelican.mass"}},
        {"export", {"json", mirage}},
    };
    for (const std::string& name : names) {
        const Result help = run({name, "--help"});
        EXPECT_EQ(help.code, 0) << name;
        EXPECT_NE(help.out.find("Usage: phugoid " + name), std::string::npos) << help.out.substr(0, 200);
        const auto args = arguments.find(name);
        ASSERT_NE(args, arguments.end()) << "no arguments to run " << name << " with: add them here";
        std::vector<std::string> line{name};
        line.insert(line.end(), args->second.begin(), args->second.end());
        const Result r = run(line);
        EXPECT_EQ(r.code, 0) << name << ": " << r.err;
        EXPECT_FALSE(r.out.empty()) << name;
    }
    EXPECT_TRUE(run({"columns", "--format", "csv"}).out.starts_with("name,unit,meaning"));
    EXPECT_TRUE(run({"atmosphere", "--to", "2000 m", "--format", "csv"}).out.starts_with("altitude_m,"));
}

// Guards against the extras read back from CLI11's message: it lists them last first and
// joined by spaces, so "foo bar" was reported as "bar", and an argument with a space was cut.
TEST(CliMessages, AnUnexpectedArgumentIsTheFirstOneWhole) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"atmosphere", "foo", "bar"}, "atmosphere: unexpected argument \"foo\"\n"},
        {{"atmosphere", "foo bar"}, "atmosphere: unexpected argument \"foo bar\"\n"},
        {{"columns", "--bad1", "--bad2"}, "phugoid columns: unknown option \"--bad1\"\n"},
        {{"columns", "extra", "--formt", "csv"},
         "phugoid columns: unknown option \"--formt\"; did you mean \"--format\"?\n"},
    };
    for (const auto& [args, message] : cases) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 2);
        EXPECT_TRUE(starts_with(r.err, "phugoid: error: " + message)) << r.err;
    }
}

// A value missing at the end of the line, named by the option's long name, also after "=" and for
// a short name or an option of phugoid itself (--lang).
TEST(CliMessages, AValueMissingAtTheEndNamesTheOption) {
    const std::string mirage = config("mirage-iii.yaml");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"analyze", mirage, "--format="}, "--format: a value is missing\n"},
        {{"analyze", mirage, "-o"}, "--output: a value is missing\n"},
        {{"analyze", mirage, "--set"}, "--set: a value is missing\n"},
        {{"response", mirage, "--t-end"}, "--t-end: a value is missing\n"},
        {{"analyze", mirage, "--lang"}, "--lang: a value is missing\n"},
    };
    for (const auto& [args, message] : cases) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 2);
        EXPECT_EQ(r.err, "phugoid: error: " + message + "Run 'phugoid " + args.front() + " --help' for its options.\n")
            << r.err;
    }
}

// Guards against CLI11's own words for a refused value ("Value 0 not in range 0.000000 to
// 17976931348623157...", "Could not convert") on any option that takes a number: each says
// what it expects and what it got. The options whose text phugoid reads (quantities with units,
// --shard) are here too.
TEST(CliMessages, EveryNumericOptionSaysWhatItExpects) {
    const std::string mirage = config("mirage-iii.yaml");
    const std::vector<std::string> sweep{"sweep", mirage, "--vary", "condition.speed=100:200:50"};
    const auto with = [](std::vector<std::string> args, std::initializer_list<std::string> more) {
        args.insert(args.end(), more);
        return args;
    };
    const std::string digits = "expected a whole number from 1 to 17 (significant digits), got ";
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"analyze", mirage, "--precision", "0"}, "--precision: " + digits + "\"0\""},
        {{"atmosphere", "--precision", "18"}, "--precision: " + digits + "\"18\""},
        {{"response", mirage, "--precision", "2.5"}, "--precision: " + digits + "\"2.5\""},
        {{"step", mirage, "--dthrust", "0.1", "--precision", "x"}, "--precision: " + digits + "\"x\""},
        {with(sweep, {"--precision=-1"}), "--precision: " + digits + "\"-1\""},
        {with(sweep, {"--threads", "0"}), "--threads: expected a whole number from 1 to 1024, got \"0\""},
        {with(sweep, {"--threads", "4x"}), "--threads: expected a whole number from 1 to 1024, got \"4x\""},
        {with(sweep, {"--threads", "99999999999999999999"}),
         "--threads: expected a whole number from 1 to 1024, got \"99999999999999999999\""},
        {{"response", mirage, "--perturbation", "0"},
         "--perturbation: expected a whole number >= 1 (the case's perturbations count from 1), got \"0\""},
        {{"response", mirage, "--perturbation", "x"},
         "--perturbation: expected a whole number >= 1 (the case's perturbations count from 1), got \"x\""},
        {{"response", mirage, "--perturbation", "5"}, "--perturbation: expected 1 to 1 (the case has 1 perturbation), got 5"},
        {{"step", mirage, "--dthrust", "0.1", "--perturbation=-1"},
         "--perturbation: expected a whole number >= 0 (0 starts from trim; the case's perturbations count from 1), "
         "got \"-1\""},
        {{"response", mirage, "--tolerance", "1"}, "--tolerance: expected a number from 1e-14 to 0.001, got \"1\""},
        {{"step", mirage, "--dthrust", "0.1", "--tolerance", "nan"},
         "--tolerance: expected a number from 1e-14 to 0.001, got \"nan\""},
        {{"atmosphere", "--from", "x"}, "--from: expected a length such as \"12000 m\", got \"x\""},
        {{"atmosphere", "--to", "90 km"},
         "--to: expected an altitude from -5000 m to 84852 m geopotential (the ISA's range, 86 km geometric), got "
         "\"90 km\""},
        {{"atmosphere", "--step", "0"}, "--step: expected a length > 0 such as \"1000 m\", got \"0\""},
        {{"atmosphere", "--step", "0.001 m"},
         "--step: expected at most a million altitudes from --from to --to, got 2e+07 with --step \"0.001 m\""},
        {{"atmosphere", "--from", "1 km", "--to", "0 m"}, "--to: expected an altitude at or above --from \"1 km\", got \"0 m\""},
        {{"atmosphere", "--isa-offset", "x"}, "--isa-offset: expected a temperature difference such as \"15 K\", got \"x\""},
        {{"atmosphere", "--isa-offset", "200 K"}, "--isa-offset: expected a temperature difference within ±150 K, got \"200 K\""},
        {{"response", mirage, "--t-end", "x"}, "--t-end: expected a time such as \"20 min\", got \"x\""},
        {{"response", mirage, "--dt", "0"}, "--dt: expected a time > 0 such as \"20 min\" or 0.5, got \"0\""},
        {{"step", mirage, "--dalpha", "x"}, "--dalpha: expected an angle such as \"2 deg\", got \"x\""},
        {{"step", mirage, "--dthrust", "x"}, "--dthrust: expected a number, got \"x\""},
        {{"step", mirage, "--dthrust", "20"}, "--dthrust: expected dF/F_e above -1 (no negative thrust) and at most 10, got \"20\""},
        {{"step", config("airbus.yaml"), "--model", "full", "--delevator", "x"},
         "--delevator: expected an angle such as \"2 deg\", got \"x\""},
        {with(sweep, {"--shard", "x"}), "--shard:1:1: no '/' between K and N, got \"x\""},
    };
    for (const auto& [args, message] : cases) {
        const Result r = run(args);
        EXPECT_EQ(r.code, 2) << message;
        EXPECT_TRUE(starts_with(r.err, "phugoid: error: " + message)) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

// Guards against a numeric option added without a check of cli/option_checks: every option that
// `phugoid COMMAND --help` lists with a number type (INT, UINT, FLOAT) refuses "x" in its own words.
TEST(CliMessages, EveryNumericOptionOfEveryCommandIsChecked) {
    const std::string mirage = config("mirage-iii.yaml");
    const Result top = run({"--help"});
    std::istringstream commands(top.out.substr(top.out.find("Subcommands:")));
    int checked = 0;
    for (std::string line; std::getline(commands, line);) {
        if (!line.starts_with("  ") || line[2] == ' ') continue;
        const std::string command = line.substr(2, line.find(' ', 2) - 2);
        std::istringstream help(run({command, "--help"}).out);
        for (std::string option; std::getline(help, option);) {
            std::istringstream words(option);
            std::string name, type;
            words >> name >> type;
            if (!name.starts_with("--") || !(type.starts_with("INT") || type.starts_with("UINT") || type.starts_with("FLOAT")))
                continue;
            std::vector<std::string> args{command, mirage};
            if (command == "sweep") args.insert(args.end(), {"--vary", "condition.speed=100:200:50"});
            if (command == "atmosphere") args.pop_back();
            args.insert(args.end(), {name, "x"});
            const Result r = run(args);
            EXPECT_EQ(r.code, 2) << command << " " << name;
            EXPECT_TRUE(starts_with(r.err, "phugoid: error: " + name + ": expected ")) << r.err;
            EXPECT_NE(r.err.find(", got \"x\""), std::string::npos) << r.err;
            ++checked;
        }
    }
    EXPECT_EQ(checked, 13);  // the --precision of 6 commands, --perturbation and --tolerance of 2, --threads, import's --run-case and --mach
}

// Guards against `--format CSV` refused while `--output o.CSV` is CSV: a name chosen from a list is
// read in any case, and a misspelt one gets the nearest suggested.
TEST(CliMessages, ChoicesAreReadInAnyCase) {
    const std::string mirage = config("mirage-iii.yaml");
    const Result csv = run({"analyze", mirage, "--format", "CSV"}, true);
    EXPECT_EQ(csv.code, 0) << csv.err;
    EXPECT_TRUE(starts_with(csv.out, "name,altitude_m,speed_mps,")) << csv.out.substr(0, 80);
    EXPECT_EQ(csv.out, run({"analyze", mirage, "--format", "csv"}, true).out);
    const Result responses = run({"analyze", config("airbus-linear.yaml"), "--table", "Responses", "--format", "Table"});
    EXPECT_EQ(responses.code, 0) << responses.err;
    EXPECT_NE(responses.out.find("psi_cos_deg"), std::string::npos) << responses.out;
    const Result full = run({"response", config("airbus.yaml"), "--model", "FULL", "--format", "JSON"});
    EXPECT_EQ(full.code, 0) << full.err;
    EXPECT_NE(full.out.find("\"dalpha_rad\""), std::string::npos) << full.out.substr(0, 400);
    const Result portuguese = run({"--lang", "PT_br", "analyze", mirage}, true);
    EXPECT_EQ(portuguese.code, 0) << portuguese.err;
    EXPECT_NE(portuguese.out.find("Raízes (estáveis)"), std::string::npos) << portuguese.out;
    const Result typo = run({"analyze", mirage, "--format", "jsno"});
    EXPECT_EQ(typo.code, 2);
    EXPECT_TRUE(starts_with(typo.err, "phugoid: error: --format: expected table, csv, tsv or json, got \"jsno\"; "
                                      "did you mean \"json\"?\n"))
        << typo.err;
    const Result model = run({"step", mirage, "--dthrust", "0.1", "--model", "point"});
    EXPECT_TRUE(starts_with(model.err, "phugoid: error: --model: expected cg, full, etkin or dimensional, got \"point\"")) << model.err;
}

// Guards against "swep" suggesting "step": both are one edit away, but "sweep" has every letter typed.
TEST(CliMessages, MisspeltCommandSuggestsTheOneWithTheLettersTyped) {
    const Result r = run({"swep", config("mirage-iii.yaml")});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(starts_with(r.err, "phugoid: error: unknown command \"swep\"; did you mean \"sweep\"?\n")) << r.err;
    const Result stpe = run({"stpe"});
    EXPECT_TRUE(starts_with(stpe.err, "phugoid: error: unknown command \"stpe\"; did you mean \"step\"?\n")) << stpe.err;
}

// Guards against "expected a number" for a flag given a value it cannot take.
TEST(CliMessages, FlagGivenAValue) {
    const Result r = run({"response", config("mirage-iii.yaml"), "--nonlinear=maybe"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(starts_with(r.err, "phugoid: error: --nonlinear: a flag takes no value (or true or false), got \"maybe\"\n"))
        << r.err;
    EXPECT_EQ(run({"response", config("mirage-iii.yaml"), "--nonlinear=true", "--format", "csv"}).code, 0);
}

TEST(CliMessages, OutputExtensionDecidesInAnyCaseAndOtherFilesGetCsv) {
    const fs::path dir = empty_test_scratch_dir();
    const std::vector<std::pair<std::string, std::string>> files{
        {"o.dat", "name,altitude_m,"}, {"o.tsv", "name\taltitude_m\t"}, {"o", "name,altitude_m,"},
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
            EXPECT_NE(r.err.find(", or o.tsv (tab-separated)"), std::string::npos) << r.err;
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
    const Result json = run({"response", mirage, "--precision", "3", "--format", "json"});
    EXPECT_EQ(json.code, 2);
    EXPECT_TRUE(starts_with(json.err, "phugoid: error: --precision: applies to CSV, TSV and tables only")) << json.err;
    const Result responses = run({"analyze", config("airbus-linear.yaml"), "--table", "responses"}, true);
    EXPECT_EQ(responses.code, 0) << responses.err;
    EXPECT_NE(responses.out.find("psi_cos_deg"), std::string::npos) << responses.out;
    EXPECT_EQ(responses.out.find("Characteristic"), std::string::npos) << responses.out;
    const Result responses_json = run({"analyze", mirage, "--table", "responses", "--format", "json"});
    EXPECT_EQ(responses_json.code, 2);
    EXPECT_TRUE(starts_with(responses_json.err, "phugoid: error: --table: applies to CSV, TSV and the table only"))
        << responses_json.err;
    // atmosphere's table honours --precision: 216.65 K to 3 digits is 217.
    const Result atm = run({"atmosphere", "--from", "11 km", "--to", "11 km", "--precision", "3"}, true);
    EXPECT_EQ(atm.code, 0) << atm.err;
    EXPECT_NE(atm.out.find("217"), std::string::npos) << atm.out;
    EXPECT_EQ(atm.out.find("216.65"), std::string::npos) << atm.out;
}

TEST(CliMessages, AnalyzeColumnsPicksAndOrdersTheSummaryColumns) {
    const std::string mirage = config("mirage-iii.yaml");
    const Result csv = run({"analyze", mirage, "--columns", "period_s,name,s1", "--format", "csv"});
    EXPECT_EQ(csv.code, 0) << csv.err;
    EXPECT_EQ(csv.out, "period_s,name,s1\n84.16421479888317,Mirage III,-0.0035082657650635555\n");
    // --columns a,b and --columns a --columns b alike; --precision and --decimal-comma apply.
    const Result short_csv = run({"analyze", mirage, "--columns", "period_s", "--columns", "s1", "--precision", "3",
                                  "--decimal-comma"});
    EXPECT_EQ(short_csv.out, "period_s;s1\n\"84,2\";\"-0,00351\"\n");
    // With a table, that table alone instead of the report, as sweep's.
    const Result table = run({"analyze", mirage, "--columns", "name,period_s,s1"}, true);
    EXPECT_EQ(table.code, 0) << table.err;
    EXPECT_EQ(table.out, "  name        period_s           s1\n  Mirage III   84.1642  -0.00350827\n");
    // The full-model columns for a case with pitch data.
    const Result full = run({"analyze", config("boeing-747-approach.yaml"), "--columns", "period_full_s,period_s",
                             "--format", "csv"});
    EXPECT_EQ(full.code, 0) << full.err;
    EXPECT_EQ(full.out, "period_full_s,period_s\n45.000107709756676,37.92078788432819\n");

    const Result typo = run({"analyze", mirage, "--columns", "name,perod_s", "--format", "csv"});
    EXPECT_EQ(typo.code, 2);
    EXPECT_TRUE(starts_with(typo.err, "phugoid: error: --columns: unknown column \"perod_s\"; did you mean \"period_s\"? "
                                      "(columns: name,altitude_m,"))
        << typo.err;
    EXPECT_TRUE(typo.out.empty()) << typo.out;
    const Result cg = run({"analyze", mirage, "--columns", "name,period_full_s", "--format", "csv"});
    EXPECT_EQ(cg.code, 2);
    EXPECT_TRUE(starts_with(cg.err, "phugoid: error: --columns: \"period_full_s\" is a full-model column: the case "
                                    "has no pitch data"))
        << cg.err;
    const Result json = run({"analyze", mirage, "--columns", "name", "--format", "json"});
    EXPECT_EQ(json.code, 2);
    EXPECT_TRUE(starts_with(json.err, "phugoid: error: --columns: applies to ")) << json.err;
    const Result responses = run({"analyze", mirage, "--columns", "name", "--table", "responses", "--format", "csv"});
    EXPECT_EQ(responses.code, 2);
    EXPECT_TRUE(starts_with(responses.err, "phugoid: error: --columns: ")) << responses.err;
    EXPECT_NE(responses.err.find("--table responses"), std::string::npos) << responses.err;
}

// The first line of `text` that holds `needle` (empty if none).
std::string line_with(const std::string& text, const std::string& needle) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);)
        if (line.find(needle) != std::string::npos) return line;
    return {};
}

bool ends_with(const std::string& s, const std::string& suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

TEST(CliMessages, PrecisionAppliesToEveryCommandsTable) {
    const std::string mirage = config("mirage-iii.yaml");
    // The report's numbers to 3 significant digits: T = 84.1642 s, s1 = -0.00350827 1/s.
    const Result analyze = run({"analyze", mirage, "--precision", "3"}, true);
    EXPECT_EQ(analyze.code, 0) << analyze.err;
    EXPECT_TRUE(ends_with(line_with(analyze.out, "period T = 2π/b"), " 84.2  s")) << analyze.out;
    EXPECT_TRUE(ends_with(line_with(analyze.out, "aperiodic root s1"), " -0.00351  1/s")) << analyze.out;
    EXPECT_EQ(analyze.out.find("84.1642"), std::string::npos) << analyze.out;
    const Result six = run({"analyze", mirage}, true);
    EXPECT_TRUE(ends_with(line_with(six.out, "period T = 2π/b"), " 84.1642  s")) << six.out;
    // The full model's report (the short period's natural frequency, 0.909418 rad/s) and the
    // responses table (the Airbus's A and B of V_hat, 0.00198736 and 0.00801264) too.
    const Result full = run({"analyze", config("boeing-747-approach.yaml"), "--precision", "3"}, true);
    EXPECT_EQ(full.code, 0) << full.err;
    EXPECT_EQ(full.out.find("0.909418"), std::string::npos) << full.out;
    EXPECT_NE(line_with(full.out, "short period").find(" 0.909 "), std::string::npos) << full.out;
    const Result responses = run({"analyze", config("airbus-linear.yaml"), "--table", "responses", "--precision", "2"}, true);
    EXPECT_EQ(responses.code, 0) << responses.err;
    const std::string v_hat = line_with(responses.out, "V_hat");
    EXPECT_NE(v_hat.find(" 0.002 "), std::string::npos) << responses.out;
    EXPECT_NE(v_hat.find(" 0.008 "), std::string::npos) << responses.out;
    EXPECT_EQ(v_hat.find("0.00198736"), std::string::npos) << responses.out;
    // response: the peak of ΔH, 54.0868 m; step: the new equilibrium's ΔH, 1041.64 m.
    const Result response = run({"response", mirage, "--precision", "3", "--format", "table"});
    EXPECT_EQ(response.code, 0) << response.err;
    EXPECT_NE(line_with(response.out, "ΔH [m]").find(" 54.1 "), std::string::npos) << response.out;
    EXPECT_EQ(response.out.find("54.0868"), std::string::npos) << response.out;
    const Result step = run({"step", mirage, "--dthrust", "0.1", "--precision", "3", "--format", "table"});
    EXPECT_EQ(step.code, 0) << step.err;
    EXPECT_NE(line_with(step.out, "ΔH [m]").find(" 1.04e+03 "), std::string::npos) << step.out;
    EXPECT_EQ(step.out.find("1041.64"), std::string::npos) << step.out;
    // JSON's numbers are always exact.
    const Result json = run({"step", mirage, "--dthrust", "0.1", "--precision", "3", "--format", "json"});
    EXPECT_EQ(json.code, 2);
    EXPECT_TRUE(starts_with(json.err, "phugoid: error: --precision: ")) << json.err;
    EXPECT_NE(json.err.find("JSON numbers always read back to the exact doubles"), std::string::npos) << json.err;
}

TEST(CliMessages, TsvByFormatOrByExtension) {
    // Tab-separated, '.' for decimals, fields as they are: no number or name has a tab.
    const fs::path dir = empty_test_scratch_dir();
    const std::string mirage = config("mirage-iii.yaml");
    auto tabs = [](std::string text) {
        std::replace(text.begin(), text.end(), ',', '\t');
        return text;
    };
    const std::vector<std::vector<std::string>> commands = {
        {"analyze", mirage},
        {"analyze", mirage, "--precision", "4"},
        {"analyze", config("airbus-linear.yaml"), "--table", "responses"},
        {"response", mirage},
        {"step", mirage, "--dthrust", "0.1"},
        {"sweep", mirage, "--vary", "condition.speed=200,250", "--vary", "condition.altitude=0:1000:500 ft"},
        {"sweep", mirage, "--vary", "condition.speed=200,250", "--precision", "5"},
        {"atmosphere", "--to", "1000", "--step", "500"},
        {"keys"}};
    for (std::vector<std::string> args : commands) {
        std::vector<std::string> csv_args = args;
        csv_args.insert(csv_args.end(), {"--format", "csv"});
        const Result csv = run(csv_args);
        ASSERT_EQ(csv.code, 0) << args[0] << ": " << csv.err;
        args.insert(args.end(), {"--format", "tsv"});
        const Result tsv = run(args, true);
        EXPECT_EQ(tsv.code, 0) << args[0] << ": " << tsv.err;
        if (csv.out.find('"') == std::string::npos) {
            EXPECT_EQ(tsv.out, tabs(csv.out)) << args[0];
        } else {  // keys: its meanings have commas, quoted in CSV only
            EXPECT_EQ(tsv.out.find('"'), std::string::npos) << args[0];
            EXPECT_EQ(tsv.out.substr(0, tsv.out.find('\n')), "key\tkind\tsi_unit\trequired\tdefault\tmeaning");
        }
        args.resize(args.size() - 2);
        for (const char* name : {"o.tsv", "o.TSV"}) {
            args.insert(args.end(), {"--output", (dir / name).string()});
            const Result file = run(args, true);
            EXPECT_EQ(file.code, 0) << args[0] << ": " << file.err;
            EXPECT_EQ(read_file(dir / name), tsv.out) << args[0] << " " << name;
            args.resize(args.size() - 2);
        }
    }
    const Result columns = run({"columns", "--format", "tsv"});
    EXPECT_NE(columns.out.find("\nstability\t\tstable, neutral (a root with zero real part) or unstable"), std::string::npos)
        << columns.out;
    // A field with a tab, a quote or a line break is quoted as in CSV (quotes doubled).
    const Result quoted = run({"analyze", mirage, "--set", "name=The \"Mirage\"", "--format", "tsv"});
    EXPECT_TRUE(starts_with(quoted.out.substr(quoted.out.find('\n') + 1), "\"The \"\"Mirage\"\"\"\t0\t200\t0.587"))
        << quoted.out;
    const Result decimal_comma = run({"analyze", mirage, "--format", "tsv", "--decimal-comma"});
    EXPECT_EQ(decimal_comma.code, 2);
    EXPECT_TRUE(starts_with(decimal_comma.err, "phugoid: error: --decimal-comma: applies to CSV only")) << decimal_comma.err;
    // Sharded TSV concatenates to the whole, as CSV.
    const std::vector<std::string> sweep{"sweep", mirage, "--vary", "condition.speed=150:250:10", "--format", "tsv"};
    std::string joined;
    for (const char* shard : {"1/3", "2/3", "3/3"}) {
        std::vector<std::string> part = sweep;
        part.insert(part.end(), {"--shard", shard});
        joined += run(part).out;
    }
    EXPECT_EQ(joined, run(sweep).out);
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
