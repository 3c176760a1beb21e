// phugoid import avl: the spec's example files (tests/import/) give its case byte for byte and its
// analysis; the classic and DERMATS layouts of one run agree within the classic layout's printed
// digits; the CG transfer against a lifting point moved by finite differences; every refusal.
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "core/atmosphere.hpp"
#include "io/case_loader.hpp"
#include "io/import/avl.hpp"
#include "io/import/import_case.hpp"
#include "io/import/import_text.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

std::string example(const std::string& name) {
    std::string path = PHUGOID_SOURCE_DIR;
    path += "/tests/import/";
    path += name;
    return path;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

// A copy of an example in the test's own directory, with `edit` applied to its text.
std::string variant(const std::string& name, const std::string& as, const std::function<std::string(std::string)>& edit) {
    const std::filesystem::path path = test_scratch_dir() / as;
    std::ofstream(path, std::ios::binary) << edit(slurp(example(name)));
    return path.string();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

std::string first_lines(const std::string& text, std::size_t n) {
    std::vector<std::string> l = lines_of(text);
    l.resize(std::min(n, l.size()));
    return join_lines(l);
}

Result import_pelican(const std::string& st = example("pelican.st"), std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"import", "avl", st, "--run", example("pelican.run"), "--mass", example("pelican.mass")};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
}

// The keys' values of a written case: "aircraft.mass" -> 5.2 (the number before the unit).
std::map<std::string, double> values_of(const std::string& yaml) {
    std::map<std::string, double> out;
    std::string section;
    for (const std::string& l : lines_of(yaml)) {
        if (l.empty() || l[0] == '#') continue;
        if (l.back() == ':') {
            section = l.substr(0, l.size() - 1);
            continue;
        }
        if (!l.starts_with("  ") || l[2] == '#') continue;
        const std::size_t colon = l.find(':');
        const std::string key = l.substr(2, colon - 2);
        const std::optional<double> v = io::import::parse_number(io::import::tokens(l.substr(colon + 1))[0].text);
        if (v) out[section + "." + key] = *v;
    }
    return out;
}

// The commented keys of a written case ("aircraft.Cm_alpha_dot").
std::vector<std::string> commented_keys(const std::string& yaml) {
    std::vector<std::string> out;
    std::string section;
    for (const std::string& l : lines_of(yaml)) {
        if (!l.empty() && l.back() == ':' && l[0] != ' ' && l[0] != '#') section = l.substr(0, l.size() - 1);
        if (l.starts_with("  # ")) out.push_back(section + "." + l.substr(4, l.find(':') - 4));
    }
    return out;
}

// analyze's CSV row of a case file, by column.
std::map<std::string, std::string> analyze_row(const std::string& path) {
    const Result r = run({"analyze", path, "--format", "csv"});
    EXPECT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> l = lines_of(r.out);
    std::map<std::string, std::string> row;
    if (l.size() < 2) return row;
    auto split = [](const std::string& s) {
        std::vector<std::string> f;
        std::stringstream in(s);
        for (std::string x; std::getline(in, x, ',');) f.push_back(x);
        return f;
    };
    const std::vector<std::string> h = split(l[0]), v = split(l[1]);
    for (std::size_t i = 0; i < h.size() && i < v.size(); ++i) row[h[i]] = v[i];
    return row;
}
double number(const std::map<std::string, std::string>& row, const std::string& column) {
    const auto it = row.find(column);
    EXPECT_NE(it, row.end()) << column;
    return it == row.end() ? std::numeric_limits<double>::quiet_NaN() : std::stod(it->second);
}

std::string write_scratch(const std::string& name, const std::string& text) {
    const std::filesystem::path path = test_scratch_dir() / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
}

// The message of a refused import: exit 2, nothing on stdout.
std::string refusal(const Result& r) {
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    return r.err;
}

// spec §6.3: the exact case, and its warnings on stderr in the same order.
TEST(ImportAvl, PelicanClassicIsTheSpecCaseByteForByte) {
    const Result r = import_pelican();
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.out, slurp(example("pelican.expected.yaml")));
    EXPECT_EQ(r.err,
              "phugoid import: warning: Cm_alpha_dot, CL_alpha_dot: not provided by AVL (steady vortex lattice); the "
              "model takes 0\n"
              "phugoid import: warning: CL_M, CD_M, Cm_M: not provided by AVL (one Mach number per run); the model "
              "takes 0\n"
              "phugoid import: warning: engine: not provided by AVL (no thrust model); subsonic_jet assumed (n_V = 0, "
              "like AVL's force derivatives)\n"
              "phugoid import: warning: thrust_angle: not provided by AVL; 0 deg assumed (thrust along the body x "
              "axis)\n"
              "phugoid import: warning: moments transferred from Xref = 0.28 m to X_cg = 0.3 m (d = (X_cg - "
              "Xref)/Cref = +0.0666667)\n"
              "phugoid import: warning: atmosphere: constant_density at the ISA altitude of the run's density (AVL's "
              "modes have no density gradient)\n");
    // spec §8.4: a second import gives the same bytes; --output writes the same text.
    EXPECT_EQ(import_pelican().out, r.out);
    const std::string out = (empty_test_scratch_dir() / "p.yaml").string();
    const Result to_file = import_pelican(example("pelican.st"), {"--output", out});
    EXPECT_EQ(to_file.code, 0);
    EXPECT_EQ(to_file.out, "");
    EXPECT_EQ(slurp(out), r.out);
}

// spec §6.3: analyze of the case: trim, static margin, the full model's modes, to the printed digits.
TEST(ImportAvl, PelicanAnalyzesAsTheSpecSays) {
    const std::string path = write_scratch("pelican.yaml", import_pelican().out);
    const Result strict = run({"--strict", "analyze", path, "--format", "csv"});
    EXPECT_EQ(strict.code, 0) << strict.err;
    EXPECT_EQ(strict.err, "");  // spec §8.1: no warning under --strict
    const auto row = analyze_row(path);
    EXPECT_PRINTED(number(row, "alpha_deg"), 1.57166);
    EXPECT_PRINTED(number(row, "delta_e_deg"), -0.171746);
    EXPECT_PRINTED(number(row, "static_margin"), 0.109912);
    EXPECT_PRINTED(number(row, "natural_frequency_full_rad_s"), 0.508415);
    EXPECT_PRINTED(number(row, "damping_ratio_full"), 0.0395651);
    EXPECT_PRINTED(number(row, "period_full_s"), 12.3681);
    EXPECT_PRINTED(number(row, "sp_natural_frequency_rad_s"), 9.50728);
    EXPECT_PRINTED(number(row, "sp_damping_ratio"), 0.774917);
    EXPECT_EQ(number(row, "rho_H_per_m"), 0.0);  // constant density: the height root is 0
    // The case reads back with the project's loader.
    const Case c = io::load_case_from_strings({"pelican.yaml"}, {import_pelican().out});
    ASSERT_TRUE(c.aircraft && c.aircraft->pitch);
    EXPECT_EQ(c.aircraft->mass_kg, 5.2);
    EXPECT_EQ(c.condition->gravity_mps2, 9.81);
}

// The imported case and one typed by hand from the spec's numbers (§3.5's formulas on pelican.st's
// printed values) give the same roots to 1e-12.
TEST(ImportAvl, ImportedCaseAnalyzesAsAHandWrittenOne) {
    const double pi = std::numbers::pi;
    const double d = (0.3 - 0.28) / 0.3, alpha = 3.20452 * pi / 180.0, de = -2.11873 * pi / 180.0;
    const double CLa = 5.209138, Cma = -0.919822, CLq = 7.351074, Cmq = -12.603544;
    const double CLd = 0.008815 * 180.0 / pi, Cmd = -0.026513 * 180.0 / pi + d * CLd;
    const double Cm_alpha = Cma + d * CLa;
    const std::string hand = fmt::format(
        "name: by hand\naircraft:\n  mass: 5.2 kg\n  wing_area: 0.72 m^2\n  chord: 0.3 m\n  pitch_inertia: 0.6104 kg m^2\n"
        "  thrust_angle: 0 deg\n  CL0: {}\n  CL_alpha: {}\n  CD0: 0.01351\n  k: {}\n  engine: subsonic_jet\n"
        "  Cm0: {}\n  Cm_alpha: {}\n  Cm_q: {}\n  CL_q: {}\n  CL_delta: {}\n  Cm_delta: {}\n"
        "condition:\n  altitude: 214.25858900001822 m\n  atmosphere: constant_density\n  speed: 18 m/s\n"
        "  gravity: 9.81 m/s^2\n",
        0.51239 - CLa * alpha, CLa, 0.0107023 / (0.51239 * 0.51239), 0.0 + d * 0.51239 - Cm_alpha * alpha - Cmd * de,
        Cm_alpha, Cmq - 2 * d * Cma + d * CLq - 2 * d * d * CLa, CLq - 2 * d * CLa, CLd, Cmd);
    const auto a = analyze_row(write_scratch("imported.yaml", import_pelican().out));
    const auto b = analyze_row(write_scratch("hand.yaml", hand));
    for (const char* column : {"s1_full", "a_full", "b_full", "natural_frequency_full_rad_s", "damping_ratio_full",
                               "sp_natural_frequency_rad_s", "sp_damping_ratio", "alpha_deg", "delta_e_deg", "a", "b"})
        EXPECT_REL(number(a, column), number(b, column), 1e-12) << column;
}

// spec §8.2: the DERMATS file of the same run gives the same keys, commented keys and warnings, and
// each value within the uncertainty the classic layout's printed digits put on it (each field's half
// unit of the last digit, propagated to first order by importing the classic file with that field
// moved by it); spec §6.3's three DERMATS values.
TEST(ImportAvl, ClassicAndDermatsAgreeWithinThePrintedDigits) {
    const Result classic = import_pelican();
    const Result dermats = import_pelican(example("pelican-mrf.st"));
    ASSERT_EQ(dermats.code, 0) << dermats.err;
    EXPECT_EQ(dermats.err, classic.err);
    EXPECT_EQ(commented_keys(dermats.out), commented_keys(classic.out));
    const auto c = values_of(classic.out), m = values_of(dermats.out);
    ASSERT_EQ(c.size(), m.size());
    EXPECT_EQ(m.at("aircraft.CL_delta"), 0.5050749014793136);
    EXPECT_EQ(m.at("aircraft.k"), 0.04076421233456252);
    EXPECT_EQ(m.at("aircraft.Cm_alpha"), -0.5725462320000007);

    // The classic fields the case depends on: line, token.
    const std::vector<std::pair<int, std::string>> fields{
        {9, "0.72000"},    {9, "0.30000"},   {10, "0.28000"},   {16, "3.20452"},   {21, "0.00000"},
        {24, "0.51239"},   {25, "0.02421"},  {26, "0.01351"},   {26, "0.0107023"}, {31, "-2.11873"},
        {39, "5.209138"},  {43, "-0.919822"}, {48, "7.351074"}, {52, "-12.603544"}, {57, "0.008815"},
        {61, "-0.026513"}};
    std::map<std::string, double> r;
    const std::string text = slurp(example("pelican.st"));
    for (const auto& [line, token] : fields) {
        std::vector<std::string> l = lines_of(text);
        std::string& at = l[static_cast<std::size_t>(line - 1)];
        const std::size_t pos = at.find(token);
        ASSERT_NE(pos, std::string::npos) << token;
        const std::size_t dot = token.find('.');
        const double half = 0.5 * std::pow(10.0, -static_cast<double>(token.size() - dot - 1));
        const double moved = std::stod(token) + half;
        at.replace(pos, token.size(), fmt::format("{:.{}f}", moved, token.size() - dot));
        const Result p = import_pelican(write_scratch("moved.st", join_lines(l)));
        ASSERT_EQ(p.code, 0) << p.err;
        for (const auto& [key, v] : values_of(p.out)) r[key] += std::abs(v - c.at(key));
    }
    for (const auto& [key, v] : m) {
        EXPECT_LE(std::abs(c.at(key) - v), 1e-6 * std::abs(v) + r[key] + 1e-15) << key << ": " << c.at(key) << " vs " << v;
    }
    EXPECT_GT(r["aircraft.CL_delta"], 1e-5);  // CLd2 = 0.008815 has four significant digits
    // The analyzed modes agree to about 1e-5 (phugoid) too.
    const auto ac = analyze_row(write_scratch("classic.yaml", classic.out));
    const auto am = analyze_row(write_scratch("dermats.yaml", dermats.out));
    EXPECT_REL(number(ac, "natural_frequency_full_rad_s"), number(am, "natural_frequency_full_rad_s"), 1e-5);
    EXPECT_REL(number(ac, "sp_natural_frequency_rad_s"), number(am, "sp_natural_frequency_rad_s"), 1e-4);
}

// The case's values without the comments (the labels cited differ between the variants).
std::string without_comments(const std::string& yaml) {
    std::vector<std::string> out;
    for (std::string l : lines_of(yaml)) {
        if (l.starts_with("#")) continue;
        if (const std::size_t hash = l.find("  #"); hash != std::string::npos && !l.starts_with("  #")) l.resize(hash);
        while (!l.empty() && l.back() == ' ') l.pop_back();
        out.push_back(l);
    }
    return join_lines(out);
}

// spec §6.1: a title that is not UTF-8 (an ISO-8859-1 "Avião") is escaped, in the name and in the
// comments, so that the case still reads back.
TEST(ImportAvl, TitlesThatAreNotUtf8AreEscaped) {
    const std::string st = variant("pelican.st", "latin1.st", [](std::string t) {
        return replaced(t, "Configuration: Pelican UAV", "Configuration: Avi\xE3o: #1");
    });
    const Result r = import_pelican(st);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("name: \"Avi\\xE3o: #1\"\n"), std::string::npos) << r.out.substr(0, 400);
    EXPECT_NE(r.out.find("configuration \"Avi\\xE3o: #1\""), std::string::npos);
    EXPECT_EQ(io::load_case_from_strings({"x.yaml"}, {r.out}).name, "Avi\u00E3o: #1");
}

// spec §8.3 and §1: d1/d01 labels (AVL 3.2x-3.4x vs 3.5x) and elevator names give the same case.
TEST(ImportAvl, ControlLabelVariantsGiveTheSameCase) {
    const std::string reference = without_comments(import_pelican().out);
    const std::string d01 = variant("pelican.st", "d01.st", [](std::string t) {
        for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
                 {"d1     elevator     d2", "d01    elevator     d02"}, {"aileron      d1", "aileron      d01"}})
            if (t.find(from) != std::string::npos) t = replaced(t, from, to);
        for (const char* row : {"CL", "CY", "CD", "Cl", "Cm", "Cn"}) {
            t = replaced(t, std::string(row) + "d1 =", std::string(row) + "d01=");
            t = replaced(t, std::string(row) + "d2 =", std::string(row) + "d02=");
        }
        return t;
    });
    const Result r01 = import_pelican(d01);
    ASSERT_EQ(r01.code, 0) << r01.err;
    EXPECT_EQ(without_comments(r01.out), reference);
    EXPECT_NE(r01.out.find("Cmd02 = -0.026513"), std::string::npos);
    for (const char* name : {"Elevator_HT", "elevon"}) {
        const std::string path = variant("pelican.st", std::string(name) + ".st", [&](std::string t) {
            t = replaced(t, "   elevator        =", fmt::format("   {:<16}=", name));
            return replaced(t, "elevator     d2", fmt::format("{}     d2", name));
        });
        const Result r = import_pelican(path);
        ASSERT_EQ(r.code, 0) << name << ": " << r.err;
        EXPECT_EQ(without_comments(r.out), reference) << name;
        EXPECT_NE(r.out.find(fmt::format("(control 2 \"{}\"", name)), std::string::npos) << name;
    }
    // --elevator by name or by label picks a control the default would not.
    const std::string stab = variant("pelican.st", "stab.st", [](std::string t) {
        t = replaced(t, "   elevator        =", "   stab            =");
        return replaced(t, "elevator     d2", "stab     d2");
    });
    for (const char* choice : {"stab", "d2", "d02"}) {
        const Result r = import_pelican(stab, {"--elevator", choice});
        ASSERT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(without_comments(r.out), reference) << choice;
    }
    // No control named like an elevator: CL_delta, Cm_delta and Cm0 are comments, with a warning.
    const Result none = import_pelican(stab);
    ASSERT_EQ(none.code, 0) << none.err;
    EXPECT_NE(none.out.find("  # CL_delta: not provided by AVL"), std::string::npos) << none.out;
    EXPECT_NE(none.out.find("  # Cm_delta: not provided by AVL"), std::string::npos);
    EXPECT_NE(none.out.find("  # Cm0: not written without Cm_delta"), std::string::npos);
    EXPECT_NE(none.err.find("warning: CL_delta, Cm_delta: not provided by AVL"), std::string::npos) << none.err;
    EXPECT_EQ(values_of(none.out).count("aircraft.CL_delta"), 0u);
    EXPECT_EQ(run({"analyze", write_scratch("none.yaml", none.out), "--format", "csv"}).code, 0);
    // Two: exit 2, both listed.
    const std::string two = variant("pelican.st", "two.st", [](std::string t) {
        t = replaced(t, "   aileron         =", "   elevator_l      =");
        return replaced(t, "aileron      d1", "elevator_l   d1");
    });
    EXPECT_EQ(refusal(import_pelican(two)),
              "phugoid: error: two.st:55: 2 controls match \"elev\": elevator_l, elevator: choose with --elevator\n");
    EXPECT_EQ(refusal(import_pelican(example("pelican.st"), {"--elevator", "rudder"})),
              "phugoid: error: pelican.st:55: --elevator: no control \"rudder\" (the file has aileron, elevator)\n");
}

// spec §11: a lifting point at x_t with lift slope a (and an elevator of slope b at the same point),
// whose derivatives about the reference are given; the importer's derivatives about the CG equal
// those of the same point differentiated numerically about the CG (a pitch rate about the CG, the
// moment about the CG).
TEST(ImportAvl, CgTransferMatchesALiftingPointDifferentiatedAboutTheCg) {
    const double a = 4.7, b_deg = 0.011, cbar = 0.4, x_ref = 0.25, x_t = 1.3, x_cg = 0.41;
    // The point's lift and moment at angle alpha and nondimensional pitch rate q_hat about x_p,
    // moment about x_p: the point's angle grows by q (x_t - x_p)/V = 2 q_hat (x_t - x_p)/cbar.
    auto lift = [&](double alpha, double q_hat, double x_p) { return a * (alpha + 2.0 * q_hat * (x_t - x_p) / cbar); };
    auto moment = [&](double alpha, double q_hat, double x_p) { return -lift(alpha, q_hat, x_p) * (x_t - x_p) / cbar; };
    const double Cma_ref = -a * (x_t - x_ref) / cbar, CLq_ref = 2.0 * a * (x_t - x_ref) / cbar;
    const double Cmq_ref = -2.0 * a * (x_t - x_ref) * (x_t - x_ref) / (cbar * cbar);
    const double Cmd_ref = -b_deg * (x_t - x_ref) / cbar;
    auto record = [](std::vector<double> v) {
        std::string s;
        for (double x : v) s += fmt::format(" {:.17E}", x);
        return s;
    };
    std::vector<std::string> l = lines_of(slurp(example("pelican-mrf.st")));
    auto set = [&](int line, std::vector<double> v) {
        std::string& at = l[static_cast<std::size_t>(line - 1)];
        at = record(std::move(v)) + "  " + at.substr(at.find('|'));
    };
    set(8, {0.72, cbar, 2.4});
    set(9, {x_ref, 0.0, 0.0});
    set(31, {a, 0.0});
    set(35, {Cma_ref, 0.0});
    set(38, {0.0, CLq_ref, 0.0});
    set(42, {0.0, Cmq_ref, 0.0});
    set(47, {0.0, b_deg});
    set(51, {0.0, Cmd_ref});
    set(54, {x_ref - cbar * Cma_ref / a});
    const std::string st = write_scratch("point.st", join_lines(l));
    const Result r = run({"import", "avl", st, "--run", example("pelican.run"), "--mass", example("pelican.mass"),
                          "--x-cg", fmt::format("{} m", x_cg)});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto v = values_of(r.out);
    const double h = 1e-6;
    const double Cm_alpha = (moment(h, 0.0, x_cg) - moment(-h, 0.0, x_cg)) / (2 * h);
    const double CL_q = (lift(0.0, h, x_cg) - lift(0.0, -h, x_cg)) / (2 * h);
    const double Cm_q = (moment(0.0, h, x_cg) - moment(0.0, -h, x_cg)) / (2 * h);
    const double Cm_delta = -b_deg * 180.0 / std::numbers::pi * (x_t - x_cg) / cbar;
    EXPECT_REL(v.at("aircraft.Cm_alpha"), Cm_alpha, 1e-8);
    EXPECT_REL(v.at("aircraft.CL_q"), CL_q, 1e-8);
    EXPECT_REL(v.at("aircraft.Cm_q"), Cm_q, 1e-8);
    EXPECT_REL(v.at("aircraft.Cm_delta"), Cm_delta, 1e-12);
    EXPECT_NE(r.err.find("moments transferred from Xref = 0.25 m to --x-cg = 0.41 m (d = (X_cg - Xref)/Cref = +0.4)"),
              std::string::npos)
        << r.err;
}

// spec §2.2, §3.4: an AVL model in inches (Lunit = 0.0254 m): the geometry and the .run's Lunit values
// scaled, the same case as the model in metres (DERMATS, so no printed digit is lost).
TEST(ImportAvl, GeometryInInchesGivesTheSameCase) {
    const double in = 0.0254;
    std::vector<std::string> l = lines_of(slurp(example("pelican-mrf.st")));
    auto set = [&](int line, std::vector<double> v) {
        std::string& at = l[static_cast<std::size_t>(line - 1)];
        std::string rec;
        for (double x : v) rec += fmt::format(" {:.17E}", x);
        at = rec + "  " + at.substr(at.find('|'));
    };
    set(8, {0.72 / (in * in), 0.3 / in, 2.4 / in});
    set(9, {0.28 / in, 0.0, 0.0});
    set(54, {3.329735657036585E-01 / in});
    const std::string st = write_scratch("inch.st", join_lines(l));
    const std::string mass = variant("pelican.mass", "inch.mass", [](std::string t) { return replaced(t, "Lunit = 1.0 m", "Lunit = 0.0254 m"); });
    const std::string run_file = variant("pelican.run", "inch.run", [&](std::string t) {
        return replaced(t, "X_cg      =      0.3000", fmt::format("X_cg      =      {:.12f}", 0.3 / in));
    });
    const Result r = run({"import", "avl", st, "--run", run_file, "--mass", mass});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("Lunit = 0.0254 m (inch.mass:2)"), std::string::npos) << r.out;
    const auto metres = values_of(import_pelican(example("pelican-mrf.st")).out), inches = values_of(r.out);
    ASSERT_EQ(metres.size(), inches.size());
    for (const auto& [key, v] : metres) EXPECT_REL(inches.at(key), v, 1e-12) << key;
}

// spec §2.6: X_cg equal to Xref within the printed digits is no transfer (d = 0 exactly).
TEST(ImportAvl, CoincidentCgAndReferenceIsNoTransfer) {
    const std::string run_file = variant("pelican.run", "same.run", [](std::string t) {
        return replaced(t, "X_cg      =      0.3000", "X_cg      =      0.2800");
    });
    const Result r = run({"import", "avl", example("pelican.st"), "--run", run_file, "--mass", example("pelican.mass")});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto v = values_of(r.out);
    EXPECT_EQ(v.at("aircraft.Cm_alpha"), -0.919822);
    EXPECT_EQ(v.at("aircraft.Cm_q"), -12.603544);
    EXPECT_EQ(v.at("aircraft.CL_q"), 7.351074);
    EXPECT_NE(r.out.find("Xref = X_cg within the printed digits"), std::string::npos) << r.out;
}

// spec §1, §8.5: --set wins and keeps the file's value in the comment; a set key drops its warning;
// an unknown key is refused as analyze --set refuses it; --partial writes what is missing as comments.
TEST(ImportAvl, SetAndPartial) {
    const Result r = import_pelican(example("pelican.st"), {"--set", "aircraft.mass=9.7 kg", "--set",
                                                            "aircraft.engine=turboprop", "--name", "Pelican: heavy"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("  mass: 9.7 kg                          # from --set (AVL: pelican.run:26 mass = 5.20000 kg)\n"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("  engine: turboprop                     # from --set\n"), std::string::npos);
    EXPECT_EQ(r.err.find("engine: not provided"), std::string::npos) << r.err;
    EXPECT_NE(r.out.find("name: \"Pelican: heavy\"\n"), std::string::npos);
    EXPECT_NE(r.out.find("# phugoid import avl pelican.st --run pelican.run --mass pelican.mass --set "
                         "aircraft.mass=\"9.7 kg\" --set aircraft.engine=turboprop --name \"Pelican: heavy\"\n"),
              std::string::npos)
        << r.out.substr(0, 300);
    EXPECT_EQ(io::load_case_from_strings({"x"}, {r.out}).aircraft->mass_kg, 9.7);

    const std::string typo = refusal(import_pelican(example("pelican.st"), {"--set", "aircraft.mas=3 kg"}));
    EXPECT_TRUE(typo.starts_with("phugoid: error: --set:1:10: aircraft.mas: unknown key; did you mean \"mass\"?")) << typo;
    const std::string bad = refusal(import_pelican(example("pelican.st"), {"--set", "aircraft.mass=-3 kg"}));
    EXPECT_NE(bad.find("aircraft.mass"), std::string::npos) << bad;

    // Without the .run: mass, inertia, altitude and speed are missing, all named at once.
    EXPECT_EQ(refusal(run({"import", "avl", example("pelican.st"), example("pelican.mass")})),
              "phugoid: error: pelican.st: the case needs aircraft.mass, aircraft.pitch_inertia, condition.altitude, "
              "condition.speed, which AVL does not provide: give them with --set KEY=VALUE (or --partial)\n");
    const Result partial = run({"import", "avl", example("pelican.st"), example("pelican.mass"), "--partial"});
    ASSERT_EQ(partial.code, 0) << partial.err;
    EXPECT_NE(partial.out.find("  # mass: REQUIRED, not provided by AVL: give --set aircraft.mass=…\n"), std::string::npos)
        << partial.out;
    EXPECT_NE(partial.err.find("the case is partial"), std::string::npos);
    const Result fails = run({"analyze", write_scratch("partial.yaml", partial.out)});
    EXPECT_EQ(fails.code, 2);
    EXPECT_NE(fails.err.find("missing required key \"mass\""), std::string::npos) << fails.err;
    // The same completed by --set analyzes (the .mass file's g and rho are defaults of a .run only).
    const Result completed = run({"import", "avl", example("pelican.st"), example("pelican.mass"), "--set",
                                  "aircraft.mass=5.2 kg", "--set", "aircraft.pitch_inertia=0.6104 kg m^2", "--set",
                                  "condition.speed=18 m/s", "--set", "condition.altitude=214.25858900001822 m"});
    ASSERT_EQ(completed.code, 0) << completed.err;
    EXPECT_NE(completed.out.find("  # gravity: not provided by AVL (the default 9.80665 m/s^2 applies)\n"), std::string::npos)
        << completed.out;
    EXPECT_EQ(run({"analyze", write_scratch("completed.yaml", completed.out), "--format", "csv"}).code, 0);
}

// spec §7: every refusal of a corrupted copy: exit 2, nothing on stdout, the file and line named.
TEST(ImportAvl, CorruptedFilesAreRefusedWithTheirLine) {
    auto st = [&](const std::string& name, const std::function<std::string(std::string)>& edit) {
        return import_pelican(variant("pelican.st", name, edit));
    };
    EXPECT_EQ(refusal(st("over.st", [](std::string t) { return replaced(t, "Cma =  -0.919822", "Cma =***********"); })),
              "phugoid: error: over.st:43:24: Cma: the value overflowed its field (\"***********\": AVL could not print "
              "it); rerun AVL or write the MRF (DERMATS) output\n");
    EXPECT_EQ(refusal(st("nan.st", [](std::string t) { return replaced(t, "Cmq = -12.603544", "Cmq =       nan"); })),
              "phugoid: error: nan.st:52:51: Cmq: not a number (\"nan\")\n");
    // An overflow in a lateral derivative is only a warning.
    const Result lateral = st("lat.st", [](std::string t) { return replaced(t, "Clb =  -0.065400", "Clb = *********"); });
    EXPECT_EQ(lateral.code, 0) << lateral.err;
    EXPECT_NE(lateral.err.find("warning: lat.st:42: Clb = ********* could not be printed by AVL (not used)"),
              std::string::npos)
        << lateral.err;
    // Truncated at several places: all missing names at once, at the last line read.
    const std::string text = slurp(example("pelican.st"));
    const std::vector<std::pair<std::size_t, std::string>> cuts{
        {20, "CLtot, CDtot, CLa, Cma, CLq, Cmq, Xnp"},  // the controls are not reached
        {40, "Cma, CLq, Cmq, CLd2, Cmd2, Xnp"},
        {52, "CLd2, Cmd2, Xnp"},
        {60, "Cmd2, Xnp"},
        {64, "Xnp"}};
    for (const auto& [n, missing] : cuts)
        EXPECT_EQ(refusal(import_pelican(write_scratch("cut.st", first_lines(text, n)))),
                  fmt::format("phugoid: error: cut.st:{}: end of file before {} (the file seems truncated)\n", n, missing));
    // A DERMATS record cut in the middle, without its newline.
    const std::string mrf = slurp(example("pelican-mrf.st"));
    const std::string cut_mrf = mrf.substr(0, mrf.find("| y  mom.  Cm  : Cmp, Cmq, Cmr") - 30);
    EXPECT_EQ(refusal(import_pelican(write_scratch("cut-mrf.st", cut_mrf))),
              "phugoid: error: cut-mrf.st:42: end of file before Cmq, CLd2, Cmd2, Xnp (the file seems truncated)\n");
    EXPECT_EQ(refusal(import_pelican(write_scratch("count.st", replaced(mrf, "  5.209138470000000E+00  0.000000000000000E+00  | z' force CL  : CLa, CLb",
                                                                  "  5.209138470000000E+00  | z' force CL  : CLa, CLb")))),
              "phugoid: error: count.st:31: 1 value for 2 names (CLa, CLb)\n");
    // A file of another format, AVL's body axes, a binary file.
    EXPECT_EQ(refusal(import_pelican(write_scratch("kestrel.st", slurp(example("kestrel.stab"))))),
              "phugoid: error: kestrel.st:1: not an AVL stability-derivative file (no \"Stability-axis derivatives...\" "
              "line, no \"DERMATS\")\n");
    EXPECT_EQ(refusal(st("body.st", [](std::string t) {
                  return replaced(t, "Stability-axis derivatives...", "Geometry-axis derivatives...");
              })),
              "phugoid: error: body.st:35: body-axis derivatives (AVL SB): use the ST output\n");
    EXPECT_EQ(refusal(import_pelican(write_scratch("nul.st", std::string("DERMATS\n\0x", 10)))),
              "phugoid: error: nul.st: not a text file (a NUL byte or more than 64 MiB)\n");
    // The polar.
    EXPECT_EQ(refusal(st("k.st", [](std::string t) { return replaced(t, "CDind = 0.0107023", "CDind =-0.0010702"); })),
              "phugoid: error: k.st:26: k: CDind/CLtot^2 = -0.0041 must be > 0\n");
    // Units of the geometry: no .mass, no --length-unit.
    EXPECT_EQ(refusal(run({"import", "avl", example("pelican.st"), "--run", example("pelican.run")})),
              "phugoid: error: pelican.st:9: Sref: in Lunit, but no .mass and no --length-unit\n");
    EXPECT_EQ(run({"import", "avl", example("pelican.st"), "--run", example("pelican.run"), "--length-unit", "m"}).out,
              replaced(replaced(import_pelican().out, "Lunit = 1 m (pelican.mass:2)", "Lunit = 1 m (--length-unit m)"),
                       " --mass pelican.mass", " --length-unit m"));
}

TEST(ImportAvl, CorruptedRunFilesAreRefusedWithTheirLine) {
    auto with_run = [&](const std::string& name, const std::function<std::string(std::string)>& edit) {
        return run({"import", "avl", example("pelican.st"), "--run", variant("pelican.run", name, edit), "--mass",
                    example("pelican.mass")});
    };
    EXPECT_EQ(refusal(with_run("unit.run", [](std::string t) { return replaced(t, "18.000     m/s", "18.000     furlong/s"); })),
              "phugoid: error: unit.run:18:30: velocity: unknown unit \"furlong/s\"\n");
    EXPECT_EQ(refusal(with_run("number.run", [](std::string t) { return replaced(t, "1.200000", "1.2O0000"); })),
              "phugoid: error: number.run:19:17: density: expected a number, got \"1.2O0000\"\n");
    EXPECT_EQ(refusal(with_run("dense.run", [](std::string t) { return replaced(t, "1.200000", "2.100000"); })),
              "phugoid: error: dense.run:19: density 2.1 kg/m^3 is denser than the ISA at -5 km\n");
    const std::string two = slurp(example("pelican.run"));
    const std::string second = two.substr(two.find(" Run case"));
    EXPECT_EQ(refusal(with_run("dup.run", [&](std::string t) { return t + "\n" + second; })),
              "phugoid: error: dup.run:38: run case 1 given twice (also at line 3)\n");
    const std::string three = two + replaced(second, "Run case  1:  loiter", "Run case  2:  dash") +
                              replaced(second, "Run case  1:  loiter", "Run case  3:  climb");
    const std::string renamed = replaced(three, "Run case  1:  loiter", "Run case  1:  cruise");
    const std::string several = write_scratch("several.run", renamed);
    EXPECT_EQ(refusal(run({"import", "avl", example("pelican.st"), "--run", several, "--mass", example("pelican.mass")})),
              "phugoid: error: several.run: 3 run cases (1: cruise, 2: dash, 3: climb): choose one with --run-case N\n");
    // The one whose title is the .st's, or --run-case.
    const std::string matching = write_scratch("matching.run", three);
    const Result by_title = run({"import", "avl", example("pelican.st"), "--run", matching, "--mass", example("pelican.mass")});
    EXPECT_EQ(by_title.code, 0) << by_title.err;
    const Result chosen = run({"import", "avl", example("pelican.st"), "--run", several, "--mass",
                               example("pelican.mass"), "--run-case", "1"});
    EXPECT_EQ(without_comments(chosen.out), without_comments(import_pelican().out));
    EXPECT_EQ(refusal(run({"import", "avl", example("pelican.st"), "--run", several, "--mass", example("pelican.mass"),
                           "--run-case", "7"})),
              "phugoid: error: several.run: --run-case 7: no such run case (1: cruise, 2: dash, 3: climb)\n");
    EXPECT_EQ(refusal(with_run("empty.run", [](std::string) { return std::string("nothing here\n"); })),
              "phugoid: error: empty.run: not an AVL .run file (no \"Run case N: title\" line)\n");
    // A .run of another run: warned, not refused.
    const Result other = with_run("other.run", [](std::string t) {
        return replaced(t, " alpha     =     3.20452", " alpha     =     4.00000");
    });
    EXPECT_EQ(other.code, 0);
    EXPECT_NE(other.err.find("the .run is not the run of the .st"), std::string::npos) << other.err;
    EXPECT_EQ(other.out.find("the .run is not the run of the .st"), std::string::npos);
}

// spec §3.3-3.5: the cross-checks that only warn, each on a copy that breaks it.
TEST(ImportAvl, CrossChecksWarn) {
    auto with = [&](const std::string& name, const std::string& from, const std::string& to) {
        const std::string run_file = name.ends_with(".run") ? variant("pelican.run", name, [&](std::string t) { return replaced(t, from, to); })
                                                            : example("pelican.run");
        const std::string mass_file = name.ends_with(".mass") ? variant("pelican.mass", name, [&](std::string t) { return replaced(t, from, to); })
                                                              : example("pelican.mass");
        const std::string st = name.ends_with(".st") ? variant("pelican.st", name, [&](std::string t) { return replaced(t, from, to); })
                                                     : example("pelican.st");
        const Result r = run({"import", "avl", st, "--run", run_file, "--mass", mass_file});
        EXPECT_EQ(r.code, 0) << r.err;
        return r.err;
    };
    EXPECT_NE(with("xnp.st", "Xnp =   0.332974", "Xnp =   0.352974").find("xnp.st:65: the file is inconsistent"), std::string::npos);
    EXPECT_NE(with("mach.run", "Mach      =    0.053000", "Mach      =    0.300000")
                  .find("mach.run:17: Mach = 0.300000 differs from V/a = 0.0530"),
              std::string::npos);
    EXPECT_NE(with("cdo.run", "CDo       =     0.01100", "CDo       =     0.02000").find("cdo.run:13: CDo = 0.02000 exceeds"),
              std::string::npos);
    EXPECT_NE(with("visc.run", "visc CL_a =   0.00000", "visc CL_a =   0.10000")
                  .find("visc.run:33: visc CL_a = 0.10000: AVL's extra eigenmode derivatives are not imported"),
              std::string::npos);
    EXPECT_NE(with("items.mass", "   5.2    0.300", "   6.2    0.300").find("items.mass: the items' mass 6.2 kg differs"),
              std::string::npos);
    // An untrimmed run (elevator at 0 while the trim needs it): the elevator lift is more than 2 %.
    EXPECT_NE(with("untrimmed.st", "   elevator        =  -2.11873", "   elevator        =  25.00000")
                  .find("the trim's elevator lift C_Ldelta*delta_e"),
              std::string::npos);
}

TEST(ImportAvl, FilesAndTheirRoles) {
    EXPECT_EQ(refusal(run({"import", "avl", example("pelican.st"), "x.txt"})),
              "phugoid: error: cannot tell what \"x.txt\" is: give it with --run or --mass\n");
    const Result missing = run({"import", "avl", example("pelican.st"), "--run", "/nonexistent/nope.run"});
    EXPECT_EQ(missing.code, 1);
    EXPECT_EQ(missing.out, "");
    EXPECT_EQ(missing.err, "phugoid: error: /nonexistent/nope.run: No such file or directory\n");
    // Positional .run and .mass are the same as --run, --mass.
    const Result positional =
        run({"import", "avl", example("pelican.st"), example("pelican.run"), example("pelican.mass")});
    const std::string named = import_pelican().out;
    EXPECT_EQ(positional.out.substr(positional.out.find('\n')), named.substr(named.find('\n')));
    EXPECT_TRUE(positional.out.starts_with("# phugoid import avl pelican.st pelican.run pelican.mass\n"));
}

Result import_kestrel(const std::string& file, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"import", "vspaero", file, "--length-unit", "m", "--set", "aircraft.mass=8.1 kg",
                                  "--set", "aircraft.pitch_inertia=1.9 kg m^2", "--set", "aircraft.engine=turboprop"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
}

// spec §4.3: kestrel.stab's values, each to the last bit (the formulas on the printed numbers).
TEST(ImportVspaero, KestrelGivesTheSpecValues) {
    const Result r = import_kestrel(example("kestrel.stab"), {"--alpha", "3deg"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto v = values_of(r.out);
    EXPECT_EQ(v.at("aircraft.CL_alpha"), 5.71);
    EXPECT_EQ(v.at("aircraft.CL0"), 0.32412509913337134);
    EXPECT_EQ(v.at("aircraft.k"), 0.028808924138136505);
    EXPECT_EQ(v.at("aircraft.CD0"), 0.019014831203152366);
    EXPECT_EQ(v.at("aircraft.Cm_alpha"), -0.6199976);
    EXPECT_EQ(v.at("aircraft.Cm0"), 0.033662998423388386);
    EXPECT_EQ(v.at("aircraft.Cm_q"), -10.8699992);
    EXPECT_EQ(v.at("aircraft.CL_q"), 6.9199996);
    EXPECT_EQ(v.at("aircraft.CL_M"), 0.15);
    EXPECT_EQ(v.at("aircraft.CD_M"), 0.004);
    EXPECT_EQ(v.at("aircraft.Cm_M"), -0.011);
    EXPECT_EQ(v.at("aircraft.CL_delta"), 0.4099971);
    EXPECT_EQ(v.at("aircraft.Cm_delta"), -1.2100009);
    EXPECT_EQ(v.at("condition.speed"), 13.5);
    EXPECT_EQ(v.at("condition.altitude"), 0.00015411353178233886);
    EXPECT_EQ(v.at("aircraft.mass"), 8.1);
    EXPECT_NE(r.out.find("(per rad; ConGrp_1 \"HTail_Elevator\", kestrel.stab:29)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  atmosphere: constant_density"), std::string::npos);
    EXPECT_NE(r.out.find("  # gravity: not provided by VSPAERO (the default 9.80665 m/s^2 applies)\n"), std::string::npos);
    EXPECT_NE(r.out.find("  # Cm_alpha_dot: not provided by VSPAERO (steady vortex lattice)\n"), std::string::npos);
    // A single block needs no --alpha; the case analyzes under --strict.
    const std::string single = import_kestrel(example("kestrel.stab")).out;
    EXPECT_EQ(single.substr(single.find('\n')), r.out.substr(r.out.find('\n')));
    const Result strict = run({"--strict", "analyze", write_scratch("kestrel.yaml", r.out), "--format", "csv"});
    EXPECT_EQ(strict.code, 0) << strict.err;
    EXPECT_EQ(strict.err, "");
    // Without the keys VSPAERO lacks: all named at once.
    EXPECT_EQ(refusal(run({"import", "vspaero", example("kestrel.stab"), "--length-unit", "m"})),
              "phugoid: error: kestrel.stab: the case needs aircraft.mass, aircraft.pitch_inertia, aircraft.engine, "
              "which VSPAERO does not provide: give them with --set KEY=VALUE (or --partial)\n");
    EXPECT_EQ(refusal(run({"import", "vspaero", example("kestrel.stab")})),
              "phugoid: error: kestrel.stab: --length-unit is required: a .stab file never says its length unit (give "
              "--length-unit m)\n");
}

// spec §4.2: the block of --alpha among several (tests/import/kestrel-alpha.stab: AoA 2, 3, 4 deg);
// none chosen or none at that angle: exit 2 with the angles present.
TEST(ImportVspaero, TheBlockOfTheAngleAsked) {
    const std::string three = example("kestrel-alpha.stab");
    const Result at3 = import_kestrel(three, {"--alpha", "3 deg"});
    ASSERT_EQ(at3.code, 0) << at3.err;
    EXPECT_EQ(values_of(at3.out).at("aircraft.CL0"), 0.32412509913337134);
    EXPECT_NE(at3.out.find("kestrel-alpha.stab:102"), std::string::npos);  // the second block's CL row
    const Result at4 = import_kestrel(three, {"--alpha", fmt::format("{:.17g}", 4.0 * std::numbers::pi / 180.0)});
    ASSERT_EQ(at4.code, 0) << at4.err;
    EXPECT_EQ(values_of(at4.out).at("aircraft.CL0"), 0.7227583 - 5.71 * (4.0 * std::numbers::pi / 180.0));
    EXPECT_EQ(refusal(import_kestrel(three)),
              "phugoid: error: kestrel-alpha.stab: 3 blocks at beta 0 (AoA 2, 3, 4 deg, Mach 0.04): choose one with "
              "--alpha\n");
    EXPECT_EQ(refusal(import_kestrel(three, {"--alpha", "5deg"})),
              "phugoid: error: kestrel-alpha.stab:11: --alpha 5deg: no block at that angle of attack (AoA 2, 3, 4 deg)\n");
    EXPECT_EQ(refusal(import_kestrel(three, {"--alpha", "3deg", "--mach", "0.3"})),
              "phugoid: error: kestrel-alpha.stab:11: --alpha 3deg: no block at that angle of attack and Mach 0.3 (AoA "
              "2, 3, 4 deg)\n");
    // At CL near 0 the polar is the chord of the neighbouring blocks.
    const std::string flat = variant("kestrel-alpha.stab", "flat.stab", [](std::string t) {
        return replaced(t, "CL        0.6231000", "CL        0.0300000");
    });
    const Result chord = import_kestrel(flat, {"--alpha", "3deg"});
    ASSERT_EQ(chord.code, 0) << chord.err;
    const double k = (0.0340640 - 0.0269082) / (0.7227583 * 0.7227583 - 0.5234417 * 0.5234417);
    EXPECT_EQ(values_of(chord.out).at("aircraft.k"), k);
    EXPECT_EQ(values_of(chord.out).at("aircraft.CD0"), 0.0302 - k * 0.03 * 0.03);
    EXPECT_NE(chord.err.find("the chord of the blocks at AoA 2 and 4 deg is used"), std::string::npos) << chord.err;
    const std::string lone = variant("kestrel.stab", "lone.stab", [](std::string t) {
        return replaced(t, "CL        0.6231000", "CL        0.0300000");
    });
    EXPECT_EQ(refusal(import_kestrel(lone)),
              "phugoid: error: lone.stab:45: k: cannot fit the drag polar at CL ≈ 0: give --set aircraft.k=… and "
              "aircraft.CD0=…\n");
}

TEST(ImportVspaero, CorruptedFilesAreRefusedWithTheirLine) {
    const std::string nan_text = replaced(slurp(example("kestrel.stab")), "CMm       0.0012000   -0.6199976",
                                          "CMm       0.0012000          nan");
    const std::string nan = refusal(import_kestrel(write_scratch("nan.stab", nan_text)));
    EXPECT_EQ(nan, "phugoid: error: nan.stab:48:30: CMm[Alpha]: not a number (\"nan\")\n");
    const Result lateral = import_kestrel(variant("kestrel.stab", "lat.stab", [](std::string t) {
        return replaced(t, "CMl       0.0000000    0.0000000   -0.0809990", "CMl       0.0000000    0.0000000   *********");
    }));
    EXPECT_EQ(lateral.code, 0) << lateral.err;
    EXPECT_NE(lateral.err.find("lat.stab:47: CMl[Beta] = ********* could not be printed by VSPAERO (not used)"),
              std::string::npos)
        << lateral.err;
    const std::string text = slurp(example("kestrel.stab"));
    EXPECT_EQ(refusal(import_kestrel(write_scratch("cut.stab", first_lines(text, 30)))),
              "phugoid: error: cut.stab: no derivative table (\"Coef Total Alpha …\") in the block at line 1\n");
    EXPECT_EQ(refusal(import_kestrel(write_scratch("cut2.stab", first_lines(text, 46)))),
              "phugoid: error: cut2.stab:46: end of file before the CMm row of the derivative table (the file seems "
              "truncated)\n");
    EXPECT_EQ(refusal(import_kestrel(write_scratch("row.stab", replaced(text, "0.0060000    0.4099971", "0.0060000")))),
              "phugoid: error: row.stab:44: CL: 8 values for the 9 columns of the table at line 34\n");
    EXPECT_EQ(refusal(import_kestrel(write_scratch("avl.stab", slurp(example("pelican.st"))))),
              "phugoid: error: avl.stab:1: not a VSPAERO stability file (no block starting with a line of '*')\n");
    EXPECT_EQ(refusal(run({"import", "vspaero", example("kestrel.stab"), "--length-unit", "m", "--run", "x.run"})),
              "phugoid: error: --run: only for phugoid import avl\n");
    EXPECT_EQ(refusal(run({"import", "avl", example("pelican.st"), "--alpha", "3deg"})),
              "phugoid: error: --alpha: only for phugoid import vspaero (an AVL .st holds one run)\n");
    EXPECT_EQ(refusal(run({"import", "vspero", example("pelican.st")})),
              "phugoid: error: phugoid import: expected the source's program, avl, vspaero or datcom, got \"vspero\"; "
              "did you mean \"vspaero\"?\n");
}

Result import_wren(const std::string& file, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"import", "datcom", file, "--set", "aircraft.mass=1100 kg", "--set",
                                  "aircraft.pitch_inertia=1800 kg m^2", "--set", "aircraft.engine=piston"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
}

// spec §5.2: wren-for006.dat at --alpha 2deg, each value to the last bit.
TEST(ImportDatcom, WrenGivesTheSpecValues) {
    const Result r = import_wren(example("wren-for006.dat"), {"--alpha", "2deg"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto v = values_of(r.out);
    EXPECT_EQ(v.at("aircraft.CL_alpha"), 4.912);
    EXPECT_EQ(v.at("aircraft.CL0"), 0.2625388542840771);
    EXPECT_EQ(v.at("aircraft.k"), 0.03714058047350865);
    EXPECT_EQ(v.at("aircraft.CD0"), 0.02800434882433181);
    EXPECT_EQ(v.at("aircraft.Cm_alpha"), -0.6031);
    EXPECT_EQ(v.at("aircraft.Cm0"), 0.04105216143755561);
    EXPECT_EQ(v.at("aircraft.Cm_q"), -16.1);
    EXPECT_EQ(v.at("aircraft.CL_q"), 7.43);
    EXPECT_EQ(v.at("aircraft.Cm_alpha_dot"), -7.15);
    EXPECT_EQ(v.at("aircraft.CL_alpha_dot"), 2.86);
    EXPECT_EQ(v.at("aircraft.CL_delta"), 0.29793805346802804);
    EXPECT_EQ(v.at("aircraft.Cm_delta"), -0.7511476694165092);
    EXPECT_EQ(v.at("condition.altitude"), 914.4);
    EXPECT_EQ(v.at("condition.speed"), 50.480976);
    EXPECT_EQ(v.at("aircraft.wing_area"), 14.8644864);
    EXPECT_EQ(v.at("aircraft.chord"), 1.524);
    EXPECT_NE(r.out.find("  atmosphere: isa"), std::string::npos);
    EXPECT_NE(r.out.find("name: \"WREN TRAINER, CRUISE\"\n"), std::string::npos);
    EXPECT_NE(r.out.find("  # CL_M: not provided by DATCOM (one Mach number per page)\n"), std::string::npos);
    const Result strict = run({"--strict", "analyze", write_scratch("wren.yaml", r.out), "--format", "csv"});
    EXPECT_EQ(strict.code, 0) << strict.err;
    EXPECT_EQ(strict.err, "");
    // The row at 0 deg is a table end: the polar is the chord of it and its neighbour.
    const auto v0 = values_of(import_wren(example("wren-for006.dat"), {"--alpha", "0"}).out);
    EXPECT_EQ(v0.at("aircraft.k"), (0.035 - 0.031) / (0.434 * 0.434 - 0.262 * 0.262));
    EXPECT_EQ(v0.at("aircraft.Cm_alpha_dot"), -7.02);
    EXPECT_EQ(refusal(run({"import", "datcom", example("wren-for006.dat"), "--alpha", "2deg"})),
              "phugoid: error: wren-for006.dat: the case needs aircraft.mass, aircraft.pitch_inertia, aircraft.engine, "
              "which DATCOM does not provide: give them with --set KEY=VALUE (or --partial)\n");
}

// A per-degree output (DERIV DEG): every derivative but the rates' is converted, the angles stay degrees.
TEST(ImportDatcom, PerDegreeOutputIsConverted) {
    std::string t = slurp(example("wren-for006.dat"));
    for (int i = 0; i < 2; ++i) t = replaced(t, " DERIV RAD", " DERIV DEG");
    t = replaced(t, "DERIVATIVE (PER RADIAN)", "DERIVATIVE (PER DEGREE)");
    t = replaced(t, "DYNAMIC DERIVATIVES (PER RADIAN)", "DYNAMIC DERIVATIVES (PER DEGREE)");
    t = replaced(t, "4.912E+00   -6.031E-01", "8.573E-02   -1.053E-02");
    const Result r = import_wren(write_scratch("deg.dat", t), {"--alpha", "2deg"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto v = values_of(r.out);
    EXPECT_EQ(v.at("aircraft.CL_alpha"), 180.0 / std::numbers::pi * 8.573e-2);
    EXPECT_EQ(v.at("aircraft.Cm_alpha"), 180.0 / std::numbers::pi * -1.053e-2);
    EXPECT_EQ(v.at("aircraft.Cm_q"), -1.61e1 * (180.0 / std::numbers::pi));
    // The page says one unit, the card the other: refused.
    const std::string mixed = replaced(slurp(example("wren-for006.dat")), " DERIV RAD", " DERIV DEG");
    EXPECT_EQ(refusal(import_wren(write_scratch("mixed.dat", mixed), {"--alpha", "2deg"})),
              "phugoid: error: mixed.dat: derivative unit: the page at line 43 says PER RADIAN, the DERIV card says DEG\n");
}

TEST(ImportDatcom, WithoutDampOrControlPages) {
    const std::string t = slurp(example("wren-for006.dat"));
    // No DAMP card: no dynamic page; the pitch keys are comments, the case has the CG model only.
    std::vector<std::string> l = lines_of(t);
    l.erase(l.begin() + 51, l.begin() + 70);  // lines 52-70: the dynamic page
    const Result r = run({"import", "datcom", write_scratch("nodamp.dat", join_lines(l)), "--alpha", "2deg", "--set",
                          "aircraft.mass=1100 kg", "--set", "aircraft.engine=piston"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("  # Cm_q: not written: no pitch-damping derivative"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  # chord: not written"), std::string::npos);
    EXPECT_NE(r.err.find("the case has the CG model only"), std::string::npos) << r.err;
    const auto row = analyze_row(write_scratch("nodamp.yaml", r.out));
    EXPECT_TRUE(!row.contains("natural_frequency_full_rad_s") || row.at("natural_frequency_full_rad_s").empty());
    ASSERT_TRUE(row.contains("natural_frequency_rad_s"));
    EXPECT_NE(row.at("natural_frequency_rad_s"), "");
    // No control page: no elevator.
    std::vector<std::string> m = lines_of(t);
    m.erase(m.begin() + 70, m.begin() + 87);  // lines 71-87: the control page
    const Result noelev = import_wren(write_scratch("noelev.dat", join_lines(m)), {"--alpha", "2deg"});
    ASSERT_EQ(noelev.code, 0) << noelev.err;
    EXPECT_NE(noelev.out.find("  # Cm_delta: not provided by DATCOM (no tail control-device page)"), std::string::npos);
}

// spec §5.1 rule 7: the configuration with the most components (a partial one of the PART card is
// never used), and a tie or several flight conditions chosen by the options.
TEST(ImportDatcom, TheConfigurationAndFlightCondition) {
    const std::string t = slurp(example("wren-for006.dat"));
    std::vector<std::string> l = lines_of(t);
    // A partial configuration's static page (the PART card), printed before the whole one.
    std::vector<std::string> part(l.begin() + 32, l.begin() + 51);
    part[2] = replaced(part[2], "WING-BODY-HORIZONTAL TAIL CONFIGURATION", "WING-BODY CONFIGURATION");
    part[14] = replaced(part[14], "4.912E+00", "9.999E+00");
    std::vector<std::string> with_part(l.begin(), l.begin() + 32);
    with_part.insert(with_part.end(), part.begin(), part.end());
    with_part.insert(with_part.end(), l.begin() + 32, l.end());
    const Result r = import_wren(write_scratch("part.dat", join_lines(with_part)), {"--alpha", "2deg"});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(values_of(r.out).at("aircraft.CL_alpha"), 4.912);
    // (the partial configuration has no dynamic page: the CG model only, so no pitch_inertia)
    const Result body = run({"import", "datcom", write_scratch("part.dat", join_lines(with_part)), "--alpha", "2deg",
                             "--configuration", "WING-BODY CONFIGURATION", "--set", "aircraft.mass=1100 kg", "--set",
                             "aircraft.engine=piston"});
    ASSERT_EQ(body.code, 0) << body.err;
    EXPECT_EQ(values_of(body.out).at("aircraft.CL_alpha"), 9.999);
    // Two flight conditions of the whole configuration: --mach chooses.
    std::vector<std::string> second(l.begin() + 32, l.begin() + 51);
    second[9] = replaced(second[9], "  .150    3000.00", "  .200    3000.00");
    std::vector<std::string> two(l.begin(), l.begin() + 51);
    two.insert(two.end(), second.begin(), second.end());
    two.insert(two.end(), l.begin() + 51, l.end());
    const std::string path = write_scratch("two.dat", join_lines(two));
    EXPECT_EQ(refusal(import_wren(path, {"--alpha", "2deg"})),
              "phugoid: error: two.dat: 2 static pages of WING-BODY-HORIZONTAL TAIL CONFIGURATION (Mach .150, altitude "
              "3000.00 ft, WREN TRAINER, CRUISE; Mach .200, altitude 3000.00 ft, WREN TRAINER, CRUISE): choose one with "
              "--mach, --altitude or --case\n");
    const Result chosen = import_wren(path, {"--alpha", "2deg", "--mach", "0.15"});
    ASSERT_EQ(chosen.code, 0) << chosen.err;
    EXPECT_EQ(without_comments(chosen.out), without_comments(import_wren(example("wren-for006.dat"), {"--alpha", "2deg"}).out));
}

TEST(ImportDatcom, CorruptedFilesAreRefusedWithTheirLine) {
    const std::string t = slurp(example("wren-for006.dat"));
    EXPECT_EQ(refusal(import_wren(example("wren-for006.dat"))),
              "phugoid: error: wren-for006.dat:44: 5 angles of attack (0, 2, 4, 6, 8 deg): choose one with --alpha\n");
    EXPECT_EQ(refusal(import_wren(example("wren-for006.dat"), {"--alpha", "5deg"})),
              "phugoid: error: wren-for006.dat:44: --alpha 5deg: no row at that angle of attack (ALPHA 0, 2, 4, 6, 8 deg)\n");
    EXPECT_EQ(refusal(import_wren(write_scratch("cut.dat", first_lines(t, 48)), {"--alpha", "2deg"})),
              "phugoid: error: cut.dat:48: end of file inside the static table (no \"END OF JOB.\"): the file seems "
              "truncated\n");
    const Result no_end = import_wren(write_scratch("noend.dat", first_lines(t, 87)), {"--alpha", "2deg"});
    EXPECT_EQ(no_end.code, 0) << no_end.err;
    EXPECT_NE(no_end.err.find("noend.dat: no \"END OF JOB.\" at the end"), std::string::npos) << no_end.err;
    EXPECT_EQ(refusal(import_wren(write_scratch("na.dat", replaced(t, "4.912E+00   -6.031E-01", "      NA     -6.031E-01")),
                                  {"--alpha", "2deg"})),
              "phugoid: error: na.dat:47:72: CLA: CLA at ALPHA = 2.0: NA (DATCOM gives no value; the case needs it)\n");
    EXPECT_EQ(refusal(import_wren(write_scratch("fields.dat", replaced(t, "     .435     .020     .046", "")),
                                  {"--alpha", "2deg"})),
              "phugoid: error: fields.dat:47: expected 12, 10 or 9 fields in a row of the static table (ALPHA CD CL CM CN "
              "CA XCP CLA CMA ...), got 7\n");
    EXPECT_EQ(refusal(import_wren(write_scratch("fc.dat", replaced(t, "  .150    3000.00     165.62", "  .150    3000.00")),
                                  {"--alpha", "2deg"})),
              "phugoid: error: fc.dat:42: expected the 11 numbers of the flight conditions (MACH ... VERT), got 10 fields\n");
    EXPECT_EQ(refusal(import_wren(write_scratch("missile.dat", replaced(t, "USAF STABILITY AND CONTROL  DIGITAL DATCOM", "MISSILE DATCOM")))),
              "phugoid: error: missile.dat:2: Missile DATCOM output (a different program): phugoid reads Digital DATCOM's\n");
    EXPECT_EQ(refusal(import_wren(example("kestrel.stab"))),
              "phugoid: error: kestrel.stab: no \"CHARACTERISTICS AT ANGLE OF ATTACK\" page: is this Digital DATCOM output?\n");
}

// The readers' grammar, on strings.
TEST(ImportText, NumbersAndUnits) {
    using namespace io::import;
    EXPECT_EQ(parse_number("+1.000"), 1.0);
    EXPECT_EQ(parse_number("1.5D-03"), 1.5e-3);
    EXPECT_EQ(parse_number("-.47"), -0.47);
    EXPECT_EQ(parse_number(".5"), 0.5);
    EXPECT_FALSE(parse_number("nan"));
    EXPECT_FALSE(parse_number("inf"));
    EXPECT_FALSE(parse_number("1.2O"));
    EXPECT_FALSE(parse_number("*******"));
    EXPECT_TRUE(is_overflow("*******"));
    EXPECT_TRUE(is_not_a_number("-nan"));
    EXPECT_EQ(*unit_factor("kg-m^2", std::nullopt, std::nullopt).factor, 1.0);
    EXPECT_REL(*unit_factor("slug/ft^3", std::nullopt, std::nullopt).factor, 14.59390293720636 / std::pow(0.3048, 3), 1e-15);
    EXPECT_REL(*unit_factor("Munit/Lunit^3", 0.0254, 0.001).factor, 0.001 / std::pow(0.0254, 3), 1e-15);
    EXPECT_EQ(unit_factor("Lunit", std::nullopt, std::nullopt).needs, "Lunit");
    EXPECT_EQ(unit_factor("furlong/s", 1.0, 1.0).unknown, "furlong");
    EXPECT_EQ(length_unit("0.0254 m"), 0.0254);
    EXPECT_EQ(length_unit("ft"), 0.3048);
    EXPECT_EQ(mass_unit("slug"), 14.59390293720636);
    EXPECT_FALSE(length_unit("furlong"));
    const SourceLines l = split_lines("x", "a\r\nb\rc\td");
    ASSERT_EQ(l.lines.size(), 3u);
    EXPECT_EQ(l.lines[2], "c d");
    EXPECT_FALSE(l.complete_last);
}

// spec §2.7: the ISA altitude of a density, to 1e-12, and the spec's two values.
TEST(ImportText, IsaAltitudeOfDensity) {
    using io::import::isa_altitude_of_density;
    EXPECT_EQ(isa_altitude_of_density(1.2), 214.25858900001822);
    EXPECT_EQ(isa_altitude_of_density(1.225), 0.00015411353178233886);
    for (const double rho : {1.9, 1.0, 0.3, 0.01, 1e-5}) {
        const auto h = isa_altitude_of_density(rho);
        ASSERT_TRUE(h) << rho;
        EXPECT_REL(isa(*h).density_kg_m3, rho, 1e-12);
    }
    EXPECT_FALSE(isa_altitude_of_density(2.1));
    EXPECT_FALSE(isa_altitude_of_density(1e-7));
}

// spec §6.5: an inviscid polar (CD0 = 0) is a case; CD0 < 0 is not; the speed of least thrust is then absent.
TEST(ImportCaseChecks, ZeroCd0IsAcceptedAndNegativeRefused) {
    const std::string mirage = slurp(config("mirage-iii.yaml"));
    ASSERT_NE(mirage.find("CD0: 0.015"), std::string::npos);
    const Result zero = run({"analyze", write_scratch("inviscid.yaml", replaced(mirage, "CD0: 0.015", "CD0: 0")),
                             "--format", "json"});
    EXPECT_EQ(zero.code, 0) << zero.err;
    EXPECT_NE(zero.out.find("\"best_E_prime_speed_mps\": null"), std::string::npos) << zero.out.substr(0, 2000);
    const Result negative =
        run({"analyze", write_scratch("negative.yaml", replaced(mirage, "CD0: 0.015", "CD0: -0.01"))});
    EXPECT_EQ(negative.code, 2);
    EXPECT_NE(negative.err.find("aircraft.CD0: "), std::string::npos) << negative.err;
    EXPECT_NE(negative.err.find("must be >= 0"), std::string::npos) << negative.err;
}

}  // namespace
}  // namespace phugoid::test
