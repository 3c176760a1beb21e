// Unit conversion at the input boundary. Oracles are the exact definitions written as literals here
// (ft = 0.3048 m, kt = 1852/3600 m/s, lb = 0.45359237 kg, lbf = 4.4482216152605 N, deg = pi/180 rad),
// never the project's constants.
#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "io/input_error.hpp"
#include "io/units.hpp"

namespace {

using phugoid::io::Dimension;
using phugoid::io::parse_quantity;

constexpr double pi = 3.14159265358979323846;

double Si(std::string_view text, Dimension d) {
    const auto result = parse_quantity(text, d);
    EXPECT_TRUE(result.quantity.has_value()) << "text: " << text << ", error: " << result.error;
    return result.quantity ? result.quantity->value_si : 0.0;
}

std::string ErrorOf(std::string_view text, Dimension d) {
    const auto result = parse_quantity(text, d);
    EXPECT_FALSE(result.quantity.has_value()) << "text: " << text;
    return result.error;
}

TEST(Units, BareNumberIsSi) {
    const auto result = parse_quantity("7400", Dimension::mass);
    ASSERT_TRUE(result.quantity.has_value());
    EXPECT_DOUBLE_EQ(result.quantity->value_si, 7400.0);
    EXPECT_EQ(result.quantity->unit, "");
    EXPECT_DOUBLE_EQ(Si("-5", Dimension::speed), -5.0);
    EXPECT_DOUBLE_EQ(Si("0.4", Dimension::dimensionless), 0.4);
}

TEST(Units, UnitAsWrittenIsKept) {
    const auto result = parse_quantity("30000 ft", Dimension::length);
    ASSERT_TRUE(result.quantity.has_value());
    EXPECT_EQ(result.quantity->unit, "ft");
}

TEST(Units, Lengths) {
    EXPECT_DOUBLE_EQ(Si("12000 m", Dimension::length), 12000.0);
    EXPECT_DOUBLE_EQ(Si("12 km", Dimension::length), 12000.0);
    EXPECT_DOUBLE_EQ(Si("30000 ft", Dimension::length), 9144.0);
    EXPECT_DOUBLE_EQ(Si("1 ft", Dimension::length), 0.3048);
}

TEST(Units, Speeds) {
    EXPECT_DOUBLE_EQ(Si("200 m/s", Dimension::speed), 200.0);
    EXPECT_DOUBLE_EQ(Si("720 km/h", Dimension::speed), 200.0);
    EXPECT_DOUBLE_EQ(Si("250 kt", Dimension::speed), 250.0 * 1852.0 / 3600.0);
    EXPECT_NEAR(Si("250 kt", Dimension::speed), 128.611111111111, 1e-11);
    EXPECT_DOUBLE_EQ(Si("100 mph", Dimension::speed), 44.704);
    EXPECT_DOUBLE_EQ(Si("100 ft/s", Dimension::speed), 30.48);
}

TEST(Units, Masses) {
    EXPECT_DOUBLE_EQ(Si("7400 kg", Dimension::mass), 7400.0);
    EXPECT_DOUBLE_EQ(Si("7.4 t", Dimension::mass), 7400.0);
    EXPECT_DOUBLE_EQ(Si("16000 lb", Dimension::mass), 16000.0 * 0.45359237);
}

TEST(Units, AreasIncludingSuperscriptSpelling) {
    EXPECT_DOUBLE_EQ(Si("36 m^2", Dimension::area), 36.0);
    EXPECT_DOUBLE_EQ(Si("36 m²", Dimension::area), 36.0);
    EXPECT_DOUBLE_EQ(Si("375 ft^2", Dimension::area), 375.0 * 0.3048 * 0.3048);
    EXPECT_DOUBLE_EQ(Si("375 ft²", Dimension::area), 34.83864);
}

TEST(Units, Forces) {
    EXPECT_DOUBLE_EQ(Si("5 N", Dimension::force), 5.0);
    EXPECT_DOUBLE_EQ(Si("30 kN", Dimension::force), 30000.0);
    EXPECT_DOUBLE_EQ(Si("1 lbf", Dimension::force), 4.4482216152605);
    EXPECT_DOUBLE_EQ(Si("10000 lbf", Dimension::force), 44482.216152605);
}

TEST(Units, AnglesBareNumberIsRadians) {
    EXPECT_DOUBLE_EQ(Si("2 deg", Dimension::angle), 2.0 * pi / 180.0);
    EXPECT_DOUBLE_EQ(Si("0.5 rad", Dimension::angle), 0.5);
    EXPECT_DOUBLE_EQ(Si("0.5", Dimension::angle), 0.5);
    EXPECT_DOUBLE_EQ(Si("-90 deg", Dimension::angle), -pi / 2.0);
}

TEST(Units, PerDegreeConvertsToPerRadian) {
    EXPECT_DOUBLE_EQ(Si("0.0384615 /deg", Dimension::per_angle), 0.0384615 * 180.0 / pi);
    EXPECT_NEAR(Si("0.0384615 /deg", Dimension::per_angle), 2.20368, 1e-5);
    EXPECT_DOUBLE_EQ(Si("2.20368 /rad", Dimension::per_angle), 2.20368);
    EXPECT_DOUBLE_EQ(Si("2.20368", Dimension::per_angle), 2.20368);
}

TEST(Units, PerAngleSpellings) {
    const double per_rad = 0.1 * 180.0 / pi;
    EXPECT_DOUBLE_EQ(Si("0.1 1/deg", Dimension::per_angle), per_rad);
    EXPECT_DOUBLE_EQ(Si("0.1 deg^-1", Dimension::per_angle), per_rad);
    EXPECT_DOUBLE_EQ(Si("0.1/deg", Dimension::per_angle), per_rad);
    EXPECT_DOUBLE_EQ(Si("5.7 1/rad", Dimension::per_angle), 5.7);
    EXPECT_DOUBLE_EQ(Si("5.7 rad^-1", Dimension::per_angle), 5.7);
}

TEST(Units, TemperatureAccelerationAndTime) {
    EXPECT_DOUBLE_EQ(Si("15 K", Dimension::temperature), 15.0);
    EXPECT_DOUBLE_EQ(Si("-15", Dimension::temperature), -15.0);
    EXPECT_DOUBLE_EQ(Si("9.80665 m/s^2", Dimension::acceleration), 9.80665);
    EXPECT_DOUBLE_EQ(Si("30 s", Dimension::time), 30.0);
    EXPECT_DOUBLE_EQ(Si("20 min", Dimension::time), 1200.0);
    EXPECT_DOUBLE_EQ(Si("2 h", Dimension::time), 7200.0);
}

TEST(Units, FullModelUnitsConvertExactly) {
    // slug = lbf s^2/ft = 0.45359237 * 9.80665 / 0.3048 kg.
    EXPECT_DOUBLE_EQ(Si("1 slug", Dimension::mass), 14.59390293720636);
    EXPECT_DOUBLE_EQ(Si("32.17404855643045 lb", Dimension::mass), Si("1 slug", Dimension::mass));  // g0 in ft/s^2
    EXPECT_DOUBLE_EQ(Si("32.2 ft/s^2", Dimension::acceleration), 32.2 * 0.3048);
    EXPECT_DOUBLE_EQ(Si("9.72e6 kg m^2", Dimension::moment_of_inertia), 9.72e6);
    EXPECT_DOUBLE_EQ(Si("1 slug ft^2", Dimension::moment_of_inertia), 14.59390293720636 * 0.3048 * 0.3048);
    EXPECT_DOUBLE_EQ(Si("3000 slug ft^2", Dimension::moment_of_inertia), 4067.4538449942);
    EXPECT_DOUBLE_EQ(Si("1.225 kg/m^3", Dimension::density), 1.225);
    EXPECT_DOUBLE_EQ(Si("1 slug/ft^3", Dimension::density), 14.59390293720636 / (0.3048 * 0.3048 * 0.3048));
    EXPECT_NEAR(Si("0.0023769 slug/ft^3", Dimension::density), 1.225, 1e-4);  // sea level
}

TEST(Units, FullModelUnitsOfTheWrongKindAreNamed) {
    EXPECT_EQ(ErrorOf("3000 slug", Dimension::moment_of_inertia),
              "expected a moment of inertia such as \"9.72e6 kg m^2\" or \"3000 slug ft^2\", got \"3000 slug\" "
              "(slug is a mass unit)");
    EXPECT_EQ(ErrorOf("1.225 kg/m^2", Dimension::density),
              "expected a density such as \"1.225 kg/m^3\", got \"1.225 kg/m^2\" (unknown unit \"kg/m^2\"; use "
              "kg/m^3 or slug/ft^3)");
    EXPECT_EQ(ErrorOf("1 kg m^2", Dimension::mass),
              "expected a mass such as \"7400 kg\", got \"1 kg m^2\" (kg m^2 is a moment-of-inertia unit)");
    EXPECT_EQ(ErrorOf("1 slug/ft^3", Dimension::dimensionless),
              "expected a number, got \"1 slug/ft^3\" (slug/ft^3 is a density unit; a number takes no unit)");
    // slug is accepted but not listed, so the mass list of messages is the one it always was.
    EXPECT_EQ(ErrorOf("7400 kgs", Dimension::mass),
              "expected a mass such as \"7400 kg\", got \"7400 kgs\" (unknown unit \"kgs\"; use kg, t or lb)");
    EXPECT_EQ(ErrorOf("1 ft/s", Dimension::acceleration),
              "expected an acceleration such as \"9.80665 m/s^2\", got \"1 ft/s\" (ft/s is a speed unit)");
}

TEST(Units, SpacingIsFlexible) {
    EXPECT_DOUBLE_EQ(Si("200m/s", Dimension::speed), 200.0);
    EXPECT_DOUBLE_EQ(Si("  200   m/s  ", Dimension::speed), 200.0);
    EXPECT_DOUBLE_EQ(Si("200\tm/s", Dimension::speed), 200.0);
}

TEST(Units, NumberForms) {
    EXPECT_DOUBLE_EQ(Si("+5 m", Dimension::length), 5.0);
    EXPECT_DOUBLE_EQ(Si("1e-3 kt", Dimension::speed), 1e-3 * 1852.0 / 3600.0);
    EXPECT_DOUBLE_EQ(Si("2.5E3 m", Dimension::length), 2500.0);
    EXPECT_DOUBLE_EQ(Si(".5", Dimension::dimensionless), 0.5);
    EXPECT_DOUBLE_EQ(Si("-.5 deg", Dimension::angle), -0.5 * pi / 180.0);
}

TEST(Units, RejectsMalformedSigns) {
    EXPECT_EQ(ErrorOf("++5 m", Dimension::length), "expected a length such as \"12000 m\", got \"++5 m\"");
    EXPECT_EQ(ErrorOf("+-5 m", Dimension::length), "expected a length such as \"12000 m\", got \"+-5 m\"");
    EXPECT_EQ(ErrorOf("+", Dimension::length), "expected a length such as \"12000 m\", got \"+\"");
}

TEST(Units, RejectsNonFiniteNumbers) {
    for (const char* text : {"nan", "NaN", ".nan", ".NaN", "inf", "-inf", "+.inf", "-.Inf", "infinity", "nan kg"}) {
        EXPECT_EQ(ErrorOf(text, Dimension::mass),
                  std::string("expected a mass such as \"7400 kg\", got \"") + text + "\" (not a finite number)");
    }
}

TEST(Units, RejectsOverflow) {
    EXPECT_EQ(ErrorOf("1e999", Dimension::length),
              "expected a length such as \"12000 m\", got \"1e999\" (the number is out of range)");
    EXPECT_EQ(ErrorOf("1e308 km", Dimension::length),
              "expected a length such as \"12000 m\", got \"1e308 km\" (the number is out of range)");
}

TEST(Units, RejectsEmptyText) {
    EXPECT_EQ(ErrorOf("", Dimension::length), "expected a length such as \"12000 m\", got an empty value");
    EXPECT_EQ(ErrorOf("   ", Dimension::length), "expected a length such as \"12000 m\", got an empty value");
}

TEST(Units, RejectsWordsAndCommaDecimals) {
    EXPECT_EQ(ErrorOf("heavy", Dimension::mass), "expected a mass such as \"7400 kg\", got \"heavy\"");
    EXPECT_EQ(ErrorOf("kg 7400", Dimension::mass), "expected a mass such as \"7400 kg\", got \"kg 7400\"");
    EXPECT_EQ(ErrorOf("true", Dimension::dimensionless), "expected a number, got \"true\"");
    EXPECT_EQ(ErrorOf("0,4", Dimension::dimensionless),
              "expected a number, got \"0,4\" (use '.' as the decimal separator)");
}

TEST(Units, RejectsTrailingJunk) {
    EXPECT_EQ(ErrorOf("12 m x", Dimension::length),
              "expected a length such as \"12000 m\", got \"12 m x\" (unknown unit \"m x\"; use m, km or ft)");
    EXPECT_EQ(ErrorOf("1.5.5", Dimension::length),
              "expected a length such as \"12000 m\", got \"1.5.5\" (unknown unit \".5\"; use m, km or ft)");
}

TEST(Units, WrongDimensionNamesTheUnitKind) {
    EXPECT_EQ(ErrorOf("200 m/s", Dimension::length),
              "expected a length such as \"12000 m\", got \"200 m/s\" (m/s is a speed unit)");
    EXPECT_EQ(ErrorOf("2 deg", Dimension::per_angle),
              "expected a lift-curve slope such as \"0.0384615 /deg\" or \"2.20368 /rad\", got \"2 deg\" "
              "(deg is an angle unit)");
    EXPECT_EQ(ErrorOf("36 m^2", Dimension::mass),
              "expected a mass such as \"7400 kg\", got \"36 m^2\" (m^2 is an area unit)");
    EXPECT_EQ(ErrorOf("0.015 kg", Dimension::dimensionless),
              "expected a number, got \"0.015 kg\" (kg is a mass unit; a number takes no unit)");
}

TEST(Units, UnknownUnitListsTheAcceptedOnes) {
    EXPECT_EQ(ErrorOf("200 nmi/h", Dimension::speed),
              "expected a speed such as \"200 m/s\", got \"200 nmi/h\" (unknown unit \"nmi/h\"; "
              "use m/s, km/h, kt, mph or ft/s)");
    EXPECT_EQ(ErrorOf("15 degC", Dimension::temperature),
              "expected a temperature difference such as \"15 K\", got \"15 degC\" (unknown unit \"degC\"; use K)");
    EXPECT_EQ(ErrorOf("0.1 /min", Dimension::per_angle),
              "expected a lift-curve slope such as \"0.0384615 /deg\" or \"2.20368 /rad\", got \"0.1 /min\" "
              "(unknown unit \"/min\"; use /deg or /rad)");
}

TEST(Units, UnitsAreCaseSensitive) {
    EXPECT_EQ(ErrorOf("7400 Kg", Dimension::mass),
              "expected a mass such as \"7400 kg\", got \"7400 Kg\" (unknown unit \"Kg\"; use kg, t or lb)");
}

TEST(Units, DescribeGivesAnExample) {
    using phugoid::io::describe;
    EXPECT_EQ(describe(Dimension::area), "an area such as \"36 m^2\"");
    EXPECT_EQ(describe(Dimension::speed), "a speed such as \"200 m/s\"");
    EXPECT_EQ(describe(Dimension::mass), "a mass such as \"7400 kg\"");
    EXPECT_EQ(describe(Dimension::angle), "an angle such as \"2 deg\"");
    EXPECT_EQ(describe(Dimension::per_angle), "a lift-curve slope such as \"0.0384615 /deg\" or \"2.20368 /rad\"");
    EXPECT_EQ(describe(Dimension::temperature), "a temperature difference such as \"15 K\"");
    EXPECT_EQ(describe(Dimension::acceleration), "an acceleration such as \"9.80665 m/s^2\"");
    EXPECT_EQ(describe(Dimension::length), "a length such as \"12000 m\"");
    EXPECT_EQ(describe(Dimension::time), "a time such as \"20 min\"");
    EXPECT_EQ(describe(Dimension::dimensionless), "a number");
}

TEST(InQuotes, EscapesQuotesControlBytesAndInvalidUtf8) {
    using phugoid::io::in_quotes;
    EXPECT_EQ(in_quotes("36 m^2"), "\"36 m^2\"");
    EXPECT_EQ(in_quotes("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(in_quotes(std::string("a\0b\tc\n", 6)), "\"a\\x00b\\tc\\n\"");
    EXPECT_EQ(in_quotes("m² \xff"), "\"m² \\xFF\"");
}

TEST(InQuotes, CutsLongText) {
    const std::string shown = phugoid::io::in_quotes(std::string(200, 'x'));
    EXPECT_EQ(shown, "\"" + std::string(80, 'x') + "...\"");
}

}  // namespace

namespace {

// The spellings people write, and JSBSim's upper-case ones (defect: "200 kts" and "16000 lbs" were unknown units).
TEST(Units, UsualSpellingsConvertExactly) {
    const double kt = 1852.0 / 3600.0, lb = 0.45359237, ft = 0.3048;
    EXPECT_DOUBLE_EQ(Si("200 kts", Dimension::speed), 200.0 * kt);
    EXPECT_DOUBLE_EQ(Si("200 knots", Dimension::speed), 200.0 * kt);
    EXPECT_DOUBLE_EQ(Si("200 KTS", Dimension::speed), 200.0 * kt);
    EXPECT_DOUBLE_EQ(Si("500 FT/SEC", Dimension::speed), 500.0 * ft);
    EXPECT_DOUBLE_EQ(Si("16000 lbs", Dimension::mass), 16000.0 * lb);
    EXPECT_DOUBLE_EQ(Si("16000 LBS", Dimension::mass), 16000.0 * lb);
    EXPECT_DOUBLE_EQ(Si("375 ft2", Dimension::area), 375.0 * ft * ft);
    EXPECT_DOUBLE_EQ(Si("375 FT2", Dimension::area), 375.0 * ft * ft);
    EXPECT_DOUBLE_EQ(Si("36 m2", Dimension::area), 36.0);
    EXPECT_DOUBLE_EQ(Si("36 m²", Dimension::area), 36.0);
    EXPECT_DOUBLE_EQ(Si("30000 FT", Dimension::length), 30000.0 * ft);
    EXPECT_DOUBLE_EQ(Si("2 °", Dimension::angle), 2.0 * pi / 180.0);
    EXPECT_DOUBLE_EQ(Si("2°", Dimension::angle), 2.0 * pi / 180.0);
    EXPECT_DOUBLE_EQ(Si("2.2 1/rad", Dimension::per_angle), 2.2);
    EXPECT_DOUBLE_EQ(Si("2.2 rad^-1", Dimension::per_angle), 2.2);
}

// A linear model's entries take the units the output prints them in (defect: "-5.88707e-3 1/s" was rejected).
TEST(Units, LinearModelRatesTakeTheOutputsUnits) {
    EXPECT_DOUBLE_EQ(Si("-5.88707e-3 1/s", Dimension::per_time), -5.88707e-3);
    EXPECT_DOUBLE_EQ(Si("-5.90646e-6 1/(m s)", Dimension::per_length_time), -5.90646e-6);
    EXPECT_DOUBLE_EQ(Si("-5.88707e-3", Dimension::per_time), -5.88707e-3);
    EXPECT_EQ(ErrorOf("0.1 1/(m s)", Dimension::per_time),
              "expected a number, got \"0.1 1/(m s)\" (1/(m s) is a per-length-time unit)");
}

// Defect: "7,4 t" said "unknown unit \",4 t\"" and "0,015" said "a number takes no unit".
TEST(Units, DecimalCommaSaysUseAPoint) {
    EXPECT_EQ(ErrorOf("7,4 t", Dimension::mass),
              "expected a mass such as \"7400 kg\", got \"7,4 t\" (use '.' as the decimal separator)");
    EXPECT_EQ(ErrorOf("0,015", Dimension::dimensionless),
              "expected a number, got \"0,015\" (use '.' as the decimal separator)");
    EXPECT_EQ(ErrorOf("0,5", Dimension::time),
              "expected a time such as \"20 min\", got \"0,5\" (use '.' as the decimal separator)");
    EXPECT_EQ(ErrorOf("1,", Dimension::time),
              "expected a time such as \"20 min\", got \"1,\" (unknown unit \",\"; use s, min or h)");
}

// Defect: "speed: 0.6 mach" said only "unknown unit".
TEST(Units, MachAsASpeedPointsToConditionMach) {
    EXPECT_EQ(ErrorOf("0.6 mach", Dimension::speed),
              "expected a speed such as \"200 m/s\", got \"0.6 mach\" (a Mach number is not a speed: give it as "
              "condition.mach, e.g. \"mach: 0.6\")");
    EXPECT_NE(ErrorOf("0.6 Mach", Dimension::speed).find("condition.mach"), std::string::npos);
}

TEST(Units, TableHasOneSpellingOnceAndAListedUnitPerKind) {
    using phugoid::io::unit_spellings;
    for (const Dimension d : phugoid::io::dimensions()) {
        bool listed = d == Dimension::dimensionless;
        for (const auto& u : unit_spellings()) listed = listed || (u.dimension == d && u.listed);
        EXPECT_TRUE(listed) << phugoid::io::dimension_name(d);
    }
    for (std::size_t i = 0; i < unit_spellings().size(); ++i) {
        for (std::size_t j = i + 1; j < unit_spellings().size(); ++j) {
            EXPECT_NE(unit_spellings()[i].symbol, unit_spellings()[j].symbol);
        }
        // Each spelling reads back through the parser with its own factor.
        const auto& u = unit_spellings()[i];
        EXPECT_DOUBLE_EQ(Si("1 " + std::string(u.symbol), u.dimension), u.to_si) << u.symbol;
    }
}

TEST(Units, EachUnitHasOneColumnNameOfLettersDigitsAndUnderscores) {
    // A sweep's KEY_UNIT column: condition.speed_kmh, never condition.speed_km/h; the spellings of a
    // unit (the same kind and factor) share the name, and two units of a kind never do.
    using phugoid::io::unit_spellings;
    for (const auto& u : unit_spellings()) {
        EXPECT_FALSE(u.column.empty()) << u.symbol;
        EXPECT_EQ(u.column.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_"),
                  std::string_view::npos)
            << u.symbol << ": " << u.column;
        EXPECT_EQ(phugoid::io::unit_column_name(u.symbol), u.column) << u.symbol;
        for (const auto& v : unit_spellings()) {
            if (u.dimension != v.dimension) continue;
            EXPECT_EQ(u.column == v.column, u.to_si == v.to_si) << u.symbol << " and " << v.symbol;
        }
    }
    EXPECT_EQ(phugoid::io::unit_column_name("km/h"), "kmh");
    EXPECT_EQ(phugoid::io::unit_column_name("/deg"), "per_deg");
    EXPECT_EQ(phugoid::io::unit_column_name("°"), "deg");
    EXPECT_EQ(phugoid::io::unit_column_name("m^2"), "m2");
    EXPECT_EQ(phugoid::io::unit_column_name("LBS"), "lb");
    EXPECT_EQ(phugoid::io::unit_column_name("kg/m^3"), "kg_m3");
    EXPECT_EQ(phugoid::io::unit_column_name("ft"), "ft");
}

}  // namespace
