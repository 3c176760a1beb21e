// The plausibility checks on every route (a case file, --set, --vary): a bare number implausible in
// SI units, a trim above 30 deg with no alpha_max, a Mach number beyond the polar. Each warns once
// on every command, and under --strict is an error (exit 2) before anything is written.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/atmosphere.hpp"
#include "core/trim.hpp"
#include "io/case_loader.hpp"
#include "io/input_warning.hpp"
#include "io/sweep_spec.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;
using phugoid::io::InputError;

// The Mirage III without alpha_max (nothing makes a steep trim infeasible).
std::string no_alpha_max() {
    return std::string(PHUGOID_SOURCE_DIR) + "/tests/plausibility/mirage-no-alpha-max.yaml";
}

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

// The warnings io::warn is given while it lives.
struct Warnings {
    std::vector<std::string> texts;
    phugoid::io::WarningScope scope{[this](const InputError& w) { texts.push_back(w.what()); }};
};

TEST(TrimCaveats, SteepTrimWithoutAlphaMaxIsFlaggedAndWithItIsInfeasible) {
    phugoid::Aircraft ac = mirage();
    const auto sea_level = phugoid::isa(0.0);
    const phugoid::TrimResult steep = phugoid::trim(ac, sea_level, 20.0, g0);
    ASSERT_EQ(steep.status, phugoid::TrimStatus::ok);
    EXPECT_GT(steep.alpha_rad, 30.0 * deg);
    EXPECT_TRUE(steep.caveats.high_alpha);
    EXPECT_FALSE(steep.caveats.high_mach);
    EXPECT_FALSE(phugoid::trim(ac, sea_level, 200.0, g0).caveats.any());  // alpha 4.2 deg
    ac.alpha_max_rad = 80.0 * deg;  // given: the user vouches for the polar up to it
    const phugoid::TrimResult vouched = phugoid::trim(ac, sea_level, 20.0, g0);
    EXPECT_EQ(vouched.status, phugoid::TrimStatus::ok);
    EXPECT_FALSE(vouched.caveats.high_alpha);
}

TEST(TrimCaveats, MachBeyondThePolarIsFlaggedAboveSevenTenthsOrAboveOneWithMachDerivatives) {
    phugoid::Aircraft ac = mirage();
    const auto sea_level = phugoid::isa(0.0);
    const double a = sea_level.speed_of_sound_mps;  // 340.294 m/s
    EXPECT_FALSE(phugoid::trim(ac, sea_level, 0.69 * a, g0).caveats.high_mach);
    EXPECT_TRUE(phugoid::trim(ac, sea_level, 0.71 * a, g0).caveats.high_mach);
    ac.pitch = phugoid::PitchData{};
    ac.pitch->CD_M = 0.02;  // Mach derivatives: linear corrections about the trim Mach
    EXPECT_FALSE(phugoid::trim(ac, sea_level, 0.95 * a, g0).caveats.high_mach);
    EXPECT_TRUE(phugoid::trim(ac, sea_level, 1.05 * a, g0).caveats.high_mach);
}

// Issue 21 item 2: --vary skipped the checks --set makes, even under --strict.
TEST(Plausibility, StrictSweepRejectsABareSlopeOfVary) {
    const Result r = run({"--strict", "sweep", no_alpha_max(), "--vary", "aircraft.CL_alpha=0.03,0.04", "--format",
                          "csv"});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("phugoid: error: --vary:1:19: aircraft.CL_alpha: \"0.03\" is read in SI units as 0.03 /rad, "
                         "outside the plausible 1 to 10 /rad; did you mean \"0.03 /deg\"? (2 of the 2 values, 0.03 "
                         "to 0.04, of --vary \"aircraft.CL_alpha=0.03,0.04\") (an error under --strict)"),
              std::string::npos)
        << r.err;
}

TEST(Plausibility, SweepWarnsOnceOfTheBareSlopesAndOnceOfTheSteepTrims) {
    const Result r = run({"sweep", no_alpha_max(), "--vary", "aircraft.CL_alpha=0.03,0.04", "--vary",
                          "condition.speed=100,150,200", "--format", "csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(count(r.out, "\n"), 7u) << r.out;  // the header and 6 rows
    EXPECT_EQ(count(r.err, "phugoid: warning:"), 2u) << r.err;
    EXPECT_EQ(count(r.err, "aircraft.CL_alpha: \"0.03\" is read in SI units"), 1u) << r.err;
    // CL_alpha = 0.03 /rad: at 200 m/s W/(qS) = 0.0823 needs alpha near 69 deg, where the thrust's
    // sine carries half the weight; slower, steeper still.
    EXPECT_NE(r.err.find("phugoid: warning: --vary: aircraft.alpha_max: not given, and the trim angle of attack is "
                         "above 30 deg at 6 of the 6 points ("),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("the first: aircraft.CL_alpha=0.03, condition.speed=100): linear lift and parabolic drag do "
                         "not hold there"),
              std::string::npos)
        << r.err;
}

// A 10^6-value range is checked value by value (two comparisons each), and warned of once.
TEST(Plausibility, EveryValueOfABareRangeIsCheckedAndWarnedOfOnce) {
    const phugoid::Case base = phugoid::io::load_case({{config("mirage-iii.yaml")}}, {});
    Warnings w;
    // thrust_angle 0 to 1.5 rad: above 35 deg (0.6109 rad) a bare number is implausible, as in degrees it is not.
    const phugoid::io::SweepAxis axis = phugoid::io::parse_vary(base, "aircraft.thrust_angle=0:1.5:0.0000015");
    EXPECT_EQ(axis.size(), 1000001u);
    ASSERT_EQ(w.texts.size(), 1u);
    EXPECT_NE(w.texts[0].find("--vary:1:23: aircraft.thrust_angle: \"0.610866\" is read in SI units as 0.610866 rad "
                              "(35 deg), outside the plausible ±35 deg; did you mean \"0.610866 deg\"? (592757 "
                              "of the 1000001 values, 0.610866 to 1.5, of --vary "
                              "\"aircraft.thrust_angle=0:1.5:0.0000015\")"),
              std::string::npos)
        << w.texts[0];
    // With a unit the values are meant as written: no warning.
    Warnings none;
    phugoid::io::parse_vary(base, "aircraft.thrust_angle=0:1.5:0.5 rad");
    EXPECT_TRUE(none.texts.empty());
}

TEST(Plausibility, ListItemsWithAUnitAreNotChecked) {
    const phugoid::Case base = phugoid::io::load_case({{config("mirage-iii.yaml")}}, {});
    Warnings w;
    phugoid::io::parse_vary(base, "aircraft.CL_alpha=0.03 /deg,2.5,0.04");
    ASSERT_EQ(w.texts.size(), 1u);
    EXPECT_NE(w.texts[0].find("--vary:1:33: aircraft.CL_alpha: \"0.04\" is read in SI units as 0.04 /rad"),
              std::string::npos)
        << w.texts[0];
    EXPECT_NE(w.texts[0].find("(1 of the 3 values of --vary"), std::string::npos) << w.texts[0];
}

// Issue 21 item 3: the alpha > 30 deg warning was analyze's only, and a warning under --strict.
TEST(Plausibility, SteepTrimWarnsOnEveryCommandAndIsAnErrorUnderStrict) {
    const std::string file = no_alpha_max();
    const std::vector<std::vector<std::string>> commands{
        {"analyze", file, "--set", "condition.speed=20 m/s", "--format", "csv"},
        {"response", file, "--set", "condition.speed=20 m/s", "--format", "csv"},
        {"step", file, "--set", "condition.speed=20 m/s", "--dthrust", "0.05", "--format", "csv"},
        {"sweep", file, "--vary", "condition.speed=20,200", "--format", "csv"},
    };
    for (const std::vector<std::string>& command : commands) {
        const Result r = run(command);
        EXPECT_EQ(r.code, 0) << command[0] << ": " << r.err;
        EXPECT_FALSE(r.out.empty()) << command[0];
        EXPECT_EQ(count(r.err, "phugoid: warning:"), 1u) << command[0] << ": " << r.err;
        EXPECT_EQ(count(r.err, "aircraft.alpha_max: not given, and the trim angle of attack is "), 1u)
            << command[0] << ": " << r.err;
        std::vector<std::string> strict = command;
        strict.insert(strict.begin(), "--strict");
        const Result s = run(strict);
        EXPECT_EQ(s.code, 2) << command[0] << ": " << s.err;
        EXPECT_EQ(s.out, "") << command[0];
        EXPECT_NE(s.err.find("above 30 deg"), std::string::npos) << command[0] << ": " << s.err;
        EXPECT_NE(s.err.find("(an error under --strict)"), std::string::npos) << command[0] << ": " << s.err;
    }
    // The single trim's words: the angle, the limit, the files.
    const Result a = run({"analyze", file, "--set", "condition.speed=20 m/s", "--format", "csv"});
    EXPECT_NE(a.err.find("mirage-no-alpha-max.yaml: aircraft.alpha_max: not given, and the trim angle of attack is "),
              std::string::npos)
        << a.err;
    EXPECT_NE(a.err.find(" deg, above 30 deg: linear lift and parabolic drag do not hold there"), std::string::npos)
        << a.err;
    // The sweep's: 1 of its 2 points, named.
    const Result sw = run({"sweep", file, "--vary", "condition.speed=20,200", "--format", "csv"});
    EXPECT_NE(sw.err.find("above 30 deg at 1 of the 2 points ("), std::string::npos) << sw.err;
    EXPECT_NE(sw.err.find("; at: condition.speed=20)"), std::string::npos) << sw.err;
}

// Under --strict a sweep fails before it writes: no --output file either.
TEST(Plausibility, StrictSweepWithASteepTrimWritesNoFile) {
    const std::filesystem::path out = empty_test_scratch_dir() / "sweep.csv";
    const Result r = run({"--strict", "sweep", no_alpha_max(), "--vary", "condition.speed=20:200:10", "--output",
                          out.string()});
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    const Result fine = run({"--strict", "sweep", no_alpha_max(), "--vary", "condition.speed=100:200:10", "--output",
                             out.string()});
    EXPECT_EQ(fine.code, 0) << fine.err;
    EXPECT_EQ(fine.err, "");
    EXPECT_TRUE(std::filesystem::exists(out));
}

// Issue 21 item 6: --set condition.mach=5 trimmed at sea level with exit 0 and no word.
TEST(Plausibility, MachBeyondTheIncompressiblePolarWarns) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--set", "condition.mach=5", "--format", "csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("phugoid: warning: " + config("mirage-iii.yaml") +
                         ": condition.mach: the flight Mach number is 5, above 0.7, and the aircraft has no Mach "
                         "derivatives (CL_M, CD_M, Cm_M): its polar, C_L and C_D of alpha alone, is incompressible, "
                         "which holds up to about M = 0.7"),
              std::string::npos)
        << r.err;
    const Result strict =
        run({"--strict", "analyze", config("mirage-iii.yaml"), "--set", "condition.mach=5", "--format", "csv"});
    EXPECT_EQ(strict.code, 2);
    EXPECT_EQ(strict.out, "");
    // Given as a speed: V/a, with a.
    const Result speed =
        run({"analyze", config("mirage-iii.yaml"), "--set", "condition.speed=300 m/s", "--format", "csv"});
    EXPECT_NE(speed.err.find("condition.speed: the flight Mach number is 0.881591 (V/a, a = 340.294 m/s), above 0.7"),
              std::string::npos)
        << speed.err;
    const Result subsonic = run({"analyze", config("mirage-iii.yaml"), "--format", "csv"});
    EXPECT_EQ(subsonic.err, "");
}

TEST(Plausibility, MachDerivativesMoveTheLimitToSupersonicFlight) {
    const std::string boeing = config("boeing-747-approach.yaml");  // CL_M, Cm_M given
    const Result transonic = run({"analyze", boeing, "--set", "condition.mach=0.9", "--format", "csv"});
    EXPECT_EQ(transonic.err.find("Mach"), std::string::npos) << transonic.err;
    const Result supersonic = run({"analyze", boeing, "--set", "condition.mach=1.5", "--format", "csv"});
    EXPECT_NE(supersonic.err.find("condition.mach: the flight Mach number is 1.5, above 1: the flow is supersonic and "
                                  "the models are subsonic (a parabolic polar; CL_M, CD_M and Cm_M are linear "
                                  "corrections about the trim Mach, for the full model)"),
              std::string::npos)
        << supersonic.err;
}

TEST(Plausibility, SweepWarnsOnceOfTheMachNumbersBeyondThePolar) {
    const Result r = run({"sweep", config("mirage-iii.yaml"), "--vary", "condition.mach=0.5,0.8,0.9", "--format",
                          "csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(count(r.err, "phugoid: warning:"), 1u) << r.err;
    EXPECT_NE(r.err.find("phugoid: warning: --vary: condition.mach: the flight Mach number is above 0.7 at 2 of the 3 "
                         "points (0.8 to 0.9; the first: condition.mach=0.8), and the aircraft has no Mach "
                         "derivatives"),
              std::string::npos)
        << r.err;
    const Result strict = run({"--strict", "sweep", config("mirage-iii.yaml"), "--vary", "condition.mach=0.5,0.8,0.9",
                               "--format", "csv"});
    EXPECT_EQ(strict.code, 2) << strict.err;
    EXPECT_EQ(strict.out, "");
}

}  // namespace
