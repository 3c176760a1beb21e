// The engine model and its presets (notes §10.1, item 3).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace phugoid {

// Thrust at fixed throttle: F/F_e = (V/V_e)^n_V (rho/rho_e)^n_rho (notes §10.1, item 3).
struct Engine {
    double n_V = 0.0;
    double n_rho = 1.0;
    std::string preset;  // the preset name it came from, or empty for explicit exponents
};

// The engine a preset name stands for ("subsonic_jet": n_V = 0, n_rho = 1), if it is one.
std::optional<Engine> engine_preset(std::string_view name);

// Every preset name, in the order of the notes' table, for messages.
std::vector<std::string_view> engine_preset_names();

}  // namespace phugoid
