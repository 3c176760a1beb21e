// ISA (ISO 2533 / ICAO Doc 7488) against published table points, the hydrostatic and gas laws,
// and rho_H against docs/model.md §1 and finite differences of the density.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/atmosphere.hpp"
#include "test_support.hpp"

namespace {

using phugoid::isa;

// Literal oracles (never the code's constants).
constexpr double g0 = 9.80665;      // m/s^2, ISO 2533
constexpr double R = 287.05287;     // J/(kg K), ISO 2533 / ICAO Doc 7488
constexpr double gamma_air = 1.4;

// The published U.S. Standard Atmosphere 1976 pressures use R = 8314.32/28.9644 = 287.0531 J/(kg K),
// ISO 2533 uses 287.05287: the difference (8e-7 relative, in the exponents g/(R L)) grows to 1e-5
// at the top of the table. Tolerances below say how much of that each altitude needs.
constexpr double pressure_tol_low = 1e-5;   // up to 47 km: differences <= 6e-6
constexpr double pressure_tol_high = 1.5e-5;  // 71 km and 84 852 m: differences 7e-6 and 1e-5

struct TablePoint {
    double altitude_m, temperature_K, pressure_Pa, pressure_tol;
};

TEST(Atmosphere, MatchesPublishedTemperatureAndPressure) {
    const TablePoint points[] = {
        {-5000.0, 320.65, 177687.0, pressure_tol_low},
        {0.0, 288.15, 101325.0, 1e-12},
        {5000.0, 255.65, 54019.9, pressure_tol_low},
        {11000.0, 216.65, 22632.1, pressure_tol_low},
        {20000.0, 216.65, 5474.89, pressure_tol_low},
        {32000.0, 228.65, 868.019, pressure_tol_low},
        {47000.0, 270.65, 110.906, pressure_tol_low},
        {51000.0, 270.65, 66.9389, pressure_tol_low},
        {71000.0, 214.65, 3.95642, pressure_tol_high},
        {84852.0, 186.946, 0.373384, pressure_tol_high},
    };
    for (const TablePoint& p : points) {
        SCOPED_TRACE(testing::Message() << "H = " << p.altitude_m << " m");
        const auto s = isa(p.altitude_m);
        EXPECT_EQ(s.altitude_m, p.altitude_m);
        // The layer temperatures are exact sums of lapse rates: only rounding separates them.
        EXPECT_REL(s.temperature_K, p.temperature_K, 1e-12);
        EXPECT_REL(s.pressure_Pa, p.pressure_Pa, p.pressure_tol);
    }
}

TEST(Atmosphere, MatchesPublishedDensityAndSpeedOfSound) {
    EXPECT_REL(isa(0.0).density_kg_m3, 1.225, 1e-6);
    EXPECT_PRINTED(isa(0.0).speed_of_sound_mps, 340.294);
    EXPECT_PRINTED(isa(11000.0).density_kg_m3, 0.363918);
    EXPECT_REL(isa(20000.0).density_kg_m3, 0.0880349, 5e-6);  // USSA76 8.80348e-2, ISO 8.80347e-2
    EXPECT_PRINTED(isa(11000.0).speed_of_sound_mps, 295.0695);
}

TEST(Atmosphere, TroposphereMatchesClosedForm) {
    // ISO 2533: p = p0 (T/T0)^(g0/(R L)), T = T0 - L H with L = 6.5 K/km.
    for (double H : {-5000.0, -1000.0, 0.0, 1234.5, 5000.0, 9000.0, 10999.0}) {
        SCOPED_TRACE(testing::Message() << "H = " << H << " m");
        const double T = 288.15 - 0.0065 * H;
        const double p = 101325.0 * std::pow(T / 288.15, g0 / (R * 0.0065));
        const auto s = isa(H);
        EXPECT_REL(s.temperature_K, T, 1e-14);
        EXPECT_REL(s.pressure_Pa, p, 1e-12);
        EXPECT_REL(s.density_kg_m3, p / (R * T), 1e-12);
    }
}

TEST(Atmosphere, SatisfiesHydrostaticBalanceInEveryLayer) {
    // dp/dH = -rho g0 (geopotential altitude), by central differences away from the boundaries.
    const double h = 0.5;
    for (double H : {-4000.0, 3000.0, 10000.0, 15000.0, 25000.0, 40000.0, 49000.0, 60000.0, 80000.0}) {
        SCOPED_TRACE(testing::Message() << "H = " << H << " m");
        const double dp_dH = (isa(H + h).pressure_Pa - isa(H - h).pressure_Pa) / (2.0 * h);
        EXPECT_REL(dp_dH, -isa(H).density_kg_m3 * g0, 1e-8);
    }
}

TEST(Atmosphere, PressureIsContinuousAtLayerBoundaries) {
    // Guards against a layer base pressure integrated with the wrong layer's lapse rate.
    for (double H : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
        SCOPED_TRACE(testing::Message() << "H = " << H << " m");
        const double below = isa(std::nextafter(H, 0.0)).pressure_Pa;
        EXPECT_REL(isa(H).pressure_Pa, below, 1e-12);
        EXPECT_REL(isa(H).temperature_K, isa(std::nextafter(H, 0.0)).temperature_K, 1e-12);
    }
}

TEST(Atmosphere, IdealGasAndSpeedOfSound) {
    for (double H : {-5000.0, 0.0, 9000.0, 12000.0, 30000.0, 84852.0}) {
        for (double offset : {0.0, 15.0, -20.0}) {
            SCOPED_TRACE(testing::Message() << "H = " << H << " m, offset " << offset << " K");
            const auto s = isa(H, offset);
            EXPECT_REL(s.density_kg_m3, s.pressure_Pa / (R * s.temperature_K), 1e-14);
            EXPECT_REL(s.speed_of_sound_mps, std::sqrt(gamma_air * R * s.temperature_K), 1e-14);
        }
    }
}

TEST(Atmosphere, RhoHMatchesTheoryValues) {
    EXPECT_PRINTED(isa(0.0).rho_H_per_m, -9.60028e-5);
    EXPECT_PRINTED(isa(9000.0).rho_H_per_m, -1.20458e-4);
    EXPECT_PRINTED(isa(12000.0).rho_H_per_m, -1.576885e-4);
    EXPECT_PRINTED(isa(15000.0).rho_H_per_m, -1.576885e-4);
    // Isothermal layer: rho_H = -g0/(R T) exactly.
    EXPECT_REL(isa(15000.0).rho_H_per_m, -g0 / (R * 216.65), 1e-14);
}

TEST(Atmosphere, RhoHAtLayerBoundaryIsTheLayerAbove) {
    // Guards against taking the troposphere's lapse rate at exactly 11 000 m.
    EXPECT_REL(isa(11000.0).rho_H_per_m, isa(15000.0).rho_H_per_m, 1e-14);
    EXPECT_PRINTED(isa(11000.0).rho_H_per_m, -1.576885e-4);
    // At 20 000 m the layer above warms at +1 K/km: rho_H = -(g0/R + L)/T.
    EXPECT_REL(isa(20000.0).rho_H_per_m, -(g0 / R + 0.001) / 216.65, 1e-14);
    EXPECT_REL(isa(32000.0).rho_H_per_m, -(g0 / R + 0.0028) / 228.65, 1e-14);
    EXPECT_REL(isa(47000.0).rho_H_per_m, -(g0 / R) / 270.65, 1e-14);
    EXPECT_REL(isa(71000.0).rho_H_per_m, -(g0 / R - 0.002) / 214.65, 1e-14);
}

TEST(Atmosphere, RhoHWithIsaOffsetMatchesTheoryValues) {
    EXPECT_PRINTED(isa(0.0, 15.0).rho_H_per_m, -9.23135e-5);
    EXPECT_PRINTED(isa(9000.0, 15.0).rho_H_per_m, -1.14702e-4);
    EXPECT_PRINTED(isa(12000.0, 15.0).rho_H_per_m, -1.47478e-4);
}

TEST(Atmosphere, IsaOffsetKeepsPressureAndShiftsTemperature) {
    for (double H : {0.0, 5000.0, 9000.0, 12000.0, 25000.0}) {
        for (double offset : {15.0, -10.0}) {
            SCOPED_TRACE(testing::Message() << "H = " << H << " m, offset " << offset << " K");
            const auto standard = isa(H);
            const auto hot = isa(H, offset);
            EXPECT_REL(hot.pressure_Pa, standard.pressure_Pa, 1e-15);
            EXPECT_REL(hot.temperature_K, standard.temperature_K + offset, 1e-15);
            EXPECT_REL(hot.density_kg_m3, standard.pressure_Pa / (R * (standard.temperature_K + offset)), 1e-14);
        }
    }
}

// (1/rho) d(rho)/dz per metre of real height, by central differences in the (pressure) altitude:
// dz = (T/T_isa) dH.
double finite_difference_rho_H(double H, double offset) {
    const double h = 1.0;
    const auto s = isa(H, offset);
    const double drho_dH = (isa(H + h, offset).density_kg_m3 - isa(H - h, offset).density_kg_m3) / (2.0 * h);
    const double T_isa = s.temperature_K - offset;
    return drho_dH / s.density_kg_m3 * T_isa / s.temperature_K;
}

TEST(Atmosphere, RhoHEqualsFiniteDifferenceOfDensity) {
    for (double offset : {0.0, 15.0, -20.0}) {
        for (double H : {-3000.0, 0.0, 4000.0, 9000.0, 12000.0, 15000.0, 26000.0, 40000.0, 49000.0, 60000.0, 78000.0}) {
            SCOPED_TRACE(testing::Message() << "H = " << H << " m, offset " << offset << " K");
            EXPECT_REL(isa(H, offset).rho_H_per_m, finite_difference_rho_H(H, offset), 1e-8);
        }
    }
}

TEST(Atmosphere, RhoHAtBoundaryEqualsOneSidedDifferenceAbove) {
    // Second-order forward difference, so only the layer above enters.
    const double h = 1.0;
    for (double H : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0}) {
        SCOPED_TRACE(testing::Message() << "H = " << H << " m");
        const double r0 = isa(H).density_kg_m3, r1 = isa(H + h).density_kg_m3, r2 = isa(H + 2.0 * h).density_kg_m3;
        const double fd = (-3.0 * r0 + 4.0 * r1 - r2) / (2.0 * h) / r0;
        EXPECT_REL(isa(H).rho_H_per_m, fd, 1e-7);
    }
}

TEST(Atmosphere, ConstantDensityZeroesRhoHOnly) {
    for (double offset : {0.0, 15.0}) {
        phugoid::Condition c;
        c.altitude_m = 9000.0;
        c.speed_mps = 200.0;
        c.isa_offset_K = offset;
        c.atmosphere = phugoid::AtmosphereModel::constant_density;
        const auto s = phugoid::atmosphere_at(c);
        const auto standard = isa(9000.0, offset);
        EXPECT_EQ(s.rho_H_per_m, 0.0);
        EXPECT_EQ(s.altitude_m, standard.altitude_m);
        EXPECT_EQ(s.temperature_K, standard.temperature_K);
        EXPECT_EQ(s.pressure_Pa, standard.pressure_Pa);
        EXPECT_EQ(s.density_kg_m3, standard.density_kg_m3);
        EXPECT_EQ(s.speed_of_sound_mps, standard.speed_of_sound_mps);

        c.atmosphere = phugoid::AtmosphereModel::isa;
        EXPECT_EQ(phugoid::atmosphere_at(c).rho_H_per_m, standard.rho_H_per_m);
    }
}

TEST(Atmosphere, AltitudeRangeBounds) {
    EXPECT_TRUE(phugoid::isa_altitude_in_range(-5000.0));
    EXPECT_TRUE(phugoid::isa_altitude_in_range(0.0));
    EXPECT_TRUE(phugoid::isa_altitude_in_range(84852.0));
    EXPECT_FALSE(phugoid::isa_altitude_in_range(std::nextafter(-5000.0, -1e9)));
    EXPECT_FALSE(phugoid::isa_altitude_in_range(std::nextafter(84852.0, 1e9)));
    EXPECT_FALSE(phugoid::isa_altitude_in_range(86000.0));
    // Guards against a NaN altitude slipping through a negated comparison.
    EXPECT_FALSE(phugoid::isa_altitude_in_range(std::numeric_limits<double>::quiet_NaN()));
}

}  // namespace
