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

IntegratorSettings Plant::checkedSettings(IntegratorSettings s) {
  requirePositive(s.sampleTime, "sample time dt (s)");
  requirePositive(s.accuracy, "integrator accuracy");
  if (s.method != IntegratorMethod::kRungeKuttaMerson &&
      s.method != IntegratorMethod::kSimbodyRungeKuttaMerson) {
    std::ostringstream msg;
    msg << "integrator method must be kRungeKuttaMerson or kSimbodyRungeKuttaMerson, got "
        << static_cast<int>(s.method);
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

}  // namespace dynamics
