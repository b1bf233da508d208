#include "lp/tracking/Discretization.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <unsupported/Eigen/MatrixFunctions>

namespace lp {

Discretization parseDiscretization(const std::string& name) {
  if (name == "euler") return Discretization::kEuler;
  if (name == "zoh") return Discretization::kZeroOrderHold;
  throw std::invalid_argument("discretization '" + name +
                              "' is not known (expected 'euler' or 'zoh')");
}

const char* toString(Discretization d) {
  return d == Discretization::kEuler ? "euler" : "zoh";
}

namespace {

void checkInputs(const Eigen::SparseMatrix<double>& A, const Eigen::MatrixXd& B,
                 const Eigen::VectorXd& g, double dt) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n || B.rows() != n || (g.size() != 0 && g.size() != n) || n < 1) {
    std::ostringstream os;
    os << "discretize: expected A n x n, B n x r and g of n entries (or none) with n >= 1; got A "
       << A.rows() << "x" << A.cols() << ", B " << B.rows() << "x" << B.cols() << ", g "
       << g.size();
    throw std::invalid_argument(os.str());
  }
  if (!(std::isfinite(dt) && dt > 0.0)) {
    std::ostringstream os;
    os << "discretize: the step dt must be finite and > 0 s, got " << dt;
    throw std::invalid_argument(os.str());
  }
  for (Eigen::Index k = 0; k < A.nonZeros(); ++k)
    if (!std::isfinite(A.valuePtr()[k])) throw std::invalid_argument("discretize: A has a non-finite entry");
  if (!B.allFinite()) throw std::invalid_argument("discretize: B has a non-finite entry");
  if (!g.allFinite()) throw std::invalid_argument("discretize: g has a non-finite entry");
}

// exp(M) as the finite series Σ_{k<K} M^k / k! when M is nilpotent (M^K = 0 exactly for some
// K ≤ size, the powers of an exactly nilpotent matrix of structural zeros stay exact zeros),
// else nothing. The series has no truncation error, so every entry is exact to rounding.
// `factor` is M itself, dense or sparse (the product term · M is the whole cost).
template <typename Factor>
std::optional<Eigen::MatrixXd> nilpotentSeries(const Factor& factor, Eigen::Index N) {
  Eigen::MatrixXd sum = Eigen::MatrixXd::Identity(N, N), term = Eigen::MatrixXd::Identity(N, N);
  for (Eigen::Index k = 1; k <= N; ++k) {
    term = (term * factor) / static_cast<double>(k);
    if ((term.array() == 0.0).all()) return sum;
    sum += term;
  }
  return std::nullopt;
}

// Above this size the series multiplies by M as a sparse matrix: O(N nnz(M)) a term instead of
// O(N³). The chain of n = 400 with B = I (the Kalman filter's model, N = 801) needs ~80 terms
// before Δt^k/k! underflows: 4 s of dense products, under 0.1 s sparse. Small generators (the arm's,
// N = 7) stay dense, where it is faster and allocates less.
constexpr Eigen::Index kSparseSeriesMinSize = 32;

std::optional<Eigen::MatrixXd> nilpotentExp(const Eigen::MatrixXd& M) {
  if (M.rows() < kSparseSeriesMinSize) return nilpotentSeries(M, M.rows());
  const Eigen::SparseMatrix<double> sparseM = M.sparseView(0.0, 0.0);  // drops exact zeros only
  return nilpotentSeries(sparseM, M.rows());
}

}  // namespace

void discretize(Discretization method, const Eigen::SparseMatrix<double>& A,
                const Eigen::MatrixXd& B, const Eigen::VectorXd& g, double dt,
                DiscreteModel* out) {
  checkInputs(A, B, g, dt);
  const Eigen::Index n = A.rows(), r = B.cols();
  if (method == Discretization::kEuler) {
    out->phi.setIdentity(n, n);
    for (int k = 0; k < A.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, k); it; ++it)
        out->phi(it.row(), it.col()) += it.value() * dt;
    out->delta.resize(n, r);
    out->delta = B * dt;
    out->c.resize(n);
    if (g.size() == n) out->c = g * dt;
    else out->c.setZero();
    return;
  }
  // Van Loan: one exponential of the (n + r + 1)-square generator gives Φ, Δ and c together.
  const Eigen::Index N = n + r + 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(N, N);
  M.topLeftCorner(n, n) = Eigen::MatrixXd(A) * dt;
  M.block(0, n, n, r) = B * dt;
  if (g.size() == n) M.block(0, n + r, n, 1) = g * dt;
  std::optional<Eigen::MatrixXd> series = nilpotentExp(M);
  const Eigen::MatrixXd E = series ? std::move(*series) : Eigen::MatrixXd(M.exp());
  out->phi = E.topLeftCorner(n, n);
  out->delta = E.block(0, n, n, r);
  out->c = E.block(0, n + r, n, 1);
}

}  // namespace lp
