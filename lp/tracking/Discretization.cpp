#include "lp/tracking/Discretization.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/LU>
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

void Discretizer::discretizeUnit(Discretization method, const Eigen::SparseMatrix<double>& A, double dt,
                                 DiscreteModel* out) {
  const Eigen::Index n = A.rows();
  if (identity_.rows() != n || identity_.cols() != n) identity_.setIdentity(n, n);
  discretize(method, A, identity_, noG_, dt, out);
}

void Discretizer::discretize(Discretization method, const Eigen::SparseMatrix<double>& A,
                             const Eigen::MatrixXd& B, const Eigen::VectorXd& g, double dt,
                             DiscreteModel* out) {
  const Eigen::Index n = A.rows(), r = B.cols(), N = n + r + 1;
  if (method == Discretization::kEuler || N >= kSparseSeriesMinSize)
    return lp::discretize(method, A, B, g, dt, out);  // Euler allocates nothing either
  checkInputs(A, B, g, dt);
  // As lp::discretize, each expression evaluated the same way into held storage.
  M_.setZero(N, N);
  dense_ = A;
  M_.topLeftCorner(n, n) = dense_ * dt;
  M_.block(0, n, n, r) = B * dt;
  if (g.size() == n) M_.block(0, n + r, n, 1) = g * dt;
  if (!nilpotentSeries()) exp();
  out->phi = E_.topLeftCorner(n, n);
  out->delta = E_.block(0, n, n, r);
  out->c = E_.block(0, n + r, n, 1);
}

// nilpotentSeries(M, N) above on the dense M_, the sum in E_.
bool Discretizer::nilpotentSeries() {
  const Eigen::Index N = M_.rows();
  E_.setIdentity(N, N);
  term_.setIdentity(N, N);
  for (Eigen::Index k = 1; k <= N; ++k) {
    product_.noalias() = term_ * M_;  // (term * M) is evaluated into a temporary as this
    term_ = product_ / static_cast<double>(k);
    if ((term_.array() == 0.0).all()) return true;
    E_ += term_;
  }
  return false;
}

// Eigen 3.4's matrix_exp_compute and matrix_exp_computeUV<MatrixXd, double>
// (unsupported/Eigen/src/MatrixFunctions/MatrixExponential.h): (V + U)(V − U)⁻¹ of the Padé
// approximant chosen by the l1 norm, squared back after scaling by 2^-s.
void Discretizer::exp() {
  const Eigen::MatrixXd& arg = M_;
  const double l1norm = arg.cwiseAbs().colwise().sum().maxCoeff();
  int squarings = 0;
  if (l1norm < 1.495585217958292e-002) {
    pade3(arg);
  } else if (l1norm < 2.539398330063230e-001) {
    pade5(arg);
  } else if (l1norm < 9.504178996162932e-001) {
    pade7(arg);
  } else if (l1norm < 2.097847961257068e+000) {
    pade9(arg);
  } else {
    const double maxnorm = 5.371920351148152;
    std::frexp(l1norm / maxnorm, &squarings);
    if (squarings < 0) squarings = 0;
    const int s = squarings;
    scaled_ = arg.unaryExpr([s](double x) { return std::ldexp(x, -s); });
    pade13(scaled_);
  }
  numer_ = U_ + V_;
  denom_ = -U_ + V_;
  lu_.compute(denom_);
  E_ = lu_.solve(numer_);
  for (int i = 0; i < squarings; i++) {
    product_.noalias() = E_ * E_;  // Eigen's result *= result, through the same temporary
    E_ = product_;
  }
}

namespace {
using Identity = Eigen::MatrixXd;
}  // namespace

void Discretizer::pade3(const Eigen::MatrixXd& A) {
  const double b[] = {120.L, 60.L, 12.L, 1.L};
  const auto I = Identity::Identity(A.rows(), A.cols());
  A2_.noalias() = A * A;
  tmp_ = b[3] * A2_ + b[1] * I;
  U_.noalias() = A * tmp_;
  V_ = b[2] * A2_ + b[0] * I;
}

void Discretizer::pade5(const Eigen::MatrixXd& A) {
  const double b[] = {30240.L, 15120.L, 3360.L, 420.L, 30.L, 1.L};
  const auto I = Identity::Identity(A.rows(), A.cols());
  A2_.noalias() = A * A;
  A4_.noalias() = A2_ * A2_;
  tmp_ = b[5] * A4_ + b[3] * A2_ + b[1] * I;
  U_.noalias() = A * tmp_;
  V_ = b[4] * A4_ + b[2] * A2_ + b[0] * I;
}

void Discretizer::pade7(const Eigen::MatrixXd& A) {
  const double b[] = {17297280.L, 8648640.L, 1995840.L, 277200.L, 25200.L, 1512.L, 56.L, 1.L};
  const auto I = Identity::Identity(A.rows(), A.cols());
  A2_.noalias() = A * A;
  A4_.noalias() = A2_ * A2_;
  A6_.noalias() = A4_ * A2_;
  tmp_ = b[7] * A6_ + b[5] * A4_ + b[3] * A2_ + b[1] * I;
  U_.noalias() = A * tmp_;
  V_ = b[6] * A6_ + b[4] * A4_ + b[2] * A2_ + b[0] * I;
}

void Discretizer::pade9(const Eigen::MatrixXd& A) {
  const double b[] = {17643225600.L, 8821612800.L, 2075673600.L, 302702400.L, 30270240.L,
                      2162160.L,     110880.L,     3960.L,       90.L,        1.L};
  const auto I = Identity::Identity(A.rows(), A.cols());
  A2_.noalias() = A * A;
  A4_.noalias() = A2_ * A2_;
  A6_.noalias() = A4_ * A2_;
  A8_.noalias() = A6_ * A2_;
  tmp_ = b[9] * A8_ + b[7] * A6_ + b[5] * A4_ + b[3] * A2_ + b[1] * I;
  U_.noalias() = A * tmp_;
  V_ = b[8] * A8_ + b[6] * A6_ + b[4] * A4_ + b[2] * A2_ + b[0] * I;
}

void Discretizer::pade13(const Eigen::MatrixXd& A) {
  const double b[] = {64764752532480000.L, 32382376266240000.L, 7771770303897600.L,
                      1187353796428800.L,  129060195264000.L,   10559470521600.L,
                      670442572800.L,      33522128640.L,       1323241920.L,
                      40840800.L,          960960.L,            16380.L,
                      182.L,               1.L};
  const auto I = Identity::Identity(A.rows(), A.cols());
  A2_.noalias() = A * A;
  A4_.noalias() = A2_ * A2_;
  A6_.noalias() = A4_ * A2_;
  V_ = b[13] * A6_ + b[11] * A4_ + b[9] * A2_;  // used for temporary storage
  tmp_.noalias() = A6_ * V_;
  tmp_ += b[7] * A6_ + b[5] * A4_ + b[3] * A2_ + b[1] * I;
  U_.noalias() = A * tmp_;
  tmp_ = b[12] * A6_ + b[10] * A4_ + b[8] * A2_;
  V_.noalias() = A6_ * tmp_;
  V_ += b[6] * A6_ + b[4] * A4_ + b[2] * A2_ + b[0] * I;
}

}  // namespace lp
