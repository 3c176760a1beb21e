// Every file of the fuzzing corpus, of the crashes the fuzzer found, and of the bad-input corpus
// goes through the fuzz harness in the ordinary test build (and so under the sanitizers in CI).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/harness.hpp"

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_in(const std::string& dir) {
    std::vector<fs::path> files;
    const fs::path root = fs::path(PHUGOID_SOURCE_DIR) / dir;
    if (!fs::exists(root)) return files;
    for (const auto& e : fs::directory_iterator(root))
        if (e.is_regular_file()) files.push_back(e.path());
    return files;
}

void run_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    phugoid::fuzz::run_one_input(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

TEST(FuzzRegressions, EveryCorpusFileLoadsOrFailsCleanly) {
    std::size_t count = 0;
    for (const char* dir : {"tests/fuzz/corpus", "tests/fuzz/regressions", "tests/bad-input", "configs", "tests/import"}) {
        for (const fs::path& p : files_in(dir)) {
            SCOPED_TRACE(p.string());
            run_file(p);
            ++count;
        }
    }
    EXPECT_GT(count, 50u);  // the corpus is there and was read
}

}  // namespace
