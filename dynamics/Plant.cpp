#include "dynamics/Plant.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace dynamics {

void Plant::requirePositive(double value, const char* what) {
  if (!(std::isfinite(value) && value > 0.0)) {
    std::ostringstream msg;
    msg << what << " must be finite and > 0, got " << value;
    throw std::invalid_argument(msg.str());
  }
}

void Plant::modelAt(const Eigen::VectorXd& x, LinearModel* out) const {
  requireFiniteVector(x, numStates(), "model state x");
  model(out);
}

void Plant::requirePlantParameter(double value, const std::string& what, const char* unit) {
  if (!(value >= kMinPlantParameter && value <= kMaxPlantParameter)) {  // also rejects NaN
    std::ostringstream msg;
    msg << what << " must be finite and in [" << kMinPlantParameter << ", " << kMaxPlantParameter
        << "] " << unit << ", got " << value;
    throw std::invalid_argument(msg.str());
  }
}

IntegratorSettings Plant::checkedSettings(IntegratorSettings s) {
  requirePositive(s.sampleTime, "sample time dt (s)");
  if (!(std::isfinite(s.accuracy) && s.accuracy >= kMinAccuracy)) {
    std::ostringstream msg;
    msg << "integrator accuracy must be finite and >= " << kMinAccuracy
        << " (tighter accuracies are below double precision's rounding: the error estimate is "
           "noise and the work unbounded), got "
        << s.accuracy;
    throw std::invalid_argument(msg.str());
  }
  if (s.maxStepAttemptsPerSample < 1) {
    std::ostringstream msg;
    msg << "maximum attempted integrator steps per sample must be >= 1, got "
        << s.maxStepAttemptsPerSample;
    throw std::invalid_argument(msg.str());
  }
  if (s.method != IntegratorMethod::kRungeKuttaMerson &&
      s.method != IntegratorMethod::kSimbodyRungeKuttaMerson) {
    std::ostringstream msg;
    msg << "integrator method must be kRungeKuttaMerson or kSimbodyRungeKuttaMerson, got "
        << static_cast<int>(s.method);
    throw std::invalid_argument(msg.str());
  }
  if (s.forwardDynamics != ForwardDynamics::kOperator &&
      s.forwardDynamics != ForwardDynamics::kRealize &&
      s.forwardDynamics != ForwardDynamics::kOperatorRealizedStages) {
    std::ostringstream msg;
    msg << "forward dynamics must be kOperator, kRealize or kOperatorRealizedStages, got "
        << static_cast<int>(s.forwardDynamics);
    throw std::invalid_argument(msg.str());
  }
  return s;
}

void Plant::requireFiniteVector(const Eigen::VectorXd& v, Eigen::Index size, const char* what) {
  if (v.size() != size) {
    std::ostringstream msg;
    msg << what << " must have size " << size << ", got size " << v.size();
    throw std::invalid_argument(msg.str());
  }
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      std::ostringstream msg;
      msg << what << " must be finite, entry " << i << " is " << v[i];
      throw std::invalid_argument(msg.str());
    }
  }
}

void Plant::setDisturbance(const InputDisturbance& d) {
  if (d.kind() != DisturbanceKind::kNone && d.numChannels() != numInputs()) {
    std::ostringstream msg;
    msg << name() << ": the disturbance " << d.toString() << " has " << d.numChannels()
        << " channel" << (d.numChannels() == 1 ? "" : "s") << ", expected one per input ("
        << numInputs() << ")";
    throw std::invalid_argument(msg.str());
  }
  disturbance_ = d;
}

const Eigen::VectorXd& Plant::currentDisturbance() const {
  disturbance_.valuesAt(k_, time(), numInputs(), &currentDisturbance_);
  return currentDisturbance_;
}

}  // namespace dynamics
