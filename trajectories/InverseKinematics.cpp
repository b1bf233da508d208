#include "trajectories/InverseKinematics.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace trajectories {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Damping factor ν of μ = ν |r|²: bounds and update factors (Levenberg–Marquardt bookkeeping).
constexpr double kNuMin = 1e-8, kNuMax = 1e20, kNuUp = 8.0, kNuDown = 0.25;
// Least-motion phase: halvings of a step, and evaluations to bring a trial back to the target.
constexpr int kMaxHalvings = 30, kRestoreEvaluations = 20;

// V diag(σ/(σ² + μ)) Uᵀ v over the columns of J (dropped columns are zero in J, so the
// minimum-norm solution is zero there).
Eigen::VectorXd dampedSolve(const Eigen::MatrixXd& J, const Eigen::Vector3d& v, double mu,
                            double rankTolerance) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double sMax = s.size() > 0 ? s[0] : 0.0;
  Eigen::VectorXd coeff = svd.matrixU().transpose() * v;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    coeff[i] = s[i] > rankTolerance * sMax && s[i] > 0.0 ? coeff[i] * s[i] / (s[i] * s[i] + mu)
                                                         : 0.0;
  }
  return svd.matrixV() * coeff;
}

}  // namespace

const char* toString(IkStatus s) {
  switch (s) {
    case IkStatus::kConverged: return "converged";
    case IkStatus::kUnreachable: return "unreachable";
    case IkStatus::kJointLimit: return "joint limit";
  }
  return "?";
}

Eigen::VectorXd pseudoInverseSolve(const Eigen::MatrixXd& J, const Eigen::Vector3d& v,
                                   double rankTolerance) {
  if (J.rows() != 3) throw std::invalid_argument("pseudoInverseSolve: J must have 3 rows");
  return dampedSolve(J, v, 0.0, rankTolerance);
}

InverseKinematics::InverseKinematics(const TipKinematics& kinematics, IkOptions options)
    : kinematics_(kinematics), options_(options) {
  if (!(options.tolerance > 0.0 && std::isfinite(options.tolerance)) ||
      !(options.rankTolerance > 0.0 && options.rankTolerance < 1.0) ||
      !(options.stepTolerance > 0.0 && std::isfinite(options.stepTolerance)) ||
      options.maxIterations < 1) {
    throw std::invalid_argument(
        "InverseKinematics: tolerance, stepTolerance must be finite and > 0, rankTolerance in "
        "(0, 1), maxIterations >= 1");
  }
  const int n = kinematics.numJoints();
  lower_ = kinematics.lowerLimits();
  upper_ = kinematics.upperLimits();
  if (n < 1 || lower_.size() != n || upper_.size() != n) {
    throw std::invalid_argument("InverseKinematics: the kinematics must have >= 1 joint and one "
                                "lower and upper limit per joint");
  }
  for (int j = 0; j < n; ++j) {
    if (std::isnan(lower_[j]) || std::isnan(upper_[j]) || lower_[j] > upper_[j]) {
      std::ostringstream msg;
      msg << "InverseKinematics: joint " << j << " has limits [" << lower_[j] << ", "
          << upper_[j] << "], expected lower <= upper";
      throw std::invalid_argument(msg.str());
    }
  }
}

IkResult InverseKinematics::solve(const Eigen::Vector3d& target,
                                  const Eigen::VectorXd& previous) const {
  const int n = kinematics_.numJoints();
  if (previous.size() != n || !previous.allFinite() || !target.allFinite()) {
    std::ostringstream msg;
    msg << "InverseKinematics::solve: expected a finite target and " << n
        << " finite joint positions, got " << previous.size() << " (target " << target.transpose()
        << ")";
    throw std::invalid_argument(msg.str());
  }
  IkResult limited = solveWithin(target, previous, lower_, upper_);
  if (limited.converged()) return limited;
  const bool anyLimit = (lower_.array() > -kInf).any() || (upper_.array() < kInf).any();
  if (!anyLimit) return limited;
  // Why did the limited solve fail? The same solve without limits tells a point out of reach
  // from one that needs a joint beyond its limit.
  const Eigen::VectorXd none = Eigen::VectorXd::Constant(n, kInf);
  IkResult free = solveWithin(target, previous, -none, none);
  if (!free.converged()) {
    limited.iterations += free.iterations;
    return limited;
  }
  double worst = 0.0;
  int joint = -1;
  for (int j = 0; j < n; ++j) {
    const double beyond = std::max(lower_[j] - free.q[j], free.q[j] - upper_[j]);
    if (beyond > worst) worst = beyond, joint = j;
  }
  if (joint < 0) {  // the free solution is within the limits after all: it is a solution
    free.iterations += limited.iterations;
    return free;
  }
  limited.status = IkStatus::kJointLimit;
  limited.limitingJoint = joint;
  limited.limitingValue = free.q[joint];
  limited.iterations += free.iterations;
  return limited;
}

IkResult InverseKinematics::solveWithin(const Eigen::Vector3d& target,
                                        const Eigen::VectorXd& previous,
                                        const Eigen::VectorXd& lower,
                                        const Eigen::VectorXd& upper) const {
  const int n = kinematics_.numJoints();
  const double tol = options_.tolerance, stepTol = options_.stepTolerance;
  const Eigen::VectorXd q0 = previous.cwiseMax(lower).cwiseMin(upper);
  IkResult res;
  res.q = q0;
  Eigen::MatrixXd JFree;
  auto evaluate = [&](const Eigen::VectorXd& q, Eigen::Vector3d* pOut, Eigen::MatrixXd* JOut) {
    kinematics_.evaluate(q, pOut, JOut);
    ++res.iterations;
    if (JOut->rows() != 3 || JOut->cols() != n) {
      throw std::invalid_argument("InverseKinematics: the kinematics returned a Jacobian of the "
                                  "wrong size");
    }
  };
  // A posture with its tip position, Jacobian and residual |target − p|.
  struct Posture {
    Eigen::VectorXd q;
    Eigen::Vector3d p;
    Eigen::MatrixXd J;
    double rn = 0.0;
  };
  auto at = [&](const Eigen::VectorXd& q) {
    Posture x;
    x.q = q;
    evaluate(q, &x.p, &x.J);
    x.rn = (target - x.p).norm();
    return x;
  };
  // The step from x over the free joints: the held joints (if any) and the joints at a bound
  // that the step would push outwards are frozen (their columns zeroed) and the step
  // recomputed, at most n times.
  auto activeStep = [&](const Posture& x, double mu, bool leastMotion,
                        const std::vector<bool>* hold = nullptr) {
    std::vector<bool> frozen = hold ? *hold : std::vector<bool>(n, false);
    Eigen::VectorXd delta;
    const Eigen::Vector3d r = target - x.p;
    for (int round = 0; round <= n; ++round) {
      JFree = x.J;
      Eigen::VectorXd d = x.q - q0;
      for (int j = 0; j < n; ++j) {
        if (frozen[j]) JFree.col(j).setZero(), d[j] = 0.0;
      }
      if (leastMotion) {
        // δ = J⁺ r − (I − J⁺J) d = J⁺ (r + J d) − d over the free joints.
        delta = dampedSolve(JFree, r + JFree * d, mu, options_.rankTolerance) - d;
      } else {
        delta = dampedSolve(JFree, r, mu, options_.rankTolerance);
      }
      bool changed = false;
      for (int j = 0; j < n; ++j) {
        if (frozen[j]) continue;
        if ((x.q[j] <= lower[j] && delta[j] < 0.0) || (x.q[j] >= upper[j] && delta[j] > 0.0)) {
          frozen[j] = true;
          changed = true;
        }
      }
      if (!changed) break;
    }
    for (int j = 0; j < n; ++j) {
      if (frozen[j]) delta[j] = 0.0;
    }
    return delta;
  };
  // Phase 1 from x: damped minimum-norm Newton steps until |r| ≤ tol and the steps vanish, or
  // the evaluation budget ends, or no step improves |r|. True if x ends within the tolerance.
  auto reach = [&](Posture& x, int budget, const std::vector<bool>* hold = nullptr) {
    double nu = 1.0;
    bool lastStepSmall = false;
    while (res.iterations < budget && !(x.rn <= tol && lastStepSmall)) {
      const Eigen::VectorXd delta = activeStep(x, nu * x.rn * x.rn, false, hold);
      const Eigen::VectorXd qNew = (x.q + delta).cwiseMax(lower).cwiseMin(upper);
      const double moved = (qNew - x.q).cwiseAbs().maxCoeff();
      if (moved <= stepTol && x.rn > tol) break;  // stalled: no step left to take
      Posture y = at(qNew);
      if (y.rn < x.rn || y.rn <= tol) {
        x = std::move(y);
        nu = std::max(nu * kNuDown, kNuMin);
        lastStepSmall = moved <= stepTol;
      } else {
        nu *= kNuUp;
        if (nu > kNuMax) break;
      }
    }
    return x.rn <= tol;
  };

  Posture x = at(q0);
  reach(x, options_.maxIterations);
  // Phase 2: slide along the solution set towards q0. The least-motion step δ (a null-space
  // move −(I − J⁺J) d plus the Newton correction J⁺ r) leaves the solution set at second order,
  // so each trial q + αδ is brought back by phase-1 steps and accepted if it is back within the
  // tolerance and has made progress (below); α is halved otherwise. Converges linearly (fast
  // for small displacements); without redundancy δ is the Newton correction alone and it stops
  // at once.
  if (x.rn <= tol) {
    const int budget = res.iterations + options_.maxIterations;
    Eigen::VectorXd delta = activeStep(x, 0.0, true);
    while (res.iterations < budget) {
      const double size = delta.cwiseAbs().maxCoeff();
      if (size <= stepTol) {
        res.leastMotion = true;
        break;
      }
      bool accepted = false;
      double alpha = 1.0;
      for (int h = 0; h < kMaxHalvings && res.iterations < budget; ++h, alpha *= 0.5) {
        Posture y = at((x.q + alpha * delta).cwiseMax(lower).cwiseMin(upper));
        // Joints the trial put on a bound stay there while it is brought back (otherwise the
        // restoring steps would ease them off the bound and the active set would never settle).
        std::vector<bool> hold(n);
        for (int j = 0; j < n; ++j) hold[j] = y.q[j] <= lower[j] || y.q[j] >= upper[j];
        if (!reach(y, std::min(budget, res.iterations + kRestoreEvaluations), &hold)) continue;
        // Progress: closer to q0, or a smaller optimality residual (the next step). Closeness is
        // measured as |y − q0|² − |x − q0|² = (y − x)·(y + x − 2 q0), which keeps the
        // second-order decrease of a small step that comparing two distances would round
        // away; near the optimum even that drowns in rounding, and the step size decides.
        Eigen::VectorXd next = activeStep(y, 0.0, true);
        if ((y.q - x.q).dot(y.q + x.q - 2.0 * q0) <= 0.0 || next.cwiseAbs().maxCoeff() < size) {
          x = std::move(y);
          delta = std::move(next);
          accepted = true;
          break;
        }
      }
      if (!accepted) break;
    }
  }
  const Eigen::VectorXd& q = x.q;
  const double rn = x.rn;
  res.q = q;
  res.residual = rn;
  res.status = rn <= tol ? IkStatus::kConverged : IkStatus::kUnreachable;
  return res;
}

}  // namespace trajectories
