// The README's examples are run, and their output compared with what the README shows, so the README
// cannot drift from the binary. A block of output is checked when comment lines of the form
//     <!-- $ phugoid ARGS -->            (one or more, run in order, their outputs concatenated)
// stand right before it. ARGS are split like a shell's words ("..." and '...' quote); a trailing
// `| head -n N` keeps the first N lines. stdout and stderr are both compared, as a terminal shows
// them; the command runs as on a terminal (table output) unless ARGS choose a format. In the block,
// a line that is only "…" (indented or not) stands for any number of lines, and trailing blanks are ignored.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {

using namespace phugoid::test;
namespace fs = std::filesystem;

struct Example {
    std::size_t line = 0;               // of the first command, 1-based
    std::vector<std::string> commands;  // ARGS of each `<!-- $ phugoid ARGS -->`
    std::vector<std::string> expected;  // the block's lines
};

std::string rtrim(std::string s) {
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.pop_back();
    return s;
}

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(rtrim(l));
    while (!out.empty() && out.back().empty()) out.pop_back();
    return out;
}

std::vector<Example> examples(const std::string& readme) {
    const std::vector<std::string> lines = split_lines(readme);
    std::vector<Example> out;
    constexpr std::string_view open = "<!-- $ phugoid ", close = " -->";
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (!lines[i].starts_with(open)) continue;
        Example ex;
        ex.line = i + 1;
        while (i < lines.size() && lines[i].starts_with(open) && lines[i].ends_with(close)) {
            ex.commands.push_back(lines[i].substr(open.size(), lines[i].size() - open.size() - close.size()));
            ++i;
        }
        if (i >= lines.size() || !lines[i].starts_with("```")) {
            ADD_FAILURE() << "README.md:" << ex.line << ": a checked command must stand right before a ``` block";
            continue;
        }
        for (++i; i < lines.size() && !lines[i].starts_with("```"); ++i) ex.expected.push_back(lines[i]);
        out.push_back(std::move(ex));
    }
    return out;
}

// Shell-like words: blanks separate, "..." and '...' quote (no escapes inside '...').
std::vector<std::string> words(std::string_view s) {
    std::vector<std::string> out;
    std::string word;
    bool in_word = false;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (c == '"' || c == '\'') {
            const std::size_t end = s.find(c, i + 1);
            word.append(s.substr(i + 1, end - i - 1));
            i = end;
            in_word = true;
        } else if (c == ' ') {
            if (in_word) out.push_back(std::exchange(word, {}));
            in_word = false;
        } else {
            word.push_back(c);
            in_word = true;
        }
    }
    if (in_word) out.push_back(word);
    return out;
}

std::vector<std::string> output_of(const std::string& command) {
    std::vector<std::string> args = words(command);
    std::size_t keep = std::string::npos;
    const auto pipe = std::find(args.begin(), args.end(), "|");
    if (pipe != args.end()) {
        EXPECT_TRUE(pipe + 3 < args.end() + 1 && pipe[1] == "head" && pipe[2] == "-n") << "only `| head -n N`: " << command;
        keep = std::stoul(pipe[3]);
        args.erase(pipe, args.end());
    }
    const bool chooses_format = std::find(args.begin(), args.end(), "--format") != args.end();
    const Result r = run(args, !chooses_format);
    std::vector<std::string> out = split_lines(r.out);
    if (out.size() > keep) out.resize(keep);
    for (std::string& l : split_lines(r.err)) out.push_back(std::move(l));
    return out;
}

bool is_elision(std::string_view line) {
    const std::size_t first = line.find_first_not_of(' ');
    return first != std::string_view::npos && line.substr(first) == "…";
}

// Whether `actual` matches `expected`, where an expected "…" line matches any run of lines.
bool matches(const std::vector<std::string>& expected, std::size_t e, const std::vector<std::string>& actual,
             std::size_t a) {
    if (e == expected.size()) return a == actual.size();
    if (is_elision(expected[e])) {
        for (std::size_t k = a; k <= actual.size(); ++k)
            if (matches(expected, e + 1, actual, k)) return true;
        return false;
    }
    return a < actual.size() && expected[e] == actual[a] && matches(expected, e + 1, actual, a + 1);
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += l + '\n';
    return s;
}

class ReadmeDirectory : public ::testing::Test {
protected:
    void SetUp() override {
        previous_ = fs::current_path();
        fs::current_path(PHUGOID_SOURCE_DIR);  // the README's paths are relative to the repository
    }
    void TearDown() override { fs::current_path(previous_); }
    fs::path previous_;
};

TEST_F(ReadmeDirectory, EveryCheckedExampleShowsWhatTheBinaryPrints) {
    std::ifstream in("README.md");
    ASSERT_TRUE(in) << "cannot read README.md";
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<Example> all = examples(text.str());
    EXPECT_GE(all.size(), 8U) << "the README should check its main examples";
    for (const Example& ex : all) {
        std::vector<std::string> actual;
        for (const std::string& c : ex.commands)
            for (std::string& l : output_of(c)) actual.push_back(std::move(l));
        EXPECT_TRUE(matches(ex.expected, 0, actual, 0))
            << "README.md:" << ex.line << ": `phugoid " << ex.commands.front() << "` prints\n"
            << joined(actual) << "but the README shows\n"
            << joined(ex.expected);
    }
}

TEST(ReadmeExamples, ElisionMatchesAnyRunOfLines) {
    EXPECT_TRUE(matches({"a", "…", "d"}, 0, {"a", "b", "c", "d"}, 0));
    EXPECT_TRUE(matches({"a", "…"}, 0, {"a"}, 0));
    EXPECT_FALSE(matches({"a", "…", "d"}, 0, {"a", "b", "c"}, 0));
    EXPECT_FALSE(matches({"a", "b"}, 0, {"a", "b", "c"}, 0));
}

TEST(ReadmeExamples, WordsFollowShellQuoting) {
    EXPECT_EQ(words(R"(sweep x --vary "condition.altitude=0:40000:1000 ft" --set a='b c')"),
              (std::vector<std::string>{"sweep", "x", "--vary", "condition.altitude=0:40000:1000 ft", "--set", "a=b c"}));
}

}  // namespace
