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

// The numeric columns of summary_columns(), in its order.
constexpr std::array<std::string_view, SummaryNumbers::count> number_names{
    "altitude_m", "speed_mps", "mach", "density_kg_m3", "rho_H_per_m", "alpha_deg", "CL", "CD", "thrust_N",
    "E_prime", "n_V", "n_rho", "A1", "A2", "A3", "s1", "a", "b", "period_s", "damping_ratio", "time_to_half_s",
    "s1_approx", "a_approx", "b_approx", "period_approx_s", "period_lanchester_s"};
enum Number : std::size_t {
    altitude_m, speed_mps, mach, density_kg_m3, rho_H_per_m, alpha_deg, CL, CD, thrust_N, E_prime, n_V, n_rho,
    A1, A2, A3, s1, a, b, period_s, damping_ratio, time_to_half_s, s1_approx, a_approx, b_approx,
    period_approx_s, period_lanchester_s
};

std::string suggestion(std::string_view word, const std::vector<std::string>& names) {
    return did_you_mean(word, std::vector<std::string_view>(names.begin(), names.end()));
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

// Mirrors the extractors of summary_columns() (render_analysis.cpp), column by column.
void read_summary_numbers(const Analysis& an, SummaryNumbers& out) {
    out.present = 0;
    auto set = [&](Number i, double x) {
        out.value[i] = x;
        out.present |= std::uint32_t{1} << i;
    };
    auto set_if = [&](Number i, const std::optional<double>& x) {
        if (x) set(i, *x);
    };
    if (an.atmosphere) {
        set(altitude_m, an.atmosphere->altitude_m);
        set(density_kg_m3, an.atmosphere->density_kg_m3);
        set(rho_H_per_m, an.atmosphere->rho_H_per_m);
    }
    if (an.trim) {
        const TrimResult& t = *an.trim;
        set(speed_mps, t.speed_mps);
        set(mach, t.mach);
        if (t.status == TrimStatus::ok || t.status == TrimStatus::alpha_above_max) set(alpha_deg, t.alpha_rad * rad_to_deg);
        if (t.status == TrimStatus::ok) {
            set(CL, t.CL);
            set(CD, t.CD);
            set(thrust_N, t.thrust_N);
            set(E_prime, t.E_prime);
        }
    } else if (an.model) {
        set(speed_mps, an.model->speed_mps);
    }
    if (an.engine) {
        set(n_V, an.engine->n_V);
        set(n_rho, an.engine->n_rho);
    }
    if (!an.ok()) return;
    set(A1, an.characteristic.A1);
    set(A2, an.characteristic.A2);
    set(A3, an.characteristic.A3);
    set(s1, an.roots.s1);
    if (an.roots.kind == RootsKind::oscillatory) {
        set(a, an.roots.a);
        set(b, an.roots.b);
    }
    set_if(period_s, an.modes.period_s);
    set_if(damping_ratio, an.modes.damping_ratio);
    set_if(time_to_half_s, an.modes.time_to_half_s);
    set_if(s1_approx, an.approximations.s1.approx);
    set_if(a_approx, an.approximations.a.approx);
    set_if(b_approx, an.approximations.b.approx);
    set_if(period_approx_s, an.approximations.period_s.approx);
    set_if(period_lanchester_s, an.approximations.period_lanchester_s.approx);
}

std::optional<std::size_t> summary_number_index(std::string_view column) {
    for (std::size_t i = 0; i < number_names.size(); ++i) {
        if (number_names[i] == column) return i;
    }
    return std::nullopt;
}

std::vector<SweepColumn> sweep_columns(const std::vector<SweepAxis>& axes, const std::vector<std::string>& selection) {
    std::vector<SweepColumn> all;
    for (std::size_t k = 0; k < axes.size(); ++k) all.push_back({axes[k].key.path(), SweepColumn::Kind::varied, k, 0});
    for (const SummaryColumn& c : summary_columns()) {
        SweepColumn column{std::string(c.name), SweepColumn::Kind::number, 0, 0};
        if (c.name == "name") {
            column.kind = SweepColumn::Kind::name;
        } else if (c.name == "status") {
            column.kind = SweepColumn::Kind::status;
        } else if (const auto index = summary_number_index(c.name)) {
            column.index = *index;
        } else {
            continue;  // a column added to summary_columns() needs its reader above (the tests check)
        }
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
    read_summary_numbers(analysis, numbers_);
    std::vector<Cell>& cells = block_.rows.emplace_back();
    for (const SweepColumn& c : columns_) {
        switch (c.kind) {
            case SweepColumn::Kind::varied: cells.push_back(axes_[c.axis].column(indices[c.axis])); break;
            case SweepColumn::Kind::number: cells.push_back(cell(numbers_[c.index])); break;
            case SweepColumn::Kind::name: cells.emplace_back(analysis.name); break;
            case SweepColumn::Kind::status: cells.emplace_back(status_text(analysis)); break;
        }
    }
}

void SweepFormatter::csv_row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices) {
    read_summary_numbers(analysis, numbers_);
    bool first = true;
    for (const SweepColumn& c : columns_) {
        if (!first) out.push_back(separator_);
        first = false;
        switch (c.kind) {
            case SweepColumn::Kind::number:
                if ((numbers_.present >> c.index & 1U) != 0)
                    out.commit(number(out.reserve(max_number_chars), numbers_.value[c.index]));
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
    read_summary_numbers(analysis, numbers_);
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
                if (const std::optional<double> v = numbers_[c.index])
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
