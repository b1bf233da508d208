// dynamics::PointMass — a body of mass m on a Simbody Slider (translation along ground x), driven
// by a force held constant over each sample (the report's double integrator).
//
// x = [position (m), velocity (m/s)], u = [force (N)]. Continuous model (exact, LTI):
//   A = [0 1; 0 0], B = [0; 1/m], g = 0.
// An input disturbance d (Plant::setDisturbance) is a second Simbody force on the slider: the
// body feels u + d(t).
// Cost: one Runge–Kutta–Merson step per sample (5 derivative evaluations). With
// ForwardDynamics::kOperator (the default, MultibodyPlant's path: the matter subsystem alone
// realized as its kinematics only, then Simbody's forward-dynamics operator) 133 k instructions
// (was 180 k with the matter's own stage realizations) and 35 heap
// allocations per sample, all inside Simbody's operator; with kRealize (5 System::realize(
// Stage::Acceleration)) about 335 k (≈ 30 µs on the project machine), almost all Simbody
// realize() overhead, and 10 allocations inside its forward dynamics (Simbody's own integrator:
// 440 k instructions, 146 allocations); a disturbance adds 2.4–3 k instructions and no
// allocation.
#pragma once

#include <memory>
#include <string>

#include "dynamics/Plant.h"

namespace dynamics {

class PointMass : public Plant {
 public:
  // Throws std::invalid_argument unless massKg lies in [kMinPlantParameter, kMaxPlantParameter]
  // (Plant.h) and the settings are valid. Starts at x = 0, t = 0.
  explicit PointMass(double massKg = 1.0, IntegratorSettings settings = {});
  ~PointMass() override;
  PointMass(PointMass&&) noexcept;
  PointMass& operator=(PointMass&&) noexcept;

  std::string name() const override { return "mass"; }
  int numStates() const override { return 2; }
  int numInputs() const override { return 1; }
  void reset(const Eigen::VectorXd& x0, double t0) override;
  void step(const Eigen::VectorXd& u) override;
  const Eigen::VectorXd& state() const override;
  void model(LinearModel* out) const override;
  IntegratorStats integratorStats() const override;

  double mass() const;  // kg

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynamics
