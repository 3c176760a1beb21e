#include "io/sweep_output.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/fast_number/fast_number.hpp"
#include "io/input_error.hpp"
#include "io/render.hpp"

namespace phugoid::io {
namespace {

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

bool full_model_case(const Case& c) {
    return c.stability_derivatives || c.dimensional_derivatives || (c.aircraft && c.aircraft->pitch);
}

std::vector<SweepColumn> sweep_columns(const std::vector<SweepAxis>& axes, const std::vector<std::string>& selection,
                                       bool full_model) {
    std::vector<SweepColumn> all;
    for (std::size_t k = 0; k < axes.size(); ++k) {
        all.push_back({axes[k].key.path(), nullptr, k});
        if (axes[k].has_unit_column()) all.push_back({axes[k].unit_column_name(), nullptr, k, true});
    }
    for (const Column& c : columns(full_model)) all.push_back({std::string(c.name), &c, 0});
    if (selection.empty()) return all;

    std::vector<std::string> names;
    for (const SweepColumn& c : all) names.push_back(c.name);
    std::vector<SweepColumn> chosen;
    for (const std::string& name : selection) {
        const auto it = std::find_if(all.begin(), all.end(), [&](const SweepColumn& c) { return c.name == name; });
        if (it == all.end()) {
            if (const Column* c = find_column(name); c != nullptr && c->full_model)
                throw InputError({"--columns", 0, 0}, "",
                                 fmt::format("{} is a full-model column: the case has no pitch data (aircraft.chord, "
                                             "pitch_inertia, Cm_alpha, Cm_q) and no stability_derivatives",
                                             in_quotes(name)));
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
    if (options_.format == SweepFormat::tsv) {
        separator_ = '\t';
    } else if (options_.decimal_comma) {
        separator_ = ';';
        decimal_mark_ = ',';
    }
    const bool delimited = options_.format == SweepFormat::csv || options_.format == SweepFormat::tsv;
    if (options_.precision) significant_ = significant_writer(*options_.precision);
    if (delimited && options_.precision && *options_.precision >= 1 && *options_.precision <= 9)
        batch_.emplace(*options_.precision);
    for (const SweepColumn& c : columns_) json_keys_.push_back(json_string(c.name) + ':');
    text_.resize(columns_.size());
    last_.resize(columns_.size());
    if (options_.header) {
        for (const SweepColumn& c : columns_) block_.header.push_back(c.name);
    }
}

FullParts SweepFormatter::full_parts() const {
    FullParts parts = full_part_none;
    for (const SweepColumn& c : columns_)
        if (c.column != nullptr) parts |= c.column->full_parts;
    return parts;
}

namespace {

char* write_number(char* p, double x, SignificantWriter significant, char decimal_mark) {
    return significant != nullptr ? significant(p, x, decimal_mark) : write_shortest(p, x, decimal_mark);
}

}  // namespace

// The text is made only once a value repeats (a first value of +0, whose bits are the initial
// ones, takes that path at once), and copied whole (a fixed max_number_chars, of which `length`
// count): copying a number just written to `p` would read it back before its stores have left
// the core, a store-forwarding stall.
template <class WriteText>
char* SweepFormatter::LastNumber::write(char* p, double x, WriteText write_text) {
    const auto b = std::bit_cast<std::uint64_t>(x);
    if (b != bits) {
        bits = b;
        length = 0;
        return write_text(p);
    }
    if (length == 0) length = static_cast<std::size_t>(write_text(text) - text);
    std::memcpy(p, text, sizeof text);
    return p + length;
}

char* SweepFormatter::number(char* p, double x) const { return write_number(p, x, significant_, decimal_mark_); }

void SweepFormatter::header(TextBuffer& out) const {
    if ((options_.format != SweepFormat::csv && options_.format != SweepFormat::tsv) || !options_.header) return;
    std::string line;
    for (std::size_t j = 0; j < columns_.size(); ++j) {
        if (j > 0) line += separator_;
        append_csv_field(line, columns_[j].name, separator_);
    }
    line += '\n';
    out.append(line);
}

std::string_view SweepFormatter::text_field(std::size_t j, const Analysis& analysis) {
    TextCache& cache = text_[j];
    const std::string_view raw = columns_[j].column->text(analysis, cache.scratch);
    if (!cache.valid || raw != cache.raw) {
        cache.raw.assign(raw);
        cache.field.clear();
        const bool numeric = !cache.raw.empty() && std::all_of(cache.raw.begin(), cache.raw.end(), [](char ch) {
            return ch >= '0' && ch <= '9';
        });
        if (options_.format == SweepFormat::json_lines && numeric && columns_[j].column->json_number_when_numeric)
            cache.field = cache.raw;
        else if (options_.format == SweepFormat::json_lines)
            cache.field = cache.raw.empty() ? std::string("null") : json_string(cache.raw);  // as CSV's empty field
        else
            append_csv_field(cache.field, cache.raw, separator_);
        cache.valid = true;
    }
    return cache.field;
}

void SweepFormatter::row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices) {
    rows(out, std::span(&analysis, 1), indices);
}

void SweepFormatter::rows(TextBuffer& out, std::span<const Analysis> analyses, std::span<const std::size_t> indices) {
    const std::size_t n_axes = analyses.empty() ? 0 : indices.size() / analyses.size();
    if (options_.format == SweepFormat::csv || options_.format == SweepFormat::tsv) {
        if (decimal_mark_ == ',')
            csv_rows<true>(out, analyses, indices, n_axes);
        else
            csv_rows<false>(out, analyses, indices, n_axes);
        return;
    }
    for (std::size_t k = 0; k < analyses.size(); ++k) {
        const std::span<const std::size_t> at = indices.subspan(k * n_axes, n_axes);
        if (options_.format == SweepFormat::json_lines) {
            json_row(out, analyses[k], at);
            continue;
        }
        std::vector<Cell>& cells = block_.rows.emplace_back();
        for (const SweepColumn& c : columns_) {
            if (c.column == nullptr && c.in_unit)
                cells.emplace_back(std::in_place_type<double>, axes_[c.axis].in_unit(at[c.axis]));
            else if (c.column == nullptr)
                cells.push_back(axes_[c.axis].column(at[c.axis]));
            else
                cells.push_back(column_cell(*c.column, analyses[k]));
        }
    }
}

namespace {

// The decimal-comma CSV's number, written at p + 1: in quotes when it holds the decimal comma
// ("0,015"), else moved back to p (a whole number, "200"; "1e+21"). Returns the field's end. Written
// after the opening quote's place, so that the usual number, with a comma, is not moved; the
// comma, if any, is the first character after the sign and the leading digits, so the scan stops
// there (a memchr over the whole text was dear: tests/benchmarks/README.md).
inline char* quote_if_comma(char* p, char* end) {
    const char* q = p + 1 + (p[1] == '-' ? 1 : 0);
    while (q < end && static_cast<unsigned char>(*q - '0') < 10) ++q;
    if (q < end && *q == ',') {
        *p = '"';
        *end = '"';
        return end + 1;
    }
    std::memmove(p, p + 1, static_cast<std::size_t>(end - (p + 1)));
    return end - 1;
}

}  // namespace

template <bool quote_commas>
void SweepFormatter::csv_axis_number(TextBuffer& out, double x) const {
    if constexpr (quote_commas) {
        char* const p = out.reserve(max_number_chars + 2);
        out.commit(quote_if_comma(p, number(p + 1, x)));
    } else {
        out.commit(number(out.reserve(max_number_chars), x));
    }
}

template <bool quote_commas>
void SweepFormatter::csv_rows(TextBuffer& out, std::span<const Analysis> analyses, std::span<const std::size_t> indices,
                              std::size_t n_axes) {
    // The number columns are read first, a column at a time over the rows (one call of a
    // column's batch reader, where row by row each value took a call of a different reader), into
    // values_[j * count + k].
    const std::span<const SweepColumn> columns = columns_;
    const std::size_t count = analyses.size();
    values_.resize(columns.size() * count);
    present_.resize(columns.size() * count);
    for (std::size_t j = 0; j < columns.size(); ++j)
        if (columns[j].reads_number()) columns[j].column->numbers(analyses, &values_[j * count], &present_[j * count]);
    // Room for every field as a number and its separator, reserved once per row: the number
    // columns are then written straight through `p` (the others through `out`, with the room
    // reserved again). The members the loop reads are copied first: stores through a char*
    // could alias them, and the compiler would load them again after every field.
    const char separator = separator_;
    const SignificantWriter significant = significant_;
    const char decimal_mark = decimal_mark_;
    // With a precision of 1..9, every number of the batch is prepared at once (vectorized).
    SignificantBatch* const batch = batch_ ? &*batch_ : nullptr;
    if (batch != nullptr) batch->prepare(values_);
    LastNumber* const last = last_.data();
    const double* const values = values_.data();
    const unsigned char* const present = present_.data();
    // (A quoted number takes its two quotes more.)
    const std::size_t room = columns.size() * (max_number_chars + 1 + (quote_commas ? 2 : 0)) + 1;
    for (std::size_t k = 0; k < count; ++k) {
        const std::span<const std::size_t> at = indices.subspan(k * n_axes, n_axes);
        char* p = out.reserve(room);
        for (std::size_t j = 0; j < columns.size(); ++j) {
            const SweepColumn& c = columns[j];
            if (j > 0) *p++ = separator;
            if (c.reads_number()) {
                const std::size_t i = j * count + k;
                if (present[i] != 0) {
                    const auto write_text = [&](char* to) {
                        return batch != nullptr ? batch->write(to, i, decimal_mark)
                                                : write_number(to, values[i], significant, decimal_mark);
                    };
                    if constexpr (quote_commas)
                        p = quote_if_comma(p, last[j].write(p + 1, values[i], write_text));
                    else
                        p = last[j].write(p, values[i], write_text);
                }
                continue;
            }
            out.commit(p);
            if (c.column != nullptr) {
                out.append(text_field(j, analyses[k]));
            } else {
                const SweepAxis& axis = axes_[c.axis];
                const std::size_t i = at[c.axis];
                if (c.in_unit) {
                    csv_axis_number<quote_commas>(out, axis.in_unit(i));
                } else if (axis.range) {
                    csv_axis_number<quote_commas>(out, axis.range->at(i) * axis.to_si);
                } else if (const double* x = std::get_if<double>(&axis.shown[i])) {
                    csv_axis_number<quote_commas>(out, *x);
                } else if (const std::string* s = std::get_if<std::string>(&axis.shown[i])) {
                    std::string field;
                    append_csv_field(field, *s, separator_);
                    out.append(field);
                }
            }
            p = out.reserve(room);
        }
        *p++ = '\n';
        out.commit(p);
    }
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
        if (c.column == nullptr) {
            const SweepAxis& axis = axes_[c.axis];
            const std::size_t i = indices[c.axis];
            if (c.in_unit)
                json_number(axis.in_unit(i));
            else if (axis.range)
                json_number(axis.range->at(i) * axis.to_si);
            else if (const double* x = std::get_if<double>(&axis.shown[i]))
                json_number(*x);
            else if (const std::string* s = std::get_if<std::string>(&axis.shown[i]))
                out.append(json_string(*s));
        } else if (c.column->number != nullptr) {
            if (double x = 0.0; c.column->number(analysis, x))
                json_number(x);
            else
                out.append("null");
        } else {
            out.append(text_field(j, analysis));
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
