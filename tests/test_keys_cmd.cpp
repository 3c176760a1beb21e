// The self-documenting commands (keys, units, init), the warnings on implausible bare numbers and
// --strict, run in-process as a user would. Oracles: the schema's own key lists, exact unit
// definitions written here, and the notes' Mirage III period (84.1642 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "io/case_key.hpp"
#include "io/case_loader.hpp"
#include "io/case_schema.hpp"
#include "test_support.hpp"

namespace {

using phugoid::test::config;
using phugoid::test::run;

std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// A scratch file removed at the end of the test.
struct TempFile {
    std::string path;
    explicit TempFile(const std::string& name, const std::string& text = "")
        : path((std::filesystem::temp_directory_path() / ("phugoid-keys-" + name)).string()) {
        std::filesystem::remove(path);
        if (!text.empty()) std::ofstream(path) << text;
    }
    ~TempFile() { std::filesystem::remove(path); }
    std::string read() const {
        std::ifstream in(path);
        return {std::istreambuf_iterator<char>(in), {}};
    }
};

// The period_s column of `analyze --format csv`.
double PeriodOf(const std::string& csv) {
    const std::vector<std::string> lines = Lines(csv);
    const auto cells = [](const std::string& line) {
        std::vector<std::string> out;
        std::istringstream in(line);
        for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
        return out;
    };
    const std::vector<std::string> header = cells(lines.at(0));
    const std::vector<std::string> row = cells(lines.at(1));
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == "period_s") return std::stod(row.at(i));
    }
    return 0.0;
}

// Every name --names prints is a key --set and --vary take (compiled against a case of its kind).
TEST(KeysCommand, NamesAreTheKeysSetAndVaryTake) {
    const auto r = run({"keys", "--names"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> names = Lines(r.out);
    const phugoid::Case mirage =
        phugoid::io::load_case({{config("mirage-iii.yaml")}}, {{"aircraft.engine={n_V: 0, n_rho: 1}"}});
    const phugoid::Case airbus = phugoid::io::load_case({{config("airbus-linear.yaml")}}, {});
    const phugoid::Case navion = phugoid::io::load_case({{config("navion.yaml")}}, {});
    const phugoid::Case etkin = phugoid::io::load_case({{config("boeing-747-etkin.yaml")}}, {});
    const phugoid::Case dimensional = phugoid::io::load_case({{config("boeing-747-fc10-dimensional.yaml")}}, {});
    const auto is_pitch_key = [](const std::string& name) {
        for (const auto& f : phugoid::io::pitch_fields())
            if (name == "aircraft." + std::string(f.key)) return true;
        return false;
    };
    for (const std::string& name : names) {
        const phugoid::Case& base = name.rfind("linear_model.", 0) == 0            ? airbus
                                    : name.rfind("stability_derivatives.", 0) == 0 ? etkin
                                    : name.rfind("dimensional_derivatives.", 0) == 0 ? dimensional
                                    : is_pitch_key(name)                           ? navion
                                                                                   : mirage;
        EXPECT_NO_THROW(phugoid::io::compile_key(base, name, {"--vary", 1, 1})) << name;
    }
    EXPECT_NE(std::find(names.begin(), names.end(), "aircraft.mass"), names.end());
    EXPECT_NE(std::find(names.begin(), names.end(), "condition.atmosphere"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "perturbations[].dV"), names.end());
    // 33 keys less the 4 of a perturbation, 13 pitch keys, 17 stability derivatives and their 6
    // control derivatives, the 15 dimensional derivatives (their trim is not varied) and the 2
    // flying-qualities keys.
    EXPECT_EQ(names.size(), 29u + 13u + 17u + 6u + 15u + 2u);
}

TEST(KeysCommand, CsvListsEveryKeyWithKindUnitDefaultAndMeaning) {
    const auto r = run({"keys", "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> lines = Lines(r.out);
    EXPECT_EQ(lines.at(0), "key,kind,si_unit,required,default,meaning");
    EXPECT_EQ(lines.size(), 1 + phugoid::io::key_docs().size());
    EXPECT_NE(r.out.find("\naircraft.CL_alpha,per-angle,/rad,yes,,"), std::string::npos);
    EXPECT_NE(r.out.find("\ncondition.gravity,acceleration,m/s^2,no,9.80665 m/s^2,"), std::string::npos);
    EXPECT_NE(r.out.find("\nperturbations[].gamma,angle,rad,no,0 deg,"), std::string::npos);
    EXPECT_NE(r.out.find("\nlinear_model.Gamma_H,per-length-time,1/(m s),yes,,"), std::string::npos);
}

TEST(KeysCommand, JsonMarksTheListItemsNotSettable) {
    const auto r = run({"keys", "--format", "json"});
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json keys = nlohmann::json::parse(r.out);
    ASSERT_EQ(keys.size(), phugoid::io::key_docs().size());
    for (const auto& k : keys) {
        const std::string path = k.at("key");
        // The items of a list, and the trim of a dimensional-derivative table (its derivatives belong
        // to it: set, not varied), are not --vary keys.
        const bool trim_of_table =
            path.rfind("dimensional_derivatives.", 0) == 0 &&
            !phugoid::io::field_index(phugoid::io::dimensional_derivative_fields(), path.substr(path.find('.') + 1));
        EXPECT_EQ(k.at("settable").get<bool>(), path.rfind("perturbations", 0) != 0 && !trim_of_table) << path;
        EXPECT_FALSE(k.at("meaning").get<std::string>().empty()) << path;
    }
}

// The cells of a Markdown table row, split at the '|' that are not escaped as "\|".
std::vector<std::string> TableCells(const std::string& row) {
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < row.size(); ++i) {
        if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
            cell += '|';
            ++i;
        } else if (row[i] == '|') {
            cells.push_back(cell);
            cell.clear();
        } else {
            cell += row[i];
        }
    }
    return cells;
}

// The `quoted` spans of a cell, in order.
std::vector<std::string> Quoted(const std::string& cell) {
    std::vector<std::string> out;
    for (std::size_t b = cell.find('`'); b != std::string::npos; b = cell.find('`', b + 1)) {
        const std::size_t e = cell.find('`', b + 1);
        if (e == std::string::npos) break;
        out.push_back(cell.substr(b + 1, e - b - 1));
        b = e;
    }
    return out;
}

// README.md's key table (| key | kind | required | meaning |) names every key `phugoid keys` lists,
// and no other, as the column reference does the columns. A row's first cell names its keys in
// full (`aircraft.chord`), after the first by the last part alone (`CL_q`) or from the last dot
// (`.dV_hat`), with [i] for a list's index; the keys of a map or of the engine are named in the
// row of the map (`stability_derivatives`: `mass`, `wing_area`, ...; `{n_V, n_rho}`).
TEST(KeysCommand, ReadmeKeyTableMatches) {
    std::ifstream in(std::string(PHUGOID_SOURCE_DIR) + "/README.md");
    ASSERT_TRUE(in) << "README.md";
    const std::vector<std::string> readme = Lines(std::string(std::istreambuf_iterator<char>(in), {}));
    const auto header = std::find(readme.begin(), readme.end(), "| key | kind | required | meaning |");
    ASSERT_NE(header, readme.end()) << "README.md: the key table";
    struct Row {
        std::vector<std::string> keys;  // of the first cell, in full
        std::vector<std::string> words;  // the names quoted in the other cells
    };
    std::vector<Row> rows;
    for (auto it = header + 2; it != readme.end() && it->starts_with("| "); ++it) {
        const std::vector<std::string> cells = TableCells(*it);
        ASSERT_EQ(cells.size(), 4u) << *it;
        Row row;
        for (std::string key : Quoted(cells[0])) {
            for (std::size_t i = key.find("[i]"); i != std::string::npos; i = key.find("[i]")) key.replace(i, 3, "[]");
            if (!row.keys.empty() && (key.starts_with('.') || key.find('.') == std::string::npos)) {
                const std::string& previous = row.keys.back();
                key = previous.substr(0, previous.rfind('.')) + (key.starts_with('.') ? "" : ".") + key;
            }
            row.keys.push_back(key);
        }
        for (std::size_t c = 1; c < cells.size(); ++c)
            for (const std::string& quoted : Quoted(cells[c])) {
                std::string word;
                for (const char ch : quoted + ' ') {
                    if (std::isalnum(static_cast<unsigned char>(ch)) != 0 || ch == '_') {
                        word += ch;
                    } else if (!word.empty()) {
                        row.words.push_back(word);
                        word.clear();
                    }
                }
            }
        rows.push_back(row);
    }
    ASSERT_GE(rows.size(), 20u) << "README.md: the rows of the key table";

    const nlohmann::json listed = nlohmann::json::parse(run({"keys", "--format", "json"}).out);
    std::vector<std::string> keys;
    for (const auto& k : listed) keys.push_back(k.at("key").get<std::string>());
    const auto has = [](const std::vector<std::string>& v, const std::string& x) {
        return std::find(v.begin(), v.end(), x) != v.end();
    };
    for (const std::string& key : keys) {
        bool named = false;
        for (const Row& row : rows) {
            if (has(row.keys, key)) named = true;
            const std::size_t dot = key.rfind('.');
            if (dot != std::string::npos && has(row.keys, key.substr(0, dot)) && has(row.words, key.substr(dot + 1)))
                named = true;
        }
        EXPECT_TRUE(named) << key << ": listed by `phugoid keys` but not in README.md's key table";
    }
    // Each key the table names is listed, or is the map or list holding listed keys.
    for (const Row& row : rows)
        for (const std::string& key : row.keys) {
            const bool holds = std::any_of(keys.begin(), keys.end(), [&](const std::string& k) {
                return k.starts_with(key + ".") || k.starts_with(key + "[].");
            });
            EXPECT_TRUE(has(keys, key) || holds) << key << ": in README.md's key table but not listed by `phugoid keys`";
        }
}

TEST(UnitsCommand, ListsEveryKindWithItsSpellings) {
    const auto r = run({"units"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("\nspeed (SI m/s): m/s, km/h, kt, mph, ft/s; also kts, knots, KTS"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\nper-time (SI 1/s): 1/s"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nangle (SI rad): deg, rad; also °"), std::string::npos) << r.out;
}

TEST(UnitsCommand, CsvGivesEachUnitsExactFactor) {
    const auto r = run({"units", "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("\nkt,speed,m/s,0.5144444444444445,yes,kt\n"), std::string::npos) << r.out;  // 1852/3600
    EXPECT_NE(r.out.find("\nLBS,mass,kg,0.45359237,variant,lb\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\nft2,area,m^2,0.09290304,variant,ft2\n"), std::string::npos) << r.out;  // 0.3048^2
}

TEST(UnitsCommand, CsvAndJsonGiveEachUnitsColumnName) {
    // The name of a sweep's KEY_UNIT column: one per unit, whatever the spelling.
    const auto csv = run({"units", "--format", "csv"});
    ASSERT_EQ(csv.code, 0) << csv.err;
    EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')), "unit,kind,si_unit,factor,listed,column");
    EXPECT_NE(csv.out.find("\nkm/h,speed,m/s,0.2777777777777778,yes,kmh\n"), std::string::npos) << csv.out;
    EXPECT_NE(csv.out.find("\n°,angle,rad,0.017453292519943295,variant,deg\n"), std::string::npos) << csv.out;
    EXPECT_NE(csv.out.find("\n1/deg,per-angle,/rad,57.29577951308232,variant,per_deg\n"), std::string::npos) << csv.out;
    EXPECT_NE(csv.out.find("\nm^2,area,m^2,1,yes,m2\n"), std::string::npos) << csv.out;
    const auto json = run({"units", "--format", "json"});
    ASSERT_EQ(json.code, 0) << json.err;
    EXPECT_NE(json.out.find("\"column\": \"per_m_s\""), std::string::npos) << json.out;
}

TEST(InitCommand, TemplateLoadsAndAnalyzesAsTheNotesMirage) {
    const TempFile file("template.yaml");
    const auto written = run({"init", file.path});
    ASSERT_EQ(written.code, 0) << written.err;
    const auto r = run({"analyze", file.path, "--format", "csv"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;  // and no warning
    EXPECT_NEAR(PeriodOf(r.out), 84.1642, 5e-5);
}

TEST(InitCommand, TemplateOnStdoutNamesEveryKeyWithItsMeaning) {
    const auto r = run({"init"});
    ASSERT_EQ(r.code, 0) << r.err;
    for (const phugoid::io::KeyDoc& k : phugoid::io::key_docs()) {
        const std::string key = k.path.substr(k.path.rfind('.') + 1);
        const auto at = r.out.find(key + ":");
        ASSERT_NE(at, std::string::npos) << k.path;
        EXPECT_NE(r.out.find(std::string(k.meaning)), std::string::npos) << k.path;
    }
    const phugoid::Case c = phugoid::io::load_case_from_strings({"template"}, {r.out});
    EXPECT_DOUBLE_EQ(c.aircraft->mass_kg, 7400.0);
    EXPECT_DOUBLE_EQ(c.aircraft->CL_alpha_per_rad, (180.0 / 26.0) / phugoid::test::pi);
    EXPECT_DOUBLE_EQ(*c.aircraft->alpha_max_rad, 26.0 * phugoid::test::deg);
    ASSERT_EQ(c.perturbations.size(), 1u);
    EXPECT_DOUBLE_EQ(*c.perturbations[0].dV_mps, 2.0);
}

TEST(InitCommand, RefusesToOverwriteUnlessForced) {
    const TempFile file("existing.yaml", "mine\n");
    const auto refused = run({"init", file.path});
    EXPECT_EQ(refused.code, 2);
    EXPECT_EQ(refused.err, "phugoid: error: " + file.path + ": the file exists; give --force to overwrite it\n");
    EXPECT_EQ(file.read(), "mine\n");
    const auto forced = run({"init", file.path, "--force"});
    EXPECT_EQ(forced.code, 0) << forced.err;
    EXPECT_EQ(file.read(), run({"init"}).out);
}

const std::string kBareSlope = "aircraft.CL_alpha=0.0384615";

// A warning goes to stderr and changes nothing in the result.
TEST(Warnings, BareSlopeWarnsOnStderrWithTheSameResult) {
    const auto warned = run({"analyze", config("mirage-iii.yaml"), "--set", kBareSlope, "--format", "csv"});
    const auto plain = run({"analyze", config("mirage-iii.yaml"), "--set", kBareSlope + " /rad", "--format", "csv"});
    EXPECT_EQ(warned.code, plain.code);  // 3: at 0.0384615 /rad the trim needs alpha above alpha_max
    EXPECT_EQ(warned.err,
              "phugoid: warning: --set:1:19: aircraft.CL_alpha: \"0.0384615\" is read in SI units as 0.0384615 /rad, "
              "outside the plausible 1 to 10 /rad; did you mean \"0.0384615 /deg\"?\n" +
                  plain.err);
    EXPECT_EQ(warned.out, plain.out);
}

TEST(Warnings, StrictMakesThemErrorsBeforeOrAfterTheCommand) {
    for (const auto& args :
         {std::vector<std::string>{"--strict", "analyze", config("mirage-iii.yaml"), "--set", kBareSlope},
          std::vector<std::string>{"analyze", config("mirage-iii.yaml"), "--set", kBareSlope, "--strict"}}) {
        const auto r = run(args);
        EXPECT_EQ(r.code, 2);
        EXPECT_TRUE(r.out.empty());
        EXPECT_EQ(r.err.rfind("phugoid: error: --set:1:19: aircraft.CL_alpha: \"0.0384615\" is read in SI units", 0),
                  0u)
            << r.err;
        EXPECT_NE(r.err.find("(an error under --strict)"), std::string::npos) << r.err;
    }
    EXPECT_EQ(run({"--strict", "analyze", config("mirage-iii.yaml"), "--format", "csv"}).code, 0);
}

// Defect: step --dalpha 0.5 was a 28.6 deg step, silently.
TEST(Warnings, BareDalphaOverTenDegreesWarns) {
    const auto warned = run({"step", config("mirage-iii.yaml"), "--dalpha", "0.5", "--format", "csv"});
    const auto plain = run({"step", config("mirage-iii.yaml"), "--dalpha", "0.5 rad", "--format", "csv"});
    EXPECT_EQ(warned.code, plain.code);
    EXPECT_EQ(warned.err,
              "phugoid: warning: --dalpha: \"0.5\" is read in SI units as 0.5 rad (28.6479 deg), outside the "
              "plausible ±10 deg; did you mean \"0.5 deg\"?\n" +
                  plain.err);
    EXPECT_EQ(warned.out, plain.out);
    EXPECT_EQ(run({"step", config("mirage-iii.yaml"), "--dalpha", "0.5", "--strict"}).code, 2);
    EXPECT_TRUE(run({"step", config("mirage-iii.yaml"), "--dalpha", "0.01", "--format", "csv"}).err.empty());
}

TEST(Warnings, ShippedConfigsAnalyzeWithoutWarnings) {
    for (const char* name :
         {"mirage-iii.yaml", "mirage-iii-12km.yaml", "mirage-iii-constant-density.yaml", "airbus-linear.yaml"}) {
        EXPECT_TRUE(run({"--strict", "analyze", config(name), "--format", "csv"}).err.empty()) << name;
    }
    EXPECT_TRUE(run({"--strict", "analyze", config("mirage-iii-aircraft.yaml"), config("sea-level-200mps.yaml"),
                     "--format", "csv"})
                    .err.empty());
}

// Defect: "--dt 0,5" said "unknown unit \",5\"".
TEST(DecimalComma, CommandLineQuantitySaysUseAPoint) {
    const auto r = run({"response", config("mirage-iii.yaml"), "--dt", "0,5"});
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(
        r.err,
        "phugoid: error: --dt: expected a time such as \"20 min\", got \"0,5\" (use '.' as the decimal separator)\n");
}

// Defect: --help sent the user to README.md for what the binary can say itself.
TEST(Help, PointsAtTheSelfDocumentingCommands) {
    const auto r = run({"--help"});
    EXPECT_EQ(r.code, 0);
    for (const char* text : {"phugoid keys", "phugoid units", "phugoid columns", "man phugoid", "\n  keys ",
                             "\n  units ", "\n  init ", "--strict"}) {
        EXPECT_NE(r.out.find(text), std::string::npos) << text;
    }
    EXPECT_EQ(r.out.find("README"), std::string::npos);
}

}  // namespace
