#include "trajectories/PathReference.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace trajectories {

namespace {

// Joint step of the central difference of J along q̇ (rad): ~ε^(1/3), balancing truncation
// (h²) and rounding (ε/h).
constexpr double kJdotStep = 6e-6;

}  // namespace

PathReference::PathReference(std::unique_ptr<TaskPath> path, const TipKinematics& kinematics,
                             std::vector<std::string> jointNames, const Eigen::VectorXd& seed,
                             PathGrid grid, IkOptions ik)
    : path_(std::move(path)), names_(std::move(jointNames)), n_(kinematics.numJoints()),
      grid_(grid) {
  if (!path_) throw std::invalid_argument("PathReference: no path");
  const std::string name = path_->describe();
  if (static_cast<int>(names_.size()) != n_ || seed.size() != n_ || !seed.allFinite()) {
    std::ostringstream msg;
    msg << name << ": expected " << n_ << " joint names and a finite seed of " << n_
        << " joint positions, got " << names_.size() << " names and " << seed.size()
        << " positions";
    throw std::invalid_argument(msg.str());
  }
  if (!(std::isfinite(grid.dt) && grid.dt > 0.0) || grid.samplesPerPoint < 1 ||
      !(std::isfinite(grid.endTime) && grid.endTime >= 0.0)) {
    std::ostringstream msg;
    msg << name << ": the reference grid needs dt > 0 s, samplesPerPoint >= 1 and a finite "
        << "endTime >= 0 s, got dt=" << grid.dt << ", samplesPerPoint=" << grid.samplesPerPoint
        << ", endTime=" << grid.endTime;
    throw std::invalid_argument(msg.str());
  }
  const double step = grid.samplesPerPoint * grid.dt;
  const long long K = static_cast<long long>(std::ceil(grid.endTime / step));
  q_.resize(n_, K + 1);
  qd_.resize(n_, K + 1);
  qdd_.resize(n_, K + 1);

  const InverseKinematics solver(kinematics, ik);
  const Eigen::VectorXd lower = kinematics.lowerLimits(), upper = kinematics.upperLimits();
  Eigen::VectorXd previous = seed;
  Eigen::Vector3d p, v, a, pq;
  Eigen::MatrixXd J, Jp, Jm;
  for (long long k = 0; k <= K; ++k) {
    const double t = gridTime(static_cast<int>(k));
    path_->evaluate(t, &p, &v, &a);
    const IkResult r = solver.solve(p, previous);
    if (!r.converged()) {
      std::ostringstream msg;
      msg.precision(10);
      if (r.status == IkStatus::kJointLimit) {
        const int j = r.limitingJoint;
        msg << name << ": the path needs joint '" << names_[j] << "' beyond its limit at t = " << t
            << " s (point " << p[0] << ", " << p[1] << ", " << p[2] << " m: '" << names_[j]
            << "' would be at " << r.limitingValue << ", limits [" << lower[j] << ", "
            << upper[j] << "])";
      } else {
        msg << name << ": the path leaves the reachable set at t = " << t << " s (point " << p[0]
            << ", " << p[1] << ", " << p[2] << " m: residual " << r.residual << " m)";
      }
      throw std::invalid_argument(msg.str());
    }
    maxResidual_ = std::max(maxResidual_, r.residual);
    const Eigen::VectorXd& q = r.q;
    kinematics.evaluate(q, &pq, &J);
    // Minimum-norm rates over the joints free to move: a joint on a limit whose rate would take
    // it beyond is held (column dropped, rate 0), and the rates recomputed, at most n times.
    Eigen::MatrixXd Jfree = J;
    Eigen::VectorXd qdot;
    std::vector<bool> held(n_, false);
    for (int round = 0; round <= n_; ++round) {
      qdot = pseudoInverseSolve(Jfree, v, ik.rankTolerance);
      bool changed = false;
      for (int j = 0; j < n_; ++j) {
        if (held[j]) continue;
        if ((q[j] <= lower[j] && qdot[j] < 0.0) || (q[j] >= upper[j] && qdot[j] > 0.0)) {
          Jfree.col(j).setZero();
          held[j] = changed = true;
        }
      }
      if (!changed) break;
    }
    // Exactly 0 for the held joints (the SVD leaves rounding noise in a zero column's rate).
    for (int j = 0; j < n_; ++j) {
      if (held[j]) qdot[j] = 0.0;
    }
    // J̇ q̇ = (d/ds) J(q + s q̇) q̇ at s = 0, by a central difference in s.
    Eigen::Vector3d jdotQdot = Eigen::Vector3d::Zero();
    const double speed = qdot.cwiseAbs().maxCoeff();
    if (speed > 0.0) {
      const double h = kJdotStep * (1.0 + q.cwiseAbs().maxCoeff()) / speed;
      kinematics.evaluate(q + h * qdot, &pq, &Jp);
      kinematics.evaluate(q - h * qdot, &pq, &Jm);
      jdotQdot = (Jp - Jm) * qdot / (2.0 * h);
    }
    q_.col(k) = q;
    qd_.col(k) = qdot;
    qdd_.col(k) = pseudoInverseSolve(Jfree, a - jdotQdot, ik.rankTolerance);
    for (int j = 0; j < n_; ++j) {
      if (held[j]) qdd_(j, k) = 0.0;
    }
    previous = q;
  }
}

double PathReference::gridTime(int k) const {
  // The same product the controller forms for sample j = k·m: double(j)·dt.
  return static_cast<double>(static_cast<long long>(k) * grid_.samplesPerPoint) * grid_.dt;
}

int PathReference::interval(double t) const {
  const int K = numGridPoints() - 1;
  const double step = grid_.samplesPerPoint * grid_.dt;
  int k = std::clamp(static_cast<int>(std::floor(t / step)), 0, K - 1);
  // floor(t/step) can be off by one next to a grid time; correct against the exact t_k.
  while (k > 0 && t < gridTime(k)) --k;
  while (k + 1 < K && t >= gridTime(k + 1)) ++k;
  return k;
}

void PathReference::evaluate(double t, Eigen::VectorXd* xd) const {
  if (xd->size() != 2 * n_) xd->resize(2 * n_);
  const int K = numGridPoints() - 1;
  if (K == 0 || t <= 0.0 || t >= gridTime(K)) {
    // At the first and last grid times exactly the grid values; beyond them held at rest.
    const int k = t <= 0.0 ? 0 : K;
    xd->head(n_) = q_.col(k);
    if (t == gridTime(k)) xd->tail(n_) = qd_.col(k);
    else xd->tail(n_).setZero();
    return;
  }
  const int k = interval(t);
  const double t0 = gridTime(k), h = gridTime(k + 1) - t0, s = (t - t0) / h;
  // Hermite basis written so that s = 0 gives q_k and q̇_k exactly (h00 + h01 = 1).
  const double h01 = s * s * (3.0 - 2.0 * s), h10 = s * (1.0 - s) * (1.0 - s),
               h11 = s * s * (s - 1.0);
  const double d01 = 6.0 * s * (1.0 - s), d10 = (1.0 - s) * (1.0 - 3.0 * s),
               d11 = s * (3.0 * s - 2.0);
  xd->head(n_) = q_.col(k) + h01 * (q_.col(k + 1) - q_.col(k)) + (h10 * h) * qd_.col(k) +
                 (h11 * h) * qd_.col(k + 1);
  xd->tail(n_) = (d01 / h) * (q_.col(k + 1) - q_.col(k)) + d10 * qd_.col(k) + d11 * qd_.col(k + 1);
}

void PathReference::jointAcceleration(double t, Eigen::VectorXd* qdd) const {
  if (qdd->size() != n_) qdd->resize(n_);
  const int K = numGridPoints() - 1;
  if (K == 0 || t <= 0.0 || t >= gridTime(K)) {
    const int k = t <= 0.0 ? 0 : K;
    if (t == gridTime(k)) *qdd = qdd_.col(k);
    else qdd->setZero();
    return;
  }
  const int k = interval(t);
  const double t0 = gridTime(k), s = (t - t0) / (gridTime(k + 1) - t0);
  *qdd = (1.0 - s) * qdd_.col(k) + s * qdd_.col(k + 1);
}

}  // namespace trajectories
