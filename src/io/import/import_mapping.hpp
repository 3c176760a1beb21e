// The pieces the three mappings share (import_case.cpp; import_avl_case.cpp, import_vspaero_case.cpp,
// import_datcom_case.cpp): the case being built, citations of a source's values, the units' angles.
// Internal to io/import.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/import/import_case.hpp"

namespace phugoid::io::import::mapping {

inline constexpr double pi = std::numbers::pi;
inline double per_rad(double per_deg) { return per_deg * 180.0 / pi; }
inline double rad(double deg) { return deg * pi / 180.0; }

// Half a unit of the last printed digit of a number token ("0.28000" -> 5e-6, "12.345" -> 5e-4,
// "2.8E-01" -> 5e-3).
inline double half_ulp(std::string_view token) {
    std::size_t e = token.find_first_of("eEdD");
    const std::string_view mantissa = token.substr(0, e);
    int exponent = 0;
    if (e != std::string_view::npos) {
        if (const auto x = parse_number(std::string("1E") + std::string(token.substr(e + 1))))
            exponent = static_cast<int>(std::lround(std::log10(*x)));
    }
    const std::size_t dot = mantissa.find('.');
    const int decimals = dot == std::string_view::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
    return 0.5 * std::pow(10.0, exponent - decimals);
}

struct Cite {
    const Sourced* s;
    std::string unit;  // printed after the token ("deg", "kg")
};

// "pelican.st:24 CLtot = 0.51239, :39 CLa = 5.209138, :16 Alpha = 3.20452 deg"
inline std::string cite_list(const std::vector<Cite>& cites) {
    std::string out;
    std::string file;
    for (const Cite& c : cites) {
        if (!out.empty()) out += ", ";
        out += c.s->file == file ? fmt::format(":{}", c.s->line) : fmt::format("{}:{}", c.s->file, c.s->line);
        file = c.s->file;
        out += fmt::format(" {} = {}", c.s->name, c.s->text);
        if (!c.unit.empty()) out += " " + c.unit;
    }
    return out;
}

// "pelican.run:26  mass = 5.20000 kg"
inline std::string cite(const Sourced& s, std::string_view unit = "") {
    return fmt::format("{}:{}  {} = {}{}{}", s.file, s.line, s.name, s.text, unit.empty() ? "" : " ", unit);
}
// "pelican.run:26 mass = 5.20000 kg" (a --set's record of the file's value)
inline std::string source_of(const Sourced& s, std::string_view unit = "") {
    return fmt::format("{}:{} {} = {}{}{}", s.file, s.line, s.name, s.text, unit.empty() ? "" : " ", unit);
}

class Builder {
public:
    explicit Builder(ImportedCase& c) : c_(c) {
        for (const std::string_view section : {"aircraft", "condition"})
            for (const std::string_view key : layout_keys(section))
                c_.entries.push_back({std::string(section), std::string(key), std::nullopt, "", "", false});
    }
    CaseEntry& at(std::string_view key) {
        for (CaseEntry& e : c_.entries)
            if (e.key == key) return e;
        throw std::logic_error("no such key");
    }
    void value(std::string_view key, std::string text, std::string comment, std::string source = "") {
        CaseEntry& e = at(key);
        e.value = std::move(text);
        e.comment = std::move(comment);
        e.source = std::move(source);
    }
    void absent(std::string_view key, std::string reason) {
        CaseEntry& e = at(key);
        e.value.reset();
        e.comment = std::move(reason);
    }
    void required(std::string_view key) {
        CaseEntry& e = at(key);
        e.value.reset();
        e.required = true;
        e.comment = fmt::format("REQUIRED, not provided by {}: give --set {}.{}=…", c_.format, e.section, key);
    }
    void warn(std::vector<std::string> keys, std::string text, bool in_file = true) {
        c_.warnings.push_back({std::move(keys), std::move(text), in_file});
    }

private:
    ImportedCase& c_;
};

struct RunValue {
    Sourced s;
    std::string unit;
    double si = 0.0;
};


// The atmosphere of a source that gives a density (AVL, VSPAERO): constant density unless --atmosphere
// isa asks for the ISA's gradient.
inline void atmosphere_of_density(Builder& b, const ImportOptions& o) {
    const bool isa_asked = o.atmosphere == "isa";
    b.value("atmosphere", isa_asked ? "isa" : "constant_density",
            isa_asked ? "--atmosphere isa: the ISA's density gradient added (it raises the phugoid's frequency)"
                      : "assumed (see warnings)");
}

// The elevator lift of the level-flight trim, C_Ldelta*delta_e, which a lift curve at another elevator
// setting leaves out: a warning beyond 2 % of the weight's C_L (the 2x2 linear trim of lift and moment).
inline void warn_elevator_lift(Builder& b, double CL0, double CLa, double CLd, double Cm0, double Cma, double Cmd, double CLw,
                        std::string_view curve) {
    const double det = CLa * Cmd - CLd * Cma;
    if (det == 0.0 || !std::isfinite(CLw)) return;
    const double delta = (-CLa * Cm0 - Cma * (CLw - CL0)) / det;
    if (std::abs(CLd * delta) > 0.02 * CLw)
        b.warn({}, fmt::format("the trim's elevator lift C_Ldelta*delta_e = {:.3g} is more than 2 % of the weight's C_L = "
                               "{:.4g}: the lift curve is {} (phugoid's is at the trim's elevator setting)",
                               CLd * delta, CLw, curve));
}

// "2, 3, 4": the distinct values in order, at most 20 of them shown (a file may hold a million blocks).
inline std::string angles_list(const std::vector<double>& degrees) {
    std::vector<std::string> t;
    for (const double a : degrees) {
        const std::string text = fmt::format("{:g}", a);
        if (std::find(t.begin(), t.end(), text) != t.end()) continue;
        if (t.size() == 20) {
            t.emplace_back("…");
            break;
        }
        t.push_back(text);
    }
    return fmt::format("{}", fmt::join(t, ", "));
}

}  // namespace phugoid::io::import::mapping
