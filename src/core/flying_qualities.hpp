// MIL-F-8785C's longitudinal criteria that a linear model decides: the phugoid (§3.2.1.2), the
// short-period damping (§3.2.2.1.2, Table IV) and frequency against n/alpha (§3.2.2.1.1, Figures 1-3
// as lines of constant CAP with the figures' floors), flight-path stability (§3.2.1.3) and speed
// stability (§3.2.1.1, the tuck). Levels and the limits that decided them, as numbers: io words them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>

#include "core/full_modes.hpp"

namespace phugoid {

enum class FlyingQualitiesLevel { level_1, level_2, level_3, below_level_3 };

// The worse of two levels.
constexpr FlyingQualitiesLevel worse(FlyingQualitiesLevel a, FlyingQualitiesLevel b) { return a < b ? b : a; }

struct PhugoidFlyingQualities {
    FlyingQualitiesLevel level = FlyingQualitiesLevel::level_1;
    std::optional<double> time_to_double_s;  // ln 2 / Re(s) of the growing root, when unstable
};

// Level 1: zeta >= 0.04; Level 2: zeta >= 0; Level 3: zeta < 0 with T2 >= 55 s; else below Level 3.
// A non-oscillatory phugoid: Level 1 when both roots are < 0, Level 2 when the larger is 0, else by
// its T2.
PhugoidFlyingQualities phugoid_flying_qualities(const Mode& phugoid);

// A quantity that a criterion bounds.
enum class FqQuantity : unsigned char {
    zeta_sp,            // short-period damping ratio
    cap,                // omega_sp^2/(n/alpha) [1/(s^2 g)]
    omega_sp,           // [rad/s]
    n_alpha,            // [g/rad]
    zeta_p,             // phugoid damping ratio
    phugoid_T2,         // [s]
    tuck_T2,            // [s]
    flight_path_slope,  // dgamma/dV [deg/kt]
};

// One limit of a level that a value misses: value < limit (a minimum; <= when strict) or value > limit
// (a maximum; >= when strict: the limit itself is outside).
struct FqMiss {
    FqQuantity quantity = FqQuantity::zeta_sp;
    double value = 0.0;
    double limit = 0.0;
    bool maximum = false;
    bool strict = false;
};

// A criterion's level and, below Level 1, every limit of the next better level that was missed (of
// Level 3 when below Level 3), in the order of the standard's tables.
struct FqVerdict {
    FlyingQualitiesLevel level = FlyingQualitiesLevel::level_1;
    int missed_level = 0;  // the level whose limits `missed` lists; 0 at Level 1
    std::array<FqMiss, 4> missed{};
    std::size_t missed_count = 0;
};

// §3.2.2.1.2, Table IV (inclusive bounds). zeta >= 1 of two stable real roots is judged alike.
FqVerdict short_period_damping_verdict(double zeta, FlightPhaseCategory category);
// §3.2.2.1.1, Figures 1-3: CAP = omega^2/n_alpha between the figure's lines, with its floors on
// omega and n/alpha. Precondition: n_alpha > 0. Class absent: Category C's stricter row (classes I,
// II-C, IV); II without suffix counts as that row too (the schema refuses it in Category C).
FqVerdict short_period_frequency_verdict(double omega_rad_s, double n_alpha_g_per_rad, FlightPhaseCategory category,
                                         std::optional<AirplaneClass> airplane_class);
// §3.2.1.2 with the misses (the level is phugoid_flying_qualities's).
FqVerdict phugoid_verdict(const Mode& phugoid);
// §3.2.1.3: Level 1 if slope < 0.06 deg/kt, 2 if < 0.15, 3 if < 0.24 (strict).
FqVerdict flight_path_verdict(double slope_deg_per_kt);
// §3.2.1.1 for an aperiodic speed divergence: Level 3 if its T2 >= 6 s, else below Level 3.
FqVerdict tuck_verdict(double time_to_double_s);

// Whether Category C's stricter row of Figure 3 applies (classes I, II-C, IV, or no class given).
bool category_c_strict_row(std::optional<AirplaneClass> airplane_class);

}  // namespace phugoid
