// Issue 21, items 10, 16 and 17: the shipped 747 steps its elevator; the Portuguese reports hold no
// English label; and the smaller defects: messages for a long document, a NUL byte; init's template;
// the stability-derivative case's CSV; atmosphere in feet and with --precision; one JSON rule.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/number_format.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;
using phugoid::io::format_roundtrip;
namespace fs = std::filesystem;

Result table(std::vector<std::string> args) { return run(std::move(args), true); }

std::vector<std::string> split(const std::string& line, char separator = ',') {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, separator);) out.push_back(field);
    if (!line.empty() && line.back() == separator) out.emplace_back();
    return out;
}

// The CSV of one case as column name -> field.
std::vector<std::pair<std::string, std::string>> csv_row(const std::string& csv) {
    std::stringstream in(csv);
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    const std::vector<std::string> names = split(header), fields = split(row);
    std::vector<std::pair<std::string, std::string>> out;
    for (std::size_t i = 0; i < names.size() && i < fields.size(); ++i) out.emplace_back(names[i], fields[i]);
    return out;
}

std::string field(const std::string& csv, const std::string& name) {
    for (const auto& [n, v] : csv_row(csv))
        if (n == name) return v;
    ADD_FAILURE() << "no column " << name << " in\n" << csv;
    return {};
}

// Each of `present` in `text`, and none of `absent`.
void expect_text(const std::string& text, const std::vector<std::string>& present,
                 const std::vector<std::string>& absent) {
    for (const std::string& w : present) EXPECT_NE(text.find(w), std::string::npos) << "missing: " << w << "\n" << text;
    for (const std::string& w : absent) EXPECT_EQ(text.find(w), std::string::npos) << "present: " << w << "\n" << text;
}

std::string error_of(const std::string& text) {
    try {
        (void)phugoid::io::load_case_from_strings({"case.yaml"}, {text}, {});
    } catch (const phugoid::io::InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

const std::string mirage_text = R"(name: Mirage III
aircraft:
  mass: 7400 kg
  wing_area: 36 m^2
  CL_alpha: 0.03846153846153846 /deg
  CD0: 0.015
  k: 0.4
  engine: subsonic_jet
condition:
  altitude: 0 m
  speed: 200 m/s
)";

// --- Item 10: the shipped 747 in approach has its elevator derivatives ---------------------------

TEST(ShippedBoeing747, TrimsItsElevatorAndStepsIt) {
    // C_mdelta_e = -1.34, C_malpha = -1.26 /rad, alpha_e = 5.7 deg, C_m0 = 0:
    // delta_e = -(C_malpha alpha_e)/C_mdelta_e = -1.26 * 5.7 / 1.34 deg = -5.35970 deg.
    const Result csv = run({"analyze", config("boeing-747-approach.yaml"), "--format", "csv", "--columns",
                            "delta_e_deg"});
    ASSERT_EQ(csv.code, 0) << csv.err;
    EXPECT_NEAR(std::stod(field(csv.out, "delta_e_deg")), -1.26 * 5.7 / 1.34, 1e-4);
    const Result step = run({"step", config("boeing-747-approach.yaml"), "--model", "full", "--delevator", "-1 deg",
                             "--format", "json"});
    ASSERT_EQ(step.code, 0) << step.err;
    EXPECT_NE(step.out.find("\"delevator_deg\": -1.0"), std::string::npos) << step.out.substr(0, 400);
    // Trailing edge up pitches the nose up: a larger alpha and, at the same thrust, a lower speed.
    const Result text = table({"step", config("boeing-747-approach.yaml"), "--model", "full", "--delevator", "-1 deg"});
    ASSERT_EQ(text.code, 0) << text.err;
    std::stringstream lines(text.out);
    bool alpha_up = false, speed_down = false;
    for (std::string l; std::getline(lines, l);) {
        const std::vector<std::string> w = [&] {
            std::vector<std::string> words;
            std::stringstream in(l);
            for (std::string x; in >> x;) words.push_back(x);
            return words;
        }();
        if (w.size() > 4 && w[0] == "Δα" && w[1] == "[deg]") alpha_up = std::stod(w[3]) > 0.0;
        if (w.size() > 4 && w[0] == "ΔV" && w[1] == "[m/s]") speed_down = std::stod(w[3]) < 0.0;
    }
    EXPECT_TRUE(alpha_up) << text.out;
    EXPECT_TRUE(speed_down) << text.out;
}

// --- Item 16: Portuguese without English --------------------------------------------------------

TEST(PortugueseWithoutEnglish, FullModelReportNamesItsModesAndColumnsInPortuguese) {
    const Result pt = table({"analyze", config("boeing-747-approach.yaml"), "--lang", "pt"});
    ASSERT_EQ(pt.code, 0) << pt.err;
    expect_text(pt.out,
                {"jato puro subsônico", "  modo de altitude  ", "tempo até a metade [s]", "tempo até o dobro [s]",
                 "  modelo                       ω_n", "erro ω_n", "erro ζ", "(ζ 0.0124 < 0.04)", "(sem α_max)"},
                {"subsonic_jet", "t_half", "t_double", " wn ", "zeta", "alpha_max", "Histórico"});
    // English keeps its words (the README shows them).
    const Result en = table({"analyze", config("boeing-747-approach.yaml")});
    expect_text(en.out, {"subsonic_jet", "  height  ", "t_half [s]", " wn ", "err zeta", "(zeta 0.0124 < 0.04)"}, {});
}

TEST(PortugueseWithoutEnglish, EnginesAndAlphaMaxHaveTodaysPortugueseNames) {
    const std::vector<std::pair<std::string, std::string>> engines{
        {"ramjet", "estatorreator"}, {"turbofan", "turbofan"}, {"turboprop", "turboélice"},
        {"supersonic_jet", "jato puro supersônico"}, {"rocket", "motor-foguete"}};
    for (const auto& [preset, words] : engines) {
        const Result pt = table({"analyze", config("mirage-iii.yaml"), "--set", "aircraft.engine=" + preset,
                                 "--lang", "pt"});
        expect_text(pt.out, {"  " + words + "  "}, {preset == "turbofan" ? "turbo-fan" : preset + "  "});
    }
    const Result mirage = table({"analyze", config("mirage-iii.yaml"), "--lang", "pt"});
    expect_text(mirage.out, {"ângulo de ataque máximo α_max", "jato puro subsônico"}, {"alpha_max", "subsonic_jet"});
}

TEST(PortugueseWithoutEnglish, ResponsesAreRespostasNoTempoAndTheHeightModeIsModoDeAltitude) {
    const Result cg = table({"response", config("mirage-iii.yaml"), "--lang", "pt"});
    ASSERT_EQ(cg.code, 0) << cg.err;
    expect_text(cg.out, {"Resposta no tempo (21 das 658 amostras", "ao longo da resposta, e quando"},
                {"Histórico", "histórico", "History"});
    const Result full = table({"response", config("boeing-747-approach.yaml"), "--model", "full", "--lang", "pt"});
    ASSERT_EQ(full.code, 0) << full.err;
    expect_text(full.out, {"raiz do modo de altitude -0.000831785 1/s", "Resposta no tempo ("},
                {"raiz da altitude", "Histórico", "height"});
}

TEST(PortugueseWithoutEnglish, SingularStepsExplainThemselvesInPortuguese) {
    const Result density = table({"step", config("mirage-iii-constant-density.yaml"), "--dthrust", "0.1", "--lang", "pt"});
    ASSERT_EQ(density.code, 0) << density.err;
    expect_text(density.out, {"a densidade não muda com a altitude (ρ_H = 0)", "Resposta no tempo ("},
                {"the density does not change", "rho_H", "Histórico"});
    const Result rocket = table({"step", config("mirage-iii.yaml"), "--dthrust", "0.1", "--set",
                                 "aircraft.engine=rocket", "--lang", "pt"});
    ASSERT_EQ(rocket.code, 0) << rocket.err;
    expect_text(rocket.out, {"A3 = 0 (n_V = 2 n_ρ, como num foguete ou num estatorreator)"},
                {"n_rho", "as for a rocket", "thrust and drag"});
}

// --- Item 17: the smaller defects ---------------------------------------------------------------

TEST(SmallerDefects, ALongDocumentIsNotBlamedOnAliases) {
    std::string text = mirage_text + "perturbations:\n";
    for (int i = 0; i < 60000; ++i) text += "  - {dV: 1 m/s}\n";  // 2 nodes each (a map, a value): 120 000
    const std::string message = error_of(text);
    EXPECT_NE(message.find("the document holds more than 100000 YAML nodes; a case file needs a few dozen"),
              std::string::npos)
        << message;
    EXPECT_EQ(message.find("aliases"), std::string::npos) << message;
    // An alias bomb of a few lines still is.
    std::string bomb = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i < 6; ++i)
        bomb += fmt::format("a{}: &a{} [*a{}, *a{}, *a{}, *a{}, *a{}, *a{}, *a{}, *a{}, *a{}, *a{}]\n", i, i, i - 1,
                            i - 1, i - 1, i - 1, i - 1, i - 1, i - 1, i - 1, i - 1, i - 1);
    EXPECT_NE(error_of(bomb).find("(aliases of aliases?)"), std::string::npos) << error_of(bomb);
}

TEST(SmallerDefects, ANulByteIsNamedWhereItIs) {
    const std::string message = error_of(std::string("name: Mirage\0 III\n", 18) + mirage_text.substr(17));
    EXPECT_EQ(message, "case.yaml:1:13: a NUL byte (0x00): case files must be text");
    // A lone NUL once read past the end of the text: "unknown escape character".
    EXPECT_EQ(error_of(std::string(1, '\0')),
              "case.yaml:1:1: a NUL byte (0x00): case files must be text");
}

TEST(SmallerDefects, InitTemplateGivesEveryKeyItsPresence) {
    const fs::path path = fs::temp_directory_path() / ("phugoid-polish-init-" + std::to_string(::getpid()) + ".yaml");
    const Result r = run({"init", path.string(), "--force"});
    ASSERT_EQ(r.code, 0) << r.err;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    fs::remove(path);
    expect_text(text.str(),
                {"# chord: ", "(length, SI m; required: for the full model)",
                 "(moment-of-inertia, SI kg m^2; required: for the full model)",
                 "dC_m/ddelta_e (per-angle, SI /rad; optional, no default)"},
                {"default )", "; default)"});
    // Every line's comment ends in a presence, never in an empty default.
    std::stringstream lines(text.str());
    for (std::string l; std::getline(lines, l);) EXPECT_EQ(l.find("; default )"), std::string::npos) << l;
}

TEST(SmallerDefects, StabilityDerivativesCsvHoldsTheGivenSpeedAndDensity) {
    const Result r = run({"analyze", config("boeing-747-etkin.yaml"), "--format", "csv", "--columns",
                          "speed_mps,density_kg_m3"});
    ASSERT_EQ(r.code, 0) << r.err;
    // 774 ft/s and 0.0005909 slug/ft^3, as the file gives them (slug = 14.59390293720636 kg).
    EXPECT_DOUBLE_EQ(std::stod(field(r.out, "speed_mps")), 774.0 * 0.3048);
    EXPECT_NEAR(std::stod(field(r.out, "density_kg_m3")), 0.0005909 * 14.59390293720636 / std::pow(0.3048, 3),
                1e-12);
    // A sweep of the speed shows each point's.
    const Result sweep = run({"sweep", config("boeing-747-etkin.yaml"), "--vary",
                              "stability_derivatives.speed=200,250", "--columns",
                              "stability_derivatives.speed,speed_mps,density_kg_m3", "--format", "csv"});
    ASSERT_EQ(sweep.code, 0) << sweep.err;
    EXPECT_NE(sweep.out.find("\n200,200,0.30453"), std::string::npos) << sweep.out;
    EXPECT_NE(sweep.out.find("\n250,250,0.30453"), std::string::npos) << sweep.out;
}

TEST(SmallerDefects, AtmosphereInFeetHasAFeetColumnAndPrecisionKeepsAltitudesWhole) {
    const Result ft = run({"atmosphere", "--from", "0", "--to", "3000 ft", "--step", "1000 ft", "--format", "csv",
                           "--precision", "3"});
    ASSERT_EQ(ft.code, 0) << ft.err;
    // 1000 ft = 304.8 m; the feet, counted in feet, as asked; 3 digits but whole altitudes.
    EXPECT_EQ(ft.out,
              "altitude_m,temperature_K,pressure_Pa,density_kg_m3,rho_H_per_m,speed_of_sound_mps,altitude_ft\n"
              "0,288,1.01e+05,1.23,-9.6e-05,340,0\n"
              "305,286,9.77e+04,1.19,-9.67e-05,339,1000\n"
              "610,284,9.42e+04,1.15,-9.73e-05,338,2000\n"
              "914,282,9.08e+04,1.12,-9.8e-05,337,3000\n");
    // Each altitude is the one a case file's "3000 ft" gives, in full without --precision.
    const Result full = run({"atmosphere", "--from", "0", "--to", "3000 ft", "--step", "1000 ft", "--format", "csv"});
    EXPECT_NE(full.out.find("\n" + format_roundtrip(3000 * 0.3048) + ",282.2064,"), std::string::npos) << full.out;
    EXPECT_NE(full.out.find(",3000\n"), std::string::npos) << full.out;
    const Result m = run({"atmosphere", "--to", "3000", "--step", "1000", "--format", "csv", "--precision", "3"});
    ASSERT_EQ(m.code, 0) << m.err;
    EXPECT_EQ(m.out.find("e+03"), std::string::npos) << m.out;
    EXPECT_NE(m.out.find("\n1000,282,"), std::string::npos) << m.out;  // T(1000 m) = 281.65 K
    EXPECT_EQ(m.out.find("altitude_ft"), std::string::npos) << m.out;
    const Result tab = table({"atmosphere", "--to", "3000", "--step", "1000", "--precision", "2"});
    EXPECT_EQ(tab.out.find("e+03"), std::string::npos) << tab.out;
    EXPECT_NE(tab.out.find("\n        3000  "), std::string::npos) << tab.out;
}

TEST(SmallerDefects, PrecisionIsAnErrorWithJsonOnEveryCommand) {
    const std::string mirage = config("mirage-iii.yaml");
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"sweep", mirage, "--vary", "condition.speed=150,200"},
          std::vector<std::string>{"analyze", mirage}, std::vector<std::string>{"atmosphere"}}) {
        std::vector<std::string> a = args;
        a.insert(a.end(), {"--format", "json", "--precision", "3"});
        const Result r = run(a);
        EXPECT_EQ(r.code, 2) << args[0];
        EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
        EXPECT_EQ(r.err.rfind("phugoid: error: --precision: applies to CSV, TSV and tables only: JSON numbers always "
                              "read back to the exact doubles computed", 0),
                  0U)
            << args[0] << ": " << r.err;
    }
}

}  // namespace
