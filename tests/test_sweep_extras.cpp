// phugoid sweep beyond one machine (--shard K/N), the progress line's time left, and the column
// of a key varied with a unit, in that unit.
#include <cstddef>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "io/case_loader.hpp"
#include "io/input_error.hpp"
#include "io/sweep_sink.hpp"
#include "io/sweep_spec.hpp"
#include "io/units.hpp"
#include "test_support.hpp"

namespace {

using namespace phugoid;
using namespace phugoid::test;

Result sweep(const std::vector<std::string>& vary, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"sweep", config("mirage-iii.yaml")};
    for (const std::string& v : vary) {
        args.push_back("--vary");
        args.push_back(v);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args);
}

const Case& mirage_case() {
    static const Case c = io::load_case({{config("mirage-iii.yaml")}}, {});
    return c;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

std::vector<std::string> fields(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) out.push_back(field);
    return out;
}

// ---- --shard K/N ----

TEST(SweepShard, BlocksAreContiguousBalancedAndCoverThePoints) {
    using Range = std::pair<std::size_t, std::size_t>;
    EXPECT_EQ(io::shard_points({1, 1}, 0), Range(0, 0));
    EXPECT_EQ(io::shard_points({1, 1}, 7), Range(0, 7));
    // 5 points in 3 shards: 2 + 2 + 1, the larger blocks first.
    EXPECT_EQ(io::shard_points({1, 3}, 5), Range(0, 2));
    EXPECT_EQ(io::shard_points({2, 3}, 5), Range(2, 4));
    EXPECT_EQ(io::shard_points({3, 3}, 5), Range(4, 5));
    // Fewer points than shards: the last shards are empty.
    EXPECT_EQ(io::shard_points({1, 4}, 2), Range(0, 1));
    EXPECT_EQ(io::shard_points({2, 4}, 2), Range(1, 2));
    EXPECT_EQ(io::shard_points({3, 4}, 2), Range(2, 2));
    EXPECT_EQ(io::shard_points({1, 4}, 1), Range(0, 1));
    EXPECT_EQ(io::shard_points({2, 4}, 1), Range(1, 1));
    EXPECT_EQ(io::shard_points({4, 4}, 1), Range(1, 1));
    // The largest sweep in the most shards: no overflow.
    EXPECT_EQ(io::shard_points({1000000, 1000000}, 100000000), Range(99999900, 100000000));
}

// The outputs of shards 1..N concatenated, the whole sweep's byte for byte; each shard exits 4
// exactly when one of its points has no trim.
void expect_shards_concatenate(const std::vector<std::string>& vary, const std::string& format) {
    const Result whole = sweep(vary, {"--format", format});
    ASSERT_TRUE(whole.code == 0 || whole.code == 4) << whole.err;
    const std::size_t rows = lines(whole.out).size() - (format == "csv" ? 1 : 0);
    for (std::size_t n = 1; n <= 4; ++n) {
        std::string joined;
        std::size_t largest = 0, smallest = rows;
        for (std::size_t k = 1; k <= n; ++k) {
            const Result part = sweep(vary, {"--format", format, "--shard", std::to_string(k) + "/" + std::to_string(n)});
            const bool failed = part.out.find("no_trim") != std::string::npos;
            EXPECT_EQ(part.code, failed ? 4 : 0) << "shard " << k << "/" << n << ": " << part.err;
            const std::size_t part_rows = lines(part.out).size() - (format == "csv" && k == 1 ? 1 : 0);
            largest = std::max(largest, part_rows);
            smallest = std::min(smallest, part_rows);
            joined += part.out;
        }
        EXPECT_EQ(joined, whole.out) << "--shard K/" << n << " of " << ::testing::PrintToString(vary) << ", " << format;
        EXPECT_LE(largest - smallest, 1u) << "shards of " << rows << " points in " << n;
    }
}

TEST(SweepShard, ConcatenationIsTheWholeSweepForCsvAndJson) {
    const std::vector<std::vector<std::string>> grids = {
        {"condition.speed=200:200:1"},                                    // 1 point, fewer than N
        {"condition.speed=100:200:50"},                                   // 3 points
        {"condition.speed=40:300:1", "condition.altitude=0:3000:1000"},  // 1044: two chunks, failed points
        {"condition.speed=100:300:0.05"},                                 // 4001: several chunks per shard
        {"condition.altitude=0:3000:1000 ft", "aircraft.engine=rocket,ramjet"},
    };
    for (const auto& vary : grids) {
        expect_shards_concatenate(vary, "csv");
        expect_shards_concatenate(vary, "json");
    }
}

TEST(SweepShard, NoHeaderShardsConcatenateToo) {
    const std::vector<std::string> vary{"condition.speed=100:300:10"};
    const Result whole = sweep(vary, {"--format", "csv", "--no-header"});
    std::string joined;
    for (int k = 1; k <= 3; ++k)
        joined += sweep(vary, {"--format", "csv", "--no-header", "--shard", std::to_string(k) + "/3"}).out;
    EXPECT_EQ(joined, whole.out);
}

TEST(SweepShard, BadShardIsALocatedErrorExitTwo) {
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"0/2", "--shard:1:1: K is 0"},        {"3/2", "--shard:1:1: shard 3 of only 2"},
        {"x/2", "--shard:1:1: K is not"},      {"1/0", "--shard:1:3: N is 0"},
        {"1/", "--shard:1:3: N is not"},       {"2", "--shard:1:1: no '/'"},
        {"1/2/3", "--shard:1:3: N is not"},    {"+1/2", "--shard:1:1: K is not"},
        {"", "--shard:1:1: no '/'"},           {"1/2000000", "--shard:1:3: N is not"},
    };
    for (const auto& [shard, message] : bad) {
        const Result r = sweep({"condition.speed=100:200:50"}, {"--format", "csv", "--shard", shard});
        EXPECT_EQ(r.code, 2) << shard;
        EXPECT_NE(r.err.find(message), std::string::npos) << shard << ": " << r.err;
        EXPECT_TRUE(r.out.empty()) << shard;
    }
}

TEST(SweepShard, TableIsAnError) {
    const Result r = sweep({"condition.speed=100:200:50"}, {"--format", "table", "--shard", "1/2"});
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--shard: applies to --format csv, tsv and json only"), std::string::npos) << r.err;
}

// ---- The progress line's time left ----

TEST(SweepProgress, TimeLeftRoundsToTheUnitShownLast) {
    // Half done: as long left as elapsed.
    EXPECT_EQ(io::format_time_left(0.0, 0.5), "0.0 s");
    EXPECT_EQ(io::format_time_left(2.14, 0.5), "2.1 s");
    EXPECT_EQ(io::format_time_left(9.94, 0.5), "9.9 s");
    EXPECT_EQ(io::format_time_left(9.96, 0.5), "10 s");  // not "10.0 s"
    EXPECT_EQ(io::format_time_left(42.4, 0.5), "42 s");
    EXPECT_EQ(io::format_time_left(59.4, 0.5), "59 s");
    EXPECT_EQ(io::format_time_left(59.6, 0.5), "1 min 00 s");  // not "60 s"
    EXPECT_EQ(io::format_time_left(125.0, 0.5), "2 min 05 s");
    EXPECT_EQ(io::format_time_left(3599.4, 0.5), "59 min 59 s");
    EXPECT_EQ(io::format_time_left(3599.6, 0.5), "1 h 00 min");
    EXPECT_EQ(io::format_time_left(7649.0, 0.5), "2 h 07 min");  // 127.48 min
    EXPECT_EQ(io::format_time_left(7651.0, 0.5), "2 h 08 min");  // 127.52 min
    EXPECT_EQ(io::format_time_left(90000.0, 0.5), "25 h 00 min");
    // From the fraction: 1 s for a tenth gives 9 s for the rest; all done, nothing left.
    EXPECT_EQ(io::format_time_left(1.0, 0.1), "9.0 s");
    EXPECT_EQ(io::format_time_left(3.0, 0.25), "9.0 s");
    EXPECT_EQ(io::format_time_left(5.0, 1.0), "0.0 s");
}

TEST(SweepProgress, LineShowsPercentCountsAndTimeLeft) {
    // 45 % in 1.7 s: 1.7 x 55/45 = 2.08 s left.
    EXPECT_EQ(io::progress_text(450000, 1000000, 1.7), "phugoid sweep:  45% (450000 of 1000000 points), 2.1 s left");
    EXPECT_EQ(io::progress_text(0, 1000, 0.6), "phugoid sweep:   0% (0 of 1000 points)");
    EXPECT_EQ(io::progress_text(1000, 1000, 3.0), "phugoid sweep: 100% (1000 of 1000 points), 0.0 s left");
    EXPECT_EQ(io::progress_text(1, 3, 60.0), "phugoid sweep:  33% (1 of 3 points), 2 min 00 s left");
}

// ---- The varied key in the unit given ----

TEST(SweepUnitColumn, FeetRangeShowsFeetBesideMetres) {
    const Result r = sweep({"condition.altitude=0:40000:1000 ft"},
                           {"--format", "csv", "--columns", "condition.altitude,condition.altitude_ft,altitude_m"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> rows = lines(r.out);
    ASSERT_EQ(rows.size(), 42u);
    EXPECT_EQ(rows[0], "condition.altitude,condition.altitude_ft,altitude_m");
    // 3000 ft = 914.4 m exactly in decimal; the SI column keeps the double the loader forms.
    EXPECT_EQ(rows[4], "914.4000000000001,3000,914.4000000000001");
    for (std::size_t i = 0; i <= 40; ++i) EXPECT_EQ(fields(rows[i + 1])[1], std::to_string(1000 * i)) << i;
}

TEST(SweepUnitColumn, IsInTheDefaultColumnsRightAfterTheKey) {
    const Result with_unit = sweep({"condition.speed=300:400:100 kt"}, {"--format", "csv"});
    const Result bare = sweep({"condition.speed=150:200:50"}, {"--format", "csv"});
    const std::string header = lines(with_unit.out).at(0);
    EXPECT_EQ(header.rfind("condition.speed,condition.speed_kt,name,", 0), 0u) << header;
    // A bare SI range keeps the single column.
    EXPECT_EQ(lines(bare.out).at(0).rfind("condition.speed,name,", 0), 0u) << lines(bare.out).at(0);
    EXPECT_EQ(header.substr(std::string("condition.speed,condition.speed_kt,").size()),
              lines(bare.out).at(0).substr(std::string("condition.speed,").size()));
    // 300 kt = 300 x 1852/3600 m/s.
    EXPECT_EQ(fields(lines(with_unit.out).at(1))[0].substr(0, 10), "154.333333");
    EXPECT_EQ(fields(lines(with_unit.out).at(1))[1], "300");
    EXPECT_EQ(fields(lines(with_unit.out).at(2))[1], "400");
}

TEST(SweepUnitColumn, DecimalStepsShowAsWritten) {
    // 100 + 3 x 0.1 is 100.30000000000001 in binary; the column shows 100.3.
    const Result r = sweep({"condition.speed=100:101:0.1 m/s"}, {"--format", "csv", "--columns", "condition.speed_mps"});
    ASSERT_EQ(r.code, 0) << r.err;
    const std::vector<std::string> rows = lines(r.out);
    ASSERT_EQ(rows.size(), 12u);
    EXPECT_EQ(rows[0], "condition.speed_mps");
    EXPECT_EQ(rows[1], "100");
    for (int i = 1; i < 10; ++i) EXPECT_EQ(rows[static_cast<std::size_t>(i) + 1], "100." + std::to_string(i));
    EXPECT_EQ(rows[11], "101");
    const io::SweepAxis exponent = io::parse_vary(mirage_case(), "condition.speed=1e2:101:0.5 m/s");
    EXPECT_EQ(exponent.in_unit(1), 100.5);  // no decimals known: start + i step as it is
}

TEST(SweepUnitColumn, ListsWithOneUnitHaveTheColumnMixedUnitsDoNot) {
    const Result r = sweep({"condition.altitude=0,3000,6000 ft"},
                           {"--format", "csv", "--columns", "condition.altitude_ft,condition.altitude"});
    EXPECT_EQ(r.out, "condition.altitude_ft,condition.altitude\n0,0\n3000,914.4000000000001\n6000,1828.8000000000002\n");
    const Result one = sweep({"condition.altitude=20000 ft"}, {"--format", "csv", "--columns", "condition.altitude_ft"});
    EXPECT_EQ(one.out, "condition.altitude_ft\n20000\n");
    const io::SweepAxis mixed = io::parse_vary(mirage_case(), "condition.altitude=3000 ft,2 km,500");
    EXPECT_FALSE(mixed.has_unit_column());
    const Result engines = sweep({"aircraft.engine=rocket,ramjet"}, {"--format", "csv"});
    EXPECT_EQ(lines(engines.out).at(0).rfind("aircraft.engine,name,", 0), 0u);
}

TEST(SweepUnitColumn, EveryUnitOfTheTableGivesASafeNameAndEachUnitOne) {
    // A column name is letters, digits, '_' and the key's dots (a name R, pandas and SQL take as it
    // is): the same for every spelling of a unit (kt, kts, knots, KTS), and another for another unit
    // of the kind (kt and mph).
    const std::regex safe("[A-Za-z0-9_.]+");
    std::map<std::pair<io::Dimension, double>, std::string> name_of_unit;
    std::map<io::Dimension, std::set<std::string>> names_of_kind;
    io::SweepAxis axis = io::parse_vary(mirage_case(), "condition.altitude=0,1000 m");
    for (const io::UnitSpelling& u : io::unit_spellings()) {
        axis.unit = std::string(u.symbol);
        const std::string name = axis.unit_column_name();
        EXPECT_TRUE(std::regex_match(name, safe)) << u.symbol << ": " << name;
        EXPECT_EQ(name.rfind("condition.altitude_", 0), 0u) << name;
        const auto [it, first] = name_of_unit.try_emplace({u.dimension, u.to_si}, name);
        if (first)
            EXPECT_TRUE(names_of_kind[u.dimension].insert(name).second)
                << u.symbol << ": " << name << " names two units";
        else
            EXPECT_EQ(name, it->second) << u.symbol << ": one unit, one name";
    }
}

TEST(SweepUnitColumn, TheIssuesUnitsGetOneSafeSpelling) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {"condition.speed=720,900 km/h", "condition.speed_kmh"},
        {"condition.speed=200:250:50 m/s", "condition.speed_mps"},
        {"condition.speed=400,500 kt", "condition.speed_kt"},
        {"condition.speed=400,500 kts", "condition.speed_kt"},
        {"condition.speed=400,500 KTS", "condition.speed_kt"},
        {"condition.speed=600,700 ft/s", "condition.speed_fps"},
        {"aircraft.CL_alpha=0.0384615,0.04 /deg", "aircraft.CL_alpha_per_deg"},
        {"aircraft.CL_alpha=0.0384615,0.04 1/deg", "aircraft.CL_alpha_per_deg"},
        {"aircraft.CL_alpha=2.2,2.3 /rad", "aircraft.CL_alpha_per_rad"},
        {"aircraft.wing_area=36,40 m^2", "aircraft.wing_area_m2"},
        {"aircraft.wing_area=36,40 m²", "aircraft.wing_area_m2"},
        {"aircraft.wing_area=400,430 ft^2", "aircraft.wing_area_ft2"},
        {"aircraft.thrust_angle=0,2 °", "aircraft.thrust_angle_deg"},
        {"aircraft.thrust_angle=0,2 deg", "aircraft.thrust_angle_deg"},
        {"aircraft.mass=16000,17000 lb", "aircraft.mass_lb"},
        {"aircraft.mass=16000,17000 LBS", "aircraft.mass_lb"},
        {"aircraft.mass=16000,17000 lbs", "aircraft.mass_lb"},
        {"aircraft.mass=7,8 t", "aircraft.mass_t"},
        {"condition.gravity=9.8,9.81 m/s^2", "condition.gravity_mps2"},
        {"condition.altitude=0:2000:1000 ft", "condition.altitude_ft"},
        {"condition.altitude=0:2000:1000 FT", "condition.altitude_ft"},
        {"condition.altitude=0,1 km", "condition.altitude_km"},
        {"condition.isa_offset=0,15 K", "condition.isa_offset_K"}};
    for (const auto& [vary, column] : cases) {
        const Result r = sweep({vary}, {"--format", "csv"});
        ASSERT_EQ(r.code, 0) << vary << ": " << r.err;
        const std::string header = lines(r.out).at(0);
        const std::string key = vary.substr(0, vary.find('='));
        EXPECT_EQ(header.rfind(key + "," + column + ",name,", 0), 0u) << vary << ": " << header;
    }
    // --columns takes the new name, and suggests it for the old one.
    const Result picked =
        sweep({"condition.speed=720,900 km/h"}, {"--format", "csv", "--columns", "condition.speed_kmh"});
    EXPECT_EQ(picked.out, "condition.speed_kmh\n720\n900\n");
    const Result old =
        sweep({"condition.speed=720,900 km/h"}, {"--format", "csv", "--columns", "condition.speed_km/h"});
    EXPECT_EQ(old.code, 2);
    EXPECT_NE(old.err.find("unknown column \"condition.speed_km/h\"; did you mean \"condition.speed_kmh\"?"),
              std::string::npos)
        << old.err;
}

TEST(SweepUnitColumn, JsonAndTableHaveItToo) {
    const Result json = sweep({"condition.altitude=0:2000:1000 ft"},
                              {"--format", "json", "--columns", "condition.altitude,condition.altitude_ft"});
    EXPECT_EQ(json.out,
              "{\"condition.altitude\":0,\"condition.altitude_ft\":0}\n"
              "{\"condition.altitude\":304.8,\"condition.altitude_ft\":1000}\n"
              "{\"condition.altitude\":609.6,\"condition.altitude_ft\":2000}\n");
    const Result table = sweep({"condition.altitude=0:2000:1000 ft"},
                               {"--format", "table", "--columns", "condition.altitude_ft,condition.altitude"});
    EXPECT_EQ(table.out,
              "  condition.altitude_ft  condition.altitude\n"
              "                      0                   0\n"
              "                   1000               304.8\n"
              "                   2000               609.6\n");
}

}  // namespace
