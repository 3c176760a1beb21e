// The rows a flight test uses (io/flight_test.hpp): the window, fixed or found from the elevator held,
// the checks of its values, calibrated to true airspeed, and the static temperature of the window.
#include "io/flight_test.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>

#include "core/airspeed.hpp"
#include "core/atmosphere.hpp"
#include "core/case.hpp"

namespace phugoid::io {

void convert_calibrated_airspeed(const FlightTestSpec& spec, Recording& rec, const Window& w, double isa_offset_K) {
    if (!spec.speed_is_cas) return;
    std::vector<double>& V = rec.values[static_cast<std::size_t>(Quantity::speed)];
    const std::vector<double>& H = rec.values[static_cast<std::size_t>(Quantity::altitude)];
    const std::vector<double>& T_column = rec.values[static_cast<std::size_t>(Quantity::temperature)];
    const auto qi = static_cast<std::size_t>(Quantity::speed);
    for (std::size_t r = w.first; r <= w.last; ++r) {
        Condition at;
        at.altitude_m = H[r];
        if (!isa_altitude_in_range(H[r]))
            throw InputError(rec.where(static_cast<std::size_t>(Quantity::altitude), r), "",
                             fmt::format("altitude {:g} m at t = {:g} s is outside the ISA (-5 km to 84 852 m): speed_is: cas "
                                         "needs the pressure altitude",
                                         H[r], rec.time_s[r]));
        const AtmosphereState isa = atmosphere_at(at);
        const double T = T_column.empty() ? isa.temperature_K + isa_offset_K : T_column[r];
        const TrueAirspeed tas = true_airspeed(V[r], isa.pressure_Pa, T);
        if (!(tas.mach < 1.0))
            throw InputError(rec.where(qi, r), "",
                             fmt::format("speed (column {}) {:g} m/s calibrated is Mach {:.3g} at t = {:g} s: the subsonic "
                                         "pitot formula of speed_is: cas needs M < 1",
                                         in_quotes(rec.column_names[qi]), V[r], tas.mach, rec.time_s[r]));
        V[r] = tas.speed_mps;
    }
}

std::optional<WindowTemperature> window_temperature(const Recording& rec, const Window& w, double isa_offset_K) {
    const std::vector<double>& H = rec.values[static_cast<std::size_t>(Quantity::altitude)];
    const std::vector<double>& T = rec.values[static_cast<std::size_t>(Quantity::temperature)];
    if (H.empty()) return std::nullopt;
    const auto mean = [&](const std::vector<double>& v) {
        double sum = 0.0;
        for (std::size_t r = w.first; r <= w.last; ++r) sum += v[r];
        return sum / static_cast<double>(w.samples());
    };
    WindowTemperature out;
    out.pressure_altitude_m = mean(H);
    if (!isa_altitude_in_range(out.pressure_altitude_m)) return std::nullopt;
    Condition at;
    at.altitude_m = out.pressure_altitude_m;
    out.isa_temperature_K = atmosphere_at(at).temperature_K;
    out.temperature_K = T.empty() ? out.isa_temperature_K + isa_offset_K : mean(T);
    return out;
}

std::optional<std::array<std::size_t, 2>> longest_band_run(const std::vector<double>& e, double band) {
    std::optional<std::array<std::size_t, 2>> best;
    std::deque<std::size_t> maxq, minq;
    std::size_t left = 0;
    for (std::size_t right = 0; right < e.size(); ++right) {
        if (!std::isfinite(e[right])) {
            maxq.clear();
            minq.clear();
            left = right + 1;
            continue;
        }
        while (!maxq.empty() && e[maxq.back()] <= e[right]) maxq.pop_back();
        maxq.push_back(right);
        while (!minq.empty() && e[minq.back()] >= e[right]) minq.pop_back();
        minq.push_back(right);
        while (e[maxq.front()] - e[minq.front()] > band) {
            ++left;
            while (maxq.front() < left) maxq.pop_front();
            while (minq.front() < left) minq.pop_front();
        }
        if (!best || right - left > (*best)[1] - (*best)[0]) best = std::array<std::size_t, 2>{left, right};
    }
    return best;
}

Window select_window(const FlightTestSpec& spec, const Recording& rec) {
    Window w;
    const std::vector<double>& t = rec.time_s;
    auto first_at_or_after = [&](double x) {
        return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), x - 1e-9) - t.begin());
    };
    auto last_at_or_before = [&](double x) -> std::ptrdiff_t {
        return static_cast<std::ptrdiff_t>(std::upper_bound(t.begin(), t.end(), x + 1e-9) - t.begin()) - 1;
    };
    const std::string where = fmt::format("{} holds {:g} s to {:g} s", rec.file, t.front(), t.back());
    if (spec.window_s) {
        const auto [a, b] = *spec.window_s;
        if (a < t.front() - 1e-9 || b > t.back() + 1e-9)
            throw InputError(spec.window_where, "flight_test.window",
                             fmt::format("the window [{:g} s, {:g} s] is outside the data: {}", a, b, where));
        w.first = first_at_or_after(a);
        const std::ptrdiff_t last = last_at_or_before(b);
        w.last = last < 0 ? 0 : static_cast<std::size_t>(last);
    } else {
        const AutoWindow& aw = *spec.auto_window;
        std::size_t lo = 0, hi = t.size() - 1;
        if (aw.search_s) {
            lo = first_at_or_after((*aw.search_s)[0]);
            const std::ptrdiff_t h = last_at_or_before((*aw.search_s)[1]);
            if (lo >= t.size() || h < static_cast<std::ptrdiff_t>(lo))
                throw InputError(spec.window_where, "flight_test.window.auto.search",
                                 fmt::format("the search range holds no sample: {}", where));
            hi = static_cast<std::size_t>(h);
        }
        const std::vector<double>& e = rec.values[static_cast<std::size_t>(Quantity::elevator)];
        const std::vector<double> search(e.begin() + static_cast<std::ptrdiff_t>(lo), e.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
        const auto run = longest_band_run(search, 2.0 * aw.tolerance_deg);
        if (!run)
            throw InputError(spec.window_where, "flight_test.window",
                             "window: auto found no elevator sample in the search range");
        const std::size_t i = lo + (*run)[0], j = lo + (*run)[1];
        w.automatic = true;
        w.run_start_s = t[i];
        w.run_end_s = t[j];
        const auto [mn, mx] = std::minmax_element(e.begin() + static_cast<std::ptrdiff_t>(i), e.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        w.elevator_mid_deg = 0.5 * (*mn + *mx);
        w.elevator_range_deg = *mx - *mn;
        w.first = first_at_or_after(t[i] + aw.settle_s);
        const std::ptrdiff_t last = last_at_or_before(t[j] - aw.settle_s);
        w.last = last < 0 ? 0 : static_cast<std::size_t>(last);
        if (w.first >= t.size() || w.last < w.first)
            throw InputError(spec.window_where, "flight_test.window",
                             fmt::format("window: auto: the elevator is held only from {:g} s to {:g} s, shorter "
                                         "than twice settle ({:g} s)",
                                         t[i], t[j], aw.settle_s));
    }
    if (w.last < w.first || w.samples() < 20)
        throw InputError(spec.window_where, "flight_test.window",
                         fmt::format("the window holds {} samples; at least 20 are needed",
                                     w.last < w.first ? 0 : w.samples()));
    const std::string window_text = fmt::format("[{:g} s, {:g} s]", t[w.first], t[w.last]);
    for (std::size_t qi = 1; qi < quantity_count; ++qi) {
        if (rec.column_index[qi] == 0) continue;
        const std::vector<double>& v = rec.values[qi];
        const auto q = static_cast<Quantity>(qi);
        for (std::size_t r = w.first; r <= w.last; ++r) {
            const Location at = rec.where(qi, r);
            if (!std::isfinite(v[r]))
                throw InputError(at, "",
                                 fmt::format("{} (column {}) is missing at t = {:g} s, inside the window {}",
                                             quantity_names[qi], in_quotes(rec.column_names[qi]), t[r], window_text));
            const double x = v[r];
            const bool bad = (q == Quantity::speed && !(x > 0.0)) ||
                             ((q == Quantity::pitch || q == Quantity::alpha) && std::abs(x) > 90.0) ||
                             (q == Quantity::elevator && std::abs(x) > 60.0) ||
                             (q == Quantity::temperature && !(x >= 150.0 && x <= 350.0));
            if (bad)
                throw InputError(at, "",
                                 fmt::format("{} (column {}) is {:g} {} at t = {:g} s: not plausible (check "
                                             "flight_test.units.{})",
                                             quantity_names[qi], in_quotes(rec.column_names[qi]), x, si_unit_of(q),
                                             t[r], quantity_names[qi]));
        }
    }
    for (std::size_t qi = 1; qi < quantity_count; ++qi)
        for (std::size_t r = 0; r < rec.values[qi].size(); ++r)
            if ((r < w.first || r > w.last) && !std::isfinite(rec.values[qi][r])) ++w.missing_ignored;
    return w;
}

}  // namespace phugoid::io
