#include "core/flying_qualities_model.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "core/constants.hpp"
#include "core/dimensional.hpp"
#include "core/etkin.hpp"

namespace phugoid {
namespace {

constexpr double ft_m = 0.3048;
constexpr double damping_footnote_altitude_m = 20000.0 * ft_m;  // Table IV's footnote

// x of [a b; c d] x = r, absent when singular.
std::optional<Eigen::Vector2d> solve2(double a, double b, double c, double d, Eigen::Vector2d r) {
    const double det = a * d - b * c;
    if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return std::nullopt;
    return Eigen::Vector2d((r[0] * d - b * r[1]) / det, (a * r[1] - c * r[0]) / det);
}

bool divergent_pair(const Mode& m) { return m.kind == ModeKind::real && m.eigenvalues[1].real() > 0.0; }

}  // namespace

LongitudinalQuantities full_model_quantities(const FullModel& f, const FullModes& modes,
                                             const std::optional<Mode>& quasi_static_phugoid, bool has_elevator) {
    LongitudinalQuantities q;
    q.short_period = modes.short_period;
    q.phugoid = modes.phugoid;
    q.quasi_static_phugoid = quasi_static_phugoid;
    q.n_alpha_axes = NAlphaAxes::wind;
    const double V = f.speed_mps, g = f.gravity_mps2;
    // The constant-speed steady pull-up (§4.4): q (1 - Gamma'_q) = Gamma'_alpha da + Gamma'_delta d,
    // 0 = M'_alpha da + M'_q q + M'_delta d.
    if (has_elevator && f.M_p_delta != 0.0) {
        const auto x = solve2(f.Gamma_p_alpha, -(1.0 - f.Gamma_p_q), f.M_p_alpha, f.M_p_q,
                              Eigen::Vector2d(-f.Gamma_p_delta, -f.M_p_delta));
        if (x && (*x)[0] != 0.0 && (*x)[1] != 0.0) {
            const double dn = V * (*x)[1] / g;  // load factor per rad of elevator
            q.n_alpha_g_per_rad = V * (*x)[1] / (g * (*x)[0]);
            q.cap_response_per_g_s2 = f.M_delta / dn;
            q.elevator_per_g_rad = 1.0 / dn;
        }
        q.n_alpha_elevator_lift = f.Gamma_p_delta != 0.0;
    } else if (1.0 - f.Gamma_p_q != 0.0) {
        q.n_alpha_g_per_rad = (V / g) * f.Gamma_p_alpha / (1.0 - f.Gamma_p_q);
    }
    // The fixed-throttle steady state at the case's density (§4.5): the H row and column left out.
    if (has_elevator && f.M_p_delta != 0.0) {
        const Matrix5d A = f.A();
        const Matrix52d B = f.B();
        constexpr int keep[4] = {fs_V, fs_gamma, fs_alpha, fs_q};
        Eigen::Matrix4d A4;
        Eigen::Vector4d b4;
        for (int i = 0; i < 4; ++i) {
            b4[i] = B(keep[i], fc_delta);
            for (int j = 0; j < 4; ++j) A4(i, j) = A(keep[i], keep[j]);
        }
        const Eigen::FullPivLU<Eigen::Matrix4d> lu(A4);
        if (lu.isInvertible()) {
            const Eigen::Vector4d x = lu.solve(-b4);
            if (x[0] != 0.0) q.flight_path_slope_rad_per_mps = x[1] / (V * x[0]);
        }
        q.flight_path_elevator_forces = f.Gamma_p_delta != 0.0 || f.U_delta != 0.0;
    } else if (f.Gamma_p_alpha != 0.0) {
        q.flight_path_slope_rad_per_mps = (f.U_V - f.U_alpha * f.Gamma_p_V / f.Gamma_p_alpha) / g;
    }
    return q;
}

LongitudinalQuantities etkin_quantities(const EtkinAnalysis& e, double g) {
    LongitudinalQuantities q;
    q.short_period = e.modes.short_period;
    q.phugoid = e.modes.phugoid;
    if (e.quasi_static) q.quasi_static_phugoid = e.quasi_static->phugoid;
    q.n_alpha_axes = NAlphaAxes::stability;
    const double u0 = e.speed_mps;
    const Eigen::Matrix4d& A = e.A;
    // (u0^2/g)(-Z_w)/(m u0 + Z_q): the w row of A is divided by m' alike.
    if (A(1, 2) != 0.0) q.n_alpha_g_per_rad = (u0 * u0 / g) * (-A(1, 1)) / A(1, 2);
    // The two force rows with q = 0: [A12 A14; A22 A24] (dw, dtheta) = -(A11, A21) du, du = dV.
    if (const auto x = solve2(A(0, 1), A(0, 3), A(1, 1), A(1, 3), Eigen::Vector2d(-A(0, 0), -A(1, 0))))
        q.flight_path_slope_rad_per_mps = (*x)[1] - (*x)[0] / u0;
    return q;
}

LongitudinalQuantities dimensional_quantities(const DimensionalAnalysis& a, const DimensionalDerivatives& d) {
    LongitudinalQuantities q;
    q.short_period = a.modes.short_period;
    q.phugoid = a.modes.phugoid;
    if (a.quasi_static) q.quasi_static_phugoid = a.quasi_static->phugoid;
    q.n_alpha_axes = a.body_axes ? NAlphaAxes::body : NAlphaAxes::stability;
    const double U0 = a.U0_mps, W0 = a.W0_mps, V = a.V_mps, g = a.gravity_mps2;
    const Eigen::Matrix4d& A = a.A;
    const Eigen::Vector4d& B = a.B;
    // The constant-speed steady pull-up (spec §4.4): [A22 A23; A32 A33](dw, q) = -(B2, B3) delta.
    if (a.has_elevator) {
        if (const auto x = solve2(A(1, 1), A(1, 2), A(2, 1), A(2, 2), Eigen::Vector2d(-B[1], -B[2]));
            x && (*x)[0] != 0.0 && (*x)[1] != 0.0) {
            const double dn = U0 * (*x)[1] / g;
            q.n_alpha_g_per_rad = (U0 * U0 / g) * (*x)[1] / (*x)[0];
            q.cap_response_per_g_s2 = B[2] / dn;
            q.elevator_per_g_rad = 1.0 / dn;
        }
        q.n_alpha_elevator_lift = d.Z_de.value_or(0.0) != 0.0;
        q.flight_path_elevator_forces = d.Z_de.value_or(0.0) != 0.0 || d.X_de.value_or(0.0) != 0.0;
    } else if (U0 + d.Z_q != 0.0) {
        q.n_alpha_g_per_rad = (U0 * U0 / g) * (-d.Z_w) / (U0 + d.Z_q);
    }
    // The fixed-throttle steady state (spec §4.5): A x = -B delta, or the force rows with q = 0.
    std::optional<Eigen::Vector4d> x;
    if (a.has_elevator) {
        const Eigen::FullPivLU<Eigen::Matrix4d> lu(A);
        if (lu.isInvertible()) x = lu.solve(-B);
    } else if (const auto r = solve2(A(0, 1), A(0, 3), A(1, 1), A(1, 3), Eigen::Vector2d(-A(0, 0), -A(1, 0)))) {
        x = Eigen::Vector4d(1.0, (*r)[0], 0.0, (*r)[1]);
    }
    if (x) {
        const double dV = (U0 * (*x)[0] + W0 * (*x)[1]) / V;
        const double dalpha = (U0 * (*x)[1] - W0 * (*x)[0]) / (V * V);
        if (dV != 0.0) q.flight_path_slope_rad_per_mps = ((*x)[3] - dalpha) / dV;
    }
    return q;
}

std::optional<FlyingQualitiesLevel> LongitudinalFlyingQualities::sp_level() const {
    if (!sp_damping || !sp_frequency) return std::nullopt;
    return worse(sp_damping->level, sp_frequency->level);
}

LongitudinalFlyingQualities longitudinal_flying_qualities(const LongitudinalQuantities& q, const FlyingQualitiesInput& in,
                                                          std::optional<double> altitude_m) {
    LongitudinalFlyingQualities out;
    out.input = in;
    out.quantities = q;
    constexpr FqVerdict below{FlyingQualitiesLevel::below_level_3, 3, {}, 0};
    if (q.short_period) {
        const Mode& sp = *q.short_period;
        if (sp.kind == ModeKind::real && sp.eigenvalues[1].real() >= 0.0) out.sp_divergent_root = sp.eigenvalues[1].real();
        if (out.sp_divergent_root || !sp.damping_ratio) {
            out.sp_damping = below;
        } else {
            out.sp_damping = short_period_damping_verdict(*sp.damping_ratio, in.category);
            out.damping_note_above_20000_ft = out.sp_damping->level == FlyingQualitiesLevel::below_level_3 &&
                                              altitude_m && *altitude_m > damping_footnote_altitude_m;
        }
        const std::optional<double> omega = sp.natural_frequency_rad_s;
        if (!out.sp_divergent_root && omega && q.n_alpha_g_per_rad && *q.n_alpha_g_per_rad > 0.0) {
            out.cap_per_g_s2 = *omega * *omega / *q.n_alpha_g_per_rad;
            out.sp_frequency = short_period_frequency_verdict(*omega, *q.n_alpha_g_per_rad, in.category, in.airplane_class);
        } else {
            out.sp_frequency = below;
        }
    }
    out.phugoid = phugoid_verdict(q.phugoid);
    out.phugoid_time_to_double_s = phugoid_flying_qualities(q.phugoid).time_to_double_s;

    SpeedStability& ss = out.speed_stability;
    ss.divergent = divergent_pair(q.phugoid);
    if (ss.divergent) {
        ss.root_per_s = q.phugoid.eigenvalues[1].real();
        ss.time_to_double_s = std::numbers::ln2 / *ss.root_per_s;
        ss.verdict = tuck_verdict(*ss.time_to_double_s);
    }
    if (q.quasi_static_phugoid) {
        const Mode& m = *q.quasi_static_phugoid;
        ss.quasi_static_predicts_tuck =
            m.kind == ModeKind::real && m.eigenvalues[0].real() < 0.0 && m.eigenvalues[1].real() > 0.0;
    }

    out.flight_path_applies = in.category == FlightPhaseCategory::C;
    if (q.flight_path_slope_rad_per_mps)
        out.flight_path_slope_deg_per_kt = *q.flight_path_slope_rad_per_mps * constants::rad_deg * constants::kt_mps;
    if (out.flight_path_applies && out.flight_path_slope_deg_per_kt)
        out.flight_path = flight_path_verdict(*out.flight_path_slope_deg_per_kt);

    struct Entry {
        const FqVerdict* verdict;
        FqParagraph paragraph;
    };
    const Entry entries[5] = {{out.sp_damping ? &*out.sp_damping : nullptr, fq_sp_damping},
                              {out.sp_frequency ? &*out.sp_frequency : nullptr, fq_sp_frequency},
                              {&out.phugoid, fq_phugoid},
                              {&ss.verdict, fq_speed_stability},
                              {out.flight_path ? &*out.flight_path : nullptr, fq_flight_path}};
    for (const Entry& e : entries)
        if (e.verdict != nullptr) out.level = worse(out.level, e.verdict->level);
    for (const Entry& e : entries)
        if (e.verdict != nullptr && e.verdict->level == out.level) out.deciding |= e.paragraph;
    return out;
}

}  // namespace phugoid
