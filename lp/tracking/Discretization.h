// lp::discretize — the discrete prediction model of a receding-horizon controller from a plant's
// continuous model ẋ = A x + B u + g held over one prediction step Δt (the input and the affine
// term g constant over the step):
//
//     x(j+1) = Φ x(j) + Δ u(j) + c.
//
// - kEuler: forward Euler, Φ = I + A Δt, Δ = B Δt, c = g Δt (the report's one-step model).
// - kZeroOrderHold: the exact solution for u and g held constant over the step, through the matrix
//   exponential of the augmented generator (Van Loan):
//       exp([A B g; 0 0 0] Δt) = [Φ Δ c; 0 I 0; 0 0 1],
//   i.e. Φ = e^{AΔt}, Δ = ∫₀^Δt e^{Aτ} dτ B, c = ∫₀^Δt e^{Aτ} dτ g. When the generator is
//   nilpotent (A nilpotent: the mass, the integrator chain, the arm's [0 I; 0 0]) the exponential
//   is its finite Taylor series, summed exactly (every entry exact to rounding, also the tiny
//   Δt^k/k! of a long chain), e.g. the double integrator's Φ = [1 Δt; 0 1], Δ = [Δt²/2; Δt];
//   otherwise Eigen's unsupported/Eigen/MatrixFunctions exp() (scaling and squaring with a Padé
//   approximant, accurate in norm: measured on the chain, entries below ~1e-12 only to ~1e-19
//   absolute). The arm's sample costs 2.5 µs this way against 7.9 µs through exp().
//
// Units: Δt in s; A in 1/s, B and g in state units per s per input unit (resp. per s).
// Cost: Euler O(nnz(A) + n r); ZOH O(K (n + r + 1)³) (K: nilpotency index, or Eigen's exp) with
// heap allocation, meant for the per-run set-up of an LTI plant or for small time-varying plants
// (the arm, n = 4).
#pragma once

#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace lp {

enum class Discretization { kEuler, kZeroOrderHold };

// "euler" | "zoh". Throws std::invalid_argument naming the input and the accepted names.
Discretization parseDiscretization(const std::string& name);
const char* toString(Discretization d);  // "euler" | "zoh"

// x(j+1) = phi x(j) + delta u(j) + c (dense: n × n, n × r, n).
struct DiscreteModel {
  Eigen::MatrixXd phi;
  Eigen::MatrixXd delta;
  Eigen::VectorXd c;
};

// Discretises (A, B, g) over dt (g may be empty: zero). Throws std::invalid_argument on
// inconsistent sizes, non-finite data or dt not finite and > 0. Reuses out's storage when the
// sizes match (Euler then allocates nothing).
void discretize(Discretization method, const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& B,
                const Eigen::VectorXd& g, double dt, DiscreteModel* out);

}  // namespace lp
