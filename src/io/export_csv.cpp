// `phugoid export csv`: the matrices (one line per entry, rows and columns named) or the transfer
// functions (one line per coefficient, zero, pole, gain and DC gain).
#include "io/export_model.hpp"

namespace phugoid::io {
namespace {

void add_matrix_rows(Table& t, const ExportModel& m, const char* matrix, const Eigen::MatrixXd& x,
                     const std::vector<Signal>& rows, const std::vector<Signal>& columns) {
    for (Eigen::Index i = 0; i < x.rows(); ++i)
        for (Eigen::Index j = 0; j < x.cols(); ++j)
            t.rows.push_back({m.model, std::string(matrix), rows[static_cast<std::size_t>(i)].name,
                              columns[static_cast<std::size_t>(j)].name, x(i, j)});
}

}  // namespace

Table export_matrices_table(const std::vector<ExportModel>& models) {
    Table t;
    t.header = {"model", "matrix", "row", "column", "value"};
    for (const ExportModel& m : models) {
        add_matrix_rows(t, m, "A", m.A, m.states, m.states);
        add_matrix_rows(t, m, "B", m.B, m.states, m.inputs);
        add_matrix_rows(t, m, "C", m.C, m.outputs, m.states);
        add_matrix_rows(t, m, "D", m.D, m.outputs, m.inputs);
    }
    return t;
}

Table export_transfer_functions_table(const std::vector<ExportModel>& models) {
    Table t;
    t.header = {"model", "name", "output", "input", "part", "index", "re", "im"};
    for (const ExportModel& m : models) {
        for (const ExportTransferFunction& f : m.transfer_functions) {
            const std::string& out = m.outputs[static_cast<std::size_t>(f.output)].name;
            const std::string& in = m.inputs[static_cast<std::size_t>(f.input)].name;
            auto row = [&](const char* part, std::size_t index, Cell re, Cell im) {
                t.rows.push_back({m.model, f.name, out, in, std::string(part), static_cast<double>(index), re, im});
            };
            // index = the power of s of a coefficient (num and den are in descending powers)
            for (std::size_t k = 0; k < f.tf.num.size(); ++k) row("num", f.tf.num.size() - 1 - k, f.tf.num[k], 0.0);
            for (std::size_t k = 0; k < f.tf.den.size(); ++k) row("den", f.tf.den.size() - 1 - k, f.tf.den[k], 0.0);
            for (std::size_t k = 0; k < f.tf.zeros.size(); ++k)
                row("zero", k + 1, f.tf.zeros[k].real(), f.tf.zeros[k].imag());
            for (std::size_t k = 0; k < f.tf.poles.size(); ++k)
                row("pole", k + 1, f.tf.poles[k].real(), f.tf.poles[k].imag());
            row("gain", 0, f.tf.gain, 0.0);
            if (f.tf.dc_gain) row("dc_gain", 0, *f.tf.dc_gain, 0.0);
            else row("dc_gain", 0, Cell{}, Cell{});
        }
    }
    return t;
}

}  // namespace phugoid::io
