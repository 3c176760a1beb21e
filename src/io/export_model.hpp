// The linear models `phugoid export` writes (docs/export.md): each model's A, B exactly as analyze
// computes them, with named states, inputs and outputs and their units, C, D, the characteristic
// polynomial, the poles in analyze's order and one transfer function per (output, input) pair.
// Export adds no physics: each model is one entry of a layout table and one reader of the
// Analysis. The writers (export_octave.cpp, export_python.cpp, export_json.cpp, export_csv.cpp)
// render a list of these.
#pragma once

#include <complex>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "core/analysis.hpp"
#include "core/transfer_function.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {

// A state, input or output: its name (the variable's, unit in the name), unit, meaning and, for
// outputs and inputs, the short name of the transfer functions' variables (q, de: full_q_de).
struct Signal {
    std::string name, unit, meaning, short_name;
};

struct ExportTransferFunction {
    std::string name;      // "q/de"
    std::string variable;  // "full_q_de"
    std::string unit;      // "rad/s per rad"
    Eigen::Index output = 0, input = 0;
    TransferFunction tf;
};

struct ExportModel {
    std::string model;  // cg | full | etkin
    std::vector<Signal> states, inputs, outputs;
    Eigen::MatrixXd A, B, C, D;
    std::vector<double> characteristic;       // c1..cn of det(sI - A)
    std::vector<std::complex<double>> poles;  // analyze's roots, in its order
    std::vector<ExportTransferFunction> transfer_functions;
};

// The names --model takes, in the order models are written: full, cg, etkin.
std::vector<std::string_view> export_model_names();

// The models of an analysis that succeeded (an.status == ok): `which` is a name of
// export_model_names() or "all" (every model the case has). Throws InputError on --model, naming
// the case by `case_label`, when the case lacks the model asked for.
std::vector<ExportModel> export_models(const Analysis& an, std::string_view which,
                                       std::string_view case_label = "the case");

// What a writer prints above the models: the case's name and the command that made it.
struct ExportHeader {
    std::string name;
    std::string command;    // "phugoid export octave navion.yaml"
    std::string generator;  // "phugoid 1.3.0"
};

std::string export_octave(const ExportHeader& header, const std::vector<ExportModel>& models);
std::string export_python(const ExportHeader& header, const std::vector<ExportModel>& models);
nlohmann::json export_json(const ExportHeader& header, const std::vector<ExportModel>& models);
// One line per entry of A, B, C, D (`matrices`) or per part of each transfer function
// (`transfer_functions`).
Table export_matrices_table(const std::vector<ExportModel>& models);
Table export_transfer_functions_table(const std::vector<ExportModel>& models);

// Text for a comment or a docstring: control characters (a line break would end the comment) as
// spaces, quotes and backslashes (which would end or escape a Python string) as apostrophes and slashes.
std::string comment_text(std::string_view text);

}  // namespace phugoid::io
