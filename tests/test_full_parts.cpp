// The parts of the full analysis a sweep asks for (FullParts, from its columns): what is computed is
// the same whatever is asked, what is not asked is left empty, and a sweep of any one column writes
// the values of the sweep of all of them.
#include <cstddef>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/full_analysis.hpp"
#include "io/columns.hpp"
#include "test_full_model_cases.hpp"
#include "test_support.hpp"

namespace phugoid::test {
namespace {

using full::boeing_fc2;
using full::Fc2;
using full::FullCase;

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

FullAnalysis analysis_of(const FullCase& c, double speed_mps, FullParts parts, FullAnalysis out = {}) {
    const AtmosphereState atm = atmosphere_at(c.condition);
    const TrimResult tr = trim(c.aircraft, atm, speed_mps, c.condition.gravity_mps2);
    full_analysis(c.aircraft, c.pitch, c.condition, atm, tr, out, parts);
    return out;
}

TEST(FullParts, ModesAreBitIdenticalWhateverIsAsked) {
    const FullCase c = boeing_fc2(Fc2::physical);
    for (const double V : {70.0, 84.88, 120.0, 200.0}) {
        const FullAnalysis all = analysis_of(c, V, full_part_all);
        const FullAnalysis none = analysis_of(c, V, full_part_none);
        ASSERT_TRUE(all.ok() && none.ok()) << V;
        for (std::size_t i = 0; i < 5; ++i) {
            EXPECT_TRUE(same_bits(all.characteristic.c[i], none.characteristic.c[i])) << V << " c" << i + 1;
            EXPECT_TRUE(same_bits(all.eigenvalues[i].real(), none.eigenvalues[i].real())) << V << " root " << i;
            EXPECT_TRUE(same_bits(all.eigenvalues[i].imag(), none.eigenvalues[i].imag())) << V << " root " << i;
        }
        EXPECT_TRUE(same_bits(*all.modes.phugoid.damping_ratio, *none.modes.phugoid.damping_ratio)) << V;
        EXPECT_TRUE(same_bits(*all.modes.short_period.natural_frequency_rad_s,
                              *none.modes.short_period.natural_frequency_rad_s)) << V;
        EXPECT_TRUE(same_bits(all.trim.static_margin, none.trim.static_margin)) << V;
    }
}

TEST(FullParts, EachPartMatchesTheFullAnalysis) {
    const FullCase c = boeing_fc2(Fc2::physical);
    const FullAnalysis all = analysis_of(c, 84.88, full_part_all);
    const FullAnalysis qs = analysis_of(c, 84.88, full_part_quasi_static);
    ASSERT_TRUE(all.quasi_static && qs.quasi_static);
    EXPECT_TRUE(same_bits(*all.quasi_static->model.phugoid.period_s, *qs.quasi_static->model.phugoid.period_s));
    const FullAnalysis fq = analysis_of(c, 84.88, full_part_flying_qualities | full_part_cg_flying_qualities);
    EXPECT_EQ(fq.flying_qualities.level, all.flying_qualities.level);
    EXPECT_EQ(fq.cg_flying_qualities.level, all.cg_flying_qualities.level);
    EXPECT_EQ(fq.flying_qualities.level, FlyingQualitiesLevel::level_2);  // zeta 0.0124 (config's comment)
    EXPECT_EQ(fq.cg_flying_qualities.level, FlyingQualitiesLevel::level_1);
    // The comparison needs every reduction: asking for it computes them all.
    const FullAnalysis cmp = analysis_of(c, 84.88, full_part_comparison);
    EXPECT_TRUE(same_bits(*cmp.comparison.cg.rel_error_period, *all.comparison.cg.rel_error_period));
    EXPECT_TRUE(same_bits(*cmp.comparison.phillips.rel_error_period, *all.comparison.phillips.rel_error_period));
    EXPECT_TRUE(cmp.quasi_static_1.has_value());
}

// Guards against a reused FullAnalysis (one per sweep thread) keeping the parts of an earlier point.
TEST(FullParts, PartsNotAskedAreEmptiedInAReusedAnalysis) {
    const FullCase c = boeing_fc2(Fc2::physical);
    const FullAnalysis reused = analysis_of(c, 120.0, full_part_none, analysis_of(c, 84.88, full_part_all));
    EXPECT_FALSE(reused.quasi_static.has_value());
    EXPECT_FALSE(reused.quasi_static_1.has_value());
    EXPECT_FALSE(reused.phillips.eigenvalue.has_value());
    EXPECT_FALSE(reused.comparison.cg.rel_error_period.has_value());
    EXPECT_FALSE(reused.cg.phugoid.period_s.has_value());
}

// One sweep of every full-model column, then one sweep per column: the same values, row by row.
TEST(FullParts, ASweepOfOneColumnWritesTheValuesOfTheSweepOfAll) {
    const std::vector<std::string> vary = {"sweep", config("boeing-747-approach.yaml"), "--vary",
                                           "condition.speed=60:300:40", "--vary", "condition.altitude=0:9000:4500"};
    std::vector<std::string> names;
    std::string list;
    for (const io::Column& col : io::columns(true)) {
        if (!col.full_model) continue;
        names.emplace_back(col.name);
        list += (list.empty() ? "" : ",") + names.back();
    }
    ASSERT_GE(names.size(), 16u);
    std::vector<std::string> args = vary;
    args.insert(args.end(), {"--columns", list});
    const Result all = run(args);
    ASSERT_EQ(all.code, 0) << all.err;
    std::vector<std::vector<std::string>> rows;  // the fields of each row (none holds a comma)
    std::istringstream all_lines(all.out);
    std::string line;
    std::getline(all_lines, line);
    EXPECT_EQ(line, list);
    while (std::getline(all_lines, line)) {
        std::vector<std::string>& fields = rows.emplace_back();
        std::size_t start = 0;
        for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1)
            fields.push_back(line.substr(start, comma - start));
        fields.push_back(line.substr(start));
        ASSERT_EQ(fields.size(), names.size()) << line;
    }
    ASSERT_EQ(rows.size(), 21u);  // 7 speeds x 3 altitudes
    for (std::size_t k = 0; k < names.size(); ++k) {
        args = vary;
        args.insert(args.end(), {"--columns", names[k]});
        const Result one = run(args);
        ASSERT_EQ(one.code, 0) << one.err;
        std::istringstream lines(one.out);
        std::getline(lines, line);
        EXPECT_EQ(line, names[k]);
        for (const std::vector<std::string>& row : rows) {
            ASSERT_TRUE(std::getline(lines, line)) << names[k];
            EXPECT_EQ(line, row[k]) << names[k];
        }
    }
}

}  // namespace
}  // namespace phugoid::test
