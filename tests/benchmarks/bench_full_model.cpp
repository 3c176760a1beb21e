// Google Benchmark of one full-model point (issue 10): trim, the 5x5 A, the quintic and its roots,
// the mode classification, the three reduced phugoids (quasi-static, first order, CG model),
// Lanchester and Phillips; the same with the modes only (a sweep's usual columns); and each root
// method alone. The budget is 2 us per point on one core.
// Build with -DPHUGOID_BUILD_BENCHMARKS=ON; run on a quiet machine.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include <Eigen/Eigenvalues>

#include "core/atmosphere.hpp"
#include "core/full_analysis.hpp"
#include "core/full_modes.hpp"
#include "core/trim.hpp"

namespace {

using namespace phugoid;

// NASA CR-2144 747 FC2 in SI (564 032 lb, 5500 ft^2, chord 27.31 ft, I_y 32.3e6 slug ft^2).
struct Fc2 {
    Aircraft aircraft;
    PitchData pitch;
    Condition condition;
    Fc2() {
        aircraft.mass_kg = 255838.8;
        aircraft.wing_area_m2 = 510.9667;
        aircraft.CL0 = 0.542942526;
        aircraft.CL_alpha_per_rad = 5.70;
        aircraft.CD0 = 0.0377368421;
        aircraft.k = 0.0521574206;
        aircraft.thrust_angle_rad = -0.07381;
        aircraft.engine = Engine{0.0, 1.0, "subsonic_jet"};
        pitch.chord_m = 8.324088;
        pitch.pitch_inertia_kg_m2 = 4.3793e7;
        pitch.Cm_alpha = -1.26;
        pitch.Cm_alpha_dot = -3.2;
        pitch.Cm_q = -20.8;
        pitch.CL_q = 5.4;
        pitch.CL_alpha_dot = -6.7;
        pitch.CL_M = -0.81;
        pitch.Cm_M = 0.27;
        condition.altitude_m = 0.0;
        condition.speed_mps = 84.88;
    }
};

// Speeds 80..120 m/s, so that no two consecutive points are the same.
double speed_at(std::size_t i) { return 80.0 + 0.04 * static_cast<double>(i % 1000); }

// Trim and full analysis of `parts` at a new speed per iteration.
void full_model_points(benchmark::State& state, FullParts parts) {
    const Fc2 c;
    const AtmosphereState atm = atmosphere_at(c.condition);
    FullAnalysis out;
    std::size_t i = 0;
    for (auto _ : state) {
        const TrimResult tr = trim(c.aircraft, atm, speed_at(i++), c.condition.gravity_mps2);
        full_analysis(c.aircraft, c.pitch, c.condition, atm, tr, out, parts);
        benchmark::DoNotOptimize(out.modes.phugoid.damping_ratio);
    }
    state.SetItemsProcessed(state.iterations());
}

void FullModelPoint(benchmark::State& state) { full_model_points(state, full_part_all); }
BENCHMARK(FullModelPoint);

// Only what the modes' columns read (a sweep of s1_full, the phugoid's and the short period's
// omega_n, zeta and period): no reductions, comparison or levels.
void FullModelPointModesOnly(benchmark::State& state) { full_model_points(state, full_part_none); }
BENCHMARK(FullModelPointModesOnly);

// The same with the atmosphere computed at every point (a sweep over altitude).
void FullModelPointWithAtmosphere(benchmark::State& state) {
    Fc2 c;
    FullAnalysis out;
    std::size_t i = 0;
    for (auto _ : state) {
        c.condition.altitude_m = 10.0 * static_cast<double>(i % 1000);
        const AtmosphereState atm = atmosphere_at(c.condition);
        const TrimResult tr = trim(c.aircraft, atm, speed_at(i++), c.condition.gravity_mps2);
        full_analysis(c.aircraft, c.pitch, c.condition, atm, tr, out);
        benchmark::DoNotOptimize(out.modes.phugoid.damping_ratio);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(FullModelPointWithAtmosphere);

// The quintics of 1000 points, for the root methods alone.
struct Models {
    std::vector<Quintic> quintics;
    std::vector<Matrix5d> matrices;
    Models() {
        const Fc2 c;
        const AtmosphereState atm = atmosphere_at(c.condition);
        for (std::size_t i = 0; i < 1000; ++i) {
            const TrimResult tr = trim(c.aircraft, atm, speed_at(i), c.condition.gravity_mps2);
            const FullModel f = *full_linearize(c.aircraft, c.pitch, c.condition, atm, tr).model;
            quintics.push_back(characteristic(f));
            matrices.push_back(f.A());
        }
    }
};
const Models& models() {
    static const Models m;
    return m;
}

void RootsByDeflation(benchmark::State& state) {
    const Models& m = models();
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(quintic_roots(m.quintics[i++ % 1000]));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(RootsByDeflation);

void RootsByCompanionMatrix(benchmark::State& state) {
    const Models& m = models();
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(quintic_roots_companion(m.quintics[i++ % 1000]));
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(RootsByCompanionMatrix);

void RootsByEigenSolverOnA(benchmark::State& state) {
    const Models& m = models();
    std::size_t i = 0;
    for (auto _ : state) {
        const Eigen::EigenSolver<Matrix5d> es(m.matrices[i++ % 1000], false);
        benchmark::DoNotOptimize(es.eigenvalues()(0));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(RootsByEigenSolverOnA);

void CharacteristicQuintic(benchmark::State& state) {
    const Fc2 c;
    const AtmosphereState atm = atmosphere_at(c.condition);
    const TrimResult tr = trim(c.aircraft, atm, 84.88, c.condition.gravity_mps2);
    const FullModel f = *full_linearize(c.aircraft, c.pitch, c.condition, atm, tr).model;
    for (auto _ : state) benchmark::DoNotOptimize(characteristic(f));
}
BENCHMARK(CharacteristicQuintic);

// The analysis alone, at a fixed trim: everything of FullModelPoint but the trim.
void FullAnalysisAtTrim(benchmark::State& state) {
    const Fc2 c;
    const AtmosphereState atm = atmosphere_at(c.condition);
    const TrimResult tr = trim(c.aircraft, atm, 84.88, c.condition.gravity_mps2);
    FullAnalysis out;
    for (auto _ : state) {
        full_analysis(c.aircraft, c.pitch, c.condition, atm, tr, out);
        benchmark::DoNotOptimize(out.modes.phugoid.damping_ratio);
    }
}
BENCHMARK(FullAnalysisAtTrim);

// The reduced phugoids alone: the quasi-static and first-order cubics and the CG model's.
void ReducedPhugoids(benchmark::State& state) {
    const Fc2 c;
    const AtmosphereState atm = atmosphere_at(c.condition);
    const TrimResult tr = trim(c.aircraft, atm, 84.88, c.condition.gravity_mps2);
    const FullModel f = *full_linearize(c.aircraft, c.pitch, c.condition, atm, tr).model;
    for (auto _ : state) {
        benchmark::DoNotOptimize(quasi_static(f, c.pitch));
        benchmark::DoNotOptimize(quasi_static_1(f));
        benchmark::DoNotOptimize(cubic_phugoid(linearize(c.aircraft, atm, tr, c.condition.gravity_mps2)));
    }
}
BENCHMARK(ReducedPhugoids);

void TrimOnly(benchmark::State& state) {
    const Fc2 c;
    const AtmosphereState atm = atmosphere_at(c.condition);
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(trim(c.aircraft, atm, speed_at(i++), c.condition.gravity_mps2));
}
BENCHMARK(TrimOnly);

}  // namespace

BENCHMARK_MAIN();
