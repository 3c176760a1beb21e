// The ISA layer boundaries: the real height <-> pressure altitude map on an off-ISA day against a
// high-accuracy quadrature, and the nonlinear integrations across the 11 km kink against an
// independent fixed-step RK4 with tiny steps.
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/atmosphere.hpp"
#include "core/full_analysis.hpp"
#include "core/full_simulate.hpp"
#include "core/linear_model.hpp"
#include "core/simulate.hpp"
#include "test_full_model_cases.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

// ISA temperature from the published table (ISO 2533): layer bases (m), temperatures (K), lapse (K/m).
double isa_table_temperature(double H) {
    struct Layer { double base, T, lapse; };
    const Layer table[] = {{0, 288.15, -0.0065}, {11000, 216.65, 0}, {20000, 216.65, 0.001}, {32000, 228.65, 0.0028},
                           {47000, 270.65, 0}, {51000, 270.65, -0.0028}, {71000, 214.65, -0.002}};
    const Layer* l = &table[0];
    for (const Layer& t : table)
        if (H >= t.base) l = &t;
    return l->T + l->lapse * (H - l->base);
}

// z(H1) - z(H0) = integral of (T_isa + dT)/T_isa dH: composite Simpson on each layer's piece.
double quadrature_height(double H0, double H1, double offset_K) {
    const double sign = H1 >= H0 ? 1.0 : -1.0;
    const double lo = std::min(H0, H1), hi = std::max(H0, H1);
    std::vector<double> cuts{lo};
    for (double b : {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0})
        if (b > lo && b < hi) cuts.push_back(b);
    cuts.push_back(hi);
    double z = 0.0;
    for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
        const int n = 2000;
        const double a = cuts[p], h = (cuts[p + 1] - a) / n;
        // Midpoints of the piece's intervals keep each evaluation inside the layer.
        auto f = [&](double H) {
            const double inside = std::clamp(H, a + 1e-9 * h, cuts[p + 1] - 1e-9 * h);
            const double T = isa_table_temperature(inside);
            return (T + offset_K) / T;
        };
        double sum = f(a) + f(cuts[p + 1]);
        for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
        z += sum * h / 3.0;
    }
    return sign * z;
}

struct MapCase {
    double from_m, to_m, offset_K;
};

TEST(PressureAltitudeMap, HeightMatchesQuadratureInAndAcrossLayers) {
    const MapCase cases[] = {{9000, 9300, 15}, {9000, 8700, -25}, {10800, 11300, -25}, {11300, 10800, -25},
                             {12000, 12400, 15}, {19800, 20400, -40}, {31000, 33500, 30}, {46500, 51500, -60}};
    for (const MapCase& c : cases) {
        const double expected = quadrature_height(c.from_m, c.to_m, c.offset_K);
        EXPECT_REL(phugoid::height_between(c.from_m, c.to_m, c.offset_K), expected, 1e-12)
            << c.from_m << " -> " << c.to_m << " at ISA" << c.offset_K;
    }
}

// Guards against the midpoint rule (1.7e-6 of the motion inside a layer, 5.9e-5 across 11 km at ISA-25).
TEST(PressureAltitudeMap, RealHeightMapsToThePressureAltitudeOfTheQuadrature) {
    const MapCase cases[] = {{9000, 9300, 15}, {10800, 11300, -25}, {11300, 10800, -25}, {10950, 11250, -25},
                             {12000, 11900, 15}, {19800, 20400, -40}, {46500, 51500, -60}, {-4000, -4500, 40}};
    for (const MapCase& c : cases) {
        const double dz = quadrature_height(c.from_m, c.to_m, c.offset_K);
        const double H = phugoid::pressure_altitude_above(c.from_m, dz, c.offset_K);
        EXPECT_LT(std::abs(H - c.to_m), 1e-10 * std::abs(c.to_m - c.from_m))
            << c.from_m << " -> " << c.to_m << " at ISA" << c.offset_K << ": " << H;
        phugoid::Condition cond = level_flight(c.from_m, 200.0);
        cond.isa_offset_K = c.offset_K;
        EXPECT_EQ(phugoid::pressure_altitude_at(cond, dz), H);
    }
    EXPECT_EQ(phugoid::pressure_altitude_above(10950.0, 0.0, -25.0), 10950.0);
    EXPECT_EQ(phugoid::pressure_altitude_above(11000.0, -100.0, 0.0), 10900.0);
}

std::string scientific(double x) {
    std::ostringstream s;
    s << std::scientific << std::setprecision(2) << x;
    return s.str();
}

// Classical RK4 with a fixed step, the independent oracle of the integrations; samples every `every` steps.
template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
std::vector<Vec<N>> rk4(const std::function<Vec<N>(const Vec<N>&)>& f, Vec<N> x, double h, int steps, int every) {
    std::vector<Vec<N>> out{x};
    for (int k = 1; k <= steps; ++k) {
        const auto k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
        x += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        if (k % every == 0) out.push_back(x);
    }
    return out;
}

// Guards against steps across the 11 km kink: 1.4e-8 of the motion against the claimed 1e-8.
TEST(LayerCrossing, NonlinearHistoryFrom10950mMatchesFineRk4) {
    for (double offset_K : {0.0, -25.0}) {
        phugoid::Condition cond = level_flight(10950.0, 200.0);
        cond.isa_offset_K = offset_K;
        const double V = 200.0;
        const Eigen::Vector3d x0(10.0 / V, 0.0, 0.0);
        const phugoid::Case c = aircraft_case(mirage(), cond, {perturbation(x0(0), x0(1), x0(2))});
        const phugoid::Analysis a = phugoid::analyze(c);
        ASSERT_TRUE(a.ok());
        const double t_end = 400.0, h = 0.005;
        const int steps = static_cast<int>(std::lround(t_end / h)), every = 100;  // samples every 0.5 s
        std::vector<double> times;
        for (int k = 0; k <= steps / every; ++k) times.push_back(0.5 * k);
        const phugoid::Simulation sim =
            phugoid::simulate(mirage(), cond, *a.trim, x0, Eigen::Vector2d::Zero(), times);
        ASSERT_EQ(sim.status, phugoid::SimulationStatus::ok) << sim.stopped_at_s;
        const auto f = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
            return phugoid::nonlinear_rates(mirage(), cond, *a.trim, x, Eigen::Vector2d::Zero());
        };
        const auto oracle = rk4<3>(f, x0, h, steps, every);
        ASSERT_EQ(oracle.size(), sim.states.size());
        double error = 0.0, size = 0.0, low = 1e9, high = -1e9;
        for (std::size_t k = 0; k < oracle.size(); ++k) {
            error = std::max(error, phugoid::scaled_size(sim.states[k] - oracle[k], V, g0));
            size = std::max(size, phugoid::scaled_size(oracle[k], V, g0));
            low = std::min(low, oracle[k](1));
            high = std::max(high, oracle[k](1));
        }
        EXPECT_LT(low + 10950.0, 11000.0);  // the motion does cross the boundary
        EXPECT_GT(high + 10950.0, 11000.0);
        EXPECT_LT(error / size, phugoid::integrator_accuracy) << "ISA" << offset_K;
        RecordProperty("relative_error_isa" + std::to_string(static_cast<int>(offset_K)), scientific(error / size));
    }
}

TEST(LayerCrossing, FullNonlinearHistoryFrom10950mMatchesFineRk4) {
    using namespace phugoid;
    using namespace phugoid::test::full;
    FullCase c = boeing_fc2(Fc2::physical);
    c.condition = level_flight(10950.0, 0.0);
    c.condition.speed_mps.reset();
    c.condition.mach = 0.7;
    const Solved s = solve(c);
    const double V = s.trim.speed_mps;
    Vector5d x0;
    x0 << 10.0 / V, 0.0, 0.0, 0.0, 0.0;
    const double t_end = 300.0, h = 0.004;
    const int steps = static_cast<int>(std::lround(t_end / h)), every = 125;
    std::vector<double> times;
    for (int k = 0; k <= steps / every; ++k) times.push_back(0.5 * k);
    const FullSimulation sim =
        full_simulate(c.aircraft, c.pitch, c.condition, s.trim, x0, Eigen::Vector2d::Zero(), times);
    ASSERT_TRUE(sim.ok());
    ASSERT_EQ(sim.states.size(), times.size());
    const auto f = [&](const Vector5d& x) -> Vector5d {
        return full_nonlinear_rates(c.aircraft, c.pitch, c.condition, s.trim, x, Eigen::Vector2d::Zero());
    };
    const auto oracle = rk4<5>(f, x0, h, steps, every);
    Vector5d scale;
    scale << 1.0, g0 / (V * V), 1.0, 1.0, c.pitch.chord_m / (2.0 * V);
    double error = 0.0, size = 0.0, low = 1e9, high = -1e9;
    for (std::size_t k = 0; k < oracle.size(); ++k) {
        error = std::max(error, (sim.states[k] - oracle[k]).cwiseProduct(scale).cwiseAbs().maxCoeff());
        size = std::max(size, oracle[k].cwiseProduct(scale).cwiseAbs().maxCoeff());
        low = std::min(low, oracle[k](1));
        high = std::max(high, oracle[k](1));
    }
    EXPECT_LT(low + 10950.0, 11000.0);
    EXPECT_GT(high + 10950.0, 11000.0);
    EXPECT_LT(error / size, 1e-9);  // 8.5e-9 with steps across the kink, 1.3e-10 restarted there
    RecordProperty("relative_error", scientific(error / size));
}

}  // namespace
