// The free-response history (core/history): the analytic history and its mode shares against the
// matrix exponential and the eigen-decomposition, and the notes' decay tables.
#include <cmath>
#include <complex>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "core/analysis.hpp"
#include "core/history.hpp"
#include "core/time_grid.hpp"
#include "linear_algebra.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid::test;

phugoid::Analysis analysis_of(const phugoid::Case& c) { return phugoid::analyze(c); }

struct HistoryCase {
    std::string name;
    phugoid::Case c;
};
void PrintTo(const HistoryCase& h, std::ostream* os) { *os << h.name; }

std::vector<HistoryCase> history_cases() {
    phugoid::Condition constant = level_flight(0.0, 200.0);
    constant.atmosphere = phugoid::AtmosphereModel::constant_density;
    return {
        {"MirageSeaLevel", aircraft_case(mirage(), level_flight(0.0, 200.0), {perturbation(0.01, 0.0, 0.0)})},
        {"Mirage12km", aircraft_case(mirage(), level_flight(12000.0, 200.0), {perturbation(0.05, 30.0, 0.0)})},
        {"ConstantDensity", aircraft_case(mirage(), constant, {perturbation(0.01, 10.0, 0.001)})},
        {"AirbusCaseC", linear_case(airbus(), {perturbation(0.01, 10.0, 0.01745)})},
        {"DraggyThreeRealRoots", aircraft_case(draggy_mirage(), level_flight(0.0, 80.0), {perturbation(0.02, -15.0, 0.002)})},
    };
}

class HistoryOf : public testing::TestWithParam<HistoryCase> {};

TEST_P(HistoryOf, AnalyticHistoryMatchesMatrixExponential) {
    const phugoid::Analysis an = analysis_of(GetParam().c);
    ASSERT_TRUE(an.ok());
    phugoid::ResponseRequest rq;
    rq.grid = phugoid::TimeGrid{3600.0, 7.0};
    const phugoid::ResponseRun r = phugoid::response_run(GetParam().c, an.cg(), rq);
    const Eigen::Matrix3d A = an.model->A();
    std::vector<Eigen::Vector3d> exact;
    Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
    for (double t : r.times) {
        exact.push_back(matrix_exponential(A * t) * r.x0);
        amplitude = amplitude.cwiseMax(exact.back().cwiseAbs());
    }
    ASSERT_GT(r.times.size(), 500u);
    for (std::size_t k = 0; k < r.times.size(); ++k)
        for (int i = 0; i < 3; ++i)
            ASSERT_LE(std::abs(r.linear.total[k](i) - exact[k](i)), 1e-9 * amplitude(i))
                << "t = " << r.times[k] << ", variable " << i << ": " << show(r.linear.total[k](i)) << " vs expm "
                << show(exact[k](i));
}

TEST_P(HistoryOf, ModeSharesAreTheEigenvectorProjections) {
    // Oracle: x0 = sum c_j v_j by Eigen's eigen-decomposition; the aperiodic share is c_1 v_1 e^{s1 t}
    // (the real eigenvalue nearest s1), the oscillatory share the rest.
    const phugoid::Analysis an = analysis_of(GetParam().c);
    const phugoid::ResponseRun r = phugoid::response_run(GetParam().c, an.cg(), {});
    ASSERT_FALSE(r.linear.aperiodic.empty());
    const EigenPairs es = eigen_pairs(an.model->A());
    const Eigen::Vector3cd lambda = es.values;
    const Eigen::Matrix3cd V = es.vectors;
    const Eigen::Vector3cd c = solve_complex(V, r.x0.cast<std::complex<double>>());
    Eigen::Index j1 = 0;
    for (Eigen::Index j = 0; j < 3; ++j)
        if (std::abs(lambda(j) - an.roots.s1) < std::abs(lambda(j1) - an.roots.s1)) j1 = j;
    Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();
    for (const auto& x : r.linear.total) amplitude = amplitude.cwiseMax(x.cwiseAbs());
    for (std::size_t k = 0; k < r.times.size(); k += 13) {
        const double t = r.times[k];
        const Eigen::Vector3d aperiodic = (c(j1) * V.col(j1) * std::exp(lambda(j1) * t)).real();
        for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(r.linear.aperiodic[k](i), aperiodic(i), 1e-9 * amplitude(i)) << "t = " << t << ", variable " << i;
            EXPECT_NEAR(r.linear.aperiodic[k](i) + r.linear.oscillatory[k](i), r.linear.total[k](i), 1e-12 * amplitude(i));
        }
        if (HasFailure()) break;
    }
}

INSTANTIATE_TEST_SUITE_P(Cases, HistoryOf, testing::ValuesIn(history_cases()),
                         [](const testing::TestParamInfo<HistoryCase>& param_info) { return param_info.param.name; });

TEST(DecayTables, ReproduceTheNotesAppendix1WithErrata5And6) {
    // Notes App. 1 (Mirage, sea level): e^{s1 t} 0.810, 0.656, 0.532 at 1-3 min, 0.431 at 4 min
    // (the notes print 0.122, errata #5), 0.122 at 10 min, and at 20 min e^{-3.50827e-3 * 1200}
    // = 0.014848 (the notes print 0.015); e^{aT k}: 0.478, 0.228, 0.109 and 0.0249 at 5T (errata #6).
    const phugoid::Analysis an = analysis_of(aircraft_case(mirage(), level_flight(0.0, 200.0)));
    const phugoid::DecayTables d = phugoid::decay_tables(an.roots);
    ASSERT_EQ(d.aperiodic.size(), 6u);
    ASSERT_EQ(d.phugoid.size(), 4u);
    EXPECT_PRINTED(d.aperiodic[0].value, 0.810);
    EXPECT_PRINTED(d.aperiodic[1].value, 0.656);
    EXPECT_PRINTED(d.aperiodic[2].value, 0.532);
    EXPECT_PRINTED(d.aperiodic[3].value, 0.431);
    EXPECT_PRINTED(d.aperiodic[4].value, 0.122);
    EXPECT_PRINTED(d.aperiodic[5].value, 0.01485);
    EXPECT_EQ(d.aperiodic[5].t_s, 1200.0);
    EXPECT_PRINTED(d.phugoid[0].value, 0.478);
    EXPECT_PRINTED(d.phugoid[1].value, 0.228);
    EXPECT_PRINTED(d.phugoid[2].value, 0.109);
    EXPECT_PRINTED(d.phugoid[3].value, 0.0249);
    EXPECT_PRINTED(d.phugoid[3].t_s, 420.82);  // 5T, T = 84.1642 s
}

TEST(DecayTables, ThreeRealRootsHaveNoPhugoidTable) {
    const phugoid::Analysis an = analysis_of(aircraft_case(draggy_mirage(), level_flight(0.0, 80.0)));
    ASSERT_EQ(an.roots.kind, phugoid::RootsKind::real);
    EXPECT_TRUE(phugoid::decay_tables(an.roots).phugoid.empty());
}

}  // namespace
