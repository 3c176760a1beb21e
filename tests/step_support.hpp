// The step cases shared by the tests of core/step, core/settling and core/retrim: a few aircraft
// and conditions (regular and singular A) with a control step and an initial state.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/analysis.hpp"
#include "core/step.hpp"
#include "test_support.hpp"

namespace phugoid::test {

struct StepCase {
    std::string name;
    phugoid::Aircraft aircraft;
    phugoid::Condition condition;
    Eigen::Vector2d control;
    Eigen::Vector3d x0;
};
inline void PrintTo(const StepCase& c, std::ostream* os) { *os << c.name; }

inline phugoid::Condition constant_density() {
    phugoid::Condition c = level_flight(0.0, 200.0);
    c.atmosphere = phugoid::AtmosphereModel::constant_density;
    return c;
}

inline std::vector<StepCase> step_cases() {
    phugoid::Condition hot = level_flight(9000.0, 220.0);
    hot.isa_offset_K = 15.0;
    return {
        {"ThrustSeaLevel", mirage(), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()},
        {"AlphaSeaLevel", mirage(), level_flight(0.0, 200.0), {1.0 * deg, 0.0}, Eigen::Vector3d::Zero()},
        {"BothFromPerturbation", mirage(), level_flight(12000.0, 200.0), {-0.5 * deg, 0.05}, {0.05, 30.0, 0.0}},
        {"TurbofanIsaPlus15", with_engine(-0.5, 1.0), hot, {0.2 * deg, -0.05}, Eigen::Vector3d::Zero()},
        {"ConstantDensityThrust", mirage(), constant_density(), {0.0, 0.1}, Eigen::Vector3d::Zero()},
        {"ConstantDensityAlphaFromPerturbation", mirage(), constant_density(), {0.5 * deg, 0.0}, {0.01, 20.0, 0.0}},
        {"RocketThrust", with_engine(0.0, 0.0), level_flight(0.0, 200.0), {0.0, 0.1}, Eigen::Vector3d::Zero()},
        {"RamjetAlpha", with_engine(2.0, 1.0), level_flight(9000.0, 200.0), {0.3 * deg, 0.0}, Eigen::Vector3d::Zero()},
    };
}

struct Prepared {
    phugoid::Case c;
    phugoid::Analysis analysis;
    phugoid::StepResponse step;
};

inline Prepared prepare(const StepCase& sc) {
    Prepared p{aircraft_case(sc.aircraft, sc.condition, {perturbation(sc.x0(0), sc.x0(1), sc.x0(2))}), {}, {}};
    p.analysis = phugoid::analyze(p.c);
    if (p.analysis.ok()) p.step = phugoid::step_response(*p.analysis.model, p.analysis.roots, sc.x0, sc.control);
    return p;
}

inline std::string step_case_name(const testing::TestParamInfo<StepCase>& param_info) { return param_info.param.name; }

}  // namespace phugoid::test
