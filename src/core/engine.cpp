#include "core/engine.hpp"

#include <array>

namespace phugoid {
namespace {

struct EnginePreset {
    std::string_view name;
    double n_V;
    double n_rho;
};

// (n_V, n_rho) from the notes' table of 2 n_rho - n_V.
constexpr std::array engine_presets{
    EnginePreset{"rocket", 0.0, 0.0},         EnginePreset{"ramjet", 2.0, 1.0},
    EnginePreset{"supersonic_jet", 1.0, 1.0}, EnginePreset{"subsonic_jet", 0.0, 1.0},
    EnginePreset{"turbofan", -0.5, 1.0},      EnginePreset{"turboprop", -1.0, 1.0},
    EnginePreset{"piston", -1.0, 1.0},
};

}  // namespace

std::optional<Engine> engine_preset(std::string_view name) {
    for (const EnginePreset& preset : engine_presets) {
        if (preset.name == name) return Engine{preset.n_V, preset.n_rho, std::string(name)};
    }
    return std::nullopt;
}

std::vector<std::string_view> engine_preset_names() {
    std::vector<std::string_view> names;
    for (const EnginePreset& preset : engine_presets) names.push_back(preset.name);
    return names;
}

}  // namespace phugoid
