// phugoid import: a case file from the stability derivatives of AVL (docs/import.md).
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "io/case_loader.hpp"
#include "io/import/avl.hpp"
#include "io/import/import_case.hpp"
#include "io/input_error.hpp"
#include "io/units.hpp"

namespace phugoid::cli {

void setup_import(CLI::App& cmd, ImportOptions& o) {
    cmd.add_option("format", o.format, "the source's program: avl, vspaero or datcom")->required();
    cmd.add_option("files", o.files,
                   "the source files: AVL's .st (required), .run and .mass (told apart by their extension); "
                   "VSPAERO's .stab; DATCOM's for006.dat");
    cmd.add_option("--run", o.run, "AVL's .run file (mass, inertia, flight condition), whatever its extension");
    cmd.add_option("--mass", o.mass, "AVL's .mass file (the units Lunit, Munit), whatever its extension");
    cmd.add_option("--run-case", o.run_case, "which run case of a .run holding several")
        ->transform(whole_number(1, 100000, "a run case's number"));
    cmd.add_option("--length-unit", o.length_unit,
                   "one length unit of the source: m, ft, in, cm, mm, km or \"0.0254 m\" (VSPAERO always; AVL without "
                   "a .mass)");
    cmd.add_option("--mass-unit", o.mass_unit, "one mass unit of the source: kg, g, lb, slug or \"0.001 kg\"");
    cmd.add_option("--elevator", o.elevator,
                   "the pitch control (AVL control name or d3/d03; VSPAERO control group or ConGrp_2); default: the "
                   "one control named like \"elev\"");
    cmd.add_option("--alpha", o.alpha,
                   "VSPAERO, DATCOM: the block (row) of this angle of attack (an angle, bare = rad: 4deg), to 1e-6 deg");
    cmd.add_option("--mach", o.mach, "VSPAERO, DATCOM: the block (page) of this Mach number")
        ->transform(number_between(0.0, 10.0, "a Mach number"));
    cmd.add_option("--altitude", o.altitude, "DATCOM: the page of this altitude (a length, bare = m)");
    cmd.add_option("--case", o.case_text, "DATCOM: the page whose case id (CASEID) contains TEXT");
    cmd.add_option("--configuration", o.configuration,
                   "DATCOM: the configuration whose line contains TEXT (default: the one with the most components)");
    cmd.add_option("--set", o.overrides, "KEY=VALUE: a case key (phugoid keys --names) that wins over the source");
    cmd.add_option("--x-cg", o.x_cg,
                   "the CG's x in the source's geometry axes (a length, bare = m), overriding the .run's X_cg");
    cmd.add_option("--atmosphere", o.atmosphere,
                   "isa or constant_density (default: constant_density for AVL's and VSPAERO's density, isa for DATCOM's "
                   "altitude)")
        ->transform(one_of({"isa", "constant_density"}));
    cmd.add_option("--name", o.name, "the case's name (default: the source's title)");
    cmd.add_flag("--partial", o.partial,
                 "write the case even when required keys are missing (each as a comment, with a warning)");
    cmd.add_option("--output", o.output, "write the case to FILE (atomically) instead of standard output");
    cmd.footer(
        "Every number of the case cites its source line; a key the source lacks is written as a comment, never as "
        "a silent zero.\n"
        "AVL's own eigenmodes differ from the imported case's: AVL adds the apparent mass and inertia of the air "
        "(its short period is slower), linearizes at the run's elevation angle without thrust (the phugoid's "
        "damping differs), and its force derivatives have no thrust law (engine: subsonic_jet is assumed). The "
        "phugoid's frequency agrees to about 0.1 %.\n"
        "Examples:\n  phugoid import avl plane.st --run plane.run --mass plane.mass > plane.yaml\n"
        "  phugoid analyze plane.yaml\n"
        "  phugoid import vspaero plane.stab --length-unit m --alpha 3deg --set aircraft.mass=\"8.1 kg\" \\\n"
        "    --set aircraft.pitch_inertia=\"1.9 kg m^2\" --set aircraft.engine=turboprop > plane.yaml\n"
        "  phugoid import datcom for006.dat --alpha 2deg --set aircraft.mass=\"1100 kg\" \\\n"
        "    --set aircraft.pitch_inertia=\"1800 kg m^2\" --set aircraft.engine=piston > plane.yaml");
}

namespace {

std::string import_read_file(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw io::IoError(fmt::format("{}: it is a directory", path));
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw io::IoError(fmt::format("{}: {}", path, error != 0 ? io::system_error_text(error) : "cannot open the file"));
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw io::IoError(fmt::format("{}: read error", path));
    return buffer.str();
}

std::string import_extension(const std::string& path) {
    const std::string name = io::import::base_name(path);
    const std::size_t dot = name.rfind('.');
    return dot == std::string::npos ? "" : io::import::lowercase(name.substr(dot));
}

// The command line as typed, the file arguments reduced to their base names, quoted where a shell needs it.
std::string import_command_line(const std::vector<std::string>& args) {
    std::string out = "phugoid import";
    bool value_is_file = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string a = args[i];
        const bool option = a.starts_with("--");
        if (value_is_file || (!option && i > 0)) a = io::import::base_name(a);
        value_is_file = a == "--run" || a == "--mass";
        if (a.find_first_of(" \"'$`\\#;&|<>()*?") != std::string::npos) {
            std::string quoted;
            for (const char ch : a) {
                if (ch == '"' || ch == '\\' || ch == '$' || ch == '`') quoted += '\\';
                quoted += ch;
            }
            const std::size_t eq = quoted.find('=');
            a = eq != std::string::npos && !quoted.starts_with("--")
                    ? quoted.substr(0, eq + 1) + "\"" + quoted.substr(eq + 1) + "\""
                    : "\"" + quoted + "\"";
        }
        out += " " + a;
    }
    return out;
}

}  // namespace

int run_import(const ImportOptions& o, Streams s) {
    namespace imp = io::import;
    const std::string format = imp::lowercase(o.format);
    if (format != "avl" && format != "vspaero" && format != "datcom")
        throw io::InputError({}, "",
                             fmt::format("phugoid import: expected the source's program, avl, vspaero or datcom, got {}{}",
                                         io::in_quotes(o.format),
                                         io::did_you_mean(o.format, std::vector<std::string_view>{"avl", "vspaero", "datcom"})));
    imp::ImportOptions options;
    if (!o.length_unit.empty()) {
        options.length_unit_m = imp::length_unit(o.length_unit);
        if (!options.length_unit_m)
            throw io::InputError({"--length-unit", 0, 0}, "",
                                 fmt::format("expected m, cm, mm, km, ft, in or a value and one of them such as "
                                             "\"0.0254 m\", got {}",
                                             io::in_quotes(o.length_unit)));
        options.length_unit_text = o.length_unit;
    }
    if (!o.mass_unit.empty()) {
        options.mass_unit_kg = imp::mass_unit(o.mass_unit);
        if (!options.mass_unit_kg)
            throw io::InputError({"--mass-unit", 0, 0}, "",
                                 fmt::format("expected kg, g, lb, slug or a value and one of them such as \"0.001 kg\", "
                                             "got {}",
                                             io::in_quotes(o.mass_unit)));
        options.mass_unit_text = o.mass_unit;
    }
    if (!o.x_cg.empty()) {
        options.x_cg_m = option_quantity("--x-cg", o.x_cg, io::Dimension::length);
        options.x_cg_text = o.x_cg;
    }
    options.atmosphere = o.atmosphere;
    options.elevator = o.elevator;
    if (o.run_case > 0) options.run_case = o.run_case;
    if (!o.alpha.empty()) {
        options.alpha_rad = option_quantity("--alpha", o.alpha, io::Dimension::angle);
        options.alpha_text = o.alpha;
    }
    if (o.mach >= 0.0) options.mach = o.mach;
    for (const std::string& a : o.overrides) {  // what the mapper's checks need of --set (the last one wins)
        const std::size_t eq = a.find('=');
        if (eq == std::string::npos) continue;
        const std::string key(imp::trim(std::string_view(a).substr(0, eq)));
        const bool is_mass = key == "aircraft.mass", is_gravity = key == "condition.gravity";
        if (!is_mass && !is_gravity) continue;
        std::string value(imp::trim(std::string_view(a).substr(eq + 1)));
        if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'') && value.back() == value.front())
            value = value.substr(1, value.size() - 2);
        const io::QuantityResult q = io::parse_quantity(value, is_mass ? io::Dimension::mass : io::Dimension::acceleration);
        if (q.quantity) (is_mass ? options.mass_kg : options.gravity_mps2) = q.quantity->value_si;
    }
    if (format != "avl")
        for (const auto& [name, given] : {std::pair{"--run", !o.run.empty()}, std::pair{"--mass", !o.mass.empty()},
                                          std::pair{"--run-case", o.run_case > 0}, std::pair{"--mass-unit", !o.mass_unit.empty()}})
            if (given) throw io::InputError({name, 0, 0}, "", "only for phugoid import avl");
    if (!o.altitude.empty()) {
        options.altitude_m = option_quantity("--altitude", o.altitude, io::Dimension::length);
        options.altitude_text = o.altitude;
    }
    options.case_text = o.case_text;
    options.configuration = o.configuration;
    if (format != "datcom")
        for (const auto& [name, given] : {std::pair{"--altitude", !o.altitude.empty()}, std::pair{"--case", !o.case_text.empty()},
                                          std::pair{"--configuration", !o.configuration.empty()}})
            if (given) throw io::InputError({name, 0, 0}, "", "only for phugoid import datcom");
    if (format == "datcom" && !o.length_unit.empty())
        throw io::InputError({"--length-unit", 0, 0}, "", "not for phugoid import datcom (its DIM card sets the unit)");
    if (format == "avl" && (!o.alpha.empty() || o.mach >= 0.0))
        throw io::InputError({!o.alpha.empty() ? "--alpha" : "--mach", 0, 0}, "",
                             "only for phugoid import vspaero (an AVL .st holds one run)");

    imp::ImportedCase c;
    if (format == "datcom") {
        if (o.files.size() != 1)
            throw io::InputError({}, "", fmt::format("phugoid import datcom takes one file (for006.dat), got {}", o.files.size()));
        const imp::DatcomOutput out = imp::read_datcom_output(imp::base_name(o.files[0]), import_read_file(o.files[0]));
        c = imp::map_datcom(out, options);
    } else if (format == "vspaero") {
        if (o.files.size() != 1)
            throw io::InputError({}, "", fmt::format("phugoid import vspaero takes one .stab file, got {}", o.files.size()));
        const imp::VspStab stab = imp::read_vspaero_stab(imp::base_name(o.files[0]), import_read_file(o.files[0]));
        c = imp::map_vspaero(stab, options);
    } else {
        // The files by role.
        std::string st_path, run_path = o.run, mass_path = o.mass;
        for (const std::string& f : o.files) {
            const std::string e = import_extension(f);
            std::string* role = e == ".st" ? &st_path : e == ".run" ? &run_path : e == ".mass" ? &mass_path : nullptr;
            if (role == nullptr)
                throw io::InputError({}, "", fmt::format("cannot tell what {} is: give it with --run or --mass", io::in_quotes(f)));
            if (!role->empty())
                throw io::InputError({}, "", fmt::format("two {} files: {} and {}", e, io::in_quotes(*role), io::in_quotes(f)));
            *role = f;
        }
        if (st_path.empty()) throw io::InputError({}, "", "no .st file (AVL's ST output) given");
        const imp::AvlSt st = imp::read_avl_st(imp::base_name(st_path), import_read_file(st_path));
        std::optional<imp::AvlRun> run;
        std::optional<imp::AvlMass> mass;
        if (!run_path.empty()) run = imp::read_avl_run(imp::base_name(run_path), import_read_file(run_path));
        if (!mass_path.empty()) mass = imp::read_avl_mass(imp::base_name(mass_path), import_read_file(mass_path));
        c = imp::map_avl(st, run ? &*run : nullptr, mass ? &*mass : nullptr, options);
    }

    imp::WriteOptions w;
    {
        // The command line in a canonical order (the same options give the same first line).
        std::vector<std::string> args{o.format};
        args.insert(args.end(), o.files.begin(), o.files.end());
        auto add = [&](const char* name, const std::string& value) {
            if (value.empty()) return;
            args.emplace_back(name);
            args.push_back(value);
        };
        add("--run", o.run);
        add("--mass", o.mass);
        if (o.run_case > 0) add("--run-case", std::to_string(o.run_case));
        add("--length-unit", o.length_unit);
        add("--mass-unit", o.mass_unit);
        add("--elevator", o.elevator);
        add("--alpha", o.alpha);
        if (o.mach >= 0.0) add("--mach", fmt::format("{}", o.mach));
        add("--altitude", o.altitude);
        add("--case", o.case_text);
        add("--configuration", o.configuration);
        for (const std::string& a : o.overrides) add("--set", a);
        add("--x-cg", o.x_cg);
        add("--atmosphere", o.atmosphere);
        add("--name", o.name);
        if (o.partial) args.emplace_back("--partial");
        w.command_line = import_command_line(args);
    }
    w.name = o.name;
    w.partial = o.partial;
    std::vector<io::Override> overrides;
    for (const std::string& a : o.overrides) {
        const std::size_t eq = a.find('=');
        if (eq == std::string::npos || eq == 0)
            throw io::InputError({"--set", 0, 0}, "", fmt::format("expected KEY=VALUE, got {}", io::in_quotes(a)));
        std::string key = std::string(imp::trim(std::string_view(a).substr(0, eq)));
        if (!(key == "name" || key.starts_with("aircraft.") || key.starts_with("condition.")) ||
            std::count(key.begin(), key.end(), '.') > 1)
            throw io::InputError({"--set", 0, 0}, key,
                                 "import takes the keys name, aircraft.KEY and condition.KEY (phugoid keys --names)");
        w.sets.emplace_back(key, std::string(imp::trim(std::string_view(a).substr(eq + 1))));
        overrides.push_back({a});
    }
    // The --set values checked as analyze checks them (located at "--set", the nearest key suggested):
    // the case without them, every missing key given a placeholder, then the overrides.
    {
        imp::WriteOptions unset = w;
        unset.sets.clear();
        const imp::WrittenCase base = imp::write_case(c, unset, true);
        io::load_case_from_strings({"the imported case"}, {base.text}, overrides);
    }
    const imp::WrittenCase written = imp::write_case(c, w);
    const bool missing_remain = written.text.find(": REQUIRED, not provided") != std::string::npos;
    if (!missing_remain) io::load_case_from_strings({"the imported case"}, {written.text});
    for (const std::string& line : written.warnings) s.err << "phugoid import: warning: " << line << '\n';
    OutputOptions out;
    out.path = o.output;
    write_output(written.text, out, s.out);
    return exit_ok;
}

Command import_command() {
    return make_command<ImportOptions>(
        "import",
        "A case file from a stability-derivative program's output (AVL's .st with its .run and .mass, VSPAERO's "
        ".stab, DATCOM's for006.dat): every "
        "number with the source line it came from, every key the source lacks written as a comment.",
        setup_import, run_import);
}

}  // namespace phugoid::cli
