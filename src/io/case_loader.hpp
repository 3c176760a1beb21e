// Reads case files (YAML), merges them in order, applies --set overrides, validates every key and
// converts every quantity to SI. The only place where YAML is seen.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/case.hpp"
#include "io/input_error.hpp"
#include "io/units.hpp"

namespace phugoid::io {

struct CaseSource {
    std::string path;  // "-" for standard input
};

// One "--set KEY=VALUE" override; VALUE is parsed as YAML (so "{n_V: 0, n_rho: 1}" works).
struct Override {
    std::string assignment;  // "condition.altitude=30000 ft"
};

// Loads and merges the files (a later file overrides keys of an earlier one; a file may hold
// several YAML documents, merged in order), then the overrides. Throws InputError for bad content
// (exit code 2) and IoError when a file cannot be read (exit code 1).
Case load_case(const std::vector<CaseSource>& files, const std::vector<Override>& overrides);

// The same from text already in memory (tests, fuzzing): `texts[i]` is named `names[i]`.
Case load_case_from_strings(const std::vector<std::string>& names,
                            const std::vector<std::string>& texts,
                            const std::vector<Override>& overrides = {});

// ---- Keys varied by `phugoid sweep --vary KEY=...` ----

// A validated value of a varied key: a quantity in SI units, or the engine, atmosphere model or
// name it stands for.
struct CaseValue {
    double number = 0.0;
    Engine engine;
    AtmosphereModel atmosphere = AtmosphereModel::isa;
    std::string text;
};

// A key of a loaded case compiled against the schema of the case files: each value is validated
// once, with the units, range checks and messages of --set KEY=VALUE, and then set on a Case at
// every point without YAML. As with --set, condition.speed drops condition.mach and the reverse.
class CaseKey {
public:
    const std::string& path() const { return path_; }
    // The dimension of a quantity key; empty for aircraft.engine, condition.atmosphere and name.
    const std::optional<Dimension>& dimension() const { return dimension_; }

    // A value given as YAML text, as the VALUE of --set KEY=VALUE; `where` is the text's start.
    // Throws InputError.
    CaseValue parse(std::string_view yaml_text, const Location& where) const;
    // Whether an SI value of a quantity key passes the schema's range check (and is finite).
    bool accepts(double value_si) const;
    // Checks an SI value of a quantity key as parse() would; `shown` is the value as the message
    // quotes it ("85000 m"). Throws InputError.
    void check(double value_si, std::string_view shown, const Location& where) const;

    void set(Case& c, const CaseValue& value) const;
    void set(Case& c, double value_si) const;  // a quantity key

private:
    friend CaseKey compile_key(const Case& base, std::string_view key_path, const Location& where);
    enum class Target { name, aircraft, engine, engine_exponent, condition, atmosphere, linear_model };
    std::string path_;
    Target target_ = Target::name;
    std::size_t field_ = 0;        // the key's index in the schema's fields of its mapping
    std::size_t alternative_ = 0;  // condition.speed <-> condition.mach: the field it drops
    bool has_alternative_ = false;
    std::optional<Dimension> dimension_;
    std::string_view (*range_check_)(double) = nullptr;  // the schema's check: why a value is out of range
};

// Compiles a dotted key such as "condition.altitude" for `base` (a case from load_case). Throws
// InputError, located at `where` plus the offending part, for an unknown key (with the nearest
// valid one suggested, as for --set), a mapping, or a key the case cannot take (an aircraft key on
// a linear-model case, the exponents of an engine given as a preset).
CaseKey compile_key(const Case& base, std::string_view key_path, const Location& where);

}  // namespace phugoid::io
