// Google Benchmark of phugoid identify's numerics (issue 22): a 3-channel, 200-s, 10-Hz record of
// the lab airplane with white sensor noise, identified whole (the per-channel and joint fits with
// their white and coloured intervals, the log decrements, the equation error, the channel-spread
// test and the drift-model refit: core/identify_run), and the joint fit alone. Budget: 20 ms for
// the whole identification, 50 ms for the `phugoid identify` process.
// Build with -DPHUGOID_BUILD_BENCHMARKS=ON; run on a quiet machine.
#include <benchmark/benchmark.h>

#include "core/analysis.hpp"
#include "core/identify_run.hpp"
#include "core/synthetic_flight.hpp"
#include "identify_support.hpp"

namespace {

using namespace phugoid;

identify::RunInput lab_record() {
    const Case c = test::lab_airplane();
    const Analysis an = analyze(c);
    SyntheticSettings s;
    s.model = SyntheticModel::linear;
    s.amplitude_mps = 5.0;
    s.white = {0.2, 2.0, 0.05, 0.0};
    const SyntheticRecord r = synthetic_flight(c, an.cg(), s);
    identify::RunInput in;
    in.times_s = r.times_s;
    auto vec = [](const std::vector<double>& v) {
        return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    };
    in.samples[identify::speed] = vec(r.speed_mps);
    in.samples[identify::altitude] = vec(r.altitude_m);
    in.samples[identify::pitch] = vec(r.pitch_deg);
    in.samples[identify::alpha] = vec(r.alpha_deg);
    in.channels = in.joint = {identify::speed, identify::altitude, identify::pitch};
    return in;
}

void BM_IdentifyRun(benchmark::State& state) {
    const identify::RunInput in = lab_record();
    for (auto _ : state) benchmark::DoNotOptimize(identify::identify_run(in));
}
BENCHMARK(BM_IdentifyRun)->Unit(benchmark::kMillisecond);

void BM_JointFit(benchmark::State& state) {
    const identify::RunInput in = lab_record();
    const identify::Record rec{in.times_s, {*in.samples[0], *in.samples[1], *in.samples[2]}};
    for (auto _ : state) benchmark::DoNotOptimize(identify::fit_joint(rec, identify::Drift::linear));
}
BENCHMARK(BM_JointFit)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
