// Merging of files, of the documents of a file and of --set overrides: later keys win, and errors
// name the file or point into the --set assignment.
#include <gtest/gtest.h>

#include <string>

#include "case_text.hpp"

namespace {

using namespace case_text;

TEST(CaseLoader, MergesAnAircraftFileAndAConditionFile) {
    const Case c = load_case_from_strings({"mirage.yaml", "sea-level.yaml"}, {kMirage, kCondition});
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 7400.0);
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 200.0);
}

TEST(CaseLoader, LaterFileOverridesKeysOfAnEarlierOne) {
    const Case c =
        load_case_from_strings({"base.yaml", "high.yaml"},
                               {kMirage + kCondition, "condition:\n  altitude: 30000 ft\naircraft:\n  mass: 8 t\n"});
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 9144.0);
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 200.0);  // kept from the first file
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 8000.0);
    EXPECT_DOUBLE_EQ(c.aircraft->wing_area_m2, 36.0);
}

TEST(CaseLoader, LaterListReplacesAnEarlierList) {
    const Case c = load_case_from_strings(
        {"a.yaml", "b.yaml"},
        {kMirage + kCondition + "perturbations: [{dV: 1 m/s}, {dV: 2 m/s}]\n", "perturbations: [{dH: 5 m}]\n"});
    ASSERT_EQ(c.perturbations.size(), 1u);
    EXPECT_DOUBLE_EQ(c.perturbations[0].dH_m, 5.0);
}

TEST(CaseLoader, LaterMachReplacesAnEarlierSpeed) {
    const Case c = load_case_from_strings({"a.yaml", "b.yaml"}, {kMirage + kCondition, "condition: {mach: 0.6}\n"});
    EXPECT_FALSE(c.condition->speed_mps);
    EXPECT_DOUBLE_EQ(*c.condition->mach, 0.6);
}

TEST(CaseLoader, DocumentsOfOneFileMergeInOrder) {
    const Case c = Load(kMirage + "---\n" + kCondition + "---\ncondition:\n  altitude: 1 km\n---\n");
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 1000.0);
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 200.0);
}

TEST(CaseLoader, SetOverridesAScalar) {
    const Case c = Load(kMirage + kCondition, {{"condition.altitude=30000 ft"}, {"aircraft.engine=turbofan"}});
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 9144.0);
    EXPECT_EQ(c.aircraft->engine.preset, "turbofan");
    EXPECT_DOUBLE_EQ(c.aircraft->engine.n_V, -0.5);
}

TEST(CaseLoader, SetValueIsYaml) {
    const Case c = Load(kMirage + kCondition, {{"aircraft.engine={n_V: 0, n_rho: 1}"}, {"name=\"Mirage: III\""}});
    EXPECT_EQ(c.aircraft->engine.preset, "");
    EXPECT_DOUBLE_EQ(c.aircraft->engine.n_rho, 1.0);
    EXPECT_EQ(c.name, "Mirage: III");
}

TEST(CaseLoader, LaterSetWins) {
    const Case c = Load(kMirage + kCondition, {{"aircraft.mass=8000"}, {"aircraft.mass=9 t"}});
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 9000.0);
}

TEST(CaseLoader, SetCreatesIntermediateMaps) {
    const Case c = Load(kMirage, {{"condition.altitude=2 km"}, {"condition.mach=0.5"}});
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 2000.0);
    EXPECT_DOUBLE_EQ(*c.condition->mach, 0.5);
}

TEST(CaseLoader, SetMachReplacesTheSpeedOfTheFiles) {
    const Case c = Load(kMirage + kCondition, {{"condition.mach=0.8"}});
    EXPECT_FALSE(c.condition->speed_mps);
    EXPECT_DOUBLE_EQ(*c.condition->mach, 0.8);
}

TEST(CaseLoader, SetTrimsBlanksAroundTheKeyAndTheEquals) {
    // Not a key "speed " (an unknown key) but condition.speed.
    const Case c = Load(kMirage + kCondition, {{"condition.speed = 250"}, {" aircraft . mass\t=9 t"}});
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 250.0);
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 9000.0);
    // The error points at the key's first character and names the trimmed path.
    EXPECT_EQ(ErrorOf(kMirage + kCondition, {{"  aircraft.engin = turbofan"}}).substr(0, 35),
              "--set:1:12: aircraft.engin: unknown");
}

TEST(CaseLoaderErrors, ErrorInTheSecondFileNamesThatFile) {
    EXPECT_EQ(
        ErrorOf({"mirage.yaml", "trim.yaml"}, {kMirage, Replace(kCondition, "200 m/s", "200 m")}),
        "trim.yaml:3:10: condition.speed: expected a speed such as \"200 m/s\", got \"200 m\" (m is a length unit)");
}

TEST(CaseLoaderErrors, SetErrorsPointIntoTheAssignment) {
    const std::string text = kMirage + kCondition;
    EXPECT_EQ(ErrorOf(text, {{"aircraft.engin=turbofan"}}),
              "--set:1:10: aircraft.engin: unknown key; did you mean \"engine\"? " + kValidKeys);
    EXPECT_EQ(ErrorOf(text, {{"aircraft.mass=-5"}}),
              "--set:1:15: aircraft.mass: expected a mass such as \"7400 kg\", got \"-5\" (must be > 0)");
    EXPECT_EQ(ErrorOf(text, {{"aircraft.engine={n_V: 0, n_rh: 1}"}}),
              "--set:1:26: aircraft.engine.n_rh: unknown key; did you mean \"n_rho\"? (valid keys: n_V, n_rho)");
    EXPECT_EQ(ErrorOf(text, {{"aircraft.mass="}}),
              "--set:1:15: aircraft.mass: expected a mass such as \"7400 kg\", got an empty value");
    EXPECT_EQ(ErrorOf(text, {{"aircraft.mass=[1"}}),
              "--set:1:15: aircraft.mass: this '[' is never closed: a list written in brackets needs its ']'");
}

TEST(CaseLoaderErrors, SetNeedsKeyEqualsValue) {
    const std::string text = kMirage + kCondition;
    EXPECT_EQ(ErrorOf(text, {{"aircraft.mass"}}),
              "--set:1:1: expected KEY=VALUE such as \"condition.altitude=30000 ft\", got \"aircraft.mass\"");
    EXPECT_EQ(ErrorOf(text, {{"=5"}}),
              "--set:1:1: expected KEY=VALUE such as \"condition.altitude=30000 ft\", got \"=5\"");
    EXPECT_EQ(ErrorOf(text, {{"aircraft..mass=5"}}),
              "--set:1:10: expected a dotted key such as \"condition.altitude\", got \"aircraft..mass\"");
}

TEST(CaseLoaderErrors, BothSpeedAndMachInOneSet) {
    EXPECT_EQ(ErrorOf(kMirage, {{"condition={altitude: 0, speed: 100, mach: 0.3}"}}),
              "--set:1:37: condition.mach: give either \"speed\" or \"mach\", not both "
              "(\"speed\" is given at line 1, column 25)");
}

}  // namespace
