#include <CLI/CLI.hpp>
#include <ostream>
#include <string>

#include "cli/commands.hpp"
#include "io/case_schema.hpp"
#include "io/number_format.hpp"

namespace phugoid::cli {
namespace {

std::string si_unit_of(const io::KeyDoc& k) {
    return k.dimension ? std::string(io::si_unit(*k.dimension)) : std::string();
}

io::Table keys_table() {
    io::Table t;
    t.header = {"key", "kind", "si_unit", "required", "default", "meaning"};
    for (const io::KeyDoc& k : io::key_docs()) {
        t.rows.push_back({k.path, std::string(k.kind), si_unit_of(k), std::string(k.required),
                          std::string(k.default_text), std::string(k.meaning)});
    }
    return t;
}

nlohmann::json keys_json() {
    nlohmann::json rows = nlohmann::json::array();
    for (const io::KeyDoc& k : io::key_docs()) {
        rows.push_back({{"key", k.path},
                        {"kind", k.kind},
                        {"si_unit", si_unit_of(k)},
                        {"required", k.required},
                        {"default", k.default_text},
                        {"meaning", k.meaning},
                        {"settable", k.settable}});
    }
    return rows;
}

}  // namespace

void setup_keys(CLI::App& cmd, KeysOptions& o) {
    cmd.add_flag("--names", o.names, "only the key paths that --set and --vary take, one per line");
    add_output_options(cmd, o.output);
    cmd.footer("Examples:\n  phugoid keys\n  phugoid keys --format csv\n  phugoid keys --names");
}

int run_keys(const KeysOptions& o, Streams s) {
    if (o.names) {
        std::string text;
        for (const io::KeyDoc& k : io::key_docs()) {
            if (k.settable) text += k.path + '\n';
        }
        write_output(text, o.output, s.out);
        return exit_ok;
    }
    write_rendered({[] { return io::to_text(keys_table()); }, keys_table, keys_json}, 0, o.output, s);
    return exit_ok;
}

Command keys_command() {
    return make_command<KeysOptions>(
        "keys",
        "Every case-file key with its kind, SI unit (that of a bare number), whether it is required, its "
        "default and its meaning. 'phugoid units' lists the units.",
        setup_keys, run_keys);
}

}  // namespace phugoid::cli
