#include "core/trim.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "core/constants.hpp"
#include "core/polar.hpp"

namespace phugoid {
namespace {

constexpr double half_pi = std::numbers::pi / 2.0;

// sin and cos of the thrust line's angle theta = alpha + alpha_F.
struct Direction {
    double sin = 0.0, cos = 1.0;
};

// f and f' = C_Lalpha + C_Dalpha tan + C_D/cos^2 from one sine and cosine (tan = sin/cos), the
// cost of a Newton step being mostly its trigonometry.
struct ValueAndSlope {
    double value, slope;
    double curvature;  // |f''| bounded above, for the convergence test
    Direction direction;
};

// f(alpha) = C_L + C_D tan(alpha + alpha_F) - m g/(q S), zero at the trim, and its derivative.
struct LevelFlightResidual {
    const Aircraft& ac;
    double weight_coefficient;  // m g / (q S)

    double CL(double alpha) const { return lift_coefficient(ac, alpha); }
    double CD(double alpha) const { return drag_coefficient(ac, CL(alpha)); }
    // f and f' with tan(alpha + alpha_F) given as t (the start estimates' approximations of it),
    // f' = C_Lalpha + C_Dalpha t + C_D (1 + t^2).
    double value_with_tan(double alpha, double t) const { return CL(alpha) + CD(alpha) * t - weight_coefficient; }
    double slope_with_tan(double alpha, double t) const {
        return ac.CL_alpha_per_rad + drag_slope_per_rad(ac, CL(alpha)) * t + CD(alpha) * (1.0 + t * t);
    }
    double operator()(double alpha) const { return value_with_tan(alpha, std::tan(alpha + ac.thrust_angle_rad)); }
    ValueAndSlope value_and_slope(double alpha) const {
        const double theta = alpha + ac.thrust_angle_rad;
        const Direction d{std::sin(theta), std::cos(theta)};
        const double sec = 1.0 / d.cos;  // one division for tan and sec^2
        const double tan_theta = d.sin * sec, sec2 = sec * sec;
        const double cl = CL(alpha), cd = drag_coefficient(ac, cl);
        const double CD_alpha = drag_slope_per_rad(ac, cl);
        // f'' = 2 k C_Lalpha^2 tan + 2 C_Dalpha sec^2 + 2 C_D sec^2 tan
        const double curvature = 2.0 * (std::abs(ac.k * ac.CL_alpha_per_rad * ac.CL_alpha_per_rad * tan_theta) +
                                        std::abs(CD_alpha) * sec2 + std::abs(cd * tan_theta) * sec2);
        return {cl + cd * tan_theta - weight_coefficient, ac.CL_alpha_per_rad + CD_alpha * tan_theta + cd * sec2,
                curvature, d};
    }
    // f(hi) > 0 without the tangent, when a bound proves it: for alpha + alpha_F in [1.5, 1.5707963262]
    // (below pi/2), tan >= tan(1.5) = 14.10 > 14, and with C_D >= 0 every rounded step of
    // C_L + C_D tan - W is monotone in tan, so the value at 14 is a lower bound of f. False when the
    // bound does not decide (then f itself is evaluated).
    bool surely_positive_near_90_deg(double alpha) const {
        const double theta = alpha + ac.thrust_angle_rad;
        const double cd = CD(alpha);
        return theta >= 1.5 && theta <= 1.5707963262 && cd >= 0.0 && CL(alpha) + cd * 14.0 - weight_coefficient > 0.0;
    }
    // f(lo) < 0 without the tangent, when a bound proves it: for alpha + alpha_F in [-1.5707963262, 0]
    // (above -pi/2), tan <= 0, so with C_D >= 0 the rounded C_D tan is <= 0 and f <= C_L - W.
    bool surely_negative_at_or_below_0_deg(double alpha) const {
        const double theta = alpha + ac.thrust_angle_rad;
        return theta >= -1.5707963262 && theta <= 0.0 && CD(alpha) >= 0.0 && CL(alpha) - weight_coefficient < 0.0;
    }
    // The same below the thrust line's zero, with a bound that is tight near it: for alpha + alpha_F
    // in [-1.5707963262, 0], tan(theta) <= theta, and libm's tan (within an ulp) is at most
    // theta (1 - 8 eps), which lies 3 ulps or more above theta; with C_D >= 0 every rounded step of
    // C_L + C_D t - W is monotone in t, so the value at that t bounds the rounded f above. Near
    // the flight path (|theta| small) tan and theta differ by theta^3/3: f's sign is then decided
    // without the tangent for all but the points next to the root.
    bool surely_negative_below_thrust_line(double alpha) const {
        const double theta = alpha + ac.thrust_angle_rad;
        constexpr double above_tan = 1.0 - 8.0 * std::numeric_limits<double>::epsilon();
        const double cd = CD(alpha);
        return theta >= -1.5707963262 && theta <= 0.0 && cd >= 0.0 &&
               CL(alpha) + cd * (theta * above_tan) - weight_coefficient < 0.0;
    }
};

// True when f < 0 at every scan point up to `last` (the scan's last point) without evaluating it:
// C_L is increasing (C_Lalpha > 0), C_D >= 0 and tan <= 0 up there, so the rounded f at any of them is
// at most the rounded C_L(last) - W, which surely_negative_at_or_below_0_deg checks. The scan's
// 64 tangents are then skipped, with the same bracket as a scan that finds no sign change.
bool scan_is_all_negative(const LevelFlightResidual& f, double last) {
    return f.ac.CL_alpha_per_rad > 0.0 && f.ac.CD0 >= 0.0 && f.ac.k >= 0.0 && f.surely_negative_at_or_below_0_deg(last);
}

struct Bracket {
    double lo, hi;  // f(lo) < 0 <= f(hi)
};

// The root and the direction of the thrust line there.
struct Root {
    double alpha = 0.0;
    Direction direction;
};

// sin and cos at theta + h from those at theta, for the last tiny Newton step h (|h| <= 1e-6 rad):
// the Taylor terms beyond h^2 are below 1e-19 and the result is within an ulp, without the
// sincos call that the step would otherwise cost.
Direction advance(Direction d, double h) {
    const double half_h2 = 0.5 * h * h;
    return {d.sin + (d.cos * h - d.sin * half_h2), d.cos - (d.sin * h + d.cos * half_h2)};
}

// Newton's method kept inside a sign-change bracket: a step that leaves it is replaced by
// bisection, so convergence to the bracketed root is guaranteed.
Root polish_root(const LevelFlightResidual& f, Bracket b, double x, int& iterations) {
    constexpr int max_iterations = 200;
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (iterations = 1; iterations <= max_iterations; ++iterations) {
        const auto [fx, fp, curvature, direction] = f.value_and_slope(x);
        if (fx == 0.0) return {x, direction};
        if (fx < 0.0) b.lo = x; else b.hi = x;
        double next = x - fx / fp;
        const bool newton = next > b.lo && next < b.hi;
        if (!newton) next = 0.5 * (b.lo + b.hi);
        const double step = next - x;
        const double scale = std::max(std::abs(next), 1e-3);
        // Newton's error after a small step h is about |f''/(2 f')| h^2: once that is below a
        // quarter of an ulp (with a factor 16 to spare), a further step could not move x.
        const bool converged =
            std::abs(step) <= 4.0 * eps * scale || b.hi - b.lo <= 4.0 * eps * scale ||
            (newton && std::abs(step) <= 1e-6 * scale &&
             16.0 * curvature * step * step <= 0.5 * std::abs(fp) * eps * scale);
        if (converged && std::abs(step) <= 1e-6) return {next, advance(direction, step)};
        x = next;
    }
    const double theta = x + f.ac.thrust_angle_rad;
    return {x, {std::sin(theta), std::cos(theta)}};
}

// One more Newton step from an estimate within about 1e-6 rad of the trim, on f with tan(theta)
// replaced by its Taylor polynomial to theta^9 (within 0.009 |theta|^11 < 2e-8 of tan for
// |theta| < 0.3): the step's error is then about 1e-12 rad from the quadratic term and
// C_D 2e-8 / f' from the polynomial, far below the 1e-9 rad or so at which polish_root()'s first
// step already meets its convergence test. That step's sine and cosine are then the only ones
// the trim needs, where from the estimate alone it took two (tests/benchmarks/README.md).
double refined_estimate(const LevelFlightResidual& f, double alpha) {
    const Aircraft& ac = f.ac;
    const double theta = alpha + ac.thrust_angle_rad;
    if (!(std::abs(theta) < 0.3)) return alpha;
    const double theta2 = theta * theta;
    // tan = theta + theta^3/3 + 2 theta^5/15 + 17 theta^7/315 + 62 theta^9/2835 + ...
    const double t = theta * (1.0 + theta2 * (1.0 / 3.0 + theta2 * (2.0 / 15.0 + theta2 * (17.0 / 315.0 +
                                                                                         theta2 * (62.0 / 2835.0)))));
    return alpha - f.value_with_tan(alpha, t) / f.slope_with_tan(alpha, t);
}

// Where the lift alone carries the weight, corrected by one step of f linearized there with
// tan(theta) ~ theta + theta^3/3: within about 1e-6 of the trim for a thrust line near the
// flight path, which saves the Newton iterations that the drag-thrust term would cost; then
// refined_estimate().
double start_estimate(const LevelFlightResidual& f) {
    const Aircraft& ac = f.ac;
    const double alpha = (f.weight_coefficient - ac.CL0) / ac.CL_alpha_per_rad;
    const double theta = alpha + ac.thrust_angle_rad;
    if (!(std::abs(theta) < 0.3)) return alpha;
    const double t = theta * (1.0 + theta * theta / 3.0);
    // f(alpha) = C_D t here, C_L carrying the weight exactly (the rounded C_L - W is not written).
    return refined_estimate(f, alpha - f.CD(alpha) * t / f.slope_with_tan(alpha, t));
}

}  // namespace

double condition_speed(const Condition& condition, const AtmosphereState& atmosphere) {
    if (condition.speed_mps) return *condition.speed_mps;
    return condition.mach.value_or(0.0) * atmosphere.speed_of_sound_mps;
}

bool has_mach_derivatives(const Aircraft& ac) {
    return ac.pitch && (ac.pitch->CL_M != 0.0 || ac.pitch->CD_M != 0.0 || ac.pitch->Cm_M != 0.0);
}

double polar_mach_limit(const Aircraft& ac) {
    return has_mach_derivatives(ac) ? subsonic_mach_max : incompressible_mach_max;
}

bool alpha_beyond_polar(const Aircraft& ac, double alpha_rad) {
    return !ac.alpha_max_rad && alpha_rad > suspicious_trim_alpha_rad;
}

bool mach_beyond_polar(const Aircraft& ac, double mach) {
    return mach > polar_mach_limit(ac);
}

TrimResult trim(const Aircraft& ac, const AtmosphereState& atm, double speed_mps, double gravity_mps2) {
    TrimResult r;
    r.speed_mps = speed_mps;
    r.mach = mach_number(speed_mps, atm);
    r.caveats.high_mach = mach_beyond_polar(ac, r.mach);
    r.dynamic_pressure_Pa = 0.5 * atm.density_kg_m3 * speed_mps * speed_mps;
    const LevelFlightResidual f{ac, ac.mass_kg * gravity_mps2 / (r.dynamic_pressure_Pa * ac.wing_area_m2)};

    // Search interval: positive lift (alpha > alpha_0) and the thrust line within +-90 deg.
    const double alpha_zero_lift = -ac.CL0 / ac.CL_alpha_per_rad;
    const double margin = 1e-9;
    const double lo = std::max(alpha_zero_lift, -half_pi - ac.thrust_angle_rad + margin);
    const double hi = half_pi - ac.thrust_angle_rad - margin;
    auto fail = [&](TrimStatus status) {
        r.status = status;
        return r;
    };
    if (!(lo < hi) || !(f.surely_positive_near_90_deg(hi) || f(hi) > 0.0))
        return fail(TrimStatus::no_solution);

    // Where tan(alpha + alpha_F) >= 0 and C_L >= 0, f' = C_Lalpha + C_Dalpha tan + C_D/cos^2 > 0, so f
    // has at most one root there. Below that (thrust line pointing down) f may turn, so that part
    // is scanned for the first sign change: the smallest positive-lift trim.
    const double monotone_from = std::max(lo, -ac.thrust_angle_rad);
    std::optional<Bracket> bracket;
    if (!f.surely_negative_at_or_below_0_deg(lo) && f(lo) >= 0.0) {
        if (f(lo) > 0.0) {
            r.thrust_exceeds_weight_at_zero_lift = true;
            return fail(TrimStatus::no_solution);
        }
        bracket = Bracket{lo, lo};
    } else if (monotone_from > lo) {
        constexpr int scan_points = 64;
        const auto scan_point = [&](int i) { return lo + (monotone_from - lo) * i / scan_points; };
        double prev = lo;
        if (!scan_is_all_negative(f, scan_point(scan_points))) {
            for (int i = 1; i <= scan_points && !bracket; ++i) {
                const double x = scan_point(i);
                if (!f.surely_negative_below_thrust_line(x) && f(x) >= 0.0) bracket = Bracket{prev, x};
                prev = x;
            }
        }
    }
    if (!bracket) bracket = Bracket{monotone_from, hi};

    Root root;
    if (bracket->hi > bracket->lo) {
        const double guess = start_estimate(f);
        const double start = (guess > bracket->lo && guess < bracket->hi) ? guess : 0.5 * (bracket->lo + bracket->hi);
        root = polish_root(f, *bracket, start, r.iterations);
    } else {
        const double theta = bracket->lo + ac.thrust_angle_rad;
        root = {bracket->lo, {std::sin(theta), std::cos(theta)}};
    }

    const double alpha = root.alpha;
    const double theta = alpha + ac.thrust_angle_rad;
    r.alpha_rad = alpha;
    r.CL = f.CL(alpha);
    r.CD = f.CD(alpha);
    r.CD_alpha_per_rad = drag_slope_per_rad(ac, r.CL);
    r.thrust_N = r.dynamic_pressure_Pa * ac.wing_area_m2 * r.CD / root.direction.cos;
    r.theta_rad = theta;
    r.tan_theta = root.direction.sin / root.direction.cos;
    r.E_prime = r.CL / r.CD + r.tan_theta;
    r.residual = (r.CL + r.CD * r.tan_theta - f.weight_coefficient) / f.weight_coefficient;
    if (!(std::abs(r.residual) < 1e-10))
        return fail(TrimStatus::not_converged);
    // E' > 0 by the trim identity F_e cos(alpha_e + alpha_F) = q S C_D = m g/E'; a weight so small (or a
    // speed so high) that E' underflows would make g/(V_e E') overflow in every entry of A.
    if (!(r.E_prime > 0.0 && std::isfinite(r.E_prime) && std::isfinite(r.thrust_N) && std::isfinite(gravity_mps2 / (speed_mps * r.E_prime))))
        return fail(TrimStatus::degenerate);

    if (ac.alpha_max_rad && alpha > *ac.alpha_max_rad) {
        r.alpha_max_rad = *ac.alpha_max_rad;
        return fail(TrimStatus::alpha_above_max);
    }
    r.status = TrimStatus::ok;
    r.caveats.high_alpha = alpha_beyond_polar(ac, alpha);
    return r;
}

}  // namespace phugoid
