// The sweep engine: chunks computed by several threads and consumed strictly in order, and the
// atmosphere cache of a thread.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/atmosphere.hpp"
#include "core/sweep_runner.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;

// The value of point p: a function of p alone (the oracle of the order of the output).
std::size_t value(std::size_t p) { return p * 2654435761u % 1000003u; }

struct Ordered {
    std::vector<std::size_t> values;  // in the order consumed
    std::vector<std::size_t> chunks;  // the chunk indices, in the order consumed
    std::size_t workers = 0;
};

// Chunks whose index is a multiple of 3 take longer, so that later chunks finish first.
Ordered run_chunks(std::size_t points, std::size_t threads) {
    Ordered r;
    std::atomic<std::size_t> workers{0};
    run_ordered<std::vector<std::size_t>>(
        points, threads,
        [&] {
            ++workers;
            return [](const SweepChunk& chunk, std::vector<std::size_t>& out) {
                out.clear();
                if (chunk.index % 3 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
                for (std::size_t p = chunk.begin; p < chunk.end; ++p) out.push_back(value(p));
            };
        },
        [&](const SweepChunk& chunk, const std::vector<std::size_t>& out) {
            EXPECT_EQ(out.size(), chunk.end - chunk.begin);
            r.chunks.push_back(chunk.index);
            r.values.insert(r.values.end(), out.begin(), out.end());
        });
    r.workers = workers;
    return r;
}

TEST(SweepRunner, ChunksAreConsumedInOrderForAnyThreadCount) {
    const std::size_t points = 40 * sweep_chunk_points + 17;  // a short last chunk
    std::vector<std::size_t> expected(points);
    for (std::size_t p = 0; p < points; ++p) expected[p] = value(p);
    const Ordered one = run_chunks(points, 1);
    EXPECT_EQ(one.values, expected);
    EXPECT_EQ(one.workers, 1u);
    for (const std::size_t threads : {2u, 3u, 4u, 8u, 64u}) {
        const Ordered r = run_chunks(points, threads);
        EXPECT_EQ(r.values, one.values) << threads << " threads";
        ASSERT_EQ(r.chunks.size(), 41u) << threads << " threads";
        for (std::size_t k = 0; k < r.chunks.size(); ++k) EXPECT_EQ(r.chunks[k], k);
        EXPECT_LE(r.workers, std::min<std::size_t>(threads, 41)) << "no more threads than chunks";
    }
}

TEST(SweepRunner, EmptyAndSingleChunkSweeps) {
    EXPECT_TRUE(run_chunks(0, 4).values.empty());
    const Ordered r = run_chunks(5, 4);
    EXPECT_EQ(r.workers, 1u);  // one chunk: one thread
    EXPECT_EQ(r.values, (std::vector<std::size_t>{value(0), value(1), value(2), value(3), value(4)}));
}

TEST(SweepRunner, FirstErrorStopsTheRunAndIsRethrown) {
    for (const std::size_t threads : {1u, 2u, 4u}) {
        std::vector<std::size_t> consumed;
        EXPECT_THROW(run_ordered<int>(
                         100 * sweep_chunk_points, threads,
                         [] {
                             return [](const SweepChunk& chunk, int&) {
                                 if (chunk.index == 7) throw std::runtime_error("chunk 7");
                             };
                         },
                         [&](const SweepChunk& chunk, const int&) { consumed.push_back(chunk.index); }),
                     std::runtime_error);
        ASSERT_LE(consumed.size(), 7u) << "nothing consumed at or after the failed chunk";
        for (std::size_t k = 0; k < consumed.size(); ++k) EXPECT_EQ(consumed[k], k);

        std::size_t calls = 0;
        EXPECT_THROW(run_ordered<int>(
                         100 * sweep_chunk_points, threads, [] { return [](const SweepChunk&, int&) {}; },
                         [&](const SweepChunk& chunk, const int&) {
                             ++calls;
                             if (chunk.index == 3) throw std::out_of_range("consumer");
                         }),
                     std::out_of_range);
        EXPECT_EQ(calls, 4u) << "the consumer is not called again after it threw";
    }
}

TEST(AtmosphereCache, SameValuesAsAtmosphereAtAcrossChanges) {
    Case c = test::aircraft_case(test::mirage(), test::level_flight(0.0, 200.0));
    AtmosphereCache cache;
    for (const double h : {0.0, 0.0, 11000.0, 11000.0, 3000.0}) {
        c.condition->altitude_m = h;
        for (const double offset : {0.0, 15.0}) {
            c.condition->isa_offset_K = offset;
            const AtmosphereState direct = atmosphere_at(*c.condition);
            const AtmosphereState* cached = cache.at(c);
            ASSERT_NE(cached, nullptr);
            EXPECT_EQ(cached->density_kg_m3, direct.density_kg_m3) << h << " m, " << offset << " K";
            EXPECT_EQ(cached->temperature_K, direct.temperature_K) << h << " m, " << offset << " K";
        }
        if (h == 0.0) {
            EXPECT_NEAR(cache.at(c)->temperature_K, 288.15 + 15.0, 1e-9);  // ISO 2533 sea level
        }
    }
    c.condition->atmosphere = AtmosphereModel::constant_density;
    EXPECT_EQ(cache.at(c)->density_kg_m3, atmosphere_at(*c.condition).density_kg_m3);
    c.condition.reset();
    EXPECT_EQ(cache.at(c), nullptr);
}

}  // namespace

namespace {

// A shard of a sweep: the points [first, last) only, in order, in chunks of 1024 from `first`.
TEST(SweepRunner, PointRangeIsComputedInOrderFromItsFirstPoint) {
    for (std::size_t threads : {1u, 3u}) {
        std::vector<std::size_t> values, begins, ends;
        run_ordered<std::vector<std::size_t>>(
            std::size_t{1000}, std::size_t{3500}, threads,
            [] {
                return [](const SweepChunk& chunk, std::vector<std::size_t>& out) {
                    out.clear();
                    for (std::size_t p = chunk.begin; p < chunk.end; ++p) out.push_back(value(p));
                };
            },
            [&](const SweepChunk& chunk, const std::vector<std::size_t>& out) {
                begins.push_back(chunk.begin);
                ends.push_back(chunk.end);
                values.insert(values.end(), out.begin(), out.end());
            });
        EXPECT_EQ(begins, (std::vector<std::size_t>{1000, 2024, 3048})) << threads;
        EXPECT_EQ(ends, (std::vector<std::size_t>{2024, 3048, 3500})) << threads;
        ASSERT_EQ(values.size(), 2500u);
        for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(values[i], value(1000 + i)) << i;
    }
    std::size_t calls = 0;
    run_ordered<int>(std::size_t{7}, std::size_t{7}, 2, [&] { return [&](const SweepChunk&, int&) { ++calls; }; },
                     [&](const SweepChunk&, const int&) { ++calls; });
    EXPECT_EQ(calls, 0u);  // an empty shard computes nothing
}

}  // namespace
