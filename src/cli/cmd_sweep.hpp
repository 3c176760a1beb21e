// phugoid sweep: the analysis over the cartesian product of varied keys, one row per point,
// streamed in order by several threads.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/output.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

struct SweepOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;  // --set KEY=VALUE, applied before the sweep
    std::vector<std::string> vary;       // --vary KEY=SPEC, the first one outermost
    std::vector<std::string> columns;    // --columns a,b,c; empty: every column
    int precision = 0;                   // significant digits; 0: shortest round-trip (table: 6)
    bool no_header = false;
    bool decimal_comma = false;
    int threads = 0;                     // 0: the cores available
    std::optional<std::string> shard;    // --shard K/N; none: every point
    OutputOptions output;
};
void setup_sweep(CLI::App& cmd, SweepOptions& options);
int run_sweep(const SweepOptions& options, Streams streams);

// The cores this process may run on (sched_getaffinity), at least 1.
int available_cores();

}  // namespace phugoid::cli
