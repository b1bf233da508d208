#include "app/run/Measurement.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "dynamics/CounterGaussian.h"

namespace app {

Measurement::Measurement(int numMeasured, double noiseStd, std::uint64_t seed)
    : p_(numMeasured), sigma_(noiseStd), seed_(seed) {
  if (numMeasured < 1)
    throw std::invalid_argument("Measurement: at least one measured state, got " + std::to_string(numMeasured));
  if (!(std::isfinite(noiseStd) && noiseStd >= 0.0))
    throw std::invalid_argument("Measurement: the noise standard deviation must be finite and >= 0");
}

void Measurement::measure(std::int64_t k, const Eigen::VectorXd& x, Eigen::VectorXd* y) const {
  if (y->size() != p_) y->resize(p_);
  for (int i = 0; i < p_; ++i)
    (*y)[i] = sigma_ == 0.0 ? x[i] : x[i] + sigma_ * dynamics::counterGaussian(seed_, dynamics::kMeasurementStream, k, i);
}

}  // namespace app
