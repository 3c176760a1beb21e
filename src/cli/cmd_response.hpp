// phugoid response: time histories of the free response (notes §10.3), linear and nonlinear.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/option_checks.hpp"  // the checks of the options that setup_x declares
#include "cli/output.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

struct ResponseOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;  // --set KEY=VALUE
    std::size_t perturbation = 1;        // 1-based
    std::string t_end;                   // empty: the default horizon
    std::string dt;                      // empty: the default step
    bool nonlinear = false;
    std::string model = "cg";            // "cg" (the notes' point-mass model) or "full" (5 states)
    double tolerance = 1e-10;            // the integrator's relative tolerance
    int precision = 0;                   // CSV significant digits; 0: round-trip
    OutputOptions output;
};
void setup_response(CLI::App& cmd, ResponseOptions& options);
int run_response(const ResponseOptions& options, Streams streams);

}  // namespace phugoid::cli
