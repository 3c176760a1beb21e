// The published cases of the full longitudinal model, built in SI from the sources' English units
// with exact factors written here (tests never import core/constants.hpp): Nelson's Navion, the
// NASA CR-2144 Boeing 747 in power approach (FC2) and Etkin & Reid's 747 at 40 000 ft.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/atmosphere.hpp"
#include "core/case.hpp"
#include "core/full_analysis.hpp"
#include "core/pitch.hpp"
#include "core/trim.hpp"
#include "test_support.hpp"

namespace phugoid::test::full {

inline constexpr double ft = 0.3048;                 // m, exact (1959 agreement)
inline constexpr double lb = 0.45359237;             // kg, exact
inline constexpr double lbf = lb * g0;               // N
inline constexpr double slug = lbf / ft;             // kg = lbf s^2/ft = 14.59390293720636
inline constexpr double slug_ft2 = slug * ft * ft;   // kg m^2
inline constexpr double slug_ft3 = slug / (ft * ft * ft);  // kg/m^3
inline constexpr double kt = 1852.0 / 3600.0;        // m/s, exact
inline constexpr double rho_sea_level = 1.225;       // kg/m^3, ISO 2533

struct FullCase {
    Aircraft aircraft;
    PitchData pitch;
    Condition condition;
};

inline Condition sea_level(double speed_mps, AtmosphereModel model) {
    Condition c = level_flight(0.0, speed_mps);
    c.atmosphere = model;
    return c;
}

// Nelson (1998), Navion: polar through C_D 0.05, C_Dalpha 0.33 at C_L 0.41 with C_Lalpha 4.44.
enum class Navion { nelson, consistent_trim, physical };
inline FullCase navion(Navion variant) {
    FullCase c;
    Aircraft& ac = c.aircraft;
    ac.mass_kg = 2750.0 * lb;
    ac.wing_area_m2 = 184.0 * ft * ft;
    ac.CL_alpha_per_rad = 4.44;
    ac.k = 0.0906394199;
    ac.CD0 = 0.0347635135;
    PitchData& p = c.pitch;
    p.chord_m = 5.7 * ft;
    p.pitch_inertia_kg_m2 = 3000.0 * slug_ft2;
    p.Cm_alpha = -0.683;
    p.Cm_alpha_dot = -4.36;
    p.Cm_q = -9.96;
    p.CL_delta = 0.355;
    p.Cm_delta = -0.923;
    const double V = 176.0 * ft;
    switch (variant) {
    case Navion::nelson:  // C_L = 0.41 at trim: thrust 4.590986 deg below the path
        ac.CL0 = 0.41;
        ac.thrust_angle_rad = -4.590986 * deg;
        ac.engine = Engine{0.0, 0.0, "rocket"};
        c.condition = sea_level(V, AtmosphereModel::constant_density);
        break;
    case Navion::consistent_trim:
        ac.CL0 = 0.405985012;
        ac.engine = Engine{0.0, 0.0, "rocket"};
        c.condition = sea_level(V, AtmosphereModel::constant_density);
        break;
    case Navion::physical:
        ac.CL0 = 0.405985012;
        ac.engine = Engine{-1.0, 1.0, "piston"};
        p.CL_q = 3.8;
        c.condition = sea_level(V, AtmosphereModel::isa);
        break;
    }
    return c;
}

// NASA CR-2144 (Heffley & Jewell 1972) 747 FC2, power approach: SL, 165 kt, 564 032 lb.
enum class Fc2 { cr2144, cr2144_table_ix4, physical };
inline FullCase boeing_fc2(Fc2 variant) {
    FullCase c;
    Aircraft& ac = c.aircraft;
    ac.mass_kg = 564032.0 * lb;
    ac.wing_area_m2 = 5500.0 * ft * ft;
    ac.CL_alpha_per_rad = 5.70;
    ac.k = 0.0521574206;
    ac.CD0 = 0.0377368421;
    ac.CL0 = 0.542942526;
    ac.thrust_angle_rad = -4.228993851 * deg;
    PitchData& p = c.pitch;
    p.chord_m = 27.31 * ft;
    p.pitch_inertia_kg_m2 = 32.3e6 * slug_ft2;
    p.Cm_alpha = -1.26;
    p.Cm_alpha_dot = -3.2;
    p.Cm_q = -20.8;
    p.CL_q = 5.4;
    p.CL_alpha_dot = -6.7;
    p.CL_M = -0.81;
    p.Cm_M = 0.27;
    p.CD_M = 0.0;
    const double V = 165.0 * kt;
    if (variant == Fc2::physical) {
        ac.engine = Engine{0.0, 1.0, "subsonic_jet"};
        c.condition = sea_level(V, AtmosphereModel::isa);
    } else {
        ac.engine = Engine{0.0, 0.0, "rocket"};
        c.condition = sea_level(V, AtmosphereModel::constant_density);
        if (variant == Fc2::cr2144_table_ix4) p.Cm_M = -0.0304;
    }
    return c;
}

// Etkin & Reid (1996) Table 6.1, 747 at 40 000 ft (with g = 32.2 ft/s^2 as there).
inline StabilityDerivatives etkin_747() {
    StabilityDerivatives d;
    const double g_english = 32.2;  // ft/s^2
    d.gravity_mps2 = g_english * ft;
    d.mass_kg = 636636.0 / g_english * slug;
    d.wing_area_m2 = 5500.0 * ft * ft;
    d.chord_m = 27.31 * ft;
    d.pitch_inertia_kg_m2 = 0.331e8 * slug_ft2;
    d.speed_mps = 774.0 * ft;
    d.density_kg_m3 = 0.0005909 * slug_ft3;
    d.Cx_u = -0.1080;
    d.Cx_alpha = 0.2193;
    d.Cz_u = -0.1060;
    d.Cz_alpha = -4.920;
    d.Cz_q = -5.921;
    d.Cz_alpha_dot = 5.896;
    d.Cm_u = 0.1043;
    d.Cm_alpha = -1.023;
    d.Cm_q = -23.92;
    d.Cm_alpha_dot = -6.314;
    return d;
}

struct Solved {
    AtmosphereState atmosphere;
    TrimResult trim;
    FullAnalysis analysis;
};
inline Solved solve(const FullCase& c) {
    Solved s;
    s.atmosphere = atmosphere_at(c.condition);
    s.trim = phugoid::trim(c.aircraft, s.atmosphere, condition_speed(c.condition, s.atmosphere),
                           c.condition.gravity_mps2);
    EXPECT_EQ(s.trim.status, TrimStatus::ok);
    s.analysis = full_analysis(c.aircraft, c.pitch, c.condition, s.atmosphere, s.trim);
    EXPECT_TRUE(s.analysis.ok());
    return s;
}

struct Named {
    std::string name;
    FullCase c;
};
inline void PrintTo(const Named& n, std::ostream* os) { *os << n.name; }

// The conditions of the identity tests: ISA and constant density, speed and Mach input, ISA
// offsets, the stratosphere, Mach derivatives on and off, alpha_dot lift, elevator data.
inline std::vector<Named> conditions() {
    std::vector<Named> out;
    out.push_back({"NavionPhysical", navion(Navion::physical)});
    out.push_back({"NavionNelson", navion(Navion::nelson)});
    FullCase hot = navion(Navion::physical);
    hot.condition = level_flight(3000.0, 60.0);
    hot.condition.isa_offset_K = 15.0;
    hot.pitch.CL_alpha_dot = 1.7;
    hot.pitch.Cm0 = 0.04;
    hot.pitch.CD_M = 0.02;
    hot.aircraft.thrust_angle_rad = 2.0 * deg;
    out.push_back({"NavionIsaPlus15At3000mAlphaDotLift", hot});
    out.push_back({"Fc2Physical", boeing_fc2(Fc2::physical)});
    out.push_back({"Fc2ConstantDensity", boeing_fc2(Fc2::cr2144)});
    FullCase cold = boeing_fc2(Fc2::physical);
    cold.condition = level_flight(5000.0, 0.0);
    cold.condition.speed_mps.reset();
    cold.condition.mach = 0.45;
    cold.condition.isa_offset_K = -10.0;
    cold.pitch.CD_M = 0.03;
    cold.pitch.Cm_delta = -1.34;
    cold.pitch.CL_delta = 0.36;
    out.push_back({"Fc2MachInputIsaMinus10At5000m", cold});
    FullCase strat = boeing_fc2(Fc2::physical);
    strat.condition = level_flight(12000.0, 0.0);
    strat.condition.speed_mps.reset();
    strat.condition.mach = 0.8;
    strat.aircraft.engine = Engine{1.0, 1.0, "supersonic_jet"};
    out.push_back({"Fc2StratosphereMach08", strat});
    FullCase no_mach = boeing_fc2(Fc2::physical);
    no_mach.pitch.CL_M = no_mach.pitch.CD_M = no_mach.pitch.Cm_M = 0.0;
    no_mach.pitch.CL_alpha_dot = 0.0;
    out.push_back({"Fc2NoMachNoAlphaDotLift", no_mach});
    return out;
}


// Scales of the states and controls (V_hat, H [m], gamma, alpha, q; delta, F_hat): the H column
// counts per V^2/g metres.
inline Eigen::Matrix<double, 7, 1> scales(const FullModel& f) {
    Eigen::Matrix<double, 7, 1> x;
    x << 1.0, f.speed_mps * f.speed_mps / f.gravity_mps2, 1.0, 1.0, 1.0, 1.0, 1.0;
    return x;
}

}  // namespace phugoid::test::full
