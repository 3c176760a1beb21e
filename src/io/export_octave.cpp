// `phugoid export octave` (and matlab): a script for GNU Octave's control package and MATLAB's
// Control System Toolbox. Octave's ss() takes StateName, InputName and OutputName but not
// StateUnit (MATLAB does), so the units are in the comments.
#include <fmt/format.h>

#include <string>

#include "io/export_model.hpp"

namespace phugoid::io {
namespace {

std::string octave_number(double x) { return format_roundtrip(x); }

std::string octave_complex(std::complex<double> z) {
    if (z.imag() == 0.0) return octave_number(z.real());
    return fmt::format("{}{}{}i", octave_number(z.real()), z.imag() < 0.0 ? "-" : "+", octave_number(std::abs(z.imag())));
}

// name = [ a b
//          c d ];  or zeros(r, c) when it has no entry or every entry is 0.
std::string octave_matrix(const std::string& name, const Eigen::MatrixXd& m) {
    if (m.size() == 0 || m.isZero(0.0)) return fmt::format("{} = zeros({}, {});\n", name, m.rows(), m.cols());
    const std::string indent(name.size() + 5, ' ');
    std::string out = name;
    out += " = [ ";
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        if (i > 0) {
            out += "\n";
            out += indent;
        }
        for (Eigen::Index j = 0; j < m.cols(); ++j) {
            if (j > 0) out += " ";
            out += octave_number(m(i, j));
        }
    }
    return out + " ];\n";
}

std::string octave_row(const std::vector<double>& v) {
    std::string out = "[";
    for (double x : v) {
        out += " ";
        out += octave_number(x);
    }
    return out + " ]";
}

std::string octave_column(const std::vector<std::complex<double>>& v) {
    if (v.empty()) return "zeros(0, 1)";
    std::string out = "[ ";
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += "; ";
        out += octave_complex(v[i]);
    }
    return out + " ]";
}

std::string octave_names(const std::vector<Signal>& signals) {
    std::string out = "{";
    for (std::size_t i = 0; i < signals.size(); ++i) out += fmt::format("{}'{}'", i > 0 ? ", " : "", signals[i].name);
    return out + "}";
}

std::string signal_list(const std::vector<Signal>& signals) {
    std::string out;
    for (const Signal& s : signals) out += fmt::format("{}{} [{}] {}", out.empty() ? "" : ", ", s.name, s.unit, s.meaning);
    return out.empty() ? "none" : out;
}

}  // namespace

std::string export_octave(const ExportHeader& header, const std::vector<ExportModel>& models) {
    std::string out = fmt::format("% {} -- {}\n", comment_text(header.command), comment_text(header.name));
    out += fmt::format("% Linear models of {} (SI units, angles in rad, time in s): dx/dt = A x + B u, y = C x + D u.\n",
                       header.generator);
    for (const ExportModel& m : models) {
        out += fmt::format("% {} model:\n%   states  {}\n%   inputs  {}\n%   outputs {}\n", m.model, signal_list(m.states),
                           signal_list(m.inputs), signal_list(m.outputs));
    }
    out += "if exist('OCTAVE_VERSION', 'builtin'), pkg load control; end\n";
    for (const ExportModel& m : models) {
        out += fmt::format("\n% {} model\n", m.model);
        out += octave_matrix("A_" + m.model, m.A);
        out += octave_matrix("B_" + m.model, m.B);
        out += octave_matrix("C_" + m.model, m.C);
        out += octave_matrix("D_" + m.model, m.D);
        out += fmt::format("sys_{0} = ss(A_{0}, B_{0}, C_{0}, D_{0}, ...\n  'StateName', {1}, ...\n", m.model,
                           octave_names(m.states));
        if (!m.inputs.empty()) out += fmt::format("  'InputName', {}, ...\n", octave_names(m.inputs));
        out += fmt::format("  'OutputName', {});\n", octave_names(m.outputs));
        out += fmt::format("poles_{} = {};\n", m.model, octave_column(m.poles));
        std::vector<double> den{1.0};
        den.insert(den.end(), m.characteristic.begin(), m.characteristic.end());
        out += fmt::format("den_{} = {};\n", m.model, octave_row(den));
        for (const ExportTransferFunction& t : m.transfer_functions) {
            out += fmt::format("% {} [{}]\n", t.name, t.unit);
            out += fmt::format("num_{} = {};\n", t.variable, octave_row(t.tf.num));
            out += fmt::format("zeros_{} = {};\n", t.variable, octave_column(t.tf.zeros));
            out += fmt::format("gain_{} = {};\n", t.variable, octave_number(t.tf.gain));
            out += fmt::format("dcgain_{} = {};\n", t.variable, t.tf.dc_gain ? octave_number(*t.tf.dc_gain) : "NaN");
            out += fmt::format("G_{0} = zpk(zeros_{0}, poles_{1}, gain_{0});\n", t.variable, m.model);
        }
    }
    out += "\n";
    for (const ExportModel& m : models) out += fmt::format("damp(sys_{})\n", m.model);
    return out;
}

}  // namespace phugoid::io
