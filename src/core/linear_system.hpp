// One linear system dX/dt = A X + B U of N states and M controls, and what is computed on it once
// for every model (the CG model's 3 states, the full model's 5): the stability rule, the modal
// solution of a free response, and the new equilibrium of a step with its singular-A path. A model
// is an adapter that fills A, B and the states' scales; it never copies these.
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace phugoid {

using Complex = std::complex<double>;

template <int N, int M>
struct LinearSystem {
    using State = Eigen::Matrix<double, N, 1>;
    using Control = Eigen::Matrix<double, M, 1>;
    Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
    Eigen::Matrix<double, N, M> B = Eigen::Matrix<double, N, M>::Zero();
    // S = diag(scale) makes the components of S X of one size (dV/V_e, g dH/V_e^2, angles in rad,
    // q c/(2V)): the modal decomposition, the integrator and every "is this zero" compare S X.
    State scale = State::Ones();
};

// A component of a scaled vector within this share of its largest component is rounding noise:
// a change of 1e-9 of the motion is far below any printed digit and far above the rounding of a
// solve of these small systems.
inline constexpr double relative_noise = 1e-9;

// The one stability rule: a real part within this of zero is neither decay nor growth. 64 ulp of
// the spectral radius (independent of the states' units).
double neutral_tolerance(std::span<const Complex> eigenvalues);

// One root as MATLAB's and python-control's damp() show it: its natural frequency |s|, damping ratio
// -Re s/|s| (-sign(s) for a real root), time constant -1/Re s, period 2 pi/|Im s| and time to half
// (decaying) or double (growing) its amplitude; a root whose real part is within `tolerance` of
// zero (neutral_tolerance of the model's roots) neither decays nor grows: no time constant and no
// time to half or double. Absent where a quantity does not exist, never a division by zero.
struct RootDamping {
    Complex s;
    double natural_frequency_rad_s = 0.0;   // |s|
    std::optional<double> damping_ratio;    // none at s = 0
    std::optional<double> time_constant_s;  // none for a neutral root
    std::optional<double> period_s;         // none for a real root
    std::optional<double> time_to_half_s, time_to_double_s;
};
RootDamping root_damping(Complex s, double tolerance);
// Every root's, in their order, with the tolerance of them all.
std::vector<RootDamping> root_damping(std::span<const Complex> eigenvalues);

// The free response X(t) = e^{At} X0 as a sum of modes, X(t) = Re sum_j shares_j e^{s_j t}; e^{At}
// itself when the eigenvectors are ill-conditioned (nearly repeated roots, where the modal sum
// would lose its digits).
template <int N>
struct Modal {
    using State = Eigen::Matrix<double, N, 1>;
    Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Zero();
    State x0 = State::Zero();
    Eigen::Matrix<Complex, N, 1> eigenvalues;
    Eigen::Matrix<Complex, N, N> shares;  // column j: v_j c_j
    bool ill_conditioned = false;
};

// The decompositions behind the templates below work on dynamic-size matrices, so that Eigen's
// eigen-solver, LU, SVD and matrix exponential are compiled once (linear_system.cpp) for every
// model's size: instantiated per fixed size in each file that used them they were the build's
// longest compilations (31 s of CPU for the 5-state size at -O3, and again in six files). Each runs
// once per history or step, where a few allocations cost nothing measurable; evaluate(), called
// per sample, stays fixed-size.
namespace detail {
struct ModalParts {
    Eigen::VectorXcd eigenvalues;  // empty when the eigen-solver failed
    Eigen::MatrixXcd shares;       // empty when ill-conditioned
};
ModalParts modal_parts(const Eigen::MatrixXd& A, const Eigen::VectorXd& x0, const Eigen::VectorXd& scale);
// e^{M} x for a square M.
Eigen::VectorXd exponential_times(const Eigen::MatrixXd& M, const Eigen::VectorXd& x);
struct EquilibriumParts {
    Eigen::VectorXd steady_state, rates;
    Eigen::Array<bool, Eigen::Dynamic, 1> settles;
};
EquilibriumParts forced_equilibrium(const Eigen::MatrixXd& A, const Eigen::VectorXd& BU, const Eigen::VectorXd& scale,
                                    const Eigen::VectorXd& x0, bool singular);
}  // namespace detail

// The decomposition is of S A S^-1 with S = diag(scale), so that the eigenvectors' components are
// of one size (the height in metres would dominate them otherwise).
template <int N>
Modal<N> modal(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, 1>& x0,
               const Eigen::Matrix<double, N, 1>& scale) {
    Modal<N> m;
    m.A = A;
    m.x0 = x0;
    const detail::ModalParts parts = detail::modal_parts(A, x0, scale);
    if (parts.eigenvalues.size() == N) m.eigenvalues = parts.eigenvalues;
    m.ill_conditioned = parts.shares.size() == 0;
    if (!m.ill_conditioned) m.shares = parts.shares;
    return m;
}

template <int N>
Eigen::Matrix<double, N, 1> evaluate(const Modal<N>& m, double t) {
    if (m.ill_conditioned) return detail::exponential_times(m.A * t, m.x0);
    Eigen::Matrix<Complex, N, 1> e;
    for (int j = 0; j < N; ++j) e(j) = std::exp(m.eigenvalues(j) * t);
    return (m.shares * e).real();
}

// Component k of evaluate(m, t) from the modal form (not ill-conditioned), without the other N - 1
// and on plain arrays: what a scan of one variable calls a thousand times (a step's metrics). The
// whole state through Eigen's products made a full-model step 30 times slower under the
// sanitizers' -O0 (5.4 s against 0.5 s), and twice as slow in an optimized build.
template <int N>
struct ModalComponent {
    std::array<Complex, static_cast<std::size_t>(N)> shares{}, eigenvalues{};
    double operator()(double t) const {
        double x = 0.0;
        for (std::size_t j = 0; j < shares.size(); ++j) x += (shares[j] * std::exp(eigenvalues[j] * t)).real();
        return x;
    }
};
template <int N>
ModalComponent<N> modal_component(const Modal<N>& m, Eigen::Index k) {
    ModalComponent<N> c;
    for (Eigen::Index j = 0; j < N; ++j) {
        c.shares[static_cast<std::size_t>(j)] = m.shares(k, j);
        c.eigenvalues[static_cast<std::size_t>(j)] = m.eigenvalues(j);
    }
    return c;
}

// A linear history stops, rather than overflow, at the first sample that is no longer finite or
// whose scaled size (the largest |scale_i x_i|) passes this: a growing mode's, on a horizon the
// user asked for.
inline constexpr double linear_history_limit = 1e100;

// x(t) = f(t) at each of `times` into `out`, up to the first sample beyond the limit; returns that
// sample's time (none when the history is whole).
template <int N, class F>
std::optional<double> sample_linear(const std::vector<double>& times, F f, const Eigen::Matrix<double, N, 1>& scale,
                                    std::vector<Eigen::Matrix<double, N, 1>>& out) {
    out.reserve(out.size() + times.size());
    for (double t : times) {
        const Eigen::Matrix<double, N, 1> x = f(t);
        if (!x.allFinite() || x.cwiseProduct(scale).cwiseAbs().maxCoeff() > linear_history_limit) return t;
        out.push_back(x);
    }
    return std::nullopt;
}

// Where a step U held from t = 0 takes the system: X(t) -> steady_state + rates t.
//   Regular A: the new equilibrium X_ss = -A^-1 B U, rates 0.
//   Singular A (a zero root): no new equilibrium along the zero mode; with right and left null
//   vectors n, w (A n = 0, w^T A = 0) the components of n ramp at the rates v = (w^T B U / w^T n) n,
//   and the steady state is the asymptote's offset X_a, A X_a = v - B U, chosen so that X(t) -
//   (X_a + v t) -> 0.
// A component of the steady state whose change from X0 is rounding noise (relative_noise of the
// largest scaled change) is X0's: it has no change, whatever the sign or size of the noise.
template <int N>
struct Equilibrium {
    using State = Eigen::Matrix<double, N, 1>;
    bool singular = false;
    State steady_state = State::Zero();
    State rates = State::Zero();
    std::array<bool, static_cast<std::size_t>(N)> settles{};  // not ramping
};

template <int N, int M>
Equilibrium<N> step_equilibrium(const LinearSystem<N, M>& system, const Eigen::Matrix<double, M, 1>& u,
                                const Eigen::Matrix<double, N, 1>& x0, bool singular) {
    const Eigen::Matrix<double, N, 1> BU = system.B * u;
    const detail::EquilibriumParts parts = detail::forced_equilibrium(system.A, BU, system.scale, x0, singular);
    Equilibrium<N> e;
    e.singular = singular;
    e.steady_state = parts.steady_state;
    e.rates = parts.rates;
    for (std::size_t i = 0; i < e.settles.size(); ++i) e.settles[i] = parts.settles(static_cast<Eigen::Index>(i));
    return e;
}

}  // namespace phugoid
