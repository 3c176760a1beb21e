// The `flight_test:` and `simulate:` sections of a case (phugoid identify, phugoid simulate-flight-test)
// and the recording a flight test points at: its CSV read with every value located (file:line:column),
// units converted at the boundary (speed m/s, altitude m, time s; angles kept in degrees), missing values
// and placeholders, the analysis window (fixed, or found from the elevator held in a band).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/identify.hpp"
#include "core/synthetic_flight.hpp"
#include "io/input_error.hpp"
#include "io/yaml_tree.hpp"

namespace phugoid::io {

// The recorded quantities, in the order of the spec's tables.
// temperature: the static air temperature, for CAS to TAS and the height scale (not a channel).
enum class Quantity { time, speed, altitude, pitch, alpha, elevator, temperature };
inline constexpr std::array<std::string_view, 7> quantity_names{"time",  "speed",    "altitude",   "pitch",
                                                                "alpha", "elevator", "temperature"};
inline constexpr std::size_t quantity_count = quantity_names.size();
std::string_view quantity_name(Quantity q);
// The unit of a quantity once read: s, m/s, m, deg, K.
std::string_view si_unit_of(Quantity q);

struct ColumnRef {
    std::optional<std::string> header;  // a header name
    std::optional<std::size_t> index;   // 1-based
    std::string unit;                   // as written
    double to_si = 1.0;                 // value * to_si + offset: the quantity's reported unit (angles: deg)
    double offset = 0.0;                // degC: 273.15 (the one affine unit, for a temperature column)
    Location where;                     // of the mapping in the case file
};

struct AutoWindow {
    std::optional<std::array<double, 2>> search_s;
    double tolerance_deg = 0.05;
    double settle_s = 2.0;
};

struct FlightTestSpec {
    std::string file;  // resolved against the folder of the YAML file that names it
    bool columns_layout = false;  // layout: columns, a folder of one file per quantity (default for a folder)
    Location file_where;
    char delimiter = 0;  // 0: auto
    bool decimal_comma = false;
    bool header = true;
    std::array<std::optional<ColumnRef>, quantity_count> columns;
    std::optional<std::array<double, 2>> window_s;  // fixed
    std::optional<AutoWindow> auto_window;
    Location window_where;
    std::vector<Quantity> channels, joint;
    identify::Drift drift = identify::Drift::linear;
    std::vector<double> missing_values;
    bool speed_is_cas = false;            // speed_is: cas (converted to TAS in the window)
    std::optional<double> isa_offset_K;  // for the height scale; default condition.isa_offset, else 0
    bool mapped(Quantity q) const { return columns[static_cast<std::size_t>(q)].has_value(); }
};

// Reads `flight_test:` (node) at `path`. Throws InputError located at the offending key.
FlightTestSpec read_flight_test(const Node& node, const std::string& path);

// `simulate:` into the core's settings (amplitude defaults to 5 % of V_e there) and the units written.
struct SimulateSpec {
    SyntheticSettings settings;
    std::array<std::string, 5> units{"m/s", "m", "deg", "deg", "deg"};  // speed altitude pitch alpha elevator
    bool duration_given = false;
    std::optional<std::size_t> perturbation;  // start: perturbation: the case's perturbations[n - 1]
    Location perturbation_where;
};
SimulateSpec read_simulate(const Node& node, const std::string& path);

// A recording read: every mapped quantity's values (NaN where missing) and where each row was.
struct Recording {
    std::string file;
    std::size_t rows = 0;
    std::vector<double> time_s;
    std::array<std::vector<double>, quantity_count> values;  // empty when not mapped
    std::array<std::string, quantity_count> column_names;    // the header (or "column N")
    std::array<std::size_t, quantity_count> column_index{};  // 1-based field of each mapped quantity
    std::vector<int> line;                                    // file line of each row (layout table)
    bool columns_layout = false;
    std::array<std::string, quantity_count> files;            // layout columns: each quantity's file
    std::array<std::vector<int>, quantity_count> lines;       // layout columns: its line of each row
    // Where row r of quantity q is: file:line:field.
    Location where(std::size_t q, std::size_t r) const;
};
// Parses the CSV text named `file` (tests) or reads the spec's file (throws IoError if unreadable).
Recording parse_recording(const FlightTestSpec& spec, const std::string& file, std::string_view text);
Recording read_recording(const FlightTestSpec& spec);
// layout: columns: the mapped quantities' files (name, text) of the folder, one value per line.
Recording parse_columns(const FlightTestSpec& spec, const std::string& folder,
                        const std::array<std::optional<std::pair<std::string, std::string>>, quantity_count>& files);

// The rows used: [first, last], with how they were chosen.
struct Window {
    std::size_t first = 0, last = 0;
    bool automatic = false;
    double run_start_s = 0.0, run_end_s = 0.0, elevator_mid_deg = 0.0, elevator_range_deg = 0.0;
    std::size_t missing_ignored = 0;  // missing values of mapped columns outside the rows used
    std::size_t samples() const { return last - first + 1; }
};
// The longest run of consecutive elevator samples whose spread is at most `band` (ties: the
// earliest), by a two-pointer sweep with monotone deques, O(N); missing samples (NaN) end a run.
// Returns [i, j] of the run, empty when there is no sample.
std::optional<std::array<std::size_t, 2>> longest_band_run(const std::vector<double>& e, double band);

// speed_is: cas: the speed column's rows of the window converted to true airspeed, with the altitude
// column as the pressure altitude (ISA) and T the temperature column's where it is mapped, else
// T_ISA + isa_offset. Throws InputError (located) at the first row with M >= 1.
void convert_calibrated_airspeed(const FlightTestSpec& spec, Recording& rec, const Window& window, double isa_offset_K);

// The static temperature of the window, at its mean pressure altitude: T the temperature column's mean
// over the window where it is mapped, else T_ISA + isa_offset. Empty without the altitude column, or
// outside the ISA.
struct WindowTemperature {
    double pressure_altitude_m = 0.0, temperature_K = 0.0, isa_temperature_K = 0.0;
    // The factor from pressure-altitude deviations to real height: dz = (T/T_ISA) dH.
    double height_scale() const { return temperature_K / isa_temperature_K; }
    double isa_offset_K() const { return temperature_K - isa_temperature_K; }
};
std::optional<WindowTemperature> window_temperature(const Recording& rec, const Window& window, double isa_offset_K);

// Chooses the window and checks the rows used: missing values, plausibility (exit 2, located).
Window select_window(const FlightTestSpec& spec, const Recording& rec);

}  // namespace phugoid::io
