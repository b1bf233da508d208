#include "app/control/Lqr.h"

#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace app {

namespace {

using Eigen::MatrixXd;

// Newton sign iteration: stop when successive iterates agree to this relative 1-norm, or give up
// after kMaxSignIterations (it converges quadratically; dozens only for badly scaled problems).
constexpr double kSignTolerance = 1e-13;
constexpr int kMaxSignIterations = 100;
// Newton–Kleinman polishing steps after the sign function (each a Lyapunov solve).
constexpr int kMaxNewtonSteps = 4;
// Accept P only if the relative residual (see relativeRiccatiResidual) is below this; beyond it
// the problem is too ill-conditioned (|P| huge, a mode nearly uncontrollable) for double precision.
constexpr double kMaxRelativeResidual = 1e-6;

std::string dims(const MatrixXd& M) {
  return std::to_string(M.rows()) + "x" + std::to_string(M.cols());
}

double oneNorm(const MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

void requireSymmetric(const MatrixXd& M, const char* name) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-10 * scale) {
    throw std::invalid_argument(std::string("LQR: ") + name + " must be symmetric");
  }
}

void validate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R) {
  const Eigen::Index n = A.rows();
  std::ostringstream msg;
  if (n == 0 || A.cols() != n) {
    msg << "LQR: A must be square and non-empty, got " << dims(A);
  } else if (B.rows() != n || B.cols() == 0) {
    msg << "LQR: B must be " << n << "xr with r >= 1 (A is " << dims(A) << "), got " << dims(B);
  } else if (Q.rows() != n || Q.cols() != n) {
    msg << "LQR: Q must be " << n << "x" << n << ", got " << dims(Q);
  } else if (R.rows() != B.cols() || R.cols() != B.cols()) {
    msg << "LQR: R must be " << B.cols() << "x" << B.cols() << " (B is " << dims(B) << "), got "
        << dims(R);
  } else if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) {
    msg << "LQR: A, B, Q, R must have finite entries";
  }
  if (!msg.str().empty()) throw std::invalid_argument(msg.str());
  requireSymmetric(Q, "Q");
  requireSymmetric(R, "R");
}

// sign(H) by the scaled Newton iteration Z ← (c Z + (c Z)⁻¹)/2, c = |det Z|^(−1/m) (determinant
// scaling, dropped once close so the final steps converge quadratically).
MatrixXd matrixSign(const MatrixXd& H) {
  const Eigen::Index m = H.rows();
  MatrixXd Z = H;
  bool scale = true;
  for (int it = 0; it < kMaxSignIterations; ++it) {
    Eigen::PartialPivLU<MatrixXd> lu(Z);
    const Eigen::VectorXd diagU = lu.matrixLU().diagonal();
    double logAbsDet = 0.0;
    for (Eigen::Index i = 0; i < m; ++i) logAbsDet += std::log(std::abs(diagU[i]));
    const double rcond = diagU.cwiseAbs().minCoeff() / diagU.cwiseAbs().maxCoeff();
    if (!std::isfinite(logAbsDet) || !(rcond > 1e-14)) {
      throw std::invalid_argument(
          "LQR: no stabilising Riccati solution: the Hamiltonian matrix has eigenvalues on (or "
          "numerically at) the imaginary axis ((A, B) not stabilisable, or (Q, A) with an "
          "unobservable mode on the imaginary axis)");
    }
    const double c = scale ? std::exp(-logAbsDet / static_cast<double>(m)) : 1.0;
    MatrixXd next = 0.5 * (c * Z + lu.inverse() / c);
    const double change = oneNorm(next - Z) / oneNorm(next);
    Z.swap(next);
    if (change < 1e-2) scale = false;
    if (change < kSignTolerance) return Z;
    if (!scale && it > 0 && change < 1e-9) {
      // One more unscaled step is enough at quadratic convergence.
      MatrixXd last = 0.5 * (Z + Z.inverse());
      Z.swap(last);
      return Z;
    }
  }
  throw std::invalid_argument(
      "LQR: the matrix sign iteration did not converge: the Hamiltonian has eigenvalues near the "
      "imaginary axis (system close to not stabilisable / not detectable)");
}

double maxRealEigenvalue(const MatrixXd& M) {
  Eigen::EigenSolver<MatrixXd> es(M, /*computeEigenvectors=*/false);
  return es.eigenvalues().real().maxCoeff();
}

// Aᵀ P + P A − P G P + Q with G = B R⁻¹ Bᵀ.
MatrixXd residualMatrix(const MatrixXd& A, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& P) {
  return A.transpose() * P + P * A - P * G * P + Q;
}

}  // namespace

MatrixXd solveContinuousLyapunov(const MatrixXd& F, const MatrixXd& C) {
  const Eigen::Index n = F.rows();
  if (F.cols() != n || C.rows() != n || C.cols() != n) {
    throw std::invalid_argument("Lyapunov: F and C must be square of one size, got F " + dims(F) +
                                ", C " + dims(C));
  }
  using Complex = std::complex<double>;
  using MatrixXc = Eigen::MatrixXcd;
  // Bartels–Stewart on the complex Schur form F = U T Uᴴ: for real F, Fᵀ = U Tᴴ Uᴴ, so
  // Tᴴ Y + Y T = −Uᴴ C U with Y = Uᴴ X U, solved one column at a time (Tᴴ is lower triangular).
  Eigen::ComplexSchur<MatrixXc> schur(F.cast<Complex>());
  if (schur.info() != Eigen::Success) {
    throw std::invalid_argument("Lyapunov: Schur decomposition of F failed");
  }
  const MatrixXc& T = schur.matrixT();
  const MatrixXc& U = schur.matrixU();
  const MatrixXc rhs = -(U.adjoint() * C.cast<Complex>() * U);
  const MatrixXc TH = T.adjoint();
  const double scale = std::max(T.cwiseAbs().maxCoeff(), 1e-300);
  MatrixXc Y(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXcd b = rhs.col(j);
    if (j > 0) b.noalias() -= Y.leftCols(j) * T.col(j).head(j);
    MatrixXc L = TH;
    L.diagonal().array() += T(j, j);
    if (L.diagonal().cwiseAbs().minCoeff() < 1e-14 * scale) {
      throw std::invalid_argument(
          "Lyapunov: equation is (nearly) singular: F has eigenvalues λi, λj with λi + conj(λj) "
          "≈ 0");
    }
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(b);
  }
  return (U * Y * U.adjoint()).real();
}

double riccatiResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                       const MatrixXd& P) {
  const MatrixXd K = R.llt().solve(B.transpose() * P);  // R⁻¹ Bᵀ P
  return (A.transpose() * P + P * A - P.transpose() * B * K + Q).cwiseAbs().maxCoeff();
}

double relativeRiccatiResidual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                               const MatrixXd& R, const MatrixXd& P) {
  const MatrixXd G = B * R.llt().solve(B.transpose());
  const double scale = 2.0 * (A.transpose() * P).cwiseAbs().maxCoeff() +
                       (P * G * P).cwiseAbs().maxCoeff() + Q.cwiseAbs().maxCoeff();
  const double res = residualMatrix(A, G, Q, P).cwiseAbs().maxCoeff();
  return scale > 0.0 ? res / scale : res;
}

MatrixXd solveContinuousRiccati(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                                const MatrixXd& R) {
  validate(A, B, Q, R);
  const Eigen::Index n = A.rows();
  Eigen::LLT<MatrixXd> rChol(R);
  if (rChol.info() != Eigen::Success) {
    throw std::invalid_argument("LQR: R must be positive definite");
  }
  const MatrixXd G = B * rChol.solve(B.transpose());  // B R⁻¹ Bᵀ

  // Hamiltonian; its stable invariant subspace is spanned by [I; P] for the stabilising P, and
  // sign(H) = −I there, so (sign(H) + I) [I; P] = 0 gives P by (overdetermined) least squares.
  MatrixXd H(2 * n, 2 * n);
  H << A, -G, -Q, -A.transpose();
  const MatrixXd W = matrixSign(H);
  MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << W.topRightCorner(n, n), W.bottomRightCorner(n, n) + MatrixXd::Identity(n, n);
  rhs << -(W.topLeftCorner(n, n) + MatrixXd::Identity(n, n)), -W.bottomLeftCorner(n, n);
  Eigen::ColPivHouseholderQR<MatrixXd> qr(lhs);
  qr.setThreshold(1e-12);
  if (qr.rank() < n) {
    throw std::invalid_argument(
        "LQR: no stabilising Riccati solution: the stable invariant subspace of the Hamiltonian "
        "is not a graph [I; P] ((A, B) not stabilisable)");
  }
  MatrixXd P = qr.solve(rhs);
  P = 0.5 * (P + P.transpose()).eval();

  auto closedLoopStable = [&](const MatrixXd& X) {
    return maxRealEigenvalue(A - G * X) < 0.0;
  };
  if (!closedLoopStable(P)) {
    throw std::invalid_argument(
        "LQR: no stabilising Riccati solution: A − B K is not Hurwitz ((A, B) not stabilisable, "
        "or (Q, A) with an unobservable mode on the imaginary axis)");
  }
  // Newton polishing: with Ac = A − G P Hurwitz, Res(P + Δ) = Res(P) + AcᵀΔ + ΔAc − ΔGΔ, so the
  // Newton correction solves the Lyapunov equation Acᵀ Δ + Δ Ac + Res(P) = 0 (the
  // Newton–Kleinman step in correction form, which avoids the cancellation of forming Q + PGP).
  // Keep each step while the residual shrinks: the sign function alone loses digits when H is
  // ill-conditioned.
  double residual = riccatiResidual(A, B, Q, R, P);
  for (int step = 0; step < kMaxNewtonSteps && residual > 0.0; ++step) {
    MatrixXd X;
    try {
      X = P + solveContinuousLyapunov(A - G * P, residualMatrix(A, G, Q, P));
    } catch (const std::invalid_argument&) {
      break;  // keep the current iterate
    }
    X = 0.5 * (X + X.transpose()).eval();
    const double r = riccatiResidual(A, B, Q, R, X);
    if (!(r < residual) || !closedLoopStable(X)) break;
    P.swap(X);
    residual = r;
  }
  const double relative = relativeRiccatiResidual(A, B, Q, R, P);
  if (!(relative <= kMaxRelativeResidual)) {
    std::ostringstream msg;
    msg << "LQR: Riccati solution inaccurate (relative residual " << relative << " > "
        << kMaxRelativeResidual << ", |P| = " << P.norm()
        << "): the system is numerically close to not stabilisable";
    throw std::invalid_argument(msg.str());
  }
  return P;
}

MatrixXd solveContinuousLqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q,
                            const MatrixXd& R) {
  const MatrixXd P = solveContinuousRiccati(A, B, Q, R);
  return R.llt().solve(B.transpose() * P);
}

}  // namespace app
