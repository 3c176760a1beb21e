// Reading case files: names from the first file's stem, files read from disk (paths as given, read
// errors), the InputError format, and the bad-input corpus.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "case_text.hpp"
#include "test_support.hpp"

namespace {

using namespace case_text;

TEST(CaseLoader, NameDefaultsToTheFirstFileStem) {
    const std::string unnamed = Replace(kMirage, "name: Mirage III\n", "");
    EXPECT_EQ(load_case_from_strings({"cases/mirage-iii.yaml"}, {unnamed + kCondition}).name, "mirage-iii");
    EXPECT_EQ(load_case_from_strings({"<stdin>"}, {unnamed + kCondition}).name, "stdin");
    EXPECT_EQ(load_case_from_strings({"a/air.yaml", "b/trim.yaml"}, {unnamed, kCondition}).name, "air");
}

TEST(InputErrorFormat, OmitsWhatIsUnknown) {
    using phugoid::io::Location;
    EXPECT_STREQ(InputError(Location{"a.yaml", 4, 14}, "aircraft.mass", "bad").what(),
                 "a.yaml:4:14: aircraft.mass: bad");
    EXPECT_STREQ(InputError(Location{"a.yaml", 0, 0}, "aircraft.mass", "bad").what(), "a.yaml: aircraft.mass: bad");
    EXPECT_STREQ(InputError(Location{"a.yaml", 2, 1}, "", "bad").what(), "a.yaml:2:1: bad");
    const InputError e(Location{"--set", 1, 5}, "k", "m");
    EXPECT_EQ(e.where().column, 5);
    EXPECT_EQ(e.key_path(), "k");
    EXPECT_EQ(e.message(), "m");
}

// ---- Files ----

class CaseLoaderFiles : public testing::Test {
protected:
    // The test's own (one directory for the fixture was removed by a test's TearDown under
    // another running in parallel: a CI run failed so).
    std::filesystem::path dir_ = phugoid::test::test_scratch_dir();
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string Write(const std::string& name, const std::string& text) {
        const auto path = dir_ / name;
        std::ofstream(path, std::ios::binary) << text;
        return path.string();
    }
};

TEST_F(CaseLoaderFiles, LoadsAndMergesFiles) {
    const std::string air = Write("mirage-iii.yaml", Replace(kMirage, "name: Mirage III\n", ""));
    const std::string trim = Write("trim.yaml", kCondition);
    const Case c = load_case({{air}, {trim}}, {{"condition.speed=250 kt"}});
    EXPECT_EQ(c.name, "mirage-iii");
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 250.0 * 1852.0 / 3600.0);
}

TEST_F(CaseLoaderFiles, ErrorNamesThePathAsGiven) {
    const std::string path = Write("bad.yaml", Replace(kMirage + kCondition, "7400 kg", "-1 kg"));
    try {
        load_case({{path}}, {});
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, path);
        EXPECT_EQ(e.where().line, 3);
        EXPECT_EQ(e.key_path(), "aircraft.mass");
    }
}

TEST_F(CaseLoaderFiles, MissingFileOrDirectoryIsAnIoError) {
    const std::string missing = (dir_ / "does-not-exist.yaml").string();
    try {
        load_case({{missing}}, {});
        FAIL() << "no error";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot read " + missing + ": No such file or directory");
    }
    try {
        load_case({{dir_.string()}}, {});
        FAIL() << "no error";
    } catch (const IoError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot read " + dir_.string() + ": it is a directory");
    }
}

// Guards against a corpus file that loads, or that fails with something other than an InputError.
TEST(BadInputCorpus, EveryFileIsAnInputError) {
    const auto dir = std::filesystem::path(PHUGOID_SOURCE_DIR) / "tests" / "bad-input";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (entry.path().extension() != ".yaml") continue;
        ++count;
        EXPECT_THROW(load_case({{entry.path().string()}}, {}), InputError) << entry.path();
    }
    EXPECT_GE(count, 20);
}


}  // namespace
