// app::Measurement — what the controller side sees of the plant's state (issue 11's --measure,
// --noise-std, --seed): y(k) = the first p states of x(k) (all n with `full`, the positions with
// `positions`: x1 for the mass and the chain, q for the arm) plus Gaussian noise of standard
// deviation σ on every measured channel,
//   y_i(k) = x_i(k) + σ · counterGaussian(seed, kMeasurementStream, k, i),
// a pure function of (seed, k, i) (dynamics/CounterGaussian.h): the same seed gives the same
// noise, run after run, and a stream apart from the input disturbance's. Units: the states'.
// measure() runs inside the control loop and does not allocate.
#pragma once

#include <cstdint>

#include <Eigen/Dense>

namespace app {

class Measurement {
 public:
  // Throws std::invalid_argument unless 1 <= numMeasured and σ is finite and >= 0.
  Measurement(int numMeasured, double noiseStd, std::uint64_t seed);
  int numMeasured() const { return p_; }
  double noiseStd() const { return sigma_; }
  // y(k) of the true state x (size >= p) into *y (size p; resized only when it differs).
  void measure(std::int64_t k, const Eigen::VectorXd& x, Eigen::VectorXd* y) const;

 private:
  int p_;
  double sigma_;
  std::uint64_t seed_;
};

}  // namespace app
