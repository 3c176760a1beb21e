// Google Benchmark of phugoid sweep's per-point work (issue 4): the computation of one point
// (atmosphere, trim, A, A1..A3, roots, approximations), the number formatting, and whole CSV rows.
// Build with -DPHUGOID_BUILD_BENCHMARKS=ON; run on a quiet machine (see scripts/bench-sweep.sh for
// the whole sweep, output included).
#include <benchmark/benchmark.h>

#include <charconv>
#include <cstddef>
#include <string>
#include <vector>

#include "core/analysis.hpp"
#include "core/atmosphere.hpp"
#include "core/sweep.hpp"
#include "io/case_loader.hpp"
#include "io/fast_number/fast_number.hpp"
#include "io/sweep_output.hpp"
#include "io/sweep_spec.hpp"

namespace {

using namespace phugoid;

const Case& mirage() {
    static const Case c = io::load_case({{std::string(PHUGOID_SOURCE_DIR) + "/configs/mirage-iii.yaml"}}, {});
    return c;
}

// The issue's grid: altitude 0:14985:15, speed 150:299.85:0.15, the speed varying fastest.
struct IssueGrid {
    Range altitude{0.0, 15.0, 1000};
    Range speed{150.0, 0.15, 1000};
    void set(Case& c, std::size_t point) const {
        c.condition->altitude_m = altitude.at(point / 1000 % 1000);
        c.condition->speed_mps = speed.at(point % 1000);
    }
};

void PointComputation(benchmark::State& state) {
    Case c = mirage();
    Analysis an;
    const IssueGrid grid;
    std::size_t point = 0;
    for (auto _ : state) {
        grid.set(c, point);
        point = (point + 997) % 1000000;  // a stride through the whole grid
        analyze_summary(c, an);
        benchmark::DoNotOptimize(an.roots.s1);
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel("points/s = items_per_second");
}
BENCHMARK(PointComputation);

// The same in the sweep's order (speed fastest), with the atmosphere computed once per altitude
// as phugoid sweep does.
void PointComputationSweepOrder(benchmark::State& state) {
    Case c = mirage();
    Analysis an;
    const IssueGrid grid;
    std::size_t point = 0;
    AtmosphereState atmosphere = atmosphere_at(*c.condition);
    for (auto _ : state) {
        grid.set(c, point);
        if (point % 1000 == 0) atmosphere = atmosphere_at(*c.condition);
        point = (point + 1) % 1000000;
        analyze_summary(c, an, &atmosphere);
        benchmark::DoNotOptimize(an.roots.s1);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(PointComputationSweepOrder);

// The whole analyze() (mode shapes and free response too), for comparison.
void FullAnalyze(benchmark::State& state) {
    Case c = mirage();
    const IssueGrid grid;
    std::size_t point = 0;
    for (auto _ : state) {
        grid.set(c, point);
        point = (point + 997) % 1000000;
        benchmark::DoNotOptimize(analyze(c).roots.s1);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FullAnalyze);

// The 19 values of the issue's columns at many points of the grid.
const std::vector<double>& sweep_values() {
    static const std::vector<double> values = [] {
        std::vector<double> v;
        Case c = mirage();
        Analysis an;
        const IssueGrid grid;
        for (std::size_t point = 0; point < 1000000; point += 97) {
            grid.set(c, point);
            analyze_summary(c, an);
            if (!an.ok()) continue;
            const auto& t = *an.trim;
            const auto& ap = an.approximations;
            for (double x : {an.atmosphere->altitude_m, t.speed_mps, t.alpha_rad * 57.29577951308232, t.CL, t.CD,
                             t.thrust_N, t.E_prime, an.atmosphere->rho_H_per_m, an.characteristic.A1,
                             an.characteristic.A2, an.characteristic.A3, an.roots.s1, an.roots.a, an.roots.b,
                             an.modes.period_s.value_or(0.0), ap.s1.approx.value_or(0.0), ap.a.approx.value_or(0.0),
                             ap.b.approx.value_or(0.0), ap.period_lanchester_s.approx.value_or(0.0)})
                v.push_back(x);
        }
        return v;
    }();
    return values;
}

template <class F>
void format_values(benchmark::State& state, F format) {
    const std::vector<double>& values = sweep_values();
    char buffer[io::max_number_chars];
    std::size_t i = 0, bytes = 0;
    for (auto _ : state) {
        bytes += static_cast<std::size_t>(format(buffer, values[i]) - buffer);
        benchmark::DoNotOptimize(buffer);
        if (++i == values.size()) i = 0;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void FormatSignificant9(benchmark::State& state) {
    format_values(state, [](char* p, double x) { return io::write_significant(p, x, 9); });
}
BENCHMARK(FormatSignificant9);

// The same numbers as a sweep's CSV formats them: 16 rows of the 19 columns at a time, column by
// column (SignificantBatch::prepare), then row by row. The time is per batch of 304 numbers; the
// items are numbers.
void FormatSignificant9Batch(benchmark::State& state) {
    const std::vector<double>& values = sweep_values();
    constexpr std::size_t rows = 16, columns = 19;
    std::vector<double> batch(rows * columns);
    io::SignificantBatch numbers(9);
    char buffer[io::max_number_chars];
    std::size_t first = 0, bytes = 0;
    for (auto _ : state) {
        if (first + rows * columns > values.size()) first = 0;
        for (std::size_t j = 0; j < columns; ++j)
            for (std::size_t k = 0; k < rows; ++k) batch[j * rows + k] = values[first + k * columns + j];
        first += rows * columns;
        numbers.prepare(batch);
        for (std::size_t k = 0; k < rows; ++k) {
            for (std::size_t j = 0; j < columns; ++j) {
                bytes += static_cast<std::size_t>(numbers.write(buffer, j * rows + k, '.') - buffer);
                benchmark::DoNotOptimize(buffer);
            }
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(rows * columns));
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
    state.SetLabel(numbers.vectorized() ? "AVX2" : "scalar");
}
BENCHMARK(FormatSignificant9Batch);

void ToCharsGeneral9(benchmark::State& state) {
    format_values(state, [](char* p, double x) {
        return std::to_chars(p, p + io::max_number_chars, x, std::chars_format::general, 9).ptr;
    });
}
BENCHMARK(ToCharsGeneral9);

void ToCharsShortest(benchmark::State& state) {
    format_values(state, [](char* p, double x) { return io::write_shortest(p, x); });
}
BENCHMARK(ToCharsShortest);

// Whole rows as the issue's sweep writes them: compute, then 19 columns to 9 digits into a buffer.
void SweepRows(benchmark::State& state) {
    const Case& base = mirage();
    std::vector<io::SweepAxis> axes;
    axes.push_back(io::parse_vary(base, "condition.altitude=0:14985:15"));
    axes.push_back(io::parse_vary(base, "condition.speed=150:299.85:0.15"));
    const std::vector<std::string> columns{"altitude_m", "speed_mps", "alpha_deg", "CL", "CD", "thrust_N", "E_prime",
                                           "rho_H_per_m", "A1", "A2", "A3", "s1", "a", "b", "period_s",
                                           "s1_approx", "a_approx", "b_approx", "period_lanchester_s"};
    io::SweepFormatOptions options;
    options.precision = 9;
    io::SweepFormatter formatter(io::sweep_columns(axes, columns), options, axes);
    const Grid grid({axes[0].size(), axes[1].size()});
    Case c = base;
    Analysis an;
    io::TextBuffer buffer;
    std::vector<std::size_t> indices;
    std::size_t point = 0, bytes = 0;
    for (auto _ : state) {
        grid.indices(point, indices);
        point = (point + 997) % grid.size();
        for (std::size_t a = 0; a < axes.size(); ++a) axes[a].set(c, indices[a]);
        analyze_summary(c, an);
        formatter.row(buffer, an, indices);
        if (buffer.size() > (1U << 20)) {
            bytes += buffer.size();
            buffer.clear();
        }
    }
    state.SetItemsProcessed(state.iterations());
    state.SetBytesProcessed(static_cast<std::int64_t>(bytes + buffer.size()));
}
BENCHMARK(SweepRows);

}  // namespace

BENCHMARK_MAIN();
