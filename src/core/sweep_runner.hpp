// The engine of a sweep (notes §10.4): the points of a sweep computed by several threads in
// chunks, each chunk into a buffer of its own, and handed to a consumer strictly in order, so the
// output never depends on the number of threads. Generic over the buffer: core knows no text.
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/atmosphere.hpp"
#include "core/case.hpp"

namespace phugoid {

// Points per chunk: the unit of work of a thread (and the block a table aligns together). Fixed,
// so that the chunks, and so the output, do not depend on the number of threads.
inline constexpr std::size_t sweep_chunk_points = 1024;

// Chunk `index` of a sweep: the points [begin, end).
struct SweepChunk {
    std::size_t index = 0;
    std::size_t begin = 0;
    std::size_t end = 0;
};

// The scheduling of run_ordered(), without the buffers: which chunk a thread computes next, and
// which thread hands the finished chunks to the consumer. A chunk waits in a window of `slots`
// until every chunk before it is consumed; a thread whose chunk is not next moves on to another.
class ChunkSchedule {
public:
    ChunkSchedule(std::size_t points, std::size_t slots) : ChunkSchedule(0, points, slots) {}
    // The points [first, last) only (a shard of a sweep): chunk k is [first + 1024 k, ...).
    ChunkSchedule(std::size_t first, std::size_t last, std::size_t slots);
    ~ChunkSchedule();
    ChunkSchedule(const ChunkSchedule&) = delete;
    ChunkSchedule& operator=(const ChunkSchedule&) = delete;

    // The next chunk to compute, once its slot (index % slots()) is free; nullopt when every
    // chunk is taken or the run has stopped.
    std::optional<SweepChunk> next();
    // Marks the chunk's slot ready. If no thread is consuming, this one calls consume(chunk) for
    // the ready chunks in order (without the lock) until the next one is not ready.
    void done(const SweepChunk& chunk, const std::function<void(const SweepChunk&)>& consume);
    // Stops the run with the first error (the others are dropped).
    void fail(std::exception_ptr error);
    // The first error, if any.
    std::exception_ptr error() const;

private:
    struct State;
    std::unique_ptr<State> state_;
};

// Runs work() on this thread and threads - 1 others (as many as can be started), and joins them.
void run_threads(std::size_t threads, const std::function<void()>& work);

// Starts up to `threads` threads (fewer if there are fewer chunks or the system has no more);
// each calls make_worker() once and then worker(chunk, buffer) for the chunks it takes, with a
// Buffer of its own (exchanged with std::swap for the slot's, which it reuses). consume(chunk,
// buffer) is called once per chunk, strictly in the order of the chunks, by one thread at a time.
// The first exception thrown by a worker or the consumer stops the run and is rethrown here.
// The points [first, last) only (a shard of a sweep): chunk k is [first + 1024 k, ...).
template <class Buffer, class MakeWorker, class Consume>
void run_ordered(std::size_t first, std::size_t last, std::size_t threads, MakeWorker make_worker, Consume consume) {
    if (last <= first) return;
    const std::size_t chunks = (last - first + sweep_chunk_points - 1) / sweep_chunk_points;
    threads = std::max<std::size_t>(1, std::min(threads, chunks));
    // Two slots a thread: each can finish a chunk while the one before it waits to be consumed.
    // Every slot's buffer is written into fresh pages once, so more slots cost page faults
    // (tests/benchmarks/README.md).
    std::vector<Buffer> slots(2 * threads);
    ChunkSchedule schedule(first, last, slots.size());
    const std::function<void(const SweepChunk&)> hand_over = [&](const SweepChunk& c) {
        consume(c, static_cast<const Buffer&>(slots[c.index % slots.size()]));
    };
    const std::function<void()> work = [&] {
        try {
            auto worker = make_worker();
            Buffer buffer{};
            while (const std::optional<SweepChunk> chunk = schedule.next()) {
                worker(*chunk, buffer);
                // The slot is this thread's until done(): its previous chunk has been consumed.
                std::swap(buffer, slots[chunk->index % slots.size()]);
                schedule.done(*chunk, hand_over);
            }
        } catch (...) {
            schedule.fail(std::current_exception());
        }
    };
    run_threads(threads, work);
    if (const std::exception_ptr error = schedule.error()) std::rethrow_exception(error);
}

template <class Buffer, class MakeWorker, class Consume>
void run_ordered(std::size_t points, std::size_t threads, MakeWorker make_worker, Consume consume) {
    run_ordered<Buffer>(std::size_t{0}, points, threads, std::move(make_worker), std::move(consume));
}

// atmosphere_at() of the last condition, kept while its inputs (altitude, ISA offset, model) stay
// the same, as in the inner loops of a sweep over speed or aircraft keys: the same function of the
// same inputs, so the same values. One per thread.
class AtmosphereCache {
public:
    // Null for a case without a condition.
    const AtmosphereState* at(const Case& c);

private:
    std::optional<AtmosphereState> state_;
    double altitude_m_ = 0.0;
    double isa_offset_K_ = 0.0;
    AtmosphereModel model_ = AtmosphereModel::isa;
};

}  // namespace phugoid
