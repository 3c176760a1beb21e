// `phugoid export python`: a module for python-control >= 0.9 (the states=, inputs=, outputs=
// keywords of ss); importing it prints nothing, run as a script it prints each model's damp table.
#include <fmt/format.h>

#include <string>

#include "io/export_model.hpp"

namespace phugoid::io {
namespace {

// A float literal: 1.0 rather than 1.
std::string python_number(double x) {
    std::string s = format_roundtrip(x);
    if (s.find_first_of(".en") == std::string::npos) s += ".0";  // not 1e-05, nan or inf
    return s;
}

std::string python_complex(std::complex<double> z) {
    return fmt::format("{} {} {}j", python_number(z.real()), z.imag() < 0.0 ? "-" : "+", python_number(std::abs(z.imag())));
}

std::string python_matrix(const Eigen::MatrixXd& m) {
    if (m.size() == 0 || m.isZero(0.0)) return fmt::format("np.zeros(({}, {}))", m.rows(), m.cols());
    std::string out = "np.array([";
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        out += i > 0 ? ",\n                   [" : "[";
        for (Eigen::Index j = 0; j < m.cols(); ++j) {
            if (j > 0) out += ", ";
            out += python_number(m(i, j));
        }
        out += "]";
    }
    return out + "])";
}

std::string python_vector(const std::vector<double>& v) {
    std::string out = "np.array([";
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += ", ";
        out += python_number(v[i]);
    }
    return out + "])";
}

std::string python_complex_vector(const std::vector<std::complex<double>>& v) {
    if (v.empty()) return "np.array([], dtype=complex)";
    std::string out = "np.array([";
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += ", ";
        out += python_complex(v[i]);
    }
    return out + "])";
}

std::string python_names(const std::vector<Signal>& signals) {
    std::string out = "[";
    for (std::size_t i = 0; i < signals.size(); ++i) out += fmt::format("{}\"{}\"", i > 0 ? ", " : "", signals[i].name);
    return out + "]";
}

}  // namespace

std::string export_python(const ExportHeader& header, const std::vector<ExportModel>& models) {
    std::string out = fmt::format(
        "\"\"\"{} -- {}: state-space models and transfer functions (SI, rad, s).\n\n"
        "Linear models of {}: dx/dt = A x + B u, y = C x + D u.\n",
        comment_text(header.command), comment_text(header.name), header.generator);
    for (const ExportModel& m : models) {
        out += fmt::format("\n{} model:\n", m.model);
        for (const auto* group : {&m.states, &m.inputs, &m.outputs}) {
            out += group == &m.states ? "  states " : group == &m.inputs ? "  inputs " : "  outputs";
            if (group->empty()) out += " none";
            for (std::size_t i = 0; i < group->size(); ++i) {
                const Signal& s = (*group)[i];
                out += fmt::format("{} {} [{}] {}", i > 0 ? "," : "", s.name, s.unit, s.meaning);
            }
            out += "\n";
        }
    }
    out += "\"\"\"\nimport numpy as np\nimport control as ct\n";
    for (const ExportModel& m : models) {
        out += fmt::format("\n# {} model\n", m.model);
        out += fmt::format("A_{} = {}\n", m.model, python_matrix(m.A));
        out += fmt::format("B_{} = {}\n", m.model, python_matrix(m.B));
        out += fmt::format("C_{} = {}\n", m.model, python_matrix(m.C));
        out += fmt::format("D_{} = {}\n", m.model, python_matrix(m.D));
        out += fmt::format(
            "sys_{0} = ct.ss(A_{0}, B_{0}, C_{0}, D_{0}, name=\"{0}\",\n"
            "    states={1},\n    inputs={2},\n    outputs={3})\n",
            m.model, python_names(m.states), python_names(m.inputs), python_names(m.outputs));
        out += fmt::format("poles_{} = {}\n", m.model, python_complex_vector(m.poles));
        std::vector<double> den{1.0};
        den.insert(den.end(), m.characteristic.begin(), m.characteristic.end());
        out += fmt::format("den_{} = {}\n", m.model, python_vector(den));
        for (const ExportTransferFunction& t : m.transfer_functions) {
            out += fmt::format("# {} [{}]\n", t.name, t.unit);
            out += fmt::format("num_{} = {}\n", t.variable, python_vector(t.tf.num));
            out += fmt::format("zeros_{} = {}\n", t.variable, python_complex_vector(t.tf.zeros));
            out += fmt::format("gain_{} = {}\n", t.variable, python_number(t.tf.gain));
            out += fmt::format("dcgain_{} = {}\n", t.variable, t.tf.dc_gain ? python_number(*t.tf.dc_gain) : "np.nan");
            out += fmt::format("G_{} = ct.tf(num_{}, den_{})\n", t.variable, t.variable, m.model);
        }
    }
    out += "\nif __name__ == \"__main__\":\n    for sys in (";
    for (const ExportModel& m : models) out += fmt::format("sys_{}, ", m.model);
    out += "):\n        ct.damp(sys)\n";
    return out;
}

}  // namespace phugoid::io
