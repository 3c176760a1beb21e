// The located YAML tree: exact file:line:col of malformed YAML, duplicate keys, document markers,
// empty files, and the guards against invalid UTF-8 and deep nesting.
#include <gtest/gtest.h>

#include <string>

#include "case_text.hpp"
#include "io/yaml_tree.hpp"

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

// Guards against advice that repeats the mistake: a key whose ':' has no space after it, or is '=',
// was once told "write `mass:7400: kg`" and "write `CD0: = 0.015`".
TEST(CaseLoaderErrors, KeyWithoutItsColonAndSpaceGetsTheFix) {
    EXPECT_EQ(ErrorOf(Replace(kMirage, "mass: 7400 kg", "mass:7400 kg") + kCondition),
              "mirage.yaml:3:7: `mass:7400 kg` needs a space after the ':' (write `mass: 7400 kg`)");
    EXPECT_EQ(ErrorOf(Replace(kMirage, "wing_area: 36 m^2", "wing_area:36") + kCondition),
              "mirage.yaml:4:12: `wing_area:36` needs a space after the ':' (write `wing_area: 36`)");
    EXPECT_EQ(ErrorOf(Replace(kMirage, "CD0: 0.015", "CD0 = 0.015") + kCondition),
              "mirage.yaml:6:7: `CD0 = 0.015` has '=' where YAML needs ':' (write `CD0: 0.015`, a colon, not '=')");
    EXPECT_EQ(ErrorOf(Replace(kMirage, "CD0: 0.015", "CD0=0.015") + kCondition),
              "mirage.yaml:6:6: `CD0=0.015` has '=' where YAML needs ':' (write `CD0: 0.015`, a colon, not '=')");
    EXPECT_EQ(ErrorOf(Replace(kMirage, "wing_area: 36 m^2", "wing_area 36 m^2") + kCondition),
              "mirage.yaml:4:3: `wing_area 36 m^2` has no ':' after the key (write `wing_area: 36 m^2`)");
}

// Guards against "a second ': ' in a value" or "expected a list, got a mapping" for a list item
// written without the space after its '-', wherever yaml-cpp fails or not.
TEST(CaseLoaderErrors, ListItemWithoutItsSpaceGetsTheFix) {
    const std::string head = kMirage + kCondition + "perturbations:\n";  // the items from line 14
    const std::string fix = " needs a space after the '-' of a list item (write `- ";
    EXPECT_EQ(ErrorOf(head + "  -{dV: 3 m/s, dH: 10 m}\n"),
              "mirage.yaml:14:3: `-{dV: 3 m/s, dH: 10 m}`" + fix + "{dV: 3 m/s, dH: 10 m}`)");
    EXPECT_EQ(ErrorOf(head + "  - {dV: 2 m/s}\n  -{dV: 3 m/s}\n"),
              "mirage.yaml:15:3: `-{dV: 3 m/s}`" + fix + "{dV: 3 m/s}`)");
    EXPECT_EQ(ErrorOf(head + "  -{dV: 3 m/s}\n  - {dV: 2 m/s}\n"),
              "mirage.yaml:14:3: `-{dV: 3 m/s}`" + fix + "{dV: 3 m/s}`)");
    // yaml-cpp reads these as a mapping without complaint: the key "-{dV" or "-dV" tells.
    EXPECT_EQ(ErrorOf(head + "  -{dV: 3 m/s}\n"), "mirage.yaml:14:3: perturbations: `-{dV: 3 m/s}`" + fix + "{dV: 3 m/s}`)");
    EXPECT_EQ(ErrorOf(head + "  -dV: 3 m/s\n"), "mirage.yaml:14:3: perturbations: `-dV: 3 m/s`" + fix + "dV: 3 m/s`)");
    // A negative number is not a list item.
    EXPECT_EQ(ErrorOf(Replace(kMirage, "CL_alpha: 0.0384615 /deg", "CL_alpha:\n    -0.0384615 /deg") + kCondition),
              "mirage.yaml:6:5: aircraft.CL_alpha: expected a lift-curve slope such as \"0.0384615 /deg\" or "
              "\"2.20368 /rad\", got \"-0.0384615 /deg\" (must be > 0)");
}

// Guards against an unclosed quote being reported lines below it, in yaml-cpp's words, when a
// later quote of the file closes it.
TEST(CaseLoaderErrors, QuoteClosedOnALaterLineIsReportedWhereItOpens) {
    EXPECT_EQ(ErrorOf(Replace(Replace(kMirage, "name: Mirage III", "name: \"Mirage III"), "engine: subsonic_jet",
                              "engine: \"subsonic_jet\"") +
                      kCondition),
              "mirage.yaml:1:7: this '\"' is not closed on its line: the quoted value runs on to line 9, where the "
              "next '\"' closes it (close the quote on this line)");
    // yaml-cpp parses this one without complaint: k would be "0.4 alpha_max: 26 deg engine: subsonic_jet".
    EXPECT_EQ(ErrorOf(Replace(Replace(kMirage, "  k: 0.4", "  k: '0.4"), "engine: subsonic_jet", "engine: subsonic_jet'") +
                      kCondition),
              "mirage.yaml:7:6: this \"'\" is not closed on its line: the quoted value runs on to line 9, where the "
              "next \"'\" closes it (close the quote on this line)");
    // In a later document of the file, the lines count from the file's first.
    EXPECT_EQ(ErrorOf("name: x\n---\nname: \"y\nfoo: 1\"\n"),
              "mirage.yaml:3:7: this '\"' is not closed on its line: the quoted value runs on to line 4, where the "
              "next '\"' closes it (close the quote on this line)");
    // A quoted value may span lines when what it swallows reads as text, not as a key.
    EXPECT_EQ(Load(Replace(kMirage, "name: Mirage III", "name: \"Mirage III\n  at sea level\"") + kCondition).name,
              "Mirage III at sea level");
}

// Guards against yaml-cpp 0.7's LoadAll looping forever (and allocating without bound) on a stray
// leading comma; found by the fuzzer.
TEST(CaseLoaderErrors, StrayCommaIsAnErrorNotAHang) {
    EXPECT_EQ(ErrorOf(",  A:"), "mirage.yaml:1:1: expected a mapping with `aircraft` and `condition`, or `linear_model`, "
                                "got \",  A:\"");
}

TEST(CaseLoader, DocumentsOfOneFileMergeWithTheirOwnLineNumbers) {
    EXPECT_EQ(ErrorOf("name: x\n---\n# second document\nfoo: 1\n"),
              "mirage.yaml:4:1: foo: unknown key (valid keys: name, aircraft, condition, perturbations, linear_model, stability_derivatives, dimensional_derivatives, flying_qualities, flight_test, simulate)");
    EXPECT_EQ(ErrorOf("name: x\n...\n--- {bar: 2}\n"),
              "mirage.yaml:3:6: bar: unknown key (valid keys: name, aircraft, condition, perturbations, linear_model, stability_derivatives, dimensional_derivatives, flying_qualities, flight_test, simulate)");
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

namespace {

// The text and shape of a tree, without locations: what to_yaml must keep.
std::string shape(const phugoid::io::Node& n) {
    using K = phugoid::io::Node::Kind;
    switch (n.kind) {
        case K::null: return "~";
        case K::scalar: return "<" + n.text + ">";
        case K::sequence: {
            std::string s = "[";
            for (const auto& i : n.items) s += shape(i) + ",";
            return s + "]";
        }
        case K::map: {
            std::string s = "{";
            for (const auto& e : n.entries) s += e.key + ":" + shape(e.value) + ",";
            return s + "}";
        }
    }
    return "";
}

// to_yaml writes a tree that parses back to the same texts and shape, whatever a scalar holds (a
// colon, a hash, quotes, brackets, a leading dash, a number, an empty string, a null).
TEST(YamlTree, ToYamlParsesBackToTheSameTree) {
    const std::string text =
        "name: \"a: b # c\"\n"
        "aircraft:\n  mass: 2000 kg\n  note: '- dash'\n  q: \"it's \\\"quoted\\\"\"\n  empty: \"\"\n  nothing:\n"
        "  list: [1, 2 deg, '[x]']\n"
        "perturbations:\n  - {dV: 2 ft/s, dgamma: -1 deg}\n  - dH: 10 m\n"
        "nested:\n  deeper: {a: {b: '#hash'}}\n";
    const phugoid::io::Node tree = phugoid::io::parse_yaml({"t.yaml", text}, "");
    const std::string written = phugoid::io::to_yaml(tree);
    const phugoid::io::Node back = phugoid::io::parse_yaml({"w.yaml", written}, "");
    EXPECT_EQ(shape(back), shape(tree)) << written;
    EXPECT_EQ(shape(tree).find("<a: b # c>") != std::string::npos, true);
}

}  // namespace
