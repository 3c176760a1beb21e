// MIL-F-8785C §3.2.1.2 (long-period oscillations): the phugoid's flying-qualities level.
#pragma once

#include <optional>

#include "core/full_modes.hpp"

namespace phugoid {

enum class FlyingQualitiesLevel { level_1, level_2, level_3, below_level_3 };

struct PhugoidFlyingQualities {
    FlyingQualitiesLevel level = FlyingQualitiesLevel::level_1;
    std::optional<double> time_to_double_s;  // ln 2 / Re(s) of the growing root, when unstable
};

// Level 1: zeta >= 0.04; Level 2: zeta >= 0; Level 3: zeta < 0 with T2 >= 55 s; else below Level 3.
// A non-oscillatory phugoid: Level 1 when both roots are < 0, Level 2 when the larger is 0, else by
// its T2.
PhugoidFlyingQualities phugoid_flying_qualities(const Mode& phugoid);

}  // namespace phugoid
