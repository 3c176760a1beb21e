// The keys a sweep varies, compiled from the schema: what kind of value each takes, and setting a
// value on a case as --set KEY=VALUE would.
#include <gtest/gtest.h>

#include <string>

#include "case_text.hpp"
#include "io/case_key.hpp"
#include "io/sweep_spec.hpp"

namespace {

using namespace case_text;
using phugoid::io::CaseKey;
using phugoid::io::compile_key;
using phugoid::io::Dimension;
using phugoid::io::Location;

const Location kWhere{"--vary", 1, 1};

TEST(CaseKey, KindAndDimensionComeFromTheSchema) {
    const Case base = Load(kMirage + kCondition);
    EXPECT_EQ(compile_key(base, "name", kWhere).kind(), CaseKey::Kind::name);
    EXPECT_EQ(compile_key(base, "aircraft.engine", kWhere).kind(), CaseKey::Kind::engine);
    EXPECT_EQ(compile_key(base, "condition.atmosphere", kWhere).kind(), CaseKey::Kind::atmosphere);
    EXPECT_FALSE(compile_key(base, "aircraft.engine", kWhere).dimension());
    const CaseKey altitude = compile_key(base, "condition.altitude", kWhere);
    EXPECT_EQ(altitude.kind(), CaseKey::Kind::quantity);
    EXPECT_EQ(altitude.dimension(), Dimension::length);
    EXPECT_EQ(compile_key(base, "aircraft.wing_area", kWhere).dimension(), Dimension::area);
    EXPECT_EQ(compile_key(base, "aircraft.engine", kWhere).example_list(), "rocket,ramjet,subsonic_jet");
}

TEST(CaseKey, SetsAsSetWould) {
    Case c = Load(kMirage + kCondition);
    compile_key(c, "aircraft.mass", kWhere).set(c, 8000.0);
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 8000.0);
    const CaseKey mach = compile_key(c, "condition.mach", kWhere);
    mach.set(c, mach.parse("0.8", kWhere));
    EXPECT_FALSE(c.condition->speed_mps);  // as --set condition.mach=0.8 drops the speed
    EXPECT_DOUBLE_EQ(*c.condition->mach, 0.8);
    const CaseKey engine = compile_key(c, "aircraft.engine", kWhere);
    engine.set(c, engine.parse("turbofan", kWhere));
    EXPECT_EQ(c.aircraft->engine.n_V, -0.5);
    EXPECT_EQ(c.aircraft->engine.n_rho, 1.0);
    EXPECT_TRUE(compile_key(c, "condition.altitude", kWhere).accepts(84852.0));
    EXPECT_FALSE(compile_key(c, "condition.altitude", kWhere).accepts(84853.0));
}

TEST(CaseKey, UnknownKeySuggestsFromTheSchema) {
    const Case base = Load(kMirage + kCondition);
    try {
        compile_key(base, "aircraft.wing_aera", kWhere);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), ("--vary:1:10: aircraft.wing_aera: unknown key; did you mean \"wing_area\"? " +
                                kValidKeys).c_str());
    }
}

std::string CompileError(const Case& base, const std::string& key) {
    try {
        compile_key(base, key, kWhere);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

const std::string kPitchKeys = "  chord: 5 m\n  pitch_inertia: 60000 kg m^2\n  Cm_alpha: -0.5 /rad\n  Cm_q: -10\n";

TEST(CaseKey, EveryPitchKeyIsVariedAsSetWould) {
    Case c = Load(kMirage + kPitchKeys + "  Cm_delta: -1\n" + kCondition);
    for (const auto& [key, dimension] : std::vector<std::pair<std::string, Dimension>>{
             {"chord", Dimension::length}, {"pitch_inertia", Dimension::moment_of_inertia},
             {"Cm_alpha", Dimension::per_angle}, {"Cm_q", Dimension::per_angle}, {"Cm0", Dimension::dimensionless},
             {"Cm_alpha_dot", Dimension::per_angle}, {"CL_q", Dimension::per_angle},
             {"CL_alpha_dot", Dimension::per_angle}, {"CL_delta", Dimension::per_angle},
             {"Cm_delta", Dimension::per_angle}, {"CL_M", Dimension::dimensionless},
             {"CD_M", Dimension::dimensionless}, {"Cm_M", Dimension::dimensionless}}) {
        const CaseKey k = compile_key(c, "aircraft." + key, kWhere);
        EXPECT_EQ(k.kind(), CaseKey::Kind::quantity) << key;
        EXPECT_EQ(k.dimension(), dimension) << key;
    }
    const CaseKey cm_alpha = compile_key(c, "aircraft.Cm_alpha", kWhere);
    cm_alpha.set(c, cm_alpha.parse("-0.02 /deg", kWhere));
    EXPECT_DOUBLE_EQ(c.aircraft->pitch->Cm_alpha, -0.02 / deg);
    compile_key(c, "aircraft.pitch_inertia", kWhere).set(c, 7e4);
    EXPECT_DOUBLE_EQ(c.aircraft->pitch->pitch_inertia_kg_m2, 7e4);
    EXPECT_FALSE(compile_key(c, "aircraft.Cm_delta", kWhere).accepts(0.0));
    EXPECT_FALSE(compile_key(c, "aircraft.chord", kWhere).accepts(-1.0));
}

TEST(CaseKey, VaryCmAlphaSweepParsesAndSets) {
    Case c = Load(kMirage + kPitchKeys + kCondition);
    const phugoid::io::SweepAxis axis = phugoid::io::parse_vary(c, "aircraft.Cm_alpha=-1:-0.5:0.25 /rad");
    ASSERT_TRUE(axis.range);
    EXPECT_EQ(axis.key.path(), "aircraft.Cm_alpha");
    EXPECT_DOUBLE_EQ(axis.range->at(1) * axis.to_si, -0.75);
    axis.key.set(c, axis.range->at(2) * axis.to_si);
    EXPECT_DOUBLE_EQ(c.aircraft->pitch->Cm_alpha, -0.5);
    const phugoid::io::SweepAxis in_deg = phugoid::io::parse_vary(c, "aircraft.Cm_q=-0.2,-0.1 /deg");
    ASSERT_EQ(in_deg.values.size(), 2u);
    EXPECT_DOUBLE_EQ(in_deg.values[0].number, -0.2 / deg);
}

TEST(CaseKey, PitchKeysNeedPitchData) {
    EXPECT_EQ(CompileError(Load(kMirage + kCondition), "aircraft.Cm_alpha"),
              "--vary:1:10: aircraft.Cm_alpha: the aircraft has no pitch data: give chord, pitch_inertia, Cm_alpha "
              "and Cm_q to vary its pitch keys");
    EXPECT_EQ(CompileError(Load(kMirage + kPitchKeys + kCondition), "aircraft.Cm0"),
              "--vary:1:10: aircraft.Cm0: needs \"Cm_delta\": the aircraft's moment is taken as trimmed");
}

TEST(CaseKey, StabilityDerivativesAreVaried) {
    Case c = Load(
        "stability_derivatives: {mass: 1e5, wing_area: 500, chord: 8, pitch_inertia: 1e7, speed: 200, "
        "density: 0.4, Cx_u: -0.1, Cx_alpha: 0.2, Cz_u: -0.1, Cz_alpha: -5, Cz_q: -6, Cz_alpha_dot: 6, "
        "Cm_u: 0.1, Cm_alpha: -1, Cm_q: -20, Cm_alpha_dot: -6}\n");
    const CaseKey cm_q = compile_key(c, "stability_derivatives.Cm_q", kWhere);
    EXPECT_EQ(cm_q.dimension(), Dimension::per_angle);
    cm_q.set(c, cm_q.parse("-25", kWhere));
    EXPECT_DOUBLE_EQ(c.stability_derivatives->Cm_q, -25.0);
    EXPECT_EQ(compile_key(c, "stability_derivatives.density", kWhere).dimension(), Dimension::density);
    EXPECT_EQ(CompileError(c, "aircraft.mass"),
              "--vary:1:1: aircraft: the case is given as stability_derivatives: vary one of its keys");
    EXPECT_EQ(CompileError(Load(kMirage + kCondition), "stability_derivatives.Cm_q"),
              "--vary:1:1: stability_derivatives: the case is not given as stability_derivatives");
}

}  // namespace
