// The schema of a case file: every key, with its unit, its limits and the member of Case it is
// stored in, and the reading of a located YAML tree into a Case. The one place that knows the keys:
// merging (case_merge.hpp), the keys a sweep varies (case_key.hpp) and `phugoid keys` and `init` ask it.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/case.hpp"
#include "io/units.hpp"
#include "io/yaml_tree.hpp"

namespace phugoid::io {

// A range check on a value in SI units: the reason it is out of range, or empty when it is fine.
using RangeCheck = std::string_view (*)(double);

enum class Presence { required, optional };

// Where a bare number (SI) is plausible for a key, and the unit it was probably meant in when it
// is not: CL_alpha 0.0384615 read per radian is outside 1 to 10 /rad, but 0.0384615 /deg is 2.2 /rad.
struct Plausible {
    double low_si = 0.0;  // none when low_si == high_si
    double high_si = 0.0;
    std::string_view range;  // the range as messages say it: "1 to 10 /rad"
    std::string_view unit;   // the unit a bare number was probably meant in: "/deg"
};

// One quantity key of a mapping and the member of T it is stored in (in SI units), with the text
// `phugoid keys` and `phugoid init` show for it.
template <class T>
struct Field {
    std::string_view key;
    Dimension dimension;
    Presence presence;
    RangeCheck check;
    std::variant<double T::*, std::optional<double> T::*> member;
    std::string_view default_text;  // the value when the key is not given; empty when required or none
    std::string_view meaning;       // one line
    Plausible plausible{};
};

// The keys that are not quantities: the top level's, and the engine and atmosphere model.
namespace keys {
inline constexpr std::string_view name = "name";
inline constexpr std::string_view aircraft = "aircraft";
inline constexpr std::string_view condition = "condition";
inline constexpr std::string_view perturbations = "perturbations";
inline constexpr std::string_view linear_model = "linear_model";
inline constexpr std::string_view stability_derivatives = "stability_derivatives";
inline constexpr std::string_view dimensional_derivatives = "dimensional_derivatives";
inline constexpr std::string_view flying_qualities = "flying_qualities";  // category, class (MIL-F-8785C)
inline constexpr std::string_view category = "category";      // in flying_qualities
inline constexpr std::string_view airplane_class = "class";   // in flying_qualities
inline constexpr std::string_view engine = "engine";          // in aircraft
inline constexpr std::string_view atmosphere = "atmosphere";  // in condition
// Read by phugoid identify and simulate-flight-test (io/flight_test.hpp); every other command ignores them.
inline constexpr std::string_view flight_test = "flight_test";
inline constexpr std::string_view simulate = "simulate";
}  // namespace keys

// The quantity keys of each mapping, in the order messages list them.
std::span<const Field<Aircraft>> aircraft_fields();
std::span<const Field<Engine>> engine_fields();  // aircraft.engine given as {n_V: ..., n_rho: ...}
std::span<const Field<Condition>> condition_fields();
std::span<const Field<LinearModelInput>> linear_model_fields();
// The pitch keys of `aircraft` (the full model), and Etkin & Reid's stability derivatives.
std::span<const Field<PitchData>> pitch_fields();
std::span<const Field<StabilityDerivatives>> stability_derivative_fields();
// The derivative keys of dimensional_derivatives (axes, speed, alpha0, U0, W0, theta0 aside).
std::span<const Field<DimensionalDerivatives>> dimensional_derivative_fields();

// Every valid key of each mapping, in the order messages list them.
std::vector<std::string_view> top_level_keys();
std::vector<std::string_view> aircraft_keys();  // with the pitch keys
std::vector<std::string_view> engine_keys();
std::vector<std::string_view> condition_keys();
std::vector<std::string_view> linear_model_keys();
std::vector<std::string_view> stability_derivative_keys();
std::vector<std::string_view> dimensional_derivative_keys();

template <class T>
std::optional<std::size_t> field_index(std::span<const Field<T>> fields, std::string_view key) {
    for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].key == key) return i;
    }
    return std::nullopt;
}

// The key that stands for `key` in the same mapping (speed <-> mach, dV <-> dV_hat): at most one
// of the two may be given, so a later source giving one drops the other.
std::optional<std::string_view> alternative_to(std::string_view key);

inline constexpr std::string_view expected_top_level =
    "expected a mapping with `aircraft` and `condition`, or `linear_model`";
inline constexpr std::string_view either_form = "give either `aircraft` and `condition`, or `linear_model`, not both";
inline constexpr std::string_view name_description = "a name such as \"Mirage III\"";

// "a, b, c", for the lists of valid keys in messages.
std::string list(const std::vector<std::string_view>& names);

// The reason to warn about a bare number (`text`, read as `value_si`) that is outside the plausible
// range while `plausible.unit` would bring it inside, e.g. "\"1\" is read in SI units as 1 rad
// (57.2958 deg), outside the plausible ±35 deg; did you mean \"1 deg\"?"; empty otherwise.
std::string implausible_bare_number(std::string_view text, double value_si, Dimension dimension,
                                    const Plausible& plausible);

// implausible_bare_number's test on the number alone, the factor of the meant unit found once: for
// the many values of a --vary range, each then as cheap as two comparisons.
class BareNumberCheck {
public:
    BareNumberCheck(Dimension dimension, const Plausible& plausible);
    // Whether a bare number (`value`, its SI value) is outside the plausible range while the
    // meant unit would bring it inside.
    bool implausible(double value) const {
        return active_ && !inside(value) && inside(value * meant_factor_);
    }

private:
    bool inside(double v) const { return v >= low_ && v <= high_; }
    bool active_ = false;
    double low_ = 0.0, high_ = 0.0, meant_factor_ = 1.0;
};

// One key of the case files, as `phugoid keys` lists it and `phugoid init` writes it.
struct KeyDoc {
    std::string path;                    // "aircraft.mass", "perturbations[].dV"
    std::optional<Dimension> dimension;  // empty for a key that is not a quantity
    std::string_view kind;               // "mass", or "text", "engine", "atmosphere" for the others
    std::string_view required;           // "yes", "no", or how it is required ("speed or mach")
    std::string_view default_text;
    std::string_view meaning;
    bool settable = true;  // --set and --vary take it (not the items of a list)
};
// Every key, in the order of the file: name, aircraft (with its pitch data), condition,
// perturbations, linear_model, stability_derivatives.
std::vector<KeyDoc> key_docs();

// Values of the schema read from the tree, in SI units; each throws InputError located at the node.
double read_quantity(const Node& node, const std::string& path, Dimension dimension, RangeCheck check);
std::string read_string(const Node& node, const std::string& path, std::string_view expected);
Engine read_engine(const Node& node, const std::string& path);
AtmosphereModel read_atmosphere(const Node& node, const std::string& path);
// flying_qualities.category (A, B, C) and flying_qualities.class (I, II, II-L, II-C, III, IV).
FlightPhaseCategory read_category(const Node& node, const std::string& path);
AirplaneClass read_airplane_class(const Node& node, const std::string& path);
std::string_view category_name(FlightPhaseCategory category);
std::string_view airplane_class_name(AirplaneClass airplane_class);
// Why a category and class do not go together (class II in Category C, whose Figure 3 tells II-L
// from II-C); empty when they do.
std::string_view category_class_conflict(FlightPhaseCategory category, std::optional<AirplaneClass> airplane_class);

// The case the merged tree of all sources describes, every key validated; named `default_name`
// when it gives no name. Throws InputError.
// `optional`: the case may have no model at all, or an aircraft without a condition (phugoid identify,
// whose condition can come from the record).
enum class ModelRequirement { required, optional };
Case to_case(const Node& root, std::string default_name, ModelRequirement requirement = ModelRequirement::required);

}  // namespace phugoid::io
