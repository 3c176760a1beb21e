#include "io/sweep_output.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/fast_number.hpp"
#include "io/input_error.hpp"
#include "io/render.hpp"

namespace phugoid::io {
namespace {

constexpr double rad_to_deg = 180.0 / std::numbers::pi;

using Value = std::optional<double>;

bool trim_ok(const Analysis& a) { return a.trim && a.trim->status == TrimStatus::ok; }
Value when_ok(const Analysis& a, double x) { return a.ok() ? Value(x) : Value(); }
Value when_ok(const Analysis& a, const Value& x) { return a.ok() ? x : Value(); }
Value when_trim_ok(const Analysis& a, double x) { return trim_ok(a) ? Value(x) : Value(); }
Value pair_value(const Analysis& a, double x) {
    return a.ok() && a.roots.kind == RootsKind::oscillatory ? Value(x) : Value();
}

// The numeric columns of summary_columns() (render_analysis.cpp), each giving the same value, or
// the same emptiness, as its extractor there; test_sweep.cpp compares the two on every column.
struct NamedValue {
    std::string_view name;
    SummaryValue value;
};
const std::array summary_values{
    NamedValue{"altitude_m", [](const Analysis& a) { return a.atmosphere ? Value(a.atmosphere->altitude_m) : Value(); }},
    NamedValue{"speed_mps",
               [](const Analysis& a) {
                   if (a.trim) return Value(a.trim->speed_mps);
                   if (a.model) return Value(a.model->speed_mps);
                   return Value();
               }},
    NamedValue{"mach", [](const Analysis& a) { return a.trim ? Value(a.trim->mach) : Value(); }},
    NamedValue{"density_kg_m3", [](const Analysis& a) { return a.atmosphere ? Value(a.atmosphere->density_kg_m3) : Value(); }},
    NamedValue{"rho_H_per_m", [](const Analysis& a) { return a.atmosphere ? Value(a.atmosphere->rho_H_per_m) : Value(); }},
    NamedValue{"alpha_deg",
               [](const Analysis& a) {
                   const bool shown = a.trim && (a.trim->status == TrimStatus::ok ||
                                                 a.trim->status == TrimStatus::alpha_above_max);
                   return shown ? Value(a.trim->alpha_rad * rad_to_deg) : Value();
               }},
    NamedValue{"CL", [](const Analysis& a) { return when_trim_ok(a, a.trim ? a.trim->CL : 0.0); }},
    NamedValue{"CD", [](const Analysis& a) { return when_trim_ok(a, a.trim ? a.trim->CD : 0.0); }},
    NamedValue{"thrust_N", [](const Analysis& a) { return when_trim_ok(a, a.trim ? a.trim->thrust_N : 0.0); }},
    NamedValue{"E_prime", [](const Analysis& a) { return when_trim_ok(a, a.trim ? a.trim->E_prime : 0.0); }},
    NamedValue{"n_V", [](const Analysis& a) { return a.engine ? Value(a.engine->n_V) : Value(); }},
    NamedValue{"n_rho", [](const Analysis& a) { return a.engine ? Value(a.engine->n_rho) : Value(); }},
    NamedValue{"A1", [](const Analysis& a) { return when_ok(a, a.characteristic.A1); }},
    NamedValue{"A2", [](const Analysis& a) { return when_ok(a, a.characteristic.A2); }},
    NamedValue{"A3", [](const Analysis& a) { return when_ok(a, a.characteristic.A3); }},
    NamedValue{"s1", [](const Analysis& a) { return when_ok(a, a.roots.s1); }},
    NamedValue{"a", [](const Analysis& a) { return pair_value(a, a.roots.a); }},
    NamedValue{"b", [](const Analysis& a) { return pair_value(a, a.roots.b); }},
    NamedValue{"period_s", [](const Analysis& a) { return when_ok(a, a.modes.period_s); }},
    NamedValue{"damping_ratio", [](const Analysis& a) { return when_ok(a, a.modes.damping_ratio); }},
    NamedValue{"time_to_half_s", [](const Analysis& a) { return when_ok(a, a.modes.time_to_half_s); }},
    NamedValue{"s1_approx", [](const Analysis& a) { return when_ok(a, a.approximations.s1.approx); }},
    NamedValue{"a_approx", [](const Analysis& a) { return when_ok(a, a.approximations.a.approx); }},
    NamedValue{"b_approx", [](const Analysis& a) { return when_ok(a, a.approximations.b.approx); }},
    NamedValue{"period_approx_s", [](const Analysis& a) { return when_ok(a, a.approximations.period_s.approx); }},
    NamedValue{"period_lanchester_s",
               [](const Analysis& a) { return when_ok(a, a.approximations.period_lanchester_s.approx); }},
};

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j < row.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
        }
    }
    return row[b.size()];
}

std::string suggestion(std::string_view word, const std::vector<std::string>& names) {
    const std::string* best = nullptr;
    std::size_t best_distance = 0;
    for (const std::string& name : names) {
        const std::size_t d = edit_distance(word, name);
        if (best == nullptr || d < best_distance) {
            best = &name;
            best_distance = d;
        }
    }
    if (best == nullptr || best_distance > std::max<std::size_t>(2, word.size() / 3)) return {};
    return fmt::format("; did you mean \"{}\"?", *best);
}

std::string json_string(std::string_view text) { return nlohmann::json(std::string(text)).dump(); }

}  // namespace

void TextBuffer::grow(std::size_t n) {
    const std::size_t capacity = std::max({capacity_ * 2, size_ + n, std::size_t{4096}});
    auto data = std::make_unique_for_overwrite<char[]>(capacity);
    if (size_ > 0) std::memcpy(data.get(), data_.get(), size_);
    data_ = std::move(data);
    capacity_ = capacity;
}

SummaryValue summary_value(std::string_view column) {
    for (const NamedValue& v : summary_values) {
        if (v.name == column) return v.value;
    }
    return nullptr;
}

std::vector<SweepColumn> sweep_columns(const std::vector<SweepAxis>& axes, const std::vector<std::string>& selection) {
    std::vector<SweepColumn> all;
    for (std::size_t k = 0; k < axes.size(); ++k) all.push_back({axes[k].key.path(), SweepColumn::Kind::varied, k, nullptr});
    for (const SummaryColumn& c : summary_columns()) {
        SweepColumn column{std::string(c.name), SweepColumn::Kind::number, 0, summary_value(c.name)};
        if (c.name == "name") column.kind = SweepColumn::Kind::name;
        if (c.name == "status") column.kind = SweepColumn::Kind::status;
        // A column added to summary_columns() needs its direct extractor here (the tests check).
        if (column.kind == SweepColumn::Kind::number && column.value == nullptr) continue;
        all.push_back(std::move(column));
    }
    if (selection.empty()) return all;

    std::vector<std::string> names;
    for (const SweepColumn& c : all) names.push_back(c.name);
    std::vector<SweepColumn> chosen;
    for (const std::string& name : selection) {
        const auto it = std::find_if(all.begin(), all.end(), [&](const SweepColumn& c) { return c.name == name; });
        if (it == all.end()) {
            throw InputError({"--columns", 0, 0}, "",
                             fmt::format("unknown column {}{} (columns: {})", in_quotes(name), suggestion(name, names),
                                         fmt::join(names, ",")));
        }
        chosen.push_back(*it);
    }
    return chosen;
}

SweepFormatter::SweepFormatter(std::vector<SweepColumn> columns, SweepFormatOptions options,
                               std::span<const SweepAxis> axes)
    : columns_(std::move(columns)), options_(options), axes_(axes) {
    if (options_.decimal_comma) {
        separator_ = ';';
        decimal_mark_ = ',';
    }
    if (options_.precision) significant_ = significant_writer(*options_.precision);
    for (const SweepColumn& c : columns_) json_keys_.push_back(json_string(c.name) + ':');
    if (options_.header) {
        for (const SweepColumn& c : columns_) block_.header.push_back(c.name);
    }
}

char* SweepFormatter::number(char* p, double x) const {
    return significant_ != nullptr ? significant_(p, x, decimal_mark_) : write_shortest(p, x, decimal_mark_);
}

void SweepFormatter::header(TextBuffer& out) const {
    if (options_.format != SweepFormat::csv || !options_.header) return;
    std::string line;
    for (std::size_t j = 0; j < columns_.size(); ++j) {
        if (j > 0) line += separator_;
        append_csv_field(line, columns_[j].name, separator_);
    }
    line += '\n';
    out.append(line);
}

const std::string& SweepFormatter::name_field(const Analysis& analysis) {
    if (analysis.name != name_raw_ || name_field_.empty()) {
        name_raw_ = analysis.name;
        name_field_.clear();
        if (options_.format == SweepFormat::json_lines)
            name_field_ = json_string(name_raw_);
        else
            append_csv_field(name_field_, name_raw_, separator_);
    }
    return name_field_;
}

void SweepFormatter::row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices) {
    switch (options_.format) {
        case SweepFormat::csv: csv_row(out, analysis, indices); return;
        case SweepFormat::json_lines: json_row(out, analysis, indices); return;
        case SweepFormat::table: break;
    }
    std::vector<Cell>& cells = block_.rows.emplace_back();
    for (const SweepColumn& c : columns_) {
        switch (c.kind) {
            case SweepColumn::Kind::varied: cells.push_back(axes_[c.axis].column(indices[c.axis])); break;
            case SweepColumn::Kind::number: cells.push_back(cell(c.value(analysis))); break;
            case SweepColumn::Kind::name: cells.emplace_back(analysis.name); break;
            case SweepColumn::Kind::status: cells.emplace_back(status_text(analysis)); break;
        }
    }
}

void SweepFormatter::csv_row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices) {
    bool first = true;
    for (const SweepColumn& c : columns_) {
        if (!first) out.push_back(separator_);
        first = false;
        switch (c.kind) {
            case SweepColumn::Kind::number:
                if (const Value v = c.value(analysis)) out.commit(number(out.reserve(max_number_chars), *v));
                break;
            case SweepColumn::Kind::varied: {
                const SweepAxis& axis = axes_[c.axis];
                const std::size_t i = indices[c.axis];
                if (axis.range) {
                    out.commit(number(out.reserve(max_number_chars), axis.range->at(i) * axis.to_si));
                } else if (const double* x = std::get_if<double>(&axis.shown[i])) {
                    out.commit(number(out.reserve(max_number_chars), *x));
                } else if (const std::string* s = std::get_if<std::string>(&axis.shown[i])) {
                    std::string field;
                    append_csv_field(field, *s, separator_);
                    out.append(field);
                }
                break;
            }
            case SweepColumn::Kind::name: out.append(name_field(analysis)); break;
            case SweepColumn::Kind::status:
                if (analysis.trim && analysis.trim->status != TrimStatus::ok) {
                    std::string field;
                    append_csv_field(field, status_text(analysis), separator_);
                    out.append(field);
                } else {
                    out.append("ok");
                }
                break;
        }
    }
    out.push_back('\n');
}

void SweepFormatter::json_row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices) {
    auto json_number = [&](double x) {
        if (std::isfinite(x))
            out.commit(number(out.reserve(max_number_chars), x));
        else
            out.append("null");
    };
    out.append("{");
    for (std::size_t j = 0; j < columns_.size(); ++j) {
        const SweepColumn& c = columns_[j];
        if (j > 0) out.append(",");
        out.append(json_keys_[j]);
        switch (c.kind) {
            case SweepColumn::Kind::number:
                if (const Value v = c.value(analysis))
                    json_number(*v);
                else
                    out.append("null");
                break;
            case SweepColumn::Kind::varied: {
                const SweepAxis& axis = axes_[c.axis];
                const std::size_t i = indices[c.axis];
                if (axis.range)
                    json_number(axis.range->at(i) * axis.to_si);
                else if (const double* x = std::get_if<double>(&axis.shown[i]))
                    json_number(*x);
                else if (const std::string* s = std::get_if<std::string>(&axis.shown[i]))
                    out.append(json_string(*s));
                break;
            }
            case SweepColumn::Kind::name: out.append(name_field(analysis)); break;
            case SweepColumn::Kind::status:
                if (analysis.trim && analysis.trim->status != TrimStatus::ok)
                    out.append(json_string(status_text(analysis)));
                else
                    out.append("\"ok\"");
                break;
        }
    }
    out.append("}\n");
}

void SweepFormatter::end_block(TextBuffer& out, bool first) {
    if (options_.format != SweepFormat::table || block_.rows.empty()) return;
    if (!first) out.append("\n");
    out.append(to_text(block_, options_.precision.value_or(6)));
    block_.rows.clear();
}

}  // namespace phugoid::io
