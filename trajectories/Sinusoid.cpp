#include "trajectories/Sinusoid.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace trajectories {

namespace {

// ω^k by binary exponentiation: exact for ω = ±1 and for powers of two, at most ~2 log2 k roundings
// otherwise (std::pow would be as good, but this documents that no log/exp is involved).
double integerPower(double base, int k) {
  double result = 1.0;
  while (k > 0) {
    if (k & 1) result *= base;
    base *= base;
    k >>= 1;
  }
  return result;
}

}  // namespace

Sinusoid::Sinusoid(double amplitude, double omega, double phase)
    : amplitude_(amplitude), omega_(omega), phase_(phase) {
  if (!std::isfinite(amplitude) || !std::isfinite(omega) || !std::isfinite(phase)) {
    throw std::invalid_argument("Sinusoid: amplitude, omega and phase must be finite, got a=" +
                                std::to_string(amplitude) + ", omega=" + std::to_string(omega) +
                                ", phase=" + std::to_string(phase));
  }
}

double Sinusoid::value(double t) const { return amplitude_ * std::sin(omega_ * t + phase_); }

double Sinusoid::derivative(int order, double t) const {
  if (order < 0) {
    throw std::invalid_argument("Sinusoid::derivative: order must be >= 0, got " +
                                std::to_string(order));
  }
  const double arg = omega_ * t + phase_;
  // sin(arg + kπ/2) cycles through sin, cos, −sin, −cos: pick exactly instead of adding kπ/2.
  double base = 0.0;
  switch (order % 4) {
    case 0: base = std::sin(arg); break;
    case 1: base = std::cos(arg); break;
    case 2: base = -std::sin(arg); break;
    default: base = -std::cos(arg); break;
  }
  return amplitude_ * integerPower(omega_, order) * base;
}

SinusoidStack::SinusoidStack(Sinusoid s, int n) : s_(s), n_(n) {
  if (n < 1) {
    throw std::invalid_argument("SinusoidStack: number of states n must be >= 1, got " +
                                std::to_string(n));
  }
}

void SinusoidStack::evaluate(double t, Eigen::VectorXd* xd) const {
  if (xd->size() != n_) xd->resize(n_);
  // sin and cos of the one argument serve every row; row i only needs a power of ω and a sign.
  const double arg = s_.omega() * t + s_.phase();
  const double sinArg = std::sin(arg), cosArg = std::cos(arg);
  double scale = s_.amplitude();  // a ω^k, updated by one multiplication per row
  for (int k = 0; k < n_; ++k) {
    double base = 0.0;
    switch (k % 4) {
      case 0: base = sinArg; break;
      case 1: base = cosArg; break;
      case 2: base = -sinArg; break;
      default: base = -cosArg; break;
    }
    (*xd)[k] = scale * base;
    scale *= s_.omega();
  }
}

}  // namespace trajectories
