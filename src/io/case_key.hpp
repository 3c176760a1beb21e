// The keys of a loaded case that `phugoid sweep --vary KEY=...` sets, compiled from the case
// schema (case_schema.hpp): each value is validated once, with the units, range checks and
// messages of --set KEY=VALUE, and then set on a Case at every point without YAML.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/case.hpp"
#include "io/input_error.hpp"
#include "io/units.hpp"

namespace phugoid::io {

struct Plausible;

// A validated value of a varied key: a quantity in SI units, or the engine, atmosphere model or
// name it stands for.
struct CaseValue {
    double number = 0.0;
    Engine engine;
    AtmosphereModel atmosphere = AtmosphereModel::isa;
    FlightPhaseCategory category = FlightPhaseCategory::B;
    AirplaneClass airplane_class = AirplaneClass::I;
    std::string text;
};

// A key of a loaded case compiled against the schema of the case files. As with --set,
// condition.speed drops condition.mach and the reverse.
class CaseKey {
public:
    // What a value of the key is: a quantity (with a dimension), or one of the other values.
    enum class Kind { quantity, name, engine, atmosphere, category, airplane_class };

    const std::string& path() const { return path_; }
    Kind kind() const;
    // The dimension of a quantity key; empty for aircraft.engine, condition.atmosphere and name.
    const std::optional<Dimension>& dimension() const { return dimension_; }
    // For a key that is not a quantity, a comma list of values it takes, for a message:
    // "rocket,ramjet,subsonic_jet". Empty for a quantity.
    std::string_view example_list() const;

    // A value given as YAML text, as the VALUE of --set KEY=VALUE; `where` is the text's start.
    // Throws InputError.
    CaseValue parse(std::string_view yaml_text, const Location& where) const;
    // Whether an SI value of a quantity key passes the schema's range check (and is finite).
    bool accepts(double value_si) const;
    // Where a bare number (an SI value) of the key is plausible, as the case files check it
    // (case_schema.hpp's implausible_bare_number): the schema's, or null for a key that is not a quantity.
    const Plausible* plausible() const { return plausible_; }
    // Checks an SI value of a quantity key as parse() would; `shown` is the value as the message
    // quotes it ("85000 m"). Throws InputError.
    void check(double value_si, std::string_view shown, const Location& where) const;

    void set(Case& c, const CaseValue& value) const;
    void set(Case& c, double value_si) const;  // a quantity key

    // Whether the two keys give the same quantity in two forms, so that setting one drops the
    // other: condition.speed and condition.mach (V_e = M a).
    bool is_alternative_to(const CaseKey& other) const;

private:
    friend CaseKey compile_key(const Case& base, std::string_view key_path, const Location& where);
    enum class Target {
        name,
        aircraft,
        engine,
        engine_exponent,
        condition,
        atmosphere,
        linear_model,
        pitch,
        stability_derivatives,
        dimensional_derivatives,
        category,
        airplane_class
    };
    std::string path_;
    Target target_ = Target::name;
    std::size_t field_ = 0;        // the key's index in the schema's fields of its mapping
    std::size_t alternative_ = 0;  // condition.speed <-> condition.mach: the field it drops
    bool has_alternative_ = false;
    std::optional<Dimension> dimension_;
    std::string_view (*range_check_)(double) = nullptr;  // the schema's check: why a value is out of range
    const Plausible* plausible_ = nullptr;               // the schema's, for a quantity key
    FlyingQualitiesInput base_fq_;                       // the base case's, for category_class_conflict
};

// Compiles a dotted key such as "condition.altitude" for `base` (a case from load_case). Throws
// InputError, located at `where` plus the offending part, for an unknown key (with the nearest
// valid one suggested, as for --set), a mapping, or a key the case cannot take (an aircraft key on
// a linear-model case, the exponents of an engine given as a preset).
CaseKey compile_key(const Case& base, std::string_view key_path, const Location& where);

}  // namespace phugoid::io
