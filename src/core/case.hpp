// The input of one analysis, in SI units: what a case file describes once loaded.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/engine.hpp"
#include "core/pitch.hpp"

namespace phugoid {

struct Aircraft {
    double mass_kg = 0.0;
    double wing_area_m2 = 0.0;
    double thrust_angle_rad = 0.0;  // alpha_F: thrust line relative to the zero of alpha
    double CL0 = 0.0;
    double CL_alpha_per_rad = 0.0;
    double CD0 = 0.0;
    double k = 0.0;                              // C_D = CD0 + k C_L^2
    std::optional<double> alpha_max_rad;         // trim above it is infeasible
    Engine engine;
    // Pitch data (chord, I_y, C_m derivatives...): present, the full longitudinal model is built
    // beside the CG model (docs/model.md §4).
    std::optional<PitchData> pitch;
};

enum class AtmosphereModel { isa, constant_density };

struct Condition {
    double altitude_m = 0.0;               // geopotential (a pressure altitude when isa_offset != 0)
    std::optional<double> speed_mps;       // exactly one of speed_mps and mach is set
    std::optional<double> mach;
    AtmosphereModel atmosphere = AtmosphereModel::isa;
    double isa_offset_K = 0.0;
    double gravity_mps2 = constants::g0_mps2;
};

// A linear model given directly as the entries of A (and optionally B), notes' Airbus example.
struct LinearModelInput {
    double speed_mps = 0.0;
    double U_V = 0.0, U_H = 0.0, U_gamma = 0.0, Gamma_V = 0.0, Gamma_H = 0.0;
    std::optional<double> U_alpha, U_F, Gamma_alpha, Gamma_F;
    double gravity_mps2 = constants::g0_mps2;
};

// An initial perturbation of the state (DeltaV/V_e, DeltaH, gamma). A speed given in m/s is kept
// as such and divided by V_e once the trim speed is known.
struct Perturbation {
    std::optional<double> dV_mps;
    std::optional<double> dV_hat;
    double dH_m = 0.0;
    double gamma_rad = 0.0;
};

// MIL-F-8785C §1.3-1.5: the Flight Phase Category of the trim point and the airplane Class, which
// choose the limits of the flying-qualities criteria (core/flying_qualities.hpp).
enum class FlightPhaseCategory : unsigned char { A, B, C };
enum class AirplaneClass : unsigned char { I, II, II_L, II_C, III, IV };
struct FlyingQualitiesInput {
    FlightPhaseCategory category = FlightPhaseCategory::B;
    bool category_given = false;  // false: B by default
    std::optional<AirplaneClass> airplane_class;
};

struct Case {
    std::string name;
    // Either aircraft + condition, or linear_model.
    std::optional<Aircraft> aircraft;
    std::optional<Condition> condition;
    std::optional<LinearModelInput> linear_model;
    // Or Etkin & Reid's nondimensional stability derivatives (no altitude state, no CG model).
    std::optional<StabilityDerivatives> stability_derivatives;
    // Or dimensional derivatives per unit mass and inertia (CR-2144's form; no trim, no CG model).
    std::optional<DimensionalDerivatives> dimensional_derivatives;
    std::vector<Perturbation> perturbations;
    FlyingQualitiesInput flying_qualities;
};

}  // namespace phugoid
