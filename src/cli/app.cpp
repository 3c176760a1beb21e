#include "cli/app.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <ostream>
#include <set>
#include <string_view>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "io/i18n.hpp"
#include "io/input_error.hpp"
#include "io/input_warning.hpp"

namespace phugoid::cli {

std::string version_text() {
    return fmt::format("phugoid {}\nbuilt with Eigen {}.{}.{}, CLI11 {}, yaml-cpp {}, fmt {}.{}.{}, nlohmann-json {}.{}.{}",
                       PHUGOID_VERSION, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, CLI11_VERSION,
                       PHUGOID_YAML_CPP_VERSION, FMT_VERSION / 10000, FMT_VERSION / 100 % 100, FMT_VERSION % 100,
                       NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH);
}

namespace {

// Every subcommand, in the order of `phugoid --help`: run() adds each one and dispatches to the one
// parsed from this table alone. A new command is its cmd_NAME.cpp and one line here.
constexpr std::array command_table{
    &analyze_command, &atmosphere_command, &response_command, &step_command, &sweep_command,
    &columns_command, &keys_command,       &units_command,    &init_command,
    &identify_command, &simulate_flight_test_command, &import_command, &export_command,
};

// The subcommand being parsed when CLI11 threw, else the app itself.
const CLI::App& active_command(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App* c) { return c->parsed(); })) return *sub;
    return app;
}

std::string command_name(const CLI::App& app, const CLI::App& command) {
    return &command == &app ? std::string("phugoid") : "phugoid " + command.get_name();
}

std::string unknown_option(const CLI::App& app, const CLI::App& command, const std::string& argument) {
    const std::string word = argument.substr(0, argument.find('='));
    std::vector<std::string> names;
    for (const CLI::Option* o : command.get_options()) {
        for (const std::string& l : o->get_lnames()) names.push_back("--" + l);
        for (const std::string& sn : o->get_snames()) names.push_back("-" + sn);
    }
    const std::vector<std::string_view> views(names.begin(), names.end());
    return fmt::format("{}unknown option {}{}", &command == &app ? "" : command_name(app, command) + ": ",
                       io::in_quotes(word), io::did_you_mean(word, views));
}

// The one value that CLI11 still converts unchecked is a flag's ("--nonlinear=maybe"): every option
// that takes a value has a validator of cli/option_checks. The first flag given a value that is
// not one of the usual words for true and false, if any.
std::optional<std::string> bad_flag_value(const CLI::App& app, const CLI::App& command, const std::vector<std::string>& args) {
    for (const std::string& a : args) {
        const std::size_t equals = a.find('=');
        if (!a.starts_with("--") || equals == std::string::npos) continue;
        const std::string name = a.substr(0, equals), value = a.substr(equals + 1);
        std::string lowered = value;
        for (char& ch : lowered) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        if (std::set<std::string>{"true", "false", "1", "0", "yes", "no", "on", "off"}.contains(lowered)) continue;
        for (const CLI::App* c : {&command, &app}) {
            const CLI::Option* o = c->get_option_no_throw(name);
            if (o != nullptr && o->get_expected_max() == 0)  // a flag: no value expected
                return fmt::format("{}: a flag takes no value (or true or false), got {}", name, io::in_quotes(value));
        }
    }
    return std::nullopt;
}

// The arguments that no option or positional took, in the order given: those of the app, else of
// the parsed subcommand, as CLI11 raises its ExtrasError for the first of them that has any (a
// subcommand passes what it does not know to the app: fallthrough).
std::vector<std::string> extra_arguments(const CLI::App& app) {
    std::vector<std::string> extras = app.remaining(false);
    for (const CLI::App* sub : app.get_subcommands()) {
        if (!extras.empty()) break;
        extras = extra_arguments(*sub);
    }
    return extras;
}

// The first option of `command` that is required and was not given: the one CLI11's RequiredError
// is about (it checks them in the order they were added).
const CLI::Option* first_missing_required(const CLI::App& command) {
    for (const CLI::Option* o : command.get_options())
        if (o->get_required() && o->count() == 0) return o;
    return nullptr;
}

// The option whose value is missing: the last argument names an option that takes a value, with
// no value after it ("--format" or "--format=" at the end). CLI11's ArgumentMismatch when the
// arguments end there (elsewhere an option takes the next argument as its value, whatever it is).
const CLI::Option* option_without_value(const CLI::App& app, const CLI::App& command,
                                        const std::vector<std::string>& args) {
    if (args.size() < 2 || !args.back().starts_with("-")) return nullptr;
    const std::string& last = args.back();
    const std::size_t equals = last.find('=');
    if (equals != std::string::npos && equals + 1 != last.size()) return nullptr;
    for (const CLI::App* c : {&command, &app}) {
        const CLI::Option* o = c->get_option_no_throw(last.substr(0, equals));
        if (o != nullptr && o->get_expected_min() > 0) return o;
    }
    return nullptr;
}

// CLI11's parse error in the words of phugoid's input errors: what was wrong, and the nearest
// valid name for a misspelt command or option.
std::string command_line_error(const CLI::App& app, const std::vector<std::string>& args, const CLI::ParseError& e) {
    const CLI::App& command = active_command(app);
    const std::string what = e.what();
    const bool required = dynamic_cast<const CLI::RequiredError*>(&e) != nullptr;
    if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
        const std::vector<std::string> extras = extra_arguments(app);
        const auto option = std::find_if(extras.begin(), extras.end(), [](const std::string& a) { return a.starts_with("-"); });
        if (option != extras.end()) return unknown_option(app, command, *option);
        return fmt::format("{}: unexpected argument {}", command.get_name(),
                           io::in_quotes(extras.empty() ? what : extras.front()));
    }
    if (required && &command == &app) {
        std::vector<std::string> names;
        for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
        const std::vector<std::string_view> views(names.begin(), names.end());
        if (args.size() > 1 && args[1].starts_with("-")) return unknown_option(app, app, args[1]);
        if (args.size() > 1)
            return fmt::format("unknown command {}{}", io::in_quotes(args[1]), io::did_you_mean(args[1], views));
        return fmt::format("a subcommand is required: {}", fmt::join(names, ", "));
    }
    const CLI::Option* missing = required ? first_missing_required(command) : nullptr;
    if (missing != nullptr && missing->get_name() == "files")
        return fmt::format("{}: no case file given (e.g. {}{} configs/mirage-iii.yaml)", command.get_name(),
                           command_name(app, command), command.get_name() == "export" ? " csv" : "");
    if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) != nullptr)
        if (const CLI::Option* o = option_without_value(app, command, args))
            return fmt::format("{}: a value is missing", o->get_name());
    // The validators of cli/option_checks word their messages as phugoid's own, the value quoted
    // and cut already: CLI11 only puts the option's name before them.
    if (dynamic_cast<const CLI::ValidationError*>(&e) != nullptr) return what;
    if (dynamic_cast<const CLI::ConversionError*>(&e) != nullptr)
        if (std::optional<std::string> flag = bad_flag_value(app, command, args)) return *flag;
    return io::printable(what);
}

}  // namespace

int run(const std::vector<std::string>& args, Streams s) {
    CLI::App app{"phugoid: the phugoid (long-period) motion of an airplane, from level-flight trim to the roots of "
                 "the characteristic cubic, their classic approximations and the free response (course notes "
                 "§10, after Paglione & Zanardi and Etkin & Reid).",
                 "phugoid"};
    app.require_subcommand(1);
    app.set_version_flag("--version", version_text());
    bool strict = false;
    app.add_flag("--strict", strict,
                 "make input warnings errors, exit status 2 before anything is written: a bare number that is "
                 "implausible in SI units (in a file, --set or --vary), a trim above 30 deg with no alpha_max, a "
                 "Mach number beyond the polar");
    std::string lang;
    app.add_option("--lang", lang,
                   "the reports' labels in en (English) or pt (Brazilian Portuguese, also pt_BR); default: the first "
                   "of LANGUAGE, LC_ALL, LC_MESSAGES and LANG that is set, Portuguese when it starts with pt. "
                   "Numbers, CSV headers, JSON keys and error messages are the same in both")
        ->type_name("LANG")
        ->transform(one_of({"en", "pt", "pt_BR"}).description(""));
    app.fallthrough();  // --strict and --lang may also follow the command
    app.footer("Run 'phugoid COMMAND --help' for a command's options, 'phugoid keys' for the case-file keys,\n"
               "'phugoid units' for the units, 'phugoid columns' for the output columns, 'man phugoid' for all.\n"
               "Exit status: 0 ok, 1 I/O error, 2 bad command line or input, 3 no trim, 4 sweep with failed points.");

    std::vector<std::pair<CLI::App*, CommandRun>> commands;
    for (Command (*const entry)() : command_table) {
        const Command c = entry();
        CLI::App* command = app.add_subcommand(c.name, c.help);
        commands.emplace_back(command, c.add(*command));
    }

    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    try {
        app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {  // --help, --version
            app.exit(e, s.out, s.err);
            return exit_ok;
        }
        const CLI::App& command = active_command(app);
        s.err << "phugoid: error: " << command_line_error(app, args, e) << '\n'
              << fmt::format("Run '{} --help' for {}.\n", command_name(app, command),
                             &command == &app ? "the commands" : "its options");
        return exit_bad_input;
    }

    const io::LanguageScope language(lang.empty() ? io::language_from_environment() : *io::parse_language(lang));
    if (!lang.empty() && !language.has_catalog())
        s.err << "phugoid: warning: the Portuguese catalog phugoid.mo is not installed (or set PHUGOID_LOCALEDIR): "
                 "the report stays in English\n";
    const io::WarningScope warnings([&](const io::InputError& w) {
        if (strict) throw io::InputError(w.where(), w.key_path(), w.message() + " (an error under --strict)");
        s.err << "phugoid: warning: " << w.what() << '\n';
    }, strict);
    try {
        for (const auto& [command, run_parsed] : commands)
            if (command->parsed()) return run_parsed(s);
    } catch (const io::InputError& e) {
        s.err << "phugoid: error: " << e.what() << '\n';
        return exit_bad_input;
    } catch (const io::IoError& e) {
        s.err << "phugoid: error: " << e.what() << '\n';
        return exit_io_error;
    }
    return exit_bad_input;  // not reached: CLI11 requires one of the commands (require_subcommand)
}

std::vector<std::string> command_names() {
    std::vector<std::string> names;
    for (Command (*const entry)() : command_table) names.push_back(entry().name);
    return names;
}

}  // namespace phugoid::cli
