// The --vary keys and SPECs (io/sweep_spec.hpp), compiled against the loader's schema: units,
// presets, decimal ranges, and errors that name the argument and the problem.
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "core/case.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/sweep_spec.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

using namespace phugoid;

const Case& mirage_case() {
    static const Case c = io::load_case({{config("mirage-iii.yaml")}}, {});
    return c;
}

TEST(SweepSpec, RangeWithUnitIsConvertedAsTheLoaderConvertsIt) {
    const io::SweepAxis axis = io::parse_vary(mirage_case(), "condition.altitude=0:40000:1000 ft");
    ASSERT_EQ(axis.size(), 41u);
    Case c = mirage_case();
    axis.set(c, 30);
    // What --set condition.altitude="30000 ft" gives.
    const Case expected = io::load_case({{config("mirage-iii.yaml")}}, {{"condition.altitude=30000 ft"}});
    EXPECT_EQ(c.condition->altitude_m, expected.condition->altitude_m);
    EXPECT_EQ(c.condition->altitude_m, 9144.0);
    EXPECT_EQ(std::get<double>(axis.column(30)), 9144.0);  // the column is in SI
}

TEST(SweepSpec, ListsTakeAUnitAfterTheLastItemOrOnEachItem) {
    const io::SweepAxis after = io::parse_vary(mirage_case(), "condition.altitude=0, 3000,6000 ft");
    ASSERT_EQ(after.size(), 3u);
    EXPECT_EQ(after.values[1].number, 3000 * 0.3048);
    EXPECT_EQ(after.values[2].number, 6000 * 0.3048);
    const io::SweepAxis each = io::parse_vary(mirage_case(), "condition.altitude=3000 ft,2 km,500");
    ASSERT_EQ(each.size(), 3u);
    EXPECT_EQ(each.values[0].number, 3000 * 0.3048);
    EXPECT_EQ(each.values[1].number, 2000.0);
    EXPECT_EQ(each.values[2].number, 500.0);
}

TEST(SweepSpec, EnginePresetsAndExplicitExponents) {
    const io::SweepAxis axis =
        io::parse_vary(mirage_case(), "aircraft.engine=rocket,{n_V: -0.5, n_rho: 0.75},turboprop");
    ASSERT_EQ(axis.size(), 3u);
    EXPECT_EQ(axis.values[0].engine.preset, "rocket");
    EXPECT_EQ(axis.values[1].engine.n_V, -0.5);
    EXPECT_EQ(axis.values[1].engine.n_rho, 0.75);
    EXPECT_EQ(axis.values[2].engine.n_V, -1.0);
    EXPECT_EQ(std::get<std::string>(axis.column(0)), "rocket");
    EXPECT_EQ(std::get<std::string>(axis.column(1)), "{n_V: -0.5, n_rho: 0.75}");
    Case c = mirage_case();
    axis.set(c, 1);
    EXPECT_EQ(c.aircraft->engine.n_rho, 0.75);
    EXPECT_TRUE(c.aircraft->engine.preset.empty());
}

TEST(SweepSpec, SpeedDropsMachAsSetDoes) {
    const Case by_mach = io::load_case({{config("mirage-iii.yaml")}}, {{"condition.mach=0.5"}});
    const io::SweepAxis axis = io::parse_vary(by_mach, "condition.speed=180,200");
    Case c = by_mach;
    axis.set(c, 1);
    EXPECT_EQ(c.condition->speed_mps, 200.0);
    EXPECT_FALSE(c.condition->mach.has_value());
    const io::SweepAxis mach = io::parse_vary(mirage_case(), "condition.mach=0.5:0.7:0.1");
    Case d = mirage_case();
    mach.set(d, 2);
    EXPECT_EQ(d.condition->mach, 0.5 + 2 * 0.1);
    EXPECT_FALSE(d.condition->speed_mps.has_value());
}

// The ranges through --vary: the decimal values as written, only then in SI.
TEST(SweepSpec, RangeValuesAreTheDecimalsAsWrittenThenConverted) {
    const io::SweepAxis km = io::parse_vary(mirage_case(), "condition.altitude=1.7:12.2:0.3 km");
    ASSERT_EQ(km.size(), 36u);
    EXPECT_EQ(km.in_unit(31), 11.0);
    EXPECT_EQ(std::get<double>(km.column(31)), 11000.0);  // not 10999.999999999998
    Case c = mirage_case();
    km.set(c, 31);
    EXPECT_EQ(c.condition->altitude_m, 11000.0);
    EXPECT_EQ(std::get<double>(km.column(35)), 12200.0);

    const Case navion = io::load_case({{config("navion.yaml")}}, {});
    const io::SweepAxis cm = io::parse_vary(navion, "aircraft.Cm_alpha=-0.4:0.4:0.1");
    ASSERT_EQ(cm.size(), 9u);
    const double expected[] = {-0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4};
    for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(std::get<double>(cm.column(i)), expected[i]) << i;
    Case n = navion;
    cm.set(n, 4);
    EXPECT_EQ(n.aircraft->pitch->Cm_alpha, 0.0);
    // -0.3 + 3 x 0.1 is 5.551115123125783e-17 in doubles.
    EXPECT_EQ(std::get<double>(io::parse_vary(navion, "aircraft.Cm_alpha=-0.3:0.3:0.1").column(3)), 0.0);

    const io::SweepAxis tenths = io::parse_vary(mirage_case(), "condition.isa_offset=0:1:0.1");
    ASSERT_EQ(tenths.size(), 11u);
    const double tenths_expected[] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
    for (std::size_t i = 0; i < 11; ++i) EXPECT_EQ(std::get<double>(tenths.column(i)), tenths_expected[i]) << i;

    const Case airbus = io::load_case({{config("airbus-linear.yaml")}}, {});
    const io::SweepAxis gamma = io::parse_vary(airbus, "linear_model.Gamma_H=-6e-6:-5e-6:5e-7");
    ASSERT_EQ(gamma.size(), 3u);
    EXPECT_EQ(std::get<double>(gamma.column(1)), -5.5e-6);
    const io::SweepAxis exponent = io::parse_vary(mirage_case(), "condition.speed=+1.5E2:1.6e+2:.25 kt");
    ASSERT_EQ(exponent.size(), 41u);
    EXPECT_EQ(exponent.in_unit(3), 150.75);
    const Case set = io::load_case({{config("mirage-iii.yaml")}}, {{"condition.speed=150.75 kt"}});
    EXPECT_EQ(std::get<double>(exponent.column(3)), *set.condition->speed_mps);  // as --set "150.75 kt"
}

TEST(SweepSpec, RangeBeyondTheDecimalWholeNumbersSumsDoubles) {
    // 19 decimals of the start make the step 5e18 units of 1e-19: past 2^62, the old sum.
    const io::SweepAxis axis = io::parse_vary(mirage_case(), "condition.isa_offset=0.1234567890123456789:1:0.5");
    ASSERT_EQ(axis.size(), 2u);
    EXPECT_LT(axis.range->places, 0);
    EXPECT_EQ(std::get<double>(axis.column(1)), 0.1234567890123456789 + 1.0 * 0.5);
}

// Each error names the argument and says what is wrong.
void expect_vary_error(const std::string& argument, const std::string& message, const Case& base = mirage_case()) {
    try {
        io::parse_vary(base, argument);
        ADD_FAILURE() << argument << ": no error";
    } catch (const io::InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(message), std::string::npos) << argument << ": " << what;
        EXPECT_NE(what.find("(in --vary \"" + argument + "\")"), std::string::npos) << what;
        EXPECT_EQ(what.rfind("--vary:1:", 0), 0u) << what;
    }
}

TEST(SweepSpec, ErrorsNameTheArgumentAndTheProblem) {
    expect_vary_error("condition.altitud=0:100:10",
                      "--vary:1:11: condition.altitud: unknown key; did you mean \"altitude\"?");
    expect_vary_error("aircraft.wing_aera=30,40", "aircraft.wing_aera: unknown key; did you mean \"wing_area\"?");
    expect_vary_error("conditon.speed=100", "conditon: unknown key; did you mean \"condition\"?");
    expect_vary_error("condition.altitude=0:100:0", "the step of the range must be > 0, got \"0\"");
    expect_vary_error("condition.altitude=0:100:-5", "the step of the range must be > 0, got \"-5\"");
    expect_vary_error("condition.altitude=100:0:10", "empty range: the stop \"0\" is below the start \"100\"");
    expect_vary_error("condition.altitude=0:1e12:1", "the range has 1e+12 points, more than the limit of 100000000");
    expect_vary_error("condition.altitude=0:90000:1000", "got \"85000\" (the ISA is defined");
    expect_vary_error("condition.altitude=0:40000:1000 kg", "got \"0 kg\" (kg is a mass unit)");
    expect_vary_error("condition.altitude=0 ft:40000:1000", "the unit goes after the step");
    expect_vary_error("condition.altitude=a:3:1", "the start of the range: expected a number, got \"a\"");
    expect_vary_error("condition.altitude=0:3", "expected a range start:stop:step, got \"0:3\"");
    expect_vary_error("condition.altitude=", "got an empty value");
    expect_vary_error("condition.altitude=0,,3000", "empty item in the list");
    expect_vary_error("condition.altitude", "expected KEY=SPEC");
    expect_vary_error("aircraft.engine=rocket,rockit", "unknown engine preset \"rockit\"; did you mean \"rocket\"?");
    expect_vary_error("aircraft.engine=0:1:1", "takes no range start:stop:step");
    expect_vary_error("aircraft.engine.n_V=0,1", "the engine is the preset \"subsonic_jet\"");
    expect_vary_error("aircraft.mass=7000,-1 kg", "expected a mass such as \"7400 kg\", got \"-1 kg\" (must be > 0)");
    expect_vary_error("aircraft=1", "is a mapping; vary one of its keys");
    expect_vary_error("condition.altitude.x=1", "holds a value, not a mapping");
    expect_vary_error("perturbations=1", "cannot be varied");
    expect_vary_error("linear_model.U_V=1", "the case is given as aircraft and condition");
    expect_vary_error("condition.atmosphere=isa,constant_densty", "did you mean \"constant_density\"?");
}

// aircraft.k=0,4,0,5 swept 0, 4, 0 and 5: a decimal comma. A repeated value is an error, with the
// hint where the list reads as decimal commas.
TEST(SweepSpec, ARepeatedValueIsAnErrorWithTheDecimalCommaHint) {
    expect_vary_error("aircraft.k=0,4,0,5",
                      "--vary:1:16: aircraft.k: the value \"0\" is repeated in the list \"0,4,0,5\" (items 1 and 3); "
                      "use '.' for decimals, as in 0.4,0.5");
    expect_vary_error("condition.altitude=0,4,0,5 km",
                      "the value \"0 km\" is repeated in the list \"0,4,0,5 km\" (items 1 and 3); use '.' for "
                      "decimals, as in 0.4,0.5 km");
    expect_vary_error("aircraft.k=-1,25,-1,5", "use '.' for decimals, as in -1.25,-1.5");
    // Any other error of such a list gets the hint too: 0 is no Mach number.
    expect_vary_error("condition.mach=0,8,0,9", "(must be > 0); use '.' for decimals, as in 0.8,0.9");
    // Spaces after the commas: a list, no hint.
    expect_vary_error("aircraft.k=0, 4, 0, 5",
                      "the value \"0\" is repeated in the list \"0, 4, 0, 5\" (items 1 and 3)");
    for (const char* argument : {"aircraft.k=0, 4, 0, 5", "aircraft.engine=rocket,ramjet,rocket", "aircraft.k=0,4,0"}) {
        try {
            io::parse_vary(mirage_case(), argument);
            ADD_FAILURE() << argument << ": no error";
        } catch (const io::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("is repeated"), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).find("use '.'"), std::string::npos) << e.what();
        }
    }
    expect_vary_error("aircraft.engine=rocket,ramjet,rocket",
                      "--vary:1:31: aircraft.engine: the value \"rocket\" is repeated in the list");
    // The same value written two ways.
    expect_vary_error("condition.altitude=1 km,1000 m",
                      "the value \"1000 m\" is repeated in the list \"1 km,1000 m\" (items 1 and 2, the same as "
                      "\"1 km\")");
    expect_vary_error("condition.atmosphere=isa,constant_density,isa", "the value \"isa\" is repeated");
    expect_vary_error("name=A,B,A", "the value \"A\" is repeated");
    // Different values are fine, even of one engine law under two names.
    EXPECT_EQ(io::parse_vary(mirage_case(), "aircraft.engine=turboprop,piston").size(), 2u);
    EXPECT_EQ(io::parse_vary(mirage_case(), "aircraft.k=0,4,1,5").size(), 4u);
}

// condition.speed=100:200:0,5 failed on the unit ":200:0" (read as the list "100:200:0", "5").
TEST(SweepSpec, ARangeWithACommaSuggestsTheDecimalPoint) {
    expect_vary_error("condition.speed=100:200:0,5",
                      "--vary:1:26: condition.speed: a comma in the range \"100:200:0,5\" (a range takes no list); "
                      "use '.' for decimals, as in 100:200:0.5");
    expect_vary_error("condition.speed=100,5:200,5:0,5 kt", "--vary:1:20: condition.speed: a comma in the range");
    expect_vary_error("condition.speed=100,5:200,5:0,5 kt", "as in 100.5:200.5:0.5 kt");
    expect_vary_error("condition.speed=100:200:10, 300", "--vary:1:17: condition.speed: expected a range");
    expect_vary_error("condition.speed=100:200:10, 300", ", not both: got \"100:200:10, 300\"");
}

TEST(SweepSpec, LinearModelCaseTakesItsOwnKeys) {
    const Case airbus = io::load_case({{config("airbus-linear.yaml")}}, {});
    const io::SweepAxis axis = io::parse_vary(airbus, "linear_model.Gamma_H=-6e-6:-5e-6:5e-7");
    EXPECT_EQ(axis.size(), 3u);
    expect_vary_error("aircraft.mass=7000", "the case is given as a linear_model", airbus);
}

}  // namespace
