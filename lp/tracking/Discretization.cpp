#include "lp/tracking/Discretization.h"

#include <cmath>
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
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + r + 1, n + r + 1);
  M.topLeftCorner(n, n) = Eigen::MatrixXd(A) * dt;
  M.block(0, n, n, r) = B * dt;
  if (g.size() == n) M.block(0, n + r, n, 1) = g * dt;
  const Eigen::MatrixXd E = M.exp();
  out->phi = E.topLeftCorner(n, n);
  out->delta = E.block(0, n, n, r);
  out->c = E.block(0, n + r, n, 1);
}

}  // namespace lp
