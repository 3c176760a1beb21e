#include "io/case_loader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
#include <variant>

#include "core/constants.hpp"
#include "io/units.hpp"

namespace phugoid::io {
namespace {

// The YAML of all sources, as a tree that remembers where every node and key was written.

struct Entry;

struct Node {
    enum class Kind { null, scalar, sequence, map };
    Kind kind = Kind::null;
    std::string text;  // a scalar as written; for a null "null", "~"... or "" for an empty value
    Location where;
    std::vector<Node> items;     // a sequence
    std::vector<Entry> entries;  // a map, in the order written
};

struct Entry {
    std::string key;
    Location key_where;
    Node value;
};

std::string join(std::string_view path, std::string_view key) {
    return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

std::string item_path(std::string_view path, std::size_t index) {
    return fmt::format("{}[{}]", path, index + 1);
}

// Where `there` is, as seen from an error at `here`: "line 3, column 5" in the same file.
std::string describe_location(const Location& there, const Location& here) {
    if (there.line == 0) return there.file;
    if (there.file == here.file) return fmt::format("line {}, column {}", there.line, there.column);
    return fmt::format("{}:{}:{}", there.file, there.line, there.column);
}

// What was found, for the "got ..." part of a message.
std::string found(const Node& node) {
    switch (node.kind) {
        case Node::Kind::null:
        case Node::Kind::scalar:
            return node.text.empty() ? "an empty value" : in_quotes(node.text);
        case Node::Kind::sequence:
            return "a list";
        case Node::Kind::map:
            return "a mapping";
    }
    return "a value";
}

[[noreturn]] void fail(const Location& where, const std::string& key_path, std::string message) {
    throw InputError(where, key_path, std::move(message));
}

constexpr std::string_view expected_top_level = "expected a mapping with `aircraft` and `condition`, or `linear_model`";

// ---- From yaml-cpp to the tree ----

// The text being converted: a file, or the VALUE of a --set (which starts at a column offset).
struct Origin {
    std::string file;
    std::string_view text;  // to tell an explicit "null" from an empty value
    int column_offset = 0;  // added to the columns of the first line
    int line_offset = 0;    // lines before `text` in the file (a document after the first)
    // Nodes converted so far. Aliases are expanded into the tree, so a "billion laughs" file of a
    // few lines would otherwise expand without bound.
    mutable std::size_t nodes = 0;
    // Nesting depth of the conversion: an alias inside its own anchor makes yaml-cpp build a cyclic
    // graph, which would otherwise recurse until the stack overflows.
    mutable int depth = 0;
};

// A case file nests four levels deep; yaml-cpp itself stops parsing at 2000.
constexpr int max_depth = 64;

// Far more than any case file needs (a few dozen nodes), far less than would exhaust memory.
constexpr std::size_t max_nodes = 100000;

// yaml-cpp's Mark is 0-based and has no file name.
Location locate(const Origin& origin, const YAML::Mark& mark) {
    if (mark.is_null()) return {origin.file, 0, 0};
    return {origin.file, mark.line + 1 + origin.line_offset,
            mark.column + 1 + (mark.line == 0 ? origin.column_offset : 0)};
}

// yaml-cpp gives no text for a null: recover "null" or "~" from the source, else it was empty.
std::string null_text(const Origin& origin, const YAML::Mark& mark) {
    if (mark.is_null() || mark.pos < 0 || static_cast<std::size_t>(mark.pos) >= origin.text.size()) return {};
    const std::string_view rest = origin.text.substr(static_cast<std::size_t>(mark.pos));
    for (const std::string_view word : {"null", "Null", "NULL", "~"}) {
        if (!rest.starts_with(word)) continue;
        const std::string_view after = rest.substr(word.size());
        if (after.empty() || std::string_view(" \t\r\n,]}#").find(after.front()) != std::string_view::npos) {
            return std::string(word);
        }
    }
    return {};
}

std::string yaml_kind(const YAML::Node& node) {
    switch (node.Type()) {
        case YAML::NodeType::Sequence:
            return "a list";
        case YAML::NodeType::Map:
            return "a mapping";
        case YAML::NodeType::Scalar:
            return in_quotes(node.Scalar());
        default:
            return "an empty key";
    }
}

Node to_tree(const YAML::Node& yaml, const Origin& origin, const std::string& path);

void add_entry(Node& map, const YAML::Node& key, const YAML::Node& value, const Origin& origin,
               const std::string& path) {
    const Location key_where = locate(origin, key.Mark());
    if (!key.IsScalar() || key.Scalar().empty()) {
        fail(key_where, path, "expected a key name, got " + yaml_kind(key));
    }
    const std::string name = key.Scalar();
    const std::string key_path = join(path, name);
    for (const Entry& earlier : map.entries) {
        if (earlier.key == name) {
            fail(key_where, key_path,
                 fmt::format("duplicate key (first given at {})", describe_location(earlier.key_where, key_where)));
        }
    }
    Node child = to_tree(value, origin, key_path);
    if (child.kind == Node::Kind::null && child.text.empty()) child.where = key_where;  // nothing to point at
    map.entries.push_back(Entry{name, key_where, std::move(child)});
}

Node to_tree(const YAML::Node& yaml, const Origin& origin, const std::string& path) {
    Node node;
    node.where = locate(origin, yaml.Mark());
    struct DepthGuard {
        const Origin& o;
        explicit DepthGuard(const Origin& origin_) : o(origin_) { ++o.depth; }
        ~DepthGuard() { --o.depth; }
        DepthGuard(const DepthGuard&) = delete;
        DepthGuard& operator=(const DepthGuard&) = delete;
    } guard(origin);
    if (origin.depth > max_depth) {
        fail(node.where, path,
             fmt::format("nested more than {} levels deep (an alias inside its own anchor?); a case file needs 4",
                         max_depth));
    }
    if (++origin.nodes > max_nodes) {
        fail(node.where, path,
             fmt::format("the document expands to more than {} YAML nodes (aliases of aliases?); a case file "
                         "needs a few dozen", max_nodes));
    }
    switch (yaml.Type()) {
        case YAML::NodeType::Scalar:
            node.kind = Node::Kind::scalar;
            node.text = yaml.Scalar();
            break;
        case YAML::NodeType::Sequence:
            node.kind = Node::Kind::sequence;
            for (const YAML::Node& item : yaml) {
                node.items.push_back(to_tree(item, origin, item_path(path, node.items.size())));
            }
            break;
        case YAML::NodeType::Map:
            node.kind = Node::Kind::map;
            for (const auto& pair : yaml) add_entry(node, pair.first, pair.second, origin, path);
            break;
        case YAML::NodeType::Null:
        case YAML::NodeType::Undefined:
            node.text = null_text(origin, yaml.Mark());
            break;
    }
    return node;
}

Entry* find_entry(Node& map, std::string_view key) {
    const auto it = std::find_if(map.entries.begin(), map.entries.end(), [&](const Entry& e) { return e.key == key; });
    return it == map.entries.end() ? nullptr : &*it;
}

// Keys that stand for each other: a later source giving one drops the other given earlier, so that
// `--set condition.mach=0.8` works on a file that gives a speed.
std::optional<std::string_view> alternative_to(std::string_view key) {
    constexpr std::array<std::pair<std::string_view, std::string_view>, 4> alternatives{
        {{"speed", "mach"}, {"mach", "speed"}, {"dV", "dV_hat"}, {"dV_hat", "dV"}}};
    for (const auto& [name, other] : alternatives) {
        if (key == name) return other;
    }
    return std::nullopt;
}

// A later source overrides an earlier one: maps merge key by key, anything else is replaced.
void merge(Node& into, Node&& from) {
    if (into.kind != Node::Kind::map || from.kind != Node::Kind::map) {
        into = std::move(from);
        return;
    }
    for (const Entry& entry : from.entries) {
        const auto other = alternative_to(entry.key);
        if (other && !find_entry(from, *other)) {
            std::erase_if(into.entries, [&](const Entry& e) { return e.key == *other; });
        }
    }
    for (Entry& entry : from.entries) {
        Entry* earlier = find_entry(into, entry.key);
        if (earlier == nullptr) {
            into.entries.push_back(std::move(entry));
            continue;
        }
        if (earlier->value.kind != Node::Kind::map || entry.value.kind != Node::Kind::map) {
            earlier->key_where = entry.key_where;
        }
        merge(earlier->value, std::move(entry.value));
    }
}

[[noreturn]] void fail_malformed(const Origin& origin, const YAML::Exception& e, const std::string& key_path) {
    const bool too_deep = dynamic_cast<const YAML::DeepRecursion*>(&e) != nullptr;
    fail(locate(origin, e.mark), key_path,
         "malformed YAML: " + (too_deep ? std::string("nested too deeply") : printable(e.msg)));
}

struct SourceText {
    std::string name;  // as shown in messages
    std::string text;
};

// YAML is Unicode text, and every name we echo must be valid UTF-8 in a terminal and in JSON.
void reject_invalid_utf8(const std::string& name, std::string_view text, int column_offset) {
    const std::optional<std::size_t> bad = first_invalid_utf8(text);
    if (!bad) return;
    const std::string_view before = text.substr(0, *bad);
    const std::size_t line_start = before.rfind('\n');
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    const int column = 1 + static_cast<int>(*bad - (line_start == std::string_view::npos ? 0 : line_start + 1)) +
                       (line == 1 ? column_offset : 0);
    fail({name, line, column}, "",
         fmt::format("invalid UTF-8 byte 0x{:02X}: case files must be UTF-8 text",
                     static_cast<unsigned>(static_cast<unsigned char>(text[*bad]))));
}

// One document of a YAML stream: its text and the number of lines before it.
struct DocumentText {
    std::string_view text;
    int first_line = 0;
};

bool is_marker(std::string_view line, std::string_view marker) {
    return line.starts_with(marker) &&
           (line.size() == marker.size() || std::string_view(" \t\r").find(line[marker.size()]) != std::string_view::npos);
}

// Where the first line that is neither blank, a comment, a directive nor a bare document marker
// starts, if any.
std::optional<std::size_t> first_content(std::string_view text) {
    for (std::size_t pos = 0; pos < text.size();) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        const std::string_view line = text.substr(pos, end - pos);
        const std::size_t start = line.find_first_not_of(" \t\r");
        const bool bare_marker = (is_marker(line, "---") || is_marker(line, "...")) &&
                                 line.find_first_not_of(" \t\r", 3) == std::string_view::npos;
        if (start != std::string_view::npos && line[start] != '#' && line[start] != '%' && !bare_marker)
            return pos + start;
        pos = end + 1;
    }
    return std::nullopt;
}

// The stream cut at its document markers ("---" and "..." at the start of a line, which YAML 1.2
// forbids inside any scalar), so that each document is parsed alone by YAML::Load: yaml-cpp 0.7's
// LoadAll loops forever, allocating, on some malformed streams such as ",  A:" (fixed upstream in
// 2024, after Debian 12's package).
std::vector<DocumentText> split_documents(std::string_view text) {
    std::vector<DocumentText> docs;
    std::size_t start = 0;
    int start_line = 0;
    int line_number = 0;
    auto close = [&](std::size_t end) {
        if (first_content(text.substr(start, end - start))) docs.push_back({text.substr(start, end - start), start_line});
    };
    for (std::size_t pos = 0; pos < text.size(); ++line_number) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        const std::string_view line = text.substr(pos, end - pos);
        const std::size_t next = std::min(end + 1, text.size());
        if (is_marker(line, "---") && first_content(text.substr(start, pos - start))) {
            close(pos);
            start = pos;
            start_line = line_number;
        } else if (is_marker(line, "...")) {
            close(pos);
            start = next;
            start_line = line_number + 1;
        }
        pos = next;
    }
    close(text.size());
    return docs;
}

// All documents of one source, merged in order.
Node parse_source(const SourceText& source) {
    reject_invalid_utf8(source.name, source.text, 0);
    std::optional<Node> merged;
    for (const DocumentText& doc : split_documents(source.text)) {
        const Origin origin{source.name, doc.text, 0, doc.first_line};
        Node tree;
        try {
            const YAML::Node document = YAML::Load(std::string(doc.text));
            tree = to_tree(document, origin, "");
        } catch (const YAML::Exception& e) {
            fail_malformed(origin, e, "");
        }
        if (tree.kind != Node::Kind::map) {
            // yaml-cpp reads some malformed text (",  A:") as an empty document: point at the text.
            if (tree.kind == Node::Kind::null && tree.text.empty()) {
                const std::size_t at = *first_content(doc.text);
                const std::string_view before = doc.text.substr(0, at);
                const std::size_t line_start = before.rfind('\n');
                tree.where = {source.name, doc.first_line + 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n')),
                              1 + static_cast<int>(at - (line_start == std::string_view::npos ? 0 : line_start + 1))};
                const std::string_view rest = doc.text.substr(at);
                tree.text = rest.substr(0, rest.find('\n'));
                fail(tree.where, "", fmt::format("{}, got {}", expected_top_level, in_quotes(tree.text)));
            }
            fail(tree.where, "", fmt::format("{}, got {}", expected_top_level, found(tree)));
        }
        if (merged)
            merge(*merged, std::move(tree));
        else
            merged = std::move(tree);
    }
    if (!merged) fail({source.name, 1, 1}, "", fmt::format("the file is empty: {}", expected_top_level));
    return std::move(*merged);
}

// "KEY=VALUE" as a tree {key: {path: VALUE}} located on the command line, ready to be merged.
Node parse_override(const Override& override_) {
    const std::string& assignment = override_.assignment;
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0) {
        fail({"--set", 1, 1}, "",
             "expected KEY=VALUE such as \"condition.altitude=30000 ft\", got " + in_quotes(assignment));
    }
    reject_invalid_utf8("--set", assignment, 0);
    const std::string key_path = assignment.substr(0, equals);

    std::vector<std::pair<std::string, Location>> keys;
    for (std::size_t start = 0; start <= equals;) {
        const std::size_t end = std::min(assignment.find('.', start), equals);
        const Location where{"--set", 1, static_cast<int>(start) + 1};
        if (end == start) {
            fail(where, "", "expected a dotted key such as \"condition.altitude\", got " + in_quotes(key_path));
        }
        keys.emplace_back(assignment.substr(start, end - start), where);
        start = end + 1;
    }

    const std::string value_text = assignment.substr(equals + 1);
    const Origin origin{"--set", value_text, static_cast<int>(equals) + 1};
    Node value;
    try {
        value = to_tree(YAML::Load(value_text), origin, key_path);
    } catch (const YAML::Exception& e) {
        fail_malformed(origin, e, key_path);
    }
    if (value.kind == Node::Kind::null && value.text.empty()) value.where = {"--set", 1, origin.column_offset + 1};

    for (auto key = keys.rbegin(); key != keys.rend(); ++key) {
        Node map;
        map.kind = Node::Kind::map;
        map.where = key->second;
        map.entries.push_back(Entry{key->first, key->second, std::move(value)});
        value = std::move(map);
    }
    return value;
}

// ---- Validation against the schema ----

std::string list(const std::vector<std::string_view>& names) {
    return fmt::format("{}", fmt::join(names, ", "));
}

// A mapping whose keys have been checked against the schema.
class MapView {
public:
    MapView(const Node& node, std::string path, std::vector<std::string_view> keys)
        : node_(node), path_(std::move(path)), keys_(std::move(keys)) {
        if (node_.kind != Node::Kind::map) {
            fail(node_.where, path_, fmt::format("expected a mapping (keys: {}), got {}", list(keys_), found(node_)));
        }
        for (const Entry& entry : node_.entries) {
            if (std::find(keys_.begin(), keys_.end(), entry.key) != keys_.end()) continue;
            fail(entry.key_where, join(path_, entry.key),
                 fmt::format("unknown key{} (valid keys: {})", did_you_mean(entry.key, keys_), list(keys_)));
        }
    }

    const Entry* entry(std::string_view key) const {
        const auto it =
            std::find_if(node_.entries.begin(), node_.entries.end(), [&](const Entry& e) { return e.key == key; });
        return it == node_.entries.end() ? nullptr : &*it;
    }
    const Node* find(std::string_view key) const {
        const Entry* e = entry(key);
        return e == nullptr ? nullptr : &e->value;
    }
    std::string path_of(std::string_view key) const { return join(path_, key); }
    const Location& where() const { return node_.where; }

    [[noreturn]] void missing(std::string_view key, std::string_view what) const {
        fail(node_.where, path_, fmt::format("missing required key \"{}\" ({})", key, what));
    }

    // For a pair of keys of which at most one may be given (speed or mach, dV or dV_hat).
    void check_exclusive(std::string_view first, std::string_view second) const {
        const Entry* a = entry(first);
        const Entry* b = entry(second);
        if (a == nullptr || b == nullptr) return;
        fail(b->key_where, path_of(second),
             fmt::format("give either \"{}\" or \"{}\", not both (\"{}\" is given at {})", first, second, first,
                         describe_location(a->key_where, b->key_where)));
    }

private:
    const Node& node_;
    std::string path_;
    std::vector<std::string_view> keys_;
};

// Range checks on a value in SI units: the reason it is out of range, or empty when it is fine.
using RangeCheck = std::string_view (*)(double);

std::string_view any_value(double) {
    return {};
}
std::string_view positive(double v) {
    return v > 0.0 ? "" : "must be > 0";
}
// A linear model's entries: a phugoid's are 1e-6 to 1e2 in SI; the bound keeps A1..A3 and the
// roots far from overflow.
std::string_view plausible_model_entry(double v) {
    return std::abs(v) <= 1e6 ? "" : "must be within +-1e6 (SI units: 1/s or 1/(m s))";
}
std::string_view plausible_model_speed(double v) {
    return v > 0.0 && v <= 1e5 ? "" : "must be > 0 and at most 1e5 m/s";
}
std::string_view non_negative(double v) {
    return v >= 0.0 ? "" : "must be >= 0";
}
std::string_view within_right_angle(double v_rad) {
    return std::abs(v_rad) < 90.0 * constants::deg_rad ? "" : "must be strictly between -90 deg and 90 deg";
}
std::string_view within_isa(double h_m) {
    return h_m >= constants::isa_bottom_m && h_m <= constants::isa_top_m
               ? ""
               : "the ISA is defined from -5 000 m to 84 852 m geopotential, i.e. 86 km geometric";
}
std::string_view plausible_isa_offset(double dT_K) {
    return std::abs(dT_K) <= 150.0 ? "" : "must be between -150 K and 150 K";
}

double read_quantity(const Node& node, const std::string& path, Dimension dimension, RangeCheck check) {
    const std::string expected = "expected " + describe(dimension);
    if (node.kind != Node::Kind::scalar) fail(node.where, path, fmt::format("{}, got {}", expected, found(node)));
    const QuantityResult parsed = parse_quantity(node.text, dimension);
    if (!parsed.quantity) fail(node.where, path, parsed.error);
    const double value = parsed.quantity->value_si;
    if (const std::string_view reason = check(value); !reason.empty()) {
        fail(node.where, path, fmt::format("{}, got {} ({})", expected, in_quotes(node.text), reason));
    }
    return value;
}

std::string read_string(const Node& node, const std::string& path, std::string_view expected) {
    if (node.kind != Node::Kind::scalar || node.text.empty()) {
        fail(node.where, path, fmt::format("expected {}, got {}", expected, found(node)));
    }
    return node.text;
}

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

template <class T, std::size_t N>
std::vector<std::string_view> keys_of(const std::array<Field<T>, N>& fields,
                                      std::initializer_list<std::string_view> others = {}) {
    std::vector<std::string_view> keys;
    for (const Field<T>& f : fields) keys.push_back(f.key);
    keys.insert(keys.end(), others);
    return keys;
}

template <class T, std::size_t N>
void read_fields(const MapView& map, const std::array<Field<T>, N>& fields, T& out) {
    for (const Field<T>& f : fields) {
        const Node* node = map.find(f.key);
        if (node == nullptr) {
            if (f.presence == Presence::required) map.missing(f.key, describe(f.dimension));
            continue;
        }
        const double value = read_quantity(*node, map.path_of(f.key), f.dimension, f.check);
        std::visit([&](auto member) { out.*member = value; }, f.member);
    }
}

using D = Dimension;
using P = Presence;

const std::array aircraft_fields{
    Field<Aircraft>{"mass", D::mass, P::required, positive, &Aircraft::mass_kg},
    Field<Aircraft>{"wing_area", D::area, P::required, positive, &Aircraft::wing_area_m2},
    Field<Aircraft>{"thrust_angle", D::angle, P::optional, within_right_angle, &Aircraft::thrust_angle_rad},
    Field<Aircraft>{"CL0", D::dimensionless, P::optional, any_value, &Aircraft::CL0},
    Field<Aircraft>{"CL_alpha", D::per_angle, P::required, positive, &Aircraft::CL_alpha_per_rad},
    Field<Aircraft>{"CD0", D::dimensionless, P::required, positive, &Aircraft::CD0},
    Field<Aircraft>{"k", D::dimensionless, P::required, non_negative, &Aircraft::k},
    Field<Aircraft>{"alpha_max", D::angle, P::optional, within_right_angle, &Aircraft::alpha_max_rad},
};

const std::array engine_fields{
    Field<Engine>{"n_V", D::dimensionless, P::required, any_value, &Engine::n_V},
    Field<Engine>{"n_rho", D::dimensionless, P::required, any_value, &Engine::n_rho},
};

// speed and mach are both optional here; exactly one of them is required (read_condition).
const std::array condition_fields{
    Field<Condition>{"altitude", D::length, P::required, within_isa, &Condition::altitude_m},
    Field<Condition>{"speed", D::speed, P::optional, positive, &Condition::speed_mps},
    Field<Condition>{"mach", D::dimensionless, P::optional, positive, &Condition::mach},
    Field<Condition>{"isa_offset", D::temperature, P::optional, plausible_isa_offset, &Condition::isa_offset_K},
    Field<Condition>{"gravity", D::acceleration, P::optional, positive, &Condition::gravity_mps2},
};

// The entries of A in SI units (1/s, 1/(m s)), notes' Airbus example.
const std::array linear_model_fields{
    Field<LinearModelInput>{"speed", D::speed, P::required, plausible_model_speed, &LinearModelInput::speed_mps},
    Field<LinearModelInput>{"U_V", D::dimensionless, P::required, plausible_model_entry, &LinearModelInput::U_V},
    Field<LinearModelInput>{"U_H", D::dimensionless, P::required, plausible_model_entry, &LinearModelInput::U_H},
    Field<LinearModelInput>{"U_gamma", D::dimensionless, P::required, plausible_model_entry, &LinearModelInput::U_gamma},
    Field<LinearModelInput>{"Gamma_V", D::dimensionless, P::required, plausible_model_entry, &LinearModelInput::Gamma_V},
    Field<LinearModelInput>{"Gamma_H", D::dimensionless, P::required, plausible_model_entry, &LinearModelInput::Gamma_H},
    Field<LinearModelInput>{"U_alpha", D::dimensionless, P::optional, plausible_model_entry, &LinearModelInput::U_alpha},
    Field<LinearModelInput>{"U_F", D::dimensionless, P::optional, plausible_model_entry, &LinearModelInput::U_F},
    Field<LinearModelInput>{"Gamma_alpha", D::dimensionless, P::optional, plausible_model_entry, &LinearModelInput::Gamma_alpha},
    Field<LinearModelInput>{"Gamma_F", D::dimensionless, P::optional, plausible_model_entry, &LinearModelInput::Gamma_F},
    Field<LinearModelInput>{"gravity", D::acceleration, P::optional, positive, &LinearModelInput::gravity_mps2},
};

const std::array perturbation_fields{
    Field<Perturbation>{"dV", D::speed, P::optional, any_value, &Perturbation::dV_mps},
    Field<Perturbation>{"dV_hat", D::dimensionless, P::optional, any_value, &Perturbation::dV_hat},
    Field<Perturbation>{"dH", D::length, P::optional, any_value, &Perturbation::dH_m},
    Field<Perturbation>{"gamma", D::angle, P::optional, any_value, &Perturbation::gamma_rad},
};

// (n_V, n_rho) of F/F_e = (V/V_e)^n_V (rho/rho_e)^n_rho, from the notes' table of 2 n_rho - n_V.
struct EnginePreset {
    std::string_view name;
    double n_V;
    double n_rho;
};
constexpr std::array engine_presets{
    EnginePreset{"rocket", 0.0, 0.0},         EnginePreset{"ramjet", 2.0, 1.0},
    EnginePreset{"supersonic_jet", 1.0, 1.0}, EnginePreset{"subsonic_jet", 0.0, 1.0},
    EnginePreset{"turbofan", -0.5, 1.0},      EnginePreset{"turboprop", -1.0, 1.0},
    EnginePreset{"piston", -1.0, 1.0},
};

constexpr std::string_view engine_description = "a preset name such as \"subsonic_jet\", or {n_V: 0, n_rho: 1}";

Engine read_engine(const Node& node, const std::string& path) {
    if (node.kind == Node::Kind::map) {
        Engine engine;
        read_fields(MapView(node, path, keys_of(engine_fields)), engine_fields, engine);
        return engine;
    }
    const std::string name = read_string(node, path, engine_description);
    std::vector<std::string_view> names;
    for (const EnginePreset& preset : engine_presets) {
        if (preset.name == name) return Engine{preset.n_V, preset.n_rho, name};
        names.push_back(preset.name);
    }
    fail(node.where, path,
         fmt::format("unknown engine preset {}{} (presets: {}; or give {{n_V: ..., n_rho: ...}})", in_quotes(name),
                     did_you_mean(name, names), list(names)));
}

AtmosphereModel read_atmosphere(const Node& node, const std::string& path) {
    const std::string name = read_string(node, path, "an atmosphere model, isa or constant_density");
    if (name == "isa") return AtmosphereModel::isa;
    if (name == "constant_density") return AtmosphereModel::constant_density;
    const std::vector<std::string_view> names{"isa", "constant_density"};
    fail(node.where, path,
         fmt::format("unknown atmosphere model {}{} (models: {})", in_quotes(name), did_you_mean(name, names),
                     list(names)));
}

Aircraft read_aircraft(const Node& node, const std::string& path) {
    const MapView map(node, path, keys_of(aircraft_fields, {"engine"}));
    Aircraft aircraft;
    read_fields(map, aircraft_fields, aircraft);
    const Node* engine = map.find("engine");
    if (engine == nullptr) map.missing("engine", engine_description);
    aircraft.engine = read_engine(*engine, map.path_of("engine"));
    return aircraft;
}

Condition read_condition(const Node& node, const std::string& path) {
    const MapView map(node, path, keys_of(condition_fields, {"atmosphere"}));
    map.check_exclusive("speed", "mach");
    Condition condition;
    read_fields(map, condition_fields, condition);
    if (!condition.speed_mps && !condition.mach) {
        fail(map.where(), path,
             "missing required key \"speed\" or \"mach\" (a speed such as \"200 m/s\", or a Mach number such as 0.6)");
    }
    if (const Node* atmosphere = map.find("atmosphere")) {
        condition.atmosphere = read_atmosphere(*atmosphere, map.path_of("atmosphere"));
    }
    return condition;
}

LinearModelInput read_linear_model(const Node& node, const std::string& path) {
    LinearModelInput model;
    read_fields(MapView(node, path, keys_of(linear_model_fields)), linear_model_fields, model);
    return model;
}

std::vector<Perturbation> read_perturbations(const Node& node, const std::string& path) {
    if (node.kind != Node::Kind::sequence) {
        fail(node.where, path,
             fmt::format("expected a list of perturbations such as [{{dV: 2 m/s}}, {{gamma: 1 deg}}], got {}",
                         found(node)));
    }
    std::vector<Perturbation> perturbations;
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        const MapView map(node.items[i], item_path(path, i), keys_of(perturbation_fields));
        map.check_exclusive("dV", "dV_hat");
        Perturbation p;
        read_fields(map, perturbation_fields, p);
        if (!p.dV_mps && !p.dV_hat) p.dV_hat = 0.0;
        perturbations.push_back(p);
    }
    return perturbations;
}

Case to_case(const Node& root, std::string default_name) {
    const MapView top(root, "", {"name", "aircraft", "condition", "perturbations", "linear_model"});
    Case result;
    const Node* name = top.find("name");
    result.name =
        name != nullptr ? read_string(*name, "name", "a name such as \"Mirage III\"") : std::move(default_name);

    const Node* aircraft = top.find("aircraft");
    const Node* condition = top.find("condition");
    const Node* linear_model = top.find("linear_model");
    if (linear_model != nullptr) {
        if (aircraft != nullptr || condition != nullptr) {
            fail(root.where, "", "give either `aircraft` and `condition`, or `linear_model`, not both");
        }
        result.linear_model = read_linear_model(*linear_model, "linear_model");
    } else {
        if (aircraft == nullptr && condition == nullptr) {
            fail(root.where, "", "missing required keys \"aircraft\" and \"condition\" (or \"linear_model\")");
        }
        if (aircraft == nullptr) top.missing("aircraft", "the airplane: mass, wing_area, CL_alpha, CD0, k, engine");
        if (condition == nullptr) top.missing("condition", "the flight condition: altitude, and speed or mach");
        result.aircraft = read_aircraft(*aircraft, "aircraft");
        result.condition = read_condition(*condition, "condition");
    }
    if (const Node* perturbations = top.find("perturbations")) {
        result.perturbations = read_perturbations(*perturbations, "perturbations");
    }
    return result;
}

// ---- Sources ----

std::string default_name(std::string_view path) {
    if (path == "-" || path == "<stdin>") return "stdin";
    const std::string stem = std::filesystem::path(path).stem().string();
    return stem.empty() ? std::string("case") : stem;
}

SourceText read_source(const CaseSource& source) {
    std::ostringstream buffer;
    if (source.path == "-") {
        buffer << std::cin.rdbuf();
        if (std::cin.bad()) throw IoError("cannot read <stdin>");
        return {"<stdin>", buffer.str()};
    }
    std::error_code ec;
    if (std::filesystem::is_directory(source.path, ec)) {
        throw IoError(fmt::format("cannot read {}: it is a directory", source.path));
    }
    std::ifstream in(source.path, std::ios::binary);
    if (!in) {
        const int error = errno;
        throw IoError(fmt::format("cannot read {}: {}", source.path,
                                  error != 0 ? std::generic_category().message(error) : "cannot open the file"));
    }
    buffer << in.rdbuf();
    if (in.bad()) throw IoError(fmt::format("cannot read {}: read error", source.path));
    return {source.path, buffer.str()};
}

Case load(const std::vector<SourceText>& sources, const std::vector<Override>& overrides) {
    Node root;
    root.kind = Node::Kind::map;
    for (const SourceText& source : sources) {
        Node tree = parse_source(source);
        if (&source == &sources.front())
            root = std::move(tree);
        else
            merge(root, std::move(tree));
    }
    for (const Override& override_ : overrides) merge(root, parse_override(override_));
    return to_case(root, sources.empty() ? std::string("case") : default_name(sources.front().name));
}

}  // namespace

Case load_case(const std::vector<CaseSource>& files, const std::vector<Override>& overrides) {
    std::vector<SourceText> sources;
    sources.reserve(files.size());
    for (const CaseSource& file : files) sources.push_back(read_source(file));
    return load(sources, overrides);
}

Case load_case_from_strings(const std::vector<std::string>& names, const std::vector<std::string>& texts,
                            const std::vector<Override>& overrides) {
    if (names.size() != texts.size()) throw std::invalid_argument("load_case_from_strings: one name per text");
    std::vector<SourceText> sources;
    sources.reserve(texts.size());
    for (std::size_t i = 0; i < texts.size(); ++i) sources.push_back({names[i], texts[i]});
    return load(sources, overrides);
}

// ---- Keys varied by a sweep ----

namespace {

template <class T, std::size_t N>
std::optional<std::size_t> field_index(const std::array<Field<T>, N>& fields, std::string_view key) {
    for (std::size_t i = 0; i < N; ++i) {
        if (fields[i].key == key) return i;
    }
    return std::nullopt;
}

template <class T, std::size_t N>
void set_field(const std::array<Field<T>, N>& fields, std::size_t index, T& into, double value) {
    std::visit([&](auto member) { into.*member = value; }, fields[index].member);
}

// Drops the alternative of condition.speed or condition.mach (both optional members).
struct DropAlternative {
    Condition& condition;
    void operator()(double Condition::*) const {}
    void operator()(std::optional<double> Condition::*member) const { (condition.*member).reset(); }
};

}  // namespace

CaseKey compile_key(const Case& base, std::string_view key_path, const Location& where) {
    std::vector<std::pair<std::string_view, int>> parts;  // each part and its column in key_path
    for (std::size_t start = 0; start <= key_path.size();) {
        const std::size_t end = std::min(key_path.find('.', start), key_path.size());
        if (end == start) {
            fail(where, "", "expected a dotted key such as \"condition.altitude\", got " + in_quotes(key_path));
        }
        parts.emplace_back(key_path.substr(start, end - start), static_cast<int>(start));
        start = end + 1;
    }
    auto at = [&](std::size_t i) { return Location{where.file, where.line, where.column + parts[i].second}; };
    auto path_to = [&](std::size_t i) {
        return std::string(key_path.substr(0, static_cast<std::size_t>(parts[i].second) + parts[i].first.size()));
    };
    auto unknown = [&](std::size_t i, const std::vector<std::string_view>& keys) {
        fail(at(i), path_to(i),
             fmt::format("unknown key{} (valid keys: {})", did_you_mean(parts[i].first, keys), list(keys)));
    };
    // A key is a value (the last part) or a mapping of the keys given (every other part).
    auto expect_value = [&](std::size_t i) {
        if (parts.size() > i + 1) fail(at(i + 1), path_to(i), "holds a value, not a mapping; vary " + path_to(i));
    };
    auto expect_mapping = [&](std::size_t i, const std::vector<std::string_view>& keys) {
        if (parts.size() == i + 1) {
            fail(at(i), path_to(i), fmt::format("is a mapping; vary one of its keys ({})", list(keys)));
        }
    };
    constexpr std::string_view either = "give either `aircraft` and `condition`, or `linear_model`, not both";

    CaseKey key;
    key.path_ = std::string(key_path);
    const std::string_view top = parts[0].first;
    if (top == "name") {
        expect_value(0);
        key.target_ = CaseKey::Target::name;
    } else if (top == "aircraft" || top == "condition") {
        const bool aircraft = top == "aircraft";
        const std::vector<std::string_view> keys =
            aircraft ? keys_of(aircraft_fields, {"engine"}) : keys_of(condition_fields, {"atmosphere"});
        expect_mapping(0, keys);
        if (aircraft ? !base.aircraft : !base.condition) {
            fail(at(0), path_to(0), fmt::format("the case is given as a linear_model ({})", either));
        }
        const std::string_view name = parts[1].first;
        const std::optional<std::size_t> index =
            aircraft ? field_index(aircraft_fields, name) : field_index(condition_fields, name);
        if (aircraft && name == "engine") {
            if (parts.size() == 2) {
                key.target_ = CaseKey::Target::engine;
            } else {
                const std::vector<std::string_view> exponents = keys_of(engine_fields);
                const std::optional<std::size_t> exponent = field_index(engine_fields, parts[2].first);
                if (!exponent) unknown(2, exponents);
                expect_value(2);
                if (!base.aircraft->engine.preset.empty()) {
                    fail(at(2), path_to(2),
                         fmt::format("the engine is the preset \"{}\": vary aircraft.engine (e.g. rocket,ramjet), "
                                     "or give the engine as {{n_V: ..., n_rho: ...}} to vary its exponents",
                                     base.aircraft->engine.preset));
                }
                key.target_ = CaseKey::Target::engine_exponent;
                key.field_ = *exponent;
                key.dimension_ = engine_fields[*exponent].dimension;
                key.range_check_ = engine_fields[*exponent].check;
            }
        } else if (!aircraft && name == "atmosphere") {
            expect_value(1);
            key.target_ = CaseKey::Target::atmosphere;
        } else if (index) {
            expect_value(1);
            key.target_ = aircraft ? CaseKey::Target::aircraft : CaseKey::Target::condition;
            key.field_ = *index;
            key.dimension_ = aircraft ? aircraft_fields[*index].dimension : condition_fields[*index].dimension;
            key.range_check_ = aircraft ? aircraft_fields[*index].check : condition_fields[*index].check;
            if (!aircraft) {
                if (const auto other = alternative_to(name)) {
                    key.alternative_ = *field_index(condition_fields, *other);
                    key.has_alternative_ = true;
                }
            }
        } else {
            unknown(1, keys);
        }
    } else if (top == "linear_model") {
        const std::vector<std::string_view> keys = keys_of(linear_model_fields);
        expect_mapping(0, keys);
        if (!base.linear_model) fail(at(0), path_to(0), fmt::format("the case is given as aircraft and condition ({})", either));
        const std::optional<std::size_t> index = field_index(linear_model_fields, parts[1].first);
        if (!index) unknown(1, keys);
        expect_value(1);
        key.target_ = CaseKey::Target::linear_model;
        key.field_ = *index;
        key.dimension_ = linear_model_fields[*index].dimension;
        key.range_check_ = linear_model_fields[*index].check;
    } else if (top == "perturbations") {
        fail(at(0), path_to(0), "cannot be varied: a sweep's columns do not depend on the free response");
    } else {
        unknown(0, {"name", "aircraft", "condition", "perturbations", "linear_model"});
    }
    return key;
}

CaseValue CaseKey::parse(std::string_view yaml_text, const Location& where) const {
    // As parse_override does for the VALUE of --set.
    const std::string text(yaml_text);
    const Origin origin{where.file, text, where.column - 1};
    Node node;
    try {
        node = to_tree(YAML::Load(text), origin, path_);
    } catch (const YAML::Exception& e) {
        fail_malformed(origin, e, path_);
    }
    if (node.kind == Node::Kind::null && node.text.empty()) node.where = where;
    CaseValue value;
    switch (target_) {
        case Target::name: value.text = read_string(node, path_, "a name such as \"Mirage III\""); break;
        case Target::engine: value.engine = read_engine(node, path_); break;
        case Target::atmosphere: value.atmosphere = read_atmosphere(node, path_); break;
        case Target::aircraft:
        case Target::engine_exponent:
        case Target::condition:
        case Target::linear_model: value.number = read_quantity(node, path_, *dimension_, range_check_); break;
    }
    return value;
}

bool CaseKey::accepts(double value_si) const {
    return std::isfinite(value_si) && range_check_(value_si).empty();
}

void CaseKey::check(double value_si, std::string_view shown, const Location& where) const {
    const std::string_view reason = std::isfinite(value_si) ? range_check_(value_si) : "the number is out of range";
    if (reason.empty()) return;
    fail(where, path_, fmt::format("expected {}, got {} ({})", describe(*dimension_), in_quotes(shown), reason));
}

void CaseKey::set(Case& c, const CaseValue& value) const {
    switch (target_) {
        case Target::name: c.name = value.text; return;
        case Target::engine: c.aircraft->engine = value.engine; return;
        case Target::atmosphere: c.condition->atmosphere = value.atmosphere; return;
        case Target::aircraft:
        case Target::engine_exponent:
        case Target::condition:
        case Target::linear_model: set(c, value.number); return;
    }
}

void CaseKey::set(Case& c, double value_si) const {
    switch (target_) {
        case Target::aircraft: set_field(aircraft_fields, field_, *c.aircraft, value_si); return;
        case Target::engine_exponent: set_field(engine_fields, field_, c.aircraft->engine, value_si); return;
        case Target::condition:
            set_field(condition_fields, field_, *c.condition, value_si);
            if (has_alternative_) std::visit(DropAlternative{*c.condition}, condition_fields[alternative_].member);
            return;
        case Target::linear_model: set_field(linear_model_fields, field_, *c.linear_model, value_si); return;
        case Target::name:
        case Target::engine:
        case Target::atmosphere: return;
    }
}

}  // namespace phugoid::io
