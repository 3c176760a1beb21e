#include <ostream>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "io/columns.hpp"
#include "io/render.hpp"

namespace phugoid::cli {

void setup_columns(CLI::App& cmd, ColumnsOptions& o) {
    add_output_options(cmd, o.output);
    cmd.footer("Example:\n  phugoid columns --format csv");
}

int run_columns(const ColumnsOptions& o, Streams s) {
    std::string text;
    switch (resolve_format(o.output, s.stdout_is_terminal)) {
        case Format::table: text = io::to_text(io::columns_table()); break;
        case Format::csv: text = io::to_csv(io::columns_table()); break;
        case Format::tsv: {
            io::CsvOptions tsv;
            tsv.tab = true;
            text = io::to_csv(io::columns_table(), tsv);
            break;
        }
        case Format::json: {
            nlohmann::json rows = nlohmann::json::array();
            for (const io::Column& c : io::columns(true)) {
                rows.push_back({{"name", c.name},
                                {"unit", c.unit.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.unit)},
                                {"meaning", c.meaning},
                                {"full_model", c.full_model}});
            }
            text = rows.dump(2) + '\n';
            break;
        }
    }
    write_output(text, o.output, s.out);
    return exit_ok;
}

Command columns_command() {
    return make_command<ColumnsOptions>(
        "columns",
        "The columns of `analyze --format csv` and of `sweep` (which writes one column per varied key before "
        "them), in order: name, unit (SI; 1 for a pure number, empty for text) and meaning. The last ones, whose "
        "meaning starts with \"full model:\", follow `status` only for a case with pitch data.",
        setup_columns, run_columns);
}

}  // namespace phugoid::cli
