// phugoid step: the response to a step in angle of attack and thrust (notes §10.5).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/output.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

struct StepOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;  // --set KEY=VALUE
    std::string dalpha = "0 deg";        // an angle
    std::string dthrust = "0";           // dF/F_e
    std::string delevator = "0 deg";     // an angle; the full model's elevator step
    std::size_t perturbation = 0;        // 1-based; 0: start at trim
    std::string t_end;
    std::string dt;
    bool nonlinear = false;
    std::string model = "cg";            // "cg", "full" or "etkin"
    double tolerance = 1e-10;
    int precision = 0;
    OutputOptions output;
};
void setup_step(CLI::App& cmd, StepOptions& options);
int run_step(const StepOptions& options, Streams streams);

}  // namespace phugoid::cli
