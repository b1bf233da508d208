// Continuous-time LQR: the stabilising solution of the algebraic Riccati equation and its gain.
//
// For ẋ = A x + B u and cost ∫ xᵀQx + uᵀRu dt, the optimal feedback is u = −K x with
//   K = R⁻¹ Bᵀ P,   Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q = 0,   A − B K Hurwitz.
// Method: matrix sign function (Newton iteration with determinant scaling) of the Hamiltonian
// [A −BR⁻¹Bᵀ; −Q −Aᵀ] gives the stable invariant subspace and a first P; Newton–Kleinman steps
// in correction form (Lyapunov equations solved by Bartels–Stewart on a complex Schur form) then
// polish P. The result is verified: closed loop Hurwitz and a small relative residual.
// Cost O(n³) per iteration, a few dozen iterations; meant for small and medium n (the mass: n = 2).
#pragma once

#include <Eigen/Dense>

namespace app {

// Sizes: A n×n, B n×r, Q n×n symmetric positive semidefinite, R r×r symmetric positive definite.
// Returns P (n×n, symmetric). Throws std::invalid_argument on a size mismatch, non-finite entries,
// asymmetric Q or R, R not positive definite, or when no stabilising solution exists ((A, B) not
// stabilisable, or (Q, A) with an unobservable mode on the imaginary axis), and also when the
// problem is so close to that that the verified relative residual (below) exceeds 1e-6.
Eigen::MatrixXd solveContinuousRiccati(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// K = R⁻¹ Bᵀ P (r×n) for P = solveContinuousRiccati(A, B, Q, R). Same contract.
Eigen::MatrixXd solveContinuousLqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                   const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

// Max-abs entry of the Riccati residual Aᵀ P + P A − P B R⁻¹ Bᵀ P + Q (no checks beyond sizes).
double riccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                       const Eigen::MatrixXd& R, const Eigen::MatrixXd& P);

// Residual relative to the size of its terms: max|Res| / (2 max|AᵀP| + max|PGP| + max|Q|),
// G = B R⁻¹ Bᵀ. Round-off puts it near 1e-16 × (conditioning); solveContinuousRiccati throws above
// 1e-6.
double relativeRiccatiResidual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                               const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                               const Eigen::MatrixXd& P);

// Solves the continuous Lyapunov equation Fᵀ X + X F + C = 0 for X (n×n). F must have no two
// eigenvalues λi, λj with λi + conj(λj) = 0 (true when F is Hurwitz); throws std::invalid_argument
// on size mismatch or a (near-)singular equation.
Eigen::MatrixXd solveContinuousLyapunov(const Eigen::MatrixXd& F, const Eigen::MatrixXd& C);

}  // namespace app
