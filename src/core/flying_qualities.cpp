#include "core/flying_qualities.hpp"

#include <numbers>

namespace phugoid {
namespace {

constexpr double level_1_damping = 0.04;      // MIL-F-8785C 3.2.1.2, Level 1
constexpr double level_3_doubling_s = 55.0;   // MIL-F-8785C 3.2.1.2, Level 3: T2 >= 55 s

PhugoidFlyingQualities by_doubling_time(double growth_rate) {
    PhugoidFlyingQualities fq;
    fq.time_to_double_s = std::numbers::ln2 / growth_rate;
    fq.level = *fq.time_to_double_s >= level_3_doubling_s ? FlyingQualitiesLevel::level_3
                                                          : FlyingQualitiesLevel::below_level_3;
    return fq;
}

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

}  // namespace phugoid
