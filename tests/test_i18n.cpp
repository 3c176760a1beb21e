// --lang and the environment choose the report's language (io/i18n.hpp); only labels change: the
// numbers, the CSV and the JSON are the same bytes in English and in Portuguese.
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/i18n.hpp"
#include "io/input_error.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;
using phugoid::io::Language;
using phugoid::io::language_from;
using phugoid::io::parse_language;

// Sets the locale variables for the scope (nullptr unsets one), then puts back what was there.
class Environment {
public:
    Environment(const char* language, const char* lc_all, const char* lc_messages, const char* lang) {
        const char* values[] = {language, lc_all, lc_messages, lang};
        for (std::size_t i = 0; i < 4; ++i) {
            if (const char* old = std::getenv(names[i])) saved[i] = old;
            if (values[i]) setenv(names[i], values[i], 1);
            else unsetenv(names[i]);
        }
    }
    ~Environment() {
        for (std::size_t i = 0; i < 4; ++i) {
            if (saved[i]) setenv(names[i], saved[i]->c_str(), 1);
            else unsetenv(names[i]);
        }
    }
    Environment(const Environment&) = delete;
    Environment& operator=(const Environment&) = delete;

private:
    static constexpr const char* names[4] = {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"};
    std::optional<std::string> saved[4];
};

Result table(std::vector<std::string> args) { return run(std::move(args), true); }

// The words of `text` that read whole as numbers (3, -0.00350827, 84.1642, 1.98223e-05), in order;
// brackets and punctuation around a word are dropped, and symbols such as s1 or A2 are not numbers.
std::vector<double> numbers(const std::string& text) {
    std::vector<double> out;
    std::istringstream in(text);
    for (std::string w; in >> w;) {
        while (!w.empty() && std::string_view("(),;:").find(w.back()) != std::string_view::npos) w.pop_back();
        while (!w.empty() && std::string_view("(").find(w.front()) != std::string_view::npos) w.erase(0, 1);
        double x = 0.0;
        const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
        if (!w.empty() && ec == std::errc() && end == w.data() + w.size()) out.push_back(x);
    }
    return out;
}

// The UTF-8 code points of s (what a terminal shows, for these texts).
std::size_t width(std::string_view s) {
    std::size_t n = 0;
    for (char c : s) n += (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
    return n;
}

// The entries of a PO file (msgid, msgstr), without the header; C escapes undone.
std::vector<std::pair<std::string, std::string>> po_entries(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::pair<std::string, std::string>> out;
    std::string* field = nullptr;
    const auto text = [](const std::string& quoted) {
        std::string t;
        for (std::size_t i = quoted.find('"') + 1; i + 1 < quoted.size(); ++i) {
            if (quoted[i] == '\\' && i + 2 < quoted.size()) t += quoted[++i] == 'n' ? '\n' : quoted[i];
            else t += quoted[i];
        }
        return t;
    };
    for (std::string line; std::getline(in, line);) {
        if (line.starts_with("msgid ")) field = &out.emplace_back().first;
        else if (line.starts_with("msgstr ")) field = &out.back().second;
        else if (!line.starts_with("\"")) field = nullptr;
        if (field) *field += text(line);
    }
    if (!out.empty() && out.front().first.empty()) out.erase(out.begin());
    return out;
}

std::size_t count(std::string_view s, std::string_view what) {
    std::size_t n = 0;
    for (std::size_t i = s.find(what); i != std::string_view::npos; i = s.find(what, i + what.size())) ++n;
    return n;
}

TEST(Language, ParsesEnPtAndPtBrOnly) {
    EXPECT_EQ(parse_language("en"), Language::en);
    EXPECT_EQ(parse_language("pt"), Language::pt);
    EXPECT_EQ(parse_language("pt_BR"), Language::pt);
    EXPECT_EQ(parse_language("xx"), std::nullopt);
    EXPECT_EQ(parse_language("PT"), std::nullopt);  // --lang PT is pt: its validator has made it so
    EXPECT_EQ(parse_language(""), std::nullopt);
}

TEST(Language, TheFirstSetVariableDecidesInGnuOrder) {
    EXPECT_EQ(language_from(nullptr, nullptr, nullptr, nullptr), Language::en);
    EXPECT_EQ(language_from(nullptr, nullptr, nullptr, "pt_BR.UTF-8"), Language::pt);
    EXPECT_EQ(language_from(nullptr, nullptr, nullptr, "C"), Language::en);
    EXPECT_EQ(language_from(nullptr, nullptr, "pt_PT.UTF-8", "en_US.UTF-8"), Language::pt);
    EXPECT_EQ(language_from(nullptr, "en_US.UTF-8", "pt_BR.UTF-8", "pt_BR.UTF-8"), Language::en);
    EXPECT_EQ(language_from("pt_BR:en", nullptr, nullptr, "C"), Language::pt);  // with no pt_BR locale generated
    EXPECT_EQ(language_from("en", nullptr, nullptr, "pt_BR.UTF-8"), Language::en);
    EXPECT_EQ(language_from("", "", nullptr, "pt_BR.UTF-8"), Language::pt);  // empty counts as unset
}

TEST(Portuguese, AnalyzeReportUsesTheNotesWordsAndTheSameNumbers) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const Result en = table({"analyze", config("mirage-iii.yaml")});
    const Result pt = table({"analyze", config("mirage-iii.yaml"), "--lang", "pt"});
    ASSERT_EQ(pt.code, 0) << pt.err;
    EXPECT_TRUE(pt.err.empty()) << pt.err;
    for (const char* words : {"Equilíbrio em voo horizontal", "ângulo de ataque α_e", "tração F_e", "Raízes (estáveis)",
                              "raiz aperiódica s1", "período T = 2π/b", "fator de amortecimento ζ",
                              "tempo para reduzir à metade", "coeficiente de sustentação C_L", "Resposta livre 1"})
        EXPECT_NE(pt.out.find(words), std::string::npos) << words << "\n" << pt.out;
    EXPECT_EQ(pt.out.find("Roots"), std::string::npos) << pt.out;
    // The notes' Mirage III: T = 2π/0.07465 = 84.16 s, the same number in both languages.
    EXPECT_NE(pt.out.find("período T = 2π/b                                                   84.1642  s"),
              std::string::npos)
        << pt.out;
    EXPECT_NE(en.out.find("84.1642"), std::string::npos);
    const std::vector<double> en_numbers = numbers(en.out), pt_numbers = numbers(pt.out);
    EXPECT_GT(en_numbers.size(), 150u);
    EXPECT_EQ(pt_numbers, en_numbers);
}

TEST(Portuguese, CsvAndJsonAreTheSameBytesInEveryLanguage) {
    for (const char* file : {"mirage-iii.yaml", "navion.yaml", "boeing-747-etkin.yaml"}) {
        for (const char* format : {"csv", "json"}) {
            const Environment clean(nullptr, nullptr, nullptr, "C");
            const Result en = run({"analyze", config(file), "--format", format, "--lang", "en"});
            const Result pt = run({"analyze", config(file), "--format", format, "--lang", "pt"});
            ASSERT_EQ(en.code, 0) << en.err;
            EXPECT_EQ(pt.out, en.out) << file << " " << format;
            const Environment brazil(nullptr, nullptr, nullptr, "pt_BR.UTF-8");
            EXPECT_EQ(run({"analyze", config(file), "--format", format}).out, en.out) << file << " " << format;
        }
    }
}

TEST(Portuguese, LangPtBrInTheEnvironmentAndLangEnOverridesIt) {
    std::string english;
    {
        const Environment clean(nullptr, nullptr, nullptr, nullptr);
        english = table({"analyze", config("mirage-iii.yaml")}).out;
        EXPECT_NE(english.find("Roots (stable)"), std::string::npos) << english;
    }
    const Environment brazil(nullptr, nullptr, nullptr, "pt_BR.UTF-8");
    const Result pt = table({"analyze", config("mirage-iii.yaml")});
    EXPECT_NE(pt.out.find("Raízes (estáveis)"), std::string::npos) << pt.out;
    EXPECT_EQ(table({"analyze", config("mirage-iii.yaml"), "--lang", "en"}).out, english);
    EXPECT_EQ(table({"--lang", "en", "analyze", config("mirage-iii.yaml")}).out, english);
}

TEST(Portuguese, LanguageVariableWorksWithACLocale) {
    const Environment language("pt_BR", nullptr, nullptr, "C");
    EXPECT_NE(table({"analyze", config("mirage-iii.yaml")}).out.find("Raízes (estáveis)"), std::string::npos);
}

// Guards against the Portuguese of one run leaking into the next (LANGUAGE is restored).
TEST(Portuguese, ARunInPortugueseLeavesTheNextInEnglish) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const std::string before = table({"analyze", config("mirage-iii.yaml")}).out;
    EXPECT_NE(table({"analyze", config("mirage-iii.yaml"), "--lang", "pt"}).out.find("Raízes"), std::string::npos);
    EXPECT_EQ(std::getenv("LANGUAGE"), nullptr);
    EXPECT_EQ(table({"analyze", config("mirage-iii.yaml")}).out, before);
    EXPECT_EQ(phugoid::io::current_language(), Language::en);
}

// Guards against the C library's Portuguese in an error message, with '?' for its accents
// ("Arquivo ou diret?rio inexistente"), under LANG=pt_BR.UTF-8 where no pt_BR locale is generated:
// error messages stay English, and UTF-8, whatever the language of the report.
TEST(Portuguese, SystemErrorsStayEnglishUtf8WithoutAPortugueseLocale) {
    const Environment portuguese(nullptr, nullptr, nullptr, "pt_BR.UTF-8");
    ASSERT_NE(table({"analyze", config("mirage-iii.yaml")}).out.find("Raízes (estáveis)"), std::string::npos)
        << "the report is not in Portuguese here, so this test would prove nothing";
    const std::filesystem::path dir = empty_test_scratch_dir();
    const std::string missing = (dir / "does-not-exist.yaml").string();
    const Result read = run({"analyze", missing});
    EXPECT_EQ(read.code, 1);
    EXPECT_EQ(read.err, "phugoid: error: cannot read " + missing + ": No such file or directory\n");
    EXPECT_EQ(phugoid::io::first_invalid_utf8(read.err), std::nullopt) << read.err;
    const std::string unwritable = (dir / "no-such-directory" / "o.csv").string();
    const Result write = run({"analyze", config("mirage-iii.yaml"), "--output", unwritable});
    EXPECT_EQ(write.code, 1);
    EXPECT_EQ(write.err, "phugoid: error: cannot write " + unwritable + ": No such file or directory\n");
    EXPECT_EQ(phugoid::io::system_error_text(ENOSPC), "No space left on device");
}

TEST(Portuguese, UnknownLanguageIsABadCommandLine) {
    const Result r = run({"analyze", config("mirage-iii.yaml"), "--lang", "xx"});
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("--lang: expected en, pt or pt_BR, got \"xx\""), std::string::npos) << r.err;
}

TEST(Portuguese, FullModelAndStabilityAxisReports) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const Result full = table({"analyze", config("navion.yaml"), "--lang", "pt"});
    ASSERT_EQ(full.code, 0) << full.err;
    for (const char* words : {"Equilíbrio do modelo completo", "profundor δ_e", "margem estática", "Modos",
                              "período curto", "fugoide", "modelo do CG (notas)", "Nível 1", "Modelo linear completo"})
        EXPECT_NE(full.out.find(words), std::string::npos) << words << "\n" << full.out;
    const Result etkin = table({"analyze", config("boeing-747-etkin.yaml"), "--lang", "pt"});
    for (const char* words :
         {"Derivadas dimensionais", "Modelo em eixos de estabilidade", "Equação característica  s⁴"})
        EXPECT_NE(etkin.out.find(words), std::string::npos) << words << "\n" << etkin.out;
    EXPECT_EQ(numbers(full.out), numbers(table({"analyze", config("navion.yaml")}).out));
}

// Each of `words` in `text`, and none of `english`.
void expect_words(const std::string& text, const std::vector<const char*>& words,
                  const std::vector<const char*>& english) {
    for (const char* w : words) EXPECT_NE(text.find(w), std::string::npos) << w << "\n" << text;
    for (const char* w : english) EXPECT_EQ(text.find(w), std::string::npos) << w << "\n" << text;
}

TEST(Portuguese, ResponseTablesUseTheNotesWordsAndTheSameNumbers) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const std::vector<std::string> args{"response", config("mirage-iii.yaml"), "--nonlinear"};
    const Result en = table(args);
    std::vector<std::string> pt_args = args;
    pt_args.insert(pt_args.end(), {"--lang", "pt"});
    const Result pt = table(pt_args);
    ASSERT_EQ(pt.code, 0) << pt.err;
    EXPECT_TRUE(pt.out.starts_with("phugoid, resposta: Mirage III"));
    expect_words(pt.out,
                 {"perturbação 1: ΔV = ", "Grade de tempo: 0 a ", "amostras (horizonte padrão: ", "Excursões máximas",
                  "máx |não linear − linear|", "do pico", "ΔH [m] não linear", "não linear: as equações (1) das notas",
                  "Modo aperiódico e^(s1 t)", "a tabela da Aplicação 1 das notas", "Envoltória da fugoide",
                  "Resposta no tempo (", "com a parcela de cada modo"},
                 {"response", "perturbation", "Time grid", "samples", "default", "Peak", "nonlinear", "Aperiodic",
                  "Phugoid", "History", "share"});
    // The notes' Mirage III: s1 = −3.508e-3, a = −8.773e-3 1/s, T = 2π/0.07465 = 84.16 s, in both languages.
    for (const std::string* out : {&pt.out, &en.out}) {
        EXPECT_NE(out->find("s1 = -0.00350827 1/s"), std::string::npos) << *out;
        EXPECT_NE(out->find("a = -0.00877322 1/s, T = 84.1642 s"), std::string::npos) << *out;
    }
    const std::vector<double> en_numbers = numbers(en.out);
    EXPECT_GT(en_numbers.size(), 200u);
    EXPECT_EQ(numbers(pt.out), en_numbers);
}

TEST(Portuguese, StepTablesUseTheNotesWordsAndTheSameNumbers) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    for (const char* step : {"--dthrust", "--dalpha"}) {
        const std::vector<std::string> args{"step", config("mirage-iii.yaml"), step, step[3] == 't' ? "0.1" : "0.5 deg",
                                            "--nonlinear"};
        const Result en = table(args);
        std::vector<std::string> pt_args = args;
        pt_args.insert(pt_args.end(), {"--lang", "pt"});
        const Result pt = table(pt_args);
        ASSERT_EQ(pt.code, 0) << pt.err;
        EXPECT_TRUE(pt.out.starts_with("phugoid, degrau: Mirage III: Δα = ")) << pt.out;
        expect_words(pt.out,
                     {"a partir do equilíbrio\n", "Novo equilíbrio X_ss = −A⁻¹ B U", "início", "regime permanente",
                      "variação", "pico", "sobressinal", "dentro de 5 % após [s]", "Tempo até ficar dentro de 5 %",
                      "Não linear: as equações (1) das notas em α_e + Δα e tração × (1 + ΔF/F_e)", "X_ss linear",
                      "reequilíbrio não linear", "linear − reequilíbrio", "iterações", "Resposta no tempo ("},
                     {"step:", "from trim", "equilibrium", "start", "steady", "overshoot", "within", "peak", "re-trim",
                      "thrust", "History", "samples"});
        const std::vector<double> en_numbers = numbers(en.out);
        EXPECT_GT(en_numbers.size(), 150u);
        EXPECT_EQ(numbers(pt.out), en_numbers) << step;
    }
}

TEST(Portuguese, FullModelResponseAndStepAndASingularStep) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const std::vector<std::vector<std::string>> runs{
        {"response", config("navion.yaml"), "--model", "full", "--nonlinear"},
        {"step", config("navion.yaml"), "--model", "full", "--delevator", "1 deg", "--nonlinear"},
        {"step", config("mirage-iii-constant-density.yaml"), "--dthrust", "0.1", "--nonlinear"}};
    const std::vector<std::vector<const char*>> words{
        {"phugoid, resposta: ", "modelo completo (5 estados), perturbação 1", "Fugoide ", "raiz do modo de altitude",
         "as equações não lineares do modelo completo", "Resposta no tempo ("},
        {"phugoid, degrau: ", "modelo completo (5 estados): Δδ_e = 1 deg", "Novo equilíbrio",
         "como no degrau do modelo do CG", "as equações do modelo completo em δ_e + Δδ_e e tração",
         "resolvidas para V, H e α"},
        {"Sem novo equilíbrio: A é singular (A3 = 0)", "taxa permanente [/s]",
         "Taxas permanentes: dH/dt = ", "fica em branco", "reequilíbrio: subida permanente com densidade constante",
         "dV/dt = 0 e dγ/dt = 0 resolvidas para V e γ", "iterações de Newton"}};
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const Result en = table(runs[i]);
        std::vector<std::string> pt_args = runs[i];
        pt_args.insert(pt_args.end(), {"--lang", "pt"});
        const Result pt = table(pt_args);
        ASSERT_EQ(pt.code, 0) << pt.err;
        expect_words(pt.out, words[i],
                     {"History", "full model", "nonlinear", "re-trim", "equilibrium", "Steady rate", "start"});
        EXPECT_EQ(numbers(pt.out), numbers(en.out)) << runs[i][0];
    }
}

TEST(Portuguese, ResponseAndStepCsvAndJsonAreTheSameBytesInEveryLanguage) {
    const std::vector<std::vector<std::string>> runs{
        {"response", config("mirage-iii.yaml"), "--nonlinear"},
        {"response", config("navion.yaml"), "--model", "full", "--nonlinear"},
        {"step", config("mirage-iii.yaml"), "--dthrust", "0.1", "--nonlinear"},
        {"step", config("mirage-iii-constant-density.yaml"), "--dthrust", "0.1", "--nonlinear"},
        {"step", config("navion.yaml"), "--model", "full", "--delevator", "1 deg", "--nonlinear"}};
    for (const auto& args : runs) {
        for (const char* format : {"csv", "json"}) {
            const Environment clean(nullptr, nullptr, nullptr, "C");
            std::vector<std::string> en_args = args, pt_args = args;
            en_args.insert(en_args.end(), {"--format", format, "--lang", "en"});
            pt_args.insert(pt_args.end(), {"--format", format, "--lang", "pt"});
            const Result en = run(en_args);
            ASSERT_EQ(en.code, 0) << en.err;
            EXPECT_GT(en.out.size(), 1000u);
            EXPECT_EQ(run(pt_args).out, en.out) << args[0] << " " << args[1] << " " << format;
        }
    }
}

TEST(Portuguese, PhugoidLocaledirNamesTheCatalogsDirectory) {
    namespace fs = std::filesystem;
    const std::optional<std::string> build = phugoid::io::catalog_directory();  // the build tree's, in a test
    ASSERT_TRUE(build);
    const fs::path dir = fs::temp_directory_path() / "phugoid-test-localedir";
    fs::remove_all(dir);
    fs::create_directories(dir / "pt_BR" / "LC_MESSAGES");
    setenv("PHUGOID_LOCALEDIR", dir.c_str(), 1);
    EXPECT_EQ(phugoid::io::catalog_directory(), build);  // no catalog there: the next place is tried
    fs::copy_file(fs::path(*build) / "pt_BR" / "LC_MESSAGES" / "phugoid.mo", dir / "pt_BR" / "LC_MESSAGES" / "phugoid.mo");
    EXPECT_EQ(phugoid::io::catalog_directory(), dir.string());
    unsetenv("PHUGOID_LOCALEDIR");
    fs::remove_all(dir);
}

// A translation keeps the fmt placeholders, the printf conversions, the line breaks and the indent of
// its English (the report's layout), and the compiled catalog gives it back through tr().
TEST(Portuguese, EveryTranslationKeepsPlaceholdersAndLayout) {
    const auto entries = po_entries(std::string(PHUGOID_SOURCE_DIR) + "/src/i18n/pt_BR.po");
    ASSERT_GT(entries.size(), 150u);
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const phugoid::io::LanguageScope portuguese(Language::pt);
    ASSERT_TRUE(portuguese.has_catalog());
    for (const auto& [en, pt] : entries) {
        EXPECT_FALSE(pt.empty()) << en;
        for (const char* mark : {"{}", "%s", "%.4g", "%.5g", "\n"})
            EXPECT_EQ(count(pt, mark), count(en, mark)) << mark << " in " << en << "\n" << pt;
        EXPECT_EQ(pt.find_first_not_of(' '), en.find_first_not_of(' ')) << en << "\n" << pt;
        EXPECT_EQ(std::string(phugoid::io::tr(en.c_str())), pt);
    }
}

// Accented labels pad by code points: the numbers of a section end in one column, as in English.
TEST(Portuguese, TablesStayAlignedWithAccentedLabels) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const std::string out = table({"analyze", config("mirage-iii.yaml"), "--lang", "pt"}).out;
    const std::size_t start = out.find("Atmosfera (ISA)\n");
    ASSERT_NE(start, std::string::npos) << out;
    std::istringstream in(out.substr(start));
    std::string line;
    std::getline(in, line);
    std::vector<std::size_t> ends;  // the column just after each row's number
    while (std::getline(in, line) && !line.empty()) {
        const std::size_t unit = line.find("  ", line.find_first_not_of(' ', line.find("  ", 2)));
        ends.push_back(width(std::string_view(line).substr(0, unit)));
    }
    ASSERT_EQ(ends.size(), 6u) << out;  // altitude, temperatura, pressão, densidade, gradiente, velocidade do som
    for (std::size_t e : ends) EXPECT_EQ(e, ends.front()) << out.substr(start, 600);
}

}  // namespace

namespace {

// identify's warnings in the report speak the report's language; on standard error and in JSON they
// stay English (like every other diagnostic of the tool).
TEST(Portuguese, IdentifyReportWarningsInPortuguese) {
    const Environment clean(nullptr, nullptr, nullptr, "C");
    const std::vector<std::string> args{"identify", config("lab-airplane-flight.yaml"), "--set", "flight_test.window=[0 s, 60 s]"};
    std::vector<std::string> pt_args = args;
    pt_args.insert(pt_args.end(), {"--lang", "pt"});
    const Result pt = table(pt_args);
    ASSERT_EQ(pt.code, 0) << pt.err;
    EXPECT_NE(pt.out.find("Aviso: few_cycles: só 2.2 ciclos na janela: zeta fica mal determinado"), std::string::npos) << pt.out;
    EXPECT_NE(pt.out.find("Aviso: channel_spread: os canais discordam (p = 0.00059)"), std::string::npos) << pt.out;
    EXPECT_EQ(pt.out.find("cycles in the window"), std::string::npos) << pt.out;
    EXPECT_NE(pt.err.find("warning: few_cycles: only 2.2 cycles in the window"), std::string::npos) << pt.err;
}

}  // namespace
