#include "core/sweep_runner.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <system_error>
#include <thread>

namespace phugoid {

struct ChunkSchedule::State {
    std::size_t first = 0;           // the points [first, last)
    std::size_t last = 0;
    std::size_t chunks = 0;
    std::size_t next_chunk = 0;      // the next chunk to hand out
    std::vector<unsigned char> ready;  // per slot: its chunk is computed, not yet consumed
    std::size_t consumed = 0;        // chunks consumed, in order
    bool consuming = false;          // a thread is consuming the ready chunks from `consumed` on
    bool stop = false;
    std::exception_ptr error;
    mutable std::mutex mutex;
    std::condition_variable changed;
};

ChunkSchedule::ChunkSchedule(std::size_t first, std::size_t last, std::size_t slots)
    : state_(std::make_unique<State>()) {
    state_->first = first;
    state_->last = std::max(first, last);
    state_->chunks = (state_->last - first + sweep_chunk_points - 1) / sweep_chunk_points;
    state_->ready.assign(std::max<std::size_t>(slots, 1), 0);
}

ChunkSchedule::~ChunkSchedule() = default;

std::optional<SweepChunk> ChunkSchedule::next() {
    State& s = *state_;
    std::unique_lock lock(s.mutex);
    if (s.stop || s.next_chunk >= s.chunks) return std::nullopt;
    const std::size_t k = s.next_chunk++;
    s.changed.wait(lock, [&] { return k < s.consumed + s.ready.size() || s.stop; });
    if (s.stop) return std::nullopt;
    const std::size_t begin = s.first + k * sweep_chunk_points;
    return SweepChunk{k, begin, std::min(begin + sweep_chunk_points, s.last)};
}

void ChunkSchedule::done(const SweepChunk& chunk, const std::function<void(const SweepChunk&)>& consume) {
    State& s = *state_;
    std::unique_lock lock(s.mutex);
    s.ready[chunk.index % s.ready.size()] = 1;
    if (s.consuming) return;
    s.consuming = true;
    while (!s.stop && s.consumed < s.chunks && s.ready[s.consumed % s.ready.size()] != 0) {
        const std::size_t k = s.consumed;
        const std::size_t begin = s.first + k * sweep_chunk_points;
        lock.unlock();
        try {
            consume(SweepChunk{k, begin, std::min(begin + sweep_chunk_points, s.last)});
        } catch (...) {
            lock.lock();
            if (!s.error) s.error = std::current_exception();
            s.stop = true;
            break;
        }
        lock.lock();
        s.ready[k % s.ready.size()] = 0;
        ++s.consumed;
        s.changed.notify_all();
    }
    s.consuming = false;
    s.changed.notify_all();
}

void ChunkSchedule::fail(std::exception_ptr error) {
    State& s = *state_;
    const std::lock_guard lock(s.mutex);
    if (!s.error) s.error = std::move(error);
    s.stop = true;
    s.changed.notify_all();
}

std::exception_ptr ChunkSchedule::error() const {
    const std::lock_guard lock(state_->mutex);
    return state_->error;
}

void run_threads(std::size_t threads, const std::function<void()>& work) {
    std::vector<std::thread> helpers;
    try {
        for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
    } catch (const std::system_error&) {
        // No more threads to be had: the ones running share the work.
    }
    work();
    for (std::thread& t : helpers) t.join();
}

const AtmosphereState* AtmosphereCache::at(const Case& c) {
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

}  // namespace phugoid
