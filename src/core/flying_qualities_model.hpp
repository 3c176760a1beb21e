// The longitudinal flying qualities of a model (MIL-F-8785C; docs/flying-qualities.md): the
// quantities the criteria read, computed from the model's own matrices (n/alpha and the response
// CAP from its constant-speed steady pull-up, dgamma/dV from its fixed-throttle steady state at the
// case's density), and every criterion's verdict with the summary level.
#pragma once

#include <optional>

#include "core/case.hpp"
#include "core/flying_qualities.hpp"
#include "core/full_model.hpp"
#include "core/full_modes.hpp"

namespace phugoid {

struct EtkinAnalysis;
struct DimensionalAnalysis;

enum class NAlphaAxes : unsigned char { body, stability, wind };

// What a model gives the criteria. Absent: the model cannot give it (no short period in a CG-only
// model; no elevator column; a singular steady state).
struct LongitudinalQuantities {
    std::optional<Mode> short_period;
    Mode phugoid;
    std::optional<Mode> quasi_static_phugoid;   // for quasi_static_predicts_tuck
    std::optional<double> n_alpha_g_per_rad;     // §4.2
    std::optional<double> cap_response_per_g_s2; // q_dot(0+)/dn_ss of an elevator step
    std::optional<double> elevator_per_g_rad;    // elevator per g of steady load factor, signed
    std::optional<double> flight_path_slope_rad_per_mps;  // dgamma/dV at fixed throttle
    NAlphaAxes n_alpha_axes = NAlphaAxes::wind;
    bool n_alpha_elevator_lift = false;        // the elevator's lift is in n/alpha
    bool flight_path_elevator_forces = false;  // the elevator's forces are in dgamma/dV
};

// The pitch-data form (the full model's descriptor entries; wind axes).
LongitudinalQuantities full_model_quantities(const FullModel& model, const FullModes& modes,
                                             const std::optional<Mode>& quasi_static_phugoid, bool has_elevator);
// Etkin & Reid's form (stability axes, no elevator for the criteria: n/alpha from Z_w, Z_q).
LongitudinalQuantities etkin_quantities(const EtkinAnalysis& etkin, double gravity_mps2);
// The dimensional-derivative form (the axes of the input; the elevator column with M_de).
LongitudinalQuantities dimensional_quantities(const DimensionalAnalysis& analysis, const DimensionalDerivatives& d);

// The paragraphs of the criteria, as bits of `deciding`.
enum FqParagraph : unsigned {
    fq_sp_damping = 1u << 0,     // 3.2.2.1.2
    fq_sp_frequency = 1u << 1,   // 3.2.2.1.1
    fq_phugoid = 1u << 2,        // 3.2.1.2
    fq_speed_stability = 1u << 3,  // 3.2.1.1
    fq_flight_path = 1u << 4,    // 3.2.1.3
};

struct SpeedStability {
    bool divergent = false;  // the phugoid unit is two real roots, the larger > 0 (a tuck)
    std::optional<double> root_per_s, time_to_double_s;
    std::optional<bool> quasi_static_predicts_tuck;  // the quasi-static phugoid's roots of opposite sign
    FqVerdict verdict;
};

struct LongitudinalFlyingQualities {
    FlyingQualitiesInput input;
    LongitudinalQuantities quantities;
    std::optional<double> cap_per_g_s2;         // omega_sp^2/(n/alpha): n/alpha > 0, short period not divergent
    std::optional<double> sp_divergent_root;    // a short-period root >= 0 (statically unstable)
    std::optional<FqVerdict> sp_damping, sp_frequency;  // absent without a short period
    bool damping_note_above_20000_ft = false;  // Table IV's footnote applies to the reason
    FqVerdict phugoid;
    std::optional<double> phugoid_time_to_double_s;
    SpeedStability speed_stability;
    bool flight_path_applies = false;  // Category C
    std::optional<double> flight_path_slope_deg_per_kt;
    std::optional<FqVerdict> flight_path;  // applies and the slope exists
    FlyingQualitiesLevel level = FlyingQualitiesLevel::level_1;
    unsigned deciding = 0;  // FqParagraph bits of the criteria at `level`

    // The worse of the two short-period levels (absent without a short period).
    std::optional<FlyingQualitiesLevel> sp_level() const;
};

// `altitude_m`: the pitch-data form's, for Table IV's footnote above 20 000 ft.
LongitudinalFlyingQualities longitudinal_flying_qualities(const LongitudinalQuantities& q, const FlyingQualitiesInput& in,
                                                          std::optional<double> altitude_m = std::nullopt);

}  // namespace phugoid
