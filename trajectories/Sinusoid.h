// trajectories::Sinusoid — s(t) = a·sin(ω t + φ) and its time derivatives of any order;
// trajectories::SinusoidStack — the reference x_d = [s, s', …, s^(n−1)] for an integrator chain
// (n = 1000 allowed) or the unit mass (SinusoidStack(Sinusoid(5, 1), 2) = [5 sin t, 5 cos t]).
#pragma once

#include <Eigen/Dense>

#include "trajectories/Reference.h"

namespace trajectories {

class Sinusoid {
 public:
  // amplitude a (units of the signal), angular frequency ω (rad/s), phase φ (rad). All must be
  // finite (std::invalid_argument otherwise); ω may be zero or negative.
  Sinusoid(double amplitude, double omega, double phase = 0.0);

  double amplitude() const { return amplitude_; }
  double omega() const { return omega_; }
  double phase() const { return phase_; }

  // a·sin(ω t + φ), t in s.
  double value(double t) const;

  // d^k/dt^k s(t) = a ω^k sin(ω t + φ + k π/2), for any order k ≥ 0 (k = 0 is value(t)).
  // Computed stably: the k π/2 shift is applied exactly as a choice among ±sin/±cos of the same
  // argument ω t + φ (no large angle is formed), and ω^k by repeated squaring, so s^(k) for
  // ω = 1 is exactly ±a sin or ±a cos. |ω| > 1 with huge k overflows to ±inf, as the true value
  // does in double. Throws std::invalid_argument for k < 0.
  double derivative(int order, double t) const;

 private:
  double amplitude_, omega_, phase_;
};

class SinusoidStack : public Reference {
 public:
  // x_d,i(t) = s^(i−1)(t), i = 1..n. Throws std::invalid_argument if n < 1.
  SinusoidStack(Sinusoid s, int n);

  int size() const override { return n_; }
  void evaluate(double t, Eigen::VectorXd* xd) const override;
  const Sinusoid& sinusoid() const { return s_; }

 private:
  Sinusoid s_;
  int n_;
};

}  // namespace trajectories
