#include "app/run/Recorder.h"

#include <cassert>
#include <stdexcept>
#include <string>

namespace app {

Recorder::Recorder(int numSamples, int numStates, int numInputs, bool endEffector, bool lpStats)
    : numSamples_(numSamples), hasEndEffector_(endEffector), hasLpStats_(lpStats) {
  if (numSamples < 1 || numStates < 1 || numInputs < 1)
    throw std::invalid_argument("app::Recorder: samples, states and inputs must be >= 1, got " +
                                std::to_string(numSamples) + ", " + std::to_string(numStates) +
                                ", " + std::to_string(numInputs));
  t_.assign(numSamples, 0.0);
  x_.setZero(numStates, numSamples);
  xd_.setZero(numStates, numSamples);
  u_.setZero(numInputs, numSamples);
  if (endEffector) ee_.setZero(4, numSamples);
  if (lpStats) {
    status_.assign(numSamples, lp::Status::kNotSolved);
    iterations_.assign(numSamples, 0);
    micros_.assign(numSamples, 0.0);
  }
}

void Recorder::record(int k, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& xd,
                      const Eigen::VectorXd& u, const ControlStats& stats) {
  assert(k >= 0 && k < numSamples_);
  assert(x.size() == x_.rows() && xd.size() == xd_.rows() && u.size() == u_.rows());
  t_[k] = t;
  x_.col(k) = x;
  xd_.col(k) = xd;
  u_.col(k) = u;
  if (hasLpStats_) {
    status_[k] = stats.status;
    iterations_[k] = stats.iterations;
    micros_[k] = stats.solveMicros;
  }
}

void Recorder::recordEndEffector(int k, const Eigen::Vector2d& p, const Eigen::Vector2d& pRef) {
  assert(hasEndEffector_ && k >= 0 && k < numSamples_);
  ee_(0, k) = p.x();
  ee_(1, k) = p.y();
  ee_(2, k) = pRef.x();
  ee_(3, k) = pRef.y();
}

}  // namespace app
