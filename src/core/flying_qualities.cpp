#include "core/flying_qualities.hpp"

#include <initializer_list>
#include <numbers>

namespace phugoid {
namespace {

constexpr double level_1_damping = 0.04;      // MIL-F-8785C 3.2.1.2, Level 1
constexpr double level_3_doubling_s = 55.0;   // MIL-F-8785C 3.2.1.2, Level 3: T2 >= 55 s
constexpr double tuck_doubling_s = 6.0;       // MIL-F-8785C 3.2.1.1, Level 3: T2 >= 6 s

PhugoidFlyingQualities by_doubling_time(double growth_rate) {
    PhugoidFlyingQualities fq;
    fq.time_to_double_s = std::numbers::ln2 / growth_rate;
    fq.level = *fq.time_to_double_s >= level_3_doubling_s ? FlyingQualitiesLevel::level_3
                                                          : FlyingQualitiesLevel::below_level_3;
    return fq;
}

// A level's conditions: each a bound on one quantity.
struct Bound {
    FqQuantity quantity;
    double value;
    double limit;
    bool maximum;
    bool strict;

    bool holds() const {
        if (maximum) return strict ? value < limit : value <= limit;
        return strict ? value > limit : value >= limit;
    }
};
using Conditions = std::initializer_list<Bound>;

void collect_misses(FqVerdict& v, int level, Conditions conditions) {
    v.missed_level = level;
    for (const Bound& b : conditions)
        if (!b.holds() && v.missed_count < v.missed.size())
            v.missed[v.missed_count++] = {b.quantity, b.value, b.limit, b.maximum, b.strict};
}

bool all_hold(Conditions conditions) {
    for (const Bound& b : conditions)
        if (!b.holds()) return false;
    return true;
}

// The best of three levels all of whose conditions hold, else below Level 3; the misses of the next
// better level.
FqVerdict judge(Conditions level_1, Conditions level_2, Conditions level_3) {
    FqVerdict v;
    if (all_hold(level_1)) return v;
    if (all_hold(level_2)) {
        v.level = FlyingQualitiesLevel::level_2;
        collect_misses(v, 1, level_1);
    } else if (all_hold(level_3)) {
        v.level = FlyingQualitiesLevel::level_3;
        collect_misses(v, 2, level_2);
    } else {
        v.level = FlyingQualitiesLevel::below_level_3;
        collect_misses(v, 3, level_3);
    }
    return v;
}

constexpr Bound at_least(FqQuantity q, double value, double limit) { return {q, value, limit, false, false}; }
constexpr Bound at_most(FqQuantity q, double value, double limit) { return {q, value, limit, true, false}; }
constexpr Bound more_than(FqQuantity q, double value, double limit) { return {q, value, limit, false, true}; }
constexpr Bound less_than(FqQuantity q, double value, double limit) { return {q, value, limit, true, true}; }

}  // namespace

PhugoidFlyingQualities phugoid_flying_qualities(const Mode& ph) {
    PhugoidFlyingQualities fq;
    if (ph.kind == ModeKind::oscillatory) {
        const double zeta = ph.damping_ratio.value_or(0.0);
        if (zeta >= level_1_damping) fq.level = FlyingQualitiesLevel::level_1;
        else if (zeta >= 0.0) fq.level = FlyingQualitiesLevel::level_2;
        else return by_doubling_time(ph.eigenvalues[0].real());
        return fq;
    }
    const double larger = ph.eigenvalues[1].real();
    if (larger < 0.0) fq.level = FlyingQualitiesLevel::level_1;
    else if (larger == 0.0) fq.level = FlyingQualitiesLevel::level_2;
    else return by_doubling_time(larger);
    return fq;
}

bool category_c_strict_row(std::optional<AirplaneClass> c) {
    return !(c == AirplaneClass::II_L || c == AirplaneClass::III);
}

FqVerdict short_period_damping_verdict(double zeta, FlightPhaseCategory category) {
    constexpr FqQuantity z = FqQuantity::zeta_sp;
    if (category == FlightPhaseCategory::B)
        return judge({at_least(z, zeta, 0.30), at_most(z, zeta, 2.00)}, {at_least(z, zeta, 0.20), at_most(z, zeta, 2.00)},
                     {at_least(z, zeta, 0.15)});
    return judge({at_least(z, zeta, 0.35), at_most(z, zeta, 1.30)}, {at_least(z, zeta, 0.25), at_most(z, zeta, 2.00)},
                 {at_least(z, zeta, 0.15)});
}

FqVerdict short_period_frequency_verdict(double omega, double n_alpha, FlightPhaseCategory category,
                                         std::optional<AirplaneClass> airplane_class) {
    constexpr FqQuantity C = FqQuantity::cap, w = FqQuantity::omega_sp, n = FqQuantity::n_alpha;
    const double cap = omega * omega / n_alpha;
    switch (category) {
        case FlightPhaseCategory::A:  // Figure 1
            return judge({at_least(C, cap, 0.28), at_most(C, cap, 3.6), at_least(w, omega, 1.0)},
                         {at_least(C, cap, 0.16), at_most(C, cap, 10.0), at_least(w, omega, 0.6)},
                         {at_least(C, cap, 0.16)});
        case FlightPhaseCategory::B:  // Figure 2
            return judge({at_least(C, cap, 0.085), at_most(C, cap, 3.6)}, {at_least(C, cap, 0.038), at_most(C, cap, 10.0)},
                         {at_least(C, cap, 0.038)});
        case FlightPhaseCategory::C: break;  // Figure 3
    }
    if (category_c_strict_row(airplane_class))
        return judge({at_least(C, cap, 0.16), at_most(C, cap, 3.6), at_least(w, omega, 0.86), at_least(n, n_alpha, 2.7)},
                     {at_least(C, cap, 0.096), at_most(C, cap, 10.0), at_least(w, omega, 0.6), at_least(n, n_alpha, 1.7)},
                     {at_least(C, cap, 0.096), more_than(w, omega, 0.6)});
    return judge({at_least(C, cap, 0.16), at_most(C, cap, 3.6), at_least(w, omega, 0.70), at_least(n, n_alpha, 2.0)},
                 {at_least(C, cap, 0.096), at_most(C, cap, 10.0), at_least(w, omega, 0.4), at_least(n, n_alpha, 1.0)},
                 {at_least(C, cap, 0.096)});
}

FqVerdict phugoid_verdict(const Mode& ph) {
    const PhugoidFlyingQualities fq = phugoid_flying_qualities(ph);
    FqVerdict v;
    v.level = fq.level;
    if (fq.level == FlyingQualitiesLevel::level_1) return v;
    if (fq.level == FlyingQualitiesLevel::level_3 || fq.level == FlyingQualitiesLevel::below_level_3) {
        if (fq.level == FlyingQualitiesLevel::level_3 && ph.kind == ModeKind::oscillatory) {
            collect_misses(v, 2, {at_least(FqQuantity::zeta_p, ph.damping_ratio.value_or(0.0), 0.0)});
        } else if (fq.level == FlyingQualitiesLevel::below_level_3) {
            collect_misses(v, 3, {at_least(FqQuantity::phugoid_T2, *fq.time_to_double_s, level_3_doubling_s)});
        } else {
            v.missed_level = 2;  // a real pair growing slowly: no damping ratio to quote
        }
        return v;
    }
    if (ph.kind == ModeKind::oscillatory)
        collect_misses(v, 1, {at_least(FqQuantity::zeta_p, ph.damping_ratio.value_or(0.0), level_1_damping)});
    else
        v.missed_level = 1;
    return v;
}

FqVerdict flight_path_verdict(double slope) {
    constexpr FqQuantity s = FqQuantity::flight_path_slope;
    return judge({less_than(s, slope, 0.06)}, {less_than(s, slope, 0.15)}, {less_than(s, slope, 0.24)});
}

FqVerdict tuck_verdict(double time_to_double_s) {
    FqVerdict v;
    v.level = time_to_double_s >= tuck_doubling_s ? FlyingQualitiesLevel::level_3 : FlyingQualitiesLevel::below_level_3;
    if (v.level == FlyingQualitiesLevel::below_level_3)
        collect_misses(v, 3, {at_least(FqQuantity::tuck_T2, time_to_double_s, tuck_doubling_s)});
    else
        v.missed_level = 2;  // Levels 1 and 2: no divergence at all
    return v;
}

}  // namespace phugoid
