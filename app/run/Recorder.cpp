#include "app/run/Recorder.h"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <string>

namespace app {

Recorder::Recorder(int numSamples, int numStates, int numInputs,
                   std::vector<std::string> extraColumns, bool lpStats)
    : numSamples_(numSamples), hasLpStats_(lpStats), extraNames_(std::move(extraColumns)) {
  if (numSamples < 1 || numStates < 1 || numInputs < 1)
    throw std::invalid_argument("app::Recorder: samples, states and inputs must be >= 1, got " +
                                std::to_string(numSamples) + ", " + std::to_string(numStates) +
                                ", " + std::to_string(numInputs));
  t_.assign(numSamples, 0.0);
  x_.setZero(numStates, numSamples);
  xd_.setZero(numStates, numSamples);
  u_.setZero(numInputs, numSamples);
  extras_.setZero(static_cast<Eigen::Index>(extraNames_.size()), numSamples);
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

double* Recorder::extraValues(int k) {
  assert(k >= 0 && k < numSamples_);
  return extras_.data() + static_cast<Eigen::Index>(k) * extras_.rows();
}

void Recorder::truncate(int n) {
  if (n < 1 || n > numSamples_)
    throw std::invalid_argument("app::Recorder::truncate: " + std::to_string(n) + " samples of " +
                                std::to_string(numSamples_));
  numSamples_ = n;
  t_.resize(n);
  x_.conservativeResize(Eigen::NoChange, n);
  xd_.conservativeResize(Eigen::NoChange, n);
  u_.conservativeResize(Eigen::NoChange, n);
  extras_.conservativeResize(Eigen::NoChange, n);
  if (hasLpStats_) {
    status_.resize(n);
    iterations_.resize(n);
    micros_.resize(n);
  }
}

int Recorder::extraIndex(const std::string& name) const {
  const auto it = std::find(extraNames_.begin(), extraNames_.end(), name);
  return it == extraNames_.end() ? -1 : static_cast<int>(it - extraNames_.begin());
}

}  // namespace app
