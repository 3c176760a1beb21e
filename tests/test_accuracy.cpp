// The trim and the cubic's roots against long-double references at many random flight conditions:
// the fast solvers (Newton from a close start, deflation) must be accurate to a few ulps of the
// problem's scale, whatever the aircraft, engine law, altitude and speed.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <random>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;
using Long = long double;

constexpr double eps = 0x1p-52;

// A random aircraft around the Mirage III (polar, slope, thrust angle, loading) with a random
// engine law, at a random altitude and speed: draws that do not trim are skipped by the caller.
Case random_case(std::mt19937_64& rng) {
    auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    Aircraft ac = mirage();
    ac.mass_kg = uniform(2000.0, 300000.0);
    ac.wing_area_m2 = uniform(15.0, 500.0);
    ac.CL0 = uniform(0.0, 0.4);
    ac.CL_alpha_per_rad = uniform(2.0, 6.0);
    ac.CD0 = uniform(0.01, 0.05);
    ac.k = uniform(0.03, 0.4);
    ac.thrust_angle_rad = uniform(-5.0, 5.0) * deg;
    ac.engine = Engine{uniform(-1.0, 1.0), uniform(0.0, 1.5), ""};
    return aircraft_case(ac, level_flight(uniform(0.0, 15000.0), uniform(40.0, 600.0)));
}

Long cubic(const Characteristic& c, Long s) { return ((s + Long(c.A1)) * s + Long(c.A2)) * s + Long(c.A3); }
Long cubic_slope(const Characteristic& c, Long s) { return (3.0L * s + 2.0L * Long(c.A1)) * s + Long(c.A2); }
std::complex<Long> cubic(const Characteristic& c, std::complex<Long> s) {
    return ((s + Long(c.A1)) * s + Long(c.A2)) * s + Long(c.A3);
}
std::complex<Long> cubic_slope(const Characteristic& c, std::complex<Long> s) {
    return (3.0L * s + Long(2.0 * c.A1)) * s + Long(c.A2);
}

// The root of the same (double) cubic nearest to `root`, by Newton's method in long double.
template <typename T>
T reference_root(const Characteristic& c, T root) {
    for (int i = 0; i < 6; ++i) root -= cubic(c, root) / cubic_slope(c, root);
    return root;
}

// A root's error is a few ulps of the spectral scale times its condition: scale / the distance to
// the nearest other root (large only near a double root, a damping ratio near 1).
TEST(Accuracy, RootsAreWithinAFewUlpsOfTheSpectralScaleTimesTheirCondition) {
    std::mt19937_64 rng(20261215);
    int checked = 0;
    double worst_s1 = 0.0, worst_pair = 0.0;
    for (int i = 0; i < 20000; ++i) {
        Analysis an;
        analyze_summary(random_case(rng), an);
        if (!an.ok() || an.roots.kind != RootsKind::oscillatory) continue;
        ++checked;
        const Characteristic& c = an.characteristic;
        const Roots& r = an.roots;
        const std::complex<Long> pair = reference_root(c, std::complex<Long>(Long(r.a), Long(r.b)));
        const Long s1 = reference_root(c, Long(r.s1));
        const Long scale = std::max(std::abs(s1), std::abs(pair));
        const Long s1_to_pair = std::abs(pair - s1);
        const Long condition_s1 = std::max(1.0L, scale / s1_to_pair);
        const Long condition_pair = std::max(1.0L, scale / std::min(s1_to_pair, 2.0L * pair.imag()));
        worst_s1 = std::max(worst_s1, static_cast<double>(std::abs(Long(r.s1) - s1) / (scale * condition_s1)));
        worst_pair = std::max(worst_pair, static_cast<double>(std::abs(std::complex<Long>(Long(r.a), Long(r.b)) - pair) /
                                                              (scale * condition_pair)));
    }
    EXPECT_GT(checked, 10000);
    EXPECT_LE(worst_s1, 8.0 * eps);
    EXPECT_LE(worst_pair, 8.0 * eps);
}

// The level-flight residual f(alpha) = C_L + C_D tan(alpha + alpha_F) - m g/(q S) of a trimmed
// case, in long double from the inputs (q from the density and speed, not the trim's rounded q).
struct LongResidual {
    const Aircraft& ac;
    Long W;
    LongResidual(const Case& cs, const Analysis& an)
        : ac(*cs.aircraft),
          W(Long(ac.mass_kg) * Long(g0) /
            (0.5L * Long(an.atmosphere->density_kg_m3) * Long(an.trim->speed_mps) * Long(an.trim->speed_mps) *
             Long(ac.wing_area_m2))) {}
    Long CL(Long alpha) const { return Long(ac.CL0) + Long(ac.CL_alpha_per_rad) * alpha; }
    Long CD(Long alpha) const { return Long(ac.CD0) + Long(ac.k) * CL(alpha) * CL(alpha); }
    Long drag_term(Long alpha) const { return CD(alpha) * std::tan(alpha + Long(ac.thrust_angle_rad)); }
    Long operator()(Long alpha) const { return CL(alpha) + drag_term(alpha) - W; }
};

// Calls check(case, analysis) for each of `count` random cases that trims at 30 deg or below, and
// returns how many did; stops at a fatal failure. Above 30 deg (where analyze warns) the trims near
// a vertical thrust line are so ill conditioned that the rounding of alpha alone moves tan by many
// ulps.
template <class Check>
int for_each_trim(std::uint64_t seed, int count, Check check) {
    std::mt19937_64 rng(seed);
    int checked = 0;
    for (int i = 0; i < count && !::testing::Test::HasFatalFailure(); ++i) {
        const Case cs = random_case(rng);
        Analysis an;
        analyze_summary(cs, an);
        if (!an.ok() || an.trim->alpha_rad > 30.0 * deg) continue;
        ++checked;
        check(cs, an);
    }
    return checked;
}

TEST(Accuracy, TrimResidualIsAtRoundingLevelInLongDouble) {
    double worst_residual = 0.0, worst_tan = 0.0;
    const int checked = for_each_trim(15122026, 20000, [&](const Case& cs, const Analysis& an) {
        const Aircraft& ac = *cs.aircraft;
        const TrimResult& t = *an.trim;
        const LongResidual f(cs, an);
        const Long alpha = Long(t.alpha_rad);
        // f's rounding level at the trim: the size of its terms, alpha's own included, times an ulp.
        const Long terms = std::abs(Long(ac.CL0)) + std::abs(Long(ac.CL_alpha_per_rad) * alpha) +
                           std::abs(f.drag_term(alpha)) + f.W;
        worst_residual = std::max(worst_residual, static_cast<double>(std::abs(f(alpha)) / terms));
        // The tangent the linear model uses, at the angle it stands for (the rounded alpha + alpha_F),
        // to a few ulps, or absolutely near theta = 0 where C_D tan is negligible anyway.
        const Long tan_reference = std::tan(Long(t.theta_rad));
        worst_tan = std::max(worst_tan, static_cast<double>(std::abs(Long(t.tan_theta) - tan_reference) /
                                                            std::max(std::abs(tan_reference), 1e-3L)));
    });
    EXPECT_GT(checked, 10000);
    // A few ulps: W itself carries the rounding of m g/(q S) (q = rho V^2/2), about 4 of them.
    EXPECT_LE(worst_residual, 16.0 * eps);
    EXPECT_LE(worst_tan, 4.0 * eps);
}

// The trim is the smallest positive-lift root: f < 0 everywhere between zero lift and it (checked
// in long double at 200 points), also where the thrust line points below the flight path.
TEST(Accuracy, TrimIsTheSmallestPositiveLiftRoot) {
    const int checked = for_each_trim(1512, 2000, [](const Case& cs, const Analysis& an) {
        const Aircraft& ac = *cs.aircraft;
        const TrimResult& t = *an.trim;
        const LongResidual f(cs, an);
        const Long zero_lift = -Long(ac.CL0) / Long(ac.CL_alpha_per_rad);
        const Long below = Long(t.alpha_rad) - 1e-9L * std::max(std::abs(Long(t.alpha_rad)), 1e-3L);
        for (int k = 0; k <= 200; ++k) {
            const Long alpha = zero_lift + (below - zero_lift) * k / 200;
            ASSERT_LT(f(alpha), 0.0L)
                << "a root below the trim at alpha = " << static_cast<double>(alpha) << " (trim " << t.alpha_rad << ")";
        }
    });
    EXPECT_GT(checked, 1000);
}

}  // namespace
