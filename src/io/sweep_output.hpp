// The rows of phugoid sweep as CSV, aligned text or JSON lines, written block by block into a
// caller's buffer: the columns of summary_columns() (so a row equals the CSV row of
// `phugoid analyze` at the same point), read in one pass (read_summary_numbers) instead of through
// std::function and Cell, and numbers formatted without allocating (fast_number.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/analysis.hpp"
#include "io/fast_number.hpp"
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
    void clear() { size_ = 0; }

private:
    void grow(std::size_t n);
    std::unique_ptr<char[]> data_;
    std::size_t size_ = 0;
    std::size_t capacity_ = 0;
};

// The numeric columns of summary_columns() (all but name and status), read from an Analysis in
// one pass rather than through its std::function extractors: value[i] is column i's number when
// bit i of `present` is set, else the column is empty (exactly where summary_columns() gives an
// empty cell; the tests compare the two on every column).
struct SummaryNumbers {
    static constexpr std::size_t count = 26;
    std::array<double, count> value{};
    std::uint32_t present = 0;

    std::optional<double> operator[](std::size_t i) const {
        return (present >> i & 1U) != 0 ? std::optional(value[i]) : std::nullopt;
    }
};
void read_summary_numbers(const Analysis& analysis, SummaryNumbers& out);
// The index in SummaryNumbers of a numeric column of summary_columns(), or empty.
std::optional<std::size_t> summary_number_index(std::string_view column);

struct SweepColumn {
    enum class Kind { varied, number, name, status };
    std::string name;
    Kind kind = Kind::number;
    std::size_t axis = 0;  // Kind::varied: the index of its --vary
    std::size_t index = 0; // Kind::number: its index in SummaryNumbers
};

// The columns of a sweep: one per varied key (named by the key), then those of summary_columns(),
// or the ones `selection` names, in its order. Throws InputError (located at --columns) for a name
// that is neither, with the nearest name suggested.
std::vector<SweepColumn> sweep_columns(const std::vector<SweepAxis>& axes, const std::vector<std::string>& selection);

enum class SweepFormat { csv, table, json_lines };

struct SweepFormatOptions {
    SweepFormat format = SweepFormat::csv;
    std::optional<int> precision;  // significant digits; shortest round-trip when absent (table: 6)
    bool header = true;
    bool decimal_comma = false;    // CSV: ';' between fields, ',' as the decimal mark
};

// Formats rows; one per thread, since a table block is gathered before it is aligned.
class SweepFormatter {
public:
    SweepFormatter(std::vector<SweepColumn> columns, SweepFormatOptions options, std::span<const SweepAxis> axes);

    // CSV: the header row (unless options.header is false); the other formats: nothing (a table
    // has a header over each block, JSON lines name every field).
    void header(TextBuffer& out) const;
    // One point: the Analysis at the values `indices` of the axes.
    void row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices);
    // Ends a block of rows: a table aligns and writes it (with its header and a blank line
    // between blocks: `first` tells whether it is the first); CSV and JSON rows are already out.
    void end_block(TextBuffer& out, bool first);

private:
    char* number(char* p, double x) const;
    void csv_row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices);
    void json_row(TextBuffer& out, const Analysis& analysis, std::span<const std::size_t> indices);
    const std::string& name_field(const Analysis& analysis);

    std::vector<SweepColumn> columns_;
    SweepFormatOptions options_;
    std::span<const SweepAxis> axes_;
    SignificantWriter significant_ = nullptr;  // for options.precision
    char separator_ = ',';
    char decimal_mark_ = '.';
    std::vector<std::string> json_keys_;  // "\"name\":" for each column
    SummaryNumbers numbers_;              // of the current row
    std::string name_raw_, name_field_;   // the last name seen and its CSV or JSON form
    Table block_;                         // table: the rows of the current block
};

}  // namespace phugoid::io
