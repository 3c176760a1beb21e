// The located YAML tree: exact file:line:col of malformed YAML, duplicate keys, document markers,
// empty files, and the guards against invalid UTF-8 and deep nesting.
#include <gtest/gtest.h>

#include <string>

#include "case_text.hpp"

namespace {

using namespace case_text;

TEST(CaseLoaderErrors, DuplicateKey) {
    EXPECT_EQ(ErrorOf(kMirage + "  mass: 8000 kg\n" + kCondition),
              "mirage.yaml:10:3: aircraft.mass: duplicate key (first given at line 3, column 3)");
}

TEST(CaseLoaderErrors, MalformedYamlPointsAtTheMark) {
    EXPECT_EQ(ErrorOf("aircraft:\n  mass: 1\n    wing_area: 2\n"),
              "mirage.yaml:3:5: `wing_area` is indented by 4 spaces but `mass` above it by 2: keys of one mapping must line up, "
              "and a nested one must follow a `key:` line");
    EXPECT_EQ(ErrorOf(kMirage + "perturbations: [{dV: 2 m/s}\n"),
              "mirage.yaml:10:16: this '[' is never closed: a list written in brackets needs its ']'");
    EXPECT_EQ(ErrorOf("aircraft:\n  mass: 1\n\tk: 2\n"),
              "mirage.yaml:3:1: tab used for indentation; YAML needs spaces");
}

TEST(CaseLoaderErrors, DeepNestingIsAnInputError) {
    const std::string deep = "perturbations: " + std::string(5000, '[') + std::string(5000, ']') + "\n";
    EXPECT_NE(ErrorOf(deep).find("mirage.yaml:1:"), std::string::npos);
    EXPECT_NE(ErrorOf(deep).find(": malformed YAML: nested too deeply"), std::string::npos);
}

TEST(CaseLoaderErrors, EmptyFiles) {
    const std::string message =
        "the file is empty: expected a mapping with `aircraft` and `condition`, or `linear_model`";
    EXPECT_EQ(ErrorOf(""), "mirage.yaml:1:1: " + message);
    EXPECT_EQ(ErrorOf("# only\n# comments\n"), "mirage.yaml:1:1: " + message);
    EXPECT_EQ(ErrorOf({"air.yaml", "empty.yaml"}, {kMirage, "\n"}), "empty.yaml:1:1: " + message);
    EXPECT_EQ(ErrorOf("---\n...\n---\n"), "mirage.yaml:1:1: " + message);
    // An explicit null document is not empty: it says what it holds.
    EXPECT_EQ(ErrorOf("~\n"), "mirage.yaml:1:1: expected a mapping with `aircraft` and `condition`, or `linear_model`, "
                               "got \"~\"");
}

// Guards against yaml-cpp 0.7's LoadAll looping forever (and allocating without bound) on a stray
// leading comma; found by the fuzzer.
TEST(CaseLoaderErrors, StrayCommaIsAnErrorNotAHang) {
    EXPECT_EQ(ErrorOf(",  A:"), "mirage.yaml:1:1: expected a mapping with `aircraft` and `condition`, or `linear_model`, "
                                "got \",  A:\"");
}

TEST(CaseLoader, DocumentsOfOneFileMergeWithTheirOwnLineNumbers) {
    EXPECT_EQ(ErrorOf("name: x\n---\n# second document\nfoo: 1\n"),
              "mirage.yaml:4:1: foo: unknown key (valid keys: name, aircraft, condition, perturbations, linear_model, stability_derivatives)");
    EXPECT_EQ(ErrorOf("name: x\n...\n--- {bar: 2}\n"),
              "mirage.yaml:3:6: bar: unknown key (valid keys: name, aircraft, condition, perturbations, linear_model, stability_derivatives)");
}

// Names are echoed in JSON and on terminals, so a case file must be UTF-8; found by the fuzzer.
TEST(CaseLoaderErrors, InvalidUtf8IsAnError) {
    EXPECT_EQ(ErrorOf("name: Mirage \x8D\n"), "mirage.yaml:1:14: invalid UTF-8 byte 0x8D: case files must be UTF-8 text");
    EXPECT_EQ(ErrorOf("name: x\n# \xC0\xAF overlong\n"),
              "mirage.yaml:2:3: invalid UTF-8 byte 0xC0: case files must be UTF-8 text");
    EXPECT_EQ(ErrorOf("name: \xED\xA0\x80\n"), "mirage.yaml:1:7: invalid UTF-8 byte 0xED: case files must be UTF-8 text");
}

TEST(CaseLoaderErrors, TopLevelMustBeAMapping) {
    EXPECT_EQ(ErrorOf("# a list\n- aircraft\n- condition\n"),
              "mirage.yaml:2:1: expected a mapping with `aircraft` and `condition`, or `linear_model`, got a list");
    EXPECT_EQ(
        ErrorOf("just words"),
        "mirage.yaml:1:1: expected a mapping with `aircraft` and `condition`, or `linear_model`, got \"just words\"");
}

}  // namespace
