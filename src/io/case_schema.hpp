// The schema of a case file: every key, with its unit, its limits and the member of Case it is
// stored in, and the reading of a located YAML tree into a Case. The one place that knows the keys:
// merging (case_merge.hpp) and the keys a sweep varies (case_key.hpp) ask it.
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

// One quantity key of a mapping and the member of T it is stored in (in SI units).
template <class T>
struct Field {
    std::string_view key;
    Dimension dimension;
    Presence presence;
    RangeCheck check;
    std::variant<double T::*, std::optional<double> T::*> member;
};

// The keys that are not quantities: the top level's, and the engine and atmosphere model.
namespace keys {
inline constexpr std::string_view name = "name";
inline constexpr std::string_view aircraft = "aircraft";
inline constexpr std::string_view condition = "condition";
inline constexpr std::string_view perturbations = "perturbations";
inline constexpr std::string_view linear_model = "linear_model";
inline constexpr std::string_view stability_derivatives = "stability_derivatives";
inline constexpr std::string_view engine = "engine";          // in aircraft
inline constexpr std::string_view atmosphere = "atmosphere";  // in condition
}  // namespace keys

// The quantity keys of each mapping, in the order messages list them.
std::span<const Field<Aircraft>> aircraft_fields();
std::span<const Field<Engine>> engine_fields();  // aircraft.engine given as {n_V: ..., n_rho: ...}
std::span<const Field<Condition>> condition_fields();
std::span<const Field<LinearModelInput>> linear_model_fields();
// The pitch keys of `aircraft` (the full model), and Etkin & Reid's stability derivatives.
std::span<const Field<PitchData>> pitch_fields();
std::span<const Field<StabilityDerivatives>> stability_derivative_fields();

// Every valid key of each mapping, in the order messages list them.
std::vector<std::string_view> top_level_keys();
std::vector<std::string_view> aircraft_keys();  // with the pitch keys
std::vector<std::string_view> engine_keys();
std::vector<std::string_view> condition_keys();
std::vector<std::string_view> linear_model_keys();
std::vector<std::string_view> stability_derivative_keys();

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

// Values of the schema read from the tree, in SI units; each throws InputError located at the node.
double read_quantity(const Node& node, const std::string& path, Dimension dimension, RangeCheck check);
std::string read_string(const Node& node, const std::string& path, std::string_view expected);
Engine read_engine(const Node& node, const std::string& path);
AtmosphereModel read_atmosphere(const Node& node, const std::string& path);

// The case the merged tree of all sources describes, every key validated; named `default_name`
// when it gives no name. Throws InputError.
Case to_case(const Node& root, std::string default_name);

}  // namespace phugoid::io
