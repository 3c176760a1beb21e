// `phugoid export json`: the models with named states, inputs and outputs, their matrices, poles
// and transfer functions; numbers round-trip, an undefined DC gain is null.
#include "io/export_model.hpp"

namespace phugoid::io {
namespace {

using nlohmann::json;

json signals_json(const std::vector<Signal>& signals) {
    json out = json::array();
    for (const Signal& s : signals) out.push_back({{"name", s.name}, {"unit", s.unit}, {"meaning", s.meaning}});
    return out;
}

double plain(double x) { return x == 0.0 ? 0.0 : x; }  // -0 as 0

json export_matrix_json(const Eigen::MatrixXd& m) {
    json out = json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
        json row = json::array();
        for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(plain(m(i, j)));
        out.push_back(row);
    }
    return out;
}

json complex_list_json(const std::vector<std::complex<double>>& v) {
    json out = json::array();
    for (const auto& z : v) out.push_back({plain(z.real()), plain(z.imag())});
    return out;
}

json real_list_json(const std::vector<double>& v) {
    json out = json::array();
    for (double x : v) out.push_back(plain(x));
    return out;
}

}  // namespace

nlohmann::json export_json(const ExportHeader& header, const std::vector<ExportModel>& models) {
    json list = json::array();
    for (const ExportModel& m : models) {
        std::vector<double> den{1.0};
        den.insert(den.end(), m.characteristic.begin(), m.characteristic.end());
        json tfs = json::array();
        for (const ExportTransferFunction& t : m.transfer_functions) {
            tfs.push_back({{"name", t.name},
                           {"variable", t.variable},
                           {"output", m.outputs[static_cast<std::size_t>(t.output)].name},
                           {"input", m.inputs[static_cast<std::size_t>(t.input)].name},
                           {"unit", t.unit},
                           {"num", real_list_json(t.tf.num)},
                           {"den", real_list_json(t.tf.den)},
                           {"zeros", complex_list_json(t.tf.zeros)},
                           {"poles", complex_list_json(t.tf.poles)},
                           {"gain", plain(t.tf.gain)},
                           {"dc_gain", t.tf.dc_gain ? json(plain(*t.tf.dc_gain)) : json(nullptr)}});
        }
        list.push_back({{"model", m.model},
                        {"states", signals_json(m.states)},
                        {"inputs", signals_json(m.inputs)},
                        {"outputs", signals_json(m.outputs)},
                        {"A", export_matrix_json(m.A)},
                        {"B", export_matrix_json(m.B)},
                        {"C", export_matrix_json(m.C)},
                        {"D", export_matrix_json(m.D)},
                        {"characteristic", real_list_json(den)},
                        {"poles", complex_list_json(m.poles)},
                        {"transfer_functions", tfs}});
    }
    return {{"name", header.name}, {"generator", header.generator + " export json"}, {"models", list}};
}

}  // namespace phugoid::io
