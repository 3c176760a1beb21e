// The warnings of a trim that solves outside what the models hold (core/trim.hpp's TrimCaveats: an
// angle of attack above 30 deg with no alpha_max, a Mach number beyond the polar), in words. One
// rule for every command: analyze, response and step warn of their one trim, a sweep tallies its
// points and warns once per caveat; each is passed to io::warn, so --strict makes it an error.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <vector>

#include "core/case.hpp"
#include "core/sweep.hpp"
#include "core/trim.hpp"
#include "io/input_error.hpp"

namespace phugoid::io {

struct SweepAxis;

// A warning for each caveat of the case's trim, located at `where` (the case files) and naming
// the key to give or change: aircraft.alpha_max, condition.mach or condition.speed.
std::vector<InputError> trim_warnings(const Case& c, const TrimResult& trim, const Location& where);

// Passes trim_warnings() to io::warn (which throws under --strict).
void warn_of_trim(const Case& c, const TrimResult& trim, const Location& where);

// The points of a sweep that have one caveat: how many, the extent of the offending quantity
// (alpha in rad, or the Mach number) and the first of them (its index in the sweep).
struct CaveatTally {
    std::size_t count = 0;
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    std::size_t first = std::numeric_limits<std::size_t>::max();

    void add(double value, std::size_t point);
    void merge(const CaveatTally& other);
};

// Every caveat of a sweep's points, tallied as the points are computed (by any thread, merged in
// any order: the result is the same).
struct TrimCaveatTally {
    CaveatTally high_alpha;
    CaveatTally high_mach;

    bool any() const { return high_alpha.count > 0 || high_mach.count > 0; }
    // Adds point `point`'s trim, if it has caveats.
    void add(const TrimResult& trim, std::size_t point) {
        if (!trim.caveats.any()) return;
        if (trim.caveats.high_alpha) high_alpha.add(trim.alpha_rad, point);
        if (trim.caveats.high_mach) high_mach.add(trim.mach, point);
    }
    void merge(const TrimCaveatTally& other);
};

// One warning per caveat of a sweep of `points` points, located at --vary: how many points, the
// extent, and the varied keys' values at the first one ("aircraft.CL_alpha=0.03").
std::vector<InputError> sweep_trim_warnings(const Case& base, std::span<const SweepAxis> axes, const Grid& grid,
                                            const TrimCaveatTally& tally, std::size_t points);

}  // namespace phugoid::io
