// One options struct (the command's typed request), setup and run function per subcommand, and its
// entry in the command table of app.cpp (cli/command.hpp).
#pragma once

#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/command.hpp"
#include "cli/option_checks.hpp"  // the checks of the options that setup_x declares
#include "cli/output.hpp"
#include "core/analysis.hpp"

namespace CLI {
class App;
}

namespace phugoid::cli {

// The entry of each subcommand in the table of app.cpp, each defined in its cmd_NAME.cpp.
Command analyze_command();
Command atmosphere_command();
Command response_command();
Command step_command();
Command sweep_command();
Command columns_command();
Command keys_command();
Command units_command();
Command init_command();
Command identify_command();
Command simulate_flight_test_command();
Command import_command();
Command export_command();

struct AnalyzeOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;  // --set KEY=VALUE
    std::string table = "summary";       // CSV: summary | responses
    std::vector<std::string> columns;    // --columns a,b,c: the summary's, in this order; empty: all
    int precision = 0;                   // significant digits; 0: round-trip (CSV, TSV), 6 (table)
    OutputOptions output;
};
void setup_analyze(CLI::App& cmd, AnalyzeOptions& options);
int run_analyze(const AnalyzeOptions& options, Streams streams);
// The exit code of an analysis's outcome: exit_ok, or exit_no_trim for every failure.
ExitCode exit_code(AnalysisStatus status);

struct AtmosphereOptions {
    std::string from = "0 m";
    std::string to = "20000 m";
    std::string step = "1000 m";
    std::string isa_offset = "0 K";
    int precision = 0;  // significant digits; 0: round-trip in CSV, 6 in a table
    OutputOptions output;
};
void setup_atmosphere(CLI::App& cmd, AtmosphereOptions& options);
int run_atmosphere(const AtmosphereOptions& options, Streams streams);

struct ColumnsOptions {
    OutputOptions output;
};
void setup_columns(CLI::App& cmd, ColumnsOptions& options);
int run_columns(const ColumnsOptions& options, Streams streams);

// The case-file keys, from the schema: table, CSV or JSON; --names prints the paths --set takes.
struct KeysOptions {
    bool names = false;
    OutputOptions output;
};
void setup_keys(CLI::App& cmd, KeysOptions& options);
int run_keys(const KeysOptions& options, Streams streams);

// The accepted units, by kind.
struct UnitsOptions {
    OutputOptions output;
};
void setup_units(CLI::App& cmd, UnitsOptions& options);
int run_units(const UnitsOptions& options, Streams streams);

// A commented template case (the notes' Mirage III) on stdout or in FILE.
struct InitOptions {
    std::string path;  // empty: standard output
    bool force = false;
};
void setup_init(CLI::App& cmd, InitOptions& options);
int run_init(const InitOptions& options, Streams streams);

struct IdentifyOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;
    std::string method = "ls";       // ls | peaks | equation-error | output-error
    std::string table = "summary";   // CSV: summary | fit | comparison
    std::string plot;                // --plot PATH: the figure of the joint fit (gnuplot)
    int precision = 0;
    OutputOptions output;
};
void setup_identify(CLI::App& cmd, IdentifyOptions& options);
int run_identify(const IdentifyOptions& options, Streams streams);

struct SimulateFlightTestOptions {
    std::vector<std::string> files;
    std::vector<std::string> overrides;
    std::string seed;         // empty: simulate.seed
    std::string output_path;  // the CSV; empty: standard output
    std::string case_path;    // --case: a ready case for phugoid identify
    std::string truth_path;   // --truth: the generating model's phugoid and the settings (JSON)
};
void setup_simulate_flight_test(CLI::App& cmd, SimulateFlightTestOptions& options);
int run_simulate_flight_test(const SimulateFlightTestOptions& options, Streams streams);

// phugoid import avl FILE.st [FILE.run] [FILE.mass], phugoid import vspaero FILE.stab: a commented case
// file (docs/import.md).
struct ImportOptions {
    std::string format;              // avl, vspaero, datcom
    std::vector<std::string> files;  // AVL: by extension (.st, .run, .mass); VSPAERO: the .stab
    std::string run, mass;           // --run, --mass: any extension
    int run_case = 0;                // 0: the one that matches the .st's title
    std::string length_unit, mass_unit, elevator, x_cg, atmosphere, name;
    std::string alpha;               // --alpha: the block of this angle of attack (VSPAERO)
    double mach = -1.0;              // --mach; < 0: not given
    std::string altitude, case_text, configuration;  // --altitude, --case, --configuration (DATCOM)
    std::vector<std::string> overrides;  // --set KEY=VALUE
    bool partial = false;
    std::string output;
};
void setup_import(CLI::App& cmd, ImportOptions& options);
int run_import(const ImportOptions& options, Streams streams);
// The linear models as a script or a file for control work (docs/export.md).
struct ExportOptions {
    std::string format;  // octave | matlab | python | json | csv
    std::vector<std::string> files;
    std::vector<std::string> overrides;
    std::string model = "all";  // all | full | cg | etkin
    std::string table;          // CSV: matrices (default) | transfer_functions
    OutputOptions output;       // the path and --decimal-comma
};
void setup_export(CLI::App& cmd, ExportOptions& options);
int run_export(const ExportOptions& options, Streams streams);

}  // namespace phugoid::cli
