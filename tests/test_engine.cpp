// Engine presets: the exponents of the notes' table of 2 n_rho - n_V (§10.1, item 3).
#include <gtest/gtest.h>

#include <string_view>
#include <vector>

#include "core/engine.hpp"

namespace {

TEST(EnginePresets, ExponentsOfTheNotesTable) {
    struct Expected {
        const char* name;
        double n_V, n_rho;
    };
    for (const Expected& e : {Expected{"rocket", 0, 0}, Expected{"ramjet", 2, 1}, Expected{"supersonic_jet", 1, 1},
                              Expected{"subsonic_jet", 0, 1}, Expected{"turbofan", -0.5, 1},
                              Expected{"turboprop", -1, 1}, Expected{"piston", -1, 1}}) {
        const auto engine = phugoid::engine_preset(e.name);
        ASSERT_TRUE(engine) << e.name;
        EXPECT_EQ(engine->n_V, e.n_V) << e.name;
        EXPECT_EQ(engine->n_rho, e.n_rho) << e.name;
        EXPECT_EQ(engine->preset, e.name);
    }
    EXPECT_FALSE(phugoid::engine_preset("turbofun"));
    EXPECT_FALSE(phugoid::engine_preset(""));
    const std::vector<std::string_view> names{"rocket",   "ramjet",    "supersonic_jet", "subsonic_jet",
                                              "turbofan", "turboprop", "piston"};
    EXPECT_EQ(phugoid::engine_preset_names(), names);
}

}  // namespace
