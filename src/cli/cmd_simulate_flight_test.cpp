// phugoid simulate-flight-test: a synthetic flight-test record of known truth from the case's own
// CG model (nonlinear or linear), with seeded sensor noise and gusts (core/synthetic_flight.hpp).
#include <charconv>
#include <filesystem>
#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/loaded_case.hpp"
#include "core/analysis.hpp"
#include "core/constants.hpp"
#include "core/linear_model.hpp"
#include "core/synthetic_flight.hpp"
#include "io/atomic_file.hpp"
#include "io/case_loader.hpp"
#include "io/case_schema.hpp"
#include "io/flight_test.hpp"
#include "io/input_error.hpp"
#include "io/number_format.hpp"
#include "io/outcome_text.hpp"
#include "io/units.hpp"
#include "io/yaml_tree.hpp"

namespace phugoid::cli {

void setup_simulate_flight_test(CLI::App& cmd, SimulateFlightTestOptions& o) {
    add_case_arguments(cmd, o.files, o.overrides,
                       "case files (YAML) merged in order, with aircraft:, condition: and a simulate: section; - reads "
                       "standard input",
                       "override a key after the files are merged, e.g. --set simulate.seed=7 (repeatable)");
    cmd.add_option("--seed", o.seed, "the random generator's seed (a whole number >= 0; default simulate.seed, else 1)")
        ->transform(whole_number_from(0, "seed"));
    cmd.add_option("--output", o.output_path, "the record's CSV file (default: standard output)");
    cmd.add_option("--case", o.case_path,
                   "also write a ready case for phugoid identify: the case as merged (every model it holds) without "
                   "its simulate: section, and a flight_test: "
                   "pointing at the --output CSV (which --case then requires)");
    cmd.add_option("--truth", o.truth_path, "also write the truth (the linear CG phugoid, trim, gust intensity, seed and settings) as JSON");
    cmd.footer(
        "Examples:\n"
        "  phugoid simulate-flight-test configs/lab-airplane.yaml --output run1.csv --case run1.yaml\n"
        "  phugoid identify run1.yaml\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input, 3 no trim.");
}

namespace {

struct OutUnit {
    std::string symbol, column;
    double to_si = 1.0;  // of the quantity's reported unit: m/s, m, deg
};

OutUnit out_unit(const std::string& symbol, io::Dimension d) {
    const io::QuantityResult q = io::parse_quantity("1 " + symbol, d);
    double si = q.quantity ? q.quantity->value_si : 1.0;
    if (d == io::Dimension::angle) si *= constants::rad_deg;
    return {symbol, std::string(io::unit_column_name(symbol)), si};
}

std::string yaml_number(double x) { return io::format_roundtrip(x); }

// The case as merged (its files and --set), without its simulate: and flight_test: sections, so
// that every model the case holds (pitch data, derivatives, perturbations) is the identify case's
// too; then a flight_test: pointing at the record.
std::string case_text(const io::Node& root, const Case& c, const std::string& csv, const std::array<OutUnit, 5>& u,
                      const SyntheticRecord& rec) {
    io::Node kept = root;
    std::erase_if(kept.entries, [](const io::Entry& e) {
        return e.key == io::keys::simulate || e.key == io::keys::flight_test || e.key == io::keys::name;
    });
    std::string t = fmt::format("# Written by phugoid simulate-flight-test: the record {} of this airplane.\n", csv);
    t += fmt::format("name: {}\n", nlohmann::json(c.name + " (synthetic flight test)").dump());
    if (!kept.entries.empty()) t += io::to_yaml(kept);
    t += fmt::format("flight_test:\n  file: {}\n", nlohmann::json(csv).dump());
    t += fmt::format("  columns: {{time: time_s, speed: speed_{}, altitude: altitude_{}, pitch: pitch_{}, alpha: alpha_{}, "
                     "elevator: elevator_{}}}\n",
                     u[0].column, u[1].column, u[2].column, u[3].column, u[4].column);
    t += fmt::format("  units: {{time: s, speed: {}, altitude: {}, pitch: {}, alpha: {}, elevator: {}}}\n", u[0].symbol,
                     u[1].symbol, u[2].symbol, u[3].symbol, u[4].symbol);
    t += fmt::format("  window: [{} s, {} s]\n", yaml_number(rec.times_s.front()), yaml_number(rec.times_s.back()));
    return t;
}

}  // namespace

int run_simulate_flight_test(const SimulateFlightTestOptions& o, Streams s) {
    io::CaseTree tree = case_tree_of(o.files, o.overrides);
    const Case c = io::to_case(tree.root, tree.default_name);
    if (!c.aircraft || !c.condition)
        throw io::InputError(tree.root.where, "", "simulate-flight-test needs aircraft: and condition: (the CG model)");
    const io::Entry* sim = io::find_entry(tree.root, io::keys::simulate);
    if (sim == nullptr)
        throw io::InputError(tree.root.where, "", "missing required key \"simulate\" (at least simulate.duration)");
    io::SimulateSpec spec = io::read_simulate(sim->value, std::string(io::keys::simulate));
    if (!o.seed.empty()) {
        std::uint64_t v = 0;
        std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), v);
        spec.settings.seed = v;
    }
    if (!o.case_path.empty() && o.output_path.empty())
        throw io::InputError({"--case", 0, 0}, "", "needs --output: the case points at the record's CSV file");
    const Analysis an = analyze(c);
    if (!an.ok() || !an.trim) {
        s.err << fmt::format("phugoid simulate-flight-test: error: no trim: {}\n", io::analysis_failure_text(an, false));
        return exit_no_trim;
    }
    if (an.roots.kind != RootsKind::oscillatory)
        throw io::InputError(sim->key_where, "simulate", "the CG model has no phugoid pair to start (start: phugoid)");
    if (spec.perturbation) {
        // start: perturbation: the case's own initial condition (both modes excited, as response shows).
        if (*spec.perturbation > c.perturbations.size())
            throw io::InputError(spec.perturbation_where.file.empty() ? sim->key_where : spec.perturbation_where, "simulate.perturbation",
                                 fmt::format("start: perturbation {} of a case with {} perturbations", *spec.perturbation,
                                             c.perturbations.size()));
        spec.settings.x0 = perturbation_state(c.perturbations[*spec.perturbation - 1], an.trim->speed_mps);
    }
    const SyntheticRecord rec = synthetic_flight(c, an.cg(), spec.settings);
    if (rec.status != SimulationStatus::ok)
        s.err << fmt::format("phugoid simulate-flight-test: warning: the nonlinear run stopped at {} s; the record is "
                             "shorter\n",
                             io::format_significant(rec.stopped_at_s, 6));

    const std::array<OutUnit, 5> u{out_unit(spec.units[0], io::Dimension::speed), out_unit(spec.units[1], io::Dimension::length),
                                   out_unit(spec.units[2], io::Dimension::angle), out_unit(spec.units[3], io::Dimension::angle),
                                   out_unit(spec.units[4], io::Dimension::angle)};
    std::string csv = fmt::format("time_s,speed_{},altitude_{},pitch_{},alpha_{},elevator_{}\n", u[0].column, u[1].column,
                                  u[2].column, u[3].column, u[4].column);
    for (std::size_t k = 0; k < rec.times_s.size(); ++k)
        csv += fmt::format("{},{},{},{},{},{}\n", io::format_roundtrip(rec.times_s[k]),
                           io::format_roundtrip(rec.speed_mps[k] / u[0].to_si), io::format_roundtrip(rec.altitude_m[k] / u[1].to_si),
                           io::format_roundtrip(rec.pitch_deg[k] / u[2].to_si), io::format_roundtrip(rec.alpha_deg[k] / u[3].to_si),
                           io::format_roundtrip(rec.elevator_deg[k] / u[4].to_si));
    if (!o.truth_path.empty()) {
        const SyntheticTruth& t = rec.truth;
        const SyntheticSettings& st = spec.settings;
        const nlohmann::json truth = {
            {"name", c.name},
            {"model", st.model == SyntheticModel::linear ? "linear" : "nonlinear"},
            {"phugoid",
             {{"natural_frequency_rad_s", t.natural_frequency_rad_s},
              {"damping_ratio", t.damping_ratio},
              {"period_s", t.period_s},
              {"sigma_per_s", t.sigma_per_s},
              {"omega_d_rad_s", t.omega_d_rad_s}}},
            {"s1", t.s1},
            {"trim", {{"speed_mps", t.speed_mps}, {"altitude_m", t.altitude_m}, {"alpha_deg", t.alpha_deg}}},
            {"q_alpha_rad2_s", t.q_alpha},
            {"seed", st.seed},
            {"settings",
             {{"amplitude_mps", st.amplitude_mps.value_or(0.05 * t.speed_mps)},
              {"duration_s", st.duration_s},
              {"sample_interval_s", st.sample_interval_s},
              {"start_time_s", st.start_time_s},
              {"white", {st.white.speed_mps, st.white.altitude_m, st.white.pitch_deg, st.white.alpha_deg}},
              {"coloured", {st.coloured.speed_mps, st.coloured.altitude_m, st.coloured.pitch_deg, st.coloured.alpha_deg}},
              {"time_constant_s", st.time_constant_s},
              {"gust_mps", st.gust_mps},
              {"drift", {st.drift_speed_mps2, st.drift_altitude_mps, st.drift_pitch_deg_s}},
              {"elevator_deg", st.elevator_deg}}}};
        io::write_file_atomically(o.truth_path, truth.dump(2) + "\n");
    }
    if (!o.case_path.empty()) {
        namespace fs = std::filesystem;
        const fs::path case_dir = fs::absolute(fs::path(o.case_path)).parent_path();
        const std::string relative = fs::absolute(fs::path(o.output_path)).lexically_relative(case_dir).generic_string();
        io::write_file_atomically(o.case_path, case_text(tree.root, c, relative, u, rec));
    }
    if (o.output_path.empty()) {
        s.out << csv;
        s.out.flush();
        if (!s.out) throw io::IoError("cannot write to standard output");
    } else {
        io::write_file_atomically(o.output_path, csv);
    }
    return exit_ok;
}

Command simulate_flight_test_command() {
    return make_command<SimulateFlightTestOptions>(
        "simulate-flight-test",
        "A synthetic flight-test record of known truth (simulate: section): the case's free phugoid, nonlinear or "
        "linear, with seeded white and coloured sensor noise, drift and gusts, bit-reproducible; --case writes a "
        "ready case for phugoid identify.",
        setup_simulate_flight_test, run_simulate_flight_test);
}

}  // namespace phugoid::cli
