#include "app/control/KalmanFilter.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "lp/tracking/Discretization.h"

namespace app {

namespace {

using Eigen::MatrixXd;

// Doubling stops when successive H agree to this relative max-norm (quadratic convergence: the
// step after 1e-8 is near rounding), or gives up after kMaxDoublings (2^60 samples of the
// recursion: a filter that has not settled by then has a mode at the unit circle).
constexpr double kDoublingTolerance = 1e-13;
constexpr int kMaxDoublings = 60;
constexpr double kMaxRelativeResidual = 1e-8;

double maxAbs(const MatrixXd& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }

void symmetrize(MatrixXd* M) {
  const MatrixXd t = 0.5 * (*M + M->transpose());
  *M = t;
}

void requirePositive(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0.0)) {
    std::ostringstream os;
    os << "KalmanFilter: " << what << " must be finite and > 0, got " << v
       << " (lpctl's options keep it in range: --kalman-q, --kalman-qd, --kalman-r, --noise-std)";
    throw std::invalid_argument(os.str());
  }
}

}  // namespace

MatrixXd solveFilterRiccati(const MatrixXd& F, const MatrixXd& C, const MatrixXd& Q, const MatrixXd& R) {
  const Eigen::Index m = F.rows(), p = C.rows();
  if (F.cols() != m || C.cols() != m || Q.rows() != m || Q.cols() != m || R.rows() != p || R.cols() != p)
    throw std::invalid_argument("filter Riccati equation: F, C, Q, R of inconsistent sizes");
  // SDA on the dual control equation X = Aᵀ X (I + G X)⁻¹ A + H with A = Fᵀ, G = Cᵀ R⁻¹ C, H = Q:
  //   A ← A W⁻¹ A,  G ← G + A W⁻¹ G Aᵀ,  H ← H + Aᵀ H W⁻¹ A,  W = I + G H;  H → P.
  MatrixXd A = F.transpose();
  MatrixXd G = C.transpose() * R.llt().solve(C);
  MatrixXd H = Q;
  const MatrixXd I = MatrixXd::Identity(m, m);
  bool converged = false;
  for (int it = 0; it < kMaxDoublings && !converged; ++it) {
    Eigen::PartialPivLU<MatrixXd> lu(I + G * H);
    const MatrixXd WA = lu.solve(A), WG = lu.solve(G);
    MatrixXd nextH = H + A.transpose() * H * WA;
    MatrixXd nextG = G + A * WG * A.transpose();
    MatrixXd nextA = A * WA;
    symmetrize(&nextH);
    symmetrize(&nextG);
    if (!nextH.allFinite() || !nextG.allFinite() || !nextA.allFinite()) break;
    converged = maxAbs(nextH - H) <= kDoublingTolerance * maxAbs(nextH);
    H.swap(nextH);
    G.swap(nextG);
    A.swap(nextA);
  }
  // Verify: the residual of the Riccati equation relative to its largest term.
  const MatrixXd S = C * H * C.transpose() + R;
  const MatrixXd FP = F * H;
  const MatrixXd residual =
      FP * F.transpose() - FP * C.transpose() * S.llt().solve(C * FP.transpose()) + Q - H;
  const double scale = std::max({maxAbs(H), maxAbs(Q), maxAbs(FP * F.transpose())});
  if (!converged || !H.allFinite() || !(maxAbs(residual) <= kMaxRelativeResidual * scale)) {
    std::ostringstream os;
    os << "the Kalman filter's Riccati equation has no accurate steady-state solution for this "
          "plant and measurement (" << m << " filter states, " << p << " measured; ";
    // Without convergence the residual of the last iterate says nothing (it may even be 0).
    if (!converged)
      os << "the doubling did not settle within " << kMaxDoublings << " steps, 2^" << kMaxDoublings
         << " samples of the recursion";
    else
      os << "relative residual " << (scale > 0 ? maxAbs(residual) / scale : 0.0);
    os << "): a mode is neither observable from the measured states nor stable in double precision";
    throw std::invalid_argument(os.str());
  }
  return H;
}

KalmanFilter::KalmanFilter(const KalmanSettings& s, const dynamics::LinearModel& start) : s_(s) {
  const int n = s.numStates, r = s.numInputs, p = s.numMeasured;
  if (n < 1 || r < 1 || p < 1 || p > n)
    throw std::invalid_argument("KalmanFilter: expected n >= 1, r >= 1, 1 <= p <= n, got n = " +
                                std::to_string(n) + ", r = " + std::to_string(r) + ", p = " + std::to_string(p));
  requirePositive(s.processNoise, "process noise");
  requirePositive(s.measurementNoise, "measurement noise");
  if (s.estimateDisturbance) requirePositive(s.disturbanceNoise, "disturbance noise");
  requirePositive(s.dt, "dt");
  if (start.A.rows() != n || start.A.cols() != n || start.B.rows() != n || start.B.cols() != r ||
      (start.g.size() != 0 && start.g.size() != n))
    throw std::invalid_argument("KalmanFilter: the start model's sizes differ from n and r");
  m_ = n + (s.estimateDisturbance ? r : 0);

  lp::DiscreteModel unit;  // Φ and Γ (as the discretisation of B = I)
  lp::discretize(lp::Discretization::kZeroOrderHold, start.A, MatrixXd::Identity(n, n),
                 Eigen::VectorXd(), s.dt, &unit);
  phi_ = unit.phi;
  gamma_ = unit.delta;
  aValues_ = Eigen::Map<const Eigen::VectorXd>(start.A.valuePtr(), start.A.nonZeros());
  delta_ = gamma_ * start.B;
  c_ = start.g.size() == n ? Eigen::VectorXd(gamma_ * start.g) : Eigen::VectorXd::Zero(n);

  F_ = MatrixXd::Identity(m_, m_);
  F_.topLeftCorner(n, n) = phi_;
  if (s.estimateDisturbance) F_.topRightCorner(n, r) = delta_;
  Q_ = MatrixXd::Zero(m_, m_);
  Q_.diagonal().head(n).setConstant(s.processNoise);
  if (s.estimateDisturbance) Q_.diagonal().tail(r).setConstant(s.disturbanceNoise);
  R_ = s.measurementNoise * MatrixXd::Identity(p, p);
  const MatrixXd C = MatrixXd::Identity(p, m_);
  steadyP_ = solveFilterRiccati(F_, C, Q_, R_);
  P_ = steadyP_;
  S_ = steadyP_.topLeftCorner(p, p) + R_;
  steadyGain_ = S_.llt().solve(steadyP_.leftCols(p).transpose()).transpose();
  gain_ = steadyGain_;
  FP_.resize(m_, m_);
  llt_.compute(S_);  // sizes its storage once
  x_ = Eigen::VectorXd::Zero(n);
  d_ = Eigen::VectorXd::Zero(r);
  xNext_ = Eigen::VectorXd::Zero(n);
  innovation_ = Eigen::VectorXd::Zero(p);
  gu_ = Eigen::VectorXd::Zero(r);
  gainT_.resize(p, m_);
}

void KalmanFilter::reset(const Eigen::VectorXd& x0) {
  if (x0.size() != s_.numStates) throw std::invalid_argument("KalmanFilter::reset: x0 of the wrong size");
  x_ = x0;
  d_.setZero();
  P_ = steadyP_;
  gain_ = steadyGain_;
}

void KalmanFilter::updateGain() {
  const int p = s_.numMeasured;
  S_ = P_.topLeftCorner(p, p);
  S_ += R_;
  llt_.compute(S_);
  gainT_ = P_.leftCols(p).transpose();
  llt_.solveInPlace(gainT_);
  gain_ = gainT_.transpose();
  // P ← P − L C P (C P = the first p rows of P), then symmetrised against rounding.
  FP_.noalias() = gain_ * P_.topRows(p);
  P_ -= FP_;
  FP_ = P_.transpose();
  P_ += FP_;
  P_ *= 0.5;
}

void KalmanFilter::correct(const Eigen::VectorXd& y) {
  const int n = s_.numStates, p = s_.numMeasured;
  if (y.size() != p) throw std::invalid_argument("KalmanFilter::correct: y must have p entries");
  if (s_.timeVarying) updateGain();
  innovation_ = y - x_.head(p);
  x_.noalias() += gain_.topRows(n) * innovation_;
  if (s_.estimateDisturbance) d_.noalias() += gain_.bottomRows(s_.numInputs) * innovation_;
}

void KalmanFilter::useModel(dynamics::LinearModel* model) {
  const int n = s_.numStates;
  if (model->A.nonZeros() != aValues_.size() ||
      Eigen::Map<const Eigen::VectorXd>(model->A.valuePtr(), model->A.nonZeros()) != aValues_) {
    if (!s_.timeVarying)
      throw std::logic_error("KalmanFilter: the plant's A changed; the steady-state filter assumes a constant A");
    // A robot's Taylor model (issue 19): A changes with the state, so Φ and Γ are discretised
    // anew, in held storage (the relinearised models keep A constant and never get here).
    discretizer_.discretizeUnit(lp::Discretization::kZeroOrderHold, model->A, s_.dt, &unit_);
    phi_ = unit_.phi;
    gamma_ = unit_.delta;
    F_.topLeftCorner(n, n) = phi_;
    aValues_ = Eigen::Map<const Eigen::VectorXd>(model->A.valuePtr(), model->A.nonZeros());
  }
  if (s_.timeVarying) {
    delta_.noalias() = gamma_ * model->B;
    if (model->g.size() == n) c_.noalias() = gamma_ * model->g;
  }
  if (s_.estimateDisturbance) {
    if (model->g.size() != n) model->g.setZero(n);
    model->g.noalias() += model->B * d_;
  }
}

void KalmanFilter::predict(const Eigen::VectorXd& u) {
  const int n = s_.numStates;
  gu_ = u + d_;
  xNext_.noalias() = phi_ * x_;
  xNext_.noalias() += delta_ * gu_;
  xNext_ += c_;
  x_.swap(xNext_);
  if (s_.timeVarying) {
    if (s_.estimateDisturbance) F_.topRightCorner(n, s_.numInputs) = delta_;
    FP_.noalias() = F_ * P_;
    P_.noalias() = FP_ * F_.transpose();
    P_ += Q_;
  }
}

}  // namespace app
