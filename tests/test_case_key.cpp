// The keys a sweep varies, compiled from the schema: what kind of value each takes, and setting a
// value on a case as --set KEY=VALUE would.
#include <gtest/gtest.h>

#include <string>

#include "case_text.hpp"
#include "io/case_key.hpp"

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

}  // namespace
