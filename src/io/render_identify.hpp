// The outputs of phugoid identify: the report (table format), the JSON, and the CSV tables summary
// (one row per estimate), fit (the joint fit's time series) and comparison (measured vs models); and
// the words of its refusals and warnings (in English: they go to standard error and JSON).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/identify_run.hpp"
#include "io/flight_test.hpp"
#include "io/number_format.hpp"

namespace phugoid::io {

enum class Headline { ls, peaks, equation_error };

// A model's phugoid beside the measurement.
struct ModelRow {
    std::string model;  // cg, full, quasi_static, quasi_static_1, phillips, lanchester, equation_error
    std::optional<double> natural_frequency, damping_ratio, period_s;
};

struct Prediction {
    double altitude_m = 0.0, speed_mps = 0.0, isa_offset_K = 0.0;
    bool from_case = false;
    std::vector<ModelRow> rows;
    std::optional<double> H_over_V, phase_H_minus_V_deg;
};

// The headline estimate (--method): its values and, for the LS fit, its coloured standard deviations.
struct HeadlineEstimate {
    std::string method, estimate;  // "ls", "joint"; "peaks", "peaks:speed"; "equation-error", "equation_error"
    std::optional<double> natural_frequency, damping_ratio, period_s;
    std::optional<double> sd_natural_frequency, sd_damping_ratio, sd_period;
    double critical = 1.96;
};

struct IdentifyReport {
    std::string name;
    const FlightTestSpec* spec = nullptr;
    const Recording* recording = nullptr;
    const Window* window = nullptr;
    const identify::Run* run = nullptr;
    identify::RunInput const* input = nullptr;
    HeadlineEstimate headline;
    std::optional<Prediction> prediction;
};

std::string_view channel_name(identify::Channel c);
std::string_view channel_unit(identify::Channel c);  // m/s, m, deg
// "ok", or the refusal's code.
std::string_view fit_status_code(identify::FitStatus s);
// The refusal's reason and what to change.
std::string fit_refusal_text(const identify::Fit& f);
std::string_view warning_code(identify::WarningCode c);
// In the report's language with `translate` (the table), else in English (standard error, JSON).
std::string warning_text(const identify::Warning& w, const identify::Run& run, bool translate);
// In the report's language with `translate` (the table), else in English (JSON).
std::string level_statement(const identify::LevelEstimate& level, bool translate);

HeadlineEstimate headline_of(const identify::Run& run, Headline method, const std::vector<identify::Channel>& joint);

std::string identify_text(const IdentifyReport& r);
nlohmann::json identify_json(const IdentifyReport& r);
Table identify_summary_table(const IdentifyReport& r);
Table identify_fit_table(const IdentifyReport& r);
Table identify_comparison_table(const IdentifyReport& r);

inline constexpr std::string_view sensor_noise_note =
    "intervals cover sensor noise; turbulence during the run widens the true uncertainty (repeat the run)";
inline constexpr std::string_view equation_error_note =
    "equation-error damping is sensitive to channel time lags";

}  // namespace phugoid::io
