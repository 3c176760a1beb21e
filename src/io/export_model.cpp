#include "io/export_model.hpp"

#include <fmt/format.h>

#include <optional>

#include "io/input_error.hpp"
#include "io/outcome_text.hpp"

namespace phugoid::io {
namespace {

// An output: a combination of states, times the trim speed for V_mps = V_e V_hat.
struct OutputDef {
    Signal signal;
    std::vector<std::pair<Eigen::Index, double>> terms;
    bool times_speed = false;
};

// What a model takes from the analysis: exactly analyze's matrices and roots.
struct ModelNumbers {
    Eigen::MatrixXd A, B;
    std::vector<double> characteristic;
    std::vector<std::complex<double>> poles;
    double speed_mps = 0.0;
};

// The model's numbers when the case has it; else none, and `why` says what the case lacks.
using ModelReader = std::optional<ModelNumbers> (*)(const Analysis& an, std::string& why);

// One model as export describes it: written once here, so that a model is one more entry.
struct ModelLayout {
    std::string_view model;
    std::vector<Signal> states, inputs;
    std::vector<OutputDef> outputs;
    std::vector<Eigen::Index> transfer_outputs;  // the outputs of the transfer functions, in their order
    ModelReader numbers;
};

const Signal V_hat{"V_hat", "1", "dV/V_e", "V"}, H_m{"H_m", "m", "dH", "h"},
    gamma_rad{"gamma_rad", "rad", "dgamma (flight-path angle)", "gamma"},
    alpha_rad{"alpha_rad", "rad", "dalpha (angle of attack)", "alpha"}, q_rad_s{"q_rad_s", "rad/s", "pitch rate", "q"},
    theta_rad{"theta_rad", "rad", "dtheta = dgamma + dalpha (pitch attitude)", "theta"},
    V_mps{"V_mps", "m/s", "dV", "V"}, delta_e_rad{"delta_e_rad", "rad", "elevator", "de"},
    F_hat{"F_hat", "1", "dF/F_e", "dT"}, alpha_input{"alpha_rad", "rad", "dalpha (imposed)", "alpha"},
    u_mps{"u_mps", "m/s", "du", "u"}, w_mps{"w_mps", "m/s", "dw", "w"};

// Element by element: GCC 12's -Wnull-dereference flags the range constructor's copy here.
template <class Roots>
std::vector<std::complex<double>> to_vector(const Roots& roots) {
    std::vector<std::complex<double>> v(roots.size());
    for (std::size_t i = 0; i < roots.size(); ++i) v[i] = roots[i];
    return v;
}

std::optional<ModelNumbers> cg_numbers(const Analysis& an, std::string& why) {
    if (!an.ok()) {
        why = "a case of stability_derivatives has Etkin & Reid's form alone (--model etkin)";
        return std::nullopt;
    }
    const LinearModel& m = *an.model;
    const auto B = m.B();
    return ModelNumbers{m.A(), B ? Eigen::MatrixXd(*B) : Eigen::MatrixXd(3, 0),
                        {an.characteristic.A1, an.characteristic.A2, an.characteristic.A3},
                        to_vector(an.roots.eigenvalues()), m.speed_mps};
}

std::optional<ModelNumbers> full_numbers(const Analysis& an, std::string& why) {
    if (!an.full) {
        why = "it needs the pitch data aircraft.chord, aircraft.pitch_inertia, aircraft.Cm_alpha and aircraft.Cm_q";
        return std::nullopt;
    }
    if (!an.full->ok() || !an.full->linearization.model) {
        why = full_model_failure_text(an.full->linearization, false);
        return std::nullopt;
    }
    const FullModel& m = *an.full->linearization.model;
    return ModelNumbers{m.A(), m.B(), {an.full->characteristic.c.begin(), an.full->characteristic.c.end()},
                        to_vector(an.full->eigenvalues), m.speed_mps};
}

std::optional<ModelNumbers> etkin_numbers(const Analysis& an, std::string& why) {
    if (!an.etkin) {
        why = "Etkin & Reid's form is the model of a case of stability_derivatives";
        return std::nullopt;
    }
    if (!an.etkin->ok()) {
        why = etkin_failure_text(*an.etkin, false);
        return std::nullopt;
    }
    const EtkinAnalysis& e = *an.etkin;
    return ModelNumbers{e.A, Eigen::MatrixXd(4, 0), {e.characteristic.begin(), e.characteristic.end()},
                        to_vector(e.eigenvalues), e.speed_mps};
}

std::optional<ModelNumbers> dimensional_numbers(const Analysis& an, std::string& why) {
    if (!an.dimensional) {
        why = "the dimensional model is the model of a case of dimensional_derivatives";
        return std::nullopt;
    }
    if (!an.dimensional->ok()) {
        why = "its descriptor is singular (1 - Z_wdot = 0: w_dot is undetermined)";
        return std::nullopt;
    }
    const DimensionalAnalysis& d = *an.dimensional;
    // The elevator column when the case gives its derivatives (Z_de, M_de), else no input.
    const Eigen::MatrixXd B = d.has_elevator ? Eigen::MatrixXd(d.B) : Eigen::MatrixXd(4, 0);
    return ModelNumbers{d.A, B, {d.characteristic.begin(), d.characteristic.end()}, to_vector(d.eigenvalues), d.V_mps};
}

const std::vector<ModelLayout>& layouts() {
    static const std::vector<ModelLayout> table{
        {"full",
         {V_hat, H_m, gamma_rad, alpha_rad, q_rad_s},
         {delta_e_rad, F_hat},
         {{V_mps, {{0, 1.0}}, true},
          {H_m, {{1, 1.0}}},
          {gamma_rad, {{2, 1.0}}},
          {alpha_rad, {{3, 1.0}}},
          {q_rad_s, {{4, 1.0}}},
          {theta_rad, {{2, 1.0}, {3, 1.0}}}},
         {4, 5, 0, 1, 3, 2},
         &full_numbers},
        {"cg",
         {V_hat, H_m, gamma_rad},
         {alpha_input, F_hat},
         {{V_mps, {{0, 1.0}}, true}, {H_m, {{1, 1.0}}}, {gamma_rad, {{2, 1.0}}}},
         {0, 1, 2},
         &cg_numbers},
        {"etkin",
         {u_mps, w_mps, q_rad_s, theta_rad},
         {},
         {{u_mps, {{0, 1.0}}}, {w_mps, {{1, 1.0}}}, {q_rad_s, {{2, 1.0}}}, {theta_rad, {{3, 1.0}}}},
         {},
         &etkin_numbers},
        {"dimensional",
         {u_mps, w_mps, q_rad_s, theta_rad},
         {delta_e_rad},
         {{u_mps, {{0, 1.0}}}, {w_mps, {{1, 1.0}}}, {q_rad_s, {{2, 1.0}}}, {theta_rad, {{3, 1.0}}}},
         {2, 3, 0, 1},
         &dimensional_numbers},
    };
    return table;
}

ExportModel build(const ModelLayout& layout, const ModelNumbers& n) {
    ExportModel m;
    m.model = std::string(layout.model);
    m.states = layout.states;
    if (n.B.cols() > 0) m.inputs = layout.inputs;  // a linear_model case without B's entries has none
    m.A = n.A;
    m.B = n.B;
    const auto states = static_cast<Eigen::Index>(layout.states.size());
    const auto outputs = static_cast<Eigen::Index>(layout.outputs.size());
    m.C = Eigen::MatrixXd::Zero(outputs, states);
    for (Eigen::Index i = 0; i < outputs; ++i) {
        const OutputDef& o = layout.outputs[static_cast<std::size_t>(i)];
        m.outputs.push_back(o.signal);
        for (const auto& term : o.terms) m.C(i, term.first) = term.second * (o.times_speed ? n.speed_mps : 1.0);
    }
    m.D = Eigen::MatrixXd::Zero(outputs, n.B.cols());
    m.characteristic = n.characteristic;
    m.poles = n.poles;
    for (Eigen::Index j = 0; j < n.B.cols(); ++j) {
        const Signal& in = m.inputs[static_cast<std::size_t>(j)];
        for (Eigen::Index i : layout.transfer_outputs) {
            const Signal& out = m.outputs[static_cast<std::size_t>(i)];
            m.transfer_functions.push_back(
                {fmt::format("{}/{}", out.short_name, in.short_name),
                 fmt::format("{}_{}_{}", m.model, out.short_name, in.short_name),
                 fmt::format("{} per {}", out.unit, in.unit), i, j,
                 transfer_function(m.A, m.B.col(j), m.C.row(i), m.D(i, j), m.characteristic, m.poles)});
        }
    }
    return m;
}

}  // namespace

std::vector<std::string_view> export_model_names() {
    std::vector<std::string_view> names;
    for (const ModelLayout& l : layouts()) names.push_back(l.model);
    return names;
}

std::vector<ExportModel> export_models(const Analysis& an, std::string_view which, std::string_view case_label) {
    std::vector<ExportModel> models;
    for (const ModelLayout& layout : layouts()) {
        if (which != "all" && which != layout.model) continue;
        std::string why;
        const std::optional<ModelNumbers> n = layout.numbers(an, why);
        if (n) {
            models.push_back(build(layout, *n));
        } else if (which != "all") {
            throw InputError({"--model", 0, 0}, "", fmt::format("{} has no {} model: {}", case_label, layout.model, why));
        }
    }
    return models;
}

std::string comment_text(std::string_view text) {
    std::string out;
    for (char ch : text) {
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f) out += ' ';
        else if (ch == '"') out += '\'';
        else if (ch == '\\') out += '/';
        else out += ch;
    }
    return out;
}

}  // namespace phugoid::io
