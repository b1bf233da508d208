// dynamics::IntegratorChain — the n-th order integrator x^(n) = u, 1 <= n <= 1000, held as n
// continuous states of a custom Simbody system and integrated by a Simbody error-controlled
// integrator (no hand-written time stepping).
//
// x = [x, x', ..., x^(n-1)] (size n), u = [x^(n)] (size 1). Continuous model (exact, LTI):
//   A = n×n shift (A(i, i+1) = 1, n−1 nonzeros), B = e_n, g = 0.
// The integrator uses the infinity error norm: with many states the RMS norm would let one
// component's error hide among the others.
// An input disturbance d (Plant::setDisturbance) enters the derivative: x^(n) = u + d(t), d
// evaluated at each stage's time.
// Cost: one Runge–Kutta–Merson step per sample, O(n), no heap allocation (with or without a
// disturbance): about 46 k instructions at n = 400 and 85 k at n = 1000 (≈ 6 µs at n = 1000;
// Simbody's own integrator: 1.9 M instructions, ≈ 110–175 µs, 118 allocations); a disturbance
// adds 1.0–1.4 k. model() about 18 k instructions.
#pragma once

#include <memory>
#include <string>

#include "dynamics/Plant.h"

namespace dynamics {

class IntegratorChain : public Plant {
 public:
  static constexpr int kMaxOrder = 1000;

  // Throws std::invalid_argument("order must be in 1..1000, got N") for a bad order, and for
  // invalid settings. Starts at x = 0, t = 0.
  explicit IntegratorChain(int order, IntegratorSettings settings = {});
  ~IntegratorChain() override;
  IntegratorChain(IntegratorChain&&) noexcept;
  IntegratorChain& operator=(IntegratorChain&&) noexcept;

  std::string name() const override { return "chain"; }
  int numStates() const override;
  int numInputs() const override { return 1; }
  void reset(const Eigen::VectorXd& x0, double t0) override;
  void step(const Eigen::VectorXd& u) override;
  const Eigen::VectorXd& state() const override;
  void model(LinearModel* out) const override;
  IntegratorStats integratorStats() const override;

  int order() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynamics
