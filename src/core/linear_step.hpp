// The step of any model's linear system (linear_system.hpp): U held from t = 0 moves X to the new
// equilibrium (step_equilibrium), X(t) = X_ss + rates t + e^{At} (X0 - X_ss), and each variable's
// metrics (settling.hpp) from the modal form of the transient. Written once for the full model's 5
// states and Etkin & Reid's 4; the CG model's closed forms (step.hpp) keep their own.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/linear_system.hpp"
#include "core/settling.hpp"
#include "core/step.hpp"

namespace phugoid {

template <int N, int M>
struct LinearStep {
    using State = Eigen::Matrix<double, N, 1>;
    State x0 = State::Zero();
    Eigen::Matrix<double, M, 1> control = Eigen::Matrix<double, M, 1>::Zero();
    bool singular = false;
    State steady_state = State::Zero();  // X_ss; singular A: the asymptote's offset X_a
    State rates = State::Zero();         // singular A: the constant rates v; zero otherwise
    std::array<bool, static_cast<std::size_t>(N)> settles = all_settle();
    Modal<N> transient;  // e^{At} (X0 - steady_state)
    NoEquilibrium why_singular = NoEquilibrium::none;

private:
    static std::array<bool, static_cast<std::size_t>(N)> all_settle() {
        std::array<bool, static_cast<std::size_t>(N)> a{};
        a.fill(true);
        return a;
    }
};

// The equilibrium and the transient's modes; `why_singular` is the model's to set.
template <int N, int M>
LinearStep<N, M> linear_step(const LinearSystem<N, M>& system, const Eigen::Matrix<double, M, 1>& control,
                             const Eigen::Matrix<double, N, 1>& x0, bool singular) {
    LinearStep<N, M> s;
    s.x0 = x0;
    s.control = control;
    const Equilibrium<N> e = step_equilibrium(system, control, x0, singular);
    s.singular = e.singular;
    s.steady_state = e.steady_state;
    s.rates = e.rates;
    s.settles = e.settles;
    s.transient = modal<N>(system.A, x0 - s.steady_state, system.scale);
    return s;
}

template <int N, int M>
Eigen::Matrix<double, N, 1> evaluate(const LinearStep<N, M>& s, double t) {
    return s.steady_state + s.rates * t + evaluate(s.transient, t);
}

// The metrics of each variable that settles; `reference_time_s` sets the scan step. All empty when
// the modal form is ill-conditioned (nearly repeated roots): no modal terms to bound the transient.
template <int N, int M>
std::array<StepMetrics, static_cast<std::size_t>(N)> linear_step_metrics(const LinearStep<N, M>& s,
                                                                         double reference_time_s) {
    std::array<StepMetrics, static_cast<std::size_t>(N)> out{};
    const Modal<N>& m = s.transient;
    if (m.ill_conditioned) return out;
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
        if (!s.settles[i]) continue;
        const auto k = static_cast<Eigen::Index>(i);
        std::vector<EnvelopeTerm> terms;
        for (int j = 0; j < N; ++j) terms.push_back({std::abs(m.shares(k, j)), m.eigenvalues(j).real()});
        out[i] = variable_metrics(modal_component(m, k), std::move(terms), s.steady_state(k),
                                  s.x0(k), reference_time_s);
    }
    return out;
}

// The largest settling time of the variables that settle; absent when one of them never does.
template <std::size_t N>
std::optional<double> overall_settling_time(const std::array<bool, N>& settles,
                                            const std::array<StepMetrics, N>& metrics) {
    double settling = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
        if (!settles[i]) continue;
        if (!metrics[i].settling_time_s) return std::nullopt;
        settling = std::max(settling, *metrics[i].settling_time_s);
    }
    return settling;
}

}  // namespace phugoid
