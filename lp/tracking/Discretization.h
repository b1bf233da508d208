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

// lp::discretize with its work storage held, for a model discretised every sample (a robot's
// Taylor model, whose A changes with the state): the same arithmetic in the same order, so the
// same results bit for bit (tests/lp/TestDiscretization.cpp), and after a first call of the same
// sizes no heap allocation as long as the zero-order hold's generator is below the sparse series'
// size (n + r + 1 < 32: robots up to 7 joints with B = I; larger ones go through lp::discretize
// and allocate). The zero-order hold of a generator that is not nilpotent is Eigen 3.4's
// MatrixFunctions exp() (Padé 3 to 13 with scaling and squaring) written out over the held
// matrices: Eigen's builds its temporaries on the heap.
class Discretizer {
 public:
  void discretize(Discretization method, const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& B,
                  const Eigen::VectorXd& g, double dt, DiscreteModel* out);
  // B = I (n × n), g = 0: Φ, and Γ = ∫₀^dt e^{Aτ} dτ as out->delta (a unit discretisation).
  void discretizeUnit(Discretization method, const Eigen::SparseMatrix<double>& A, double dt, DiscreteModel* out);

 private:
  bool nilpotentSeries();  // exp(M_) into E_ when M_ is nilpotent (else false)
  void exp();              // exp(M_) into E_ (Eigen's algorithm)
  void pade3(const Eigen::MatrixXd& A);
  void pade5(const Eigen::MatrixXd& A);
  void pade7(const Eigen::MatrixXd& A);
  void pade9(const Eigen::MatrixXd& A);
  void pade13(const Eigen::MatrixXd& A);
  Eigen::MatrixXd identity_, dense_, M_, E_, term_, product_;
  Eigen::MatrixXd scaled_, A2_, A4_, A6_, A8_, U_, V_, tmp_, numer_, denom_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd noG_;
};

}  // namespace lp
