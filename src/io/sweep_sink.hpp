// Where the rows of a sweep stream to (standard output or an --output file), and the progress
// shown on a terminal meanwhile.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "core/case.hpp"
#include "core/sweep.hpp"
#include "io/atomic_file.hpp"

namespace phugoid::io {

// The reader of standard output has gone (`phugoid sweep ... | head`): the sweep stops quietly.
struct BrokenPipe {};

class SweepSink {
public:
    virtual ~SweepSink() = default;
    // Throws IoError on failure, BrokenPipe when the reader has gone.
    virtual void write(const char* data, std::size_t size) = 0;
    // The output is complete (the file renamed over the target).
    virtual void finish() = 0;
};

class StreamSink final : public SweepSink {
public:
    explicit StreamSink(std::ostream& out) : out_(out) {}
    void write(const char* data, std::size_t size) override;
    void finish() override;

private:
    void check();
    std::ostream& out_;
};

// The --output file, through an AtomicFile: a failed or interrupted sweep leaves the previous file.
class FileSink final : public SweepSink {
public:
    explicit FileSink(std::string path) : file_(std::move(path)) {}
    void write(const char* data, std::size_t size) override { file_.write(data, size); }
    // No fsync(): the rename alone makes the file atomic for a failed run (the contract), and
    // waiting for the disk would be 40 % of bench-sweep's run (tests/benchmarks/README.md).
    void finish() override { file_.commit(false); }

private:
    AtomicFile file_;
};

// The --output file, or `out` for an empty path.
std::unique_ptr<SweepSink> sweep_sink(const std::string& path, std::ostream& out);

// --shard K/N: the K-th of N contiguous blocks of the points, so that the shards' outputs
// concatenated in order (the header from shard 1 only) are the whole sweep's, byte for byte.
struct Shard {
    std::size_t k = 1;
    std::size_t n = 1;
};

// Parses "K/N" with 1 <= K <= N <= 1000000. Throws InputError located at --shard:1:column.
Shard parse_shard(std::string_view text);

// The points [first, last) of shard K/N of `points`: blocks of points / N, the first points % N
// of them one longer (so with fewer points than shards the last shards are empty).
std::pair<std::size_t, std::size_t> shard_points(const Shard& shard, std::size_t points);

// The time left from the time elapsed and the fraction done (0 < fraction <= 1), as
// "2.1 s" (below 9.95 s), "42 s", "3 min 05 s" or "2 h 07 min", rounded to the unit shown last.
std::string format_time_left(double elapsed_s, double fraction);

// "phugoid sweep:  45% (450000 of 1000000 points), 2.1 s left" (no time left before any point).
std::string progress_text(std::size_t done, std::size_t total, double elapsed_s);

// progress_text() on a terminal's standard error, at most every 0.5 s; err null: nothing shown.
class Progress {
public:
    Progress(std::ostream* err, std::size_t total) : err_(err), total_(total) {}
    void update(std::size_t done);
    // Erases the line, if one was shown.
    void clear();

private:
    std::ostream* err_;
    std::size_t total_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    std::chrono::steady_clock::time_point last_ = start_;
    bool shown_ = false;
};

struct SweepAxis;
class SweepFormatter;
struct TrimCaveatTally;

// The sweep of base over the axes (the points [first, last) of grid), its rows formatted by copies of formatter
// on up to `threads` threads and written to sink in order, the header first; then the progress
// line cleared and the sink finished. Returns the number of points without trim; `caveats`, if
// given, gets the points whose trim has caveats (trim_warnings.hpp). Throws what the sink throws
// (IoError, BrokenPipe) and what a point throws.
std::size_t stream_sweep(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                         std::pair<std::size_t, std::size_t> points, const SweepFormatter& formatter,
                         std::size_t threads, SweepSink& sink, Progress& progress,
                         TrimCaveatTally* caveats = nullptr);
// All the points of grid.
inline std::size_t stream_sweep(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                                const SweepFormatter& formatter, std::size_t threads, SweepSink& sink,
                                Progress& progress) {
    return stream_sweep(base, axes, grid, {0, grid.size()}, formatter, threads, sink, progress);
}

// The caveats of the trims of the points [first, last) of grid, by the atmosphere and the trim
// alone (no linear model, no modes, nothing written), on up to `threads` threads: for --strict,
// under which a caveat is an error before any row is written.
TrimCaveatTally sweep_trim_caveats(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                                   std::pair<std::size_t, std::size_t> points, std::size_t threads);

}  // namespace phugoid::io
