#include "io/sweep_sink.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <memory>
#include <ostream>
#include <vector>

#include <fmt/format.h>

#include "core/analysis.hpp"
#include "core/sweep_runner.hpp"
#include "io/input_error.hpp"
#include "io/sweep_output.hpp"
#include "io/sweep_spec.hpp"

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
    throw IoError("cannot write to standard output" + (errno != 0 ? ": " + std::string(std::strerror(errno)) : ""));
}

std::unique_ptr<SweepSink> sweep_sink(const std::string& path, std::ostream& out) {
    if (path.empty()) return std::make_unique<StreamSink>(out);
    return std::make_unique<FileSink>(path);
}

void Progress::update(std::size_t done) {
    if (err_ == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    *err_ << fmt::format("\rphugoid sweep: {:3d}% ({} of {} points)", done * 100 / total_, done, total_) << std::flush;
    shown_ = true;
}

void Progress::clear() {
    if (err_ != nullptr && shown_) *err_ << "\r\033[K" << std::flush;
}

std::size_t stream_sweep(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                         const SweepFormatter& formatter, std::size_t threads, SweepSink& sink, Progress& progress) {
    std::atomic<std::size_t> failures{0};
    // Each thread has its own copy of the case, the formatter and an atmosphere cache.
    auto make_worker = [&] {
        return [&, point = base, rows = formatter, analysis = Analysis{}, atmospheres = AtmosphereCache{},
                indices = std::vector<std::size_t>{}](const SweepChunk& chunk, TextBuffer& text) mutable {
            std::size_t failed = 0;
            text.clear();
            grid.indices(chunk.begin, indices);
            for (std::size_t p = chunk.begin; p < chunk.end; ++p) {
                for (std::size_t a = 0; a < axes.size(); ++a) axes[a].set(point, indices[a]);
                analyze_summary(point, analysis, atmospheres.at(point));
                if (analysis.status != AnalysisStatus::ok) ++failed;
                rows.row(text, analysis, indices);
                grid.next(indices);
            }
            rows.end_block(text, chunk.index == 0);
            failures += failed;
        };
    };
    auto write_chunk = [&](const SweepChunk& chunk, const TextBuffer& text) {
        sink.write(text.data(), text.size());
        progress.update(chunk.end);
    };
    TextBuffer header;
    formatter.header(header);
    sink.write(header.data(), header.size());
    try {
        run_ordered<TextBuffer>(grid.size(), threads, make_worker, write_chunk);
    } catch (...) {
        progress.clear();
        throw;
    }
    progress.clear();
    sink.finish();
    return failures;
}

}  // namespace phugoid::io
