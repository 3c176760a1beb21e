// The rows of phugoid sweep as CSV, aligned text or JSON lines, written block by block into a
// caller's buffer: the columns of columns.hpp (so a row equals the CSV row of `phugoid analyze`
// at the same point), each read by its function pointer, and numbers formatted without
// allocating (io/fast_number/).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis.hpp"
#include "io/columns.hpp"
#include "io/fast_number/fast_number.hpp"
#include "io/number_format.hpp"
#include "io/sweep_spec.hpp"

namespace phugoid::io {

// A growable character buffer that is not zero-filled as it grows (std::string::resize would).
class TextBuffer {
public:
    // Room for n more characters at the returned pointer; commit() what was written.
    char* reserve(std::size_t n) {
        if (capacity_ - size_ < n) grow(n);
        return data_.get() + size_;
    }
    void commit(const char* end) { size_ = static_cast<std::size_t>(end - data_.get()); }
    void push_back(char c) {
        *reserve(1) = c;
        ++size_;
    }
    void append(std::string_view text) {
        char* p = reserve(text.size());
        text.copy(p, text.size());
        size_ += text.size();
    }
    const char* data() const { return data_.get(); }
    std::size_t size() const { return size_; }
    std::size_t capacity() const { return capacity_; }
    void clear() { size_ = 0; }

private:
    void grow(std::size_t n);
    std::unique_ptr<char[]> data_;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
};

struct SweepColumn {
    std::string name;
    const Column* column = nullptr;  // null for a varied key
    std::size_t axis = 0;            // a varied key: the index of its --vary
    bool in_unit = false;            // a varied key: the value in the unit of its --vary, not SI
    // A column of the registry read as a number (Column::number).
    bool reads_number() const { return column != nullptr && column->number != nullptr; }
};

// The columns of a sweep: one per varied key (named by the key; a key varied with a unit has a
// second, "<key>_<unit>", with the value in that unit), then those of columns(),
// or the ones `selection` names, in its order. Throws InputError (located at --columns) for a name
// that is neither, with the nearest name suggested.
// `full_model`: the base case has pitch data or stability derivatives (the full-model columns apply).
std::vector<SweepColumn> sweep_columns(const std::vector<SweepAxis>& axes, const std::vector<std::string>& selection,
                                       bool full_model = false);
// Whether the full-model columns apply to a case (it has pitch data or stability derivatives).
bool full_model_case(const Case& c);

enum class SweepFormat { csv, tsv, table, json_lines };  // tsv: CSV's rows with tabs

struct SweepFormatOptions {
    SweepFormat format = SweepFormat::csv;
    std::optional<int> precision;  // significant digits; shortest round-trip when absent (table: 6)
    bool header = true;
    bool decimal_comma = false;    // CSV: ';' between fields, ',' as the decimal mark, a field with a ',' quoted
};

// Formats rows; one per thread, since a table block is gathered before it is aligned.
class SweepFormatter {
public:
    SweepFormatter(std::vector<SweepColumn> columns, SweepFormatOptions options, std::span<const SweepAxis> axes);

    // CSV and TSV: the header row (unless options.header is false); the other formats: nothing (a
    // table has a header over each block, JSON lines name every field).
    void header(TextBuffer& out) const;
    // One point: the Analysis at the values `indices` of the axes.
    void row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices);
    // Consecutive points: analyses[k] at the values indices[k * n .. (k + 1) * n) of the n axes.
    void rows(TextBuffer& out, std::span<const Analysis> analyses, std::span<const std::size_t> indices);
    // Ends a block of rows: a table aligns and writes it (with its header and a blank line
    // between blocks: `first` tells whether it is the first); CSV and JSON rows are already out.
    void end_block(TextBuffer& out, bool first);
    // The parts of the full analysis the columns read (analyze_summary's full_parts).
    FullParts full_parts() const;

private:
    // The CSV or JSON form of a text column's value, escaped once per distinct value.
    struct TextCache {
        std::string raw, field, scratch;
        bool valid = false;
    };
    // A CSV number column's last value: a field equal to the one above it (an outer axis of the
    // grid, and what depends on it alone, such as rho_H_per_m over altitude) is copied from a
    // text kept at its second occurrence, rather than formatted again; the text is the same.
    struct LastNumber {
        std::uint64_t bits = 0;  // the column's last value (+0 before the first)
        std::size_t length = 0;  // text holds its text (0: not yet)
        char text[max_number_chars]{};
        // write_text(at) writes x at `at` and returns its end.
        template <class WriteText>
        char* write(char* p, double x, WriteText write_text);
    };

    char* number(char* p, double x) const;
    std::string_view text_field(std::size_t j, const Analysis& analysis);
    // `quote_commas`: the decimal-comma CSV, whose fields with a ',' are quoted; a template
    // argument, so that the plain CSV's loop is the one it was.
    template <bool quote_commas>
    void csv_rows(TextBuffer& out, std::span<const Analysis> analyses, std::span<const std::size_t> indices,
                  std::size_t n_axes);
    template <bool quote_commas>
    void csv_axis_number(TextBuffer& out, double x) const;
    void json_row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices);

    std::vector<SweepColumn> columns_;
    SweepFormatOptions options_;
    std::span<const SweepAxis> axes_;
    SignificantWriter significant_ = nullptr;  // for options.precision
    std::optional<SignificantBatch> batch_;     // CSV with a precision of 1..9: the numbers of a batch of rows
    char separator_ = ',';
    char decimal_mark_ = '.';
    std::vector<std::string> json_keys_;  // "\"name\":" for each column
    std::vector<TextCache> text_;         // one per column (used by text columns)
    std::vector<LastNumber> last_;        // one per column (used by number columns in CSV)
    std::vector<double> values_;          // CSV: the number columns' values over a batch of rows
    std::vector<unsigned char> present_;  // and whether each exists
    Table block_;                         // table: the rows of the current block
};

}  // namespace phugoid::io
