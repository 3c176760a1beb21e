// The command layer in-process: exit codes, where output goes, and atomic --output.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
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

fs::path scratch_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("phugoid-test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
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
    const fs::path dir = scratch_dir("output");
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
    const fs::path dir = scratch_dir("failed-output");
    const fs::path file = dir / "result.csv";
    std::ofstream(file) << "previous\n";
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.mass=oops", "--output", file.string()});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(read_file(file), "previous\n");
}

TEST(Cli, EveryCommandKeepsTheOutputFilesModeAndWritesDevicesInPlace) {
    // One writer for all: response, step and atmosphere as analyze and sweep.
    const fs::path dir = scratch_dir("output-mode");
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

}  // namespace
