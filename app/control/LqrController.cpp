#include "app/control/LqrController.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace app {

LqrController::LqrController(Eigen::MatrixXd K, Eigen::VectorXd uLower, Eigen::VectorXd uUpper,
                             bool clip)
    : K_(std::move(K)), uLower_(std::move(uLower)), uUpper_(std::move(uUpper)), clip_(clip) {
  const Eigen::Index r = K_.rows();
  std::ostringstream msg;
  if (r == 0 || K_.cols() == 0) {
    msg << "LqrController: gain K must be non-empty (r x n), got " << K_.rows() << "x" << K_.cols();
  } else if (!K_.allFinite()) {
    msg << "LqrController: gain K must have finite entries";
  } else if (uLower_.size() != r || uUpper_.size() != r) {
    msg << "LqrController: input bounds must have size r=" << r << " (rows of K), got lower "
        << uLower_.size() << ", upper " << uUpper_.size();
  } else if (uLower_.hasNaN() || uUpper_.hasNaN()) {
    msg << "LqrController: input bounds must not be NaN";
  } else {
    for (Eigen::Index i = 0; i < r; ++i) {
      if (uLower_[i] > uUpper_[i]) {
        msg << "LqrController: input lower bound above upper bound for u" << (i + 1) << ": "
            << uLower_[i] << " > " << uUpper_[i];
        break;
      }
    }
  }
  if (!msg.str().empty()) throw std::invalid_argument(msg.str());
  error_.resize(K_.cols());
}

ControlStats LqrController::control(const ControlInput& in, Eigen::VectorXd* u) {
  const Eigen::Index n = K_.cols();
  if (in.x == nullptr || in.xd == nullptr || in.x->size() != n || in.xd->size() != n) {
    std::ostringstream msg;
    msg << "LqrController::control: x and x_d must be given with size n=" << n << ", got x "
        << (in.x ? in.x->size() : -1) << ", x_d " << (in.xd ? in.xd->size() : -1);
    throw std::invalid_argument(msg.str());
  }
  error_ = *in.x - *in.xd;
  if (u->size() != K_.rows()) u->resize(K_.rows());
  u->noalias() = -K_ * error_;
  if (in.disturbance != nullptr) *u -= *in.disturbance;  // cancel the estimated input disturbance
  if (clip_) *u = u->cwiseMax(uLower_).cwiseMin(uUpper_);
  return ControlStats{};  // hasLp = false: no LP was solved
}

}  // namespace app
