#include "cli/cmd_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "core/analysis.hpp"
#include "core/atmosphere.hpp"
#include "core/sweep.hpp"
#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/sweep_output.hpp"
#include "io/sweep_spec.hpp"

namespace phugoid::cli {
namespace {

// Points per chunk: the unit of work of a thread and, for a table, the block that is aligned
// together. Fixed, so that the output does not depend on the number of threads.
constexpr std::size_t chunk_points = 1024;

// The reader of standard output has gone (`phugoid sweep ... | head`): stop quietly.
struct BrokenPipe {};

class Sink {
public:
    virtual ~Sink() = default;
    virtual void write(const char* data, std::size_t size) = 0;
    virtual void finish() = 0;
};

class StreamSink final : public Sink {
public:
    explicit StreamSink(std::ostream& out) : out_(out) {}
    void write(const char* data, std::size_t size) override {
        errno = 0;
        out_.write(data, static_cast<std::streamsize>(size));
        check();
    }
    void finish() override {
        errno = 0;
        out_.flush();
        check();
    }

private:
    void check() {
        if (out_) return;
        if (errno == EPIPE) throw BrokenPipe{};
        throw io::IoError("cannot write to standard output" + (errno != 0 ? ": " + std::string(std::strerror(errno)) : ""));
    }
    std::ostream& out_;
};

// The --output file, streamed into a temporary file beside it and renamed over it once complete,
// with the rules of write_output (output.cpp) for a whole text: a failed run leaves the previous
// file as it was; the new file gets the old file's mode, or the umask's; something that is not a
// regular file (/dev/null, a FIFO) is written in place, never replaced.
class AtomicFileSink final : public Sink {
public:
    explicit AtomicFileSink(std::string path) : path_(std::move(path)) {
        struct stat target {};
        const bool exists = ::stat(path_.c_str(), &target) == 0;
        if (exists && !S_ISREG(target.st_mode)) {
            fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
            if (fd_ < 0) fail();
            return;
        }
        mode_ = 0666;
        if (exists) {
            mode_ = target.st_mode & 07777;
        } else {
            const mode_t mask = ::umask(0);
            ::umask(mask);
            mode_ &= ~mask;
        }
        std::string name = path_ + ".tmp-XXXXXX";
        fd_ = ::mkstemp(name.data());
        if (fd_ < 0) fail();
        temp_ = name;
    }
    ~AtomicFileSink() override {
        if (fd_ >= 0) ::close(fd_);
        if (!temp_.empty()) ::unlink(temp_.c_str());
    }
    AtomicFileSink(const AtomicFileSink&) = delete;
    AtomicFileSink& operator=(const AtomicFileSink&) = delete;

    void write(const char* data, std::size_t size) override {
        while (size > 0) {
            const ssize_t n = ::write(fd_, data, size);
            if (n < 0) {
                if (errno == EINTR) continue;
                fail();
            }
            data += n;
            size -= static_cast<std::size_t>(n);
        }
    }
    void finish() override {
        if (temp_.empty()) {  // written in place
            const int fd = std::exchange(fd_, -1);
            if (::close(fd) != 0) fail();
            return;
        }
        if (::fchmod(fd_, mode_) != 0) fail();
        // Unlike write_output, no fsync() before the rename: the rename alone makes the file atomic
        // for a failed run (the contract), and an fsync of a 234 MB sweep waits for the disk for
        // about 0.2 s, 40 % of the whole run on our machines.
        const int fd = std::exchange(fd_, -1);
        if (::close(fd) != 0) fail();
        if (std::rename(temp_.c_str(), path_.c_str()) != 0) fail();
        temp_.clear();
    }

private:
    [[noreturn]] void fail() const { throw io::IoError("cannot write " + path_ + ": " + std::strerror(errno)); }
    std::string path_, temp_;  // temp_ empty: written in place
    int fd_ = -1;
    mode_t mode_ = 0644;
};

// "\r45% (450000 of 1000000 points)" on a terminal's standard error, at most every 0.5 s.
class Progress {
public:
    Progress(std::ostream* err, std::size_t total) : err_(err), total_(total) {}
    void update(std::size_t done) {
        if (err_ == nullptr) return;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < std::chrono::milliseconds(500)) return;
        last_ = now;
        *err_ << fmt::format("\rphugoid sweep: {:3d}% ({} of {} points)", done * 100 / total_, done, total_)
              << std::flush;
        shown_ = true;
    }
    void clear() {
        if (err_ != nullptr && shown_) *err_ << "\r\033[K" << std::flush;
    }

private:
    std::ostream* err_;
    std::size_t total_;
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
    bool shown_ = false;
};

// atmosphere_at() of the last condition, kept while its inputs stay the same (the inner loops of a
// sweep over speed or aircraft keys): the same function of the same inputs, so the same values.
class AtmosphereCache {
public:
    const AtmosphereState* at(const Case& c) {
        if (!c.condition) return nullptr;
        const Condition& k = *c.condition;
        if (!state_ || k.altitude_m != altitude_m_ || k.isa_offset_K != isa_offset_K_ || k.atmosphere != model_) {
            state_ = atmosphere_at(k);
            altitude_m_ = k.altitude_m;
            isa_offset_K_ = k.isa_offset_K;
            model_ = k.atmosphere;
        }
        return &*state_;
    }

private:
    std::optional<AtmosphereState> state_;
    double altitude_m_ = 0.0, isa_offset_K_ = 0.0;
    AtmosphereModel model_ = AtmosphereModel::isa;
};

// Threads compute and format whole chunks of points; a finished chunk waits in a window of
// slots until every chunk before it is written, so the order of the rows never depends on the
// threads, and a thread moves on to its next chunk instead of waiting for its turn to write.
struct Sweep {
    Sweep(const Case& base_, const std::vector<io::SweepAxis>& axes_, const Grid& grid_,
          const io::SweepFormatter& formatter_, Sink& sink_, Progress& progress_, std::size_t threads)
        : base(base_), axes(axes_), grid(grid_), formatter(formatter_), sink(sink_), progress(progress_),
          chunks((grid_.size() + chunk_points - 1) / chunk_points), slots(4 * threads) {}

    const Case& base;
    const std::vector<io::SweepAxis>& axes;
    const Grid& grid;
    const io::SweepFormatter& formatter;
    Sink& sink;
    Progress& progress;

    struct alignas(64) Slot {  // a cache line each: threads mark their slots ready concurrently
        io::TextBuffer text;
        std::size_t end_point = 0;  // one past the chunk's last point
        bool ready = false;
    };
    std::size_t chunks = 0;
    std::atomic<std::size_t> next_chunk{0};
    std::atomic<std::size_t> failed{0};
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<Slot> slots;  // chunk k in slots[k % size]; guarded by mutex, but for the text of
                              // a slot while its chunk is computed or written
    std::size_t written = 0;  // chunks written, in order
    bool writing = false;     // a thread is writing the ready chunks from `written` on
    bool stop = false;
    std::exception_ptr error;
    bool broken_pipe = false;

    void work() {
        try {
            compute_and_write();
        } catch (...) {
            const std::lock_guard lock(mutex);
            if (!error) error = std::current_exception();
            stop = true;
            changed.notify_all();
        }
    }

    void compute_and_write() {
        Case point = base;
        Analysis analysis;
        io::SweepFormatter rows = formatter;
        io::TextBuffer text;  // this thread's, swapped with the slot's once the chunk is done
        AtmosphereCache atmospheres;
        std::vector<std::size_t> indices;
        std::size_t failed_here = 0;
        for (;;) {
            const std::size_t k = next_chunk.fetch_add(1);
            if (k >= chunks) break;
            Slot* slot = nullptr;
            {
                std::unique_lock lock(mutex);
                changed.wait(lock, [&] { return k < written + slots.size() || stop; });
                if (stop) break;
                slot = &slots[k % slots.size()];  // free: chunk k - slots.size() is written
            }
            const std::size_t first = k * chunk_points, last = std::min(first + chunk_points, grid.size());
            text.clear();
            grid.indices(first, indices);
            for (std::size_t p = first; p < last; ++p) {
                for (std::size_t a = 0; a < axes.size(); ++a) axes[a].set(point, indices[a]);
                analyze_summary(point, analysis, atmospheres.at(point));
                if (analysis.status != AnalysisStatus::ok) ++failed_here;
                rows.row(text, analysis, indices);
                grid.next(indices);
            }
            rows.end_block(text, k == 0);

            std::unique_lock lock(mutex);
            std::swap(text, slot->text);  // and this thread reuses the slot's written buffer
            slot->end_point = last;
            slot->ready = true;
            if (!writing) write_ready(lock);
        }
        failed += failed_here;
    }

    // Writes the ready chunks from `written` on, in order (the lock is held on entry and exit).
    void write_ready(std::unique_lock<std::mutex>& lock) {
        writing = true;
        while (!stop) {
            Slot& next = slots[written % slots.size()];
            if (!next.ready) break;
            lock.unlock();
            try {
                sink.write(next.text.data(), next.text.size());
                progress.update(next.end_point);
            } catch (const BrokenPipe&) {
                lock.lock();
                broken_pipe = stop = true;
                break;
            } catch (...) {
                lock.lock();
                if (!error) error = std::current_exception();
                stop = true;
                break;
            }
            lock.lock();
            next.ready = false;
            ++written;
            changed.notify_all();
        }
        writing = false;
        changed.notify_all();
    }
};

bool stderr_is_terminal(const std::ostream& err) { return &err == &std::cerr && ::isatty(STDERR_FILENO) == 1; }

}  // namespace

int available_cores() {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    const unsigned n = std::thread::hardware_concurrency();
    return n > 0 ? static_cast<int>(n) : 1;
}

CLI::App* setup_sweep(CLI::App& app, SweepOptions& o) {
    CLI::App* cmd = app.add_subcommand(
        "sweep",
        "The analysis over the cartesian product of varied keys, one row per point (notes §10.4): the "
        "columns of `analyze --format csv`, after one column per varied key. Rows stream in order as "
        "they are computed, in constant memory.");
    cmd->add_option("files", o.files, "case files (YAML), merged in order as for analyze; - reads standard input")
        ->required();
    cmd->add_option("--vary", o.vary,
                    "KEY=SPEC, repeatable, the first one the outermost loop. SPEC: start:stop:step with the stop "
                    "included and an optional unit after it (condition.altitude=\"0:40000:1000 ft\"), or a comma "
                    "list (aircraft.engine=rocket,ramjet; \"condition.altitude=0,3000,6000 ft\": a unit after the "
                    "last item applies to the bare numbers before it). Any quantity key of the case file, "
                    "aircraft.engine, condition.atmosphere or name. The key's column holds the value in SI "
                    "units (as a bare number in a case file), or the text of a preset, model or name")
        ->required()
        ->allow_extra_args(false);
    cmd->add_option("--set", o.overrides, "override a key before the sweep, as for analyze (repeatable)")
        ->allow_extra_args(false);
    cmd->add_option("--columns", o.columns,
                    "the columns to write, in this order, comma-separated (default: the varied keys, then "
                    "name,altitude_m,...,status as analyze)")
        ->delimiter(',');
    cmd->add_option("--precision", o.precision,
                    "significant digits, correctly rounded (default: shortest round-trip; table: 6)")
        ->check(CLI::Range(1, 17));
    cmd->add_flag("--no-header", o.no_header, "no header row (CSV) or headings (table)");
    cmd->add_flag("--decimal-comma", o.decimal_comma,
                  "CSV for spreadsheets in locales such as pt_BR: ';' between fields and ',' as the decimal mark");
    cmd->add_option("--threads", o.threads, "threads computing the rows (default: the cores available)")
        ->check(CLI::Range(1, 1024));
    add_output_options(*cmd, o.output);
    cmd->footer(
        "--format json writes JSON lines: one object per point, keys as the CSV header, null where a CSV field "
        "is empty. A table is aligned in blocks of 1024 rows.\n"
        "Examples:\n"
        "  phugoid sweep configs/mirage-iii.yaml --vary condition.altitude=0:12000:3000 "
        "--vary condition.speed=100:250:5 --vary aircraft.engine=rocket,ramjet,subsonic_jet,turboprop\n"
        "  phugoid sweep configs/mirage-iii.yaml --vary \"condition.altitude=0:40000:1000 ft\" "
        "--columns altitude_m,s1,a,b,period_s --precision 6 --output sweep.csv\n"
        "Exit status: 0 ok, 1 I/O error, 2 bad input, 4 some points failed (no trim; their rows are still "
        "written, with empty numeric fields and the reason in status).");
    return cmd;
}

int run_sweep(const SweepOptions& o, Streams s) {
    std::vector<io::CaseSource> sources;
    for (const std::string& f : o.files) sources.push_back({f});
    std::vector<io::Override> overrides;
    for (const std::string& a : o.overrides) overrides.push_back({a});
    const Case base = io::load_case(sources, overrides);

    std::vector<io::SweepAxis> axes;
    std::vector<std::size_t> sizes;
    double points = 1.0;
    for (const std::string& argument : o.vary) {
        io::SweepAxis axis = io::parse_vary(base, argument);
        for (const io::SweepAxis& earlier : axes) {
            if (earlier.key.path() == axis.key.path()) {
                throw io::InputError({"--vary", 0, 0}, axis.key.path(),
                                     fmt::format("varied twice (in --vary {} and --vary {})",
                                                 io::in_quotes(earlier.argument), io::in_quotes(argument)));
            }
        }
        points *= static_cast<double>(axis.size());
        sizes.push_back(axis.size());
        axes.push_back(std::move(axis));
    }
    if (points > max_sweep_points) {
        std::vector<std::string> parts;
        for (const io::SweepAxis& axis : axes) parts.push_back(fmt::format("{} ({})", io::in_quotes(axis.argument), axis.size()));
        throw io::InputError({"--vary", 0, 0}, "",
                             fmt::format("the sweep has {} points, more than the limit of {:.0f}: --vary {}",
                                         io::format_significant(points, 6), max_sweep_points,
                                         fmt::join(parts, " x --vary ")));
    }
    const Grid grid(sizes);

    io::SweepFormatOptions format;
    switch (resolve_format(o.output, s.stdout_is_terminal)) {
        case Format::csv: format.format = io::SweepFormat::csv; break;
        case Format::table: format.format = io::SweepFormat::table; break;
        case Format::json: format.format = io::SweepFormat::json_lines; break;
    }
    if (o.decimal_comma && format.format != io::SweepFormat::csv)
        throw io::InputError({"--decimal-comma", 0, 0}, "", "applies to CSV only (--format csv)");
    if (o.precision > 0) format.precision = o.precision;
    format.header = !o.no_header;
    format.decimal_comma = o.decimal_comma;
    const io::SweepFormatter formatter(io::sweep_columns(axes, o.columns), format, axes);

    std::unique_ptr<Sink> sink;
    if (o.output.path.empty())
        sink = std::make_unique<StreamSink>(s.out);
    else
        sink = std::make_unique<AtomicFileSink>(o.output.path);
    // Progress only where someone watches it and the rows do not already show it (they go to a
    // file or a pipe, not to the same terminal).
    const bool watched = stderr_is_terminal(s.err) && (!o.output.path.empty() || !s.stdout_is_terminal);
    Progress progress(watched ? &s.err : nullptr, grid.size());
    const std::size_t chunks = (grid.size() + chunk_points - 1) / chunk_points;
    const std::size_t threads =
        std::min<std::size_t>(static_cast<std::size_t>(o.threads > 0 ? o.threads : available_cores()), chunks);
    Sweep sweep(base, axes, grid, formatter, *sink, progress, threads);
    try {
        io::TextBuffer header;
        formatter.header(header);
        sink->write(header.data(), header.size());
        std::vector<std::thread> helpers;
        try {
            for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back([&] { sweep.work(); });
        } catch (const std::system_error&) {
            // No more threads to be had: the ones running share the work.
        }
        sweep.work();
        for (std::thread& t : helpers) t.join();
        progress.clear();
        if (sweep.error) std::rethrow_exception(sweep.error);
        if (sweep.broken_pipe) return exit_ok;
        sink->finish();
    } catch (const BrokenPipe&) {
        return exit_ok;
    }
    if (const std::size_t failed = sweep.failed; failed > 0) {
        s.err << fmt::format("phugoid: {} of {} points have no trim; their rows have empty numeric fields and the "
                             "reason in `status`\n",
                             failed, grid.size());
        return exit_sweep_failures;
    }
    return exit_ok;
}

}  // namespace phugoid::cli
