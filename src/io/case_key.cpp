#include "io/case_key.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <variant>
#include <vector>

#include "io/case_schema.hpp"
#include "io/yaml_tree.hpp"

namespace phugoid::io {
namespace {

template <class T>
void set_field(std::span<const Field<T>> fields, std::size_t index, T& into, double value) {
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

    CaseKey key;
    key.path_ = std::string(key_path);
    const std::string_view top = parts[0].first;
    if (top == keys::name) {
        expect_value(0);
        key.target_ = CaseKey::Target::name;
    } else if (top == keys::aircraft || top == keys::condition) {
        const bool aircraft = top == keys::aircraft;
        const std::vector<std::string_view> keys =
            aircraft ? aircraft_keys() : condition_keys();
        expect_mapping(0, keys);
        if (base.stability_derivatives) {
            fail(at(0), path_to(0), "the case is given as stability_derivatives: vary one of its keys");
        }
        if (base.dimensional_derivatives) {
            fail(at(0), path_to(0), "the case is given as dimensional_derivatives: vary one of its keys");
        }
        if (aircraft ? !base.aircraft : !base.condition) {
            fail(at(0), path_to(0), fmt::format("the case is given as a linear_model ({})", either_form));
        }
        const std::string_view name = parts[1].first;
        const std::optional<std::size_t> index =
            aircraft ? field_index(aircraft_fields(), name) : field_index(condition_fields(), name);
        if (aircraft && name == keys::engine) {
            if (parts.size() == 2) {
                key.target_ = CaseKey::Target::engine;
            } else {
                const std::vector<std::string_view> exponents = engine_keys();
                const std::optional<std::size_t> exponent = field_index(engine_fields(), parts[2].first);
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
                key.dimension_ = engine_fields()[*exponent].dimension;
                key.range_check_ = engine_fields()[*exponent].check;
                key.plausible_ = &engine_fields()[*exponent].plausible;
            }
        } else if (const auto pitch = aircraft ? field_index(pitch_fields(), name) : std::nullopt) {
            expect_value(1);
            if (!base.aircraft->pitch) {
                fail(at(1), path_to(1),
                     "the aircraft has no pitch data: give chord, pitch_inertia, Cm_alpha and Cm_q to vary its "
                     "pitch keys");
            }
            if (name == "Cm0" && !base.aircraft->pitch->Cm_delta) {
                fail(at(1), path_to(1), "needs \"Cm_delta\": the aircraft's moment is taken as trimmed");
            }
            key.target_ = CaseKey::Target::pitch;
            key.field_ = *pitch;
            key.dimension_ = pitch_fields()[*pitch].dimension;
            key.range_check_ = pitch_fields()[*pitch].check;
            key.plausible_ = &pitch_fields()[*pitch].plausible;
        } else if (!aircraft && name == keys::atmosphere) {
            expect_value(1);
            key.target_ = CaseKey::Target::atmosphere;
        } else if (index) {
            expect_value(1);
            key.target_ = aircraft ? CaseKey::Target::aircraft : CaseKey::Target::condition;
            key.field_ = *index;
            key.dimension_ = aircraft ? aircraft_fields()[*index].dimension : condition_fields()[*index].dimension;
            key.range_check_ = aircraft ? aircraft_fields()[*index].check : condition_fields()[*index].check;
            key.plausible_ = aircraft ? &aircraft_fields()[*index].plausible : &condition_fields()[*index].plausible;
            if (!aircraft) {
                if (const auto other = alternative_to(name)) {
                    key.alternative_ = *field_index(condition_fields(), *other);
                    key.has_alternative_ = true;
                }
            }
        } else {
            unknown(1, keys);
        }
    } else if (top == keys::linear_model) {
        const std::vector<std::string_view> keys = linear_model_keys();
        expect_mapping(0, keys);
        if (base.stability_derivatives) {
            fail(at(0), path_to(0), "the case is given as stability_derivatives: vary one of its keys");
        }
        if (!base.linear_model) {
            fail(at(0), path_to(0), fmt::format("the case is given as aircraft and condition ({})", either_form));
        }
        const std::optional<std::size_t> index = field_index(linear_model_fields(), parts[1].first);
        if (!index) unknown(1, keys);
        expect_value(1);
        key.target_ = CaseKey::Target::linear_model;
        key.field_ = *index;
        key.dimension_ = linear_model_fields()[*index].dimension;
        key.range_check_ = linear_model_fields()[*index].check;
        key.plausible_ = &linear_model_fields()[*index].plausible;
    } else if (top == keys::stability_derivatives) {
        const std::vector<std::string_view> keys = stability_derivative_keys();
        expect_mapping(0, keys);
        if (!base.stability_derivatives) {
            fail(at(0), path_to(0), "the case is not given as stability_derivatives");
        }
        const std::optional<std::size_t> index = field_index(stability_derivative_fields(), parts[1].first);
        if (!index) unknown(1, keys);
        expect_value(1);
        key.target_ = CaseKey::Target::stability_derivatives;
        key.field_ = *index;
        key.dimension_ = stability_derivative_fields()[*index].dimension;
        key.range_check_ = stability_derivative_fields()[*index].check;
        key.plausible_ = &stability_derivative_fields()[*index].plausible;
    } else if (top == keys::dimensional_derivatives) {
        const std::vector<std::string_view> keys = dimensional_derivative_keys();
        expect_mapping(0, keys);
        if (!base.dimensional_derivatives) {
            fail(at(0), path_to(0), "the case is not given as dimensional_derivatives");
        }
        const std::optional<std::size_t> index = field_index(dimensional_derivative_fields(), parts[1].first);
        if (!index) {
            if (std::find(keys.begin(), keys.end(), parts[1].first) != keys.end())
                fail(at(1), path_to(1), "cannot be varied: vary one of the derivatives (the trim is the table's own)");
            unknown(1, keys);
        }
        expect_value(1);
        key.target_ = CaseKey::Target::dimensional_derivatives;
        key.field_ = *index;
        key.dimension_ = dimensional_derivative_fields()[*index].dimension;
        key.range_check_ = dimensional_derivative_fields()[*index].check;
        key.plausible_ = &dimensional_derivative_fields()[*index].plausible;
    } else if (top == keys::flying_qualities) {
        const std::vector<std::string_view> keys{keys::category, keys::airplane_class};
        expect_mapping(0, keys);
        const std::string_view name = parts[1].first;
        if (name == keys::category) key.target_ = CaseKey::Target::category;
        else if (name == keys::airplane_class) key.target_ = CaseKey::Target::airplane_class;
        else unknown(1, keys);
        expect_value(1);
        key.base_fq_ = base.flying_qualities;
    } else if (top == keys::perturbations) {
        fail(at(0), path_to(0), "cannot be varied: a sweep's columns do not depend on the free response");
    } else {
        unknown(0, top_level_keys());
    }
    return key;
}

CaseKey::Kind CaseKey::kind() const {
    switch (target_) {
        case Target::name: return Kind::name;
        case Target::engine: return Kind::engine;
        case Target::atmosphere: return Kind::atmosphere;
        case Target::category: return Kind::category;
        case Target::airplane_class: return Kind::airplane_class;
        case Target::aircraft:
        case Target::engine_exponent:
        case Target::condition:
        case Target::linear_model:
        case Target::pitch:
        case Target::stability_derivatives:
        case Target::dimensional_derivatives: return Kind::quantity;
    }
    return Kind::quantity;
}

std::string_view CaseKey::example_list() const {
    switch (kind()) {
        case Kind::engine: return "rocket,ramjet,subsonic_jet";
        case Kind::atmosphere: return "isa,constant_density";
        case Kind::category: return "A,B,C";
        case Kind::airplane_class: return "I,II-L,III";
        case Kind::name: return "\"A\",\"B\"";
        case Kind::quantity: break;  // a quantity takes a range
    }
    return {};
}

CaseValue CaseKey::parse(std::string_view yaml_text, const Location& where) const {
    // As parse_override does for the VALUE of --set.
    const std::string text(yaml_text);
    Node node = parse_yaml({where.file, text, where.column - 1}, path_);
    if (node.kind == Node::Kind::null && node.text.empty()) node.where = where;
    CaseValue value;
    switch (target_) {
        case Target::name: value.text = read_string(node, path_, name_description); break;
        case Target::engine: value.engine = read_engine(node, path_); break;
        case Target::atmosphere: value.atmosphere = read_atmosphere(node, path_); break;
        case Target::category:
        case Target::airplane_class: {
            FlyingQualitiesInput fq = base_fq_;
            if (target_ == Target::category) fq.category = value.category = read_category(node, path_);
            else fq.airplane_class = value.airplane_class = read_airplane_class(node, path_);
            if (const std::string_view why = category_class_conflict(fq.category, fq.airplane_class); !why.empty())
                fail(node.where, path_, std::string(why));
            break;
        }
        case Target::aircraft:
        case Target::engine_exponent:
        case Target::condition:
        case Target::linear_model:
        case Target::pitch:
        case Target::stability_derivatives:
        case Target::dimensional_derivatives:
            value.number = read_quantity(node, path_, *dimension_, range_check_);
            break;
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

bool CaseKey::is_alternative_to(const CaseKey& other) const {
    return target_ == Target::condition && other.target_ == Target::condition && has_alternative_ &&
           alternative_ == other.field_;
}

void CaseKey::set(Case& c, const CaseValue& value) const {
    switch (target_) {
        case Target::name: c.name = value.text; return;
        case Target::engine: c.aircraft->engine = value.engine; return;
        case Target::atmosphere: c.condition->atmosphere = value.atmosphere; return;
        case Target::category:
            c.flying_qualities.category = value.category;
            c.flying_qualities.category_given = true;
            return;
        case Target::airplane_class: c.flying_qualities.airplane_class = value.airplane_class; return;
        case Target::aircraft:
        case Target::engine_exponent:
        case Target::condition:
        case Target::linear_model:
        case Target::pitch:
        case Target::stability_derivatives:
        case Target::dimensional_derivatives: set(c, value.number); return;
    }
}

void CaseKey::set(Case& c, double value_si) const {
    switch (target_) {
        case Target::aircraft: set_field(aircraft_fields(), field_, *c.aircraft, value_si); return;
        case Target::engine_exponent: set_field(engine_fields(), field_, c.aircraft->engine, value_si); return;
        case Target::condition:
            set_field(condition_fields(), field_, *c.condition, value_si);
            if (has_alternative_) std::visit(DropAlternative{*c.condition}, condition_fields()[alternative_].member);
            return;
        case Target::linear_model: set_field(linear_model_fields(), field_, *c.linear_model, value_si); return;
        case Target::pitch: set_field(pitch_fields(), field_, *c.aircraft->pitch, value_si); return;
        case Target::stability_derivatives:
            set_field(stability_derivative_fields(), field_, *c.stability_derivatives, value_si);
            return;
        case Target::dimensional_derivatives:
            set_field(dimensional_derivative_fields(), field_, *c.dimensional_derivatives, value_si);
            return;
        case Target::name:
        case Target::engine:
        case Target::atmosphere:
        case Target::category:
        case Target::airplane_class: return;
    }
}

}  // namespace phugoid::io
