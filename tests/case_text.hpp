// Case texts and helpers shared by the tests of the case loader's parts (test_yaml_tree.cpp,
// test_case_schema.cpp, test_case_merge.cpp, test_case_loader.cpp).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/case_loader.hpp"

namespace case_text {

using phugoid::Case;
using phugoid::io::InputError;
using phugoid::io::IoError;
using phugoid::io::load_case;
using phugoid::io::load_case_from_strings;
using phugoid::io::Override;

inline constexpr double pi = 3.14159265358979323846;
inline constexpr double deg = pi / 180.0;

// Lines 1-9; wing_area's value starts at line 4, column 14.
inline const std::string kMirage = R"(name: Mirage III
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.0384615 /deg
  CD0: 0.015
  k: 0.4
  alpha_max: 26 deg
  engine: subsonic_jet
)";

inline const std::string kCondition = R"(condition:
  altitude: 0 m
  speed: 200 m/s
)";

inline const std::string kValidKeys =
    "(valid keys: mass, wing_area, thrust_angle, CL0, CL_alpha, CD0, k, alpha_max, engine, chord, pitch_inertia, "
    "Cm_alpha, Cm_q, Cm0, Cm_alpha_dot, CL_q, CL_alpha_dot, CL_delta, Cm_delta, CL_M, CD_M, Cm_M)";

inline std::string Replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no \"" << from << "\" in the test text";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

inline Case Load(const std::string& text, const std::vector<Override>& overrides = {}) {
    return load_case_from_strings({"mirage.yaml"}, {text}, overrides);
}

// The what() of the InputError that loading throws, or a note that it did not throw one.
inline std::string ErrorOf(const std::vector<std::string>& names, const std::vector<std::string>& texts,
                    const std::vector<Override>& overrides = {}) {
    try {
        load_case_from_strings(names, texts, overrides);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

inline std::string ErrorOf(const std::string& text, const std::vector<Override>& overrides = {}) {
    return ErrorOf({"mirage.yaml"}, {text}, overrides);
}

}  // namespace case_text
