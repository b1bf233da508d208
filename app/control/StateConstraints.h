// app::StateConstraints — general linear constraints G x̂ ≤ h on a horizon controller's predicted
// states (issue 10), given afresh at every sample (e.g. the arm's task-space wall, linearised at
// x(k) from Simbody's end-effector position and Jacobian). The horizon controller
// (app/control/HorizonController.h) imposes them on every predicted state x̂(1..H); a scenario
// hands them over in ScenarioParts::constraints.
#pragma once

#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

namespace app {

class StateConstraints {
 public:
  virtual ~StateConstraints() = default;
  // What they are, for the JSON parameters and messages ("wall y <= 0.3 m").
  virtual std::string describe() const = 0;
  // m_G × n: every entry that may ever be non-zero (values ignored). Fixed for the run.
  virtual Eigen::SparseMatrix<double> pattern() const = 0;
  // G (m_G × n, zero outside pattern()) and h (m_G) of sample k at time t (s) and state x(k).
  // Called once per sample inside the control loop (before the LP solve).
  virtual void evaluate(double t, const Eigen::VectorXd& x, Eigen::MatrixXd* G, Eigen::VectorXd* h) = 0;
};

}  // namespace app
