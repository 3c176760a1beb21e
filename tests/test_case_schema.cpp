// The schema of case files: values in SI from exact unit definitions written here as literals,
// and each kind of invalid value with its exact file:line:col, key path, expectation and finding.
#include <gtest/gtest.h>

#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "case_text.hpp"
#include "io/case_schema.hpp"
#include "io/input_warning.hpp"

namespace {

using namespace case_text;

TEST(CaseLoader, LoadsMirageInSi) {
    const Case c = Load(kMirage + kCondition + "perturbations:\n  - {dV: 2 m/s, dH: 10 m, gamma: 1 deg}\n");
    EXPECT_EQ(c.name, "Mirage III");
    ASSERT_TRUE(c.aircraft && c.condition);
    EXPECT_FALSE(c.linear_model);
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 7400.0);
    EXPECT_DOUBLE_EQ(c.aircraft->wing_area_m2, 36.0);
    EXPECT_DOUBLE_EQ(c.aircraft->CL_alpha_per_rad, 0.0384615 / deg);
    EXPECT_NEAR(c.aircraft->CL_alpha_per_rad, 2.20368, 1e-5);
    EXPECT_DOUBLE_EQ(c.aircraft->CD0, 0.015);
    EXPECT_DOUBLE_EQ(c.aircraft->k, 0.4);
    ASSERT_TRUE(c.aircraft->alpha_max_rad);
    EXPECT_DOUBLE_EQ(*c.aircraft->alpha_max_rad, 26.0 * deg);
    EXPECT_EQ(c.aircraft->engine.preset, "subsonic_jet");
    EXPECT_DOUBLE_EQ(c.aircraft->engine.n_V, 0.0);
    EXPECT_DOUBLE_EQ(c.aircraft->engine.n_rho, 1.0);
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 0.0);
    ASSERT_TRUE(c.condition->speed_mps);
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 200.0);
    EXPECT_FALSE(c.condition->mach);
    ASSERT_EQ(c.perturbations.size(), 1u);
    ASSERT_TRUE(c.perturbations[0].dV_mps);
    EXPECT_DOUBLE_EQ(*c.perturbations[0].dV_mps, 2.0);
    EXPECT_FALSE(c.perturbations[0].dV_hat);
    EXPECT_DOUBLE_EQ(c.perturbations[0].dH_m, 10.0);
    EXPECT_DOUBLE_EQ(c.perturbations[0].gamma_rad, 1.0 * deg);
}

TEST(CaseLoader, DefaultsForOptionalKeys) {
    const Case c = Load(kMirage + kCondition);
    EXPECT_DOUBLE_EQ(c.aircraft->thrust_angle_rad, 0.0);
    EXPECT_DOUBLE_EQ(c.aircraft->CL0, 0.0);
    EXPECT_EQ(c.condition->atmosphere, phugoid::AtmosphereModel::isa);
    EXPECT_DOUBLE_EQ(c.condition->isa_offset_K, 0.0);
    EXPECT_DOUBLE_EQ(c.condition->gravity_mps2, 9.80665);
    EXPECT_TRUE(c.perturbations.empty());
    EXPECT_FALSE(Load(Replace(kMirage, "  alpha_max: 26 deg\n", "") + kCondition).aircraft->alpha_max_rad);
}

TEST(CaseLoader, ImperialUnitsConvertExactly) {
    std::string text = Replace(kMirage + kCondition, "7400 kg", "16000 lb");
    text = Replace(text, "36 m^2", "375 ft^2");
    text = Replace(text, "altitude: 0 m", "altitude: 30000 ft");
    text = Replace(text, "speed: 200 m/s", "speed: 250 kt");
    const Case c = Load(text);
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 16000.0 * 0.45359237);
    EXPECT_DOUBLE_EQ(c.aircraft->wing_area_m2, 375.0 * 0.3048 * 0.3048);
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 9144.0);
    EXPECT_DOUBLE_EQ(*c.condition->speed_mps, 250.0 * 1852.0 / 3600.0);
}

TEST(CaseLoader, AllConditionKeys) {
    const Case c = Load(kMirage + R"(  thrust_angle: 2 deg
  CL0: 0.1
condition:
  altitude: 11 km
  mach: 0.85
  atmosphere: constant_density
  isa_offset: -15 K
  gravity: 9.81 m/s^2
)");
    EXPECT_DOUBLE_EQ(c.aircraft->thrust_angle_rad, 2.0 * deg);
    EXPECT_DOUBLE_EQ(c.aircraft->CL0, 0.1);
    EXPECT_DOUBLE_EQ(c.condition->altitude_m, 11000.0);
    EXPECT_FALSE(c.condition->speed_mps);
    ASSERT_TRUE(c.condition->mach);
    EXPECT_DOUBLE_EQ(*c.condition->mach, 0.85);
    EXPECT_EQ(c.condition->atmosphere, phugoid::AtmosphereModel::constant_density);
    EXPECT_DOUBLE_EQ(c.condition->isa_offset_K, -15.0);
    EXPECT_DOUBLE_EQ(c.condition->gravity_mps2, 9.81);
}

TEST(CaseLoader, EnginePresetsHaveTheNotesExponents) {
    struct Expected {
        const char* name;
        double n_V, n_rho;
    };
    for (const Expected& e : {Expected{"rocket", 0, 0}, Expected{"ramjet", 2, 1}, Expected{"supersonic_jet", 1, 1},
                              Expected{"subsonic_jet", 0, 1}, Expected{"turbofan", -0.5, 1},
                              Expected{"turboprop", -1, 1}, Expected{"piston", -1, 1}}) {
        const Case c = Load(Replace(kMirage, "subsonic_jet", e.name) + kCondition);
        EXPECT_EQ(c.aircraft->engine.preset, e.name);
        EXPECT_EQ(c.aircraft->engine.n_V, e.n_V) << e.name;
        EXPECT_EQ(c.aircraft->engine.n_rho, e.n_rho) << e.name;
    }
}

TEST(CaseLoader, EngineAsExplicitExponents) {
    const Case c = Load(Replace(kMirage, "engine: subsonic_jet", "engine: {n_V: -0.25, n_rho: 0.75}") + kCondition);
    EXPECT_DOUBLE_EQ(c.aircraft->engine.n_V, -0.25);
    EXPECT_DOUBLE_EQ(c.aircraft->engine.n_rho, 0.75);
    EXPECT_EQ(c.aircraft->engine.preset, "");
}

TEST(CaseLoader, LinearModelCase) {
    const Case c = Load(R"(name: Airbus
linear_model:
  speed: 200 m/s
  U_V: -5.88707e-3
  U_H: 0
  U_gamma: -4.90333e-2
  Gamma_V: 9.74698e-2
  Gamma_H: -5.90646e-6
  U_F: 0.5
  gravity: 9.81 m/s^2
)");
    ASSERT_TRUE(c.linear_model);
    EXPECT_FALSE(c.aircraft);
    EXPECT_FALSE(c.condition);
    EXPECT_DOUBLE_EQ(c.linear_model->speed_mps, 200.0);
    EXPECT_DOUBLE_EQ(c.linear_model->U_V, -5.88707e-3);
    EXPECT_DOUBLE_EQ(c.linear_model->U_gamma, -4.90333e-2);
    EXPECT_DOUBLE_EQ(c.linear_model->Gamma_V, 9.74698e-2);
    EXPECT_DOUBLE_EQ(c.linear_model->Gamma_H, -5.90646e-6);
    EXPECT_DOUBLE_EQ(c.linear_model->U_F.value_or(0.0), 0.5);
    EXPECT_FALSE(c.linear_model->U_alpha);
    EXPECT_DOUBLE_EQ(c.linear_model->gravity_mps2, 9.81);
}

TEST(CaseLoader, PerturbationWithoutSpeedHasZeroDVHat) {
    const Case c = Load(kMirage + kCondition + "perturbations:\n  - {dH: 10 m}\n  - {dV_hat: 0.01, gamma: 0.02}\n");
    ASSERT_EQ(c.perturbations.size(), 2u);
    EXPECT_FALSE(c.perturbations[0].dV_mps);
    EXPECT_EQ(c.perturbations[0].dV_hat, 0.0);
    EXPECT_DOUBLE_EQ(c.perturbations[1].dV_hat.value_or(0.0), 0.01);
    EXPECT_DOUBLE_EQ(c.perturbations[1].gamma_rad, 0.02);
    EXPECT_TRUE(Load(kMirage + kCondition + "perturbations: []\n").perturbations.empty());
}

TEST(CaseLoader, IsaLimitsAreAccepted) {
    EXPECT_DOUBLE_EQ(Load(Replace(kMirage + kCondition, "altitude: 0 m", "altitude: -5000 m")).condition->altitude_m,
                     -5000.0);
    EXPECT_DOUBLE_EQ(Load(Replace(kMirage + kCondition, "altitude: 0 m", "altitude: 84852 m")).condition->altitude_m,
                     84852.0);
    EXPECT_DOUBLE_EQ(Load(Replace(kMirage, "k: 0.4", "k: 0") + kCondition).aircraft->k, 0.0);
}

// ---- Errors: exact file:line:col, key path, what was expected and what was found ----

TEST(CaseLoaderErrors, NegativeValuePointsAtTheValue) {
    EXPECT_EQ(
        ErrorOf(Replace(kMirage + kCondition, "36 m^2", "-36 m^2")),
        "mirage.yaml:4:14: aircraft.wing_area: expected an area such as \"36 m^2\", got \"-36 m^2\" (must be > 0)");
}

TEST(CaseLoaderErrors, UnknownKeyPointsAtTheKeyAndSuggests) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "wing_area", "wing_aera")),
              "mirage.yaml:4:3: aircraft.wing_aera: unknown key; did you mean \"wing_area\"? " + kValidKeys);
}

TEST(CaseLoaderErrors, SuggestionIgnoresCase) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "CL_alpha", "cl_alpha")),
              "mirage.yaml:5:3: aircraft.cl_alpha: unknown key; did you mean \"CL_alpha\"? " + kValidKeys);
}

TEST(CaseLoaderErrors, UnknownKeyFarFromAnyHasNoSuggestion) {
    EXPECT_EQ(ErrorOf(kMirage + "  colour: red\n" + kCondition),
              "mirage.yaml:10:3: aircraft.colour: unknown key " + kValidKeys);
}

TEST(CaseLoaderErrors, UnknownTopLevelKey) {
    EXPECT_EQ(ErrorOf(kMirage + Replace(kCondition, "condition:", "conditon:")),
              "mirage.yaml:10:1: conditon: unknown key; did you mean \"condition\"? "
              "(valid keys: name, aircraft, condition, perturbations, linear_model, stability_derivatives, dimensional_derivatives, flying_qualities, flight_test, simulate)");
}

TEST(CaseLoaderErrors, MissingKeyPointsAtTheEnclosingMap) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "  mass: 7400 kg\n", "")),
              "mirage.yaml:3:3: aircraft: missing required key \"mass\" (a mass such as \"7400 kg\")");
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "  engine: subsonic_jet\n", "")),
              "mirage.yaml:3:3: aircraft: missing required key \"engine\" "
              "(a preset name such as \"subsonic_jet\", or {n_V: 0, n_rho: 1})");
}

TEST(CaseLoaderErrors, WrongUnitKind) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "altitude: 0 m", "altitude: 200 m/s")),
              "mirage.yaml:11:13: condition.altitude: expected a length such as \"12000 m\", got \"200 m/s\" "
              "(m/s is a speed unit)");
}

TEST(CaseLoaderErrors, UnknownUnit) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "7400 kg", "7400 kgs")),
              "mirage.yaml:3:9: aircraft.mass: expected a mass such as \"7400 kg\", got \"7400 kgs\" "
              "(unknown unit \"kgs\"; use kg, t or lb)");
}

TEST(CaseLoaderErrors, NonFiniteNumbersAreRejected) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "CD0: 0.015", "CD0: .nan")),
              "mirage.yaml:6:8: aircraft.CD0: expected a number, got \".nan\" (not a finite number)");
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "k: 0.4", "k: .inf")),
              "mirage.yaml:7:6: aircraft.k: expected a number, got \".inf\" (not a finite number)");
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "36 m^2", "1e999 m^2")),
              "mirage.yaml:4:14: aircraft.wing_area: expected an area such as \"36 m^2\", got \"1e999 m^2\" "
              "(the number is out of range)");
}

TEST(CaseLoaderErrors, NullsBooleansAndEmptyValuesAreRejected) {
    const std::string text = kMirage + kCondition;
    EXPECT_EQ(ErrorOf(Replace(text, "mass: 7400 kg", "mass: null")),
              "mirage.yaml:3:9: aircraft.mass: expected a mass such as \"7400 kg\", got \"null\"");
    EXPECT_EQ(ErrorOf(Replace(text, "mass: 7400 kg", "mass: ~")),
              "mirage.yaml:3:9: aircraft.mass: expected a mass such as \"7400 kg\", got \"~\"");
    EXPECT_EQ(ErrorOf(Replace(text, "mass: 7400 kg", "mass:")),
              "mirage.yaml:3:3: aircraft.mass: expected a mass such as \"7400 kg\", got an empty value");
    EXPECT_EQ(ErrorOf(Replace(text, "mass: 7400 kg", "mass: \"\"")),
              "mirage.yaml:3:9: aircraft.mass: expected a mass such as \"7400 kg\", got an empty value");
    EXPECT_EQ(ErrorOf(Replace(text, "CD0: 0.015", "CD0: true")),
              "mirage.yaml:6:8: aircraft.CD0: expected a number, got \"true\"");
}

TEST(CaseLoaderErrors, WordWhereANumberIsExpected) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "k: 0.4", "k: small")),
              "mirage.yaml:7:6: aircraft.k: expected a number, got \"small\"");
}

TEST(CaseLoaderErrors, MapOrListWhereAQuantityIsExpected) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "mass: 7400 kg", "mass: {value: 7400}")),
              "mirage.yaml:3:9: aircraft.mass: expected a mass such as \"7400 kg\", got a mapping");
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "mass: 7400 kg", "mass: [7400, kg]")),
              "mirage.yaml:3:9: aircraft.mass: expected a mass such as \"7400 kg\", got a list");
}

TEST(CaseLoaderErrors, ScalarWhereAMapIsExpected) {
    EXPECT_EQ(ErrorOf(kMirage + "condition: sea level\n"),
              "mirage.yaml:10:12: condition: expected a mapping (keys: altitude, speed, mach, isa_offset, gravity, "
              "atmosphere), got \"sea level\"");
}

TEST(CaseLoaderErrors, RangeChecks) {
    const std::string text = kMirage + kCondition;
    EXPECT_EQ(ErrorOf(Replace(text, "CL_alpha: 0.0384615 /deg", "CL_alpha: -0.0384615 /deg")),
              "mirage.yaml:5:13: aircraft.CL_alpha: expected a lift-curve slope such as \"0.0384615 /deg\" or "
              "\"2.20368 /rad\", got \"-0.0384615 /deg\" (must be > 0)");
    EXPECT_EQ(ErrorOf(Replace(text, "k: 0.4", "k: -0.1")),
              "mirage.yaml:7:6: aircraft.k: expected a number, got \"-0.1\" (must be >= 0)");
    EXPECT_EQ(ErrorOf(Replace(text, "alpha_max: 26 deg", "alpha_max: 90 deg")),
              "mirage.yaml:8:14: aircraft.alpha_max: expected an angle such as \"2 deg\", got \"90 deg\" "
              "(must be strictly between -90 deg and 90 deg)");
    EXPECT_EQ(ErrorOf(text + "  isa_offset: 200 K\n"),
              "mirage.yaml:13:15: condition.isa_offset: expected a temperature difference such as \"15 K\", "
              "got \"200 K\" (must be between -150 K and 150 K)");
    EXPECT_EQ(ErrorOf(Replace(text, "speed: 200 m/s", "speed: 0 m/s")),
              "mirage.yaml:12:10: condition.speed: expected a speed such as \"200 m/s\", got \"0 m/s\" (must be > 0)");
}

TEST(CaseLoaderErrors, AltitudeOutsideTheIsa) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "altitude: 0 m", "altitude: 90 km")),
              "mirage.yaml:11:13: condition.altitude: expected a length such as \"12000 m\", got \"90 km\" "
              "(the ISA is defined from -5 000 m to 84 852 m geopotential, i.e. 86 km geometric)");
    EXPECT_NE(ErrorOf(Replace(kMirage + kCondition, "altitude: 0 m", "altitude: -5001 m")).find("ISA is defined"),
              std::string::npos);
}

TEST(CaseLoaderErrors, BothSpeedAndMach) {
    EXPECT_EQ(ErrorOf(kMirage + kCondition + "  mach: 0.6\n"),
              "mirage.yaml:13:3: condition.mach: give either \"speed\" or \"mach\", not both "
              "(\"speed\" is given at line 12, column 3)");
}

TEST(CaseLoaderErrors, NeitherSpeedNorMach) {
    EXPECT_EQ(ErrorOf(kMirage + "condition:\n  altitude: 0 m\n"),
              "mirage.yaml:11:3: condition: missing required key \"speed\" or \"mach\" "
              "(a speed such as \"200 m/s\", or a Mach number such as 0.6)");
}

TEST(CaseLoaderErrors, UnknownEnginePresetSuggests) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "subsonic_jet", "turbofun")),
              "mirage.yaml:9:11: aircraft.engine: unknown engine preset \"turbofun\"; did you mean \"turbofan\"? "
              "(presets: rocket, ramjet, supersonic_jet, subsonic_jet, turbofan, turboprop, piston; "
              "or give {n_V: ..., n_rho: ...})");
}

TEST(CaseLoaderErrors, EngineMapMissingAnExponent) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kCondition, "engine: subsonic_jet", "engine: {n_V: 0}")),
              "mirage.yaml:9:11: aircraft.engine: missing required key \"n_rho\" (a number)");
}

TEST(CaseLoaderErrors, UnknownAtmosphereModel) {
    EXPECT_EQ(ErrorOf(kMirage + kCondition + "  atmosphere: Isa\n"),
              "mirage.yaml:13:15: condition.atmosphere: unknown atmosphere model \"Isa\"; did you mean \"isa\"? "
              "(models: isa, constant_density)");
}

TEST(CaseLoaderErrors, PerturbationErrorsNameTheItem) {
    const std::string text = kMirage + kCondition + "perturbations:\n  - {dV: 2 m/s}\n  - {dV: 2 m/s, dV_hat: 0.01}\n";
    EXPECT_EQ(ErrorOf(text),
              "mirage.yaml:15:17: perturbations[2].dV_hat: give either \"dV\" or \"dV_hat\", not both "
              "(\"dV\" is given at line 15, column 6)");
    EXPECT_EQ(ErrorOf(kMirage + kCondition + "perturbations:\n  - {dV: 2 m/s}\n  - {dh: 1 m}\n"),
              "mirage.yaml:15:6: perturbations[2].dh: unknown key; did you mean \"dH\"? "
              "(valid keys: dV, dV_hat, dH, gamma)");
    EXPECT_EQ(ErrorOf(kMirage + kCondition + "perturbations:\n  - {gamma: 2 m}\n"),
              "mirage.yaml:14:13: perturbations[1].gamma: expected an angle such as \"2 deg\", got \"2 m\" "
              "(m is a length unit)");
    EXPECT_EQ(
        ErrorOf(kMirage + kCondition + "perturbations:\n  dV: 2 m/s\n"),
        "mirage.yaml:14:3: perturbations: expected a list of perturbations such as [{dV: 2 m/s}, {gamma: 1 deg}], "
        "got a mapping");
}

TEST(CaseLoaderErrors, AircraftAndConditionOrLinearModel) {
    const std::string linear = "linear_model: {speed: 200, U_V: 0, U_H: 0, U_gamma: 0, Gamma_V: 0, Gamma_H: 0}\n";
    EXPECT_EQ(ErrorOf(kMirage + kCondition + linear),
              "mirage.yaml:1:1: give either `aircraft` and `condition`, or `linear_model`, not both");
    EXPECT_EQ(
        ErrorOf(kMirage),
        "mirage.yaml:1:1: missing required key \"condition\" (the flight condition: altitude, and speed or mach)");
    EXPECT_EQ(ErrorOf(kCondition),
              "mirage.yaml:1:1: missing required key \"aircraft\" "
              "(the airplane: mass, wing_area, CL_alpha, CD0, k, engine)");
    EXPECT_EQ(ErrorOf("name: nothing\n"),
              "mirage.yaml:1:1: missing required keys \"aircraft\" and \"condition\" (or \"linear_model\")");
}

TEST(CaseLoaderErrors, LinearModelMissingKey) {
    EXPECT_EQ(ErrorOf("linear_model:\n  speed: 200 m/s\n  U_V: 0\n  U_H: 0\n  U_gamma: 0\n  Gamma_V: 0\n"),
              "mirage.yaml:2:3: linear_model: missing required key \"Gamma_H\" (a number)");
}

// ---- The full model's pitch data in `aircraft` (docs/model.md §4.2) ----

// Lines 10-13 after kMirage; the condition then starts at line 14.
const std::string kPitch = R"(  chord: 5 m
  pitch_inertia: 60000 kg m^2
  Cm_alpha: -0.5 /rad
  Cm_q: -10
)";

TEST(PitchInput, EveryPitchKeyLoadsInSi) {
    const Case c = Load(kMirage + kPitch +
                        "  Cm0: 0.02\n  Cm_alpha_dot: -4\n  CL_q: 3.8\n  CL_alpha_dot: 1.5\n  CL_delta: 0.355 /rad\n"
                        "  Cm_delta: -0.923 /rad\n  CL_M: -0.81\n  CD_M: 0.01\n  Cm_M: 0.27\n" +
                        kCondition);
    ASSERT_TRUE(c.aircraft->pitch);
    const phugoid::PitchData& p = *c.aircraft->pitch;
    EXPECT_DOUBLE_EQ(p.chord_m, 5.0);
    EXPECT_DOUBLE_EQ(p.pitch_inertia_kg_m2, 60000.0);
    EXPECT_DOUBLE_EQ(p.Cm_alpha, -0.5);
    EXPECT_DOUBLE_EQ(p.Cm_q, -10.0);
    EXPECT_DOUBLE_EQ(p.Cm0, 0.02);
    EXPECT_DOUBLE_EQ(p.Cm_alpha_dot, -4.0);
    EXPECT_DOUBLE_EQ(p.CL_q, 3.8);
    EXPECT_DOUBLE_EQ(p.CL_alpha_dot, 1.5);
    EXPECT_DOUBLE_EQ(p.CL_delta, 0.355);
    ASSERT_TRUE(p.Cm_delta);
    EXPECT_DOUBLE_EQ(*p.Cm_delta, -0.923);
    EXPECT_DOUBLE_EQ(p.CL_M, -0.81);
    EXPECT_DOUBLE_EQ(p.CD_M, 0.01);
    EXPECT_DOUBLE_EQ(p.Cm_M, 0.27);
}

TEST(PitchInput, ImperialAndPerDegreeUnitsConvertExactly) {
    const Case c = Load(kMirage +
                        "  chord: 27.31 ft\n  pitch_inertia: 3000 slug ft^2\n  Cm_alpha: -0.02 /deg\n"
                        "  Cm_q: -0.1 /deg\n  Cm_alpha_dot: -0.05 /deg\n  CL_q: 3.8 /rad\n  CL_delta: 0.01 /deg\n"
                        "  Cm_delta: -0.02 /deg\n" +
                        kCondition);
    const phugoid::PitchData& p = *c.aircraft->pitch;
    EXPECT_DOUBLE_EQ(p.chord_m, 27.31 * 0.3048);
    EXPECT_DOUBLE_EQ(p.pitch_inertia_kg_m2, 3000.0 * 14.59390293720636 * 0.3048 * 0.3048);
    EXPECT_DOUBLE_EQ(p.Cm_alpha, -0.02 / deg);
    EXPECT_DOUBLE_EQ(p.Cm_q, -0.1 / deg);
    EXPECT_DOUBLE_EQ(p.Cm_alpha_dot, -0.05 / deg);
    EXPECT_DOUBLE_EQ(p.CL_q, 3.8);
    EXPECT_DOUBLE_EQ(p.CL_delta, 0.01 / deg);
    EXPECT_DOUBLE_EQ(*p.Cm_delta, -0.02 / deg);
}

TEST(PitchInput, DefaultsAndNoPitchData) {
    const phugoid::PitchData p = *Load(kMirage + kPitch + kCondition).aircraft->pitch;
    EXPECT_DOUBLE_EQ(p.Cm0, 0.0);
    EXPECT_DOUBLE_EQ(p.Cm_alpha_dot, 0.0);
    EXPECT_DOUBLE_EQ(p.CL_q, 0.0);
    EXPECT_DOUBLE_EQ(p.CL_alpha_dot, 0.0);
    EXPECT_DOUBLE_EQ(p.CL_delta, 0.0);
    EXPECT_FALSE(p.Cm_delta);
    EXPECT_DOUBLE_EQ(p.CL_M, 0.0);
    EXPECT_DOUBLE_EQ(p.CD_M, 0.0);
    EXPECT_DOUBLE_EQ(p.Cm_M, 0.0);
    EXPECT_FALSE(Load(kMirage + kCondition).aircraft->pitch);
}

TEST(PitchInput, SetGivesAndChangesPitchKeys) {
    const Case c = Load(kMirage + kPitch + kCondition,
                        {{"aircraft.Cm_alpha=-0.01 /deg"}, {"aircraft.Cm_delta=-1.2"}, {"aircraft.Cm0=0.05"}});
    EXPECT_DOUBLE_EQ(c.aircraft->pitch->Cm_alpha, -0.01 / deg);
    EXPECT_DOUBLE_EQ(*c.aircraft->pitch->Cm_delta, -1.2);
    EXPECT_DOUBLE_EQ(c.aircraft->pitch->Cm0, 0.05);
    const Case from_set = Load(kMirage + kCondition, {{"aircraft.chord=5 m"}, {"aircraft.pitch_inertia=6e4 kg m^2"},
                                                      {"aircraft.Cm_alpha=-0.5"}, {"aircraft.Cm_q=-10"}});
    ASSERT_TRUE(from_set.aircraft->pitch);
    EXPECT_DOUBLE_EQ(from_set.aircraft->pitch->pitch_inertia_kg_m2, 6e4);
}

TEST(PitchInputErrors, PitchKeysWithoutTheFourNameTheMissing) {
    EXPECT_EQ(ErrorOf(kMirage + "  chord: 5 m\n  Cm_alpha: -0.5 /rad\n  CL_q: 3\n" + kCondition),
              "mirage.yaml:10:3: aircraft.chord: pitch data needs chord, pitch_inertia, Cm_alpha and Cm_q together "
              "(the full model); missing pitch_inertia, Cm_q");
    EXPECT_EQ(ErrorOf(kMirage + "  CL_M: -0.8\n" + kCondition),
              "mirage.yaml:10:3: aircraft.CL_M: pitch data needs chord, pitch_inertia, Cm_alpha and Cm_q together "
              "(the full model); missing chord, pitch_inertia, Cm_alpha, Cm_q");
}

TEST(PitchInputErrors, Cm0NeedsCmDelta) {
    EXPECT_EQ(ErrorOf(kMirage + kPitch + "  Cm0: 0.02\n" + kCondition),
              "mirage.yaml:14:3: aircraft.Cm0: needs \"Cm_delta\": without an elevator derivative the moment is "
              "taken as trimmed and nothing trims Cm0");
}

TEST(PitchInputErrors, CmDeltaZeroIsAnError) {
    EXPECT_EQ(ErrorOf(kMirage + kPitch + "  Cm_delta: 0\n" + kCondition),
              "mirage.yaml:14:13: aircraft.Cm_delta: expected a lift-curve slope such as \"0.0384615 /deg\" or "
              "\"2.20368 /rad\", got \"0\" (must be nonzero; leave it out for a moment taken as trimmed)");
}

TEST(PitchInputErrors, ChordAndInertiaMustBePositive) {
    EXPECT_EQ(ErrorOf(Replace(kMirage + kPitch + kCondition, "chord: 5 m", "chord: -5 m")),
              "mirage.yaml:10:10: aircraft.chord: expected a length such as \"12000 m\", got \"-5 m\" (must be > 0)");
    EXPECT_EQ(ErrorOf(Replace(kMirage + kPitch + kCondition, "60000 kg m^2", "0 kg m^2")),
              "mirage.yaml:11:18: aircraft.pitch_inertia: expected a moment of inertia such as \"9.72e6 kg m^2\" or "
              "\"3000 slug ft^2\", got \"0 kg m^2\" (must be > 0)");
    EXPECT_EQ(ErrorOf(Replace(kMirage + kPitch + kCondition, "60000 kg m^2", "60000 kg")),
              "mirage.yaml:11:18: aircraft.pitch_inertia: expected a moment of inertia such as \"9.72e6 kg m^2\" or "
              "\"3000 slug ft^2\", got \"60000 kg\" (kg is a mass unit)");
}

TEST(PitchInputErrors, SingularDescriptorNamesClAlphaDotAndTwoMu) {
    // 2mu = 4m/(rho S c) = 134.24036082566 with the ISA's sea-level rho = 101325/(287.05287 288.15)
    // (ISO 2533: p0/(R T0)).
    const std::string singular = kMirage + kPitch + "  CL_alpha_dot: -134.24036082566\n" + kCondition;
    EXPECT_EQ(ErrorOf(singular),
              "mirage.yaml:14:17: aircraft.CL_alpha_dot: CL_alpha_dot = -134.24 equals -2mu = -4m/(rho S c) = "
              "-134.24 at the condition's density: the descriptor matrix E is singular (the pitch equations do not "
              "determine alpha_dot)");
    // At 3000 m the density, and so 2mu, differ: the same value is then legal.
    EXPECT_TRUE(Load(Replace(singular, "altitude: 0 m", "altitude: 3000 m")).aircraft->pitch);
}

// ---- Etkin & Reid's stability derivatives (docs/model.md §4.8) ----

// Etkin & Reid's 747 at 40 000 ft; lines 1-18.
const std::string kDerivatives = R"(name: Boeing 747
stability_derivatives:
  mass: 19771.304347826084 slug
  wing_area: 5500 ft^2
  chord: 27.31 ft
  pitch_inertia: 0.331e8 slug ft^2
  speed: 774 ft/s
  density: 0.0005909 slug/ft^3
  Cx_u: -0.1080
  Cx_alpha: 0.2193
  Cz_u: -0.1060
  Cz_alpha: -4.920
  Cz_q: -5.921
  Cz_alpha_dot: 5.896
  Cm_u: 0.1043
  Cm_alpha: -1.023
  Cm_q: -23.92
  Cm_alpha_dot: -6.314
)";

TEST(StabilityDerivativesInput, LoadsInSi) {
    constexpr double slug = 14.59390293720636, ft = 0.3048;
    const Case c = Load(kDerivatives);
    EXPECT_EQ(c.name, "Boeing 747");
    ASSERT_TRUE(c.stability_derivatives);
    EXPECT_FALSE(c.aircraft || c.condition || c.linear_model);
    const phugoid::StabilityDerivatives& d = *c.stability_derivatives;
    EXPECT_DOUBLE_EQ(d.mass_kg, 19771.304347826084 * slug);
    EXPECT_DOUBLE_EQ(d.wing_area_m2, 5500.0 * ft * ft);
    EXPECT_DOUBLE_EQ(d.chord_m, 27.31 * ft);
    EXPECT_DOUBLE_EQ(d.pitch_inertia_kg_m2, 0.331e8 * slug * ft * ft);
    EXPECT_DOUBLE_EQ(d.speed_mps, 774.0 * ft);
    EXPECT_DOUBLE_EQ(d.density_kg_m3, 0.0005909 * slug / (ft * ft * ft));
    EXPECT_DOUBLE_EQ(d.theta0_rad, 0.0);
    EXPECT_DOUBLE_EQ(d.gravity_mps2, 9.80665);
    EXPECT_DOUBLE_EQ(d.Cx_u, -0.1080);
    EXPECT_DOUBLE_EQ(d.Cx_alpha, 0.2193);
    EXPECT_DOUBLE_EQ(d.Cz_u, -0.1060);
    EXPECT_DOUBLE_EQ(d.Cz_alpha, -4.920);
    EXPECT_DOUBLE_EQ(d.Cz_q, -5.921);
    EXPECT_DOUBLE_EQ(d.Cz_alpha_dot, 5.896);
    EXPECT_DOUBLE_EQ(d.Cm_u, 0.1043);
    EXPECT_DOUBLE_EQ(d.Cm_alpha, -1.023);
    EXPECT_DOUBLE_EQ(d.Cm_q, -23.92);
    EXPECT_DOUBLE_EQ(d.Cm_alpha_dot, -6.314);
}

TEST(StabilityDerivativesInput, ThetaGravityAndPerDegree) {
    const Case c = Load(Replace(kDerivatives, "  Cz_alpha: -4.920\n", "  Cz_alpha: -0.1 /deg\n  theta0: 2 deg\n") +
                        "condition:\n  gravity: 32.2 ft/s^2\n");
    EXPECT_DOUBLE_EQ(c.stability_derivatives->Cz_alpha, -0.1 / deg);
    EXPECT_DOUBLE_EQ(c.stability_derivatives->theta0_rad, 2.0 * deg);
    EXPECT_DOUBLE_EQ(c.stability_derivatives->gravity_mps2, 32.2 * 0.3048);
    EXPECT_FALSE(c.condition);
    EXPECT_DOUBLE_EQ(Load(kDerivatives, {{"stability_derivatives.Cm_q=-20"}}).stability_derivatives->Cm_q, -20.0);
}

TEST(StabilityDerivativesErrors, NotWithAircraftOrLinearModel) {
    EXPECT_EQ(ErrorOf(kMirage + Replace(kDerivatives, "name: Boeing 747\n", "")),
              "mirage.yaml:10:1: stability_derivatives: give either `stability_derivatives` or `aircraft`, not both "
              "(`aircraft` is given at line 2, column 1)");
    EXPECT_EQ(ErrorOf(kDerivatives + "linear_model: {speed: 200, U_V: 0, U_H: 0, U_gamma: 0, Gamma_V: 0, Gamma_H: 0}\n"),
              "mirage.yaml:2:1: stability_derivatives: give either `stability_derivatives` or `linear_model`, not both "
              "(`linear_model` is given at line 19, column 1)");
}

TEST(StabilityDerivativesErrors, OnlyGravityInCondition) {
    EXPECT_EQ(ErrorOf(kDerivatives + "condition:\n  gravity: 32.2 ft/s^2\n  speed: 774 ft/s\n"),
              "mirage.yaml:21:3: condition.speed: not with stability_derivatives, which give the reference condition "
              "(speed, density); only condition.gravity may be given");
    EXPECT_EQ(ErrorOf(kDerivatives + "condition:\n  gravty: 32.2 ft/s^2\n"),
              "mirage.yaml:20:3: condition.gravty: unknown key; did you mean \"gravity\"? (valid keys: altitude, "
              "speed, mach, isa_offset, gravity, atmosphere)");
}

TEST(StabilityDerivativesErrors, MissingKey) {
    EXPECT_EQ(ErrorOf(Replace(kDerivatives, "  Cm_q: -23.92\n", "")),
              "mirage.yaml:3:3: stability_derivatives: missing required key \"Cm_q\" (a lift-curve slope such as "
              "\"0.0384615 /deg\" or \"2.20368 /rad\")");
    EXPECT_EQ(ErrorOf(Replace(kDerivatives, "  density: 0.0005909 slug/ft^3\n", "")),
              "mirage.yaml:3:3: stability_derivatives: missing required key \"density\" (a density such as "
              "\"1.225 kg/m^3\")");
}

TEST(StabilityDerivativesErrors, SingularMPrimeNamesCzAlphaDotAndTwoMu) {
    // 2mu = 4m/(rho S c) = 4 (636636/32.2)/(0.0005909 5500 27.31) = 891.03945... (any consistent units).
    EXPECT_EQ(ErrorOf(Replace(kDerivatives, "Cz_alpha_dot: 5.896", "Cz_alpha_dot: 891.03945137791391")),
              "mirage.yaml:14:17: stability_derivatives.Cz_alpha_dot: Cz_alpha_dot = 891.039 equals 2mu = "
              "4m/(rho S c) = 891.039: m' = m - Z_wdot = 0 and the equations do not determine w_dot");
    EXPECT_EQ(ErrorOf(Replace(kDerivatives, "density: 0.0005909 slug/ft^3", "density: 0.0005909 slug")),
              "mirage.yaml:8:12: stability_derivatives.density: expected a density such as \"1.225 kg/m^3\", got "
              "\"0.0005909 slug\" (slug is a mass unit)");
}

}  // namespace

namespace {

using namespace case_text;

// The warnings a load gives, as "file:line:col: key: message".
struct Warnings {
    std::vector<std::string> texts;
    phugoid::io::WarningScope scope{[this](const InputError& w) { texts.push_back(w.what()); }};
};

// Defect: CL_alpha 0.0384615 (meant per degree) was silently taken per radian.
TEST(CaseSchemaWarnings, BareLiftSlopePlausiblePerDegreeWarnsAndStaysPerRadian) {
    Warnings w;
    const Case c = Load(Replace(kMirage, "0.0384615 /deg", "0.0384615") + kCondition);
    ASSERT_EQ(w.texts.size(), 1u);
    EXPECT_EQ(w.texts[0],
              "mirage.yaml:5:13: aircraft.CL_alpha: \"0.0384615\" is read in SI units as 0.0384615 /rad, outside the "
              "plausible 1 to 10 /rad; did you mean \"0.0384615 /deg\"?");
    EXPECT_DOUBLE_EQ(c.aircraft->CL_alpha_per_rad, 0.0384615);
}

// Defect: gamma 1 and thrust_angle 1 (57.3 deg) were taken silently.
TEST(CaseSchemaWarnings, BareAngleOverThirtyFiveDegreesWarnsWithTheDegreeReading) {
    Warnings w;
    const Case c = Load(Replace(kMirage, "  engine:", "  thrust_angle: 1\n  engine:") + kCondition +
                        "perturbations:\n  - {dV: 2 m/s, gamma: 0.7}\n");
    ASSERT_EQ(w.texts.size(), 2u);
    EXPECT_EQ(w.texts[0],
              "mirage.yaml:9:17: aircraft.thrust_angle: \"1\" is read in SI units as 1 rad (57.2958 deg), outside the "
              "plausible ±35 deg; did you mean \"1 deg\"?");
    EXPECT_EQ(w.texts[1],
              "mirage.yaml:15:24: perturbations[1].gamma: \"0.7\" is read in SI units as 0.7 rad (40.107 deg), outside "
              "the plausible ±35 deg; did you mean \"0.7 deg\"?");
    EXPECT_DOUBLE_EQ(c.aircraft->thrust_angle_rad, 1.0);
    EXPECT_DOUBLE_EQ(c.perturbations[0].gamma_rad, 0.7);
}

TEST(CaseSchemaWarnings, WarningsFromSetAreLocatedInTheSet) {
    Warnings w;
    Load(kMirage + kCondition, {Override{"aircraft.CL_alpha=0.05"}});
    ASSERT_EQ(w.texts.size(), 1u);
    EXPECT_EQ(w.texts[0].rfind("--set:1:19: aircraft.CL_alpha: \"0.05\" is read in SI units as 0.05 /rad", 0), 0u)
        << w.texts[0];
}

TEST(CaseSchemaWarnings, PlausibleBareNumbersAndUnitsDoNotWarn) {
    Warnings w;
    Load(Replace(kMirage, "0.0384615 /deg", "2.20368") + kCondition + "perturbations:\n  - {gamma: 0.01745}\n");
    Load(Replace(kMirage, "0.0384615 /deg", "0.0384615 /rad") + kCondition);  // a unit says it is meant
    Load(Replace(kMirage, "0.0384615 /deg", "0.2") + kCondition);  // not plausible per degree either (11.5 /rad)
    EXPECT_TRUE(w.texts.empty()) << w.texts.front();
}

// Defect: alpha_max 26 (meant in degrees) was rejected without saying a bare number is radians.
TEST(CaseSchemaWarnings, RejectedBareAngleSaysItIsRadians) {
    EXPECT_EQ(ErrorOf(Replace(kMirage, "26 deg", "26") + kCondition),
              "mirage.yaml:8:14: aircraft.alpha_max: expected an angle such as \"2 deg\", got \"26\" (must be "
              "strictly between -90 deg and 90 deg; a bare number is radians: did you mean \"26 deg\"?)");
    EXPECT_EQ(ErrorOf(Replace(kMirage, "26 deg", "100") + kCondition).find("did you mean"), std::string::npos);
}

TEST(CaseSchemaWarnings, ShippedConfigsDoNotWarn) {
    Warnings w;
    const auto path = [](const char* name) { return std::string(PHUGOID_SOURCE_DIR) + "/configs/" + name; };
    for (const char* name : {"mirage-iii.yaml", "mirage-iii-12km.yaml", "mirage-iii-constant-density.yaml",
                             "airbus-linear.yaml"}) {
        load_case({{path(name)}}, {});
    }
    load_case({{path("mirage-iii-aircraft.yaml")}, {path("sea-level-200mps.yaml")}}, {});
    EXPECT_TRUE(w.texts.empty()) << w.texts.front();
}

// The defaults `phugoid keys` prints are the values a case without the key gets.
template <class T>
void ExpectDefaultsAreTheLoadedValues(std::span<const phugoid::io::Field<T>> fields, const T& loaded) {
    for (const auto& f : fields) {
        const bool has_default = !f.default_text.empty() && f.default_text != "none";
        if (f.presence == phugoid::io::Presence::required || !has_default) continue;
        const auto parsed = phugoid::io::parse_quantity(f.default_text, f.dimension);
        ASSERT_TRUE(parsed.quantity) << f.key << ": " << parsed.error;
        std::visit(
            [&](auto member) {
                const auto& value = loaded.*member;
                if constexpr (std::is_same_v<std::decay_t<decltype(value)>, double>) {
                    EXPECT_DOUBLE_EQ(value, parsed.quantity->value_si) << f.key;
                } else {
                    ADD_FAILURE() << f.key << " has a default but is optional in Case";
                }
            },
            f.member);
    }
}

TEST(CaseSchemaDocs, DefaultsAreTheLoadedValues) {
    const Case c = Load(kMirage + kCondition);
    ExpectDefaultsAreTheLoadedValues(phugoid::io::aircraft_fields(), *c.aircraft);
    ExpectDefaultsAreTheLoadedValues(phugoid::io::condition_fields(), *c.condition);
    const Case airbus = Load("linear_model: {speed: 200, U_V: 0, U_H: 0, U_gamma: 0, Gamma_V: 0, Gamma_H: 0}\n");
    ExpectDefaultsAreTheLoadedValues(phugoid::io::linear_model_fields(), *airbus.linear_model);
}

TEST(CaseSchemaDocs, EveryKeyOfEveryMappingIsDocumented) {
    const std::vector<phugoid::io::KeyDoc> docs = phugoid::io::key_docs();
    const auto documented = [&](const std::string& path) {
        for (const auto& d : docs) {
            if (d.path == path) return !d.meaning.empty();
        }
        return false;
    };
    for (const auto k : phugoid::io::top_level_keys()) {
        // flight_test and simulate are maps their commands read (io/flight_test.hpp), documented in
        // docs/identify.md rather than key by key.
        if (k != "aircraft" && k != "condition" && k != "perturbations" && k != "linear_model" &&
            k != "stability_derivatives" && k != "dimensional_derivatives" && k != "flying_qualities" &&
            k != "flight_test" && k != "simulate") {
            EXPECT_TRUE(documented(std::string(k))) << k;
        }
    }
    for (const auto k : phugoid::io::aircraft_keys()) EXPECT_TRUE(documented("aircraft." + std::string(k))) << k;
    for (const auto k : phugoid::io::engine_keys()) EXPECT_TRUE(documented("aircraft.engine." + std::string(k))) << k;
    for (const auto k : phugoid::io::condition_keys()) EXPECT_TRUE(documented("condition." + std::string(k))) << k;
    for (const auto k : phugoid::io::linear_model_keys()) {
        EXPECT_TRUE(documented("linear_model." + std::string(k))) << k;
    }
    for (const char* k : {"dV", "dV_hat", "dH", "gamma"}) EXPECT_TRUE(documented(std::string("perturbations[].") + k));
    for (const auto& f : phugoid::io::stability_derivative_fields())
        EXPECT_TRUE(documented("stability_derivatives." + std::string(f.key))) << f.key;
    for (const auto k : phugoid::io::dimensional_derivative_keys())
        EXPECT_TRUE(documented("dimensional_derivatives." + std::string(k))) << k;
    EXPECT_TRUE(documented("flying_qualities.category"));
    EXPECT_TRUE(documented("flying_qualities.class"));
    // name, aircraft (9 + engine 2 + pitch 13), condition 6, perturbations 4, linear_model 11,
    // stability_derivatives 17 + the 6 control derivatives, dimensional_derivatives (axes, 5 trim
    // keys, 15 derivatives), flying_qualities 2.
    EXPECT_EQ(docs.size(), 1 + 9 + 2 + 13 + 6 + 4 + 11 + 17 + 6 + 1 + 5 + 15 + 2u);
}

// Defect: the output prints U_V in 1/s and Gamma_H in 1/(m s), but a case file could not say so.
TEST(CaseSchema, LinearModelEntriesTakeTheOutputsUnits) {
    const Case c = Load(
        "linear_model:\n  speed: 200 m/s\n  U_V: -5.88707e-3 1/s\n  U_H: 0 1/(m s)\n  U_gamma: -4.90333e-2 1/s\n"
        "  Gamma_V: 9.74698e-2 1/s\n  Gamma_H: -5.90646e-6 1/(m s)\n");
    EXPECT_DOUBLE_EQ(c.linear_model->U_V, -5.88707e-3);
    EXPECT_DOUBLE_EQ(c.linear_model->Gamma_H, -5.90646e-6);
}

}  // namespace
