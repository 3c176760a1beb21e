#include "io/sweep_sink.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <ostream>
#include <vector>

#include <fmt/format.h>

#include "core/analysis.hpp"
#include "core/sweep_runner.hpp"
#include "io/input_error.hpp"
#include "io/sweep_output.hpp"
#include "io/sweep_spec.hpp"
#include "io/trim_warnings.hpp"

namespace phugoid::io {

void StreamSink::write(const char* data, std::size_t size) {
    errno = 0;
    out_.write(data, static_cast<std::streamsize>(size));
    check();
}

void StreamSink::finish() {
    errno = 0;
    out_.flush();
    check();
}

void StreamSink::check() {
    if (out_) return;
    if (errno == EPIPE) throw BrokenPipe{};
    throw IoError("cannot write to standard output" + (errno != 0 ? ": " + system_error_text(errno) : ""));
}

std::unique_ptr<SweepSink> sweep_sink(const std::string& path, std::ostream& out) {
    if (path.empty()) return std::make_unique<StreamSink>(out);
    return std::make_unique<FileSink>(path);
}

Shard parse_shard(std::string_view text) {
    constexpr std::size_t max_shards = 1000000;
    const auto fail = [&](std::size_t column, std::string_view what) -> Shard {
        throw InputError({"--shard", 1, static_cast<int>(column) + 1}, "",
                         fmt::format("{}, got {} (expected K/N with 1 <= K <= N <= {}, such as 2/8)", what,
                                     in_quotes(text), max_shards));
    };
    const std::size_t slash = text.find('/');
    if (slash == std::string_view::npos) return fail(0, "no '/' between K and N");
    const auto integer = [&](std::string_view digits, std::size_t column, std::string_view name) {
        std::size_t value = 0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (digits.empty() || error != std::errc{} || end != digits.data() + digits.size() || value > max_shards)
            fail(column, fmt::format("{} is not a whole number from 1 to {}", name, max_shards));
        return value;
    };
    Shard shard;
    shard.k = integer(text.substr(0, slash), 0, "K");
    shard.n = integer(text.substr(slash + 1), slash + 1, "N");
    if (shard.n == 0) fail(slash + 1, "N is 0");
    if (shard.k == 0) fail(0, "K is 0 (shards count from 1)");
    if (shard.k > shard.n) fail(0, fmt::format("shard {} of only {}", shard.k, shard.n));
    return shard;
}

std::pair<std::size_t, std::size_t> shard_points(const Shard& shard, std::size_t points) {
    const std::size_t size = points / shard.n, longer = points % shard.n;
    const auto first = [&](std::size_t k) { return k * size + std::min(k, longer); };
    return {first(shard.k - 1), first(shard.k)};
}

std::string format_time_left(double elapsed_s, double fraction) {
    const double left_s = elapsed_s * (1.0 - fraction) / fraction;
    if (left_s < 9.95) return fmt::format("{:.1f} s", std::max(left_s, 0.0));
    if (const long long s = std::llround(left_s); s < 60) return fmt::format("{} s", s);
    else if (s < 3600) return fmt::format("{} min {:02d} s", s / 60, s % 60);
    const long long minutes = std::llround(left_s / 60.0);
    return fmt::format("{} h {:02d} min", minutes / 60, minutes % 60);
}

std::string progress_text(std::size_t done, std::size_t total, double elapsed_s) {
    std::string text = fmt::format("phugoid sweep: {:3d}% ({} of {} points)", total > 0 ? done * 100 / total : 100,
                                   done, total);
    if (done > 0 && total > 0) {
        text += ", " + format_time_left(elapsed_s, static_cast<double>(done) / static_cast<double>(total)) + " left";
    }
    return text;
}

void Progress::update(std::size_t done) {
    if (err_ == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    const double elapsed_s = std::chrono::duration<double>(now - start_).count();
    // Erased to the end: the line may be shorter than the last one.
    *err_ << '\r' << progress_text(done, total_, elapsed_s) << "\033[K" << std::flush;
    shown_ = true;
}

void Progress::clear() {
    if (err_ != nullptr && shown_) *err_ << "\r\033[K" << std::flush;
}

// Points are computed a batch at a time, then written: the computation and the number formatting
// each run in a loop of their own, which keeps each one's branches predictable; 16 analyses stay
// in the core's cache (the sizes measured: tests/benchmarks/README.md).
constexpr std::size_t batch = 16;

std::size_t stream_sweep(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                         std::pair<std::size_t, std::size_t> points, const SweepFormatter& formatter,
                         std::size_t threads, SweepSink& sink, Progress& progress, TrimCaveatTally* caveats) {
    std::atomic<std::size_t> failures{0};
    std::mutex caveats_mutex;
    const FullParts full_parts = formatter.full_parts();
    // Each thread has its own copy of the case, the formatter and an atmosphere cache.
    auto make_worker = [&] {
        return [&, point = base, rows = formatter, analyses = std::vector<Analysis>(batch),
                atmospheres = AtmosphereCache{}, indices = std::vector<std::size_t>{},
                applied = std::vector<std::size_t>{}, batch_indices = std::vector<std::size_t>(batch * axes.size()),
                largest = std::size_t{0}](const SweepChunk& chunk, TextBuffer& text) mutable {
            std::size_t failed = 0;
            TrimCaveatTally found;
            text.clear();
            // A buffer never used (a slot's first) gets the room of the largest chunk so far and an
            // eighth more at once, rather than doubling up to it: each doubling copied into fresh
            // pages, and a page's first touch is dear (tests/benchmarks/README.md).
            if (text.capacity() == 0) text.reserve(largest + largest / 8);
            grid.indices(chunk.begin, indices);
            const std::size_t n_axes = axes.size();
            for (std::size_t first = chunk.begin; first < chunk.end; first += batch) {
                const std::size_t count = std::min(batch, chunk.end - first);
                for (std::size_t k = 0; k < count; ++k) {
                    // The axes from the first whose index changed on (the last axis moves fastest):
                    // the later ones are set again too, so that were two keys to overlap the later
                    // --vary would still win, as when every axis is set (speed and Mach, the one
                    // such pair, may not be varied together: parse_axes).
                    std::size_t from = 0;
                    if (applied.size() == n_axes)
                        while (from < n_axes && applied[from] == indices[from]) ++from;
                    for (std::size_t a = from; a < n_axes; ++a) axes[a].set(point, indices[a]);
                    applied = indices;
                    analyze_summary(point, analyses[k], atmospheres.at(point), full_parts);
                    if (analyses[k].status != AnalysisStatus::ok) ++failed;
                    if (analyses[k].trim) found.add(*analyses[k].trim, first + k);
                    std::ranges::copy(indices, batch_indices.begin() + static_cast<std::ptrdiff_t>(k * n_axes));
                    grid.next(indices);
                }
                rows.rows(text, std::span<const Analysis>(analyses).first(count),
                          std::span<const std::size_t>(batch_indices).first(count * n_axes));
            }
            rows.end_block(text, chunk.index == 0);
            largest = std::max(largest, text.size());
            failures += failed;
            if (caveats != nullptr && found.any()) {
                const std::lock_guard<std::mutex> lock(caveats_mutex);
                caveats->merge(found);
            }
        };
    };
    auto write_chunk = [&](const SweepChunk& chunk, const TextBuffer& text) {
        sink.write(text.data(), text.size());
        progress.update(chunk.end - points.first);
    };
    TextBuffer header;
    formatter.header(header);
    sink.write(header.data(), header.size());
    try {
        run_ordered<TextBuffer>(points.first, points.second, threads, make_worker, write_chunk);
    } catch (...) {
        progress.clear();
        throw;
    }
    progress.clear();
    sink.finish();
    return failures;
}

TrimCaveatTally sweep_trim_caveats(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                                   std::pair<std::size_t, std::size_t> points, std::size_t threads) {
    TrimCaveatTally tally;
    if (!base.aircraft || !base.condition) return tally;
    auto make_worker = [&] {
        return [&, point = base, atmospheres = AtmosphereCache{},
                indices = std::vector<std::size_t>{}](const SweepChunk& chunk, TrimCaveatTally& found) mutable {
            found = {};
            grid.indices(chunk.begin, indices);
            for (std::size_t p = chunk.begin; p < chunk.end; ++p) {
                for (std::size_t a = 0; a < axes.size(); ++a) axes[a].set(point, indices[a]);
                const AtmosphereState& atmosphere = *atmospheres.at(point);
                const Condition& condition = *point.condition;
                const Aircraft& aircraft = *point.aircraft;
                const double speed_mps = condition_speed(condition, atmosphere);
                if (aircraft.alpha_max_rad) {
                    // Only the Mach number can be beyond the polar, and it needs no trim: trim()'s
                    // high_mach, at the cost of a division (the atmosphere is kept while only the
                    // speed or the aircraft varies).
                    TrimResult mach_only;
                    mach_only.mach = mach_number(speed_mps, atmosphere);
                    mach_only.caveats.high_mach = mach_beyond_polar(aircraft, mach_only.mach);
                    found.add(mach_only, p);
                } else {
                    found.add(trim(aircraft, atmosphere, speed_mps, condition.gravity_mps2), p);
                }
                grid.next(indices);
            }
        };
    };
    run_ordered<TrimCaveatTally>(points.first, points.second, threads, make_worker,
                                 [&](const SweepChunk&, const TrimCaveatTally& found) { tally.merge(found); });
    return tally;
}

}  // namespace phugoid::io
