#include "trajectories/JointReference.h"

#include <stdexcept>
#include <utility>
#include <vector>

#include "trajectories/TimeSeriesCsv.h"

namespace trajectories {

namespace {

std::vector<std::vector<std::string>> acceptedHeaders(int n) {
  std::vector<std::string> positions{"t"}, withVelocities;
  for (int i = 1; i <= n; ++i) positions.push_back("q" + std::to_string(i));
  withVelocities = positions;
  for (int i = 1; i <= n; ++i) withVelocities.push_back("qd" + std::to_string(i));
  return {positions, withVelocities};
}

void checkJointCount(int numJoints) {
  if (numJoints < 1) {
    throw std::invalid_argument("JointReference: the robot needs at least one joint, got " +
                                std::to_string(numJoints));
  }
}

}  // namespace

JointReference JointReference::fromFile(const std::string& path, int numJoints) {
  checkJointCount(numJoints);
  return fromTable(readTimeSeriesCsv(path, acceptedHeaders(numJoints)), path, numJoints);
}

JointReference JointReference::fromStream(std::istream& in, const std::string& sourceName,
                                          int numJoints) {
  checkJointCount(numJoints);
  return fromTable(parseTimeSeriesCsv(in, sourceName, acceptedHeaders(numJoints)), sourceName,
                   numJoints);
}

JointReference JointReference::hold(const Eigen::VectorXd& q) {
  if (q.size() < 1 || !q.allFinite()) {
    throw std::invalid_argument("JointReference::hold: expected a finite posture of at least one "
                                "joint, got " + std::to_string(q.size()) + " entries");
  }
  return JointReference(static_cast<int>(q.size()), 0.0, 0.0, q, q, std::nullopt, std::nullopt);
}

JointReference JointReference::fromTable(const TimeSeriesTable& table,
                                         const std::string& sourceName, int n) {
  const bool withVelocities = static_cast<int>(table.header.size()) == 1 + 2 * n;
  const int N = static_cast<int>(table.times.size());
  const Eigen::VectorXd qFirst = table.values.row(0).head(n).transpose();
  const Eigen::VectorXd qLast = table.values.row(N - 1).head(n).transpose();
  if (N == 1) {
    if (withVelocities && !table.values.row(0).tail(n).isZero(0.0)) {
      throw std::invalid_argument(sourceName + ":" + std::to_string(table.lines[0]) +
                                  ": a single row is a posture held at rest, expected its "
                                  "velocities qd1..qd" + std::to_string(n) + " to be 0");
    }
    return JointReference(n, table.times[0], table.times[0], qFirst, qLast, std::nullopt,
                          std::nullopt);
  }
  std::optional<CubicSpline> velocities;
  if (withVelocities) velocities.emplace(table.times, table.values.rightCols(n));
  return JointReference(n, table.times.front(), table.times.back(), qFirst, qLast,
                        CubicSpline(table.times, table.values.leftCols(n)), std::move(velocities));
}

JointReference::JointReference(int n, double t0, double t1, Eigen::VectorXd qFirst,
                               Eigen::VectorXd qLast, std::optional<CubicSpline> positions,
                               std::optional<CubicSpline> velocities)
    : n_(n),
      t0_(t0),
      t1_(t1),
      qFirst_(std::move(qFirst)),
      qLast_(std::move(qLast)),
      positions_(std::move(positions)),
      velocities_(std::move(velocities)) {}

void JointReference::evaluate(double t, Eigen::VectorXd* xd) const {
  if (xd->size() != 2 * n_) xd->resize(2 * n_);
  // Outside the rows (or a single row): the end posture at rest. At t = t_N exactly the spline
  // gives the last row itself, so the hold is continuous in position.
  if (!positions_ || t < t0_ || t > t1_) {
    xd->head(n_) = t < t0_ || !positions_ ? qFirst_ : qLast_;
    xd->tail(n_).setZero();
    return;
  }
  positions_->evaluate(t, 0, xd->head(n_));
  if (velocities_) {
    velocities_->evaluate(t, 0, xd->tail(n_));
  } else {
    positions_->evaluate(t, 1, xd->tail(n_));
  }
}

void JointReference::jointAcceleration(double t, Eigen::VectorXd* qdd) const {
  if (qdd->size() != n_) qdd->resize(n_);
  if (!positions_ || t < t0_ || t > t1_) {
    qdd->setZero();
    return;
  }
  if (velocities_) {
    velocities_->evaluate(t, 1, *qdd);
  } else {
    positions_->evaluate(t, 2, *qdd);
  }
}

}  // namespace trajectories
