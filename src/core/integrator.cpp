#include "core/integrator.hpp"

#include "core/atmosphere.hpp"
#include "core/constants.hpp"

namespace phugoid {

ModelDomain model_domain(const Condition& cond, int alpha_index, double alpha_e_rad) {
    ModelDomain d;
    d.alpha_index = alpha_index;
    d.alpha_e_rad = alpha_e_rad;
    if (cond.atmosphere == AtmosphereModel::isa) {
        d.dz_min_m = height_between(cond.altitude_m, constants::isa_bottom_m, cond.isa_offset_K);
        d.dz_max_m = height_between(cond.altitude_m, constants::isa_top_m, cond.isa_offset_K);
    }
    return d;
}

}  // namespace phugoid
