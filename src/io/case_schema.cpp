#include "io/case_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "core/atmosphere.hpp"
#include "core/constants.hpp"
#include "core/engine.hpp"
#include "core/dimensional.hpp"
#include "core/etkin.hpp"
#include "core/full_model.hpp"
#include "io/input_warning.hpp"

namespace phugoid::io {

std::string list(const std::vector<std::string_view>& names) {
    return fmt::format("{}", fmt::join(names, ", "));
}

namespace {

// A mapping whose keys have been checked against the schema.
class MapView {
public:
    MapView(const Node& node, std::string path, std::vector<std::string_view> keys)
        : node_(node), path_(std::move(path)), keys_(std::move(keys)) {
        if (node_.kind != Node::Kind::map) {
            fail(node_.where, path_, fmt::format("expected a mapping (keys: {}), got {}", list(keys_), found(node_)));
        }
        for (const Entry& entry : node_.entries) {
            if (std::find(keys_.begin(), keys_.end(), entry.key) != keys_.end()) continue;
            fail(entry.key_where, join(path_, entry.key),
                 fmt::format("unknown key{} (valid keys: {})", did_you_mean(entry.key, keys_), list(keys_)));
        }
    }

    const Entry* entry(std::string_view key) const {
        const auto it =
            std::find_if(node_.entries.begin(), node_.entries.end(), [&](const Entry& e) { return e.key == key; });
        return it == node_.entries.end() ? nullptr : &*it;
    }
    const Node* find(std::string_view key) const {
        const Entry* e = entry(key);
        return e == nullptr ? nullptr : &e->value;
    }
    std::string path_of(std::string_view key) const { return join(path_, key); }
    const Location& where() const { return node_.where; }

    [[noreturn]] void missing(std::string_view key, std::string_view what) const {
        fail(node_.where, path_, fmt::format("missing required key \"{}\" ({})", key, what));
    }

    // For a pair of keys of which at most one may be given (speed or mach, dV or dV_hat).
    void check_exclusive(std::string_view first, std::string_view second) const {
        const Entry* a = entry(first);
        const Entry* b = entry(second);
        if (a == nullptr || b == nullptr) return;
        fail(b->key_where, path_of(second),
             fmt::format("give either \"{}\" or \"{}\", not both (\"{}\" is given at {})", first, second, first,
                         describe_location(a->key_where, b->key_where)));
    }

private:
    const Node& node_;
    std::string path_;
    std::vector<std::string_view> keys_;
};

std::string_view any_value(double) {
    return {};
}
std::string_view positive(double v) {
    return v > 0.0 ? "" : "must be > 0";
}
// A linear model's entries: a phugoid's are 1e-6 to 1e2 in SI; the bound keeps A1..A3 and the
// roots far from overflow.
std::string_view plausible_model_entry(double v) {
    return std::abs(v) <= 1e6 ? "" : "must be within +-1e6 (SI units: 1/s or 1/(m s))";
}
std::string_view plausible_model_speed(double v) {
    return v > 0.0 && v <= 1e5 ? "" : "must be > 0 and at most 1e5 m/s";
}
// A control derivative: real ones are of order 1 (per rad, or per dF/F_e); the bound keeps B far
// from overflow.
std::string_view plausible_control_derivative(double v) {
    return std::abs(v) <= 1e3 ? "" : "must be within +-1000 (per rad, or per unit of dF/F_e)";
}
std::string_view non_negative(double v) {
    return v >= 0.0 ? "" : "must be >= 0";
}
std::string_view nonzero(double v) {
    return v != 0.0 ? "" : "must be nonzero; leave it out for a moment taken as trimmed";
}
std::string_view within_right_angle(double v_rad) {
    return std::abs(v_rad) < 90.0 * constants::deg_rad ? "" : "must be strictly between -90 deg and 90 deg";
}
std::string_view within_isa(double h_m) {
    if (isa_altitude_in_range(h_m)) return {};
    return "the ISA is defined from -5 000 m to 84 852 m geopotential, i.e. 86 km geometric";
}
std::string_view plausible_isa_offset(double dT_K) {
    static const std::string reason =
        fmt::format("must be between -{0:g} K and {0:g} K", constants::isa_offset_max_K);
    if (isa_offset_in_range(dT_K)) return {};
    return reason;
}

// What a bare number is, and the unit it was probably meant in, for the hint of a rejected value.
struct BareNumberReading {
    Dimension dimension;
    std::string_view reading;
    std::string_view meant_unit;
};
constexpr std::array bare_number_readings{
    BareNumberReading{Dimension::angle, "radians", "deg"},
    BareNumberReading{Dimension::per_angle, "per radian", "/deg"},
};

// "; a bare number is radians: did you mean \"26 deg\"?" when the value with the usual unit passes the check.
std::string bare_number_hint(std::string_view text, Dimension dimension, RangeCheck check) {
    for (const BareNumberReading& b : bare_number_readings) {
        if (b.dimension != dimension) continue;
        const std::string meant = fmt::format("{} {}", text, b.meant_unit);
        const QuantityResult r = parse_quantity(meant, dimension);
        if (r.quantity && check(r.quantity->value_si).empty()) {
            return fmt::format("; a bare number is {}: did you mean {}?", b.reading, in_quotes(meant));
        }
    }
    return {};
}

ParsedQuantity read_parsed(const Node& node, const std::string& path, Dimension dimension, RangeCheck check) {
    const std::string expected = "expected " + describe(dimension);
    if (node.kind != Node::Kind::scalar) fail(node.where, path, fmt::format("{}, got {}", expected, found(node)));
    const QuantityResult parsed = parse_quantity(node.text, dimension);
    if (!parsed.quantity) fail(node.where, path, parsed.error);
    const double value = parsed.quantity->value_si;
    if (const std::string_view reason = check(value); !reason.empty()) {
        const std::string hint = parsed.quantity->unit.empty() ? bare_number_hint(node.text, dimension, check) : "";
        fail(node.where, path, fmt::format("{}, got {} ({}{})", expected, in_quotes(node.text), reason, hint));
    }
    return *parsed.quantity;
}

template <class T, std::size_t N>
std::vector<std::string_view> keys_of(const std::array<Field<T>, N>& fields,
                                      std::initializer_list<std::string_view> others = {}) {
    std::vector<std::string_view> keys;
    for (const Field<T>& f : fields) keys.push_back(f.key);
    keys.insert(keys.end(), others);
    return keys;
}

template <class T, std::size_t N>
void read_fields(const MapView& map, const std::array<Field<T>, N>& fields, T& out) {
    for (const Field<T>& f : fields) {
        const Node* node = map.find(f.key);
        if (node == nullptr) {
            if (f.presence == Presence::required) map.missing(f.key, describe(f.dimension));
            continue;
        }
        const std::string path = map.path_of(f.key);
        const ParsedQuantity q = read_parsed(*node, path, f.dimension, f.check);
        if (q.unit.empty()) {
            const std::string reason = implausible_bare_number(node->text, q.value_si, f.dimension, f.plausible);
            if (!reason.empty()) warn(InputError(node->where, path, reason));
        }
        std::visit([&](auto member) { out.*member = q.value_si; }, f.member);
    }
}

using D = Dimension;
using P = Presence;

// Plausible bare numbers of the angle and slope keys (SI units), and the unit that was meant otherwise.
constexpr Plausible small_angle{-35.0 * constants::deg_rad, 35.0 * constants::deg_rad, "±35 deg", "deg"};
constexpr Plausible lift_slope{1.0, 10.0, "1 to 10 /rad", "/deg"};

const std::array aircraft_table{
    Field<Aircraft>{"mass", D::mass, P::required, positive, &Aircraft::mass_kg, "", "m, the airplane's mass"},
    Field<Aircraft>{"wing_area", D::area, P::required, positive, &Aircraft::wing_area_m2, "",
                    "S, the reference wing area"},
    Field<Aircraft>{"thrust_angle", D::angle, P::optional, within_right_angle, &Aircraft::thrust_angle_rad, "0 deg",
                    "alpha_F, the thrust line relative to the line alpha is measured from", small_angle},
    Field<Aircraft>{"CL0", D::dimensionless, P::optional, any_value, &Aircraft::CL0, "0",
                    "C_L0 in C_L = C_L0 + C_Lalpha alpha"},
    Field<Aircraft>{"CL_alpha", D::per_angle, P::required, positive, &Aircraft::CL_alpha_per_rad, "",
                    "C_Lalpha, the lift-curve slope; a bare number is per radian", lift_slope},
    Field<Aircraft>{"CD0", D::dimensionless, P::required, non_negative, &Aircraft::CD0, "",
                    "C_D0 in C_D = C_D0 + k C_L^2 (0: an inviscid polar, C_D = k C_L^2)"},
    Field<Aircraft>{"k", D::dimensionless, P::required, non_negative, &Aircraft::k, "",
                    "the induced-drag factor k in C_D = C_D0 + k C_L^2"},
    Field<Aircraft>{"alpha_max", D::angle, P::optional, within_right_angle, &Aircraft::alpha_max_rad, "none",
                    "a trim above this angle of attack is infeasible (exit 3)", small_angle},
};

const std::array engine_table{
    Field<Engine>{"n_V", D::dimensionless, P::required, any_value, &Engine::n_V, "",
                  "n_V in F/F_e = (V/V_e)^n_V (rho/rho_e)^n_rho"},
    Field<Engine>{"n_rho", D::dimensionless, P::required, any_value, &Engine::n_rho, "",
                  "n_rho in F/F_e = (V/V_e)^n_V (rho/rho_e)^n_rho"},
};

// speed and mach are both optional here; exactly one of them is required (read_condition).
const std::array condition_table{
    Field<Condition>{"altitude", D::length, P::required, within_isa, &Condition::altitude_m, "",
                     "geopotential altitude, -5 000 m to 84 852 m (a pressure altitude with isa_offset)"},
    Field<Condition>{"speed", D::speed, P::optional, positive, &Condition::speed_mps, "",
                     "V_e, the trim speed (or give mach)"},
    Field<Condition>{"mach", D::dimensionless, P::optional, positive, &Condition::mach, "",
                     "the trim Mach number, V_e = M sqrt(1.4 R T) (or give speed)"},
    Field<Condition>{"isa_offset", D::temperature, P::optional, plausible_isa_offset, &Condition::isa_offset_K, "0 K",
                     "T = T_ISA + dT at the same pressure, within +-150 K"},
    Field<Condition>{"gravity", D::acceleration, P::optional, positive, &Condition::gravity_mps2, "9.80665 m/s^2",
                     "g in the equations of motion (the ISA itself uses g0)"},
};

// The entries of A in SI units (1/s, 1/(m s)), notes' Airbus example.
const std::array linear_model_table{
    Field<LinearModelInput>{"speed", D::speed, P::required, plausible_model_speed, &LinearModelInput::speed_mps, "",
                            "V_e, the trim speed the model belongs to"},
    Field<LinearModelInput>{"U_V", D::per_time, P::required, plausible_model_entry, &LinearModelInput::U_V, "",
                            "dV_hat/dt per V_hat = dV/V_e"},
    Field<LinearModelInput>{"U_H", D::per_length_time, P::required, plausible_model_entry, &LinearModelInput::U_H, "",
                            "dV_hat/dt per metre of dH"},
    Field<LinearModelInput>{"U_gamma", D::per_time, P::required, plausible_model_entry, &LinearModelInput::U_gamma, "",
                            "dV_hat/dt per radian of gamma (-g/V_e)"},
    Field<LinearModelInput>{"Gamma_V", D::per_time, P::required, plausible_model_entry, &LinearModelInput::Gamma_V, "",
                            "dgamma/dt per V_hat"},
    Field<LinearModelInput>{"Gamma_H", D::per_length_time, P::required, plausible_model_entry,
                            &LinearModelInput::Gamma_H, "", "dgamma/dt per metre of dH"},
    Field<LinearModelInput>{"U_alpha", D::per_time, P::optional, plausible_model_entry, &LinearModelInput::U_alpha,
                            "none", "dV_hat/dt per radian of dalpha (B; needed by step)"},
    Field<LinearModelInput>{"U_F", D::per_time, P::optional, plausible_model_entry, &LinearModelInput::U_F, "none",
                            "dV_hat/dt per dF/F_e (B; needed by step)"},
    Field<LinearModelInput>{"Gamma_alpha", D::per_time, P::optional, plausible_model_entry,
                            &LinearModelInput::Gamma_alpha, "none",
                            "dgamma/dt per radian of dalpha (B; needed by step)"},
    Field<LinearModelInput>{"Gamma_F", D::per_time, P::optional, plausible_model_entry, &LinearModelInput::Gamma_F,
                            "none", "dgamma/dt per dF/F_e (B; needed by step)"},
    Field<LinearModelInput>{"gravity", D::acceleration, P::optional, positive, &LinearModelInput::gravity_mps2,
                            "9.80665 m/s^2", "g in the equations of motion"},
};

// The full model's keys in `aircraft` (docs/model.md §4.2); chord, pitch_inertia,
// Cm_alpha and Cm_q are required together (read_pitch).
using PD = PitchData;
const std::array pitch_table{
    Field<PD>{"chord", D::length, P::optional, positive, &PD::chord_m, "",
              "c, the mean aerodynamic chord; with pitch_inertia, Cm_alpha, Cm_q it enables the full model"},
    Field<PD>{"pitch_inertia", D::moment_of_inertia, P::optional, positive, &PD::pitch_inertia_kg_m2, "",
              "I_y, the pitch moment of inertia about the CG"},
    Field<PD>{"Cm_alpha", D::per_angle, P::optional, any_value, &PD::Cm_alpha, "",
              "C_malpha = dC_m/dalpha (< 0: statically stable)"},
    Field<PD>{"Cm_q", D::per_angle, P::optional, any_value, &PD::Cm_q, "",
              "dC_m/dq_hat, q_hat = q c/(2V)"},
    Field<PD>{"Cm0", D::dimensionless, P::optional, any_value, &PD::Cm0, "0",
              "C_m at alpha = delta_e = 0"},
    Field<PD>{"Cm_alpha_dot", D::per_angle, P::optional, any_value, &PD::Cm_alpha_dot, "0",
              "dC_m/dalpha_dot_hat"},
    Field<PD>{"CL_q", D::per_angle, P::optional, any_value, &PD::CL_q, "0",
              "dC_L/dq_hat"},
    Field<PD>{"CL_alpha_dot", D::per_angle, P::optional, any_value, &PD::CL_alpha_dot, "0",
              "dC_L/dalpha_dot_hat"},
    Field<PD>{"CL_delta", D::per_angle, P::optional, any_value, &PD::CL_delta, "0",
              "dC_L/ddelta_e"},
    Field<PD>{"Cm_delta", D::per_angle, P::optional, nonzero, &PD::Cm_delta, "none",
              "absent: the moment is taken as trimmed; dC_m/ddelta_e"},
    Field<PD>{"CL_M", D::dimensionless, P::optional, any_value, &PD::CL_M, "0",
              "dC_L/dM at the trim Mach"},
    Field<PD>{"CD_M", D::dimensionless, P::optional, any_value, &PD::CD_M, "0",
              "dC_D/dM at the trim Mach"},
    Field<PD>{"Cm_M", D::dimensionless, P::optional, any_value, &PD::Cm_M, "0",
              "dC_m/dM at the trim Mach"},
};
// The keys that enable the full model, all four together.
constexpr std::array<std::string_view, 4> pitch_enabling_keys{"chord", "pitch_inertia", "Cm_alpha", "Cm_q"};

// Etkin & Reid's nondimensional stability-axis derivatives (docs/model.md §4.8);
// `_u` per du/u0, `_q` and `_alpha_dot` per rad of q_hat, alpha_dot_hat. Trailing comments: the
// meaning; the default.
using SD = StabilityDerivatives;
const std::array stability_derivative_table{
    Field<SD>{"mass", D::mass, P::required, positive, &SD::mass_kg, "",
              "m"},
    Field<SD>{"wing_area", D::area, P::required, positive, &SD::wing_area_m2, "",
              "S"},
    Field<SD>{"chord", D::length, P::required, positive, &SD::chord_m, "",
              "mean aerodynamic chord"},
    Field<SD>{"pitch_inertia", D::moment_of_inertia, P::required, positive, &SD::pitch_inertia_kg_m2, "",
              "I_y"},
    Field<SD>{"speed", D::speed, P::required, positive, &SD::speed_mps, "",
              "reference speed u0"},
    Field<SD>{"density", D::density, P::required, positive, &SD::density_kg_m3, "",
              "rho"},
    Field<SD>{"theta0", D::angle, P::optional, within_right_angle, &SD::theta0_rad, "0",
              "pitch attitude"},
    Field<SD>{"Cx_u", D::dimensionless, P::required, any_value, &SD::Cx_u, "",
              "dC_x/du_hat"},
    Field<SD>{"Cx_alpha", D::per_angle, P::required, any_value, &SD::Cx_alpha, "",
              "dC_x/dalpha"},
    Field<SD>{"Cz_u", D::dimensionless, P::required, any_value, &SD::Cz_u, "",
              "dC_z/du_hat"},
    Field<SD>{"Cz_alpha", D::per_angle, P::required, any_value, &SD::Cz_alpha, "",
              "dC_z/dalpha"},
    Field<SD>{"Cz_q", D::per_angle, P::required, any_value, &SD::Cz_q, "",
              "dC_z/dq_hat"},
    Field<SD>{"Cz_alpha_dot", D::per_angle, P::required, any_value, &SD::Cz_alpha_dot, "",
              "dC_z/dalpha_dot_hat"},
    Field<SD>{"Cm_u", D::dimensionless, P::required, any_value, &SD::Cm_u, "",
              "dC_m/du_hat"},
    Field<SD>{"Cm_alpha", D::per_angle, P::required, any_value, &SD::Cm_alpha, "",
              "dC_m/dalpha"},
    Field<SD>{"Cm_q", D::per_angle, P::required, any_value, &SD::Cm_q, "",
              "dC_m/dq_hat"},
    Field<SD>{"Cm_alpha_dot", D::per_angle, P::required, any_value, &SD::Cm_alpha_dot, "",
              "dC_m/dalpha_dot_hat"},
    Field<SD>{"Cx_delta_e", D::per_angle, P::optional, plausible_control_derivative, &SD::Cx_delta_e, "none",
              "dC_x/ddelta_e, trailing edge down > 0 (B; step --delevator needs the three Cx, Cz, Cm_delta_e)"},
    Field<SD>{"Cz_delta_e", D::per_angle, P::optional, plausible_control_derivative, &SD::Cz_delta_e, "none",
              "dC_z/ddelta_e (B)"},
    Field<SD>{"Cm_delta_e", D::per_angle, P::optional, plausible_control_derivative, &SD::Cm_delta_e, "none",
              "dC_m/ddelta_e (B)"},
    Field<SD>{"Cx_delta_p", D::dimensionless, P::optional, plausible_control_derivative, &SD::Cx_delta_p, "none",
              "dC_x/ddelta_p, delta_p = dF/F_e: T_e/(q S) for thrust along x (B; step --dthrust needs the three "
              "Cx, Cz, Cm_delta_p)"},
    Field<SD>{"Cz_delta_p", D::dimensionless, P::optional, plausible_control_derivative, &SD::Cz_delta_p, "none",
              "dC_z/ddelta_p (B; 0 for thrust along x)"},
    Field<SD>{"Cm_delta_p", D::dimensionless, P::optional, plausible_control_derivative, &SD::Cm_delta_p, "none",
              "dC_m/ddelta_p (B; 0 for thrust through the CG)"},
};

// A dimensional derivative: real ones are within +-1e3 in SI; the bound keeps the quartic's
// coefficients and roots far from overflow.
std::string_view plausible_derivative(double v) {
    return std::abs(v) <= 1e6 ? "" : "must be within +-1e6 (SI units)";
}
std::string_view plausible_trim_velocity(double v) {
    return std::abs(v) <= 1e5 ? "" : "must be within +-1e5 m/s";
}

// CR-2144's dimensional derivatives per unit mass and inertia (docs/flying-qualities.md).
using DD = DimensionalDerivatives;
const std::array dimensional_derivative_table{
    Field<DD>{"X_u", D::per_time, P::required, plausible_derivative, &DD::X_u, "", "dX/du per unit mass"},
    Field<DD>{"X_w", D::per_time, P::required, plausible_derivative, &DD::X_w, "", "dX/dw per unit mass"},
    Field<DD>{"Z_u", D::per_time, P::required, plausible_derivative, &DD::Z_u, "", "dZ/du per unit mass"},
    Field<DD>{"Z_w", D::per_time, P::required, plausible_derivative, &DD::Z_w, "", "dZ/dw per unit mass"},
    Field<DD>{"M_u", D::per_length_time, P::required, plausible_derivative, &DD::M_u, "", "dM/du per unit I_y"},
    Field<DD>{"M_w", D::per_length_time, P::required, plausible_derivative, &DD::M_w, "", "dM/dw per unit I_y"},
    Field<DD>{"M_q", D::per_time, P::required, plausible_derivative, &DD::M_q, "", "dM/dq per unit I_y"},
    Field<DD>{"X_wdot", D::dimensionless, P::optional, plausible_derivative, &DD::X_wdot, "0", "dX/dw_dot per unit mass"},
    Field<DD>{"Z_wdot", D::dimensionless, P::optional, plausible_derivative, &DD::Z_wdot, "0",
              "dZ/dw_dot per unit mass (1 - Z_wdot must not vanish)"},
    Field<DD>{"M_wdot", D::per_length, P::optional, plausible_derivative, &DD::M_wdot, "0", "dM/dw_dot per unit I_y"},
    Field<DD>{"X_q", D::length_per_angle, P::optional, plausible_derivative, &DD::X_q, "0", "dX/dq per unit mass"},
    Field<DD>{"Z_q", D::length_per_angle, P::optional, plausible_derivative, &DD::Z_q, "0", "dZ/dq per unit mass"},
    Field<DD>{"X_de", D::acceleration_per_angle, P::optional, plausible_derivative, &DD::X_de, "0 (needs M_de)",
              "dX/ddelta_e per unit mass, trailing edge down > 0"},
    Field<DD>{"Z_de", D::acceleration_per_angle, P::optional, plausible_derivative, &DD::Z_de, "0 (needs M_de)",
              "dZ/ddelta_e per unit mass"},
    Field<DD>{"M_de", D::per_time2_per_angle, P::optional, nonzero, &DD::M_de, "none",
              "dM/ddelta_e per unit I_y; absent: no elevator column"},
};

// The trim of dimensional_derivatives, read before it gives U0, W0 and theta0.
struct DimensionalTrim {
    std::optional<double> speed, alpha0, U0, W0, theta0;
};
const std::array dimensional_trim_table{
    Field<DimensionalTrim>{"speed", D::speed, P::optional, plausible_model_speed, &DimensionalTrim::speed, "none (give U0)",
                           "V_T0, the trim true airspeed (or give U0)"},
    Field<DimensionalTrim>{"alpha0", D::angle, P::optional, within_right_angle, &DimensionalTrim::alpha0, "0",
                           "trim angle of attack of the x axis (body axes)", small_angle},
    Field<DimensionalTrim>{"U0", D::speed, P::optional, plausible_model_speed, &DimensionalTrim::U0, "none (give speed)",
                           "trim velocity along x (instead of speed, alpha0)"},
    Field<DimensionalTrim>{"W0", D::speed, P::optional, plausible_trim_velocity, &DimensionalTrim::W0, "0",
                           "trim velocity along z (body axes)"},
    Field<DimensionalTrim>{"theta0", D::angle, P::optional, within_right_angle, &DimensionalTrim::theta0,
                           "alpha0 (body), 0 (stability)", "trim pitch attitude of the x axis", small_angle},
};

const std::array perturbation_table{
    Field<Perturbation>{"dV", D::speed, P::optional, any_value, &Perturbation::dV_mps, "0 m/s",
                        "the initial speed perturbation dV (or give dV_hat)"},
    Field<Perturbation>{"dV_hat", D::dimensionless, P::optional, any_value, &Perturbation::dV_hat, "0",
                        "the initial dV/V_e (or give dV)"},
    Field<Perturbation>{"dH", D::length, P::optional, any_value, &Perturbation::dH_m, "0 m",
                        "the initial altitude perturbation dH"},
    Field<Perturbation>{"gamma", D::angle, P::optional, any_value, &Perturbation::gamma_rad, "0 deg",
                        "the initial flight-path angle gamma", small_angle},
};

// The keys that are not quantities, as `phugoid keys` lists them.
struct OtherKeyDoc {
    std::string_view path;
    std::string_view kind;
    std::string_view required;
    std::string_view default_text;
    std::string_view meaning;
};
constexpr OtherKeyDoc name_doc{keys::name, "text", "no", "the first file's name",
                               "the label echoed in every output"};
constexpr OtherKeyDoc engine_doc{"aircraft.engine", "engine", "yes", "",
                                 "the thrust law F/F_e = (V/V_e)^n_V (rho/rho_e)^n_rho: a preset (rocket, ramjet, "
                                 "supersonic_jet, subsonic_jet, turbofan, turboprop, piston) or {n_V, n_rho}"};
constexpr OtherKeyDoc axes_doc{"dimensional_derivatives.axes", "axes", "yes", "",
                               "body (x along the fuselage reference line, CR-2144) or stability (x along the trim "
                               "velocity, W0 = 0)"};
constexpr OtherKeyDoc category_doc{"flying_qualities.category", "category", "no", "B",
                                   "MIL-F-8785C Flight Phase Category of the trim point: A, B or C"};
constexpr OtherKeyDoc class_doc{"flying_qualities.class", "class", "no", "none",
                                "MIL-F-8785C airplane Class: I, II (not in Category C), II-L, II-C, III or IV; none: "
                                "Category C's stricter limits"};
constexpr OtherKeyDoc atmosphere_doc{"condition.atmosphere", "atmosphere", "no", "isa",
                                     "isa, or constant_density: ISA values with rho_H = 0 (notes App. 2)"};

// Keys that stand for each other in one mapping.
constexpr std::array<std::pair<std::string_view, std::string_view>, 4> alternatives{
    {{"speed", "mach"}, {"mach", "speed"}, {"dV", "dV_hat"}, {"dV_hat", "dV"}}};

constexpr std::string_view engine_description = "a preset name such as \"subsonic_jet\", or {n_V: 0, n_rho: 1}";

}  // namespace

std::span<const Field<Aircraft>> aircraft_fields() {
    return aircraft_table;
}
std::span<const Field<Engine>> engine_fields() {
    return engine_table;
}
std::span<const Field<Condition>> condition_fields() {
    return condition_table;
}
std::span<const Field<LinearModelInput>> linear_model_fields() {
    return linear_model_table;
}
std::span<const Field<PitchData>> pitch_fields() {
    return pitch_table;
}
std::span<const Field<StabilityDerivatives>> stability_derivative_fields() {
    return stability_derivative_table;
}

std::vector<std::string_view> top_level_keys() {
    return {keys::name,         keys::aircraft,    keys::condition, keys::perturbations, keys::linear_model,
            keys::stability_derivatives, keys::dimensional_derivatives, keys::flying_qualities, keys::flight_test,
            keys::simulate};
}
std::vector<std::string_view> aircraft_keys() {
    std::vector<std::string_view> keys = keys_of(aircraft_table, {keys::engine});
    for (const Field<PitchData>& f : pitch_table) keys.push_back(f.key);
    return keys;
}
std::vector<std::string_view> engine_keys() {
    return keys_of(engine_table);
}
std::vector<std::string_view> condition_keys() {
    return keys_of(condition_table, {keys::atmosphere});
}
std::vector<std::string_view> linear_model_keys() {
    return keys_of(linear_model_table);
}
std::vector<std::string_view> stability_derivative_keys() {
    return keys_of(stability_derivative_table);
}
std::span<const Field<DimensionalDerivatives>> dimensional_derivative_fields() {
    return dimensional_derivative_table;
}
std::vector<std::string_view> dimensional_derivative_keys() {
    std::vector<std::string_view> keys{"axes"};
    for (const auto& f : dimensional_trim_table) keys.push_back(f.key);
    for (const auto& f : dimensional_derivative_table) keys.push_back(f.key);
    return keys;
}

std::optional<std::string_view> alternative_to(std::string_view key) {
    for (const auto& [name, other] : alternatives) {
        if (key == name) return other;
    }
    return std::nullopt;
}

double read_quantity(const Node& node, const std::string& path, Dimension dimension, RangeCheck check) {
    return read_parsed(node, path, dimension, check).value_si;
}

BareNumberCheck::BareNumberCheck(Dimension dimension, const Plausible& plausible)
    : low_(plausible.low_si), high_(plausible.high_si) {
    if (plausible.low_si == plausible.high_si) return;
    const QuantityResult meant = parse_quantity(fmt::format("1 {}", plausible.unit), dimension);
    if (!meant.quantity) return;
    active_ = true;
    meant_factor_ = meant.quantity->value_si;
}

std::string implausible_bare_number(std::string_view text, double value_si, Dimension dimension,
                                    const Plausible& plausible) {
    if (!BareNumberCheck(dimension, plausible).implausible(value_si)) return {};
    const std::string in_degrees =
        dimension == Dimension::angle ? fmt::format(" ({:g} deg)", value_si * constants::rad_deg) : "";
    return fmt::format("{} is read in SI units as {} {}{}, outside the plausible {}; did you mean \"{} {}\"?",
                       in_quotes(text), text, si_unit(dimension), in_degrees, plausible.range, text, plausible.unit);
}

std::string read_string(const Node& node, const std::string& path, std::string_view expected) {
    if (node.kind != Node::Kind::scalar || node.text.empty()) {
        fail(node.where, path, fmt::format("expected {}, got {}", expected, found(node)));
    }
    return node.text;
}

Engine read_engine(const Node& node, const std::string& path) {
    if (node.kind == Node::Kind::map) {
        Engine engine;
        read_fields(MapView(node, path, engine_keys()), engine_table, engine);
        return engine;
    }
    const std::string name = read_string(node, path, engine_description);
    if (std::optional<Engine> preset = engine_preset(name)) return *std::move(preset);
    const std::vector<std::string_view> names = engine_preset_names();
    fail(node.where, path,
         fmt::format("unknown engine preset {}{} (presets: {}; or give {{n_V: ..., n_rho: ...}})", in_quotes(name),
                     did_you_mean(name, names), list(names)));
}

AtmosphereModel read_atmosphere(const Node& node, const std::string& path) {
    const std::string name = read_string(node, path, "an atmosphere model, isa or constant_density");
    if (name == "isa") return AtmosphereModel::isa;
    if (name == "constant_density") return AtmosphereModel::constant_density;
    const std::vector<std::string_view> names{"isa", "constant_density"};
    fail(node.where, path,
         fmt::format("unknown atmosphere model {}{} (models: {})", in_quotes(name), did_you_mean(name, names),
                     list(names)));
}

namespace {

constexpr std::array<std::pair<std::string_view, FlightPhaseCategory>, 3> category_names{
    {{"A", FlightPhaseCategory::A}, {"B", FlightPhaseCategory::B}, {"C", FlightPhaseCategory::C}}};
constexpr std::array<std::pair<std::string_view, AirplaneClass>, 6> class_names{
    {{"I", AirplaneClass::I}, {"II", AirplaneClass::II}, {"II-L", AirplaneClass::II_L}, {"II-C", AirplaneClass::II_C},
     {"III", AirplaneClass::III}, {"IV", AirplaneClass::IV}}};

template <class T, std::size_t N>
T read_name(const Node& node, const std::string& path, const std::array<std::pair<std::string_view, T>, N>& names,
            std::string_view what) {
    std::vector<std::string_view> valid;
    for (const auto& [name, value] : names) valid.push_back(name);
    const std::string expected = fmt::format("{} ({})", what, list(valid));
    const std::string text = read_string(node, path, expected);
    for (const auto& [name, value] : names)
        if (text == name) return value;
    fail(node.where, path, fmt::format("expected {}, got {}", expected, in_quotes(text)));
}

template <class T, std::size_t N>
std::string_view name_of(T value, const std::array<std::pair<std::string_view, T>, N>& names) {
    for (const auto& [name, v] : names)
        if (v == value) return name;
    return {};
}

}  // namespace

FlightPhaseCategory read_category(const Node& node, const std::string& path) {
    return read_name(node, path, category_names, "a MIL-F-8785C Flight Phase Category");
}
AirplaneClass read_airplane_class(const Node& node, const std::string& path) {
    return read_name(node, path, class_names, "a MIL-F-8785C airplane Class");
}
std::string_view category_name(FlightPhaseCategory c) { return name_of(c, category_names); }
std::string_view airplane_class_name(AirplaneClass c) { return name_of(c, class_names); }

std::string_view category_class_conflict(FlightPhaseCategory category, std::optional<AirplaneClass> airplane_class) {
    if (category == FlightPhaseCategory::C && airplane_class == AirplaneClass::II)
        return "class II in Category C: give II-L (land-based) or II-C (carrier-based), which Figure 3 of MIL-F-8785C "
               "treats differently";
    return {};
}

namespace {

FlyingQualitiesInput read_flying_qualities(const Node& node, const std::string& path) {
    const MapView map(node, path, {keys::category, keys::airplane_class});
    FlyingQualitiesInput in;
    if (const Node* category = map.find(keys::category)) {
        in.category = read_category(*category, map.path_of(keys::category));
        in.category_given = true;
    }
    if (const Node* airplane_class = map.find(keys::airplane_class)) {
        in.airplane_class = read_airplane_class(*airplane_class, map.path_of(keys::airplane_class));
        if (const std::string_view why = category_class_conflict(in.category, in.airplane_class); !why.empty())
            fail(airplane_class->where, map.path_of(keys::airplane_class), std::string(why));
    }
    return in;
}

// "mass, wing_area, CL_alpha, CD0, k, engine", for the message when the aircraft is missing.
std::string required_aircraft_keys() {
    std::vector<std::string_view> required;
    for (const Field<Aircraft>& f : aircraft_table) {
        if (f.presence == Presence::required) required.push_back(f.key);
    }
    required.push_back(keys::engine);
    return list(required);
}

std::optional<PitchData> read_pitch(const MapView& map, const Node& node);

Aircraft read_aircraft(const Node& node, const std::string& path) {
    const MapView map(node, path, aircraft_keys());
    Aircraft aircraft;
    read_fields(map, aircraft_table, aircraft);
    const Node* engine = map.find(keys::engine);
    if (engine == nullptr) map.missing(keys::engine, engine_description);
    aircraft.engine = read_engine(*engine, map.path_of(keys::engine));
    aircraft.pitch = read_pitch(map, node);
    return aircraft;
}

// The pitch data of an aircraft mapping: none without pitch keys; else all four enabling keys.
std::optional<PitchData> read_pitch(const MapView& map, const Node& node) {
    const auto first = std::find_if(node.entries.begin(), node.entries.end(), [](const Entry& e) {
        return field_index(std::span<const Field<PitchData>>(pitch_table), e.key).has_value();
    });
    if (first == node.entries.end()) return std::nullopt;
    std::vector<std::string_view> absent;
    for (const std::string_view key : pitch_enabling_keys) {
        if (map.entry(key) == nullptr) absent.push_back(key);
    }
    if (!absent.empty()) {
        fail(first->key_where, map.path_of(first->key),
             fmt::format("pitch data needs chord, pitch_inertia, Cm_alpha and Cm_q together (the full model); "
                         "missing {}",
                         list(absent)));
    }
    PitchData pitch;
    read_fields(map, pitch_table, pitch);
    if (const Entry* cm0 = map.entry("Cm0"); cm0 != nullptr && !pitch.Cm_delta) {
        fail(cm0->key_where, map.path_of("Cm0"),
             "needs \"Cm_delta\": without an elevator derivative the moment is taken as trimmed and nothing trims "
             "Cm0");
    }
    return pitch;
}

// det E = 1 + CL_alpha_dot/(2 mu) must not vanish at the case's density.
void check_descriptor(const Aircraft& aircraft, const Condition& condition, const Node& aircraft_node) {
    if (!aircraft.pitch) return;
    const DescriptorCheck check = descriptor_check(aircraft, *aircraft.pitch, atmosphere_at(condition).density_kg_m3);
    if (!check.singular) return;
    const double two_mu_e = check.two_mu;
    const MapView map(aircraft_node, std::string(keys::aircraft), aircraft_keys());
    fail(map.entry("CL_alpha_dot")->value.where, "aircraft.CL_alpha_dot",
         fmt::format("CL_alpha_dot = {:.6g} equals -2mu = -4m/(rho S c) = {:.6g} at the condition's density: the "
                     "descriptor matrix E is singular (the pitch equations do not determine alpha_dot)",
                     aircraft.pitch->CL_alpha_dot, -two_mu_e));
}

Condition read_condition(const Node& node, const std::string& path) {
    const MapView map(node, path, condition_keys());
    map.check_exclusive("speed", "mach");
    Condition condition;
    read_fields(map, condition_table, condition);
    if (!condition.speed_mps && !condition.mach) {
        fail(map.where(), path,
             "missing required key \"speed\" or \"mach\" (a speed such as \"200 m/s\", or a Mach number such as 0.6)");
    }
    if (const Node* atmosphere = map.find(keys::atmosphere)) {
        condition.atmosphere = read_atmosphere(*atmosphere, map.path_of(keys::atmosphere));
    }
    return condition;
}

LinearModelInput read_linear_model(const Node& node, const std::string& path) {
    LinearModelInput model;
    read_fields(MapView(node, path, linear_model_keys()), linear_model_table, model);
    return model;
}

// Etkin & Reid's derivatives, with the gravity of `condition` (its only key allowed beside them).
// The gravity of `condition`, its only key allowed beside a model given by its derivatives; `form`
// names the form and what it gives instead, for the message.
double read_gravity_only(const Node* condition, std::string_view form, double gravity) {
    if (condition == nullptr) return gravity;
    const MapView gravity_only(*condition, "condition", condition_keys());
    for (const Entry& e : condition->entries) {
        if (e.key == "gravity") continue;
        fail(e.key_where, gravity_only.path_of(e.key),
             fmt::format("not with {}; only condition.gravity may be given", form));
    }
    if (const Node* g = gravity_only.find("gravity")) return read_quantity(*g, "condition.gravity", D::acceleration, positive);
    return gravity;
}

StabilityDerivatives read_stability_derivatives(const Node& node, const Node* condition) {
    const MapView map(node, std::string(keys::stability_derivatives), stability_derivative_keys());
    StabilityDerivatives d;
    read_fields(map, stability_derivative_table, d);
    d.gravity_mps2 = read_gravity_only(
        condition, "stability_derivatives, which give the reference condition (speed, density)", d.gravity_mps2);
    const EtkinDimensional e = etkin_dimensional(d);
    if (etkin_singular(e, d.mass_kg)) {
        fail(map.entry("Cz_alpha_dot")->value.where, map.path_of("Cz_alpha_dot"),
             fmt::format("Cz_alpha_dot = {:.6g} equals 2mu = 4m/(rho S c) = {:.6g}: m' = m - Z_wdot = 0 and the "
                         "equations do not determine w_dot",
                         d.Cz_alpha_dot, 2.0 * e.mu));
    }
    return d;
}

DimensionalDerivatives read_dimensional_derivatives(const Node& node, const Node* condition) {
    const MapView map(node, std::string(keys::dimensional_derivatives), dimensional_derivative_keys());
    DimensionalDerivatives d;
    const Node* axes = map.find("axes");
    if (axes == nullptr) map.missing("axes", "body or stability");
    const std::string axes_name = read_string(*axes, map.path_of("axes"), "the axes, body or stability");
    if (axes_name != "body" && axes_name != "stability")
        fail(axes->where, map.path_of("axes"),
             fmt::format("expected the axes, body or stability, got {}", in_quotes(axes_name)));
    d.body_axes = axes_name == "body";
    map.check_exclusive("speed", "U0");
    map.check_exclusive("alpha0", "U0");
    map.check_exclusive("alpha0", "W0");
    map.check_exclusive("speed", "W0");
    DimensionalTrim trim;
    read_fields(map, dimensional_trim_table, trim);
    if (!trim.speed && !trim.U0)
        fail(map.where(), std::string(keys::dimensional_derivatives),
             "missing required key \"speed\" or \"U0\" (the trim true airspeed, or its x component)");
    if (!d.body_axes) {
        for (const std::string_view key : {"alpha0", "W0"}) {
            const Entry* e = map.entry(key);
            const std::optional<double> v = key == "alpha0" ? trim.alpha0 : trim.W0;
            if (e != nullptr && v && *v != 0.0)
                fail(e->value.where, map.path_of(key),
                     fmt::format("must be 0 in stability axes (x along the trim velocity); use axes: body for a "
                                 "nonzero {}",
                                 key));
        }
    }
    const double alpha0 = trim.alpha0.value_or(0.0);
    d.U0_mps = trim.speed ? *trim.speed * std::cos(alpha0) : *trim.U0;
    d.W0_mps = trim.speed ? *trim.speed * std::sin(alpha0) : trim.W0.value_or(0.0);
    d.theta0_rad = trim.theta0.value_or(d.body_axes ? (trim.speed ? alpha0 : std::atan2(d.W0_mps, d.U0_mps)) : 0.0);
    read_fields(map, dimensional_derivative_table, d);
    if (!d.M_de) {
        for (const std::string_view key : {"X_de", "Z_de"})
            if (const Entry* e = map.entry(key))
                fail(e->key_where, map.path_of(key), "needs \"M_de\": without it the model has no elevator column");
    }
    if (dimensional_singular(d))
        fail(map.entry("Z_wdot")->value.where, map.path_of("Z_wdot"),
             fmt::format("Z_wdot = {:.6g}: 1 - Z_wdot = 0 makes the descriptor matrix E singular (the equations do "
                         "not determine w_dot)",
                         d.Z_wdot));
    d.gravity_mps2 =
        read_gravity_only(condition, "dimensional_derivatives, which give the reference condition", d.gravity_mps2);
    return d;
}

std::vector<Perturbation> read_perturbations(const Node& node, const std::string& path) {
    if (node.kind != Node::Kind::sequence) {
        fail(node.where, path,
             fmt::format("expected a list of perturbations such as [{{dV: 2 m/s}}, {{gamma: 1 deg}}], got {}",
                         found(node)));
    }
    std::vector<Perturbation> perturbations;
    for (std::size_t i = 0; i < node.items.size(); ++i) {
        const MapView map(node.items[i], item_path(path, i), keys_of(perturbation_table));
        map.check_exclusive("dV", "dV_hat");
        Perturbation p;
        read_fields(map, perturbation_table, p);
        if (!p.dV_mps && !p.dV_hat) p.dV_hat = 0.0;
        perturbations.push_back(p);
    }
    return perturbations;
}

}  // namespace

Case to_case(const Node& root, std::string default_name, ModelRequirement requirement) {
    const MapView top(root, "", top_level_keys());
    Case result;
    const Node* name = top.find(keys::name);
    result.name = name != nullptr ? read_string(*name, "name", name_description) : std::move(default_name);

    const Node* aircraft = top.find(keys::aircraft);
    const Node* condition = top.find(keys::condition);
    const Node* linear_model = top.find(keys::linear_model);
    if (const Entry* dimensional = top.entry(keys::dimensional_derivatives)) {
        for (const std::string_view other : {keys::aircraft, keys::linear_model, keys::stability_derivatives}) {
            const Entry* e = top.entry(other);
            if (e == nullptr) continue;
            fail(dimensional->key_where, std::string(keys::dimensional_derivatives),
                 fmt::format("give either `dimensional_derivatives` or `{}`, not both (`{}` is given at {})", other,
                             other, describe_location(e->key_where, dimensional->key_where)));
        }
        result.dimensional_derivatives = read_dimensional_derivatives(dimensional->value, condition);
    } else if (const Entry* derivatives = top.entry(keys::stability_derivatives)) {
        for (const std::string_view other : {keys::aircraft, keys::linear_model}) {
            const Entry* e = top.entry(other);
            if (e == nullptr) continue;
            fail(derivatives->key_where, std::string(keys::stability_derivatives),
                 fmt::format("give either `stability_derivatives` or `{}`, not both (`{}` is given at {})", other,
                             other, describe_location(e->key_where, derivatives->key_where)));
        }
        result.stability_derivatives = read_stability_derivatives(derivatives->value, condition);
    } else if (linear_model != nullptr) {
        if (aircraft != nullptr || condition != nullptr) {
            fail(root.where, "", std::string(either_form));
        }
        result.linear_model = read_linear_model(*linear_model, "linear_model");
    } else if (requirement == ModelRequirement::optional && aircraft == nullptr) {
        // phugoid identify: a flight test alone, or with a condition that only says where it was flown.
        if (condition != nullptr) result.condition = read_condition(*condition, "condition");
    } else if (requirement == ModelRequirement::optional && condition == nullptr) {
        result.aircraft = read_aircraft(*aircraft, "aircraft");  // flown at the condition of the record
    } else {
        if (aircraft == nullptr && condition == nullptr) {
            fail(root.where, "", "missing required keys \"aircraft\" and \"condition\" (or \"linear_model\")");
        }
        if (aircraft == nullptr) top.missing(keys::aircraft, "the airplane: " + required_aircraft_keys());
        if (condition == nullptr) top.missing(keys::condition, "the flight condition: altitude, and speed or mach");
        result.aircraft = read_aircraft(*aircraft, "aircraft");
        result.condition = read_condition(*condition, "condition");
        check_descriptor(*result.aircraft, *result.condition, *aircraft);
    }
    if (const Node* perturbations = top.find(keys::perturbations)) {
        result.perturbations = read_perturbations(*perturbations, "perturbations");
    }
    if (const Node* fq = top.find(keys::flying_qualities)) {
        result.flying_qualities = read_flying_qualities(*fq, std::string(keys::flying_qualities));
    }
    return result;
}

namespace {

template <class T>
void add_docs(std::vector<KeyDoc>& docs, std::string_view prefix, std::span<const Field<T>> fields,
              bool settable = true) {
    for (const Field<T>& f : fields) {
        std::string_view required = f.presence == Presence::required ? "yes" : "no";
        if (prefix == "condition." && alternative_to(f.key)) required = "speed or mach";
        if (prefix == "aircraft." &&
            std::find(pitch_enabling_keys.begin(), pitch_enabling_keys.end(), f.key) != pitch_enabling_keys.end())
            required = "for the full model";
        docs.push_back({std::string(prefix) + std::string(f.key), f.dimension, dimension_name(f.dimension), required,
                        f.default_text, f.meaning, settable});
    }
}

KeyDoc other_doc(const OtherKeyDoc& d) {
    return {std::string(d.path), std::nullopt, d.kind, d.required, d.default_text, d.meaning, true};
}

}  // namespace

std::vector<KeyDoc> key_docs() {
    std::vector<KeyDoc> docs{other_doc(name_doc)};
    add_docs(docs, "aircraft.", aircraft_fields());
    docs.push_back(other_doc(engine_doc));
    add_docs(docs, "aircraft.engine.", engine_fields());
    docs.back().required = docs[docs.size() - 2].required = "in {n_V, n_rho}";
    add_docs(docs, "aircraft.", pitch_fields());
    add_docs(docs, "condition.", condition_fields());
    docs.push_back(other_doc(atmosphere_doc));
    add_docs(docs, "perturbations[].", std::span<const Field<Perturbation>>(perturbation_table), false);
    add_docs(docs, "linear_model.", linear_model_fields());
    add_docs(docs, "stability_derivatives.", stability_derivative_fields());
    // The trim of the table (axes, speed, alpha0, U0, W0, theta0) is --set but not varied: U0, W0 and
    // theta0 follow from it once, as the table's derivatives belong to that trim.
    docs.push_back(other_doc(axes_doc));
    docs.back().settable = false;
    add_docs(docs, "dimensional_derivatives.", std::span<const Field<DimensionalTrim>>(dimensional_trim_table), false);
    add_docs(docs, "dimensional_derivatives.", dimensional_derivative_fields());
    docs.push_back(other_doc(category_doc));
    docs.push_back(other_doc(class_doc));
    return docs;
}

}  // namespace phugoid::io
